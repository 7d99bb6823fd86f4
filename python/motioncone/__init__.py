"""Motion cones for prehensile pushing (Chavan-Dafle et al., RSS 2018): the
mechanics of the motioncone Rust core, with NumPy arrays in the units of the
``mcone`` tool (mm, g, N, deg; twists in mm/s, mm/s, deg/s).

Everything here is the compiled extension ``motioncone._motioncone``
re-exported; its stubs are in ``_motioncone.pyi``. The optional extra
``motioncone.mujoco`` (``pip install './python[mujoco]'``) replays a plan in
the MuJoCo physics engine.
"""

from ._motioncone import STICK_TOL, Cone, Scenario, __version__, plan_scenario, trajectory

__all__ = ["STICK_TOL", "Cone", "Scenario", "__version__", "plan_scenario", "trajectory"]
