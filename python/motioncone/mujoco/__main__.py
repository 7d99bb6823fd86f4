"""The MuJoCo command line, two forms:

- ``python -m motioncone.mujoco PLAN.json [--grip N] [--speed MM_S] [--json]``
  replays a plan document and prints the final pose, whether it is within
  the task's tolerance and the largest slip at the pusher per push;
- ``python -m motioncone.mujoco SCENARIO.toml --closed-loop | --open-loop
  [--robust] --truth friction=F,grip=G,mass=M [--noise MM,DEG] [--seed S]
  [--json] [-o RUN.json [--force]]`` runs the task at the true factors
  (``run``) and prints the final pose, whether it is within tolerance, the
  replans and the estimate; ``--json`` prints the run file, ``-o`` writes it
  (never over an existing file without ``--force``).

Exit 0 within tolerance, 1 not, 2 on bad input (the message names the
argument or the field; no traceback)."""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from typing import Dict, List, Optional, Tuple

from . import replay, run
from .execution import FACTORS, to_json


def _truth(text: str) -> Dict[str, float]:
    out: Dict[str, float] = {}
    for part in text.split(","):
        key, eq, value = part.partition("=")
        key = key.strip()
        if not eq or key not in FACTORS:
            raise argparse.ArgumentTypeError(
                f"{part.strip()!r}: give friction=F,grip=G,mass=M (factors on the file's values)"
            )
        if key in out:
            raise argparse.ArgumentTypeError(f"{key} given twice")
        try:
            x = float(value)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{key}={value}: not a number") from None
        if not (math.isfinite(x) and x > 0):
            raise argparse.ArgumentTypeError(f"{key}={value}: a factor must be finite and > 0")
        out[key] = x
    return out


def _noise(text: str) -> Tuple[float, float]:
    parts = text.split(",")
    try:
        mm, deg = (float(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: give MM,DEG, e.g. 0.05,0.05") from None
    if not all(math.isfinite(x) and x >= 0 for x in (mm, deg)):
        raise argparse.ArgumentTypeError(f"{text!r}: a standard deviation must be finite and ≥ 0")
    return mm, deg


def _seed(text: str) -> int:
    try:
        s = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: not a whole number") from None
    if s < 0:
        raise argparse.ArgumentTypeError(f"{text}: must be ≥ 0")
    return s


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m motioncone.mujoco",
        description=(
            "Replay a plan of `mcone plan --json` in MuJoCo (PLAN.json), or run a "
            "scenario's task closed or open loop at true parameters (SCENARIO.toml)."
        ),
    )
    ap.add_argument("file", help="a plan document (JSON) to replay, or a scenario (TOML) to run")
    loop = ap.add_mutually_exclusive_group()
    loop.add_argument("--closed-loop", action="store_true", help="run the core's controller on observations")
    loop.add_argument("--open-loop", action="store_true", help="plan once at the file's values and replay it blind")
    ap.add_argument("--robust", action="store_true", help="open loop: a plan robust over ±30 %% (or the file's [uncertainty])")
    ap.add_argument("--truth", type=_truth, help="true factors on the file's values: friction=F,grip=G,mass=M (left out: 1)")
    ap.add_argument("--noise", type=_noise, default=(0.05, 0.05), help="observation noise MM,DEG (default 0.05,0.05)")
    ap.add_argument("--seed", type=_seed, default=0, help="seed of the noise and the plans (default 0)")
    ap.add_argument("-o", "--output", help="write the run file here (JSON)")
    ap.add_argument("--force", action="store_true", help="let -o overwrite an existing file")
    ap.add_argument("--grip", type=float, help="replay: grip per finger (N); default the plan's")
    ap.add_argument("--speed", type=float, default=5.0, help="replay: gripper speed against the pusher, mm/s (default 5)")
    ap.add_argument("--json", action="store_true", help="print the result as JSON (a run: the run file)")
    return ap


def _replay(ap: argparse.ArgumentParser, a: argparse.Namespace) -> int:
    for name, given in (
        ("--truth", a.truth is not None),
        ("--robust", a.robust),
        ("-o/--output", a.output is not None),
    ):
        if given:
            ap.error(f"argument {name}: only with --closed-loop or --open-loop on a scenario")
    try:
        r = replay(a.file, grip=a.grip, speed=a.speed)
    except (ValueError, OSError) as e:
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


def _triple(p) -> str:
    return ", ".join(f"{x:.3f}" for x in p)


def _run(ap: argparse.ArgumentParser, a: argparse.Namespace) -> int:
    if a.truth is None:
        ap.error("argument --truth: required with --closed-loop or --open-loop (friction=F,grip=G,mass=M)")
    if a.robust and a.closed_loop:
        ap.error("argument --robust: only with --open-loop (the closed loop tries robust plans itself)")
    if a.grip is not None:
        ap.error("argument --grip: only for a replay; scale the grip with --truth grip=G")
    if a.output is not None and os.path.exists(a.output) and not a.force:
        print(f"error: -o: {a.output} exists; give --force to overwrite it", file=sys.stderr)
        return 2
    try:
        r = run(
            a.file,
            truth=a.truth,
            closed_loop=a.closed_loop,
            noise=a.noise,
            seed=a.seed,
            robust=a.robust if a.open_loop else None,
        )
    except (ValueError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    doc = r.as_dict(trace=True)
    if a.output is not None:
        try:
            with open(a.output, "w" if a.force else "x", encoding="utf-8") as out:
                out.write(to_json(doc))
        except OSError as e:
            print(f"error: -o: {a.output}: {e.strerror or e}", file=sys.stderr)
            return 2
    if a.json:
        sys.stdout.write(to_json(doc))
        return 0 if r.within_tolerance else 1
    kind = "closed loop" if r.closed_loop else ("open loop, robust plan" if r.robust_plan else "open loop, nominal plan")
    truth = ", ".join(f"{k} × {r.truth[k]:g}" for k in FACTORS)
    print(f"{r.scenario_file}: {kind} in {r.simulator} at {truth}")
    err = ", ".join(f"{x:+.3f}" for x in r.error)
    t = ", ".join(f"{x:g}" for x in r.tolerance)
    verdict = "within" if r.within_tolerance else "NOT within"
    print(f"final pose [{_triple(r.final)}] (mm, mm, deg)")
    print(f"error from the goal [{err}]: {verdict} tolerance [{t}]")
    released = "within" if r.held else "NOT within"
    print(f"after the last pusher is taken away [{_triple(r.released)}]: {released} tolerance")
    if r.closed_loop:
        reasons: List[str] = [p["mode"] or p["reason"] for p in r.replans]
        print(f"replans: {len(r.replans)}" + (f" ({', '.join(reasons)})" if reasons else ""))
        estimate: Optional[dict] = r.estimate
        if estimate is not None:
            print("estimate: " + ", ".join(f"{k} × {estimate[k]:.3f}" for k in FACTORS))
        if r.gave_up:
            print(f"gave up: {r.gave_up}")
    print(f"simulated {r.sim_time_s:.2f} s ({r.trace[-1]['t']:.2f} s of pushing) in {r.wall_time_s:.1f} s")
    if a.output is not None:
        print(f"wrote {a.output}")
    return 0 if r.within_tolerance else 1


def main(argv: Optional[List[str]] = None) -> int:
    ap = _parser()
    a = ap.parse_args(argv)
    if a.closed_loop or a.open_loop:
        return _run(ap, a)
    if a.file.endswith(".toml"):
        ap.error("a scenario needs --closed-loop or --open-loop (and --truth)")
    return _replay(ap, a)


if __name__ == "__main__":
    sys.exit(main())
