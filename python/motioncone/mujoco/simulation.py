"""The MuJoCo simulation of a scenario's grasp: a :class:`Simulation` builds
the scene (``scene.py``) of a scenario at its own values — scale a copy of
the scenario (``Scenario.with_``) to simulate other true parameters — and
drives the gripper along twists, the one primitive that both the replay of
a plan (``replay.py``) and the closed loop (``execution.py``) are built on.

The gripper is driven kinematically. :meth:`Simulation.follow` moves it
for a twist ``v`` of the object relative to the gripper (the body twist at
the COM, object axes, DESIGN §3.6) as it would move if the push stuck: the
object held fixed in the world at its *anchor* pose ``W``, the gripper goes
from ``G₀`` along ``G(t) = W K exp(−t v) K⁻¹ W⁻¹ G₀`` (``K`` the COM's
frame in the object's). The anchor is the object's pose at the switch to
the pusher (a blind replay: the path is fixed in the pusher's frame when
the push starts) or, re-anchored, its pose now (the closed loop: the robot
turns each command into a gripper motion from where the object is).

Switching pushers is idealised as in the original replay: the grasp is
kept, the previous pusher is taken away, the object rests in the fingers
for ``switch_rest`` seconds (``settle``, 0.1 s, unless told), and the next pusher is put where it touches the
object as the object is (its contact points are fixed on the object, the
file's ``a``/``b`` or ``at``). A robot would have to move there; here it
costs no time on the clock.

Two clocks: :attr:`Simulation.time` is the controller's (plan time),
advanced only by followed durations; MuJoCo's ``data.time`` also counts
the settling and, with ``slow``, runs that many times slower than the plan.

Slip is measured at the pusher: how far the object's contact points moved
along the pusher's face since the push began (the pusher is fixed in the
world during a push). MuJoCo's soft contacts creep a few µm at a lightly
loaded end of a line pusher even when the push sticks, so stick and slip
are told apart by the slip *rate* (mm per second of push), not by an
absolute drift.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple

import motioncone

from . import scene as _scene

import mujoco as _mj

Pose = Tuple[float, float, float]
SE2 = Tuple[float, float, float]

#: Steps between resets of the kinematically driven gripper to its path.
CHUNK = 50
#: Seconds the object rests in the fingers at the start and between pushes.
SETTLE = 0.1


def compose(a: SE2, b: SE2) -> SE2:
    """``a ∘ b`` of two planar poses ``(x, z, θ)``."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def inverse(a: SE2) -> SE2:
    """``a⁻¹``."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-(c * a[0] + s * a[1]), -(-s * a[0] + c * a[1]), -a[2])


def exp_twist(v: SE2, t: float) -> SE2:
    """The SE(2) exponential of body twist ``v`` held for ``t`` (DESIGN §3.6)."""
    phi = v[2] * t
    if abs(phi) < 1e-6:
        a, b = 1.0 - phi * phi / 6.0, phi / 2.0
    else:
        a, b = math.sin(phi) / phi, (1.0 - math.cos(phi)) / phi
    ux, uz = v[0] * t, v[1] * t
    return (a * ux - b * uz, b * ux + a * uz, phi)


def gripper_in_object(q: SE2, at: Tuple[float, float]) -> SE2:
    """The gripper frame in object coordinates at configuration ``q`` (SI):
    origin the finger centre ``p_f = at − R(θ)ᵀ (X, Z)``, angle ``−θ``
    (DESIGN §6.6)."""
    c, s = math.cos(q[2]), math.sin(q[2])
    return (at[0] - (c * q[0] + s * q[1]), at[1] - (-s * q[0] + c * q[1]), -q[2])


def configuration(gripper: SE2, at: Tuple[float, float]) -> SE2:
    """The configuration ``q`` of a gripper frame in object coordinates: the
    inverse of :func:`gripper_in_object`."""
    px, pz, angle = gripper
    theta = -angle
    c, s = math.cos(theta), math.sin(theta)
    dx, dz = at[0] - px, at[1] - pz
    return (c * dx - s * dz, s * dx + c * dz, theta)


def integrate(q: SE2, v: SE2, t: float, at: Tuple[float, float], com: Tuple[float, float]) -> SE2:
    """The configuration after holding body twist ``v`` for ``t`` from ``q``
    (SI; the core's ``Pose::integrate``, DESIGN §3.6)."""
    c, s = math.cos(q[2]), math.sin(q[2])
    rx, rz = com[0] - at[0], com[1] - at[1]
    frame = (c * rx - s * rz + q[0], s * rx + c * rz + q[1], q[2])
    p = compose(frame, exp_twist(v, t))
    c, s = math.cos(p[2]), math.sin(p[2])
    return (p[0] - (c * rx - s * rz), p[1] - (s * rx + c * rz), p[2])


def si(p: Sequence[float]) -> SE2:
    """(mm, mm, deg) → (m, m, rad)."""
    return (p[0] * 1e-3, p[1] * 1e-3, math.radians(p[2]))


def display(p: Sequence[float]) -> Pose:
    """(m, m, rad) → (mm, mm, deg)."""
    return (p[0] * 1e3, p[1] * 1e3, math.degrees(p[2]))


def within(q: Sequence[float], goal: Sequence[float], tol: Sequence[float]) -> bool:
    """The planner's goal test: each component on its own, no wrapping."""
    return all(abs(a - b) <= t for a, b, t in zip(q, goal, tol))


@dataclass
class Contact:
    """The pusher in contact now, and how its push has gone."""

    #: The pusher's index in the scenario.
    index: int
    #: Its contact points in the world when the push began (m).
    touch: List[Tuple[float, float]]
    #: Its face's tangent in the world.
    tangent: Tuple[float, float]
    #: The largest slip along the face and lift off it so far (m).
    slip: float = 0.0
    lift: float = 0.0
    #: Seconds of push followed.
    seconds: float = 0.0


class Simulation:
    """A scenario's grasp in MuJoCo, at the scenario's own values.

    ``grip`` (N per finger) overrides the file's; ``slow`` makes every
    followed duration last that many times longer in MuJoCo (the twist
    that much slower, the same motion); ``settle`` is how long the object
    rests in the fingers at the start and when released (s), ``switch_rest``
    how long between the pushers of a switch (default ``settle``, as the
    replay; 0 is a hand-over: the next pusher placed the instant the
    previous one is taken away, so the object is never left to the fingers
    alone).
    """

    def __init__(
        self,
        scenario: "motioncone.Scenario",
        grip: Optional[float] = None,
        *,
        slow: float = 1.0,
        settle: float = SETTLE,
        switch_rest: Optional[float] = None,
        settings: Optional[_scene.Settings] = None,
        where: str = "scenario_file",
    ) -> None:
        if not (math.isfinite(slow) and slow > 0):
            raise ValueError(f"slow: {slow} must be positive")
        if not (math.isfinite(settle) and settle >= 0):
            raise ValueError(f"settle: {settle} s must be non-negative")
        if switch_rest is None:
            switch_rest = settle
        if not (math.isfinite(switch_rest) and switch_rest >= 0):
            raise ValueError(f"switch_rest: {switch_rest} s must be non-negative")
        file: Dict[str, Any] = scenario.to_dict()
        plane = (file.get("gravity") or {}).get("plane") or "vertical"
        if plane not in ("vertical", "tilted"):
            raise ValueError(
                f"{where}: gravity.plane: \"{plane}\" is a table support; "
                "the MuJoCo simulation holds the object with two fingers (vertical or tilted)"
            )
        if (file["grasp"].get("fingers") or 2) != 2:
            raise ValueError(f"{where}: grasp.fingers: the MuJoCo scene has two fingers")
        if grip is None:
            grip = scenario.grip
        elif not (math.isfinite(grip) and grip > 0):
            raise ValueError(f"grip: {grip} N must be positive")
        self.scenario = scenario
        self.grip = float(grip)
        self.slow = float(slow)
        self.settle_s = float(settle)
        self.switch_rest_s = float(switch_rest)
        #: The controller's clock (s): the sum of the followed durations.
        self.time = 0.0
        settings = settings or _scene.Settings()

        # Everything mechanical from the core at the start pose and this grip.
        start = scenario.start
        sup = scenario.support(pose=start, grip=self.grip)
        self.at = (file["grasp"]["at"][0] * 1e-3, file["grasp"]["at"][1] * 1e-3)
        finger = gripper_in_object(si(start), self.at)
        #: The COM in object coordinates (m).
        self.com = (finger[0] - sup["d"][0] * 1e-3, finger[1] - sup["d"][1] * 1e-3)
        mass = file["object"]["mass"] * 1e-3
        gravity = (sup["gravity"][0] / mass, sup["gravity"][1] / mass)
        mu = sup["force"] / (2 * self.grip)
        torsion = sup["moment"] / sup["force"] * 1e-3 * mu
        #: The radius of gyration (m): a turn's length is ``L·dθ``.
        self.length = scenario.characteristic_length * 1e-3
        #: The pushers' names, in the file's order.
        self.names: List[str] = [p["name"] for p in file["pusher"]]
        self.specs: List[_scene.PusherSpec] = []
        for p in file["pusher"]:
            pts = [p["a"], p["b"]] if p.get("at") is None else [p["at"]]
            n = p["normal"]
            norm = math.hypot(n[0], n[1])
            self.specs.append(
                _scene.PusherSpec(
                    p["name"],
                    [(x * 1e-3, z * 1e-3) for x, z in pts],
                    (n[0] / norm, n[1] / norm),
                    p["friction"],
                )
            )
        polygon = [(x * 1e-3, z * 1e-3) for x, z in file["object"]["polygon"]]
        xml = _scene.mjcf(
            polygon, self.com, mass, mass * self.length**2, gravity, mu, torsion, self.specs, settings
        )
        self.model = _mj.MjModel.from_xml_string(xml)
        self.data = _mj.MjData(self.model)
        self.dt = float(self.model.opt.timestep)
        self._obj = [self._joint(f"obj_{k}") for k in ("x", "z", "th")]
        self._grp = [self._joint(f"grip_{k}") for k in ("x", "z", "th")]
        self.data.qfrc_applied[self._joint("finger_pos")[1]] = -self.grip
        self.data.qfrc_applied[self._joint("finger_neg")[1]] = self.grip
        #: The pusher pushed against now, or None.
        self.contact: Optional[Contact] = None
        self._anchor: SE2 = (0.0, 0.0, 0.0)
        # The object at the world origin, the gripper where the start puts
        # it; then the object settles in the fingers.
        self._set_gripper(finger)
        _mj.mj_forward(self.model, self.data)
        self._hold(self.settle_s)

    # --- state --------------------------------------------------------------

    def _joint(self, name: str) -> Tuple[int, int]:
        j = self.model.joint(name)
        return int(j.qposadr[0]), int(j.dofadr[0])

    def object_world(self) -> SE2:
        """The object's pose in the world (m, m, rad)."""
        return tuple(float(self.data.qpos[a]) for a, _ in self._obj)  # type: ignore[return-value]

    def gripper_world(self) -> SE2:
        """The gripper's pose in the world (m, m, rad)."""
        return tuple(float(self.data.qpos[a]) for a, _ in self._grp)  # type: ignore[return-value]

    def configuration(self) -> SE2:
        """The object's configuration in the grasp (SI)."""
        return configuration(compose(inverse(self.object_world()), self.gripper_world()), self.at)

    def pose_in_grasp(self) -> Pose:
        """The object's pose in the grasp ``(X mm, Z mm, θ deg)``."""
        return display(self.configuration())

    @property
    def pusher(self) -> Optional[str]:
        """The name of the pusher in contact, or None."""
        return None if self.contact is None else self.names[self.contact.index]

    @property
    def sim_time(self) -> float:
        """MuJoCo's clock (s)."""
        return float(self.data.time)

    # --- driving ------------------------------------------------------------

    def _set_gripper(self, pose: SE2, vel: SE2 = (0.0, 0.0, 0.0)) -> None:
        for (a, v), x, w in zip(self._grp, pose, vel):
            self.data.qpos[a] = x
            self.data.qvel[v] = w

    def _drive(self, seconds: float, pose: SE2, vel: SE2 = (0.0, 0.0, 0.0)) -> None:
        # The gripper's pose is put back on its path every CHUNK steps: the
        # contact forces move even its large inertia by about 2 nm in that
        # time (3 µm over a whole 0.4 s segment, enough to jolt a contact).
        n = max(1, round(seconds / self.dt))
        for k in range(0, n, CHUNK):
            tk = k * self.dt
            self._set_gripper(tuple(p + v * tk for p, v in zip(pose, vel)), vel)  # type: ignore[arg-type]
            _mj.mj_step(self.model, self.data, nstep=min(CHUNK, n - k))
        self._set_gripper(tuple(p + v * n * self.dt for p, v in zip(pose, vel)))  # type: ignore[arg-type]

    def _hold(self, seconds: float) -> None:
        if seconds > 0:
            self._drive(seconds, self.gripper_world())

    def release(self, rest: Optional[float] = None) -> None:
        """Take the pusher in contact away and let the object rest in the
        fingers for ``rest`` seconds (default ``settle``; nothing when no
        pusher touches)."""
        if self.contact is None:
            return
        body = self.model.body(f"pusher{self.contact.index}")
        self.data.mocap_pos[int(body.mocapid[0])] = (0.0, 0.0, _scene.PARKED_Z)
        self.contact = None
        self._hold(self.settle_s if rest is None else rest)

    def switch_to(self, pusher: Optional[str]) -> None:
        """Push against ``pusher`` from now (None: against nothing).
        Idealised: the previous pusher is taken away (:meth:`release`) and
        this one put where it touches the object as the object is now."""
        if pusher is not None and pusher not in self.names:
            raise ValueError(f"pusher: no pusher {pusher!r} in the scenario; it has {', '.join(self.names)}")
        if pusher == self.pusher:
            return
        self.release(self.switch_rest_s)
        if pusher is None:
            return
        index = self.names.index(pusher)
        spec = self.specs[index]
        wo = self.object_world()
        body = self.model.body(f"pusher{index}")
        mocap = int(body.mocapid[0])
        # The pusher's body frame is the object's as it is now: its spheres
        # touch the outline at the contact points.
        self.data.mocap_pos[mocap] = (wo[0], wo[1], 0.0)
        self.data.mocap_quat[mocap] = (math.cos(wo[2] / 2), 0.0, 0.0, math.sin(wo[2] / 2))
        _mj.mj_forward(self.model, self.data)
        nx, nz = spec.normal
        c, s = math.cos(wo[2]), math.sin(wo[2])
        self.contact = Contact(
            index,
            [compose(wo, (x, z, 0.0))[:2] for x, z in spec.points],
            (c * nz + s * nx, s * nz - c * nx),
        )
        self._anchor = wo

    def follow(
        self,
        twist: Sequence[float],
        duration: float,
        *,
        reanchor: bool = True,
        seconds: Optional[float] = None,
        speed: Optional[float] = None,
    ) -> float:
        """Move the gripper as twist ``twist`` (mm/s, mm/s, deg/s; the
        object's relative to the gripper if the push sticks) held for
        ``duration`` seconds of the controller's clock would if the object
        stood still at its anchor (re-anchored at its pose now unless
        ``reanchor`` is False); in MuJoCo the motion takes ``seconds``
        (default ``duration × slow``; with ``speed``, mm/s, the time the
        finger centre takes at that speed, a turn counted as ``L·dθ``). Returns the slip rate at the pusher
        during it: mm along the face per second of ``duration`` (0 without
        a pusher)."""
        if not (math.isfinite(duration) and duration >= 0):
            raise ValueError(f"duration: {duration} s must be finite and ≥ 0")
        v = si(twist)
        if not all(math.isfinite(x) for x in v):
            raise ValueError(f"twist: {tuple(twist)} is not finite")
        if reanchor:
            self._anchor = self.object_world()
        w = self._anchor
        k = (self.com[0], self.com[1], 0.0)
        # The gripper's motion in the world: W K exp(−t v) K⁻¹ W⁻¹, applied
        # to where it is.
        wk = compose(w, k)
        g0 = self.gripper_world()
        g1 = compose(compose(compose(wk, inverse(exp_twist(v, duration))), inverse(wk)), g0)
        if seconds is None and speed is not None:
            way = math.hypot(g1[0] - g0[0], g1[1] - g0[1]) + abs(g1[2] - g0[2]) * self.length
            seconds = way * 1e3 / speed
        if seconds is None:
            seconds = duration * self.slow
        n = max(1, round(seconds / self.dt))
        vel = tuple((b - a) / (n * self.dt) for a, b in zip(g0, g1))
        before = self.contact.slip if self.contact else 0.0
        self._drive(n * self.dt, g0, vel)  # type: ignore[arg-type]
        self.time += duration
        if self.contact is None:
            return 0.0
        c = self.contact
        c.seconds += duration
        now = self.object_world()
        spec = self.specs[c.index]
        tx, tz = c.tangent
        along = 0.0
        for (ox, oz), (x, z) in zip(c.touch, spec.points):
            px, pz, _ = compose(now, (x, z, 0.0))
            along = max(along, abs((px - ox) * tx + (pz - oz) * tz))
            c.lift = max(c.lift, (pz - oz) * tx - (px - ox) * tz)
        c.slip = max(c.slip, along)
        return (c.slip - before) * 1e3 / duration if duration > 0 else 0.0
