"""The broadcast path against a Python loop of scalar calls, in the same run:
``Scenario.sticks`` over twists × poses × grips in one call (NumPy
broadcasting, one support per pose-grip cell, the loop in Rust) against
``sticks(pusher, twist, pose=…, grip=…)`` called once per cell from Python.
Both must agree on every cell the loop visits; the script exits 1 if not.

    python python/benches/broadcast.py [--scenario FILE] [--pusher NAME]
        [--twists 2000] [--poses 10] [--grips 5] [--loop-cells 3000]

The loop visits the first ``--loop-cells`` cells (C order) and its rate is
cells per second over those; the broadcast call covers every cell.
"""

import argparse
import platform
import sys
import time
from pathlib import Path

import numpy as np

import motioncone

ROOT = Path(__file__).resolve().parents[2]


def best_of(f, repeats: int) -> float:
    """Shortest wall time of `repeats` calls of f (s)."""
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default=str(ROOT / "assets/scenarios/rect-regrasp.toml"))
    ap.add_argument("--pusher", default="bottom")
    ap.add_argument("--twists", type=int, default=2000)
    ap.add_argument("--poses", type=int, default=10)
    ap.add_argument("--grips", type=int, default=5)
    ap.add_argument("--loop-cells", type=int, default=3000)
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args()

    sc = motioncone.Scenario.load(a.scenario)
    rng = np.random.default_rng(0)
    twists = rng.normal(size=(a.twists, 3)) * np.array([10.0, 10.0, 30.0])
    # Small poses around the start, on which the finger patch stays on the object.
    poses = np.array(sc.start) + rng.uniform(-2.0, 2.0, size=(a.poses, 3))
    grips = np.linspace(0.5 * sc.grip, 2.0 * sc.grip, a.grips)
    t, p = twists[:, None, None, :], poses[:, None, :]
    cells = a.twists * a.poses * a.grips

    print(
        f"{a.twists} twists × {a.poses} poses × {a.grips} grips = {cells} cells, "
        f"{Path(a.scenario).name}, pusher {a.pusher}; best of {a.repeats}; "
        f"Python {platform.python_version()}, NumPy {np.__version__}, motioncone {motioncone.__version__}"
    )
    whole = sc.sticks(a.pusher, t, pose=p, grip=grips)
    flat = whole.reshape(-1)
    index = np.array(np.unravel_index(np.arange(min(a.loop_cells, cells)), whole.shape)).T

    def loop():
        return [
            sc.sticks(a.pusher, tuple(twists[i]), pose=tuple(poses[j]), grip=float(grips[k]))
            for i, j, k in index
        ]

    looped = np.array(loop())
    disagree = int((looped != flat[: len(index)]).sum())
    if disagree:
        print(f"the loop and the broadcast disagree on {disagree} of {len(index)} cells", file=sys.stderr)
        return 1

    t_whole = best_of(lambda: sc.sticks(a.pusher, t, pose=p, grip=grips), a.repeats)
    t_loop = best_of(loop, max(1, a.repeats // 2))
    rate_whole, rate_loop = cells / t_whole, len(index) / t_loop
    print(f"{'path':<34} {'cells':>8} {'time [s]':>10} {'cells/s':>10}")
    print(f"{'broadcast (one call)':<34} {cells:>8} {t_whole:>10.4f} {rate_whole:>10.3e}")
    print(f"{'Python loop of scalar calls':<34} {len(index):>8} {t_loop:>10.4f} {rate_loop:>10.3e}")
    print(f"ratio (cells/s, broadcast / loop): {rate_whole / rate_loop:.1f}")

    # The common sweep: many twists at one pose and grip.
    one = twists[: min(a.loop_cells, a.twists)]
    t_arr = best_of(lambda: sc.sticks(a.pusher, one), a.repeats)
    t_one = best_of(lambda: [sc.sticks(a.pusher, tuple(v)) for v in one], max(1, a.repeats // 2))
    print(
        f"{len(one)} twists at one pose: array {len(one) / t_arr:.3e} twists/s, "
        f"loop {len(one) / t_one:.3e} twists/s, ratio {t_one / t_arr:.1f}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
