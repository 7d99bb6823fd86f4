//! Re-planning a saved plan report (`mcone plan --replay`, Python's
//! `Plan.replay()`; DESIGN §6.6): from the scenario and settings it
//! records, and whether the result is identical. The planner is
//! deterministic per seed and a clock-cut run is replayed by its iteration
//! count, so identical means bit for bit: every field of the report but the
//! planning time.
//!
//! Errors name the document, the field and the reason, as a scenario's do
//! (`plan.json: scenario_sha256: does not match …`).

use crate::Scenario;
use crate::planner::{PlanResult, plan};
use crate::report::{PlanReport, PlanSettings, scenario_sha256};
use crate::scenario::{ScenarioFile, TaskOverride};
use serde::Deserialize;
use serde_json::Value;

/// The parts of a report a replay needs.
#[derive(Deserialize)]
struct Recorded {
    scenario: String,
    scenario_sha256: String,
    settings: PlanSettings,
    iterations: usize,
    scenario_file: ScenarioFile,
    #[serde(default)]
    tree: Option<Value>,
    #[serde(default)]
    task: Option<TaskOverride>,
}

/// Where a replayed report first differs from the recorded one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Difference {
    /// A JSON pointer (`/path/3/pose/0`).
    pub at: String,
    /// The recorded value (arrays by their length).
    pub recorded: String,
    /// The replayed value.
    pub replayed: String,
}

/// A replayed plan.
#[derive(Debug, Clone)]
pub struct Replay {
    /// The scenario the plan records, with its task override applied.
    pub scenario: Scenario,
    /// The new run's result.
    pub result: PlanResult,
    /// Its report; `time_ms` is 0 (the caller owns the clock and sets it).
    pub report: PlanReport,
    /// The first difference from the recorded report; `None`: identical.
    pub difference: Option<Difference>,
    /// The scenario's file as recorded (`scenario`) and whether it still
    /// hashes the same there: `None` when it cannot be loaded.
    pub file_unchanged: Option<bool>,
}

/// The plan report at `path`, read as JSON: `path: cannot read: …` or
/// `path: not a JSON plan report: …` when it is not one.
pub fn read_report(path: &std::path::Path) -> Result<Value, String> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{name}: cannot read: {e}"))?;
    let doc: Value =
        serde_json::from_str(&text).map_err(|e| format!("{name}: not a JSON plan report: {e}"))?;
    if !doc.is_object() {
        return Err(format!("{name}: not a JSON plan report (not an object)"));
    }
    Ok(doc)
}

/// The scenario a report records, as `--replay` loads it: `file` checked
/// against its recorded hash `sha256` (DESIGN §6.6), validated under the
/// name `source`, and with the report's task override, if any, in place of
/// the file's task. Errors name the report `name`.
pub fn recorded_scenario(
    file: &ScenarioFile,
    sha256: &str,
    source: &str,
    task: Option<&TaskOverride>,
    name: &str,
) -> Result<Scenario, String> {
    if scenario_sha256(file) != sha256 {
        return Err(format!(
            "{name}: scenario_sha256: does not match the recorded scenario_file (the report was edited)"
        ));
    }
    let scenario = Scenario::from_file(file, source).map_err(|e| format!("{name}: scenario_file: {e}"))?;
    match task {
        // The task the plan was made for (`--start`/`--goal`), not the file's.
        Some(t) => scenario.with_task(t).map_err(|e| format!("{name}: task: {e}")),
        None => Ok(scenario),
    }
}

/// The first place two JSON documents differ; `None` when they are equal.
fn first_difference(a: &Value, b: &Value, at: &str) -> Option<Difference> {
    let diff = |at: String, recorded: String, replayed: String| Difference {
        at,
        recorded,
        replayed,
    };
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in x {
                let path = format!("{at}/{k}");
                match y.get(k) {
                    Some(w) => {
                        if let Some(d) = first_difference(v, w, &path) {
                            return Some(d);
                        }
                    }
                    None => return Some(diff(path, v.to_string(), "(absent)".into())),
                }
            }
            y.keys()
                .find(|k| !x.contains_key(*k))
                .map(|k| diff(format!("{at}/{k}"), "(absent)".into(), y[k].to_string()))
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .find_map(|(i, (v, w))| first_difference(v, w, &format!("{at}/{i}"))),
        _ if a == b => None,
        _ => Some(diff(at.to_string(), short(a), short(b))),
    }
}

/// A value for a message: arrays by their length, everything else as JSON.
fn short(v: &Value) -> String {
    match v {
        Value::Array(x) => format!("{} items", x.len()),
        _ => v.to_string(),
    }
}

/// Re-plan the report `recorded` (named `name` in errors) and compare.
pub fn replay(recorded: &Value, name: &str) -> Result<Replay, String> {
    let rec: Recorded = serde_path_to_error::deserialize(recorded).map_err(|e| {
        format!(
            "{name}: {}: {} (is this the output of `mcone plan --json`?)",
            e.path(),
            e.inner()
        )
    })?;
    let scenario = recorded_scenario(
        &rec.scenario_file,
        &rec.scenario_sha256,
        &rec.scenario,
        rec.task.as_ref(),
        name,
    )?;
    let mut config = rec.settings.config().map_err(|e| format!("{name}: {e}"))?;
    // A run the clock stopped ran `iterations`; one that ended by itself ran
    // no more than that either.
    config.max_iterations = config.max_iterations.min(rec.iterations);
    let result = plan(&scenario, &config, &mut |_| false).map_err(|e| format!("{name}: {e}"))?;
    let mut report = PlanReport::new(
        &scenario,
        &config,
        rec.settings.budget_ms,
        &result,
        0.0,
        rec.tree.is_some(),
    );
    report.task = rec.task;
    // The settings are compared as recorded (the replay's iteration budget
    // is the recorded count); the planning time may differ.
    let mut recorded_doc = recorded.clone();
    let mut replayed_doc = serde_json::to_value(&report).map_err(|e| format!("{name}: {e}"))?;
    for doc in [&mut recorded_doc, &mut replayed_doc] {
        if let Some(o) = doc.as_object_mut() {
            o.remove("time_ms");
            // What `mcone plan` adds beside the report (the box it was shown,
            // a Monte-Carlo replay, a diagnosis) is not re-run; a robust
            // plan's box is in `settings.uncertainty`, which is compared.
            o.remove("uncertainty");
            o.remove("monte_carlo");
            o.remove("diagnosis");
        }
    }
    if let Some(s) = replayed_doc.get_mut("settings") {
        s["max_iterations"] = rec.settings.max_iterations.into();
    }
    let difference = first_difference(&recorded_doc, &replayed_doc, "");
    let file_unchanged = Scenario::load(std::path::Path::new(&rec.scenario))
        .ok()
        .map(|s| scenario_sha256(&s.file) == rec.scenario_sha256);
    Ok(Replay {
        scenario,
        result,
        report,
        difference,
        file_unchanged,
    })
}
