"""A task executed in MuJoCo at true parameters the planner does not know:
``run(scenario, truth=…, closed_loop=True)`` (issue 27, DESIGN §4.1 "The
MuJoCo loop").

The truth is three factors on the file's values — ``friction`` on the
fingers' and every pusher's friction, ``grip``, ``mass`` — applied by
scaling a copy of the scenario (:func:`scaled`), whose
:class:`~motioncone.mujoco.simulation.Simulation` is the world.

- **Closed loop**: the core's ``motioncone.Controller`` on the file's
  values is fed the object's pose in the grasp with seeded Gaussian noise
  at its rate; each command's twist is followed for its duration,
  re-anchored at the object's pose when it starts; a new pusher is
  switched to as in the replay (idealised, ``simulation.py``). The loop
  ends when the controller says done or gives up.
- **Open loop**: one plan at the file's values (nominal, or robust over
  the box) replayed blind at its own timing (1 s per edge), anchored at
  each push's start; the observations are recorded, never used.

Either way the verdict is the true pose when the task ends, the last
pusher still touching (as the controller and the core's ideal world judge
it); ``released`` is the pose after that pusher is taken away and the
object has rested in the fingers alone (``held``: still within tolerance). :meth:`Run.as_dict` is the run file
(``RUN-FORMAT.md``, DESIGN §4.1).
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

import motioncone

import mujoco as _mj

from . import scene as _scene
from .result import Outcome, Pose
from .simulation import Simulation, display, integrate, si, within

__all__ = ["Run", "run", "scaled", "to_json", "factors_of", "FACTORS", "DEFAULT_BOX"]

#: The truth's factors, in the run file's order.
FACTORS = ("friction", "grip", "mass")
#: The box of a robust open-loop plan when the file has no ``[uncertainty]``.
DEFAULT_BOX = {"friction": 0.3, "grip": 0.3, "mass": 0.3}
#: Open-loop plans are searched this long at most (the iteration budget
#: decides on any machine that is not very slow).
PLAN_BUDGET_MS = 60_000

#: The closed loop's default ``max_time`` (s): a safety net; the controller
#: itself gives up after 30 replans.
MAX_TIME = 120.0

ScenarioLike = Union["motioncone.Scenario", str, "os.PathLike[str]"]


def factors_of(truth: Optional[Mapping[str, float]], name: str = "truth") -> Dict[str, float]:
    """``{"friction", "grip", "mass"}`` from ``truth`` (keys left out are
    1), each a finite positive number, or a ``ValueError`` naming it."""
    out = {k: 1.0 for k in FACTORS}
    if truth is None:
        return out
    if not isinstance(truth, Mapping):
        raise ValueError(f"{name}: expected a dict of friction, grip, mass factors, got {type(truth).__name__}")
    for k, v in truth.items():
        if k not in FACTORS:
            raise ValueError(f"{name}: unknown factor {k!r}; the factors are friction, grip, mass")
        try:
            x = float(v)
        except (TypeError, ValueError):
            raise ValueError(f"{name}: {k}: {v!r} is not a number") from None
        if not (math.isfinite(x) and x > 0):
            raise ValueError(f"{name}: {k}: {v!r} must be a finite factor > 0")
        out[k] = x
    return out


def scaled(scenario: "motioncone.Scenario", truth: Mapping[str, float]) -> "motioncone.Scenario":
    """A copy of ``scenario`` with the factors applied: ``friction`` on the
    fingers' and every pusher's friction, ``grip`` on the grip, ``mass``
    on the mass (as the core's ``control::scaled``)."""
    f = factors_of(truth)
    d = scenario.to_dict()
    frictions = {"finger": d["grasp"]["friction"] * f["friction"]}
    for p in d["pusher"]:
        frictions[p["name"]] = p["friction"] * f["friction"]
    return scenario.with_(
        grip=scenario.grip * f["grip"], frictions=frictions, mass=d["object"]["mass"] * f["mass"]
    )


def _load(scenario: ScenarioLike) -> "motioncone.Scenario":
    if isinstance(scenario, motioncone.Scenario):
        return scenario
    if isinstance(scenario, (str, os.PathLike)):
        return motioncone.Scenario.load(os.fspath(scenario))
    raise ValueError(f"scenario: expected a Scenario or a path, got {type(scenario).__name__}")


def _triple(p: Sequence[float]) -> List[float]:
    return [float(x) for x in p]


@dataclass
class Run(Outcome):
    """A closed- or open-loop execution in MuJoCo (mm, mm, deg, s)."""

    #: The scenario's file (its path as given, or ``Scenario.source``) and
    #: the SHA-256 of its contents as a plan report records it.
    scenario_file: str = ""
    scenario_hash: str = ""
    #: Closed loop (the controller) or open loop (a plan replayed blind).
    closed_loop: bool = True
    #: The true factors on the file's values.
    truth: Dict[str, float] = field(default_factory=dict)
    #: The observation noise (mm, deg), the seed and the rate (Hz).
    noise: Tuple[float, float] = (0.0, 0.0)
    seed: int = 0
    rate_hz: float = 100.0
    #: The task's start.
    start: Pose = (0.0, 0.0, 0.0)
    #: The first plan's poses (open loop: the plan); whether it was robust.
    planned: List[Pose] = field(default_factory=list)
    robust_plan: bool = False
    #: Every replan (the run file's form), in time order.
    replans: List[Dict[str, Any]] = field(default_factory=list)
    #: One row per observation (the run file's form).
    trace: List[Dict[str, Any]] = field(default_factory=list, repr=False)
    #: The controller's last estimate (``Controller.estimate``), or None.
    estimate: Optional[Dict[str, Any]] = None
    #: Why the controller stopped short, or None.
    gave_up: Optional[str] = None
    #: MuJoCo's version.
    simulator: str = ""
    #: The true pose after the last pusher was taken away and the object
    #: rested in the fingers alone (``settle`` s): where a goal the fingers
    #: cannot hold at the truth shows.
    released: Pose = (0.0, 0.0, 0.0)

    @property
    def held(self) -> bool:
        """``released`` is within the tolerance too: the fingers alone hold
        the object at the goal."""
        return within(self.released, self.goal, self.tolerance)

    def as_dict(self, trace: bool = True) -> Dict[str, Any]:
        """The run file (``RUN-FORMAT.md``): JSON-ready, every number
        finite; without ``trace`` the ``trace`` list is empty."""
        return {
            "kind": "motioncone.run",
            "version": 1,
            "scenario_file": self.scenario_file,
            "scenario_hash": self.scenario_hash,
            "simulator": self.simulator,
            "closed_loop": self.closed_loop,
            "truth": {k: self.truth[k] for k in FACTORS},
            "noise": {"mm": self.noise[0], "deg": self.noise[1]},
            "seed": self.seed,
            "rate_hz": self.rate_hz,
            "units": {"t": "s", "pose": "mm, mm, deg", "twist": "mm/s, mm/s, deg/s"},
            "start": _triple(self.start),
            "goal": _triple(self.goal),
            "tolerance": _triple(self.tolerance),
            "planned": [_triple(p) for p in self.planned],
            "final": _triple(self.final),
            "within_tolerance": self.within_tolerance,
            "released": _triple(self.released),
            "held": self.held,
            "robust_plan": self.robust_plan,
            "gave_up": self.gave_up,
            "estimate": None
            if self.estimate is None
            else {k: float(self.estimate[k]) for k in FACTORS},
            "sim_time_s": self.sim_time_s,
            "wall_time_s": self.wall_time_s,
            "replans": self.replans,
            "trace": self.trace if trace else [],
        }


def to_json(doc: Mapping[str, Any]) -> str:
    """A run file's text: one line per top-level field, per replan and per
    trace row (diffable, a quarter of ``indent``'s size); a non-finite
    number is refused (``ValueError``)."""
    lines = ["{"]
    items = list(doc.items())
    for i, (k, v) in enumerate(items):
        comma = "," if i < len(items) - 1 else ""
        if k in ("planned", "replans", "trace") and v:
            lines.append(f" {json.dumps(k)}: [")
            for j, x in enumerate(v):
                sep = "," if j < len(v) - 1 else ""
                lines.append("  " + json.dumps(x, separators=(",", ":"), allow_nan=False) + sep)
            lines.append(" ]" + comma)
        else:
            lines.append(f" {json.dumps(k)}: {json.dumps(v, allow_nan=False)}{comma}")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _row(
    t: float,
    observed: Sequence[float],
    true: Sequence[float],
    planned: Optional[Sequence[float]],
    pusher: Optional[str],
    twist: Optional[Sequence[float]],
    replan: bool,
    estimate: Optional[Mapping[str, float]],
) -> Dict[str, Any]:
    return {
        # The clock is a sum of durations: 9 decimals drop its rounding.
        "t": round(float(t), 9),
        "observed": _triple(observed),
        "true": _triple(true),
        "planned": None if planned is None else _triple(planned),
        "pusher": pusher,
        "twist": None if twist is None else _triple(twist),
        "replan": replan,
        "estimate": None if estimate is None else {k: float(estimate[k]) for k in FACTORS},
        # Beyond version 1's fields (readers ignore it): the slip rate at
        # the pusher while this row's command was followed (mm/s).
        "slip_mm_s": 0.0,
    }


def _replan_entry(log: Mapping[str, Any], path: Sequence[Sequence[float]]) -> Dict[str, Any]:
    reason = log["reason"]
    mode = None
    if reason not in ("deviation", "short"):
        reason, mode = "outcome", reason
    return {
        "t": round(float(log["t"]), 9),
        "reason": reason,
        "mode": mode,
        "from": _triple(log["pose"]),
        "robust": bool(log["robust"]),
        "found": bool(log["found"]),
        "repaired": bool(log["repaired"]),
        "path": [_triple(p) for p in path],
    }


def run(
    scenario: ScenarioLike,
    truth: Optional[Mapping[str, float]] = None,
    closed_loop: bool = True,
    noise: Tuple[float, float] = (0.05, 0.05),
    seed: int = 0,
    *,
    robust: Optional[bool] = None,
    plan: Optional[Dict[str, Any]] = None,
    uncertainty: Optional[Mapping[str, float]] = None,
    estimate: bool = True,
    rate_hz: float = 100.0,
    iterations: Optional[int] = None,
    max_time: Optional[float] = None,
    slow: float = 1.0,
    switch_rest: Optional[float] = None,
    settings: Optional[_scene.Settings] = None,
) -> Run:
    """Execute ``scenario``'s task (a ``Scenario`` or a path) in MuJoCo at
    ``truth`` (factors on the file's values; keys left out are 1).

    ``noise`` is the observations' standard deviation (mm on X and Z, deg
    on θ), drawn from ``numpy.random.default_rng(seed)``; ``seed`` also
    seeds every plan. ``rate_hz`` is how often the object is observed (on
    the controller's clock). ``uncertainty`` is the box (relative
    half-widths) the estimate lives in and a robust plan is made for
    (default the file's ``[uncertainty]``, else ±30 % each).

    Closed loop: ``robust`` (default True) lets the controller try plans
    robust over its credible box first; ``estimate`` learns the factors; ``iterations`` is
    each plan's budget; ``max_time`` (s, default 120) stops a loop that
    never ends. Open loop
    (``closed_loop=False``): ``plan`` is the plan document to replay
    (default: planned here at the file's values with ``seed``, robust over
    the box when ``robust``, default False; a ``ValueError`` when no plan is found).
    ``slow`` stretches MuJoCo's time per followed second (the same motion,
    slower); ``switch_rest`` is how long the object rests in the fingers
    alone between two pushers (default 0.1 s, as the replay; 0: a
    hand-over).
    """
    wall = time.perf_counter()
    nominal = _load(scenario)
    source = os.fspath(scenario) if isinstance(scenario, (str, os.PathLike)) else nominal.source
    f = factors_of(truth)
    try:
        mm, deg = (float(x) for x in noise)
    except (TypeError, ValueError):
        raise ValueError(f"noise: {noise!r} is not a pair (mm, deg)") from None
    if not (math.isfinite(mm) and math.isfinite(deg) and mm >= 0 and deg >= 0):
        raise ValueError(f"noise: ({mm}, {deg}) is not a standard deviation; give (mm, deg), each finite and ≥ 0")
    if not (isinstance(seed, int) and seed >= 0):
        raise ValueError(f"seed: {seed!r} must be a whole number ≥ 0")
    if not (math.isfinite(rate_hz) and 0 < rate_hz <= 1e4):
        raise ValueError(f"rate_hz: {rate_hz} is out of range (0, 10000]")
    # The controller and the planner check the box's keys and values by name.
    box = dict(uncertainty) if uncertainty is not None else None
    sim = Simulation(scaled(nominal, f), slow=slow, switch_rest=switch_rest, settings=settings, where=source)
    rng = np.random.default_rng(seed)
    sigma = np.array([mm, mm, deg])

    def observe() -> Tuple[Pose, Pose]:
        true = sim.pose_in_grasp()
        return true, tuple(np.asarray(true) + rng.normal(0.0, 1.0, 3) * sigma)  # type: ignore[return-value]

    result = Run(
        final=(0.0, 0.0, 0.0),
        goal=nominal.goal,
        tolerance=nominal.tolerance,
        sim_time_s=0.0,
        wall_time_s=0.0,
        scenario_file=source,
        scenario_hash=nominal.sha256,
        closed_loop=closed_loop,
        truth=f,
        noise=(mm, deg),
        seed=seed,
        rate_hz=float(rate_hz),
        start=nominal.start,
        simulator=f"mujoco {_mj.__version__}",
    )
    if closed_loop:
        _closed(result, nominal, sim, observe, box, robust is not False, estimate, iterations, max_time)
    else:
        _open(result, nominal, sim, observe, plan, box, bool(robust), seed, iterations)
    # The verdict is where the task ended, the last pusher still touching
    # (as the controller and the core's ideal world judge it); then the
    # pusher is taken away and the object rests in the fingers alone.
    result.final = sim.pose_in_grasp()
    sim.release()
    result.released = sim.pose_in_grasp()
    result.sim_time_s = sim.sim_time
    result.wall_time_s = time.perf_counter() - wall
    return result


def _closed(
    result: Run,
    nominal: "motioncone.Scenario",
    sim: Simulation,
    observe: Any,
    box: Optional[Dict[str, float]],
    robust: bool,
    estimate: bool,
    iterations: Optional[int],
    max_time: Optional[float],
) -> None:
    c = motioncone.Controller(
        nominal,
        seed=result.seed,
        uncertainty=box,
        estimate=estimate,
        noise=result.noise,
        rate_hz=result.rate_hz,
        robust=robust,
        iterations=iterations,
    )
    result.planned = list(c.plan)
    result.robust_plan = False
    if max_time is None:
        max_time = MAX_TIME
    while True:
        true, seen = observe()
        before = c.replans
        command = c.step(seen, sim.time)
        log = c.replan_log
        for entry in log[before:]:
            result.replans.append(_replan_entry(entry, c.plan))
        e = c.estimate if estimate else None
        row = _row(
            sim.time,
            seen,
            true,
            c.predicted,
            command.pusher,
            None if command.pusher is None else command.twist,
            c.replans > before,
            e,
        )
        result.trace.append(row)
        if command.pusher is None:
            result.gave_up = c.gave_up
            break
        if sim.time >= max_time:
            result.gave_up = f"the loop ran past max_time = {max_time:g} s"
            break
        sim.switch_to(command.pusher)
        row["slip_mm_s"] = sim.follow(command.twist, command.duration)
    result.estimate = c.estimate if estimate else None


def _open(
    result: Run,
    nominal: "motioncone.Scenario",
    sim: Simulation,
    observe: Any,
    plan: Optional[Dict[str, Any]],
    box: Optional[Dict[str, float]],
    robust: bool,
    seed: int,
    iterations: Optional[int],
) -> None:
    if plan is None:
        kw: Dict[str, Any] = {"seed": seed, "budget_ms": PLAN_BUDGET_MS}
        if iterations is not None:
            kw["iterations"] = iterations
        if robust:
            kw.update(robust=True, uncertainty=box or DEFAULT_BOX)
        plan = dict(nominal.plan(**kw))
        if not plan.get("found"):
            kind = "robust" if robust else "nominal"
            raise ValueError(f"{result.scenario_file}: no {kind} plan found (seed {seed}): nothing to replay open loop")
    path = plan["path"]
    result.planned = [tuple(st["pose"]) for st in path]  # type: ignore[misc]
    result.robust_plan = "uncertainty" in (plan.get("settings") or {})
    steps = max(1, round(result.rate_hz))
    for e in range(1, len(path)):
        pusher, twist = path[e]["pusher"], path[e]["twist"]
        q0 = si(path[e - 1]["pose"])
        sim.switch_to(pusher)
        for j in range(steps):
            true, seen = observe()
            planned = display(integrate(q0, si(twist), j / steps, sim.at, sim.com))
            row = _row(sim.time, seen, true, planned, pusher, twist, False, None)
            result.trace.append(row)
            row["slip_mm_s"] = sim.follow(twist, 1.0 / steps, reanchor=False)
    true, seen = observe()
    result.trace.append(_row(sim.time, seen, true, result.planned[-1], None, None, False, None))
