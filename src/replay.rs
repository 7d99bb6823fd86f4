//! `mcone plan --replay PLAN_JSON`: re-plan a saved plan report from the
//! scenario and settings it records and say whether the result is identical
//! (DESIGN §6.6). The planner is deterministic per seed and a clock-cut run is
//! replayed by its iteration count, so identical means bit for bit: every
//! field of the report but the planning time.

use crate::args::PlanArgs;
use crate::output::print_json;
use crate::plan::{print_summary, write_trajectory};
use crate::{Invalid, Outcome};
use motioncone_core::Scenario;
use motioncone_core::planner::plan;
use motioncone_core::report::{PlanReport, PlanSettings, scenario_sha256};
use motioncone_core::scenario::{ScenarioFile, TaskOverride};
use serde::Deserialize;
use serde_json::Value;
use std::path::Path;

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

/// The first place two JSON documents differ, as a JSON pointer with both
/// values; `None` when they are equal.
fn first_difference(a: &Value, b: &Value, at: &str) -> Option<(String, String, String)> {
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
                    None => return Some((path, v.to_string(), "(absent)".into())),
                }
            }
            y.keys()
                .find(|k| !x.contains_key(*k))
                .map(|k| (format!("{at}/{k}"), "(absent)".into(), y[k].to_string()))
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .find_map(|(i, (v, w))| first_difference(v, w, &format!("{at}/{i}"))),
        _ if a == b => None,
        _ => Some((at.to_string(), short(a), short(b))),
    }
}

/// A value for a message: arrays by their length, everything else as JSON.
fn short(v: &Value) -> String {
    match v {
        Value::Array(x) => format!("{} items", x.len()),
        _ => v.to_string(),
    }
}

pub fn run(path: &Path, a: &PlanArgs) -> Result<Outcome, Invalid> {
    let name = path.display().to_string();
    let text =
        std::fs::read_to_string(path).map_err(|e| Invalid(format!("{name}: cannot read: {e}")))?;
    let mut recorded_doc: Value =
        serde_json::from_str(&text).map_err(|e| Invalid(format!("{name}: not a JSON plan report: {e}")))?;
    let rec: Recorded = serde_path_to_error::deserialize(&recorded_doc).map_err(|e| {
        Invalid(format!(
            "{name}: {}: {} (is this the output of `mcone plan --json`?)",
            e.path(),
            e.inner()
        ))
    })?;
    if scenario_sha256(&rec.scenario_file) != rec.scenario_sha256 {
        return Err(Invalid(format!(
            "{name}: scenario_sha256: does not match the recorded scenario_file (the report was edited)"
        )));
    }
    let mut scenario = Scenario::from_file(&rec.scenario_file, &rec.scenario)
        .map_err(|e| Invalid(format!("{name}: scenario_file: {e}")))?;
    // The task the plan was made for (`--start`/`--goal`), not the file's.
    if let Some(t) = &rec.task {
        scenario = scenario
            .with_task(t)
            .map_err(|e| Invalid(format!("{name}: task: {e}")))?;
    }
    let mut config = rec
        .settings
        .config()
        .map_err(|e| Invalid(format!("{name}: {e}")))?;
    // A run the clock stopped ran `iterations`; one that ended by itself ran
    // no more than that either.
    config.max_iterations = config.max_iterations.min(rec.iterations);
    let t0 = std::time::Instant::now();
    let result = plan(&scenario, &config, &mut |_| false).map_err(|e| Invalid(format!("{name}: {e}")))?;
    let ms = t0.elapsed().as_secs_f64() * 1e3;
    let mut replayed = PlanReport::new(
        &scenario,
        &config,
        rec.settings.budget_ms,
        &result,
        ms,
        rec.tree.is_some(),
    );
    replayed.task = rec.task;
    // The settings are compared as recorded (the replay's iteration budget
    // is the recorded count); the planning time may differ.
    let mut replayed_doc = serde_json::to_value(&replayed)?;
    for doc in [&mut recorded_doc, &mut replayed_doc] {
        if let Some(o) = doc.as_object_mut() {
            o.remove("time_ms");
            // What `mcone plan` adds beside the report (the box it was shown,
            // a Monte-Carlo replay, a diagnosis) is not re-run; a robust plan's box is in
            // `settings.uncertainty`, which is compared.
            o.remove("uncertainty");
            o.remove("monte_carlo");
            o.remove("diagnosis");
        }
    }
    if let Some(s) = replayed_doc.get_mut("settings") {
        s["max_iterations"] = rec.settings.max_iterations.into();
    }
    let difference = first_difference(&recorded_doc, &replayed_doc, "");
    // Whether the scenario file on disk still says what the plan recorded.
    let on_disk = Scenario::load(Path::new(&rec.scenario))
        .ok()
        .map(|s| scenario_sha256(&s.file) == rec.scenario_sha256);
    let written = write_trajectory(a, &scenario, &result)?;
    let outcome = if difference.is_none() {
        Outcome::Done
    } else {
        Outcome::NotFound
    };
    if a.json {
        print_json(&serde_json::json!({
            "identical": difference.is_none(),
            "first_difference": difference.as_ref().map(|(at, was, now)| serde_json::json!({
                "at": at, "recorded": was, "replayed": now
            })),
            "scenario_file_unchanged": on_disk,
            "report": replayed,
        }))?;
        return Ok(outcome);
    }
    print_summary(&replayed, &result);
    match on_disk {
        Some(true) => out!(
            "scenario  {} on disk is unchanged since the plan was made",
            rec.scenario
        ),
        Some(false) => out!(
            "scenario  {} on disk has CHANGED since the plan was made; replayed the recorded copy",
            rec.scenario
        ),
        None => out!(
            "scenario  {} is not on disk here; replayed the recorded copy",
            rec.scenario
        ),
    }
    match &difference {
        None => out!("replay: identical to {name} (every field but the planning time)"),
        Some((at, was, now)) => out!("replay: DIFFERENT from {name} at {at}: recorded {was}, replayed {now}"),
    }
    if let Some(w) = written {
        out!("{w}");
    }
    Ok(outcome)
}
