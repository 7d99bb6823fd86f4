"""Plans replayed in MuJoCo: ``motioncone.mujoco.replay(plan)`` builds the
scene of a plan document (what ``mcone plan --json`` writes, or
``Scenario.plan`` returns) and drives the gripper along its trajectory in
the physics engine, to see whether the object ends where the plan says.

Install with ``pip install './python[mujoco]'``; run as
``python -m motioncone.mujoco PLAN.json`` (exit 0 within the task's
tolerance, 1 not, 2 on bad input).

The trajectory is the core's (``motioncone.trajectory``, DESIGN §6.6): the
gripper in the frame of the pusher it pushes against, which is fixed in the
world during a push. For each push the pusher is put where it touches the
object as the object is in the simulation (the robot's switch-over, grasp
unchanged), then the gripper makes the push's planned motion in that frame,
starting from where it actually is; at the end of the push the pusher is
taken away. The scene (``scene.py``) takes everything from the plan: the
scenario it records, the limit surface, gravity, COM and radius of gyration
from the core at the plan's grip. The slip reported per push is the largest
distance any contact point of the pusher on the object moved from where it
was at the push's start along the pusher's face (0 when the push sticks, as
the plan assumes), beside how far one moved off the pusher along its normal.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

import motioncone

from . import scene as _scene

try:
    import mujoco as _mj
except ImportError as e:  # pragma: no cover - depends on the environment
    raise ImportError(
        "motioncone.mujoco needs the MuJoCo package: pip install './python[mujoco]'"
    ) from e

__all__ = ["PushSlip", "Replay", "replay", "load_plan"]

Pose = Tuple[float, float, float]
SE2 = Tuple[float, float, float]

#: Steps between resets of the kinematically driven gripper to its path.
CHUNK = 50


def _compose(a: SE2, b: SE2) -> SE2:
    """``a ∘ b`` of two planar poses ``(x, z, θ)``."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def _inverse(a: SE2) -> SE2:
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-(c * a[0] + s * a[1]), -(-s * a[0] + c * a[1]), -a[2])


def _gripper_in_object(q: SE2, at: Tuple[float, float]) -> SE2:
    """The gripper frame in object coordinates at configuration ``q`` (SI):
    origin the finger centre ``p_f = at − R(θ)ᵀ (X, Z)``, angle ``−θ``
    (DESIGN §6.6)."""
    c, s = math.cos(q[2]), math.sin(q[2])
    return (at[0] - (c * q[0] + s * q[1]), at[1] - (-s * q[0] + c * q[1]), -q[2])


def _configuration(gripper_in_object: SE2, at: Tuple[float, float]) -> SE2:
    """The configuration ``q`` of a gripper frame in object coordinates: the
    inverse of :func:`_gripper_in_object` (``θ = −angle``, ``(X, Z) =
    R(θ) (at − p_f)``)."""
    px, pz, angle = gripper_in_object
    theta = -angle
    c, s = math.cos(theta), math.sin(theta)
    dx, dz = at[0] - px, at[1] - pz
    return (c * dx - s * dz, s * dx + c * dz, theta)


def _si(p: Sequence[float]) -> SE2:
    return (p[0] * 1e-3, p[1] * 1e-3, math.radians(p[2]))


def _display(p: SE2) -> Pose:
    return (p[0] * 1e3, p[1] * 1e3, math.degrees(p[2]))


def _field(doc: Any, *path: Union[str, int]) -> Any:
    """``doc[path…]``, or a ``ValueError`` naming the missing field."""
    x = doc
    for i, key in enumerate(path):
        try:
            x = x[key]
        except (KeyError, IndexError, TypeError):
            name = ".".join(str(k) if isinstance(k, str) else f"[{k}]" for k in path[: i + 1])
            raise ValueError(f"plan: {name.replace('.[', '[')}: missing") from None
    return x


def load_plan(plan: Union[Dict[str, Any], str, "os.PathLike[str]"]) -> Dict[str, Any]:
    """A plan document: the dict itself, or the JSON file at a path
    (``motioncone.load_plan``, in ``mcone``'s words when it cannot be read)."""
    if isinstance(plan, dict):
        return plan
    if isinstance(plan, (str, os.PathLike)):
        return motioncone.load_plan(plan)
    raise ValueError(f"plan: expected a dict or a path, got {type(plan).__name__}")


@dataclass
class PushSlip:
    """The largest slip at the pusher during one push."""

    #: The pusher's name.
    pusher: str
    #: The largest distance (mm) a contact point on the object moved along
    #: the pusher's face from where the pusher first touched it.
    slip_mm: float
    #: The largest distance (mm) a contact point moved off the pusher, along
    #: its normal (a line pusher's end lifting off as the object turns).
    separation_mm: float


@dataclass
class Replay:
    """What a replay found (mm, mm, deg)."""

    #: The object's pose in the grasp when the plan is done (simulated).
    final: Pose
    #: The plan's last pose.
    planned: Pose
    #: The task's goal and tolerance.
    goal: Pose
    tolerance: Pose
    #: Every component of ``final − goal`` within ``tolerance``.
    within_tolerance: bool
    #: Per push, in order.
    slip: List[PushSlip]
    #: The grip the fingers pressed with (N per finger).
    grip: float
    #: False if the finger patch left the outline at some waypoint (the
    #: core's test); the simulation goes on regardless.
    grasp_kept: bool
    #: Simulated seconds and wall-clock seconds.
    sim_time_s: float
    wall_time_s: float
    #: Per waypoint: ``t`` (s, plan time), ``planned`` and ``simulated``
    #: (n×3, the object in the grasp, mm, mm, deg) and ``push``.
    history: Dict[str, np.ndarray] = field(repr=False, default_factory=dict)

    @property
    def error(self) -> Pose:
        """``final − goal``."""
        return tuple(f - g for f, g in zip(self.final, self.goal))  # type: ignore[return-value]

    def as_dict(self) -> Dict[str, Any]:
        """The result as JSON-ready values (no history)."""
        return {
            "units": {"pose": ["mm", "mm", "deg"], "slip": "mm", "grip": "N"},
            "final": list(self.final),
            "planned": list(self.planned),
            "goal": list(self.goal),
            "tolerance": list(self.tolerance),
            "error": list(self.error),
            "within_tolerance": self.within_tolerance,
            "grip": self.grip,
            "grasp_kept": self.grasp_kept,
            "slip": [
                {"pusher": s.pusher, "slip_mm": s.slip_mm, "separation_mm": s.separation_mm}
                for s in self.slip
            ],
            "sim_time_s": self.sim_time_s,
            "wall_time_s": self.wall_time_s,
        }


def _within(q: Pose, goal: Pose, tol: Pose) -> bool:
    # As the planner's goal test: each component on its own, no wrapping.
    return all(abs(a - b) <= t for a, b, t in zip(q, goal, tol))


def replay(
    plan: Union[Dict[str, Any], str, "os.PathLike[str]"],
    grip: Optional[float] = None,
    *,
    speed: float = 5.0,
    samples: int = 20,
    settle: float = 0.1,
    settings: Optional[_scene.Settings] = None,
) -> Replay:
    """Replay ``plan`` (a plan document or the path of one) in MuJoCo.

    ``grip`` (N per finger) overrides the plan's ``settings.grip``;
    ``speed`` (mm/s) is how fast the gripper moves against the pusher (its
    finger centre, a turn counted as ``L·dθ`` with ``L`` the object's radius
    of gyration; the plan's own timing, 1 s per edge, would be up to
    60 mm/s), ``samples`` the waypoints per edge the gripper is driven
    through (straight between them), ``settle`` how long the object rests in
    the fingers at the start and after each push (s).
    """
    doc = load_plan(plan)
    # The core checks the document (every field it needs, the hash) first.
    sc = motioncone.plan_scenario(doc)
    traj = motioncone.trajectory(doc, samples=samples)
    if not (speed > 0 and math.isfinite(speed)):
        raise ValueError(f"speed: {speed} mm/s must be positive")
    if not (settle >= 0 and math.isfinite(settle)):
        raise ValueError(f"settle: {settle} s must be non-negative")
    settings = settings or _scene.Settings()
    file = doc["scenario_file"]
    plane = (file.get("gravity") or {}).get("plane") or "vertical"
    if plane not in ("vertical", "tilted"):
        raise ValueError(
            f"scenario_file: gravity.plane: \"{plane}\" is a table support; "
            "the MuJoCo replay simulates an object held by two fingers (vertical or tilted)"
        )
    if (file["grasp"].get("fingers") or 2) != 2:
        raise ValueError("scenario_file: grasp.fingers: the MuJoCo scene has two fingers")
    if grip is None:
        grip = float(_field(doc, "settings", "grip"))
    elif not (math.isfinite(grip) and grip > 0):
        raise ValueError(f"grip: {grip} N must be positive")
    pushes = _field(doc, "pushes")
    n_push = int(traj["push"].max()) + 1 if len(traj["push"]) else 0
    if len(pushes) != n_push:
        raise ValueError(f"plan: pushes: {len(pushes)} pushes, but the path has {n_push}")

    # Everything mechanical from the core at the start pose and this grip.
    start = sc.start
    sup = sc.support(pose=start, grip=grip)
    at = tuple(x * 1e-3 for x in file["grasp"]["at"])
    finger = _gripper_in_object(_si(start), at)
    com = (finger[0] - sup["d"][0] * 1e-3, finger[1] - sup["d"][1] * 1e-3)
    mass = file["object"]["mass"] * 1e-3
    gravity = (sup["gravity"][0] / mass, sup["gravity"][1] / mass)
    mu = sup["force"] / (2 * grip)
    torsion = sup["moment"] / sup["force"] * 1e-3 * mu
    length = sc.characteristic_length * 1e-3
    names = [p["name"] for p in file["pusher"]]
    specs = []
    for p in file["pusher"]:
        pts = [p["a"], p["b"]] if p.get("at") is None else [p["at"]]
        n = p["normal"]
        norm = math.hypot(n[0], n[1])
        specs.append(
            _scene.PusherSpec(
                p["name"],
                [(x * 1e-3, z * 1e-3) for x, z in pts],
                (n[0] / norm, n[1] / norm),
                p["friction"],
            )
        )
    polygon = [(x * 1e-3, z * 1e-3) for x, z in file["object"]["polygon"]]
    xml = _scene.mjcf(
        polygon, com, mass, mass * length**2, gravity, mu, torsion, specs, settings
    )
    m = _mj.MjModel.from_xml_string(xml)
    d = _mj.MjData(m)
    dt = m.opt.timestep

    def jadr(name: str) -> Tuple[int, int]:
        j = m.joint(name)
        return int(j.qposadr[0]), int(j.dofadr[0])

    obj = [jadr(f"obj_{k}") for k in ("x", "z", "th")]
    grp = [jadr(f"grip_{k}") for k in ("x", "z", "th")]
    d.qfrc_applied[jadr("finger_pos")[1]] = -grip
    d.qfrc_applied[jadr("finger_neg")[1]] = grip

    def object_world() -> SE2:
        return tuple(float(d.qpos[a]) for a, _ in obj)  # type: ignore[return-value]

    def gripper_world() -> SE2:
        return tuple(float(d.qpos[a]) for a, _ in grp)  # type: ignore[return-value]

    def set_gripper(pose: SE2, vel: SE2 = (0.0, 0.0, 0.0)) -> None:
        for (a, v), x, w in zip(grp, pose, vel):
            d.qpos[a] = x
            d.qvel[v] = w

    def in_grasp() -> SE2:
        return _configuration(_compose(_inverse(object_world()), gripper_world()), at)

    def run(seconds: float, pose: SE2, vel: SE2 = (0.0, 0.0, 0.0)) -> None:
        # The gripper's pose is put back on its path every CHUNK steps: the
        # contact forces move even its large inertia by about 2 nm in that
        # time (3 µm over a whole 0.4 s segment, enough to jolt a contact).
        n = max(1, round(seconds / dt))
        for k in range(0, n, CHUNK):
            tk = k * dt
            set_gripper(tuple(p + v * tk for p, v in zip(pose, vel)), vel)  # type: ignore[arg-type]
            _mj.mj_step(m, d, nstep=min(CHUNK, n - k))

    # The object at the world origin, the gripper where the start puts it.
    set_gripper(finger)
    _mj.mj_forward(m, d)
    wall = time.perf_counter()
    run(settle, finger)
    grasp_kept = True
    slips: List[PushSlip] = []
    hist_t: List[float] = [0.0]
    hist_plan: List[Sequence[float]] = [traj["object"][0]] if len(traj["t"]) else []
    hist_sim: List[Pose] = [_display(in_grasp())]
    hist_push: List[int] = [0]
    for k in range(n_push):
        rows = np.flatnonzero(traj["push"] == k)
        name = traj["pusher"][rows[0]]
        if _field(doc, "pushes", k, "pusher") != name:
            raise ValueError(f"plan: pushes[{k}].pusher: {pushes[k]['pusher']!r}, but the path pushes with {name!r}")
        origin = _field(doc, "pushes", k, "frame", "origin")
        op = _si((origin[0], origin[1], _field(doc, "pushes", k, "frame", "angle")))
        spec = specs[names.index(name)]
        body = m.body(f"pusher{names.index(name)}")
        wo = object_world()
        wp = _compose(wo, op)
        # The pusher's body frame is the object's as it is now: its spheres
        # touch the outline at the contact points.
        mocap = int(body.mocapid[0])
        d.mocap_pos[mocap] = (wo[0], wo[1], 0.0)
        d.mocap_quat[mocap] = (math.cos(wo[2] / 2), 0.0, 0.0, math.sin(wo[2] / 2))
        _mj.mj_forward(m, d)
        h0 = _compose(_inverse(wp), gripper_world())
        g = [_si(traj["gripper"][i]) for i in rows]
        shift = _compose(_inverse(g[0]), h0)
        world = [_compose(wp, _compose(gi, shift)) for gi in g]
        touch = [_compose(wo, (x, z, 0.0))[:2] for x, z in spec.points]
        # The pusher's face and normal in the world.
        tx_, tz_ = math.cos(wp[2]), math.sin(wp[2])
        worst = lift = 0.0
        if k > 0:
            # The switch-over: the pose the new push starts from.
            hist_t.append(float(traj["t"][rows[0]]))
            hist_plan.append(traj["object"][rows[0]])
            hist_sim.append(_display(in_grasp()))
            hist_push.append(k)
        for i in range(1, len(rows)):
            a, b = world[i - 1], world[i]
            way = math.hypot(b[0] - a[0], b[1] - a[1]) + abs(b[2] - a[2]) * length
            n = max(1, round(way * 1e3 / speed / dt))
            vel = tuple((y - x) / (n * dt) for x, y in zip(a, b))
            run(n * dt, a, vel)  # type: ignore[arg-type]
            now = object_world()
            for (ox, oz), (x, z) in zip(touch, spec.points):
                px, pz, _ = _compose(now, (x, z, 0.0))
                worst = max(worst, abs((px - ox) * tx_ + (pz - oz) * tz_))
                lift = max(lift, (pz - oz) * tx_ - (px - ox) * tz_)
            q = _display(in_grasp())
            try:
                sc.support(pose=q, grip=grip)
            except ValueError:
                grasp_kept = False
            hist_t.append(float(traj["t"][rows[i]]))
            hist_plan.append(traj["object"][rows[i]])
            hist_sim.append(q)
            hist_push.append(k)
        # Done: the gripper stops, the pusher is taken away, the object rests.
        set_gripper(world[-1])
        d.mocap_pos[mocap] = (0.0, 0.0, _scene.PARKED_Z)
        run(settle, world[-1])
        slips.append(PushSlip(name, worst * 1e3, lift * 1e3))
    final = _display(in_grasp())
    planned = tuple(float(x) for x in traj["object"][-1]) if len(traj["t"]) else start
    goal, tol = sc.goal, sc.tolerance
    return Replay(
        final=final,
        planned=planned,  # type: ignore[arg-type]
        goal=goal,
        tolerance=tol,
        within_tolerance=_within(final, goal, tol),
        slip=slips,
        grip=grip,
        grasp_kept=grasp_kept,
        sim_time_s=float(d.time),
        wall_time_s=time.perf_counter() - wall,
        history={
            "t": np.array(hist_t),
            "planned": np.array(hist_plan, dtype=float).reshape(-1, 3),
            "simulated": np.array(hist_sim, dtype=float).reshape(-1, 3),
            "push": np.array(hist_push),
        },
    )
