"""The closed loop in MuJoCo (`motioncone.mujoco.run`, issue 27 items 3, 4
and 6; DESIGN §4.1 "The MuJoCo loop").

On the low-friction square (the task the open-loop plan misses most):
with the truth at the file's values and no noise the controller never
replans and follows the open-loop plan; at the weak corner of ±30 %
(friction × 0.7, grip × 0.7, mass × 1.3) the blind plan misses and the
closed loop reaches the goal, its pushes slip (told by the slip rate at the
pusher) and its estimate moves toward the truth. The run file has the shape
of RUN-FORMAT (the shipped fixture too), the command line exits 0/1/2 by
the verdict and names a bad argument, and the benchmark's runs go through a
process pool with the same results as in this process.
"""

import importlib.util
import json
import math
import subprocess
import sys
from concurrent.futures import ProcessPoolExecutor
from functools import lru_cache

import numpy as np
import pytest

import motioncone
from conftest import ROOT, SCENARIOS

mj = pytest.importorskip("motioncone.mujoco", exc_type=ImportError)
from motioncone.mujoco.__main__ import main  # noqa: E402

SQUARE = SCENARIOS / "square-offset-low-friction.toml"
SQUARE_ARG = str(SQUARE.relative_to(ROOT))
WEAK = {"friction": 0.7, "grip": 0.7, "mass": 1.3}
FIXTURE = ROOT / "tests" / "fixtures" / "runs" / "square-low-weak-corner.json"


@lru_cache(maxsize=None)
def square(closed: bool, weak: bool, noise: tuple = (0.05, 0.05)) -> "mj.Run":
    """One run of the low-friction square (cached for the module: each is
    1–2 s)."""
    return mj.run(SQUARE, truth=WEAK if weak else None, closed_loop=closed, noise=noise, seed=0)


def test_at_the_files_values_without_noise_it_follows_the_open_loop_plan():
    closed = square(True, False, (0.0, 0.0))
    blind = square(False, False, (0.0, 0.0))
    assert closed.replans == [] and closed.gave_up is None
    assert closed.within_tolerance and blind.within_tolerance
    # Its plan is the open-loop plan (seed 0; no robust plan exists here).
    plan = motioncone.Scenario.load(SQUARE).plan(seed=0, budget_ms=60_000)
    assert np.allclose(closed.planned, [st["pose"] for st in plan["path"]], atol=1e-9)
    assert np.allclose(blind.planned, closed.planned, atol=1e-9)
    # The object goes where the plan says (MuJoCo's soft contacts: µm) and
    # where the blind replay of that plan takes it, row by row.
    dev = np.array([np.subtract(r["true"], r["planned"]) for r in closed.trace if r["planned"]])
    assert np.abs(dev).max(axis=0) == pytest.approx([0, 0, 0], abs=0.02)
    theirs = {r["t"]: r["true"] for r in blind.trace}
    pairs = [(r["true"], theirs[r["t"]]) for r in closed.trace if r["t"] in theirs]
    assert len(pairs) == len(closed.trace) == len(blind.trace)
    assert np.abs(np.subtract(*zip(*pairs))).max() < 0.01
    # Every push sticks: the contact points creep at most µm per second.
    assert max(r["slip_mm_s"] for r in closed.trace) < 0.1


def test_at_the_weak_corner_the_blind_plan_misses_and_the_closed_loop_reaches_the_goal():
    blind, closed = square(False, True), square(True, True)
    assert not blind.within_tolerance
    # Off by millimetres, not by a rounding: the object fell in the fingers.
    assert max(abs(e) / t for e, t in zip(blind.error, blind.tolerance)) > 4
    assert closed.within_tolerance and closed.gave_up is None
    assert len(closed.replans) >= 1
    # The plan that ends it was found; on the way a replan from a pose the
    # object had turned 8.6° to may follow the path to its closest node
    # (DESIGN §4.1), since pushers switch only where the fingers hold.
    assert closed.replans[-1]["found"]
    # The goal's grasp cannot hold the object at this truth (the core says
    # so): let go, it turns in the fingers, which `held` reports.
    truth = mj.scaled(motioncone.Scenario.load(SQUARE), WEAK)
    assert not truth.support(pose=truth.goal)["holds"]
    assert not closed.held


def test_the_estimate_moves_toward_the_truth_on_pushes_that_slip():
    run = square(True, True)
    # The first push slips along the pusher at mm/s (a sticking push
    # creeps µm/s, see above).
    slipping = [r for r in run.trace if r["slip_mm_s"] > 1.0]
    assert len(slipping) >= 5
    first, last = run.trace[0]["estimate"], run.estimate
    assert first == pytest.approx({"friction": 1.0, "grip": 1.0, "mass": 1.0})
    assert abs(last["friction"] - 0.7) < 0.1
    ratio = WEAK["grip"] / WEAK["mass"]
    assert abs(last["grip"] / last["mass"] - ratio) < 0.5 * abs(1.0 - ratio)


def check_run_file(doc: dict) -> None:
    """What the viewer's reader demands of a run file (RUN-FORMAT.md)."""
    keys = {
        "kind", "version", "scenario_file", "scenario_hash", "simulator", "closed_loop", "truth",
        "noise", "seed", "rate_hz", "units", "start", "goal", "tolerance", "planned", "final",
        "within_tolerance", "replans", "trace",
    }
    assert keys <= set(doc)
    assert doc["kind"] == "motioncone.run" and doc["version"] == 1
    assert doc["units"] == {"t": "s", "pose": "mm, mm, deg", "twist": "mm/s, mm/s, deg/s"}
    assert set(doc["truth"]) == {"friction", "grip", "mass"} and set(doc["noise"]) == {"mm", "deg"}
    assert len(doc["scenario_hash"]) == 64 and doc["simulator"].startswith("mujoco ")

    def finite(x, where):
        if isinstance(x, bool) or x is None or isinstance(x, str):
            return
        if isinstance(x, (int, float)):
            assert math.isfinite(x), where
        elif isinstance(x, dict):
            for k, v in x.items():
                finite(v, f"{where}.{k}")
        else:
            for i, v in enumerate(x):
                finite(v, f"{where}[{i}]")

    finite(doc, "run")
    for name in ("start", "goal", "tolerance", "final"):
        assert len(doc[name]) == 3
    assert doc["planned"] and all(len(p) == 3 for p in doc["planned"])
    row_keys = {"t", "observed", "true", "planned", "pusher", "twist", "replan", "estimate"}
    assert doc["trace"]
    for row in doc["trace"]:
        assert row_keys <= set(row)
        assert len(row["observed"]) == 3 and len(row["true"]) == 3
        if doc["closed_loop"]:
            assert set(row["estimate"]) == {"friction", "grip", "mass"}
        else:
            assert row["estimate"] is None and not row["replan"]
    ts = [r["t"] for r in doc["trace"]]
    assert ts == sorted(ts)
    assert [r["t"] for r in doc["replans"]] == sorted(r["t"] for r in doc["replans"])
    for r in doc["replans"]:
        assert r["reason"] in ("deviation", "outcome", "short")
        assert (r["mode"] is not None) == (r["reason"] == "outcome")
        assert r["path"] and r["path"][0] == pytest.approx(r["from"])
    # A row says it replanned exactly when a replan happened at its time.
    assert sorted(r["t"] for r in doc["trace"] if r["replan"]) == [r["t"] for r in doc["replans"]]
    assert doc["trace"][-1]["pusher"] is None and doc["trace"][-1]["twist"] is None


def test_the_run_file_has_the_agreed_shape():
    for run in (square(True, True), square(False, True)):
        doc = json.loads(mj.to_json(run.as_dict(trace=True)))
        check_run_file(doc)
        assert doc["scenario_hash"] == motioncone.Scenario.load(SQUARE).sha256
        assert doc["truth"] == WEAK and doc["noise"] == {"mm": 0.05, "deg": 0.05}
        assert doc["final"] == pytest.approx(list(run.final))
        assert run.as_dict(trace=False)["trace"] == []
    doc = square(True, True).as_dict()
    # Observed is the true pose plus noise of the stated size.
    noise = np.array([np.subtract(r["observed"], r["true"]) for r in doc["trace"]])
    assert noise.std(axis=0) == pytest.approx([0.05, 0.05, 0.05], rel=0.3)
    with pytest.raises(ValueError):
        mj.to_json({"x": float("nan")})


def test_the_shipped_fixture_is_a_weak_corner_run_with_a_replan():
    doc = json.loads(FIXTURE.read_text())
    check_run_file(doc)
    assert doc["scenario_file"] == SQUARE_ARG and doc["closed_loop"]
    assert doc["truth"] == WEAK and len(doc["replans"]) >= 1
    assert doc["scenario_hash"] == motioncone.Scenario.load(SQUARE).sha256
    assert len(doc["trace"]) <= 2000


def test_bad_arguments_are_refused_by_name():
    with pytest.raises(ValueError, match=r"^truth: unknown factor 'frction'"):
        mj.run(SQUARE, truth={"frction": 0.7})
    with pytest.raises(ValueError, match=r"^truth: grip: -1 must be"):
        mj.run(SQUARE, truth={"grip": -1})
    with pytest.raises(ValueError, match=r"^noise: "):
        mj.run(SQUARE, noise=(-0.1, 0.0))
    with pytest.raises(ValueError, match=r"^seed: "):
        mj.run(SQUARE, seed=-1)
    with pytest.raises(ValueError, match=r"^switch_rest: -1 s must be non-negative"):
        mj.run(SQUARE, switch_rest=-1)
    with pytest.raises(ValueError, match=r"no robust plan found"):
        mj.run(SQUARE, closed_loop=False, robust=True, iterations=200)


def cli(capsys, *argv):
    """``python -m motioncone.mujoco ARGV`` in this process: exit code, out, err."""
    try:
        code = main([str(a) for a in argv])
    except SystemExit as e:  # argparse's refusals
        code = e.code
    out = capsys.readouterr()
    return code, out.out, out.err


def test_the_command_line_exits_by_the_verdict_and_names_bad_arguments(capsys, tmp_path):
    weak = "--truth=friction=0.7,grip=0.7,mass=1.3"
    out = tmp_path / "run.json"
    code, text, _ = cli(capsys, SQUARE, "--closed-loop", weak, "--noise", "0.05,0.05", "--seed", "0", "-o", out)
    assert code == 0
    assert "final pose [" in text and ": within tolerance [1, 0.25, 2]" in text and f"wrote {out}" in text
    check_run_file(json.loads(out.read_text()))
    # The team's rule: never over an existing file without --force.
    before = out.read_text()
    code, _, err = cli(capsys, SQUARE, "--closed-loop", weak, "-o", out)
    assert code == 2 and "-o: " in err and "exists; give --force" in err
    assert out.read_text() == before
    code, text, _ = cli(capsys, SQUARE, "--open-loop", weak)
    assert code == 1 and "NOT within tolerance" in text
    # --json prints the run file itself, and the exit code is the verdict's.
    code, text, _ = cli(capsys, SQUARE, "--open-loop", weak, "--json")
    assert code == 1
    doc = json.loads(text)
    check_run_file(doc)
    assert not doc["closed_loop"] and not doc["within_tolerance"]
    for argv, named in [
        ((SQUARE, "--closed-loop", "--truth", "friction=x"), "argument --truth: friction=x: not a number"),
        ((SQUARE, "--closed-loop", "--truth", "mu=0.7"), "argument --truth: 'mu=0.7': give friction=F"),
        ((SQUARE, "--closed-loop", "--truth", "grip=0"), "argument --truth: grip=0: a factor must be"),
        ((SQUARE, "--closed-loop"), "argument --truth: required"),
        ((SQUARE, "--closed-loop", weak, "--noise", "0.05"), "argument --noise: '0.05': give MM,DEG"),
        ((SQUARE, "--closed-loop", weak, "--seed", "-2"), "argument --seed: -2: must be ≥ 0"),
        ((SQUARE, "--closed-loop", "--open-loop", weak), "not allowed with argument"),
        ((SQUARE, "--closed-loop", "--robust", weak), "argument --robust: only with --open-loop"),
        ((SQUARE,), "a scenario needs --closed-loop or --open-loop"),
        ((tmp_path / "absent.toml", "--closed-loop", weak), "absent.toml: cannot read"),
    ]:
        code, text, err = cli(capsys, *argv)
        assert code == 2 and named in err, (argv, err)
        assert "Traceback" not in err and text == ""


def test_the_module_runs_as_a_program():
    # The real entry point, once: exit 1 and the verdict on stdout.
    p = subprocess.run(
        [sys.executable, "-m", "motioncone.mujoco", SQUARE_ARG, "--open-loop", "--truth", "friction=0.7,grip=0.7,mass=1.3"],
        cwd=ROOT, capture_output=True, text=True, timeout=120,
    )
    assert p.returncode == 1, p.stderr
    assert "open loop, nominal plan in mujoco" in p.stdout and "NOT within tolerance" in p.stdout


def _bench():
    spec = importlib.util.spec_from_file_location("closed_loop_bench", ROOT / "python" / "benches" / "closed_loop.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["closed_loop_bench"] = module  # picklable by name in the pool's workers
    spec.loader.exec_module(module)
    return module


def test_the_benchmark_runs_through_a_process_pool():
    bench = _bench()
    jobs = bench.jobs(bench.tasks(["rect-validation"]), draws=0)
    # Both corners; its nominal and robust plans both exist.
    assert [j["mode"] for j in jobs] == ["nominal", "robust", "closed"] * 2
    with ProcessPoolExecutor(max_workers=2) as pool:
        pooled = bench.benchmark(pool, jobs)
    serial = [bench.one(j) for j in jobs]
    strip = ("wall_time_s",)
    assert [{k: v for k, v in r.items() if k not in strip} for r in pooled] == [
        {k: v for k, v in r.items() if k not in strip} for r in serial
    ]
    assert all(r["within_tolerance"] for r in pooled)
    table = bench.table(pooled)
    assert "| rect-validation | 2 | 2/2 / 2 | 2/2 / 2 | 2/2 / 2 | 0.0, 0 |" in table
