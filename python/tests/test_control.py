"""`motioncone.Controller`, the closed loop of DESIGN §4.1, driven from
Python as any simulator or robot loop would drive it: poses (mm, mm, deg)
and times in, commands out. The "world" here is the plan's own trajectory
(every push sticks, the core's exact integration), so the controller must
follow the plan it made without replanning; an observation off the plan
must make it replan."""

import math

import pytest

import motioncone
from conftest import SCENARIOS

SQUARE = SCENARIOS / "square-offset-low-friction.toml"
RECT = SCENARIOS / "rect-validation.toml"


def sticking_world(plan, rate_hz=100.0):
    """The object's pose in the grasp at each tick of the plan's
    trajectory (the first row at each time: a switch shares its time)."""
    traj = plan.trajectory(rate_hz=rate_hz)
    poses = {}
    for t, pose in zip(traj["t"].tolist(), traj["object"].tolist()):
        poses.setdefault(round(t, 9), tuple(pose))
    return poses


@pytest.mark.parametrize("path", [SQUARE, RECT], ids=lambda p: p.stem)
def test_in_a_sticking_world_it_follows_its_plan_without_replanning(path):
    s = motioncone.Scenario.load(path)
    plan = s.plan(seed=0, budget_ms=60_000)
    assert plan["found"]
    world = sticking_world(plan)
    c = motioncone.Controller(s, seed=0, noise=(0.0, 0.0), robust=False)
    t, pushers = 0.0, []
    for _ in range(100_000):
        command = c.step(world[round(t, 9)], t)
        if command.pusher is None:
            break
        assert command.duration > 0 and not command.done
        assert all(math.isfinite(x) for x in command.twist)
        pushers.append(command.pusher)
        t += command.duration
    assert command.done and c.gave_up is None
    assert c.replans == 0 and c.replan_log == []
    # The pushers, in the plan's order, for the plan's duration.
    names = [p["pusher"] for p in plan["pushes"]]
    followed = [p for i, p in enumerate(pushers) if i == 0 or pushers[i - 1] != p]
    assert followed == names
    assert t == pytest.approx(len(plan["path"]) - 1, abs=1e-6)
    # Its plan is the open-loop plan's poses.
    mine = c.plan
    theirs = [tuple(st["pose"]) for st in plan["path"]]
    assert len(mine) == len(theirs)
    for a, b in zip(mine, theirs):
        assert a == pytest.approx(b, abs=1e-6)


def test_an_observation_off_the_plan_makes_it_replan_from_there():
    s = motioncone.Scenario.load(SQUARE)
    c = motioncone.Controller(s, seed=3, robust=False)
    x, z, th = s.start
    # The object sagged 1 mm in the fingers (4× the Z tolerance), seen four
    # times: the averaged residual is far over half the tolerance.
    for k in range(4):
        command = c.step((x, z - 1.0, th), 0.01 * k)
    assert c.replans == 1
    (r,) = c.replan_log
    assert r["reason"] == "deviation" and r["t"] == pytest.approx(0.03)
    # Planned from where the object is: the residual's line, now.
    assert r["pose"] == pytest.approx((x, z - 1.0, th), abs=1e-6)
    assert c.plan[0] == pytest.approx((x, z - 1.0, th), abs=1e-6)
    assert command.pusher in s.pushers and not command.done
    assert repr(command).startswith(f"Command(pusher={command.pusher!r}, twist=(")
    assert repr(command).endswith("done=False)")
    # The prediction at the last observation was the old plan's.
    assert c.predicted != pytest.approx((x, z - 1.0, th), abs=1e-3)


def test_the_same_seed_and_observations_give_the_same_commands():
    s = motioncone.Scenario.load(SQUARE)
    observations = [((0.01 * k, -0.02 * k, 0.0), 0.01 * k) for k in range(30)]

    def run():
        c = motioncone.Controller(s, seed=5, robust=False)
        return [(m.pusher, m.twist, m.duration) for m in (c.step(p, t) for p, t in observations)], c.replans

    assert run() == run()


def test_the_estimate_starts_at_the_prior_box():
    s = motioncone.Scenario.load(RECT)
    e = motioncone.Controller(s, robust=False).estimate
    assert set(e) == {"friction", "grip", "mass", "credible"}
    for k in ("friction", "grip", "mass"):
        assert e[k] == pytest.approx(1.0)
        assert e["credible"][k] == pytest.approx((0.7, 1.3))
    e = motioncone.Controller(s, uncertainty={"friction": 0.1}, robust=False).estimate
    assert e["credible"]["friction"] == pytest.approx((0.9, 1.1))
    assert e["credible"]["grip"] == pytest.approx((1.0, 1.0))


def test_bad_settings_and_observations_are_refused_by_name():
    s = motioncone.Scenario.load(RECT)
    with pytest.raises(ValueError, match=r"^uncertainty: unknown key \"frction\""):
        motioncone.Controller(s, uncertainty={"frction": 0.1})
    with pytest.raises(ValueError, match=r"^noise: "):
        motioncone.Controller(s, noise=(-1.0, 0.0))
    with pytest.raises(ValueError, match=r"^rate_hz: "):
        motioncone.Controller(s, rate_hz=0.0)
    with pytest.raises(ValueError, match=r"^seed: "):
        motioncone.Controller(s, seed=-1)
    c = motioncone.Controller(s, robust=False)
    with pytest.raises(ValueError, match=r"^observation: X is not a finite number$"):
        c.step((float("nan"), 0.0, 0.0), 0.0)
    c.step(s.start, 1.0)
    with pytest.raises(ValueError, match=r"^observation: t = 0.5 s is before"):
        c.step(s.start, 0.5)
