"""The NumPy API: ``sticks``, ``certain``, ``outcomes``, ``grip_interval``,
``min_grip`` and ``support`` take arrays of twists, poses and grips that
broadcast as NumPy broadcasts (twists and poses over all but their last
axis of 3), return arrays of the broadcast shape, and give scalars for
scalars. Every cell equals the scalar call, and the scalar calls equal
``mcone check --json`` at the same pose and grip."""

import math

import numpy as np
import pytest

import motioncone
from conftest import SCENARIOS, mcone_json
from test_motioncone import grid_twists, write_twists

RECT = SCENARIOS / "rect-regrasp.toml"
T_SHAPE = SCENARIOS / "t-shape-regrasp.toml"

# Poses on which rect-regrasp's finger patch stays on the object, and grips
# from below the hold to well above it.
POSES = np.array([[0.0, 0.0, 0.0], [-5.0, 2.0, 10.0], [3.0, -4.0, -25.0]])
GRIPS = np.array([0.8, 2.0, 12.5, 45.0])


def interval_row(doc_interval):
    """`mcone check --json`'s grip interval as a row of grip_interval's array."""
    if doc_interval is None:
        return [math.nan, math.nan]
    lo, hi = doc_interval
    return [lo, math.inf if hi is None else hi]


def test_a_sweep_over_poses_and_grips_equals_mcone_check_at_each(tmp_path):
    sc = motioncone.Scenario.load(RECT)
    twists = grid_twists(seed=11, n=60)
    file = write_twists(tmp_path / "t.txt", twists)
    n = len(twists)
    # twists (n, 1, 1, 3) × poses (3, 1, 3) × grips (4,) → (n, 3, 4).
    t, p, g = twists[:, None, None, :], POSES[:, None, :], GRIPS
    got = {}
    for pusher in sc.pushers:
        sticks = sc.sticks(pusher, t, pose=p, grip=g)
        certain = sc.certain(pusher, t, pose=p, grip=g)
        outcomes = sc.outcomes(pusher, t, pose=p, grip=g)
        assert sticks.shape == certain.shape == (n, 3, 4) and sticks.dtype == np.bool_
        assert len(outcomes) == n and len(outcomes[0]) == 3 and len(outcomes[0][0]) == 4
        intervals = sc.grip_interval(pusher, twists[:, None, :], pose=POSES)
        assert intervals.shape == (n, 3, 2) and intervals.dtype == np.float64
        got[pusher] = sticks, certain, outcomes, intervals
    for j, pose in enumerate(POSES):
        arg = "--pose=" + ",".join(map(repr, pose.tolist()))
        for k, grip in enumerate(GRIPS.tolist()):
            doc = mcone_json("check", RECT, arg, f"--grip={grip!r}", "--twists", file)
            for q in doc["pushers"]:
                sticks, certain, outcomes, intervals = got[q["name"]]
                results = q["results"]
                assert sticks[:, j, k].tolist() == [r["sticks"] for r in results]
                assert certain[:, j, k].tolist() == [r["certain"] for r in results]
                assert [o[j][k] for o in outcomes] == [r["outcomes"] for r in results]
        # grip_interval takes no grip: it is worked out from the file's.
        for q in mcone_json("check", RECT, arg, "--twists", file)["pushers"]:
            np.testing.assert_array_equal(
                got[q["name"]][3][:, j, :], [interval_row(r["grip_interval"]) for r in q["results"]]
            )
    # The sweep crosses the cone and the hold: both verdicts occur.
    all_sticks = sc.sticks("bottom", t, pose=p, grip=g)
    assert all_sticks.any() and not all_sticks.all()


def test_every_cell_is_the_scalar_call():
    sc = motioncone.Scenario.load(T_SHAPE)
    twists = grid_twists(seed=5, n=30)
    poses = np.array([[0.0, 0.0, 0.0], [2.0, 1.0, 5.0]])
    grips = np.array([[3.0], [20.0]])  # (2, 1): broadcast against poses (2,) → (2, 2)
    t = twists[:, None, None, :]
    got = sc.sticks("left", t, pose=poses, grip=grips)
    got_certain = sc.certain("left", t, pose=poses, grip=grips)
    got_outcomes = sc.outcomes("left", t, pose=poses, grip=grips)
    assert got.shape == (len(twists), 2, 2)
    for i, tw in enumerate(twists):
        for a in range(2):
            for b in range(2):
                pose, grip = tuple(poses[b]), float(grips[a, 0])
                assert got[i, a, b] == sc.sticks("left", tuple(tw), pose=pose, grip=grip)
                assert got_certain[i, a, b] == sc.certain("left", tuple(tw), pose=pose, grip=grip)
                assert got_outcomes[i][a][b] == sc.outcomes("left", tuple(tw), pose=pose, grip=grip)
    intervals = sc.grip_interval("left", twists, pose=poses[1])
    for tw, row in zip(twists, intervals):
        one = sc.grip_interval("left", tuple(tw), pose=tuple(poses[1]))
        assert (one is None and np.isnan(row).all()) or tuple(row) == one
    assert np.isnan(intervals).any() and not np.isnan(intervals).all()
    need = sc.min_grip(poses)
    assert need.shape == (2,) and need.tolist() == [sc.min_grip(tuple(p)) for p in poses]
    support = sc.support(pose=poses, grip=grips)
    assert support["d"].shape == (2, 2, 2) and support["gravity"].shape == (2, 2, 3)
    for a in range(2):
        for b in range(2):
            one = sc.support(pose=tuple(poses[b]), grip=float(grips[a, 0]))
            for key, value in one.items():
                np.testing.assert_array_equal(support[key][a, b], value)


def test_robust_verdicts_broadcast_too(tmp_path):
    sc = motioncone.Scenario.load(T_SHAPE)
    twists = grid_twists(seed=3, n=40)
    box = {"friction": 0.2, "grip": 0.1, "mass": 0.1}
    doc = mcone_json(
        "check", T_SHAPE, "--uncertainty", "friction=0.2,grip=0.1,mass=0.1",
        "--twists", write_twists(tmp_path / "t.txt", twists),
    )
    for p in doc["pushers"]:
        got = sc.sticks(p["name"], twists[None], grip=[[sc.grip], [sc.grip]], uncertainty=box)
        assert got.shape == (2, len(twists))
        want = [r["robust_sticks"] for r in p["results"]]
        assert got[0].tolist() == want and got[1].tolist() == want
        robust = sc.grip_interval(p["name"], twists, uncertainty=box)
        np.testing.assert_array_equal(robust, [interval_row(r["robust_grip_interval"]) for r in p["results"]])


def test_scalars_stay_scalars():
    sc = motioncone.Scenario.load(RECT)
    assert sc.sticks("bottom", (0, 10, 0)) in (True, False)
    assert type(sc.sticks("bottom", (0, 10, 0), pose=(1, 1, 1), grip=5.0)) is bool
    assert type(sc.sticks("bottom", np.array([0, 10, 0]), grip=np.float64(5))) is bool
    assert type(sc.certain("bottom", (0, 10, 0))) is bool
    assert type(sc.min_grip()) is float and type(sc.min_grip((1, 1, 1))) is float
    interval = sc.grip_interval("bottom", (0, 10, 0))
    assert interval is None or (type(interval) is tuple and len(interval) == 2)
    outcomes = sc.outcomes("bottom", (0, 10, 0))
    assert isinstance(outcomes, list) and outcomes and set(outcomes[0]) == {"mode", "twist", "force"}
    support = sc.support()
    assert type(support["force"]) is float and support["d"] == tuple(support["d"]) and len(support["gravity"]) == 3
    # One twist in a batch of one is a batch, not a scalar.
    assert sc.sticks("bottom", [(0, 10, 0)]).shape == (1,)
    assert sc.sticks("bottom", (0, 10, 0), grip=[5.0]).shape == (1,)
    assert sc.min_grip([(1, 1, 1)]).shape == (1,)
    # Empty batches keep their shape.
    assert sc.sticks("bottom", np.zeros((0, 3)), pose=np.zeros((0, 3))).shape == (0,)
    assert sc.grip_interval("bottom", np.zeros((0, 2, 3))).shape == (0, 2, 2)
    assert sc.outcomes("bottom", np.zeros((2, 0, 3))) == [[], []]


def test_a_grip_that_never_sticks_gives_nan_and_none():
    sc = motioncone.Scenario.load(SCENARIOS / "rect-validation.toml")
    # Moving away from the left pusher sticks at no grip.
    assert sc.grip_interval("left", (-10, 0, 0)) is None
    rows = sc.grip_interval("left", [(-10, 0, 0), (10, 0, 0)])
    assert np.isnan(rows[0]).all() and not np.isnan(rows[1]).any()


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda sc: sc.sticks("left", np.ones((3, 3)), pose=np.zeros((2, 3))),
         "twists, pose: the shapes (3, 3), (2, 3) do not broadcast"),
        (lambda sc: sc.sticks("left", np.ones((3, 3)), grip=[1.0, 2.0]),
         "twists, grip: the shapes (3, 3), (2,) do not broadcast"),
        (lambda sc: sc.sticks("left", (1, 0, 0), pose=[[0, 0, 0], [0, 0, 9000]]),
         "pose: row 1: θ = 9000 deg is out of range [-360, 360]"),
        (lambda sc: sc.sticks("left", (1, 0, 0), pose=[[[0, 0, 0], [39, 0, 0]]]),
         "pose: at [0, 1]: the finger patch is not wholly on the object at [39, 0, 0] (mm, mm, deg)"),
        (lambda sc: sc.sticks("left", (1, 0, 0), grip=[[5, 6], [7, -1]]),
         "grip: at [1, 1]: -1 N is out of range [0.001, 100000]"),
        (lambda sc: sc.grip_interval("left", [[1, 0, 0], [0, 0, 0]]),
         "twist: row 1: [0, 0, 0] is the zero twist; it has no direction to test"),
        (lambda sc: sc.outcomes("left", np.zeros((2, 2, 3))),
         "twists: at [0, 0]: [0, 0, 0] is the zero twist; it has no direction to test"),
        (lambda sc: sc.min_grip(np.zeros((2, 2))),
         "pose: expected an n×3 array (or any shape ending in 3) of (X mm, Z mm, θ deg), or one of 3, got shape (2, 2)"),
    ],
)
def test_shapes_and_elements_are_refused_naming_them(call, message):
    sc = motioncone.Scenario.load(SCENARIOS / "rect-validation.toml")
    with pytest.raises(ValueError) as e:
        call(sc)
    assert str(e.value).startswith(message), str(e.value)


# --- NumPy values in documents, and arguments named when they are not numbers ---


def test_from_dict_takes_numpy_arrays_and_scalars():
    sc = motioncone.Scenario.load(RECT)
    plain = sc.to_dict()
    with_numpy = sc.to_dict()
    obj = with_numpy["object"]
    obj["polygon"] = np.array(obj["polygon"], dtype=np.float32).astype(np.float64)
    obj["mass"] = np.float64(obj["mass"])
    with_numpy["grasp"]["friction"] = np.float32(0.5).item() * np.float64(1)
    with_numpy["pusher"][0]["a"] = np.array(with_numpy["pusher"][0]["a"])
    with_numpy["task"]["goal"] = tuple(np.array(with_numpy["task"]["goal"]))
    a = motioncone.Scenario.from_dict(plain)
    b = motioncone.Scenario.from_dict(with_numpy)
    assert a.to_toml() == b.to_toml()
    # A NumPy int and bool are numbers too; a 0-d array is its number.
    with_numpy["object"]["mass"] = np.array(obj["mass"])
    assert motioncone.Scenario.from_dict(with_numpy).to_toml() == a.to_toml()


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda d: d["object"].update(mass=float("nan")), "<dict>: object.mass: NaN is not a finite number"),
        (lambda d: d["object"].update(mass={1, 2}), "<dict>: object.mass: a set is not a number, string, list or dict"),
        (lambda d: d["pusher"][1].update(a=np.array([object(), 1])), "<dict>: pusher[1].a[0]: a object is not a number"),
    ],
)
def test_from_dict_names_a_value_it_cannot_read(edit, message):
    d = motioncone.Scenario.load(RECT).to_dict()
    edit(d)
    with pytest.raises(ValueError) as e:
        motioncone.Scenario.from_dict(d)
    assert str(e.value).startswith(message), str(e.value)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda sc: sc.sticks("left", ("a", 0, 0)), "twists"),
        (lambda sc: sc.sticks("left", (1, 0, 0), pose=("a", 0, 0)), "pose"),
        (lambda sc: sc.sticks("left", (1, 0, 0), grip="a"), "grip"),
        (lambda sc: sc.grip_interval("left", ("a", 0, 0)), "twist"),
        (lambda sc: sc.cone("left", pose=("a", 0, 0)), "pose"),
        (lambda sc: sc.cone("left", grip="a"), "grip"),
        (lambda sc: sc.cone("left").sticks([[1, 0, 0], [1, 0]]), "twists"),
        (lambda sc: sc.with_(grip="a"), "grip"),
        (lambda sc: sc.with_(mass="a"), "mass"),
        (lambda sc: sc.with_(frictions={"finger": "a"}), "frictions: finger"),
        (lambda sc: sc.sticks("left", (1, 0, 0), uncertainty={"grip": "a"}), "uncertainty: grip"),
        (lambda sc: sc.plan(cost_threshold="a"), "cost_threshold"),
        (lambda sc: sc.plan(start=("a", 0, 0)), "start"),
        (lambda sc: sc.validate(pose=(1, 2)), "pose"),
        (lambda sc: sc.min_grip(pose="a"), "pose"),
    ],
)
def test_an_argument_that_is_not_numbers_is_refused_naming_it(call, name):
    sc = motioncone.Scenario.load(SCENARIOS / "rect-validation.toml")
    with pytest.raises(ValueError) as e:
        call(sc)
    assert str(e.value).startswith(f"{name}: expected "), str(e.value)
    assert "could not convert" not in str(e.value) and "must be real number" not in str(e.value)


def test_a_trajectory_rate_that_is_not_a_number_is_named():
    plan = motioncone.Scenario.load(T_SHAPE).plan(seed=0, iterations=300, budget_ms=600000)
    with pytest.raises(ValueError, match=r"^rate_hz: expected a number \(rows per second\), got 'fast'$"):
        plan.trajectory(rate_hz="fast")
    with pytest.raises(ValueError, match=r"^speed: expected a number \(mm/s\), got "):
        plan.trajectory(speed=[1, 2])


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda sc: sc.plan(seed="a"), "seed: expected a whole number, got 'a'"),
        (lambda sc: sc.plan(iterations=2.0), "iterations: expected a whole number, got 2.0"),
        (lambda sc: sc.plan(monte_carlo=[5]), "monte_carlo: expected a whole number, got [5]"),
        (lambda sc: sc.validate(pushes=1.5), "pushes: expected a whole number, got 1.5"),
        (lambda sc: sc.validate(refine=[1, "x"]), "refine: expected a whole number, got 'x'"),
        (lambda sc: sc.cone("left").curved("many"), "samples: expected a whole number, got 'many'"),
        (lambda sc: sc.robust_curved("left", {"friction": 0.1}, samples=None), "samples: expected a whole number, got None"),
    ],
)
def test_a_count_that_is_not_a_whole_number_is_refused_naming_it(call, message):
    sc = motioncone.Scenario.load(SCENARIOS / "rect-validation.toml")
    with pytest.raises(ValueError) as e:
        call(sc)
    assert str(e.value) == message
    # NumPy integers are whole numbers.
    assert sc.cone("left").curved(np.int64(3)).shape == (4 * 3, 3)


def test_a_table_scenario_refuses_any_grip_once_and_broadcasts_without_one():
    d = motioncone.Scenario.load(SCENARIOS / "rect-validation.toml").to_dict()
    d["gravity"] = {"plane": "horizontal", "g": 9.81}
    d["grasp"]["force"] = d["grasp"]["fingers"] = None
    sc = motioncone.Scenario.from_dict(d)
    said = "grip: this scenario pushes on a table, whose normal force is the object's weight"
    for grip in (5.0, [5.0, 6.0], np.ones((2, 2))):
        with pytest.raises(ValueError) as e:
            sc.sticks("left", (1, 0, 0), grip=grip)
        assert str(e.value) == said
    got = sc.sticks("left", grid_twists(n=20)[:, None, :], pose=[[0, 0, 0], [1, 1, 1]])
    assert got.shape == (len(grid_twists(n=20)), 2)
