"""Plans replayed in MuJoCo (`motioncone.mujoco`, the `[mujoco]` extra), and
the trajectory binding it drives the gripper with.

Every shipped scenario has a task; its seed-0 plan (the document `mcone
plan --json` prints) must end within the task's tolerance when replayed in
the physics engine at the plan's grip, with the finger patch on the object
and the pushers sticking. At a grip at which the core's exact stick test
says the plan's pushes slip, the same plan must miss. `motioncone.trajectory`
must give the waypoints `mcone plan --replay … --trajectory` writes.
"""

import csv
import json
import math
from functools import lru_cache

import numpy as np
import pytest

import motioncone
from conftest import SHIPPED, mcone, mcone_json

# Skipped without MuJoCo: `motioncone.mujoco` raises a plain ImportError (with
# the install hint) when `mujoco` is missing, which importorskip only treats
# as "skip" when told to.
mj = pytest.importorskip("motioncone.mujoco", exc_type=ImportError)

IDS = [p.stem for p in SHIPPED]


@lru_cache(maxsize=None)
def plan_of(stem: str) -> str:
    """The seed-0 plan of a shipped scenario, as JSON text (cached: one
    planning run per scenario for the whole module). `mcone plan`'s
    settings but a 60 s clock, so a loaded machine cannot cut the search
    short: the plan is then the same on every machine (the low-friction
    square takes about 0.6 s)."""
    sc = motioncone.Scenario.load(str([p for p in SHIPPED if p.stem == stem][0]))
    return json.dumps(sc.plan(seed=0, budget_ms=60_000))


def doc_of(stem: str) -> dict:
    return json.loads(plan_of(stem))


@lru_cache(maxsize=None)
def nominal(stem: str) -> "mj.Replay":
    return mj.replay(doc_of(stem))


def check_points(doc: dict):
    """Where the planner tests each edge (DESIGN §4 step 6): its start, end
    and quarter points, with the edge's pusher and twist."""
    tr = motioncone.trajectory(doc, samples=4)
    for e in range(1, len(doc["path"])):
        step = doc["path"][e]
        for i in np.flatnonzero((tr["t"] >= e - 1 - 1e-9) & (tr["t"] <= e + 1e-9)):
            yield step["pusher"], step["twist"], tuple(tr["object"][i])


def slipping(doc: dict, grip: float) -> tuple:
    """(check points the exact stick test says slip at `grip`, all of them)."""
    sc = motioncone.plan_scenario(doc)
    pts = list(check_points(doc))
    n = sum(not sc.sticks(p, v, pose=q, grip=grip) for p, v, q in pts)
    return n, len(pts)


def slipping_grip(doc: dict) -> float:
    """A grip at which the model says the plan slips: 0.8 × the largest grip
    of ``g₀ · 0.9ᵏ`` (``g₀`` the plan's) at which at least half of the check
    points slip (the 0.8 keeps it clear of the threshold, where a slip is
    too slow to show in a few seconds)."""
    g0 = doc["settings"]["grip"]
    for k in range(1, 60):
        n, total = slipping(doc, g0 * 0.9**k)
        if 2 * n >= total:
            return 0.8 * g0 * 0.9**k
    raise AssertionError("no grip below the plan's makes it slip")


@pytest.mark.parametrize("stem", IDS)
def test_every_shipped_plan_ends_within_tolerance(stem):
    doc = doc_of(stem)
    assert doc["found"], f"{stem}: no plan at seed 0"
    r = nominal(stem)
    assert r.within_tolerance, (r.final, r.goal, r.tolerance)
    assert r.grasp_kept
    assert r.grip == doc["settings"]["grip"]
    # The pushes stick: every contact point stays put on its pusher.
    assert len(r.slip) == len(doc["pushes"])
    assert [s.pusher for s in r.slip] == [p["pusher"] for p in doc["pushes"]]
    assert all(s.slip_mm < 0.25 and s.separation_mm < 0.25 for s in r.slip), r.slip
    # And the simulation follows the plan's own path, not just its end.
    h = r.history
    assert h["planned"].shape == h["simulated"].shape
    err = np.abs(h["simulated"] - h["planned"])
    assert err[:, :2].max() < 1.0 and err[:, 2].max() < 2.0, err.max(axis=0)


@pytest.mark.parametrize("stem", IDS)
def test_the_same_plan_at_a_grip_that_slips_misses(stem):
    # For most shipped plans every grip that holds the object makes every
    # push stick (the model's), so this grip is below what holds it too and
    # the object also slides in the fingers; the next test is a push that
    # slips while the grasp holds.
    doc = doc_of(stem)
    grip = slipping_grip(doc)
    n, total = slipping(doc, grip)
    assert 2 * n >= total, (grip, n, total)
    r = mj.replay(doc, grip=grip)
    assert r.grip == grip
    assert not r.within_tolerance, (stem, grip, r.final, r.goal)


@pytest.mark.parametrize("factor, lands", [(0.95, False), (1.05, True)])
def test_the_simulation_tips_over_at_the_grip_the_model_says(factor, lands):
    # The validation prism's plan is one push with `left`, twist (10, 0, 0):
    # it sticks from 3.695 N per finger up (docs/python.md's grip_interval);
    # below that the top end of the line pusher lifts and the prism turns.
    # (The fingers alone hold the prism from 1.11 N at the push's start and
    # from 3.86 N at its end, 10 mm off centre.) 5 % either side of the
    # threshold MuJoCo agrees: the pusher tips during the push and the plan
    # misses, or the plan lands (measured: misses at 0.988×, lands at 1.015×).
    doc = doc_of("rect-validation")
    sc = motioncone.plan_scenario(doc)
    (step,) = doc["path"][1:]
    lo, hi = sc.grip_interval(step["pusher"], step["twist"], pose=sc.start)
    grip = factor * lo
    pts = list(check_points(doc))
    assert all(bool(sc.sticks(p, v, pose=q, grip=grip)) is lands for p, v, q in pts)
    assert (grip > max(sc.min_grip(pose=q) for _, _, q in pts)) is lands
    r = mj.replay(doc, grip=grip)
    assert r.within_tolerance is lands, (grip, r.error, r.slip)
    assert (r.slip[0].separation_mm > 0.05) is not lands, r.slip


def test_trajectory_is_what_mcone_writes(tmp_path, shipped):
    plan = tmp_path / "plan.json"
    csv_path = tmp_path / "plan.csv"
    doc = mcone_json("plan", shipped, "--budget-ms", "60000")
    plan.write_text(json.dumps(doc))
    mcone("plan", "--replay", plan, "--trajectory", csv_path)
    rows = list(csv.DictReader(csv_path.open()))
    tr = motioncone.trajectory(doc)
    assert len(rows) == len(tr["t"])
    for k, row in enumerate(rows):
        assert float(row["t_s"]) == pytest.approx(tr["t"][k], abs=1e-3)
        assert int(row["push"]) == tr["push"][k] + 1
        assert row["pusher"] == tr["pusher"][k]
        assert bool(int(row["switch"])) == tr["switch"][k]
        g = [float(row[f"gripper_{c}"]) for c in ("x_mm", "z_mm", "theta_deg")]
        o = [float(row[f"object_{c}"]) for c in ("x_mm", "z_mm", "theta_deg")]
        assert g == pytest.approx(list(tr["gripper"][k]), abs=2e-6)
        assert o == pytest.approx(list(tr["object"][k]), abs=2e-6)
    # The document's per-push gripper poses are the same waypoints, one per edge.
    coarse = motioncone.trajectory(doc, samples=1)
    for k, push in enumerate(doc["pushes"]):
        mine = coarse["gripper"][coarse["push"] == k]
        assert np.allclose(mine, [w[1:] for w in push["gripper"]], atol=1e-9)


def test_plan_scenario_is_the_recorded_one():
    doc = doc_of("t-shape-regrasp")
    sc = motioncone.plan_scenario(doc)
    file = motioncone.Scenario.load(str([p for p in SHIPPED if p.stem == "t-shape-regrasp"][0]))
    assert (sc.goal, sc.tolerance, sc.pushers) == (file.goal, file.tolerance, file.pushers)


def test_a_plan_missing_a_field_names_it(tmp_path):
    doc = doc_of("t-shape-regrasp")
    for path, expected in [
        (("path",), "plan: missing field `path`"),
        (("scenario_file",), "plan: missing field `scenario_file`"),
        (("scenario_file", "object", "mass"), "plan: scenario_file.object: missing field `mass`"),
        (("path", 1, "pose"), "plan: path[1]: missing field `pose`"),
        (("settings", "grip"), "plan: settings.grip: missing"),
        (("pushes", 0, "pusher"), "plan: pushes[0]: missing field `pusher`"),
    ]:
        bad = json.loads(json.dumps(doc))
        node = bad
        for key in path[:-1]:
            node = node[key]
        del node[path[-1]]
        with pytest.raises(ValueError) as e:
            mj.replay(bad)
        assert str(e.value).startswith(expected), str(e.value)
    bad = json.loads(json.dumps(doc))
    bad["scenario_file"]["object"]["mass"] = 1
    with pytest.raises(ValueError, match="scenario_sha256: does not match"):
        motioncone.trajectory(bad)
    with pytest.raises(ValueError, match="absent.json: cannot read: "):
        mj.replay(tmp_path / "absent.json")
    (tmp_path / "x.json").write_text("[1, 2]")
    with pytest.raises(ValueError, match="not a JSON plan report"):
        mj.replay(tmp_path / "x.json")
    with pytest.raises(ValueError, match="plan: expected the dict"):
        motioncone.trajectory("plan.json")
    with pytest.raises(ValueError, match="samples: 0"):
        motioncone.trajectory(doc, samples=0)
    with pytest.raises(ValueError, match="grip: -1"):
        mj.replay(doc, grip=-1.0)


def test_the_command_line_prints_and_exits_by_the_verdict(tmp_path):
    import subprocess
    import sys

    plan = tmp_path / "plan.json"
    plan.write_text(plan_of("square-offset-high-friction"))
    run = lambda *a: subprocess.run(  # noqa: E731
        [sys.executable, "-m", "motioncone.mujoco", *map(str, a)],
        capture_output=True,
        text=True,
    )
    ok = run(plan)
    assert ok.returncode == 0, ok.stderr
    assert "within tolerance" in ok.stdout and "push 1 (left)" in ok.stdout
    out = run(plan, "--json", "--grip", 6)
    assert out.returncode == 1, out.stderr
    r = json.loads(out.stdout)
    assert r["within_tolerance"] is False and r["grip"] == 6
    assert len(r["final"]) == 3 and r["slip"][0]["pusher"] == "left"
    bad = run(tmp_path / "absent.json")
    assert bad.returncode == 2 and "absent.json: cannot read: " in bad.stderr
