"""``python -m motioncone.mujoco PLAN.json [--grip N] [--json]``: replay a
plan document in MuJoCo and print the final pose, whether it is within the
task's tolerance and the largest slip at the pusher per push. Exit 0 within
tolerance, 1 not, 2 on bad input (the message names the field)."""

from __future__ import annotations

import argparse
import json
import sys

from . import replay


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m motioncone.mujoco",
        description="Replay a plan of `mcone plan --json` in MuJoCo.",
    )
    ap.add_argument("plan", help="the plan document (JSON)")
    ap.add_argument("--grip", type=float, help="grip per finger (N); default the plan's")
    ap.add_argument("--speed", type=float, default=5.0, help="gripper speed against the pusher, mm/s (default 5)")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    a = ap.parse_args(argv)
    try:
        r = replay(a.plan, grip=a.grip, speed=a.speed)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if a.json:
        print(json.dumps(r.as_dict(), indent=2))
    else:
        f = ", ".join(f"{x:.3f}" for x in r.final)
        err = ", ".join(f"{x:+.3f}" for x in r.error)
        t = ", ".join(f"{x:g}" for x in r.tolerance)
        verdict = "within" if r.within_tolerance else "NOT within"
        print(f"final pose [{f}] (mm, mm, deg) at grip {r.grip:g} N")
        print(f"error from the goal [{err}]: {verdict} tolerance [{t}]")
        for k, s in enumerate(r.slip):
            print(f"push {k + 1} ({s.pusher}): largest slip at the pusher {s.slip_mm:.3f} mm")
        if not r.grasp_kept:
            print("the finger patch left the object's outline during the replay")
        print(f"simulated {r.sim_time_s:.1f} s in {r.wall_time_s:.1f} s")
    return 0 if r.within_tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
