//! The run file's reader refuses what the format forbids, naming the file
//! and the field; a run recorded in the ideal world reads back whole.

use super::run_file::{RunFactors, RunFile};
use super::{record_ideal, run_file};
use crate::scenario::Scenario;
use serde_json::{Value, json};
use std::sync::OnceLock;

/// The low-friction square at the weak corner of ±30 % (friction and grip
/// 0.7, mass 1.3): the first plan misses there, so the loop replans.
fn weak_corner_run() -> &'static RunFile {
    static RUN: OnceLock<RunFile> = OnceLock::new();
    RUN.get_or_init(|| {
        let s = Scenario::from_toml(
            include_str!("../../../assets/scenarios/square-offset-low-friction.toml"),
            "square-offset-low-friction.toml",
        )
        .unwrap();
        let truth = RunFactors {
            friction: 0.7,
            grip: 0.7,
            mass: 1.3,
        };
        record_ideal(&s, "square-offset-low-friction.toml", truth, 0.05, 0.05, 0).unwrap()
    })
}

fn doc() -> Value {
    serde_json::to_value(weak_corner_run()).unwrap()
}

fn refusal(v: &Value) -> String {
    RunFile::from_json(&v.to_string(), "run.json")
        .unwrap_err()
        .to_string()
}

#[test]
fn a_recorded_run_reads_back_whole_and_replans() {
    let run = weak_corner_run();
    let text = serde_json::to_string(run).unwrap();
    let back = RunFile::from_json(&text, "run.json").unwrap();
    assert_eq!(&back, run);
    assert!(!run.replans.is_empty(), "the weak corner replans");
    assert!(run.within_tolerance, "the closed loop reaches the goal");
    assert_eq!(
        run.trace.iter().filter(|r| r.replan).count(),
        run.replans.len(),
        "each replan is marked on its row"
    );
    let last = run.trace.last().unwrap();
    assert!(
        last.pusher.is_none() && last.twist.is_none(),
        "the last row is done"
    );
    assert_eq!(run.final_pose, last.true_pose);
    let e = last.estimate.unwrap();
    assert!(e.friction < 1.0, "the estimate learnt the low friction: {e:?}");
}

#[test]
fn a_wrong_kind_or_version_is_refused() {
    let mut v = doc();
    v["kind"] = json!("motioncone.plan");
    assert!(
        refusal(&v).starts_with("run.json: kind: is \"motioncone.plan\""),
        "{}",
        refusal(&v)
    );
    let mut v = doc();
    v["version"] = json!(2);
    assert!(
        refusal(&v).starts_with("run.json: version: is 2;"),
        "{}",
        refusal(&v)
    );
}

#[test]
fn a_missing_field_is_named_even_where_null_is_allowed() {
    let mut v = doc();
    v.as_object_mut().unwrap().remove("goal");
    assert!(
        refusal(&v).starts_with("run.json: goal: missing field"),
        "{}",
        refusal(&v)
    );
    let mut v = doc();
    v["trace"][3].as_object_mut().unwrap().remove("estimate");
    assert!(
        refusal(&v).starts_with("run.json: trace[3].estimate: missing field"),
        "{}",
        refusal(&v)
    );
    // null is how an absent value is written.
    let mut v = doc();
    v["trace"][3]["estimate"] = Value::Null;
    assert!(RunFile::from_json(&v.to_string(), "run.json").is_ok());
}

#[test]
fn a_non_finite_number_is_refused_with_its_place() {
    // JSON has no NaN; serde_json reads an overflowing literal as infinity.
    let text = doc().to_string();
    let mut v = doc();
    v["trace"][2]["true"][1] = json!(12345.678);
    let text = text.replace(&doc()["trace"][2].to_string(), &v["trace"][2].to_string());
    let text = text.replacen("12345.678", "1e999", 1);
    let e = RunFile::from_json(&text, "run.json").unwrap_err().to_string();
    assert!(e.starts_with("run.json: trace[2].true"), "{e}");
    // Python's json.dumps writes NaN, which is not JSON.
    let e = RunFile::from_json(&text.replacen("1e999", "NaN", 1), "run.json")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("run.json: trace[2].true"), "{e}");
}

#[test]
fn rows_out_of_time_order_are_refused() {
    let mut v = doc();
    let t4 = v["trace"][4]["t"].as_f64().unwrap();
    v["trace"][5]["t"] = json!(t4 - 0.005);
    assert!(
        refusal(&v).starts_with("run.json: trace[5].t: ") && refusal(&v).contains("time order"),
        "{}",
        refusal(&v)
    );
}

#[test]
fn wrong_units_and_a_bad_rate_are_refused() {
    let mut v = doc();
    v["units"]["pose"] = json!("m, m, rad");
    assert!(refusal(&v).starts_with("run.json: units: "), "{}", refusal(&v));
    let mut v = doc();
    v["rate_hz"] = json!(0.0);
    assert!(refusal(&v).starts_with("run.json: rate_hz: "), "{}", refusal(&v));
    let mut v = doc();
    v["replans"][0]["reason"] = json!("boredom");
    assert!(
        refusal(&v).starts_with("run.json: replans[0].reason: "),
        "{}",
        refusal(&v)
    );
}

#[test]
fn a_row_is_found_by_time() {
    let run = weak_corner_run();
    let (t0, t1) = run.span();
    assert!(t1 > t0);
    assert_eq!(run.row_at(t0 - 1.0), run.trace.first());
    assert_eq!(run.row_at(t1 + 1.0), run.trace.last());
    let mid = run.trace[run.trace.len() / 2].t;
    assert_eq!(run.row_at(mid).unwrap().t, mid);
    assert!(run_file::pose(&run.start).x.abs() < 1.0);
}
