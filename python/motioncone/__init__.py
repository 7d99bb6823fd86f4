"""Motion cones for prehensile pushing (Chavan-Dafle et al., RSS 2018): the
mechanics of the motioncone Rust core, with NumPy arrays in the units of the
``mcone`` tool (mm, g, N, deg; twists in mm/s, mm/s, deg/s).

Everything here is the compiled extension ``motioncone._motioncone``
re-exported (its stubs are in ``_motioncone.pyi``), and ``Plan``, the plan
report with its methods (``plan.py``). The optional extra
``motioncone.mujoco`` (``pip install './python[mujoco]'``) replays a plan in
the MuJoCo physics engine. ``Controller`` closes the loop (DESIGN §4.1):
observations of the object in, commands out, from any simulator or robot.
The ``mcone`` console script (``_cli.py``) runs the command-line tool.
"""

from ._motioncone import (
    STICK_TOL,
    Command,
    Cone,
    Controller,
    Scenario,
    __version__,
    plan_scenario,
    pusher_color,
    read_plan,
    replay,
    trajectory,
)
from .plan import Plan, load_plan

__all__ = [
    "STICK_TOL",
    "Command",
    "Cone",
    "Controller",
    "Plan",
    "Scenario",
    "__version__",
    "load_plan",
    "plan_scenario",
    "pusher_color",
    "read_plan",
    "replay",
    "trajectory",
]
