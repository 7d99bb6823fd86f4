"""What every MuJoCo execution of a task ends with, shared by a plan's
replay (``replay.py``) and a run of the closed or open loop (``execution.py``):
the true final pose, the task's goal and tolerance, the verdict and the
clocks."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

from .simulation import within

Pose = Tuple[float, float, float]


@dataclass
class Outcome:
    """The end of an execution (mm, mm, deg)."""

    #: The object's pose in the grasp at the end (simulated, true).
    final: Pose
    #: The task's goal and tolerance.
    goal: Pose
    tolerance: Pose
    #: MuJoCo's simulated seconds and the wall-clock seconds.
    sim_time_s: float
    wall_time_s: float

    @property
    def within_tolerance(self) -> bool:
        """Every component of ``final − goal`` within ``tolerance`` (the
        planner's goal test)."""
        return within(self.final, self.goal, self.tolerance)

    @property
    def error(self) -> Pose:
        """``final − goal``."""
        return tuple(f - g for f, g in zip(self.final, self.goal))  # type: ignore[return-value]
