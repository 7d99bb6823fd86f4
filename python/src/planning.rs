//! `Scenario.plan` and `Scenario.validate`: a regrasp plan (DESIGN §4) as
//! the `Plan` of `mcone plan --json`, and the 2000-push experiment as the
//! dict of `mcone validate --json` (§6.3), with `mcone`'s options as
//! keywords and its refusals in its words.

use crate::arrays::{maybe_number, maybe_triple, numbers_by_name};
use crate::documents::to_python;
use crate::verdicts::{grip_arg, pose_arg};
use crate::{Scenario, Whole, box_from_dict, invalid, whole};
use motioncone_core::diagnosis;
use motioncone_core::experiment::validate;
use motioncone_core::motion_cone::ConeError;
use motioncone_core::planner::{PlanError, PlannerConfig, Propagation, plan};
use motioncone_core::report::{DiagnosisDoc, MonteCarloDoc, PlanReport};
use motioncone_core::robust;
use motioncone_core::scenario::TaskOverride;
use motioncone_core::units::show_number;
use motioncone_core::validation_report::ValidationReport;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::time::{Duration, Instant};

/// Largest `monte_carlo` sample count, as `mcone plan --monte-carlo`'s.
const MAX_MONTE_CARLO: usize = 10_000_000;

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
    /// twists the baseline tries (`--baseline-samples`, default 32), `start`
    /// and `goal` poses (mm, mm, deg) in place of the task's (`--start`,
    /// `--goal`: recorded in the report's `task` and replayed), `diagnose`
    /// the report's `diagnosis` (`--diagnose`; always there when no plan is
    /// found, as `mcone` gives it), `monte_carlo` that many parameter sets
    /// drawn in the box and the plan's edges replayed under each
    /// (`--monte-carlo N`, the report's `monte_carlo`).
    #[pyo3(
        signature = (seed = Whole::Value(0), budget_ms = Whole::Value(1000), baseline = false, iterations = None, grip = None, certain = false, robust = false, uncertainty = None, tree = false, cost_threshold = None, baseline_samples = None, start = None, goal = None, diagnose = false, monte_carlo = None),
        text_signature = "($self, seed=0, budget_ms=1000, baseline=False, iterations=None, grip=None, certain=False, robust=False, uncertainty=None, tree=False, cost_threshold=None, baseline_samples=None, start=None, goal=None, diagnose=False, monte_carlo=None)"
    )]
    #[allow(clippy::too_many_arguments)] // the keyword arguments of `mcone plan`
    fn plan<'py>(
        &self,
        py: Python<'py>,
        seed: Whole,
        budget_ms: Whole,
        baseline: bool,
        iterations: Option<Whole>,
        grip: Option<&Bound<'py, PyAny>>,
        certain: bool,
        robust: bool,
        uncertainty: Option<&Bound<'py, PyAny>>,
        tree: bool,
        cost_threshold: Option<&Bound<'py, PyAny>>,
        baseline_samples: Option<Whole>,
        start: Option<&Bound<'py, PyAny>>,
        goal: Option<&Bound<'py, PyAny>>,
        diagnose: bool,
        monte_carlo: Option<Whole>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let grip = grip_arg(grip)?;
        let uncertainty = numbers_by_name(uncertainty, "uncertainty")?;
        let cost_threshold = maybe_number(cost_threshold, "cost_threshold", "a plan cost")?;
        let pose = "(X mm, Z mm, θ deg)";
        let task = TaskOverride {
            start: maybe_triple(start, "start", pose)?,
            goal: maybe_triple(goal, "goal", pose)?,
        };
        let task = (task.start.is_some() || task.goal.is_some()).then_some(task);
        let monte_carlo: Option<usize> = monte_carlo.map(|n| whole("monte_carlo", n)).transpose()?;
        if let Some(n) = monte_carlo
            && !(1..=MAX_MONTE_CARLO).contains(&n)
        {
            return Err(invalid(format!(
                "monte_carlo: {n} is out of range [1, {MAX_MONTE_CARLO}]"
            )));
        }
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
        // The task of `start`/`goal` (`--start`/`--goal`), checked as the
        // file's is, refusals naming the argument.
        let mut scenario = match &task {
            None => self.inner.clone(),
            Some(t) => self.inner.with_task(t).map_err(|e| {
                let arg = match e.field.as_str() {
                    f if f.starts_with("task.start") => "start",
                    f if f.starts_with("task.goal") => "goal",
                    _ => return invalid(e.to_string()),
                };
                invalid(format!("{arg}: {}", e.reason))
            })?,
        };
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
        let mut result = result.map_err(|e| match e {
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
        let mut report = PlanReport::new(s, &config, Some(budget_ms as f64), &result, ms, tree);
        report.task = task;
        let doc = to_python(py, &report)?;
        // As `mcone plan --json` adds it beside the report: the box in use.
        if let Some(u) = &s.uncertainty {
            let b = PyDict::new(py);
            b.set_item("friction", u.friction)?;
            b.set_item("grip", u.grip)?;
            b.set_item("mass", u.mass)?;
            doc.set_item("uncertainty", b)?;
        }
        // As `mcone plan --monte-carlo N` (seeded by the plan's seed) and
        // `--diagnose` add them; a plan not found is always diagnosed.
        if let Some(n) = monte_carlo {
            let u = s.uncertainty.unwrap_or_default();
            // The result is moved in and back: its tree's cone caches are
            // not shared across threads.
            let (back, m) = py.detach(move || {
                let m = robust::monte_carlo(s, &result, &config, &u, n, seed);
                (result, m)
            });
            result = back;
            let m = m.map_err(|e| invalid(format!("monte_carlo: {e}")))?;
            doc.set_item("monte_carlo", to_python(py, &MonteCarloDoc::new(s, &result, &m))?)?;
        }
        if diagnose || !result.found {
            let closest = (!result.found).then(|| result.tree.nodes[result.end].pose);
            let d = diagnosis::diagnose(s, grip_value, closest.as_ref());
            doc.set_item("diagnosis", to_python(py, &DiagnosisDoc::new(&d))?)?;
        }
        // The document with its methods (python/motioncone/plan.py).
        py.import("motioncone.plan")?.getattr("Plan")?.call1((doc,))
    }

    /// The in-silico 2000-push experiment (DESIGN §6.3): polyhedral and
    /// refined-cone membership against the exact stick test, as the dict
    /// `mcone validate --json` prints.
    #[pyo3(
        signature = (pushes = Whole::Value(2000), seed = Whole::Value(0), refine = None, pusher = None, pose = None, grip = None),
        text_signature = "($self, pushes=2000, seed=0, refine=None, pusher=None, pose=None, grip=None)"
    )]
    #[allow(clippy::too_many_arguments)]
    fn validate<'py>(
        &self,
        py: Python<'py>,
        pushes: Whole,
        seed: Whole,
        refine: Option<Vec<Whole>>,
        pusher: Option<&str>,
        pose: Option<&Bound<'py, PyAny>>,
        grip: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (pose, grip) = (pose_arg(pose)?, grip_arg(grip)?);
        let pushes: usize = whole("pushes", pushes)?;
        let seed: u64 = whole("seed", seed)?;
        // `mcone validate`'s default: the paper's cone, one ray per facet.
        let refine: Vec<usize> = refine
            .unwrap_or_else(|| vec![Whole::Value(1)])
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
