"""Throughput of the exact stick test from Python: `Scenario.sticks` (the
Rust core, vectorised in Rust) against the same test written in NumPy from
the mechanics of DESIGN §3.1-§3.4, on the same 100 000 twists in the same
run. The two must agree on every twist; the script exits 1 if they do not.

    python python/benches/sticks.py [--scenario FILE] [--pusher NAME] [-n 100000]
"""

import argparse
import platform
import sys
import time
from pathlib import Path

import numpy as np

import motioncone

ROOT = Path(__file__).resolve().parents[2]


def numpy_sticks(sc: motioncone.Scenario, pusher: str, twists: np.ndarray) -> np.ndarray:
    """The exact stick test of DESIGN §3.4 in NumPy, in SI like the core.

    w_push(v) = Jᵀ Ŵ(J v) − w_g with Ŵ(v_c) = H v_c / sqrt(v_cᵀ H v_c)
    (§3.1, §3.4); v sticks when w_push lies in the pusher's wrench cone W_p
    (§3.2), i.e. on the inner side of every facet plane within STICK_TOL on
    the cosine. Only the support's numbers and the pusher's generators and
    facets are read from the core; the mechanics are here.
    """
    s = sc.support()
    af, am = s["force"], s["moment"] * 1e-3  # N, N·m
    dx, dz = (x * 1e-3 for x in s["d"])  # m
    wg = np.array(s["gravity"]) * np.array([1.0, 1.0, 1e-3])  # N, N, N·m
    cone = sc.cone(pusher)
    gens = cone.generators * np.array([1.0, 1.0, 1e-3])  # N, N, N·m

    # Twists to SI (m/s, m/s, rad/s); the test depends on the direction only.
    v = twists * np.array([1e-3, 1e-3, np.pi / 180.0])
    w = v[:, 2]
    vc = np.column_stack([v[:, 0] - dz * w, v[:, 1] + dx * w, w])  # J v
    h = np.array([af * af, af * af, am * am])  # diag H
    hv = vc * h
    norm = np.sqrt(np.einsum("ij,ij->i", vc, hv))
    with np.errstate(invalid="ignore", divide="ignore"):
        W = hv / norm[:, None]  # Ŵ(J v), on the limit surface
    wpush = np.column_stack([W[:, 0], W[:, 1], W[:, 2] + dx * W[:, 1] - dz * W[:, 0]]) - wg

    # Facet planes of W_p, each oriented so the generators lie on its inner side.
    if len(gens) == 2:  # a point pusher: a planar wedge
        plane = np.cross(gens[0], gens[1])
        normals = [np.cross(plane, gens[0]), np.cross(gens[1], plane)]
        normals = [n if n @ g >= 0 else -n for n, g in zip(normals, gens[::-1])]
    else:
        normals = []
        for i, j in cone.facets:
            n = np.cross(gens[i], gens[j])
            others = [k for k in range(len(gens)) if k not in (i, j)]
            normals.append(n if (gens[others] @ n).sum() >= 0 else -n)
        plane = None
    normals = np.array([n / np.linalg.norm(n) for n in normals])
    wnorm = np.linalg.norm(wpush, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        margin = (wpush @ normals.T).min(axis=1)
        if plane is not None:
            margin = np.minimum(margin, -np.abs(wpush @ (plane / np.linalg.norm(plane))))
        margin = margin / wnorm
    ok = (wnorm > 0) & np.isfinite(wnorm)
    return ok & (margin >= -motioncone.STICK_TOL)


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
    ap.add_argument("--scenario", default=str(ROOT / "assets/scenarios/rect-validation.toml"))
    ap.add_argument("--pusher", default=None, help="default: every pusher in turn")
    ap.add_argument("-n", type=int, default=100_000, help="twists per call")
    ap.add_argument("--repeats", type=int, default=20)
    a = ap.parse_args()

    sc = motioncone.Scenario.load(a.scenario)
    rng = np.random.default_rng(0)
    twists = rng.normal(size=(a.n, 3)) * np.array([10.0, 10.0, 30.0])  # mm/s, mm/s, deg/s
    pushers = [a.pusher] if a.pusher else sc.pushers

    print(f"{a.n} twists, {Path(a.scenario).name}, best of {a.repeats}; "
          f"Python {platform.python_version()}, NumPy {np.__version__}, motioncone {motioncone.__version__}")
    print(f"{'pusher':<8} {'sticks':>7} {'Rust [twists/s]':>16} {'NumPy [twists/s]':>17} {'ratio':>6}")
    failed = False
    for p in pushers:
        rust = sc.sticks(p, twists)
        ref = numpy_sticks(sc, p, twists)
        disagree = int((rust != ref).sum())
        if disagree:
            print(f"{p}: NumPy and Rust disagree on {disagree} of {a.n} twists", file=sys.stderr)
            failed = True
        t_rust = best_of(lambda: sc.sticks(p, twists), a.repeats)
        t_np = best_of(lambda: numpy_sticks(sc, p, twists), a.repeats)
        print(f"{p:<8} {int(rust.sum()):>7} {a.n / t_rust:>16.3e} {a.n / t_np:>17.3e} {t_np / t_rust:>6.1f}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
