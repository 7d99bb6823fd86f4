//! Re-planning a saved plan report (`mcone plan --replay`, Python's
//! `Plan.replay()`; DESIGN §6.6): from the scenario and settings it
//! records, and whether the result is identical. The planner is
//! deterministic per seed and a clock-cut run is replayed by its iteration
//! count, so identical means bit for bit: every field of the report but the
//! planning time.
//!
//! Every reader checks the document first ([`check_report`], check.rs): a
//! document that is not a plan, whose scenario does not hash as recorded,
//! or whose path no longer follows from its twists is refused, the field
//! named, as a scenario's errors name theirs (`plan.json: path[3].pose: …`).

use crate::Scenario;
use crate::planner::{PlanResult, plan};
use crate::report::{PlanReport, PlanSettings, scenario_sha256};
use crate::scenario::{ScenarioFile, TaskOverride};
use serde::Deserialize;
use serde_json::Value;

mod check;
pub use check::check_report;

/// The parts of a report a replay needs.
#[derive(Deserialize)]
struct Recorded {
    scenario: String,
    scenario_sha256: String,
    settings: PlanSettings,
    iterations: usize,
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
    /// The report's `scenario` and `scenario_sha256`, and the hash of the
    /// file at `scenario` on disk (`None` when it cannot be loaded): a
    /// replay that differs says first whether the scenario does.
    pub hashes: Hashes,
}

/// The recorded scenario's name and hash against the file on disk.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Hashes {
    /// The report's `scenario` (a path).
    pub scenario: String,
    /// The report's `scenario_sha256`.
    pub recorded: String,
    /// [`scenario_sha256`] of the file at `scenario` on disk.
    pub on_disk: Option<String>,
}

impl Hashes {
    /// Why a replay of a report named `name` may differ, when the
    /// scenario's hash does: `None` when the file on disk hashes as recorded
    /// or is not there.
    pub fn why(&self, name: &str) -> Option<String> {
        let disk = self.on_disk.as_ref().filter(|d| **d != self.recorded)?;
        Some(format!(
            "the scenario differs: {name} records scenario_sha256 {} but {} on disk hashes to {}, so the plan was made on another version of the scenario (the replay uses the report's own copy)",
            self.recorded, self.scenario, disk
        ))
    }
}

/// The plan report at `path`, read as JSON and checked ([`check_report`]):
/// `path: cannot read: …`, `path: not a JSON plan report: …`, or the
/// check's refusal naming the field.
pub fn read_report(path: &std::path::Path) -> Result<Value, String> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{name}: cannot read: {e}"))?;
    let doc: Value =
        serde_json::from_str(&text).map_err(|e| format!("{name}: not a JSON plan report: {e}"))?;
    check_report(&doc, &name)?;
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
    let actual = scenario_sha256(file);
    if actual != sha256 {
        return Err(format!(
            "{name}: scenario_sha256: does not match the recorded scenario_file (the report was edited): it records {sha256}, the scenario_file hashes to {actual}"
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

/// Re-plan the report `recorded` (named `name` in errors), checked first
/// ([`check_report`]), and compare.
pub fn replay(recorded: &Value, name: &str) -> Result<Replay, String> {
    let scenario = check_report(recorded, name)?;
    let rec: Recorded = serde_path_to_error::deserialize(recorded).map_err(|e| {
        format!(
            "{name}: {}: {} (is this the output of `mcone plan --json`?)",
            e.path(),
            e.inner()
        )
    })?;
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
    let on_disk = Scenario::load(std::path::Path::new(&rec.scenario))
        .ok()
        .map(|s| scenario_sha256(&s.file));
    let file_unchanged = on_disk.as_ref().map(|h| *h == rec.scenario_sha256);
    Ok(Replay {
        scenario,
        result,
        report,
        difference,
        file_unchanged,
        hashes: Hashes {
            scenario: rec.scenario,
            recorded: rec.scenario_sha256,
            on_disk,
        },
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::planner::PlannerConfig;
    use crate::scenario::shipped;

    /// The report `mcone plan --json` prints for a shipped scenario (a
    /// short search, which finds or not: both are plans).
    fn report(name: &str, task: Option<TaskOverride>) -> Value {
        let s = shipped(name);
        let s = match &task {
            Some(t) => s.with_task(t).unwrap(),
            None => s,
        };
        let c = PlannerConfig {
            max_iterations: 3000,
            ..PlannerConfig::for_scenario(&s)
        };
        let r = plan(&s, &c, &mut |_| false).unwrap();
        let mut rep = PlanReport::new(&s, &c, None, &r, 0.0, false);
        rep.task = task;
        serde_json::to_value(&rep).unwrap()
    }

    fn refusal(doc: &Value) -> String {
        check_report(doc, "plan.json").err().unwrap()
    }

    #[test]
    fn every_shipped_plan_passes_the_check_and_replays_identically() {
        for name in [
            "t-shape-regrasp.toml",
            "rect-regrasp.toml",
            "u-channel-route.toml",
            "z-bracket-route.toml",
            "square-offset-low-friction.toml",
        ] {
            let doc = report(name, None);
            assert!(
                doc["path"].as_array().unwrap().len() > 1,
                "{name}: a plan with edges"
            );
            check_report(&doc, name).unwrap();
            let r = replay(&doc, name).unwrap();
            assert_eq!(r.difference, None, "{name}");
        }
        let moved = TaskOverride {
            start: Some([2.0, -1.0, 5.0]),
            goal: None,
        };
        check_report(&report("t-shape-regrasp.toml", Some(moved)), "moved").unwrap();
    }

    #[test]
    fn a_document_that_is_not_a_plan_is_refused_in_words() {
        let cone = serde_json::json!({"scenario": "a.toml", "pose": [0, 0, 0], "pushers": []});
        assert_eq!(
            refusal(&cone),
            "plan.json: missing field `scenario_sha256`: not a plan report (is this the output of `mcone plan --json`?)"
        );
        assert!(
            refusal(&serde_json::json!([1, 2]))
                .starts_with("plan.json: not a JSON plan report (not an object")
        );
        let mut doc = report("t-shape-regrasp.toml", None);
        doc["path"] = serde_json::json!("nowhere");
        assert!(
            refusal(&doc).starts_with("plan.json: path: invalid type: string"),
            "{}",
            refusal(&doc)
        );
    }

    #[test]
    fn a_path_pose_shifted_by_3_mm_is_refused_naming_it() {
        let mut doc = report("t-shape-regrasp.toml", None);
        let k = doc["path"].as_array().unwrap().len() / 2;
        let x = doc["path"][k]["pose"][0].as_f64().unwrap();
        doc["path"][k]["pose"][0] = (x + 3.0).into();
        let why = refusal(&doc);
        assert!(why.starts_with(&format!("plan.json: path[{k}].pose: ")), "{why}");
        assert!(
            why.contains(&format!("does not follow from path[{}] by its twist", k - 1)),
            "{why}"
        );
        assert!(why.contains("3 mm and 0 deg away"), "{why}");
        // The replay refuses it in the same words, before re-planning.
        assert_eq!(replay(&doc, "plan.json").err().unwrap(), why);
    }

    #[test]
    fn edited_pushes_start_goal_and_pushers_are_refused_naming_them() {
        let doc = report("t-shape-regrasp.toml", None);
        let edit = |f: &dyn Fn(&mut Value)| {
            let mut d = doc.clone();
            f(&mut d);
            refusal(&d)
        };
        let why =
            edit(&|d| d["pushes"][0]["to"][1] = (d["pushes"][0]["to"][1].as_f64().unwrap() - 3.0).into());
        assert!(why.starts_with("plan.json: pushes[0].to: "), "{why}");
        assert!(why.contains("but the path's push 1 has"), "{why}");
        let why = edit(&|d| d["pushes"][0]["pusher"] = "elsewhere".into());
        assert!(
            why.starts_with("plan.json: pushes[0].pusher: \"elsewhere\""),
            "{why}"
        );
        let why = edit(&|d| d["pushes"].as_array_mut().unwrap().clear());
        assert!(
            why.starts_with("plan.json: pushes: 0 push(es), but the path's edges make"),
            "{why}"
        );
        let why = edit(&|d| d["path"][0]["pose"][2] = 45.0.into());
        assert!(
            why.starts_with("plan.json: path[0].pose: [0, 0, 45] is not the task's start"),
            "{why}"
        );
        let why = edit(&|d| d["goal"][0] = 99.0.into());
        assert!(why.starts_with("plan.json: goal: [99, "), "{why}");
        let why = edit(&|d| d["path"][1]["pusher"] = "top".into());
        assert!(
            why.starts_with("plan.json: path[1].pusher: no pusher \"top\" in scenario_file; it has "),
            "{why}"
        );
        let why = edit(&|d| d["path"][1]["twist"] = Value::Null);
        assert_eq!(why, "plan.json: path[1].twist: missing (every edge has a twist)");
    }

    #[test]
    fn a_scenario_that_does_not_hash_as_recorded_is_refused_naming_both_hashes() {
        let doc = report("t-shape-regrasp.toml", None);
        let recorded = doc["scenario_sha256"].as_str().unwrap().to_string();
        let mut edited = doc.clone();
        edited["scenario_file"]["object"]["mass"] = 123.0.into();
        let why = refusal(&edited);
        assert!(
            why.starts_with(&format!(
                "plan.json: scenario_sha256: does not match the recorded scenario_file (the report was edited): it records {recorded}, the scenario_file hashes to "
            )),
            "{why}"
        );
        assert!(!why.ends_with(&recorded), "the two hashes differ: {why}");
    }

    #[test]
    fn a_scenario_changed_on_disk_is_named_with_both_hashes() {
        let h = Hashes {
            scenario: "a.toml".into(),
            recorded: "aaaa".into(),
            on_disk: Some("bbbb".into()),
        };
        assert_eq!(
            h.why("p.json").unwrap(),
            "the scenario differs: p.json records scenario_sha256 aaaa but a.toml on disk hashes to bbbb, so the plan was made on another version of the scenario (the replay uses the report's own copy)"
        );
        let same = Hashes {
            on_disk: Some("aaaa".into()),
            ..h.clone()
        };
        assert_eq!(same.why("p.json"), None);
        assert_eq!(Hashes { on_disk: None, ..h }.why("p.json"), None);
    }
}
