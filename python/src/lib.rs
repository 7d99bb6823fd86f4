//! `import motioncone`: the mechanics of motioncone-core from Python, with
//! NumPy arrays in and out.
//!
//! Every number here goes through the core: this crate only converts units
//! at the edge, exactly as the `mcone` command-line tool does (DESIGN §2,
//! §6): poses in (mm, mm, deg), twists in (mm/s, mm/s, deg/s), wrenches in
//! (N, N, N·mm), forces in N. Cone edges are directions scaled like
//! `mcone cone --json` (`|(v_x, v_z, ω·L)| = 1 mm/s`, `L` the object's radius
//! of gyration). Twists, poses and grips may be NumPy arrays that broadcast
//! together (`arrays.rs`, `batch.rs`). A refused input raises `ValueError`
//! with the message `mcone` prints: `file: field: reason` for a scenario,
//! `pose: …`, `grip: …`, `pusher: …` for the arguments (`pose: row 2: …`
//! for an element of an array), also for a value that is not numbers.

mod arrays;
mod batch;
mod cli;
mod cone;
mod control;
mod cut;
mod documents;
mod palette;
mod planning;
mod trajectory;
mod verdicts;

use crate::cone::Cone;
use crate::documents::to_python;
use motioncone_core::gravity::SupportKind;
use motioncone_core::robust::RobustGrasp;
use motioncone_core::scenario::{MAX_DEG, MAX_MM, UncertaintyFile, grip_refusal};
use motioncone_core::units::show_number;
use motioncone_core::{Grasp, Pose, RobustScenario, Scenario as CoreScenario};
use pyo3::Borrowed;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::path::PathBuf;

/// A `ValueError` carrying `message`.
pub(crate) fn invalid(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

/// A whole-number argument (a seed, a count, a budget) as given: any Python
/// int (or NumPy integer) of any sign, or what was given instead, kept so
/// that [`whole`] can refuse it naming the argument, where PyO3 would say
/// only `'str' object cannot be interpreted as an integer`.
pub(crate) enum Whole {
    /// An integer.
    Value(i128),
    /// Not one: how it looks (`repr`).
    Not(String),
}

impl<'a, 'py> FromPyObject<'a, 'py> for Whole {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        // A float is not a count, even 3.0 (as `mcone` refuses `--seed 3.0`).
        if obj.is_instance_of::<pyo3::types::PyFloat>() {
            return Ok(Self::Not(obj.repr()?.to_string()));
        }
        match obj.extract::<i128>() {
            Ok(v) => Ok(Self::Value(v)),
            Err(_) => Ok(Self::Not(obj.repr()?.to_string())),
        }
    }
}

/// A whole-number argument as `T`: a negative one raises `ValueError`
/// naming the argument, as `mcone` refuses `--seed -1`, and not PyO3's
/// `OverflowError` for an unsigned type; so does one that is not a whole
/// number.
pub(crate) fn whole<T: TryFrom<i128>>(name: &str, value: Whole) -> PyResult<T> {
    let value = match value {
        Whole::Value(v) => v,
        Whole::Not(shown) => {
            return Err(invalid(format!("{name}: expected a whole number, got {shown}")));
        }
    };
    if value < 0 {
        return Err(invalid(format!(
            "{name}: a whole number 0 or greater is needed, not the negative {value}"
        )));
    }
    T::try_from(value).map_err(|_| invalid(format!("{name}: {value} is too large")))
}

/// Why a table scenario takes no `grip` (as `mcone --grip` refuses it).
pub(crate) const TABLE_GRIP: &str =
    "this scenario pushes on a table, whose normal force is the object's weight";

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
        match pose {
            None => Ok(self.inner.task.start),
            Some(p) => self
                .checked_pose(p)
                .map_err(|why| invalid(format!("pose: {why}"))),
        }
    }

    /// `p` (mm, mm, deg) as a pose, or why `mcone --pose` would refuse it.
    fn checked_pose(&self, p: [f64; 3]) -> Result<Pose, String> {
        let names = ["X", "Z", "θ"];
        for (k, (&x, name)) in p.iter().zip(names).enumerate() {
            let (max, unit) = if k == 2 { (MAX_DEG, "deg") } else { (MAX_MM, "mm") };
            if x.is_nan() || x.abs() > max {
                return Err(format!(
                    "{name} = {} {unit} is out of range [-{max}, {max}]",
                    show_number(x)
                ));
            }
        }
        let pose = Pose::from_display(p);
        if !self.inner.grasp_maintained(&pose) {
            return Err(format!(
                "the finger patch is not wholly on the object at [{}, {}, {}] (mm, mm, deg)",
                p[0], p[1], p[2]
            ));
        }
        Ok(pose)
    }

    /// The grip (N per finger) to use: `grip` checked as `mcone --grip`
    /// checks it, or the file's `grasp.force`.
    fn grip_or_file(&self, grip: Option<f64>) -> PyResult<f64> {
        match grip {
            None => Ok(self.inner.grasp.force),
            Some(g) => self
                .checked_grip(g)
                .map_err(|why| invalid(format!("grip: {why}"))),
        }
    }

    /// `g` (N per finger) as a grip, or why `mcone --grip` would refuse it.
    fn checked_grip(&self, g: f64) -> Result<f64, String> {
        match (self.inner.gravity.support(), grip_refusal(g)) {
            (SupportKind::Table, _) => Err(TABLE_GRIP.into()),
            (SupportKind::Fingers, Some(reason)) => Err(reason),
            (SupportKind::Fingers, None) => Ok(g),
        }
    }

    /// The support at `pose` and `grip` (both checked).
    fn grasp(&self, pose: Option<[f64; 3]>, grip: Option<f64>) -> PyResult<Grasp> {
        let pose = self.pose(pose)?;
        Ok(self.inner.grasp_at(&pose, self.grip_or_file(grip)?))
    }

    /// The box `uncertainty` (checked as `--uncertainty`) over this
    /// scenario, and its support at `pose` and `grip` (both checked).
    fn robust(
        &self,
        uncertainty: &std::collections::HashMap<String, f64>,
        pose: Option<[f64; 3]>,
        grip: Option<f64>,
    ) -> PyResult<(RobustScenario<'_>, RobustGrasp)> {
        let robust = self.robust_box(uncertainty)?;
        let grasp = robust.grasp_at(&self.pose(pose)?, self.grip_or_file(grip)?);
        Ok((robust, grasp))
    }

    /// This scenario over the box `uncertainty` (checked as `--uncertainty`).
    fn robust_box(
        &self,
        uncertainty: &std::collections::HashMap<String, f64>,
    ) -> PyResult<RobustScenario<'_>> {
        let u = box_from_dict(uncertainty, self.inner.gravity.support())?;
        RobustScenario::new(&self.inner, u).map_err(|e| invalid(format!("uncertainty: {e}")))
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
pub(crate) fn box_from_dict(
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
        grip: Option<&Bound<'_, PyAny>>,
        frictions: Option<&Bound<'_, PyAny>>,
        pusher: Option<&Bound<'_, PyAny>>,
        mass: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let changes = documents::Changes {
            grip: arrays::maybe_number(grip, "grip", "N per finger")?,
            mass: arrays::maybe_number(mass, "mass", "g")?,
            frictions: arrays::numbers_by_name(frictions, "frictions")?,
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

    /// SHA-256 of the scenario as a plan report records it
    /// (`scenario_sha256`, DESIGN §6.6; a run file's `scenario_hash`).
    #[getter]
    fn sha256(&self) -> String {
        motioncone_core::report::scenario_sha256(&self.inner.file)
    }

    /// The object's radius of gyration about its COM (mm): the length `L`
    /// that scales cone edges.
    #[getter]
    fn characteristic_length(&self) -> f64 {
        // As `mcone cone --json` scales it, to the last bit.
        self.inner.object.characteristic_length() * 1e3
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
    control::register(m)?;
    m.add_function(wrap_pyfunction!(trajectory::trajectory, m)?)?;
    m.add_function(wrap_pyfunction!(trajectory::plan_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(documents::read_plan, m)?)?;
    m.add_function(wrap_pyfunction!(documents::replay, m)?)?;
    m.add_function(wrap_pyfunction!(cli::mcone, m)?)?;
    m.add_function(wrap_pyfunction!(palette::pusher_color, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("STICK_TOL", motioncone_core::STICK_TOL)?;
    Ok(())
}
