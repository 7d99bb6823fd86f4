"""Plans from Python as ``mcone plan`` makes and reads them: ``load_plan``,
``trajectory`` and ``Plan.replay`` refuse, in ``mcone plan --replay``'s
words, a document that is not a plan, a plan whose path no longer follows
from its twists or pushes from its path, and one whose scenario does not
hash as recorded (the core's one check, DESIGN §6.6)."""

import json

import numpy as np
import pytest

import motioncone
from conftest import SCENARIOS, mcone

T_SHAPE = SCENARIOS / "t-shape-regrasp.toml"


@pytest.fixture(scope="module")
def planned() -> dict:
    """The report of ``mcone plan t-shape-regrasp.toml --json``."""
    out = mcone("plan", T_SHAPE, "--json")
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def refusals(doc: dict, tmp_path) -> str:
    """What ``mcone plan --replay`` says of ``doc`` saved, asserting that
    ``load_plan`` says the same and that ``trajectory`` and ``Plan.replay``
    refuse the dict in the same words (named ``plan``)."""
    saved = tmp_path / "plan.json"
    saved.write_text(json.dumps(doc))
    cli = mcone("plan", "--replay", saved, ok=False)
    assert cli.returncode == 2 and cli.stdout == "", cli.stdout
    said = cli.stderr.strip().removeprefix("mcone: ")
    with pytest.raises(ValueError) as e:
        motioncone.load_plan(saved)
    assert str(e.value) == said
    as_dict = said.replace(f"{saved}: ", "plan: ", 1)
    for call in (motioncone.trajectory, lambda d: motioncone.Plan(d).replay(), motioncone.plan_scenario):
        with pytest.raises(ValueError) as e:
            call(doc)
        assert str(e.value) == as_dict
    return said


def test_a_cone_document_is_not_a_plan(tmp_path):
    cone = json.loads(mcone("cone", T_SHAPE, "--json").stdout)
    said = refusals(cone, tmp_path)
    assert said.endswith(
        ": missing field `scenario_sha256`: not a plan report (is this the output of `mcone plan --json`?)"
    )


def test_a_path_pose_shifted_by_3_mm_is_refused(planned, tmp_path):
    doc = json.loads(json.dumps(planned))
    k = len(doc["path"]) - 1
    doc["path"][k]["pose"][1] += 3.0
    said = refusals(doc, tmp_path)
    assert f": path[{k}].pose: " in said and f"does not follow from path[{k - 1}] by its twist" in said
    assert "(0 mm and 0 deg away" not in said and "3 mm and 0 deg away; the report was edited)" in said


def test_a_push_that_no_longer_follows_from_the_path_is_refused(planned, tmp_path):
    doc = json.loads(json.dumps(planned))
    doc["pushes"][0]["twists"][0][2] += 1.0
    said = refusals(doc, tmp_path)
    assert ": pushes[0].twists[0]: " in said and "but the path's push 1 has" in said


def test_a_scenario_that_does_not_hash_as_recorded_is_refused(planned, tmp_path):
    doc = json.loads(json.dumps(planned))
    doc["scenario_file"]["grasp"]["friction"] = 0.9
    said = refusals(doc, tmp_path)
    assert ": scenario_sha256: does not match the recorded scenario_file (the report was edited): " in said
    assert f"it records {planned['scenario_sha256']}, the scenario_file hashes to " in said


def test_an_untouched_plan_loads_and_replays(planned, tmp_path):
    saved = tmp_path / "plan.json"
    saved.write_text(json.dumps(planned))
    plan = motioncone.load_plan(saved)
    assert plan == planned
    r = plan.replay()
    assert r["identical"] is True and r["why"] is None
    assert r["scenario_sha256_on_disk"] == planned["scenario_sha256"]


# --- plan(start=, goal=, diagnose=, monte_carlo=) at parity with mcone plan ---


def same_plan(mine: dict, cli: dict) -> None:
    """Two plan documents equal in everything but the clock."""
    mine, cli = dict(mine), dict(cli)
    for doc in (mine, cli):
        doc.pop("time_ms")
    assert mine == cli


@pytest.mark.parametrize(
    "kwargs, flags",
    [
        ({"start": (2.0, -1.0, 5.0)}, ["--start=2,-1,5"]),
        ({"goal": [1.0, 3.0, -10.0], "diagnose": True}, ["--goal=1,3,-10", "--diagnose"]),
        ({"diagnose": True}, ["--diagnose"]),
        (
            {"monte_carlo": 40, "uncertainty": {"friction": 0.1, "mass": 0.05}},
            ["--monte-carlo", "40", "--uncertainty", "friction=0.1,mass=0.05"],
        ),
        ({"iterations": 1}, []),  # no plan: diagnosed as mcone diagnoses it
    ],
)
def test_plan_start_goal_diagnose_and_monte_carlo_equal_mcone_plan(kwargs, flags, tmp_path):
    sc = motioncone.Scenario.load(T_SHAPE)
    iterations = str(kwargs.pop("iterations", 400))
    mine = sc.plan(seed=2, iterations=int(iterations), budget_ms=600000, **kwargs)
    out = mcone("plan", T_SHAPE, "--seed", "2", "--iterations", iterations, "--budget-ms", "600000", *flags, "--json")
    cli = json.loads(out.stdout)
    same_plan(mine, cli)
    if "start" in kwargs or "goal" in kwargs:
        assert mine["task"] == {k: list(v) for k, v in kwargs.items() if k in ("start", "goal")}
        assert mine.path_array()[0].tolist() == list(kwargs.get("start", sc.start))
        # Recorded and replayed, by mcone and by Python.
        saved = tmp_path / "plan.json"
        saved.write_text(mine.to_json())
        assert mcone("plan", "--replay", saved).returncode in (0, 1)
        assert motioncone.load_plan(saved).replay()["identical"] is True
    if kwargs.get("diagnose") or not mine["found"]:
        assert "diagnosis" in mine and mine["diagnosis"]["grip"] == sc.grip
    if "monte_carlo" in kwargs:
        assert mine["monte_carlo"]["samples"] == 40


def test_start_goal_and_monte_carlo_are_refused_naming_them():
    sc = motioncone.Scenario.load(T_SHAPE)
    cli = mcone("plan", T_SHAPE, "--goal=200,0,0", ok=False).stderr.strip()
    with pytest.raises(ValueError) as e:
        sc.plan(goal=(200, 0, 0))
    assert cli == "mcone: --goal: " + str(e.value).removeprefix("goal: ")
    cli = mcone("plan", T_SHAPE, "--start=20000,0,0", ok=False).stderr.strip()
    with pytest.raises(ValueError) as e:
        sc.plan(start=(20000, 0, 0))
    assert cli == "mcone: --start: " + str(e.value).removeprefix("start: ")
    assert str(e.value).startswith("start: ") and "out of range" in str(e.value)
    with pytest.raises(ValueError, match=r"^start: expected three numbers \(X mm, Z mm, θ deg\), got shape \(2,\)$"):
        sc.plan(start=(1, 2))
    with pytest.raises(ValueError, match=r"^monte_carlo: 0 is out of range \[1, 10000000\]$"):
        sc.plan(monte_carlo=0)
    assert "--monte-carlo: 0 is out of range [1, 10000000]" in mcone("plan", T_SHAPE, "--monte-carlo", "0", ok=False).stderr


def test_path_array_is_the_paths_poses(tmp_path):
    plan = motioncone.Scenario.load(T_SHAPE).plan(seed=0, iterations=400, budget_ms=600000)
    a = plan.path_array()
    assert a.dtype == np.float64 and a.shape == (len(plan["path"]), 3)
    assert a.tolist() == [s["pose"] for s in plan["path"]]
    # The last pose is where the last push ends.
    assert a[-1].tolist() == plan["pushes"][-1]["to"]


def test_the_mujoco_replay_refuses_an_edited_plan_in_the_same_words(planned, tmp_path):
    mj = pytest.importorskip("motioncone.mujoco")
    doc = json.loads(json.dumps(planned))
    k = len(doc["path"]) - 1
    doc["path"][k]["pose"][0] -= 3.0
    saved = tmp_path / "plan.json"
    saved.write_text(json.dumps(doc))
    with pytest.raises(ValueError) as from_file:
        mj.replay(saved)
    with pytest.raises(ValueError) as from_load:
        motioncone.load_plan(saved)
    assert str(from_file.value) == str(from_load.value)
    assert f"path[{k}].pose: " in str(from_file.value)
    with pytest.raises(ValueError) as from_dict:
        mj.replay(doc)
    assert str(from_dict.value) == str(from_load.value).replace(f"{saved}: ", "plan: ", 1)
