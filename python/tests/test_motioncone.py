"""The bindings against the core's own numbers: every array, verdict and
document of `motioncone` is compared with what the `mcone` binary prints for
the same scenario, pose and grip (units of DESIGN §2; the mechanics of §3)."""

import math
from pathlib import Path

import numpy as np
import pytest

import motioncone
from conftest import ROOT, SCENARIOS, mcone, mcone_json

RECT = SCENARIOS / "rect-validation.toml"
T_SHAPE = SCENARIOS / "t-shape-regrasp.toml"


def grid_twists(seed: int = 0, n: int = 400) -> np.ndarray:
    """Random twists of every direction and size (mm/s, mm/s, deg/s), plus
    the axis directions, which lie on many cone boundaries."""
    rng = np.random.default_rng(seed)
    t = rng.normal(size=(n, 3)) * np.array([10.0, 10.0, 30.0])
    t *= 10.0 ** rng.uniform(-3, 3, size=(n, 1))
    axes = np.array(
        [[10, 0, 0], [-10, 0, 0], [0, 10, 0], [0, -10, 0], [0, 0, 20], [0, 0, -20], [10, 0, 20]],
        dtype=float,
    )
    return np.vstack([axes, t])


def write_twists(path: Path, twists: np.ndarray) -> Path:
    # repr() keeps every bit, so `mcone` parses the very same doubles.
    path.write_text("".join(f"{a!r}, {b!r}, {c!r}\n" for a, b, c in twists.tolist()))
    return path


# --- loading ---------------------------------------------------------------


def test_load_and_properties_match_the_file(shipped):
    sc = motioncone.Scenario.load(shipped)
    doc = mcone_json("cone", shipped)
    assert sc.pushers == [p["name"] for p in doc["pushers"]]
    assert sc.object == doc["object"]
    assert sc.start == tuple(doc["pose"])
    assert sc.grip == doc["grip_force"]
    assert sc.characteristic_length == doc["characteristic_length"]
    assert sc.min_grip() == doc["min_grip_to_hold"]
    plan = mcone_json("plan", shipped, "--iterations", "1")
    assert sc.goal == tuple(plan["goal"])
    assert sc.source == str(shipped)


def test_from_toml_equals_load():
    text = RECT.read_text()
    a = motioncone.Scenario.from_toml(text, "rect.toml")
    b = motioncone.Scenario.load(RECT)
    assert a.source == "rect.toml"
    np.testing.assert_array_equal(a.cone("left").edges, b.cone("left").edges)
    assert a.pushers == b.pushers and a.goal == b.goal


def bad_file(tmp_path: Path) -> Path:
    text = T_SHAPE.read_text().replace("normal = [-1, 0]", "normal = [0, 0]")
    path = tmp_path / "bad.toml"
    path.write_text(text)
    return path


def test_a_bad_file_raises_the_clis_message_naming_the_field(tmp_path):
    path = bad_file(tmp_path)
    with pytest.raises(ValueError) as err:
        motioncone.Scenario.load(path)
    message = str(err.value)
    assert message.startswith(f"{path}: pusher[1].normal: ")
    cli = mcone("cone", path, ok=False)
    assert cli.returncode == 2
    assert cli.stderr.strip() == f"mcone: {message}"
    with pytest.raises(ValueError, match=r"^<string>: pusher\[1\]\.normal: "):
        motioncone.Scenario.from_toml(path.read_text())


def test_syntax_errors_and_missing_files_are_value_errors(tmp_path):
    with pytest.raises(ValueError, match=r"^x\.toml: line 1, column"):
        motioncone.Scenario.from_toml("[object\n", "x.toml")
    missing = tmp_path / "missing.toml"
    with pytest.raises(ValueError, match="missing.toml: cannot read: "):
        motioncone.Scenario.load(missing)


def test_bad_arguments_are_value_errors_naming_them():
    sc = motioncone.Scenario.load(RECT)
    with pytest.raises(ValueError, match=r'^pusher: no pusher "top" in .*; it has left, right, bottom$'):
        sc.cone("top")
    with pytest.raises(ValueError, match=r"^pose: X = 20000 mm is out of range"):
        sc.cone("left", pose=(2e4, 0, 0))
    with pytest.raises(ValueError, match=r"^pose: the finger patch is not wholly on the object"):
        sc.cone("left", pose=(39, 0, 0))
    with pytest.raises(ValueError, match=r"^grip: -1 N is out of range \[0\.001, 100000\]$"):
        sc.sticks("left", [[1, 0, 0]], grip=-1)
    with pytest.raises(ValueError, match=r"^twists: expected an n×3 array"):
        sc.sticks("left", np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"^pushes: 0 is out of range"):
        sc.validate(pushes=0)


# --- cones -----------------------------------------------------------------


def test_edges_generators_and_curved_faces_equal_mcone_cone(shipped):
    sc = motioncone.Scenario.load(shipped)
    doc = mcone_json("cone", shipped, "--samples", "7")
    for p in doc["pushers"]:
        cone = sc.cone(p["name"])
        assert cone.holds == doc["holds"]
        assert cone.kind == p["kind"] and cone.friction == p["friction"]
        assert cone.facets == [tuple(f) for f in p["facets"]]
        np.testing.assert_array_equal(cone.generators, np.array(p["generators"]))
        np.testing.assert_array_equal(cone.edges, np.array(p["edges"]))
        np.testing.assert_array_equal(cone.gravity_free_edges, np.array(p["gravity_free_edges"]))
        curved = np.array([ray for face in p["curved"] for ray in face])
        np.testing.assert_array_equal(cone.curved(7), curved)


@pytest.mark.parametrize("pose,grip", [((-5.0, 2.0, 10.0), 12.5), ((3.0, -1.5, -20.0), None)])
def test_edges_at_a_pose_and_grip_equal_mcone_cone(pose, grip):
    sc = motioncone.Scenario.load(SCENARIOS / "rect-regrasp.toml")
    args = ["cone", SCENARIOS / "rect-regrasp.toml", "--pose=" + ",".join(map(repr, pose))]
    if grip is not None:
        args.append(f"--grip={grip!r}")
    doc = mcone_json(*args)
    for p in doc["pushers"]:
        cone = sc.cone(p["name"], pose=pose, grip=grip)
        np.testing.assert_array_equal(cone.edges, np.array(p["edges"]))
        assert cone.grip == doc["grip_force"]


def test_a_grip_too_weak_to_hold_gives_an_empty_cone():
    sc = motioncone.Scenario.load(RECT)
    doc = mcone_json("cone", RECT, "--grip", "1.0")
    assert doc["holds"] is False
    cone = sc.cone("left", grip=1.0)
    assert cone.holds is False
    assert cone.edges.shape == (0, 3) and cone.curved(4).shape == (0, 3)
    assert not cone.contains(grid_twists()).any()
    assert sc.min_grip() == doc["min_grip_to_hold"] > 1.0


def test_shapes_and_dtypes():
    sc = motioncone.Scenario.load(RECT)
    cone = sc.cone("left")
    for a, shape in [
        (cone.edges, (4, 3)),
        (cone.generators, (4, 3)),
        (cone.gravity_free_edges, (4, 3)),
        (cone.curved(5), (4 * 5, 3)),
    ]:
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == shape
    t = grid_twists(n=50)
    for verdicts in (sc.sticks("left", t), cone.contains(t), cone.sticks(t)):
        assert isinstance(verdicts, np.ndarray)
        assert verdicts.dtype == np.bool_ and verdicts.shape == (len(t),)
    # One twist in, one bool out; lists, ints and empty batches are fine.
    assert sc.sticks("left", (10, 0, 0)) is True
    assert sc.sticks("right", (10, 0, 0)) is False
    assert cone.contains([10, 0, 0]) is True
    assert sc.sticks("left", [[10, 0, 0], [-10, 0, 0]]).tolist() == [True, False]
    empty = sc.sticks("left", np.zeros((0, 3)))
    assert empty.shape == (0,) and empty.dtype == np.bool_


def point_pusher_scenario() -> motioncone.Scenario:
    """rect-validation with its left line pusher made a point pusher."""
    text = RECT.read_text()
    start = text.index('name = "left"')
    end = text.index("normal", start)
    text = text[:start] + 'name = "left"\nat = [-40, 5]\n' + text[end:]
    return motioncone.Scenario.from_toml(text, "point.toml")


def test_a_point_pusher_has_two_edges():
    sc = point_pusher_scenario()
    cone = sc.cone("left")
    assert cone.kind == "point"
    assert cone.edges.shape == (2, 3) and cone.generators.shape == (2, 3)


# --- the stick test --------------------------------------------------------


@pytest.mark.parametrize("scenario", ["rect-validation", "t-shape-regrasp", "square-offset-low-friction"])
def test_sticks_contains_and_grip_interval_equal_mcone_check(scenario, tmp_path):
    path = SCENARIOS / f"{scenario}.toml"
    sc = motioncone.Scenario.load(path)
    twists = grid_twists(seed=len(scenario))
    doc = mcone_json("check", path, "--twists", write_twists(tmp_path / "t.txt", twists))
    for p in doc["pushers"]:
        results = p["results"]
        np.testing.assert_array_equal(np.array([r["twist"] for r in results]), twists)
        want = np.array([r["sticks"] for r in results])
        got = sc.sticks(p["name"], twists)
        np.testing.assert_array_equal(got, want)
        assert want.any() and not want.all(), "the grid should cross the cone's boundary"
        cone = sc.cone(p["name"])
        np.testing.assert_array_equal(cone.sticks(twists), want)
        np.testing.assert_array_equal(
            cone.contains(twists), np.array([r["in_polyhedral"] for r in results])
        )
        for t, r in zip(twists[:60], results[:60]):
            interval = sc.grip_interval(p["name"], t)
            if r["grip_interval"] is None:
                assert interval is None
            else:
                lo, hi = r["grip_interval"]
                assert interval == (lo, math.inf if hi is None else hi)


@pytest.mark.parametrize("scenario", ["rect-validation", "t-shape-regrasp"])
def test_robust_and_certain_verdicts_equal_mcone_check(scenario, tmp_path):
    path = SCENARIOS / f"{scenario}.toml"
    sc = motioncone.Scenario.load(path)
    twists = grid_twists(seed=3)
    box = {"friction": 0.2, "grip": 0.1, "mass": 0.1}
    doc = mcone_json(
        "check", path, "--uncertainty", "friction=0.2,grip=0.1,mass=0.1",
        "--twists", write_twists(tmp_path / "t.txt", twists),
    )
    for p in doc["pushers"]:
        robust = np.array([r["robust_sticks"] for r in p["results"]])
        certain = np.array([r["certain"] for r in p["results"]])
        np.testing.assert_array_equal(sc.sticks(p["name"], twists, uncertainty=box), robust)
        np.testing.assert_array_equal(sc.certain(p["name"], twists), certain)
        nominal = sc.sticks(p["name"], twists)
        assert not (robust & ~nominal).any(), "a robust push sticks nominally too"
        for t, r in zip(twists[:40], p["results"][:40]):
            interval = sc.grip_interval(p["name"], t, uncertainty=box)
            if r["robust_grip_interval"] is None:
                assert interval is None
            else:
                lo, hi = r["robust_grip_interval"]
                assert interval == (lo, math.inf if hi is None else hi)
    assert any(r["sticks"] and not r["robust_sticks"] for p in doc["pushers"] for r in p["results"]), (
        "the box should make some nominal push slip"
    )


def test_the_robust_cone_equals_mcone_cone():
    box = {"friction": 0.1, "mass": 0.05}
    doc = mcone_json("cone", T_SHAPE, "--uncertainty", "friction=0.1,mass=0.05")
    sc = motioncone.Scenario.load(T_SHAPE)
    for p in doc["pushers"]:
        want = np.array([r for face in p["robust"]["curved"] for r in face]).reshape(-1, 3)
        np.testing.assert_allclose(sc.robust_curved(p["name"], box), want, rtol=0, atol=1e-12)
    assert sc.robust_curved("left", box, grip=0.5).shape == (0, 3), "a box that does not hold has no cone"


def test_sticks_at_a_pose_and_grip_equal_mcone_check(tmp_path):
    path = SCENARIOS / "rect-regrasp.toml"
    sc = motioncone.Scenario.load(path)
    twists = grid_twists(seed=7)
    pose, grip = (-5.0, 2.0, 10.0), 12.5
    doc = mcone_json(
        "check", path, "--pose=-5,2,10", "--grip=12.5", "--twists", write_twists(tmp_path / "t.txt", twists)
    )
    for p in doc["pushers"]:
        want = [r["sticks"] for r in p["results"]]
        assert sc.sticks(p["name"], twists, pose=pose, grip=grip).tolist() == want


def test_strided_and_converted_input_give_the_same_verdicts():
    sc = motioncone.Scenario.load(T_SHAPE)
    t = grid_twists(seed=3, n=300)
    want = sc.sticks("bottom", t)
    wide = np.zeros((len(t), 6))
    wide[:, ::2] = t
    np.testing.assert_array_equal(sc.sticks("bottom", wide[:, ::2]), want)
    np.testing.assert_array_equal(sc.sticks("bottom", np.asfortranarray(t)), want)
    np.testing.assert_array_equal(sc.sticks("bottom", t.astype(np.float32).astype(np.float64)),
                                  sc.sticks("bottom", t.astype(np.float32)))
    np.testing.assert_array_equal(sc.sticks("bottom", t.tolist()), want)


def test_the_readme_numbers_of_the_rectangle():
    # The core's doc example (core/src/lib.rs) and docs/mcone.md's `mcone check`.
    sc = motioncone.Scenario.load(RECT)
    lo, hi = sc.grip_interval("left", (10, 0, 0))
    assert abs(lo - 3.695) < 5e-4 and hi == math.inf
    assert sc.grip_interval("right", (10, 0, 0)) is None
    lo, hi = sc.grip_interval("bottom", (10, 0, 0))
    assert lo == 0.0 and abs(hi - 0.887) < 5e-4
    assert abs(sc.min_grip() - 1.109) < 5e-4


def test_support_reports_the_limit_surface_of_design_3_1():
    sc = motioncone.Scenario.load(RECT)
    s = sc.support()
    # a_f = n_f μ_c N = 2 · 0.5 · 45 N; a_m = a_f r c = 45 N · 5 mm · 0.6.
    assert s["force"] == pytest.approx(45.0) and s["moment"] == pytest.approx(135.0)
    assert s["gravity"] == pytest.approx((0.0, -0.113 * 9.81, 0.0))
    assert s["d"] == (0.0, 0.0) and s["holds"] is True


# --- plans and validation --------------------------------------------------


def test_a_plan_is_found_on_the_t_and_equals_mcone_plan():
    sc = motioncone.Scenario.load(T_SHAPE)
    report = sc.plan(seed=0, budget_ms=60_000)
    assert report["found"] is True
    assert report["pushes"], "a plan with no push"
    end = report["path"][-1]["pose"]
    for k in range(3):
        assert abs(end[k] - sc.goal[k]) <= sc.tolerance[k]
    cli = mcone_json("plan", T_SHAPE, "--seed", "0", "--budget-ms", "60000")
    for key in ("found", "path", "pushes", "cost", "iterations", "nodes", "settings", "scenario_sha256"):
        assert report[key] == cli[key], key


def test_the_baseline_and_an_iteration_budget_are_passed_on():
    sc = motioncone.Scenario.load(RECT)
    report = sc.plan(seed=3, baseline=True, iterations=50, budget_ms=60_000)
    cli = mcone_json("plan", RECT, "--seed", "3", "--baseline", "--iterations", "50", "--budget-ms", "60000")
    assert report["planner"] == "rejection-check" == cli["planner"]
    assert report["settings"]["max_iterations"] == 50
    for key in ("found", "path", "iterations", "nodes", "settings"):
        assert report[key] == cli[key], key


def test_certain_is_passed_on_and_recorded():
    sc = motioncone.Scenario.load(RECT)
    report = sc.plan(seed=0, certain=True, budget_ms=60_000)
    cli = mcone_json("plan", RECT, "--seed", "0", "--certain", "--budget-ms", "60000")
    assert report["settings"]["certain"] is True
    for key in ("found", "path", "iterations", "nodes", "settings"):
        assert report[key] == cli[key], key
    assert "certain" not in sc.plan(seed=0, budget_ms=60_000)["settings"]


def test_validate_equals_mcone_validate():
    sc = motioncone.Scenario.load(RECT)
    got = sc.validate(pushes=500, seed=4, refine=(1, 2, 8))
    want = mcone_json("validate", RECT, "--pushes", "500", "--seed", "4", "--refine", "1,2,8")
    assert got == want
    assert sum(got["table"].values()) == 500
    other = sc.validate(pushes=300, pusher="bottom", refine=())
    assert other == mcone_json("validate", RECT, "--pushes", "300", "--pusher", "bottom")


def test_the_version_is_the_crates():
    import importlib.metadata

    cargo = (ROOT / "python" / "Cargo.toml").read_text()
    assert f'\nversion = "{motioncone.__version__}"\n' in cargo
    assert importlib.metadata.version("motioncone") == motioncone.__version__
    assert repr(motioncone.Scenario.load(RECT).cone("left")) == (
        'Cone(pusher="left", kind="line", grip=45, holds=True)'
    )


# --- bad twists and negative counts, refused as `mcone` refuses them -------


@pytest.mark.parametrize(
    "twist, reason",
    [
        ([0, 0, 0], "[0, 0, 0] is the zero twist; it has no direction to test"),
        ([math.nan, 0, 0], "[NaN, 0, 0] is not a twist: every component must be a finite number"),
        ([0, math.inf, 0], "[0, inf, 0] is not a twist: every component must be a finite number"),
        ([0, 0, -math.inf], "[0, 0, -inf] is not a twist: every component must be a finite number"),
    ],
)
def test_a_zero_or_non_finite_twist_is_refused_naming_the_argument(twist, reason):
    sc = motioncone.Scenario.load(RECT)
    cone = sc.cone("left")
    for call in (lambda: sc.sticks("left", twist), lambda: cone.sticks(twist), lambda: cone.contains(twist)):
        with pytest.raises(ValueError) as err:
            call()
        assert str(err.value) == f"twists: {reason}"
    with pytest.raises(ValueError) as err:
        sc.grip_interval("left", twist)
    assert str(err.value) == f"twist: {reason}"
    # In an array the row is named.
    rows = np.array([[10, 0, 0], twist], dtype=float)
    with pytest.raises(ValueError) as err:
        sc.sticks("left", rows)
    assert str(err.value) == f"twists: row 1: {reason}"
    with pytest.raises(ValueError, match=r"^twists: row 1: "):
        sc.sticks("left", rows.T.copy().T)  # a Fortran-ordered copy of the same rows


def test_mcone_refuses_the_same_twists(tmp_path):
    twists = tmp_path / "zero.txt"
    twists.write_text("10, 0, 0\n0, 0, 0\n")
    cli = mcone("check", RECT, "--twists", twists, ok=False)
    assert cli.returncode == 2
    assert cli.stderr.strip().endswith("line 2: [0, 0, 0] is the zero twist; it has no direction to test")
    sc = motioncone.Scenario.load(RECT)
    with pytest.raises(ValueError, match=r"\[0, 0, 0\] is the zero twist; it has no direction to test$"):
        sc.sticks("left", [[10, 0, 0], [0, 0, 0]])


def test_negative_seeds_and_counts_are_value_errors():
    sc = motioncone.Scenario.load(RECT)
    negative = "a whole number 0 or greater is needed, not the negative -1"
    cases = [
        ("seed", lambda: sc.plan(seed=-1)),
        ("budget_ms", lambda: sc.plan(budget_ms=-1)),
        ("iterations", lambda: sc.plan(iterations=-1)),
        ("seed", lambda: sc.validate(seed=-1)),
        ("pushes", lambda: sc.validate(pushes=-1)),
        ("refine", lambda: sc.validate(refine=[4, -1])),
        ("samples", lambda: sc.cone("left").curved(-1)),
    ]
    for name, call in cases:
        with pytest.raises(ValueError) as err:
            call()
        assert str(err.value) == f"{name}: {negative}"
    plan = sc.plan(seed=0, iterations=50)
    with pytest.raises(ValueError, match=f"^samples: {negative}$"):
        motioncone.trajectory(plan, samples=-1)
    with pytest.raises(ValueError, match=r"^seed: 18446744073709551616 is too large$"):
        sc.plan(seed=2**64)


def test_a_weak_grip_is_named_alike_by_plan_and_validate():
    sc = motioncone.Scenario.load(RECT)
    with pytest.raises(ValueError) as by_plan:
        sc.plan(grip=0.5)
    with pytest.raises(ValueError) as by_validate:
        sc.validate(grip=0.5)
    assert str(by_plan.value) == str(by_validate.value)
    assert str(by_plan.value).startswith("grip: the grasp does not hold the object at the start")


# --- plan options at parity with `mcone plan` --------------------------------


def same_plan(mine: dict, cli: dict) -> None:
    """Two plan documents equal in everything but the clock."""
    for doc in (mine, cli):
        doc.pop("time_ms")
    assert mine == cli


@pytest.mark.parametrize(
    "kwargs, flags",
    [
        ({"tree": True}, ["--tree"]),
        ({"cost_threshold": 1.5}, ["--cost-threshold", "1.5"]),
        (
            {"robust": True, "uncertainty": {"friction": 0.1, "mass": 0.05}},
            ["--robust", "--uncertainty", "friction=0.1,mass=0.05"],
        ),
        ({"uncertainty": {"grip": 0.1}}, ["--uncertainty", "grip=0.1"]),
        ({"baseline": True, "baseline_samples": 0}, ["--baseline", "--baseline-samples", "0"]),
        ({"baseline": True, "baseline_samples": 5}, ["--baseline", "--baseline-samples", "5"]),
    ],
)
def test_plan_options_equal_mcone_plan(kwargs, flags):
    sc = motioncone.Scenario.load(T_SHAPE)
    mine = sc.plan(seed=2, iterations=400, budget_ms=600000, **kwargs)
    cli = mcone_json("plan", T_SHAPE, "--seed", "2", "--iterations", "400", "--budget-ms", "600000", *flags)
    same_plan(mine, cli)
    if kwargs.get("tree"):
        assert len(mine["tree"]["nodes"]) == mine["nodes"]
    if kwargs.get("robust"):
        assert mine["robust"] is True
        assert mine["settings"]["uncertainty"] == {"friction": 0.1, "grip": 0.0, "mass": 0.05}


def test_plan_options_are_refused_as_mcone_refuses_them():
    sc = motioncone.Scenario.load(RECT)
    with pytest.raises(ValueError, match=r"^robust: .*rect-validation\.toml has no \[uncertainty\] table"):
        sc.plan(robust=True)
    with pytest.raises(ValueError, match=r'^uncertainty: unknown key "frction"; the keys are friction, grip and mass$'):
        sc.plan(uncertainty={"frction": 0.1})
    with pytest.raises(ValueError, match=r"^uncertainty: grip: 0\.95 is out of range \[0, 0\.9\]$"):
        sc.plan(uncertainty={"grip": 0.95})
    cli = mcone("plan", RECT, "--uncertainty", "grip=0.95", ok=False)
    assert cli.stderr.strip() == "mcone: --uncertainty: grip: 0.95 is out of range [0, 0.9]"
    with pytest.raises(ValueError, match=r"^cost_threshold: -1 is not a cost"):
        sc.plan(cost_threshold=-1.0)
    with pytest.raises(ValueError, match=r"^pose: X = 1e300 mm is out of range \[-10000, 10000\]$"):
        sc.cone("left", pose=(1e300, 0, 0))
