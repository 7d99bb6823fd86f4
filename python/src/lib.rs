//! `import motioncone`: the mechanics of motioncone-core from Python, with
//! NumPy arrays in and out.
//!
//! Every number here goes through the core: this crate only converts units
//! at the edge, exactly as the `mcone` command-line tool does (DESIGN §2,
//! §6): poses in (mm, mm, deg), twists in (mm/s, mm/s, deg/s), wrenches in
//! (N, N, N·mm), forces in N. Cone edges are directions scaled like
//! `mcone cone --json` (`|(v_x, v_z, ω·L)| = 1 mm/s`, `L` the object's radius
//! of gyration). A refused input raises `ValueError` with the message `mcone`
//! prints: `file: field: reason` for a scenario, `pose: …`, `grip: …`,
//! `pusher: …` for the arguments.

mod arrays;
mod cone;
mod documents;
mod trajectory;

use crate::arrays::{TwistRows, Twists, bools};
use crate::cone::Cone;
use crate::documents::to_python;
use motioncone_core::experiment::validate;
use motioncone_core::gravity::SupportKind;
use motioncone_core::motion_cone::ConeError;
use motioncone_core::outcome::{Contact, Mode, outcomes};
use motioncone_core::planner::{PlanError, PlannerConfig, Propagation, plan};
use motioncone_core::report::PlanReport;
use motioncone_core::scenario::{MAX_DEG, MAX_MM, UncertaintyFile, grip_refusal};
use motioncone_core::stick::{grip_interval, sticks};
use motioncone_core::units::{show_number, to_mm, twist_direction_display, twist_refusal, wrench_to_display};
use motioncone_core::validation_report::ValidationReport;
use motioncone_core::{Grasp, Pose, RobustCone, RobustScenario, Scenario as CoreScenario};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// A `ValueError` carrying `message`.
pub(crate) fn invalid(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

/// A whole-number argument (a seed, a count, a budget) as `T`: taken as a
/// Python int of any sign (`i128`), so a negative one raises `ValueError`
/// naming the argument, as `mcone` refuses `--seed -1`, and not PyO3's
/// `OverflowError` for an unsigned type.
pub(crate) fn whole<T: TryFrom<i128>>(name: &str, value: i128) -> PyResult<T> {
    if value < 0 {
        return Err(invalid(format!(
            "{name}: a whole number 0 or greater is needed, not the negative {value}"
        )));
    }
    T::try_from(value).map_err(|_| invalid(format!("{name}: {value} is too large")))
}

/// A scenario (DESIGN §5): object, grasp, gravity, pushers and task, loaded
/// from TOML and validated by the core.
#[pyclass(module = "motioncone", frozen)]
pub struct Scenario {
    inner: CoreScenario,
}

impl Scenario {
    /// The pose to work at: `pose` (mm, mm, deg) checked as `mcone --pose`
    /// checks it, or the task's start.
    fn pose(&self, pose: Option<[f64; 3]>) -> PyResult<Pose> {
        let Some(p) = pose else {
            return Ok(self.inner.task.start);
        };
        let names = ["X", "Z", "θ"];
        for (k, (&x, name)) in p.iter().zip(names).enumerate() {
            let (max, unit) = if k == 2 { (MAX_DEG, "deg") } else { (MAX_MM, "mm") };
            if x.is_nan() || x.abs() > max {
                return Err(invalid(format!(
                    "pose: {name} = {} {unit} is out of range [-{max}, {max}]",
                    show_number(x)
                )));
            }
        }
        let pose = Pose::from_display(p);
        if !self.inner.grasp_maintained(&pose) {
            return Err(invalid(format!(
                "pose: the finger patch is not wholly on the object at [{}, {}, {}] (mm, mm, deg)",
                p[0], p[1], p[2]
            )));
        }
        Ok(pose)
    }

    /// The grip (N per finger) to use: `grip` checked as `mcone --grip`
    /// checks it, or the file's `grasp.force`.
    fn grip_or_file(&self, grip: Option<f64>) -> PyResult<f64> {
        match (grip, self.inner.gravity.support()) {
            (Some(_), SupportKind::Table) => Err(invalid(
                "grip: this scenario pushes on a table, whose normal force is the object's weight",
            )),
            (Some(g), SupportKind::Fingers) => match grip_refusal(g) {
                Some(reason) => Err(invalid(format!("grip: {reason}"))),
                None => Ok(g),
            },
            (None, _) => Ok(self.inner.grasp.force),
        }
    }

    /// The support at `pose` and `grip` (both checked).
    fn grasp(&self, pose: Option<[f64; 3]>, grip: Option<f64>) -> PyResult<Grasp> {
        let pose = self.pose(pose)?;
        Ok(self.inner.grasp_at(&pose, self.grip_or_file(grip)?))
    }

    /// The index of the pusher called `name`.
    fn pusher_index(&self, name: &str) -> PyResult<usize> {
        self.inner
            .pushers
            .iter()
            .position(|p| p.name == name)
            .ok_or_else(|| {
                let names: Vec<&str> = self.inner.pushers.iter().map(|p| p.name.as_str()).collect();
                invalid(format!(
                    "pusher: no pusher \"{name}\" in {}; it has {}",
                    self.inner.source,
                    names.join(", ")
                ))
            })
    }
}

/// The parameter box of `plan(uncertainty=…)`: the keys `friction`, `grip`
/// and `mass` (left out: 0), validated by the core as `--uncertainty` is
/// (DESIGN §5.8), refusals worded as `mcone`'s after `uncertainty: `.
fn box_from_dict(
    u: &std::collections::HashMap<String, f64>,
    support: SupportKind,
) -> PyResult<motioncone_core::Uncertainty> {
    let mut file = UncertaintyFile::default();
    let mut keys: Vec<&String> = u.keys().collect();
    keys.sort();
    for key in keys {
        let slot = match key.as_str() {
            "friction" => &mut file.friction,
            "grip" => &mut file.grip,
            "mass" => &mut file.mass,
            _ => {
                return Err(invalid(format!(
                    "uncertainty: unknown key \"{key}\"; the keys are friction, grip and mass"
                )));
            }
        };
        *slot = Some(u[key]);
    }
    motioncone_core::Uncertainty::from_file(&file, support).map_err(|e| invalid(format!("uncertainty: {e}")))
}

#[pymethods]
impl Scenario {
    /// Load and validate a scenario file (TOML, DESIGN §5).
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let inner = py
            .detach(|| CoreScenario::load(&path))
            .map_err(|e| invalid(e.to_string()))?;
        Ok(Self { inner })
    }

    /// Parse and validate scenario TOML; `source` names it in error messages.
    #[staticmethod]
    #[pyo3(signature = (text, source = "<string>"))]
    fn from_toml(text: &str, source: &str) -> PyResult<Self> {
        let inner = CoreScenario::from_toml(text, source).map_err(|e| invalid(e.to_string()))?;
        Ok(Self { inner })
    }

    /// A scenario from a dict of the file's tables and keys, in its units
    /// (`{"object": {...}, "grasp": {...}, "pusher": [{...}], "task":
    /// {...}}`), validated as a file is; `source` names it in errors, which
    /// name the field as a file's would (`<dict>: object.mass: …`).
    #[staticmethod]
    #[pyo3(signature = (d, source = "<dict>"))]
    fn from_dict(py: Python<'_>, d: &Bound<'_, PyAny>, source: &str) -> PyResult<Self> {
        Ok(Self {
            inner: documents::from_dict(py, d, source)?,
        })
    }

    /// The scenario as the dict `from_dict` takes (file units; absent
    /// optional keys are `None`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.inner.file)
    }

    /// The scenario as a TOML file `mcone` reads back to the same scenario
    /// (DESIGN §5.9).
    fn to_toml(&self) -> String {
        self.inner.file.to_toml()
    }

    /// A changed copy, validated as a file is: `grip` (N per finger,
    /// `grasp.force`), `mass` (g), `frictions` (a dict of coefficients by
    /// name: `"finger"` for the grasp, else a pusher's name) and `pusher` (a
    /// pusher's table, `{"name", "a", "b" | "at", "normal", "friction"}`:
    /// replaces the pusher of that name, or is added). A refused change
    /// raises `ValueError` naming the field.
    #[pyo3(signature = (grip = None, frictions = None, pusher = None, mass = None))]
    fn with_(
        &self,
        py: Python<'_>,
        grip: Option<f64>,
        frictions: Option<std::collections::HashMap<String, f64>>,
        pusher: Option<&Bound<'_, PyAny>>,
        mass: Option<f64>,
    ) -> PyResult<Self> {
        let changes = documents::Changes {
            grip,
            mass,
            frictions,
            pusher,
        };
        Ok(Self {
            inner: documents::with_changes(py, &self.inner, &changes)?,
        })
    }

    /// Where the scenario came from (the path, or the `source` given).
    #[getter]
    fn source(&self) -> &str {
        &self.inner.source
    }

    /// The object's display name.
    #[getter]
    fn object(&self) -> &str {
        &self.inner.object.name
    }

    /// The pushers' names, in file order.
    #[getter]
    fn pushers(&self) -> Vec<String> {
        self.inner.pushers.iter().map(|p| p.name.clone()).collect()
    }

    /// The task's start pose, (X mm, Z mm, θ deg).
    #[getter]
    fn start(&self) -> (f64, f64, f64) {
        let [x, z, t] = self.inner.task.start.to_display();
        (x, z, t)
    }

    /// The task's goal pose, (X mm, Z mm, θ deg).
    #[getter]
    fn goal(&self) -> (f64, f64, f64) {
        let [x, z, t] = self.inner.task.goal.to_display();
        (x, z, t)
    }

    /// The task's tolerance on reaching the goal, (mm, mm, deg).
    #[getter]
    fn tolerance(&self) -> (f64, f64, f64) {
        let [x, z, t] = self.inner.task.tolerance.to_display();
        (x, z, t)
    }

    /// The file's grip force per finger (N); on a table the weight component.
    #[getter]
    fn grip(&self) -> f64 {
        self.inner.grasp.force
    }

    /// The object's radius of gyration about its COM (mm): the length `L`
    /// that scales cone edges.
    #[getter]
    fn characteristic_length(&self) -> f64 {
        // As `mcone cone --json` scales it, to the last bit.
        self.inner.object.characteristic_length() * 1e3
    }

    /// The support at a pose and grip, as numbers (DESIGN §3.1, §3.3): the
    /// limit surface's semi-axes `force` (N) and `moment` (N·mm), the offset
    /// `d` (mm) from the COM to the support, the gravity wrench (N, N, N·mm),
    /// the grip (N), whether it holds and the grip it needs to.
    #[pyo3(signature = (pose = None, grip = None))]
    fn support<'py>(
        &self,
        py: Python<'py>,
        pose: Option<[f64; 3]>,
        grip: Option<f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let g = self.grasp(pose, grip)?;
        let d = PyDict::new(py);
        d.set_item("force", g.surface.force)?;
        d.set_item("moment", to_mm(g.surface.moment))?;
        d.set_item("d", (to_mm(g.jacobian.d.x), to_mm(g.jacobian.d.y)))?;
        let w = wrench_to_display(g.gravity);
        d.set_item("gravity", (w[0], w[1], w[2]))?;
        d.set_item("grip", g.grip)?;
        d.set_item("holds", g.holds())?;
        d.set_item("min_grip_to_hold", g.min_grip_to_hold())?;
        Ok(d)
    }

    /// The motion cone of `pusher` at `pose` (mm, mm, deg; default the
    /// task's start) and `grip` (N per finger; default the file's).
    #[pyo3(signature = (pusher, pose = None, grip = None))]
    fn cone(&self, pusher: &str, pose: Option<[f64; 3]>, grip: Option<f64>) -> PyResult<Cone> {
        let i = self.pusher_index(pusher)?;
        let grasp = self.grasp(pose, grip)?;
        Cone::new(&self.inner, i, grasp)
    }

    /// The exact stick test (DESIGN §3.4) of every row of `twists` (n×3,
    /// mm/s, mm/s, deg/s) for `pusher`: a bool array of n. A zero or
    /// non-finite twist raises `ValueError` naming its row, as `mcone check`
    /// refuses it. A single twist (3,) gives one bool. With `uncertainty`
    /// (`{"friction": F, "grip": G, "mass": M}`, as `mcone check
    /// --uncertainty`), the robust verdict: it sticks for every friction,
    /// grip and mass in the box (DESIGN §3.7; `robust_sticks`).
    #[pyo3(signature = (pusher, twists, pose = None, grip = None, uncertainty = None))]
    fn sticks<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        twists: Twists<'py>,
        pose: Option<[f64; 3]>,
        grip: Option<f64>,
        uncertainty: Option<std::collections::HashMap<String, f64>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let i = self.pusher_index(pusher)?;
        let out = match &uncertainty {
            None => {
                let grasp = self.grasp(pose, grip)?;
                let cone = &self.inner.pushers[i].friction_cone;
                twists.map(py, |v| sticks(&grasp, cone, v))?
            }
            Some(u) => {
                let u = box_from_dict(u, self.inner.gravity.support())?;
                let robust =
                    RobustScenario::new(&self.inner, u).map_err(|e| invalid(format!("uncertainty: {e}")))?;
                let grasp = robust.grasp_at(&self.pose(pose)?, self.grip_or_file(grip)?);
                let low = robust.pusher_cone(i);
                twists.map(py, |v| grasp.sticks(low, v))?
            }
        };
        bools(py, out, twists.single())
    }

    /// The robust cone of `pusher` over the box `uncertainty` (DESIGN §3.7,
    /// `mcone cone --uncertainty`'s `robust.curved`): the sampled boundary,
    /// `samples` rays per corner face, the weak corner's faces then the
    /// strong one's, flattened to an n×3 array of twist directions scaled as
    /// `Cone.edges`; 0×3 when the box does not hold the object.
    #[pyo3(signature = (pusher, uncertainty, pose = None, grip = None, samples = 16))]
    fn robust_curved<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        uncertainty: std::collections::HashMap<String, f64>,
        pose: Option<[f64; 3]>,
        grip: Option<f64>,
        samples: i128,
    ) -> PyResult<Bound<'py, PyAny>> {
        let samples: usize = whole("samples", samples)?;
        if !(2..=100_000).contains(&samples) {
            return Err(invalid(format!(
                "samples: need 2 to 100000 rays per face, got {samples}"
            )));
        }
        let i = self.pusher_index(pusher)?;
        let u = box_from_dict(&uncertainty, self.inner.gravity.support())?;
        let robust = RobustScenario::new(&self.inner, u).map_err(|e| invalid(format!("uncertainty: {e}")))?;
        let grasp = robust.grasp_at(&self.pose(pose)?, self.grip_or_file(grip)?);
        let length = self.inner.object.characteristic_length();
        let rays: Vec<[f64; 3]> = RobustCone::new(&grasp, robust.pusher_cone(i), samples)
            .map(|c| {
                c.faces
                    .iter()
                    .flatten()
                    .map(|r| twist_direction_display(r.twist, length))
                    .collect()
            })
            .unwrap_or_default();
        arrays::rows3(py, &rays)
    }

    /// Whether sticking is the only consistent outcome of each push of
    /// `twists` against `pusher` (no riding along with the fingers, sliding
    /// or pivoting on the pusher; DESIGN §3.8): `mcone check`'s `certain`.
    /// Shapes and refusals as `sticks`.
    #[pyo3(signature = (pusher, twists, pose = None, grip = None))]
    fn certain<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        twists: Twists<'py>,
        pose: Option<[f64; 3]>,
        grip: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let i = self.pusher_index(pusher)?;
        let grasp = self.grasp(pose, grip)?;
        let contact = Contact::new(&self.inner.pushers[i], self.inner.object.com);
        let out = twists.map(py, |v| {
            let found = outcomes(&grasp, &contact, v);
            found.len() == 1 && found[0].mode == Mode::Stick
        })?;
        bools(py, out, twists.single())
    }

    /// The grip forces (N per finger) at which `twist` (mm/s, mm/s, deg/s)
    /// sticks for `pusher` (DESIGN §3.5): `(lo, hi)`, `hi` infinite when
    /// unbounded, or `None` when no grip works. A zero or non-finite twist
    /// raises `ValueError`. With `uncertainty`, the nominal grips at which
    /// it sticks over the whole box (`mcone check`'s `robust_grip_interval`).
    #[pyo3(signature = (pusher, twist, pose = None, uncertainty = None))]
    fn grip_interval(
        &self,
        pusher: &str,
        twist: [f64; 3],
        pose: Option<[f64; 3]>,
        uncertainty: Option<std::collections::HashMap<String, f64>>,
    ) -> PyResult<Option<(f64, f64)>> {
        if let Some(reason) = twist_refusal(twist) {
            return Err(invalid(format!("twist: {reason}")));
        }
        let i = self.pusher_index(pusher)?;
        let v = arrays::twist(twist);
        let g = match &uncertainty {
            None => {
                let grasp = self.grasp(pose, None)?;
                grip_interval(&grasp, &self.inner.pushers[i].friction_cone, v)
            }
            Some(u) => {
                let u = box_from_dict(u, self.inner.gravity.support())?;
                let robust =
                    RobustScenario::new(&self.inner, u).map_err(|e| invalid(format!("uncertainty: {e}")))?;
                let grasp = robust.grasp_at(&self.pose(pose)?, self.inner.grasp.force);
                grasp.grip_interval(robust.pusher_cone(i), v)
            }
        };
        Ok(g.map(|g| (g.min, g.max.unwrap_or(f64::INFINITY))))
    }

    /// The smallest grip (N per finger) at which the support holds the object
    /// at `pose` (DESIGN §3.5, `N_hold`).
    #[pyo3(signature = (pose = None))]
    fn min_grip(&self, pose: Option<[f64; 3]>) -> PyResult<f64> {
        Ok(self.grasp(pose, None)?.min_grip_to_hold())
    }

    /// Plan a regrasp (T-RRT* over motion cones, DESIGN §4) and return the
    /// report `mcone plan --json` prints, as a `motioncone.Plan` (a dict,
    /// with `trajectory`, `replay`, `to_json` and `scenario`). `budget_ms` is the
    /// wall-clock budget, `iterations` the iteration budget (default 20000),
    /// `baseline` the rejection-check planner instead of motion cones,
    /// `certain` certain pushes only (`mcone plan --certain`, DESIGN §3.8),
    /// `uncertainty` the parameter box as `{"friction": F, "grip": G,
    /// "mass": M}` (`--uncertainty`: replaces the file's table, keys left
    /// out are 0), `robust` every push sticking over the box (`--robust`),
    /// `tree` the whole tree in the report (`--tree`), `cost_threshold` the
    /// cost to search down to (`--cost-threshold`), `baseline_samples` the
    /// twists the baseline tries (`--baseline-samples`, default 32).
    #[pyo3(signature = (seed = 0, budget_ms = 1000, baseline = false, iterations = None, grip = None, certain = false, robust = false, uncertainty = None, tree = false, cost_threshold = None, baseline_samples = None))]
    #[allow(clippy::too_many_arguments)] // the keyword arguments of `mcone plan`
    fn plan<'py>(
        &self,
        py: Python<'py>,
        seed: i128,
        budget_ms: i128,
        baseline: bool,
        iterations: Option<i128>,
        grip: Option<f64>,
        certain: bool,
        robust: bool,
        uncertainty: Option<std::collections::HashMap<String, f64>>,
        tree: bool,
        cost_threshold: Option<f64>,
        baseline_samples: Option<i128>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let seed: u64 = whole("seed", seed)?;
        let propagation = match (baseline, baseline_samples) {
            (false, None) => Propagation::MotionCone,
            (false, Some(_)) => {
                return Err(invalid(
                    "baseline_samples: only the rejection-check baseline samples twists; give baseline=True too",
                ));
            }
            (true, None) => Propagation::BASELINE,
            (true, Some(n)) => Propagation::Rejection {
                samples: whole("baseline_samples", n)?,
            },
        };
        let budget_ms: u64 = whole("budget_ms", budget_ms)?;
        let iterations: Option<usize> = iterations.map(|n| whole("iterations", n)).transpose()?;
        if let Some(t) = cost_threshold
            && !(t.is_finite() && t >= 0.0)
        {
            return Err(invalid(format!(
                "cost_threshold: {} is not a cost; give a number ≥ 0 (0.1 per step with one pusher, 1 per switch)",
                show_number(t)
            )));
        }
        let mut scenario = self.inner.clone();
        if let Some(u) = &uncertainty {
            scenario.uncertainty = Some(box_from_dict(u, scenario.gravity.support())?);
        }
        let s = &scenario;
        let grip_value = self.grip_or_file(grip)?;
        let robust_box = match (robust, s.uncertainty) {
            (false, _) => None,
            (true, Some(u)) => Some(u),
            (true, None) => {
                return Err(invalid(format!(
                    "robust: {} has no [uncertainty] table; give the box with uncertainty={{\"friction\": F, \"grip\": G, \"mass\": M}}",
                    s.source
                )));
            }
        };
        let config = PlannerConfig {
            seed,
            max_iterations: iterations.unwrap_or(20_000),
            grip: grip_value,
            propagation,
            certain,
            robust: robust_box,
            cost_threshold: cost_threshold.unwrap_or(f64::INFINITY),
            ..PlannerConfig::for_scenario(s)
        };
        let budget = Duration::from_millis(budget_ms);
        let (result, ms) = py.detach(|| {
            let t0 = Instant::now();
            let mut stop = |i: usize| i.is_multiple_of(16) && t0.elapsed() > budget;
            let r = plan(s, &config, &mut stop);
            (r, t0.elapsed().as_secs_f64() * 1e3)
        });
        let result = result.map_err(|e| match e {
            // The box's weak corner: named where the box came from.
            PlanError::BoxSlips { .. } | PlanError::Degenerate(_) if uncertainty.is_some() => {
                invalid(format!("uncertainty: {e}"))
            }
            PlanError::BoxSlips { .. } | PlanError::Degenerate(_) => {
                invalid(format!("{}: uncertainty: {e}", s.source))
            }
            PlanError::Slips { .. } if grip.is_some() => invalid(format!("grip: {e}")),
            PlanError::Slips { .. } => invalid(format!("{}: grasp.force: {e}", s.source)),
        })?;
        let report = PlanReport::new(s, &config, Some(budget_ms as f64), &result, ms, tree);
        let doc = to_python(py, &report)?;
        // As `mcone plan --json` adds it beside the report: the box in use.
        if let Some(u) = &s.uncertainty {
            let b = PyDict::new(py);
            b.set_item("friction", u.friction)?;
            b.set_item("grip", u.grip)?;
            b.set_item("mass", u.mass)?;
            doc.set_item("uncertainty", b)?;
        }
        // The document with its methods (python/motioncone/plan.py).
        py.import("motioncone.plan")?.getattr("Plan")?.call1((doc,))
    }

    /// The in-silico 2000-push experiment (DESIGN §6.3): polyhedral and
    /// refined-cone membership against the exact stick test, as the dict
    /// `mcone validate --json` prints.
    #[pyo3(
        signature = (pushes = 2000, seed = 0, refine = vec![1], pusher = None, pose = None, grip = None),
        text_signature = "($self, pushes=2000, seed=0, refine=(1,), pusher=None, pose=None, grip=None)"
    )]
    #[allow(clippy::too_many_arguments)]
    fn validate<'py>(
        &self,
        py: Python<'py>,
        pushes: i128,
        seed: i128,
        refine: Vec<i128>,
        pusher: Option<&str>,
        pose: Option<[f64; 3]>,
        grip: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let pushes: usize = whole("pushes", pushes)?;
        let seed: u64 = whole("seed", seed)?;
        let refine: Vec<usize> = refine
            .into_iter()
            .map(|k| whole("refine", k))
            .collect::<PyResult<_>>()?;
        if pushes == 0 || pushes > 10_000_000 {
            return Err(invalid(format!("pushes: {pushes} is out of range [1, 10000000]")));
        }
        if let Some(k) = refine.iter().find(|&&k| k == 0 || k > 4096) {
            return Err(invalid(format!(
                "refine: {k} rays per facet is out of range [1, 4096]"
            )));
        }
        let index = match pusher {
            Some(name) => self.pusher_index(name)?,
            None => 0,
        };
        let (pose_given, grip_given) = (pose.is_some(), grip.is_some());
        let pose = self.pose(pose)?;
        let grip_value = self.grip_or_file(grip)?;
        let mut s = self.inner.clone();
        // The experiment starts from the requested pose.
        s.task.start = pose;
        let given = grip_given;
        let v = py
            .detach(|| validate(&s, index, grip_value, pushes, seed, &refine))
            .map_err(|e| {
                // Named as `plan` names it (and `mcone validate --grip`).
                let reason = match e {
                    ConeError::Slips { min_grip } => format!(
                        "the grasp does not hold the object at {}: it needs at least {min_grip:.3} N of grip, not {grip_value:.3} N",
                        if pose_given { "the pose" } else { "the start" }
                    ),
                    other => other.to_string(),
                };
                if given {
                    invalid(format!("grip: {reason}"))
                } else {
                    invalid(format!("{}: grasp.force: {reason}", s.source))
                }
            })?;
        let doc = ValidationReport::new(&s, index, &pose, grip_value, pushes, seed, &v);
        to_python(py, &doc)
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario({:?}, object={:?}, pushers={:?})",
            self.inner.source,
            self.inner.object.name,
            self.pushers()
        )
    }
}

/// Motion cones for prehensile pushing (Chavan-Dafle et al., RSS 2018): the
/// mechanics of motioncone-core, with NumPy arrays in the units of `mcone`.
///
/// Built as `motioncone._motioncone` and re-exported by the package
/// `motioncone` (`python/motioncone/__init__.py`).
#[pymodule]
#[pyo3(name = "_motioncone")]
fn motioncone_py(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Scenario>()?;
    m.add_class::<Cone>()?;
    m.add_function(wrap_pyfunction!(trajectory::trajectory, m)?)?;
    m.add_function(wrap_pyfunction!(trajectory::plan_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(documents::read_plan, m)?)?;
    m.add_function(wrap_pyfunction!(documents::replay, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("STICK_TOL", motioncone_core::STICK_TOL)?;
    Ok(())
}
