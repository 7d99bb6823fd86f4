//! End-to-end tests of how `mcone` reads a saved plan (DESIGN §6.6):
//! `plan --replay` and `plot plan --plan` refuse, in the same words, a
//! document that is not a plan, one whose path no longer follows from its
//! twists or whose pushes no longer follow from its path, and one whose
//! scenario does not hash as recorded; a replay that differs because the
//! scenario on disk does says so, with both hashes.
#![allow(clippy::unwrap_used, missing_docs)]

mod common;

use common::{json, mcone, refusal, scratch};
use serde_json::Value;

const T: &str = "assets/scenarios/t-shape-regrasp.toml";

/// The plan report `mcone plan T --json` prints.
fn planned() -> Value {
    let out = mcone(&["plan", T, "--json"]);
    assert_eq!(out.status.code(), Some(0));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// The refusal of `plan --replay FILE` and of `plot plan --plan FILE`,
/// asserting they are the same words.
fn both_refuse(file: &str) -> String {
    let replay = refusal(&["plan", "--replay", file]);
    let png = scratch("refused.png", "");
    let plot = refusal(&["plot", "plan", "-o", png.to_str().unwrap(), "--plan", file]);
    assert_eq!(replay, plot, "plan --replay and plot plan --plan say the same");
    replay
}

#[test]
fn a_document_that_is_not_a_plan_is_refused() {
    let cone = json(&["cone", T, "--json"]);
    let file = scratch("cone.json", &cone.to_string());
    let f = file.to_str().unwrap();
    assert_eq!(
        both_refuse(f).trim(),
        format!(
            "mcone: {f}: missing field `scenario_sha256`: not a plan report (is this the output of `mcone plan --json`?)"
        )
    );
}

#[test]
fn a_path_pose_shifted_by_3_mm_is_refused_naming_it() {
    let mut doc = planned();
    let n = doc["path"].as_array().unwrap().len();
    assert!(n > 2, "a plan of several edges");
    let k = n - 1;
    let x = doc["path"][k]["pose"][0].as_f64().unwrap();
    doc["path"][k]["pose"][0] = (x + 3.0).into();
    let file = scratch("shifted.json", &doc.to_string());
    let f = file.to_str().unwrap();
    let why = both_refuse(f);
    assert!(why.starts_with(&format!("mcone: {f}: path[{k}].pose: ")), "{why}");
    assert!(
        why.contains(&format!("does not follow from path[{}] by its twist", k - 1)),
        "{why}"
    );
    assert!(
        why.contains("3 mm and 0 deg away; the report was edited)"),
        "{why}"
    );
}

#[test]
fn a_push_that_does_not_follow_from_the_path_is_refused_naming_it() {
    let mut doc = planned();
    let last = doc["pushes"].as_array().unwrap().len() - 1;
    let z = doc["pushes"][last]["to"][1].as_f64().unwrap();
    doc["pushes"][last]["to"][1] = (z + 3.0).into();
    let file = scratch("push.json", &doc.to_string());
    let why = both_refuse(file.to_str().unwrap());
    assert!(
        why.contains(&format!(": pushes[{last}].to: "))
            && why.contains(&format!("but the path's push {} has", last + 1)),
        "{why}"
    );
}

#[test]
fn a_scenario_that_does_not_hash_as_recorded_is_refused_naming_both_hashes() {
    let mut doc = planned();
    let recorded = doc["scenario_sha256"].as_str().unwrap().to_string();
    doc["scenario_file"]["object"]["mass"] = 70.0.into();
    let file = scratch("hash.json", &doc.to_string());
    let why = both_refuse(file.to_str().unwrap());
    assert!(
        why.contains(&format!(
            ": scenario_sha256: does not match the recorded scenario_file (the report was edited): it records {recorded}, the scenario_file hashes to "
        )),
        "{why}"
    );
}

#[test]
fn a_replay_on_a_changed_scenario_says_the_hash_differs_before_the_field() {
    // The plan of a scenario file that has changed on disk since: its
    // report carries its own copy, so it is a plan, but replaying the copy
    // on the changed file's mass differs, and the replay says why first.
    let text = std::fs::read_to_string(T).unwrap();
    let before = scratch("t-before.toml", &text);
    let b = before.to_str().unwrap();
    let out = mcone(&["plan", b, "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    let recorded = doc["scenario_sha256"].as_str().unwrap().to_string();
    // Another seed plans differently, so the replay differs …
    let mut other = doc.clone();
    other["settings"]["seed"] = 7.into();
    let file = scratch("other-seed.json", &other.to_string());
    let f = file.to_str().unwrap();
    // … and with the scenario unchanged on disk, nothing is said of it.
    let out = mcone(&["plan", "--replay", f]);
    let said = String::from_utf8_lossy(&out.stdout).into_owned();
    assert_eq!(out.status.code(), Some(1), "{said}");
    assert!(
        said.contains(&format!("replay: DIFFERENT from {f}: first at /")),
        "{said}"
    );
    // With the file on disk changed, the replay names both hashes first.
    let heavier = edit_mass(&text);
    std::fs::write(&before, &heavier).unwrap();
    let out = mcone(&["plan", "--replay", f]);
    let said = String::from_utf8_lossy(&out.stdout).into_owned();
    assert_eq!(out.status.code(), Some(1), "{said}");
    assert!(
        said.contains(&format!(
            "replay: DIFFERENT from {f}: the scenario differs: {f} records scenario_sha256 {recorded} but {b} on disk hashes to "
        )),
        "{said}"
    );
    assert!(
        said.contains("(the replay uses the report's own copy): first at /"),
        "{said}"
    );
    let out = mcone(&["plan", "--replay", f, "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let d: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(d["identical"], false);
    assert_eq!(d["scenario_file_unchanged"], false);
    let on_disk = d["scenario_sha256_on_disk"].as_str().unwrap();
    assert_ne!(on_disk, recorded);
    assert!(d["why"].as_str().unwrap().contains(on_disk));
}

/// `text` (a scenario file) with its object's mass doubled.
fn edit_mass(text: &str) -> String {
    let mut out = Vec::new();
    let mut done = false;
    for line in text.lines() {
        match line.trim_start().strip_prefix("mass = ") {
            Some(rest) if !done => {
                let g: f64 = rest.split('#').next().unwrap().trim().parse().unwrap();
                out.push(format!("mass = {}", 2.0 * g));
                done = true;
            }
            _ => out.push(line.to_string()),
        }
    }
    assert!(done, "the scenario has a mass");
    out.join("\n") + "\n"
}

#[test]
fn an_untouched_plan_still_replays_and_plots() {
    let doc = planned();
    let file = scratch("good.json", &doc.to_string());
    let f = file.to_str().unwrap();
    let d = json(&["plan", "--replay", f, "--json"]);
    assert_eq!(d["identical"], true, "{}", d["first_difference"]);
    assert_eq!(d["why"], Value::Null);
    let png = scratch("good.png", "");
    let out = mcone(&["plot", "plan", "-o", png.to_str().unwrap(), "--plan", f]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
