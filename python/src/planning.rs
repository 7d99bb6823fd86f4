//! `Scenario.plan` and `Scenario.validate`: a regrasp plan (DESIGN §4) as
//! the `Plan` of `mcone plan --json`, and the 2000-push experiment as the
//! dict of `mcone validate --json` (§6.3), with `mcone`'s options as
//! keywords and its refusals in its words.

use crate::documents::to_python;
use crate::{Scenario, box_from_dict, invalid, whole};
use motioncone_core::experiment::validate;
use motioncone_core::motion_cone::ConeError;
use motioncone_core::planner::{PlanError, PlannerConfig, Propagation, plan};
use motioncone_core::report::PlanReport;
use motioncone_core::units::show_number;
use motioncone_core::validation_report::ValidationReport;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::time::{Duration, Instant};

#[pymethods]
impl Scenario {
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
}
