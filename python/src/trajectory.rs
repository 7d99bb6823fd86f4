//! `motioncone.trajectory(plan)`: the timed waypoints of a plan document
//! (`mcone plan --json`), as `mcone plan --replay PLAN --trajectory FILE`
//! writes them (DESIGN §6.6), computed by the core's
//! `trajectory::waypoints` from the document's own path, so nothing is
//! re-planned and no kinematics is derived here: the gripper in the frame of
//! the pusher it pushes against and the object in the grasp, by exact SE(2)
//! integration of every edge's twist.

use crate::invalid;
use motioncone_core::Pose;
use motioncone_core::planner::{Metric, Node, PlanResult, PlanStep, Push, PushStats, Reached, Tree};
use motioncone_core::replay::check_report;
use motioncone_core::trajectory::{Timing, rate_refusal, rows_refusal, speed_refusal, waypoints};
use motioncone_core::units::twist_from_display;
use motioncone_core::{Scenario, Twist};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde::Deserialize;
use std::cell::OnceCell;

/// The parts of a plan document the waypoints need.
#[derive(Deserialize)]
struct PlanDoc {
    path: Vec<PathStep>,
}

/// One entry of the document's `path`.
#[derive(Deserialize)]
struct PathStep {
    pose: [f64; 3],
    pusher: Option<String>,
    twist: Option<[f64; 3]>,
}

/// The plan of `doc` as the core's result: its path, edge by edge (the tree
/// holds only the start; `waypoints` reads the steps alone).
fn plan_result(doc: &PlanDoc, s: &Scenario) -> PyResult<PlanResult> {
    let Some(first) = doc.path.first() else {
        return Err(invalid("plan: path: is empty (it starts at the start pose)"));
    };
    if first.pusher.is_some() || first.twist.is_some() {
        return Err(invalid("plan: path[0]: the start has no pusher and no twist"));
    }
    let mut steps = Vec::with_capacity(doc.path.len());
    for (i, st) in doc.path.iter().enumerate() {
        if st.pose.iter().any(|x| !x.is_finite()) {
            return Err(invalid(format!(
                "plan: path[{i}].pose: {:?} is not finite",
                st.pose
            )));
        }
        let push = match (i, &st.pusher, st.twist) {
            (0, _, _) => None,
            (_, Some(name), Some(t)) => {
                let pusher = s.pushers.iter().position(|p| p.name == *name).ok_or_else(|| {
                    invalid(format!(
                        "plan: path[{i}].pusher: no pusher \"{name}\" in scenario_file"
                    ))
                })?;
                if t.iter().any(|x| !x.is_finite()) {
                    return Err(invalid(format!("plan: path[{i}].twist: {t:?} is not finite")));
                }
                Some(Push {
                    pusher,
                    twist: twist_from_display(t),
                })
            }
            (_, None, _) => return Err(invalid(format!("plan: path[{i}].pusher: missing"))),
            (_, _, None) => return Err(invalid(format!("plan: path[{i}].twist: missing"))),
        };
        steps.push(PlanStep {
            pose: Pose::from_display(st.pose),
            push,
        });
    }
    let root = Node {
        pose: steps[0].pose,
        parent: None,
        pusher: None,
        twist: Twist::new(0.0, 0.0, 0.0),
        cost: 0.0,
        reached: Reached::Start,
        wanted: Twist::new(0.0, 0.0, 0.0),
        cones: OnceCell::new(),
    };
    Ok(PlanResult {
        found: false,
        iterations: 0,
        end: 0,
        tree: Tree::new(
            root,
            Metric {
                length: s.object.characteristic_length(),
            },
        ),
        stats: PushStats::default(),
        steps,
        pusher_names: s.pushers.iter().map(|p| p.name.clone()).collect(),
    })
}

/// The document `plan` (a dict), checked: every field the waypoints need,
/// and the hash of its scenario; with the scenario it records.
fn load(plan: &Bound<'_, PyAny>) -> PyResult<(PlanDoc, Scenario)> {
    if !plan.is_instance_of::<PyDict>() {
        return Err(invalid(
            "plan: expected the dict of `mcone plan --json` (json.load it first)",
        ));
    }
    let value = crate::documents::json_value(plan, "plan", "")?;
    // The core's check, as every reader of a plan makes it: a plan at all,
    // its scenario's hash, its path following from its twists.
    let s = check_report(&value, "plan").map_err(invalid)?;
    let doc: PlanDoc = serde_path_to_error::deserialize(&value).map_err(|e| {
        let at = e.path().to_string();
        if at == "." {
            invalid(format!(
                "plan: {} (is this the output of `mcone plan --json`?)",
                e.inner()
            ))
        } else {
            invalid(format!("plan: {at}: {}", e.inner()))
        }
    })?;
    Ok((doc, s))
}

/// The scenario a plan document was planned on (its `scenario_file`, the
/// hash checked, its task override applied), as `mcone plan --replay`
/// loads it.
#[pyfunction]
pub fn plan_scenario(plan: &Bound<'_, PyAny>) -> PyResult<crate::Scenario> {
    let (_, inner) = load(plan)?;
    Ok(crate::Scenario { inner })
}

/// The timed waypoints of a plan document (DESIGN §6.6), as `mcone plan
/// --trajectory` writes them: at `rate_hz` rows per second of plan time
/// (default `samples` per edge, 10 as `mcone`'s default) and, with `speed`
/// (mm/s in the planner's metric, `--speed`), each edge lasting its length
/// over the speed instead of 1 s. A dict of `t` (s), `push` (0-based),
/// `pusher` (names), `switch` (True on the first waypoint of every push
/// after the first), `gripper` (n×3: x mm, z mm, θ deg in the push's pusher
/// frame) and `object` (n×3: the object in the grasp, mm, mm, deg). `plan`
/// is the dict of `Scenario.plan` / `mcone plan --json`; a missing or
/// malformed field raises `ValueError` naming it, and so does a rate or
/// speed out of `mcone`'s range.
#[pyfunction]
#[pyo3(
    signature = (plan, samples = crate::Whole::Value(10), rate_hz = None, speed = None),
    text_signature = "(plan, samples=10, rate_hz=None, speed=None)"
)]
pub fn trajectory<'py>(
    py: Python<'py>,
    plan: &Bound<'py, PyAny>,
    samples: crate::Whole,
    rate_hz: Option<&Bound<'py, PyAny>>,
    speed: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let rate_hz = crate::arrays::maybe_number(rate_hz, "rate_hz", "rows per second")?;
    let speed = crate::arrays::maybe_number(speed, "speed", "mm/s")?;
    let samples: u32 = crate::whole("samples", samples)?;
    if !(1..=10_000).contains(&samples) {
        return Err(invalid(format!("samples: {samples} is out of range [1, 10000]")));
    }
    let checked = |name: &str, x: f64, refusal: fn(f64) -> Option<String>| {
        refusal(x).map_or(Ok(x), |r| Err(invalid(format!("{name}: {r}"))))
    };
    let timing = Timing {
        rate_hz: match rate_hz {
            Some(r) => checked("rate_hz", r, rate_refusal)?,
            None => f64::from(samples),
        },
        speed: match speed {
            Some(v) => Some(checked("speed", v, speed_refusal)? * 1e-3),
            None => None,
        },
    };
    let (doc, s) = load(plan)?;
    let result = plan_result(&doc, &s)?;
    if let Some(why) = rows_refusal(&s, &result, &timing) {
        return Err(invalid(format!("rate_hz: {why}; lower rate_hz or raise speed")));
    }
    let ways = waypoints(&s, &result, &timing);
    let out = PyDict::new(py);
    out.set_item("t", PyArray1::from_iter(py, ways.iter().map(|w| w.t)))?;
    out.set_item(
        "push",
        PyArray1::from_iter(py, ways.iter().map(|w| w.push as i64)),
    )?;
    let names: Vec<&str> = ways.iter().map(|w| s.pushers[w.pusher].name.as_str()).collect();
    out.set_item("pusher", PyList::new(py, names)?)?;
    out.set_item("switch", PyArray1::from_iter(py, ways.iter().map(|w| w.switch)))?;
    let gripper: Vec<Vec<f64>> = ways
        .iter()
        .map(|w| {
            let g = &w.gripper;
            vec![g.position.x * 1e3, g.position.y * 1e3, g.angle.to_degrees()]
        })
        .collect();
    let object: Vec<Vec<f64>> = ways.iter().map(|w| w.object.to_display().to_vec()).collect();
    out.set_item("gripper", rows(py, &gripper)?)?;
    out.set_item("object", rows(py, &object)?)?;
    Ok(out)
}

/// An n×3 float array of `v` (0×3 when empty).
fn rows<'py>(py: Python<'py>, v: &[Vec<f64>]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    if v.is_empty() {
        return Ok(PyArray2::zeros(py, [0, 3], false));
    }
    PyArray2::from_vec2(py, v).map_err(|e| invalid(e.to_string()))
}
