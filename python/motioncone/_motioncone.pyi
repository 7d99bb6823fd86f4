"""Type stubs of ``motioncone._motioncone``, the compiled core of ``motioncone``.

Units are those of the ``mcone`` tool (DESIGN §2): poses (X mm, Z mm, θ deg),
twists (vx mm/s, vz mm/s, ω deg/s), wrenches (N, N, N·mm), forces N per
finger. Cone edges and curved rays are directions scaled to
``|(vx, vz, ω·L)| = 1 mm/s`` (ω in rad/s, ``L`` the object's radius of
gyration), exactly as ``mcone cone --json`` prints them. Refused input raises
``ValueError`` with the message ``mcone`` prints (``file: field: reason``),
also for a zero or non-finite twist (``twists: row 2: [0, 0, 0] is the zero
twist; …``) and a negative seed or count (never ``OverflowError``).
"""

from os import PathLike
from typing import Any, Optional, Sequence, Tuple, Union, final

import numpy as np
import numpy.typing as npt

from .plan import Plan

__all__ = [
    "Scenario",
    "Cone",
    "trajectory",
    "plan_scenario",
    "read_plan",
    "replay",
    "mcone",
    "pusher_color",
    "Controller",
    "Command",
    "__version__",
    "STICK_TOL",
]

__version__: str
#: Margin (a cosine) below which a push counts as slipping (DESIGN §3.4).
STICK_TOL: float

_Pose = Tuple[float, float, float]
_ArrayLike = npt.ArrayLike
#: A number, or an array of them (NumPy broadcasting).
_Numbers = Union[float, npt.ArrayLike]
_Bools = Union[npt.NDArray[np.bool_], bool]
_Floats = Union[npt.NDArray[np.float64], float]

@final
class Cone:
    """One pusher's motion cone at one pose and grip (DESIGN §3.5)."""

    @property
    def pusher(self) -> str:
        """The pusher's name."""
    @property
    def kind(self) -> str:
        """``"line"`` or ``"point"``."""
    @property
    def friction(self) -> float:
        """The pusher's Coulomb coefficient."""
    @property
    def grip(self) -> float:
        """The grip force per finger (N) the cone was built at."""
    @property
    def holds(self) -> bool:
        """True when the grasp holds the object (else ``edges`` is empty)."""
    @property
    def generators(self) -> npt.NDArray[np.float64]:
        """Unit-force wrench generators (k×3, N, N, N·mm), DESIGN §3.2."""
    @property
    def facets(self) -> list[Tuple[int, int]]:
        """Facets of the wrench cone as generator index pairs, cyclic."""
    @property
    def edges(self) -> npt.NDArray[np.float64]:
        """Polyhedral edges, one per generator (k×3 scaled directions)."""
    @property
    def gravity_free_edges(self) -> npt.NDArray[np.float64]:
        """Edges of the gravity-free cone, scaled as ``edges``."""
    def curved(self, samples: int = 16) -> npt.NDArray[np.float64]:
        """The exact cone's boundary: ``samples`` rays per face, stacked (k×3)."""
    def contains(self, twists: _ArrayLike) -> Union[npt.NDArray[np.bool_], bool]:
        """Polyhedral membership of each row of an n×3 array of twists."""
    def sticks(self, twists: _ArrayLike) -> Union[npt.NDArray[np.bool_], bool]:
        """The exact stick test of each row of an n×3 array of twists."""
    def cut(
        self, omega: float = 0.0, radius: float = 25.0, kind: str = "exact"
    ) -> list[npt.NDArray[np.float64]]:
        """The cone cut by the plane ωy = ``omega`` (deg/s) over the disc of
        ``radius`` (mm/s): closed polylines, each an (n, 2) array of (Vx, Vz)
        in mm/s; outer boundaries counter-clockwise, holes clockwise.
        ``kind``: ``"exact"``, ``"polyhedral"`` or ``"gravity_free"``
        (DESIGN §3.9)."""

@final
class Scenario:
    """A validated scenario: object, grasp, gravity, pushers, task (DESIGN §5)."""

    @staticmethod
    def load(path: Union[str, PathLike[str]]) -> Scenario:
        """Load and validate a scenario TOML file."""
    @staticmethod
    def from_toml(text: str, source: str = "<string>") -> Scenario:
        """Parse and validate scenario TOML; ``source`` names it in errors."""
    @staticmethod
    def from_dict(d: dict[str, Any], source: str = "<dict>") -> Scenario:
        """A scenario from a dict of the file's tables and keys, in file
        units, validated as a file is (errors name the field as a file's)."""
    def to_dict(self) -> dict[str, Any]:
        """The scenario as the dict ``from_dict`` takes (file units)."""
    def to_toml(self) -> str:
        """The scenario as a TOML file ``mcone`` reads back (DESIGN §5.9)."""
    def with_(
        self,
        grip: Optional[float] = None,
        frictions: Optional[dict[str, float]] = None,
        pusher: Optional[dict[str, Any]] = None,
        mass: Optional[float] = None,
    ) -> Scenario:
        """A changed copy, validated as a file is: ``grip`` (N per finger),
        ``mass`` (g), ``frictions`` by name (``"finger"`` or a pusher's),
        ``pusher`` (a pusher's table: replaces the one of its name, or is
        added)."""
    @property
    def source(self) -> str:
        """The path or source name."""
    @property
    def object(self) -> str:
        """The object's display name."""
    @property
    def pushers(self) -> list[str]:
        """The pushers' names, in file order."""
    @property
    def start(self) -> _Pose:
        """The task's start pose (mm, mm, deg)."""
    @property
    def goal(self) -> _Pose:
        """The task's goal pose (mm, mm, deg)."""
    @property
    def tolerance(self) -> _Pose:
        """The goal tolerance (mm, mm, deg)."""
    @property
    def grip(self) -> float:
        """The file's grip force per finger (N)."""
    @property
    def sha256(self) -> str:
        """SHA-256 of the scenario as a plan report records it (``scenario_sha256``)."""
    @property
    def characteristic_length(self) -> float:
        """The object's radius of gyration ``L`` (mm)."""
    def support(
        self, pose: Optional[_ArrayLike] = None, grip: Optional[_Numbers] = None
    ) -> dict[str, Any]:
        """Limit-surface semi-axes ``force`` (N) and ``moment`` (N·mm), the
        support offset ``d`` (mm), the gravity wrench, ``grip``, ``holds``
        and ``min_grip_to_hold`` at a pose and grip; with arrays of poses
        (…×3) and grips, each an array of their broadcast shape."""
    def cone(
        self,
        pusher: str,
        pose: Optional[_ArrayLike] = None,
        grip: Optional[float] = None,
    ) -> Cone:
        """The motion cone of ``pusher`` at one ``pose`` and ``grip``."""
    def sticks(
        self,
        pusher: str,
        twists: _ArrayLike,
        pose: Optional[_ArrayLike] = None,
        grip: Optional[_Numbers] = None,
        uncertainty: Optional[dict[str, float]] = None,
    ) -> _Bools:
        """The exact stick test (DESIGN §3.4) of each twist (…×3) at each
        pose (…×3) and grip, broadcast as NumPy does: a bool array of the
        broadcast shape, one bool for single values. A zero or non-finite
        twist raises ``ValueError`` naming its row. With ``uncertainty``
        (``mcone check --uncertainty``), whether it sticks for every
        friction, grip and mass in the box (``robust_sticks``)."""
    def robust_curved(
        self,
        pusher: str,
        uncertainty: dict[str, float],
        pose: Optional[_ArrayLike] = None,
        grip: Optional[float] = None,
        samples: int = 16,
    ) -> npt.NDArray[np.float64]:
        """The robust cone's sampled boundary over the box (DESIGN §3.7), as
        ``mcone cone --uncertainty``'s ``robust.curved``, flattened to n×3
        (0×3 when the box does not hold the object)."""
    def certain(
        self,
        pusher: str,
        twists: _ArrayLike,
        pose: Optional[_ArrayLike] = None,
        grip: Optional[_Numbers] = None,
    ) -> _Bools:
        """Whether sticking is each push's only consistent outcome (DESIGN
        §3.8): ``mcone check``'s ``certain``; broadcast as ``sticks``."""
    def outcomes(
        self,
        pusher: str,
        twists: _ArrayLike,
        pose: Optional[_ArrayLike] = None,
        grip: Optional[_Numbers] = None,
    ) -> list[Any]:
        """Every consistent outcome of each push (DESIGN §3.8), as ``mcone
        check --json``'s ``outcomes``: per twist a list of ``{"mode",
        "twist", "force"}`` (mm/s, mm/s, deg/s; N, N, N·mm); one list for a
        single twist, else nested lists of the broadcast shape."""
    def grip_interval(
        self,
        pusher: str,
        twist: _ArrayLike,
        pose: Optional[_ArrayLike] = None,
        uncertainty: Optional[dict[str, float]] = None,
    ) -> Union[Optional[Tuple[float, float]], npt.NDArray[np.float64]]:
        """Grips (N) at which ``twist`` sticks: ``(lo, hi)``, ``hi`` may be
        inf, or ``None``; for arrays of twists and poses (broadcast), an
        array of the broadcast shape × 2 with NaN where no grip sticks. A
        zero or non-finite twist raises ``ValueError``. With
        ``uncertainty``, the grips at which it sticks over the whole box
        (``mcone check``'s ``robust_grip_interval``)."""
    def min_grip(self, pose: Optional[_ArrayLike] = None) -> _Floats:
        """The smallest grip (N) at which the support holds the object; an
        array of the poses' batch shape for poses …×3."""
    def plan(
        self,
        seed: int = 0,
        budget_ms: int = 1000,
        baseline: bool = False,
        iterations: Optional[int] = None,
        grip: Optional[float] = None,
        certain: bool = False,
        robust: bool = False,
        uncertainty: Optional[dict[str, float]] = None,
        tree: bool = False,
        cost_threshold: Optional[float] = None,
        baseline_samples: Optional[int] = None,
        start: Optional[_ArrayLike] = None,
        goal: Optional[_ArrayLike] = None,
        diagnose: bool = False,
        monte_carlo: Optional[int] = None,
    ) -> Plan:
        """A regrasp plan: the report ``mcone plan --json`` prints, as a
        ``Plan`` (a dict with ``trajectory``, ``replay``, ``scenario`` and
        ``to_json``); ``baseline_samples`` is ``--baseline-samples``;
        ``certain=True`` is ``--certain`` (certain pushes only),
        ``uncertainty={"friction": F, "grip": G, "mass": M}`` is
        ``--uncertainty`` (replaces the file's table; keys left out are 0),
        ``robust=True`` is ``--robust``, ``tree=True`` is ``--tree``,
        ``cost_threshold`` is ``--cost-threshold``, ``start`` and ``goal``
        (mm, mm, deg) are ``--start`` and ``--goal`` (recorded in ``task``),
        ``diagnose=True`` is ``--diagnose`` (``diagnosis``; always there
        when no plan is found) and ``monte_carlo=N`` is ``--monte-carlo N``
        (``monte_carlo``)."""
    def validate(
        self,
        pushes: int = 2000,
        seed: int = 0,
        refine: Optional[Sequence[int]] = None,
        pusher: Optional[str] = None,
        pose: Optional[_Pose] = None,
        grip: Optional[float] = None,
    ) -> dict[str, Any]:
        """The 2000-push experiment: what ``mcone validate --json`` prints;
        ``refine`` the refined cones' rays per facet (default ``(1,)``)."""

def trajectory(
    plan: dict[str, Any],
    samples: int = 10,
    rate_hz: Optional[float] = None,
    speed: Optional[float] = None,
) -> dict[str, Any]:
    """The plan's timed waypoints (DESIGN §6.6).

    As ``mcone plan --replay PLAN --trajectory FILE [--rate HZ] [--speed
    MM_PER_S]`` writes them, from the document's own path: a row at every
    tick ``t = k / rate_hz`` (default ``samples`` per edge) plus each push's
    first and last pose; with ``speed`` (mm/s in the planner's metric) each
    edge lasts its length over the speed instead of 1 s. ``t`` (s), ``push``
    (0-based), ``pusher`` (names), ``switch`` (bool), ``gripper`` (n×3: x
    mm, z mm, θ deg in the push's pusher frame) and ``object`` (n×3: the
    object in the grasp, mm, mm, deg). A missing or malformed field of
    ``plan``, or a rate or speed out of ``mcone``'s range, raises
    ``ValueError`` naming it.
    """

def plan_scenario(plan: dict[str, Any]) -> Scenario:
    """The scenario a plan document was planned on (its ``scenario_file``).

    Its ``scenario_sha256`` is checked, as ``mcone plan --replay`` does.
    """

def read_plan(path: Union[str, PathLike[str]]) -> dict[str, Any]:
    """The plan report at ``path`` as a dict (``motioncone.load_plan`` wraps
    it in a ``Plan``), checked as ``mcone plan --replay`` checks it (a plan,
    its scenario's hash, its path following from its twists);
    ``ValueError`` in ``mcone``'s words naming the field."""

def replay(plan: dict[str, Any]) -> dict[str, Any]:
    """Re-plan a plan document from what it records and compare, as
    ``mcone plan --replay PLAN --json``: ``identical``,
    ``first_difference``, ``scenario_file_unchanged``,
    ``scenario_sha256_on_disk``, ``why`` (that the scenario on disk hashes
    differently, when it does and the replay differs), ``report``."""

def pusher_color(name: str) -> tuple[float, float, float]:
    """The colour every motioncone picture gives the pusher called
    ``name``: (r, g, b) in [0, 1], by name alone; never purple."""

def mcone(argv: list[str]) -> int:
    """Run the ``mcone`` command-line tool with ``argv`` (program name first);
    its exit code. The ``mcone`` console script calls this."""
    ...

@final
class Command:
    """What to do until the next observation (DESIGN §4.1): push against
    ``pusher`` (a name; ``None`` when done or given up), following ``twist``
    — the object's twist relative to the gripper if the push sticks, (mm/s,
    mm/s, deg/s) — for ``duration`` seconds; ``done`` when the object is
    within the task's tolerance at the end of a plan."""

    pusher: Optional[str]
    twist: Tuple[float, float, float]
    duration: float
    done: bool

@final
class Controller:
    """The closed loop (DESIGN §4.1): observe the object in the grasp, learn
    the friction, grip and mass factors from what each push did, and plan
    again when the plan's prediction fails. Usable from any simulator or
    robot loop: ``command = controller.step(pose, t)``, follow
    ``command.twist`` against ``command.pusher`` for ``command.duration``
    seconds, observe again."""

    def __new__(
        cls,
        scenario: Scenario,
        seed: int = 0,
        uncertainty: Optional[dict[str, float]] = None,
        estimate: bool = True,
        noise: Tuple[float, float] = (0.05, 0.05),
        rate_hz: float = 100.0,
        robust: bool = True,
        iterations: Optional[int] = None,
    ) -> "Controller":
        """``uncertainty`` is the box the estimate lives in (relative
        half-widths; ``None``: the file's ``[uncertainty]``, else ±30 %
        each); ``noise`` the observations' standard deviation (mm, deg);
        ``rate_hz`` how often commands ask to be observed; ``robust`` tries a
        plan robust over the estimate's credible box first; ``iterations``
        each plan's budget (default 20000). Plans are seeded ``seed + k``."""
    def step(self, pose: _Pose, t: float) -> Command:
        """The measured pose (X mm, Z mm, θ deg) at time ``t`` (s) in; the
        command to follow until the next observation out."""
    @property
    def estimate(self) -> dict[str, Any]:
        """``{"friction", "grip", "mass"}``: posterior means of the factors
        on the file's values; ``"credible"``: per factor its 5–95 % interval."""
    @property
    def replans(self) -> int:
        """How many times it has planned again."""
    @property
    def replan_log(self) -> list[dict[str, Any]]:
        """Every replan: ``t``, ``reason``, ``pose``, ``robust``, ``found``,
        ``repaired``."""
    @property
    def predicted(self) -> Optional[_Pose]:
        """Where the plan predicted the object at the last observation."""
    @property
    def plan(self) -> list[_Pose]:
        """The poses of the plan being followed (1 s per edge)."""
    @property
    def gave_up(self) -> Optional[str]:
        """Why it stopped short of the goal, or ``None``."""
