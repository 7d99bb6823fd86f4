//! A plan report checked before anything reads it (DESIGN §6.6): that it is
//! a plan report at all, that its `scenario_file` still hashes to its
//! `scenario_sha256`, and that its path follows from its twists (each pose
//! the SE(2) exponential of the edge's twist for unit time from the one
//! before, as the planner made it), its pushes from its path, and its ends
//! from its task. `mcone plan --replay`, `mcone plot plan --plan`, Python's
//! `load_plan`, `trajectory` and `Plan.replay`, and so the MuJoCo replay,
//! all read plans through [`check_report`]: an edited plan is refused in
//! one set of words, naming the field.

use super::recorded_scenario;
use crate::Scenario;
use crate::kinematics::Pose;
use crate::scenario::{ScenarioFile, TaskOverride};
use crate::units::{show_number, twist_from_display};
use serde::Deserialize;
use serde_json::Value;

/// How far (mm, and deg) a recorded pose may be from where its twist leads:
/// documents carry every digit, so only rounding separates them; an edit by
/// hand is far larger.
const POSE_SLACK: f64 = 1e-6;

/// The fields every plan report has: a document without one is not a plan.
const PLAN_FIELDS: [&str; 7] = [
    "scenario",
    "scenario_sha256",
    "settings",
    "goal",
    "path",
    "pushes",
    "scenario_file",
];

/// The parts of a report the check reads.
#[derive(Deserialize)]
struct Recorded {
    scenario: String,
    scenario_sha256: String,
    scenario_file: ScenarioFile,
    #[serde(default)]
    task: Option<TaskOverride>,
    found: bool,
    goal: [f64; 3],
    path: Vec<Step>,
    pushes: Vec<Push>,
}

/// One entry of `path`.
#[derive(Deserialize)]
struct Step {
    pose: [f64; 3],
    pusher: Option<String>,
    twist: Option<[f64; 3]>,
}

/// One entry of `pushes`.
#[derive(Deserialize)]
struct Push {
    pusher: String,
    from: [f64; 3],
    to: [f64; 3],
    twists: Vec<[f64; 3]>,
}

/// A pose for a message: `[1.5, -2, 30]`.
fn shown(p: &[f64; 3]) -> String {
    let parts: Vec<String> = p.iter().map(|x| show_number(*x)).collect();
    format!("[{}]", parts.join(", "))
}

/// How far apart two display poses are: (mm, deg).
fn apart(a: &[f64; 3], b: &[f64; 3]) -> (f64, f64) {
    let mm = (a[0] - b[0]).abs().max((a[1] - b[1]).abs());
    (mm, (a[2] - b[2]).abs())
}

/// Whether two display poses or twists agree to [`POSE_SLACK`].
fn same(a: &[f64; 3], b: &[f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= POSE_SLACK)
}

/// "3 mm and 0 deg away" for a message.
fn away(a: &[f64; 3], b: &[f64; 3]) -> String {
    let (mm, deg) = apart(a, b);
    format!("{} mm and {} deg away", show_number(mm), show_number(deg))
}

/// The document `doc` (named `name` in errors) checked as a plan report;
/// the scenario it records, its task override applied. Refusals:
/// `name: missing field `path`: not a plan report (…)`, `name: scenario_sha256:
/// …`, `name: path[3].pose: … does not follow from path[2] by its twist …`,
/// `name: pushes[1].to: …`.
pub fn check_report(doc: &Value, name: &str) -> Result<Scenario, String> {
    let Some(fields) = doc.as_object() else {
        return Err(format!(
            "{name}: not a JSON plan report (not an object; is this the output of `mcone plan --json`?)"
        ));
    };
    if let Some(missing) = PLAN_FIELDS.iter().find(|k| !fields.contains_key(**k)) {
        return Err(format!(
            "{name}: missing field `{missing}`: not a plan report (is this the output of `mcone plan --json`?)"
        ));
    }
    let rec: Recorded = serde_path_to_error::deserialize(doc).map_err(|e| {
        format!(
            "{name}: {}: {} (is this the output of `mcone plan --json`?)",
            e.path(),
            e.inner()
        )
    })?;
    let s = recorded_scenario(
        &rec.scenario_file,
        &rec.scenario_sha256,
        &rec.scenario,
        rec.task.as_ref(),
        name,
    )?;
    check_path(&rec, &s, name)?;
    check_pushes(&rec, name)?;
    Ok(s)
}

/// The path: it starts at the task's start with no push, every later pose
/// is where its pusher's twist leads from the one before, and a found plan
/// ends within the goal's tolerance of the recorded goal, which is the task's.
fn check_path(rec: &Recorded, s: &Scenario, name: &str) -> Result<(), String> {
    let Some(first) = rec.path.first() else {
        return Err(format!(
            "{name}: path: is empty; a plan's path starts at the start pose"
        ));
    };
    if first.pusher.is_some() || first.twist.is_some() {
        return Err(format!("{name}: path[0]: the start has no pusher and no twist"));
    }
    let start = s.task.start.to_display();
    if !same(&first.pose, &start) {
        return Err(format!(
            "{name}: path[0].pose: {} is not the task's start {} ({}; the report was edited)",
            shown(&first.pose),
            shown(&start),
            away(&first.pose, &start)
        ));
    }
    let goal = s.task.goal.to_display();
    if !same(&rec.goal, &goal) {
        return Err(format!(
            "{name}: goal: {} is not the task's goal {} (the report was edited)",
            shown(&rec.goal),
            shown(&goal)
        ));
    }
    let (at, com) = (s.grasp.at, s.object.com);
    for (i, pair) in rec.path.windows(2).enumerate() {
        let (before, step, i) = (&pair[0], &pair[1], i + 1);
        let Some(pusher) = &step.pusher else {
            return Err(format!(
                "{name}: path[{i}].pusher: missing (every edge has a pusher)"
            ));
        };
        if !s.pushers.iter().any(|p| p.name == *pusher) {
            let names: Vec<&str> = s.pushers.iter().map(|p| p.name.as_str()).collect();
            return Err(format!(
                "{name}: path[{i}].pusher: no pusher \"{pusher}\" in scenario_file; it has {}",
                names.join(", ")
            ));
        }
        let Some(twist) = step.twist else {
            return Err(format!(
                "{name}: path[{i}].twist: missing (every edge has a twist)"
            ));
        };
        if let Some(bad) = [twist, step.pose]
            .iter()
            .find(|v| v.iter().any(|x| !x.is_finite()))
        {
            return Err(format!("{name}: path[{i}]: {} is not finite", shown(bad)));
        }
        // The planner's edge: the twist held for unit time (DESIGN §4).
        let reached = Pose::from_display(before.pose)
            .integrate(twist_from_display(twist), 1.0, at, com)
            .to_display();
        if !same(&step.pose, &reached) {
            return Err(format!(
                "{name}: path[{i}].pose: {} does not follow from path[{}] by its twist {} ({pusher}), which reaches {} ({}; the report was edited)",
                shown(&step.pose),
                i - 1,
                shown(&twist),
                shown(&reached),
                away(&step.pose, &reached)
            ));
        }
    }
    let (last, tol) = (
        rec.path.last().map_or(start, |p| p.pose),
        s.task.tolerance.to_display(),
    );
    let inside = last
        .iter()
        .zip(goal)
        .zip(tol)
        .all(|((x, g), t)| (x - g).abs() <= t + POSE_SLACK);
    if rec.found && !inside {
        return Err(format!(
            "{name}: found: true, but the path ends at {}, outside the tolerance {} of the goal {} (the report was edited)",
            shown(&last),
            shown(&tol),
            shown(&goal)
        ));
    }
    Ok(())
}

/// The pushes: the path's edges merged while the pusher stays the same,
/// each from where it starts to where it ends with the edges' twists.
fn check_pushes(rec: &Recorded, name: &str) -> Result<(), String> {
    let mut merged: Vec<Push> = Vec::new();
    for pair in rec.path.windows(2) {
        let (Some(pusher), Some(twist)) = (&pair[1].pusher, pair[1].twist) else {
            continue;
        };
        match merged.last_mut() {
            Some(p) if p.pusher == *pusher => {
                p.to = pair[1].pose;
                p.twists.push(twist);
            }
            _ => merged.push(Push {
                pusher: pusher.clone(),
                from: pair[0].pose,
                to: pair[1].pose,
                twists: vec![twist],
            }),
        }
    }
    if merged.len() != rec.pushes.len() {
        return Err(format!(
            "{name}: pushes: {} push(es), but the path's edges make {} (the report was edited)",
            rec.pushes.len(),
            merged.len()
        ));
    }
    for (k, (got, want)) in rec.pushes.iter().zip(&merged).enumerate() {
        let edited = |field: &str, recorded: String, path: String| {
            Err(format!(
                "{name}: pushes[{k}].{field}: {recorded}, but the path's push {} has {path} (the report was edited)",
                k + 1
            ))
        };
        if got.pusher != want.pusher {
            return edited(
                "pusher",
                format!("\"{}\"", got.pusher),
                format!("\"{}\"", want.pusher),
            );
        }
        if !same(&got.from, &want.from) {
            return edited("from", shown(&got.from), shown(&want.from));
        }
        if !same(&got.to, &want.to) {
            return edited("to", shown(&got.to), shown(&want.to));
        }
        if got.twists.len() != want.twists.len() {
            return edited(
                "twists",
                format!("{} twist(s)", got.twists.len()),
                format!("{}", want.twists.len()),
            );
        }
        if let Some(j) = (0..got.twists.len()).find(|&j| !same(&got.twists[j], &want.twists[j])) {
            return edited(
                &format!("twists[{j}]"),
                shown(&got.twists[j]),
                shown(&want.twists[j]),
            );
        }
    }
    Ok(())
}
