"""Scenarios and plans as documents (issue 18): a scenario from and to a
dict and TOML, changed copies, and the ``Plan`` a plan returns, each
compared with what ``mcone`` does with the same document."""

import json

import numpy as np
import pytest

import motioncone
from conftest import SCENARIOS, mcone, mcone_json

T_SHAPE = SCENARIOS / "t-shape-regrasp.toml"


def test_a_dict_and_toml_round_trip_to_the_same_scenario(shipped):
    sc = motioncone.Scenario.load(shipped)
    again = motioncone.Scenario.from_dict(sc.to_dict(), str(shipped))
    assert again.to_toml() == sc.to_toml()
    assert motioncone.Scenario.from_toml(sc.to_toml(), str(shipped)).to_dict() == sc.to_dict()
    for name in sc.pushers:
        assert np.array_equal(again.cone(name).edges, sc.cone(name).edges)


def test_a_dict_is_refused_naming_the_field_as_a_file_is():
    d = motioncone.Scenario.load(T_SHAPE).to_dict()
    d["object"]["mass"] = 1e300
    with pytest.raises(ValueError, match=r"^<dict>: object\.mass: 1e300 g is out of range \[0\.001, 1000000\]$"):
        motioncone.Scenario.from_dict(d)
    del d["object"]["polygon"]
    with pytest.raises(ValueError, match=r"^part\.toml: object\.polygon: missing field `polygon`$"):
        motioncone.Scenario.from_dict(d, "part.toml")
    d = motioncone.Scenario.load(T_SHAPE).to_dict()
    d["colour"] = "red"
    with pytest.raises(ValueError, match=r"^<dict>: colour: unknown field `colour`"):
        motioncone.Scenario.from_dict(d)
    with pytest.raises(ValueError, match=r"^<dict>: expected a dict"):
        motioncone.Scenario.from_dict([1, 2])


def test_with_changes_the_grip_mass_frictions_and_pushers_as_the_file_would(tmp_path):
    sc = motioncone.Scenario.load(T_SHAPE)
    assert sc.with_(grip=10).grip == 10 and sc.grip == 25
    heavier = sc.with_(mass=124)
    assert heavier.to_dict()["object"]["mass"] == 124
    assert heavier.min_grip() == pytest.approx(2 * sc.min_grip())
    rubbed = sc.with_(frictions={"finger": 0.7, "left": 0.3})
    d = rubbed.to_dict()
    assert d["grasp"]["friction"] == 0.7
    assert [p["friction"] for p in d["pusher"]] == [0.3, 0.8, 0.8]
    top = {"name": "top", "a": [-30, 25], "b": [30, 25], "normal": [0, -1], "friction": 0.8}
    added = sc.with_(pusher=top)
    assert added.pushers == ["left", "right", "bottom", "top"]
    moved = added.with_(pusher={**top, "a": [-20, 25]})
    assert moved.pushers == added.pushers and moved.to_dict()["pusher"][3]["a"] == [-20, 25]
    # The same cones as mcone gives on the file the copy writes.
    path = tmp_path / "t-top.toml"
    path.write_text(added.to_toml())
    cli = mcone_json("cone", path)
    assert np.allclose(added.cone("top").edges, cli["pushers"][3]["edges"], atol=1e-9)


def test_with_refuses_what_a_file_refuses():
    sc = motioncone.Scenario.load(T_SHAPE)
    with pytest.raises(ValueError, match=r"object\.mass: -1 g is out of range"):
        sc.with_(mass=-1)
    with pytest.raises(ValueError, match=r"grasp\.force: 0 N is out of range"):
        sc.with_(grip=0)
    with pytest.raises(ValueError, match=r'^frictions: no pusher "nope" in .*; name "finger" or one of left, right, bottom$'):
        sc.with_(frictions={"nope": 0.5})
    with pytest.raises(ValueError, match=r"^pusher: missing field `normal`$"):
        sc.with_(pusher={"name": "x", "at": [0, 25], "friction": 0.5})
    with pytest.raises(ValueError, match=r"pusher\[3\]\.normal: must push into the object"):
        sc.with_(pusher={"name": "top", "at": [0, 25], "normal": [0, 1], "friction": 0.5})


def test_a_plan_is_a_dict_with_mcones_operations(tmp_path):
    sc = motioncone.Scenario.load(T_SHAPE)
    plan = sc.plan(seed=0, budget_ms=60_000)
    assert isinstance(plan, motioncone.Plan) and isinstance(plan, dict)
    assert repr(plan).endswith("found, 2 push(es))")
    assert plan.scenario().to_toml() == sc.to_toml()
    # to_json and load_plan give back the same document, which mcone replays.
    saved = tmp_path / "plan.json"
    saved.write_text(plan.to_json())
    assert motioncone.load_plan(saved) == plan
    cli = mcone("plan", "--replay", saved)
    assert cli.returncode == 0 and "replay: identical" in cli.stdout
    r = plan.replay()
    assert r["identical"] is True and r["first_difference"] is None
    assert r["scenario_file_unchanged"] is True and r["report"]["path"] == plan["path"]
    edited = motioncone.Plan(json.loads(plan.to_json()))
    edited["cost"] = 99.0
    r = edited.replay()
    assert r["identical"] is False and r["first_difference"]["at"] == "/cost"


def test_a_plans_trajectory_at_a_rate_and_speed_equals_mcones_csv(tmp_path):
    sc = motioncone.Scenario.load(T_SHAPE)
    plan = sc.plan(seed=0, budget_ms=60_000)
    csv = tmp_path / "robot.csv"
    out = mcone("plan", T_SHAPE, "--trajectory", csv, "--rate", "125", "--speed", "5")
    assert out.returncode == 0, out.stderr
    rows = np.loadtxt(csv, delimiter=",", skiprows=1, usecols=(0, 4, 5, 6, 7, 8, 9))
    t = plan.trajectory(rate_hz=125, speed=5)
    assert len(t["t"]) == len(rows)
    assert np.allclose(t["t"], rows[:, 0], atol=1e-6)
    assert np.allclose(t["gripper"], rows[:, 1:4], atol=1e-6)
    assert np.allclose(t["object"], rows[:, 4:7], atol=1e-6)
    assert np.allclose(np.diff(t["t"])[np.diff(t["t"]) > 0], 1 / 125, atol=0.008)
    # The default is ten rows per 1 s edge, as before.
    assert len(plan.trajectory()["t"]) == len(motioncone.trajectory(plan, samples=10)["t"])
    with pytest.raises(ValueError, match=r"^rate_hz: 0 Hz is out of range \(0, 10000\]$"):
        plan.trajectory(rate_hz=0)
    with pytest.raises(ValueError, match=r"^speed: 0 mm/s is out of range \[0\.001, 10000\]$"):
        plan.trajectory(speed=0)
    with pytest.raises(ValueError, match=r"^rate_hz: 10000 Hz over the plan's .* s is more than 1000000 rows"):
        plan.trajectory(rate_hz=10_000, speed=0.001)


def test_load_plan_says_what_mcone_says():
    with pytest.raises(ValueError, match=r"absent\.json: cannot read: No such file or directory \(os error 2\)$"):
        motioncone.load_plan("absent.json")
    cli = mcone("plan", "--replay", "absent.json", ok=False)
    assert cli.stderr.strip() == "mcone: absent.json: cannot read: No such file or directory (os error 2)"
