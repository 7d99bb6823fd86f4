"""A plan replayed in MuJoCo: the object's pose in the grasp as planned and
as simulated over the plan's time, for the T-shape regrasp by default,
drawn with matplotlib and saved to a PNG.

    python python/examples/mujoco_replay.py [OUT.png] [--scenario FILE | --plan PLAN.json] [--grip N]

Needs the extra and matplotlib: ``pip install './python[mujoco]' matplotlib``.
Left column: X, Z and θ of the object in the grasp, planned (dashed) and
simulated (solid), the pushes shaded; right column: simulated minus
planned, with the task's tolerance as the band it must end in.
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import motioncone  # noqa: E402
from motioncone.mujoco import replay  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", nargs="?", default="mujoco_replay.png")
    src = ap.add_mutually_exclusive_group()
    src.add_argument("--scenario", default=str(ROOT / "assets/scenarios/t-shape-regrasp.toml"))
    src.add_argument("--plan", help="a plan document (mcone plan --json) instead of planning")
    ap.add_argument("--grip", type=float, help="grip per finger (N); default the plan's")
    a = ap.parse_args()
    if a.plan:
        # Read as the package reads a plan, with its checks and its words.
        doc = motioncone.load_plan(a.plan)
    else:
        doc = motioncone.Scenario.load(a.scenario).plan(seed=0)
    r = replay(doc, grip=a.grip)
    h = r.history
    t, planned, sim, push = h["t"], h["planned"], h["simulated"], h["push"]
    labels = [("X", "mm"), ("Z", "mm"), ("θ", "deg")]
    fig, axes = plt.subplots(3, 2, figsize=(9.5, 6.4), sharex=True)
    names = [p["pusher"] for p in doc["pushes"]]
    for row, (name, unit) in enumerate(labels):
        left, right = axes[row]
        for k, pusher in enumerate(names):
            span = t[push == k]
            for ax in (left, right):
                ax.axvspan(span.min(), span.max(), color=f"C{k}", alpha=0.08, lw=0)
            if row == 0:
                left.text(span.mean(), 0.5, f"push {k + 1}: {pusher}", transform=left.get_xaxis_transform(),
                          ha="center", va="center", fontsize=8, color=f"C{k}")
        left.plot(t, planned[:, row], "k--", lw=1.2, label="planned")
        left.plot(t, sim[:, row], color="tab:red", lw=1.0, alpha=0.8, label="MuJoCo")
        left.set_ylabel(f"{name} ({unit})")
        err = sim[:, row] - planned[:, row]
        sunit = "µm" if unit == "mm" else "mdeg"
        right.plot(t, err * 1e3, color="tab:red", lw=1.0)
        right.axhline(0, color="k", lw=0.6)
        right.set_ylabel(f"{name} error ({sunit})")
        tol = r.tolerance[row]
        goal_err = r.final[row] - r.goal[row]
        right.set_title(
            f"ends {goal_err:+.3f} {unit} from the goal (tolerance ±{tol:g} {unit})", fontsize=8
        )
    axes[0][0].legend(loc="lower right", fontsize=8)
    axes[-1][0].set_xlabel("plan time (s, 1 s per edge)")
    axes[-1][1].set_xlabel("plan time (s, 1 s per edge)")
    verdict = "within" if r.within_tolerance else "NOT within"
    slips = ", ".join(f"{s.pusher} {s.slip_mm * 1e3:.0f} µm" for s in r.slip)
    fig.suptitle(
        f"{doc['scenario_file']['object']['name']}: plan replayed in MuJoCo at {r.grip:g} N per finger, "
        f"{verdict} tolerance\nlargest slip at the pusher: {slips}",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}: final {np.round(r.final, 3).tolist()}, error {np.round(r.error, 3).tolist()}")


if __name__ == "__main__":
    main()
