//! `motioncone.Controller`: the core's closed loop (DESIGN §4.1) for any
//! simulator or robot loop. Poses go in as (X mm, Z mm, θ deg) with the
//! time in s; commands come out with the pusher's name, the twist in
//! (mm/s, mm/s, deg/s) and the duration in s. Every decision is the core's.

use crate::{Scenario, box_from_dict, invalid, whole};
use motioncone_core::Pose;
use motioncone_core::control::{
    Command as CoreCommand, ControlConfig, Controller as CoreController, Observation, ReplanReason,
};
use motioncone_core::outcome::Mode;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::collections::HashMap;

/// What to do until the next observation: push against `pusher` (a name;
/// `None` when done or given up) following `twist` — the object's twist
/// relative to the gripper if the push sticks, (mm/s, mm/s, deg/s) — for
/// `duration` seconds; `done` when the object is within the task's
/// tolerance at the end of a plan.
#[pyclass(module = "motioncone", frozen, get_all)]
pub struct Command {
    /// The pusher's name, or `None`.
    pusher: Option<String>,
    /// (mm/s, mm/s, deg/s).
    twist: (f64, f64, f64),
    /// Seconds to follow it.
    duration: f64,
    /// The task is done.
    done: bool,
}

#[pymethods]
impl Command {
    fn __repr__(&self) -> String {
        // Python's own spelling of None, strings and booleans.
        let pusher = self
            .pusher
            .as_ref()
            .map_or("None".to_string(), |p| format!("'{p}'"));
        let done = if self.done { "True" } else { "False" };
        format!(
            "Command(pusher={pusher}, twist=({:.6}, {:.6}, {:.6}), duration={}, done={done})",
            self.twist.0, self.twist.1, self.twist.2, self.duration
        )
    }
}

/// The closed loop on a scenario: observe the object in the grasp, learn
/// the friction, grip and mass factors, replan when the plan's prediction
/// fails (DESIGN §4.1).
#[pyclass(module = "motioncone")]
pub struct Controller {
    inner: CoreController,
}

/// A mode's name as `mcone check --json` writes it.
fn mode_name(c: &CoreController, mode: Mode, pusher: Option<usize>) -> String {
    let point = pusher
        .and_then(|p| c.scenario().pushers.get(p))
        .is_some_and(|p| matches!(p.shape, motioncone_core::PusherShape::Point(_)));
    mode.name(point)
}

#[pymethods]
impl Controller {
    /// A controller for `scenario`'s task. `seed` seeds every plan (replan
    /// `k` uses `seed + k`); `uncertainty` is the box the estimate lives in
    /// (`{"friction": F, "grip": G, "mass": M}`, relative half-widths;
    /// `None`: the file's `[uncertainty]`, else ±30 % each); `estimate`
    /// learns the factors (else every plan is at the file's values);
    /// `noise` is the observations' standard deviation (mm, deg); `rate_hz`
    /// how often the commands ask to be observed; `robust` tries a plan
    /// robust over the estimate's credible box first; `iterations` is each
    /// plan's iteration budget (default 20000).
    #[new]
    #[pyo3(
        signature = (scenario, seed = crate::Whole::Value(0), uncertainty = None, estimate = true, noise = (0.05, 0.05), rate_hz = 100.0, robust = true, iterations = None),
        text_signature = "(scenario, seed=0, uncertainty=None, estimate=True, noise=(0.05, 0.05), rate_hz=100.0, robust=True, iterations=None)"
    )]
    #[allow(clippy::too_many_arguments)] // the loop's settings, as keywords
    fn new(
        py: Python<'_>,
        scenario: &Scenario,
        seed: crate::Whole,
        uncertainty: Option<HashMap<String, f64>>,
        estimate: bool,
        noise: (f64, f64),
        rate_hz: f64,
        robust: bool,
        iterations: Option<crate::Whole>,
    ) -> PyResult<Self> {
        let s = scenario.inner.clone();
        let mut config = ControlConfig::for_scenario(&s);
        config.planner.seed = whole("seed", seed)?;
        if let Some(n) = iterations {
            config.planner.max_iterations = whole("iterations", n)?;
        }
        match (&uncertainty, s.uncertainty) {
            (Some(u), _) => config.prior = box_from_dict(u, s.gravity.support())?,
            (None, Some(u)) => config.prior = u,
            (None, None) => {}
        }
        let (mm, deg) = noise;
        if !(mm.is_finite() && deg.is_finite() && mm >= 0.0 && deg >= 0.0) {
            return Err(invalid(format!(
                "noise: ({mm}, {deg}) is not a standard deviation; give (mm, deg), each finite and ≥ 0"
            )));
        }
        config.noise = Pose::from_mm_deg(mm, mm, deg);
        if !(rate_hz.is_finite() && rate_hz > 0.0 && rate_hz <= 1e4) {
            return Err(invalid(format!("rate_hz: {rate_hz} is out of range (0, 10000]")));
        }
        config.period = 1.0 / rate_hz;
        config.estimate = estimate;
        config.robust = robust;
        let source = s.source.clone();
        let inner = py
            .detach(|| CoreController::new(s, config))
            .map_err(|e| invalid(format!("{source}: {e}")))?;
        Ok(Self { inner })
    }

    /// One turn of the loop: the measured pose of the object in the grasp
    /// (X mm, Z mm, θ deg) at time `t` (s) in, the `Command` to follow out.
    fn step(&mut self, py: Python<'_>, pose: (f64, f64, f64), t: f64) -> PyResult<Command> {
        let obs = Observation::from_mm_deg(pose.0, pose.1, pose.2, t);
        let inner = &mut self.inner;
        let c: CoreCommand = py
            .detach(|| inner.step(obs))
            .map_err(|e| invalid(e.to_string()))?;
        let [vx, vz, w] = c.twist_mm_deg();
        Ok(Command {
            pusher: c.pusher.map(|p| self.inner.scenario().pushers[p].name.clone()),
            twist: (vx, vz, w),
            duration: c.duration,
            done: c.done,
        })
    }

    /// The estimate now: `{"friction": f, "grip": g, "mass": m}` (posterior
    /// means of the factors on the file's values) and `"credible"`: per
    /// factor its 5–95 % interval `(low, high)`.
    #[getter]
    fn estimate<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let e = self.inner.estimate();
        let d = PyDict::new(py);
        d.set_item("friction", e.friction)?;
        d.set_item("grip", e.grip)?;
        d.set_item("mass", e.mass)?;
        let credible = PyDict::new(py);
        for (name, interval) in ["friction", "grip", "mass"].into_iter().zip(e.credible) {
            credible.set_item(name, interval)?;
        }
        d.set_item("credible", credible)?;
        Ok(d)
    }

    /// How many times it has planned again.
    #[getter]
    fn replans(&self) -> usize {
        self.inner.replans().len()
    }

    /// Every replan: `t` (s), `reason` (`"deviation"`, `"short"` or the
    /// mode that happened instead of sticking, `"slide +t"`, …), `pose`
    /// planned from (mm, mm, deg), `robust`, `found` and `repaired`.
    #[getter]
    fn replan_log<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.inner
            .replans()
            .iter()
            .map(|r| {
                let d = PyDict::new(py);
                d.set_item("t", r.t)?;
                let reason = match r.reason {
                    ReplanReason::Deviation => "deviation".to_string(),
                    ReplanReason::Short => "short".to_string(),
                    ReplanReason::Outcome(m) => mode_name(&self.inner, m, None),
                };
                d.set_item("reason", reason)?;
                let [x, z, th] = r.from.to_mm_deg();
                d.set_item("pose", (x, z, th))?;
                d.set_item("robust", r.robust)?;
                d.set_item("found", r.found)?;
                d.set_item("repaired", r.repaired)?;
                Ok(d)
            })
            .collect()
    }

    /// Where the plan predicted the object at the last observation (mm,
    /// mm, deg); `None` before the first.
    #[getter]
    fn predicted(&self) -> Option<(f64, f64, f64)> {
        self.inner.predicted().map(|p| {
            let [x, z, th] = p.to_mm_deg();
            (x, z, th)
        })
    }

    /// The poses of the plan being followed (mm, mm, deg), from the pose it
    /// was planned from; one edge of 1 s between each two.
    #[getter]
    fn plan(&self) -> Vec<(f64, f64, f64)> {
        self.inner
            .plan()
            .iter()
            .map(|st| {
                let [x, z, th] = st.pose.to_mm_deg();
                (x, z, th)
            })
            .collect()
    }

    /// Why it stopped short of the goal, or `None`.
    #[getter]
    fn gave_up(&self) -> Option<String> {
        self.inner.gave_up().map(str::to_string)
    }

    fn __repr__(&self) -> String {
        format!(
            "Controller({:?}, replans={})",
            self.inner.scenario().source,
            self.inner.replans().len()
        )
    }
}

/// Add `Controller` and `Command` to the module (its one registration line).
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Controller>()?;
    m.add_class::<Command>()
}
