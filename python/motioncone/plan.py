"""``motioncone.Plan``: a plan report (what ``mcone plan --json`` prints) with
the operations ``mcone`` offers on one: its timed waypoints, a replay, its
scenario and its JSON text. A ``Plan`` is a ``dict``, so code that reads the
report's keys works unchanged; ``load_plan`` reads one from a file."""

import json
import os
from typing import Any, Dict, Optional, Union

import numpy as np
import numpy.typing as npt

from ._motioncone import Scenario, plan_scenario, read_plan, replay, trajectory


class Plan(dict):
    """A plan report (DESIGN §6.4, §6.6) and what can be done with it."""

    def trajectory(
        self, rate_hz: Optional[float] = None, speed: Optional[float] = None, samples: int = 10
    ) -> Dict[str, Any]:
        """The timed waypoints, as ``mcone plan --trajectory FILE --rate HZ
        --speed MM_PER_S`` writes them (see ``motioncone.trajectory``)."""
        return trajectory(self, samples=samples, rate_hz=rate_hz, speed=speed)

    def replay(self) -> Dict[str, Any]:
        """Re-plan from what the report records and compare, as ``mcone plan
        --replay PLAN --json``: ``identical``, ``first_difference``,
        ``scenario_file_unchanged`` and the replayed ``report``."""
        return replay(self)

    def path_array(self) -> "npt.NDArray[np.float64]":
        """The path's poses, start first, as an n×3 float array (X mm, Z mm,
        θ deg): ``path[k]["pose"]`` for every ``k``."""
        return np.array([step["pose"] for step in self["path"]], dtype=np.float64).reshape(-1, 3)

    def scenario(self) -> Scenario:
        """The scenario the plan was made on (its ``scenario_file``)."""
        return plan_scenario(self)

    def to_json(self, indent: Optional[int] = 2) -> str:
        """The report as JSON text, which ``mcone plan --replay`` and
        ``load_plan`` read back."""
        return json.dumps(self, indent=indent, ensure_ascii=False)

    def __repr__(self) -> str:
        found = "found" if self.get("found") else "NOT found"
        return f"Plan({self.get('scenario')!r}, {found}, {len(self.get('pushes', []))} push(es))"


def load_plan(path: Union[str, "os.PathLike[str]"]) -> Plan:
    """The plan report saved at ``path`` (``mcone plan --json > PATH``, the
    viewer's Export JSON, ``Plan.to_json``), checked as ``mcone plan
    --replay`` checks it: an unreadable file, a document that is not a plan,
    one whose scenario does not hash as recorded, or whose path no longer
    follows from its twists (or pushes from its path) raises ``ValueError``
    in ``mcone``'s words, naming the field."""
    return Plan(read_plan(path))
