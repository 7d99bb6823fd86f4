//! `mcone plan --replay PLAN_JSON`: re-plan a saved plan report from the
//! scenario and settings it records and say whether the result is identical
//! (DESIGN §6.6). The planner is deterministic per seed and a clock-cut run is
//! replayed by its iteration count, so identical means bit for bit: every
//! field of the report but the planning time. The core checks the document
//! first (`replay::check_report`): an edited plan is refused, the field
//! named; a replay that differs says first whether the scenario on disk
//! hashes differently from the recorded one.

use crate::args::PlanArgs;
use crate::output::print_json;
use crate::plan::{print_summary, write_trajectory};
use crate::{Invalid, Outcome};
use motioncone_core::replay::{read_report, replay};
use std::path::Path;

pub fn run(path: &Path, a: &PlanArgs) -> Result<Outcome, Invalid> {
    let name = path.display().to_string();
    let recorded = read_report(path).map_err(Invalid)?;
    let t0 = std::time::Instant::now();
    let r = replay(&recorded, &name).map_err(Invalid)?;
    let mut replayed = r.report;
    replayed.time_ms = t0.elapsed().as_secs_f64() * 1e3;
    let (scenario, result, difference, on_disk) = (r.scenario, r.result, r.difference, r.file_unchanged);
    // A replay that differs says first whether the scenario's hash does.
    let why = difference.as_ref().and_then(|_| r.hashes.why(&name));
    let recorded_scenario = replayed.scenario.clone();
    let written = write_trajectory(a, &scenario, &result)?;
    let outcome = if difference.is_none() {
        Outcome::Done
    } else {
        Outcome::NotFound
    };
    if a.json {
        print_json(&serde_json::json!({
            "identical": difference.is_none(),
            "first_difference": difference.as_ref().map(|d| serde_json::json!({
                "at": d.at, "recorded": d.recorded, "replayed": d.replayed
            })),
            "scenario_file_unchanged": on_disk,
            "scenario_sha256_on_disk": r.hashes.on_disk,
            "why": why,
            "report": replayed,
        }))?;
        return Ok(outcome);
    }
    print_summary(&replayed, &result);
    match on_disk {
        Some(true) => out!(
            "scenario  {} on disk is unchanged since the plan was made",
            recorded_scenario
        ),
        Some(false) => out!(
            "scenario  {} on disk has CHANGED since the plan was made; replayed the recorded copy",
            recorded_scenario
        ),
        None => out!(
            "scenario  {} is not on disk here; replayed the recorded copy",
            recorded_scenario
        ),
    }
    match &difference {
        None => out!("replay: identical to {name} (every field but the planning time)"),
        Some(d) => out!(
            "replay: DIFFERENT from {name}{}: first at {}: recorded {}, replayed {}",
            why.as_ref().map_or(String::new(), |w| format!(": {w}")),
            d.at,
            d.recorded,
            d.replayed
        ),
    }
    if let Some(w) = written {
        out!("{w}");
    }
    Ok(outcome)
}
