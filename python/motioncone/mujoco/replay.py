"""A plan replayed blind in MuJoCo: ``replay(plan)`` builds the
:class:`~motioncone.mujoco.simulation.Simulation` of the scenario a plan
document records (what ``mcone plan --json`` writes, or ``Scenario.plan``
returns) and drives the gripper along its trajectory, to see whether the
object ends where the plan says.

For each push the pusher is put where it touches the object as the object
is in the simulation (the robot's switch-over, grasp unchanged), then the
gripper makes the push's planned motion in that pusher's frame, starting
from where it actually is (``follow`` anchored at the push's start, never
re-anchored: blind); at the end of the push the pusher is taken away. The
slip reported per push is the largest distance any contact point of the
pusher on the object moved along the pusher's face from where it was at the
push's start (0 when the push sticks, as the plan assumes), beside how far
one moved off the pusher along its normal.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Union

import numpy as np

import motioncone

from . import scene as _scene
from .result import Outcome, Pose
from .simulation import Simulation

__all__ = ["PushSlip", "Replay", "replay", "load_plan", "field_of"]


def field_of(doc: Any, *path: Union[str, int]) -> Any:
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
class Replay(Outcome):
    """What a replay found (mm, mm, deg)."""

    #: The plan's last pose.
    planned: Pose = (0.0, 0.0, 0.0)
    #: Per push, in order.
    slip: List[PushSlip] = field(default_factory=list)
    #: The grip the fingers pressed with (N per finger).
    grip: float = 0.0
    #: False if the finger patch left the outline at some waypoint (the
    #: core's test); the simulation goes on regardless.
    grasp_kept: bool = True
    #: Per waypoint: ``t`` (s, plan time), ``planned`` and ``simulated``
    #: (n×3, the object in the grasp, mm, mm, deg) and ``push``.
    history: Dict[str, np.ndarray] = field(repr=False, default_factory=dict)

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
    import time

    doc = load_plan(plan)
    # The core checks the document (every field it needs, the hash) first.
    sc = motioncone.plan_scenario(doc)
    traj = motioncone.trajectory(doc, samples=samples)
    if not (speed > 0 and math.isfinite(speed)):
        raise ValueError(f"speed: {speed} mm/s must be positive")
    if grip is None:
        grip = float(field_of(doc, "settings", "grip"))
    pushes = field_of(doc, "pushes")
    n_push = int(traj["push"].max()) + 1 if len(traj["t"]) else 0
    if len(pushes) != n_push:
        raise ValueError(f"plan: pushes: {len(pushes)} pushes, but the path has {n_push}")
    path = field_of(doc, "path")
    wall = time.perf_counter()
    sim = Simulation(sc, grip, settle=settle, settings=settings)
    grasp_kept = True
    slips: List[PushSlip] = []
    hist_t: List[float] = [0.0]
    hist_plan: List[Sequence[float]] = [traj["object"][0]] if len(traj["t"]) else []
    hist_sim: List[Pose] = [sim.pose_in_grasp()]
    hist_push: List[int] = [0]
    for k in range(n_push):
        rows = np.flatnonzero(traj["push"] == k)
        name = traj["pusher"][rows[0]]
        if field_of(doc, "pushes", k, "pusher") != name:
            raise ValueError(f"plan: pushes[{k}].pusher: {pushes[k]['pusher']!r}, but the path pushes with {name!r}")
        sim.switch_to(name)
        if k > 0:
            # The switch-over: the pose the new push starts from.
            hist_t.append(float(traj["t"][rows[0]]))
            hist_plan.append(traj["object"][rows[0]])
            hist_sim.append(sim.pose_in_grasp())
            hist_push.append(k)
        for i in range(1, len(rows)):
            t0, t1 = float(traj["t"][rows[i - 1]]), float(traj["t"][rows[i]])
            # The edge this piece lies on: edge e spans plan time [e − 1, e].
            edge = min(len(path) - 1, max(1, math.ceil(t1 - 1e-9)))
            twist = field_of(doc, "path", edge, "twist")
            sim.follow(twist, t1 - t0, reanchor=False, speed=speed)
            q = sim.pose_in_grasp()
            try:
                sc.support(pose=q, grip=grip)
            except ValueError:
                grasp_kept = False
            hist_t.append(t1)
            hist_plan.append(traj["object"][rows[i]])
            hist_sim.append(q)
            hist_push.append(k)
        contact = sim.contact
        slips.append(PushSlip(name, contact.slip * 1e3, contact.lift * 1e3) if contact else PushSlip(name, 0.0, 0.0))
        # Done: the gripper stops, the pusher is taken away, the object rests.
        sim.release()
    final = sim.pose_in_grasp()
    planned = tuple(float(x) for x in traj["object"][-1]) if len(traj["t"]) else sc.start
    return Replay(
        final=final,
        goal=sc.goal,
        tolerance=sc.tolerance,
        sim_time_s=sim.sim_time,
        wall_time_s=time.perf_counter() - wall,
        planned=planned,  # type: ignore[arg-type]
        slip=slips,
        grip=float(grip),
        grasp_kept=grasp_kept,
        history={
            "t": np.array(hist_t),
            "planned": np.array(hist_plan, dtype=float).reshape(-1, 3),
            "simulated": np.array(hist_sim, dtype=float).reshape(-1, 3),
            "push": np.array(hist_push),
        },
    )
