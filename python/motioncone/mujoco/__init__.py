"""Tasks executed in MuJoCo: ``motioncone.mujoco.replay(plan)`` replays a
plan document blind (``replay.py``); ``motioncone.mujoco.run(scenario,
truth=…, closed_loop=True)`` runs the core's closed loop — or, with
``closed_loop=False``, a plan blind — at true parameters the planner does not
know (``execution.py``, issue 27); both drive a :class:`Simulation` of the
scenario's grasp (``simulation.py``; the scene is ``scene.py``, the
outline's convex pieces ``outline.py``).

Install with ``pip install './python[mujoco]'``; run as
``python -m motioncone.mujoco PLAN.json`` or ``python -m motioncone.mujoco
SCENARIO.toml --closed-loop --truth friction=0.7,grip=0.7,mass=1.3`` (exit 0
within the task's tolerance, 1 not, 2 on bad input).
"""

from __future__ import annotations

try:
    import mujoco as _mj  # noqa: F401
except ImportError as e:  # pragma: no cover - depends on the environment
    raise ImportError(
        "motioncone.mujoco needs the MuJoCo package: pip install './python[mujoco]'"
    ) from e

from .replay import PushSlip, Replay, load_plan, replay
from .result import Outcome
from .execution import Run, run, scaled, to_json
from .simulation import Simulation

__all__ = ["Outcome", "PushSlip", "Replay", "Run", "Simulation", "load_plan", "replay", "run", "scaled", "to_json"]
