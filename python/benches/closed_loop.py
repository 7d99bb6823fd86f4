"""The closed loop against the open-loop plans in MuJoCo (issue 27 item 4,
docs/BENCHMARKS.md "The closed loop in MuJoCo").

For every shipped task (``assets/scenarios/*.toml``): ``--draws`` truth
factors uniform in the ±30 % box (friction on the fingers' and every
pusher's, grip, mass; seed 27) plus both corners, observed with 0.05 mm /
0.05° of noise at 100 Hz. Each truth is run three ways through
``motioncone.mujoco.run``: the nominal plan at the file's values replayed
blind, the plan robust over ±30 % replayed blind (where one is found), and
the closed loop. It prints a Markdown table: the share within tolerance of
each, the share still within after the last pusher is taken away (the
fingers alone holding the goal), the replans per run and how far the final
estimate is from the truth.

    nice -n 10 python python/benches/closed_loop.py [--draws 50] [--executor process|thread|serial]
        [--workers 2] [--tasks square-offset-low-friction,…] [--json OUT.json] [--misses DIR]

The runs are independent: they go through any ``concurrent.futures``
executor (``--executor process``, the default, a process pool;
:func:`benchmark` takes any ``Executor`` — a Dask ``client.get_executor()``
or a Ray one works unchanged, since only ``executor.map`` of the picklable
top-level :func:`one` is used). Plans at the file's values are made once
per task here and sent with each job.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import json
import os
import sys
import time
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence

import numpy as np

import motioncone
from motioncone.mujoco import to_json

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "assets" / "scenarios"
BOX = {"friction": 0.3, "grip": 0.3, "mass": 0.3}
WEAK = {"friction": 0.7, "grip": 0.7, "mass": 1.3}
STRONG = {"friction": 1.3, "grip": 1.3, "mass": 0.7}
NOISE = (0.05, 0.05)


def truths(draws: int, seed: int = 27) -> List[Dict[str, float]]:
    """Both corners of ±30 %, then ``draws`` uniform draws in the box."""
    rng = np.random.default_rng(seed)
    out = [dict(WEAK), dict(STRONG)]
    for f, g, m in rng.uniform(0.7, 1.3, size=(draws, 3)):
        out.append({"friction": float(f), "grip": float(g), "mass": float(m)})
    return out


def tasks(names: Optional[Sequence[str]] = None) -> List[Path]:
    """The shipped scenarios with a task (every one today), or those named."""
    paths = sorted(SCENARIOS.glob("*.toml"))
    if names:
        by_stem = {p.stem: p for p in paths}
        unknown = [n for n in names if n not in by_stem]
        if unknown:
            raise ValueError(f"--tasks: no shipped scenario {', '.join(unknown)}; there are {', '.join(by_stem)}")
        paths = [by_stem[n] for n in names]
    return paths


def one(job: Dict[str, Any]) -> Dict[str, Any]:
    """One run (a picklable top-level function for any executor): the job's
    ``scenario`` path, ``truth``, ``mode`` (``nominal``, ``robust`` or
    ``closed``), ``plan`` (open loop) and ``seed``; returns the run file
    without its trace, plus ``mode`` and ``draw``, and the whole run file
    under ``run`` when it missed and ``keep_misses``."""
    import motioncone.mujoco as mj

    closed = job["mode"] == "closed"
    r = mj.run(
        job["scenario"],
        truth=job["truth"],
        closed_loop=closed,
        noise=tuple(job.get("noise", NOISE)),
        seed=job["seed"],
        plan=None if closed else job["plan"],
        switch_rest=job.get("switch_rest"),
    )
    out = r.as_dict(trace=False)
    out["mode"] = job["mode"]
    out["draw"] = job["draw"]
    out["task"] = Path(job["scenario"]).stem
    if job.get("keep_misses") and not r.within_tolerance:
        out["run"] = r.as_dict(trace=True)
    return out


def jobs(
    paths: Iterable[Path],
    draws: int,
    keep_misses: bool = False,
    modes: Sequence[str] = ("nominal", "robust", "closed"),
    switch_rest: Optional[float] = None,
) -> List[Dict[str, Any]]:
    """Every run of the benchmark; the open-loop plans made once per task
    (the nominal seed-0 plan, and the seed-0 plan robust over ±30 % when
    one is found)."""
    out: List[Dict[str, Any]] = []
    for path in paths:
        s = motioncone.Scenario.load(str(path))
        plans = {"nominal": dict(s.plan(seed=0, budget_ms=60_000))}
        robust = dict(s.plan(seed=0, budget_ms=60_000, robust=True, uncertainty=BOX))
        if robust.get("found"):
            plans["robust"] = robust
        for k, truth in enumerate(truths(draws)):
            for mode in modes:
                if mode != "closed" and mode not in plans:
                    continue
                out.append(
                    {
                        "scenario": str(path),
                        "truth": truth,
                        "mode": mode,
                        "plan": plans.get(mode),
                        "seed": k,
                        "draw": k,
                        "keep_misses": keep_misses,
                        "switch_rest": switch_rest,
                    }
                )
    return out


def benchmark(
    executor: cf.Executor, job_list: Sequence[Dict[str, Any]], progress: bool = False
) -> List[Dict[str, Any]]:
    """Every job's result, in order, through ``executor.map``; with
    ``progress`` a line on stderr every 50 results."""
    out: List[Dict[str, Any]] = []
    for r in executor.map(one, job_list):
        out.append(r)
        if progress and (len(out) % 50 == 0 or len(out) == len(job_list)):
            print(f"{len(out)}/{len(job_list)} runs", file=sys.stderr, flush=True)
    return out


def _share(xs: List[bool]) -> str:
    if not xs:
        return "—"
    n = sum(xs)
    return f"{n}/{len(xs)}" + ("" if n == len(xs) else f" ({100 * n / len(xs):.0f} %)")


def table(results: Sequence[Dict[str, Any]], modes: Sequence[str] = ("nominal", "robust", "closed")) -> str:
    """The Markdown table of the results, one row per task: per mode the
    runs within tolerance and, after the "/", those still within once the
    last pusher is taken away (``held``)."""
    lines = [
        "| task | runs | open loop, nominal: within / held | open loop, robust: within / held "
        "| closed loop: within / held | replans per run (mean, max) | mean \\|f̂ − f\\| "
        "| mean \\|ĝ/m̂ − g/m\\| | s per closed-loop run |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]

    def both(rs: List[Dict[str, Any]], absent: str = "not run") -> str:
        if not rs:
            return absent
        return f"{_share([r['within_tolerance'] for r in rs])} / {sum(r['held'] for r in rs)}"

    for task in sorted({r["task"] for r in results}):
        rs = [r for r in results if r["task"] == task]
        by = {m: [r for r in rs if r["mode"] == m] for m in ("nominal", "robust", "closed")}
        closed = by["closed"]
        replans = [len(r["replans"]) for r in closed] or [0]
        ef = [abs(r["estimate"]["friction"] - r["truth"]["friction"]) for r in closed if r["estimate"]]
        eg = [
            abs(r["estimate"]["grip"] / r["estimate"]["mass"] - r["truth"]["grip"] / r["truth"]["mass"])
            for r in closed
            if r["estimate"]
        ]
        wall = [r["wall_time_s"] for r in closed] or [float("nan")]
        lines.append(
            f"| {task} | {len(closed)} | {both(by['nominal'])} | {both(by['robust'], 'no robust plan' if 'robust' in modes else 'not run')} | {both(closed)} "
            f"| {np.mean(replans):.1f}, {max(replans)} | {np.mean(ef):.3f} | {np.mean(eg):.3f} | {np.mean(wall):.2f} |"
        )
    return "\n".join(lines)


def _executor(kind: str, workers: int) -> cf.Executor:
    if kind == "process":
        return cf.ProcessPoolExecutor(max_workers=workers)
    if kind == "thread":
        return cf.ThreadPoolExecutor(max_workers=workers)
    return _Serial()


class _Serial(cf.Executor):
    """Runs each job in this process when submitted (for profiling)."""

    def submit(self, fn, /, *args, **kwargs):  # type: ignore[no-untyped-def]
        f: cf.Future = cf.Future()
        try:
            f.set_result(fn(*args, **kwargs))
        except BaseException as e:  # noqa: BLE001 - handed to the caller
            f.set_exception(e)
        return f


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="python python/benches/closed_loop.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("--draws", type=int, default=50, help="uniform draws per task besides the two corners (default 50)")
    ap.add_argument("--executor", choices=("process", "thread", "serial"), default="process")
    ap.add_argument("--workers", type=int, default=2, help="pool size (default 2)")
    ap.add_argument("--tasks", help="comma-separated scenario stems (default: every shipped task)")
    ap.add_argument("--json", help="write every run's result (no traces) here")
    ap.add_argument("--misses", help="write the run file of every miss into this directory")
    ap.add_argument("--modes", default="nominal,robust,closed", help="which of nominal,robust,closed to run")
    ap.add_argument(
        "--switch-rest", type=float, help="seconds the object rests in the fingers alone at a switch of pushers (default 0.1; 0: a hand-over)"
    )
    a = ap.parse_args(argv)
    if a.draws < 0 or a.workers < 1:
        ap.error("argument --draws/--workers: must be ≥ 0 and ≥ 1")
    try:
        paths = tasks(a.tasks.split(",") if a.tasks else None)
    except ValueError as e:
        ap.error(str(e))
    t0 = time.perf_counter()
    modes = a.modes.split(",")
    if not set(modes) <= {"nominal", "robust", "closed"}:
        ap.error(f"argument --modes: {a.modes}: give some of nominal,robust,closed")
    job_list = jobs(paths, a.draws, keep_misses=a.misses is not None, modes=modes, switch_rest=a.switch_rest)
    with _executor(a.executor, a.workers) as ex:
        results = benchmark(ex, job_list, progress=True)
    wall = time.perf_counter() - t0
    if a.json:
        Path(a.json).write_text(json.dumps([{k: v for k, v in r.items() if k != "run"} for r in results], indent=1))
    if a.misses:
        os.makedirs(a.misses, exist_ok=True)
        for r in results:
            if "run" in r:
                name = f"{r['task']}-{r['mode']}-draw{r['draw']}.json"
                Path(a.misses, name).write_text(to_json(r.pop("run")))
    print(table(results, modes))
    print(f"\n{len(results)} runs in {wall:.0f} s ({a.executor}, {a.workers} workers)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
