//! End-to-end tests of `mcone` (DESIGN §6): the subcommands on the shipped
//! scenarios, their JSON contract, and refusals with exit code 2.
#![allow(clippy::unwrap_used, missing_docs)]

mod common;

use common::{json, mcone, refusal, refused, scratch};
use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

const RECT: &str = "assets/scenarios/rect-validation.toml";

#[test]
fn cone_reports_four_edges_per_pusher_and_the_minimum_grip() {
    let d = json(&["cone", RECT, "--json"]);
    assert_eq!(d["units"]["pose"][0], "mm");
    assert_eq!(d["holds"], true);
    // Finger at the COM: holding needs 2 μ N = m g.
    let min = d["min_grip_to_hold"].as_f64().unwrap();
    assert!((min - 0.113 * 9.81 / (2.0 * 0.5)).abs() < 1e-9, "{min}");
    let pushers = d["pushers"].as_array().unwrap();
    let names: Vec<&str> = pushers.iter().map(|p| p["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["left", "right", "bottom"]);
    for p in pushers {
        assert_eq!(p["generators"].as_array().unwrap().len(), 4);
        assert_eq!(p["edges"].as_array().unwrap().len(), 4);
        assert_eq!(p["facets"].as_array().unwrap().len(), 4);
        let curved = p["curved"].as_array().unwrap();
        assert_eq!(curved.len(), 4);
        assert!(curved.iter().all(|f| f.as_array().unwrap().len() == 16));
    }
    // The readable table names the same things.
    let out = mcone(&["cone", RECT]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("holds the object: yes") && text.contains("pusher bottom"),
        "{text}"
    );
}

#[test]
fn every_shipped_scenario_loads() {
    for entry in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenarios")).unwrap() {
        let path = entry.unwrap().path();
        let d = json(&["cone", path.to_str().unwrap(), "--json"]);
        assert_eq!(d["holds"], true, "{}", path.display());
    }
}

#[test]
fn a_weak_grip_has_no_cone_but_says_what_would_hold() {
    let d = json(&["cone", RECT, "--grip", "0.5", "--json"]);
    assert_eq!(d["holds"], false);
    assert!(d["pushers"][0]["edges"].as_array().unwrap().is_empty());
    assert!(d["min_grip_to_hold"].as_f64().unwrap() > 0.5);
}

#[test]
fn negative_poses_parse_with_and_without_equals() {
    let a = json(&["cone", RECT, "--pose=-5,2,-10", "--json"]);
    let b = json(&["cone", RECT, "--pose", "-5,2,-10", "--json"]);
    assert_eq!(a["pose"], serde_json::json!([-5.0, 2.0, -10.0]));
    assert_eq!(a, b);
}

#[test]
fn check_follows_the_contract() {
    let d = json(&["check", RECT, "--twist=10,0,0", "--json"]);
    let left = &d["pushers"][0];
    assert_eq!(left["name"], "left");
    let r = &left["results"][0];
    assert_eq!(r["twist"], serde_json::json!([10.0, 0.0, 0.0]));
    // Pushed from the left, the object slides right: sticks at 45 N.
    assert_eq!(r["sticks"], true);
    assert!(r["grip_interval"][0].as_f64().unwrap() < 45.0);
    // The right pusher cannot pull.
    let right = &d["pushers"][1]["results"][0];
    assert_eq!(right["sticks"], false);
    assert!(right["grip_interval"].is_null());

    let file = scratch("twists.txt", "# vx, vz, w\n10,0,0\n0, 5, 0\n\n-1,-1,3\n");
    let d = json(&["check", RECT, "--twists", file.to_str().unwrap(), "--json"]);
    assert_eq!(d["pushers"][2]["results"].as_array().unwrap().len(), 3);
    // Lifting on the bottom pusher always sticks.
    assert_eq!(d["pushers"][2]["results"][1]["sticks"], true);
}

#[test]
fn validate_counts_every_push_and_is_deterministic() {
    let args = [
        "validate", RECT, "--pushes", "300", "--seed", "7", "--refine", "1,8", "--json",
    ];
    let d = json(&args);
    let t = &d["table"];
    let total: u64 = ["inside_stick", "inside_slip", "outside_stick", "outside_slip"]
        .iter()
        .map(|k| t[k].as_u64().unwrap())
        .sum();
    assert_eq!(total, 300);
    assert_eq!(d["refined"].as_array().unwrap().len(), 2);
    assert_eq!(d, json(&args));
    let other = json(&["validate", RECT, "--pushes", "300", "--seed", "8", "--json"]);
    assert_ne!(d["table"], other["table"]);
}

#[test]
fn bad_input_exits_2_naming_the_field() {
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/rect-validation.toml"
    ))
    .unwrap();
    let cases = [
        ("mass = 113", "mass = -1", "object.mass"),
        ("mass = 113", "mass = nan", "object.mass"),
        ("mass = 113", "mass = 113\ncolour = \"red\"", "colour"),
        (
            "[[-40, -19], [40, -19], [40, 19], [-40, 19]]",
            "[[-40, -19], [-40, 19], [40, 19], [40, -19]]",
            "object.polygon",
        ),
        (
            "[[-40, -19], [40, -19], [40, 19], [-40, 19]]",
            "[[-40, -19], [40, 19], [40, -19], [-40, 19]]",
            "object.polygon",
        ),
        ("a = [-40, -12]", "a = [-39, -12]", "pusher[0].a"),
        ("normal = [1, 0]", "normal = [0, 0]", "pusher[0].normal"),
        ("normal = [1, 0]", "normal = [-1, 0]", "pusher[0].normal"),
        ("at = [0, 0]", "at = [38, 0]", "grasp.at"),
        ("goal = [10, 0, 0]", "goal = [60, 0, 0]", "task.goal"),
    ];
    for (from, to, field) in cases {
        assert!(base.contains(from), "{from}");
        let p = scratch("bad.toml", &base.replacen(from, to, 1));
        refused(&["cone", p.to_str().unwrap()], field);
        // The message also names the file.
        let out = mcone(&["cone", p.to_str().unwrap()]);
        assert!(String::from_utf8_lossy(&out.stderr).contains("bad.toml"));
    }
    refused(&["cone", "no/such/file.toml"], "cannot read");
    refused(&["cone", RECT, "--pose=500,0,0"], "--pose");
    refused(&["cone", RECT, "--grip=-3"], "--grip");
    refused(&["cone", RECT, "--pose=1,2"], "three");
    refused(&["check", RECT, "--twist=0,0,0"], "zero twist");
    refused(&["validate", RECT, "--pusher", "top"], "--pusher");
}

#[test]
fn plan_follows_the_contract() {
    let d = json(&[
        "plan",
        "assets/scenarios/t-shape-regrasp.toml",
        "--seed",
        "3",
        "--tree",
        "--json",
    ]);
    assert_eq!(d["found"], true);
    for key in ["time_ms", "iterations", "nodes", "cost"] {
        assert!(d[key].is_number(), "{key}");
    }
    let path = d["path"].as_array().unwrap();
    assert!(path[0]["pusher"].is_null() && path[0]["twist"].is_null());
    assert_eq!(path[0]["pose"], serde_json::json!([0.0, 0.0, 0.0]));
    let last = path.last().unwrap()["pose"].as_array().unwrap().clone();
    let goal = [25.0, 17.5, 0.0];
    let tol = [1.0, 1.0, 2.0];
    for k in 0..3 {
        assert!((last[k].as_f64().unwrap() - goal[k]).abs() <= tol[k], "{last:?}");
    }
    let pushes = d["pushes"].as_array().unwrap();
    assert!(!pushes.is_empty());
    for p in pushes {
        assert!(["left", "right", "bottom"].contains(&p["pusher"].as_str().unwrap()));
        assert_eq!(p["from"].as_array().unwrap().len(), 3);
        assert_eq!(p["twist"].as_array().unwrap().len(), 3);
    }
    let tree = &d["tree"];
    assert_eq!(
        tree["nodes"].as_array().unwrap().len() as u64,
        d["nodes"].as_u64().unwrap()
    );
    assert_eq!(
        tree["edges"].as_array().unwrap().len() + 1,
        tree["nodes"].as_array().unwrap().len()
    );
    // The readable summary names the pushes.
    let out = mcone(&["plan", "assets/scenarios/t-shape-regrasp.toml", "--seed", "3"]);
    assert!(out.status.success());
    assert!(String::from_utf8(out.stdout).unwrap().contains("push 1:"));
}

#[test]
fn plan_out_of_budget_exits_1_with_the_closest_node() {
    let out = mcone(&[
        "plan",
        "assets/scenarios/t-shape-regrasp.toml",
        "--iterations",
        "0",
        "--json",
    ]);
    // No iteration at all: only the straight push from the start is tried,
    // and on the T it would take the finger patch off the object.
    assert_eq!(out.status.code(), Some(1));
    let d: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(d["found"], false);
    assert!(!d["path"].as_array().unwrap().is_empty());
}

#[test]
fn plan_refuses_a_grasp_that_cannot_hold() {
    refused(
        &["plan", "assets/scenarios/t-shape-regrasp.toml", "--grip", "1"],
        "6.869 N",
    );
}

#[test]
fn bench_runs_both_planners_beside_the_papers_figures() {
    let d = json(&[
        "bench",
        "assets/scenarios/rect-regrasp.toml",
        "--seeds",
        "2",
        "--json",
    ]);
    let rows = d["rows"].as_array().unwrap();
    let planners: Vec<&str> = rows.iter().map(|r| r["planner"].as_str().unwrap()).collect();
    assert_eq!(planners, ["motion-cone", "rejection-check"]);
    // The paper's Table II medians (s) for the rectangular prism.
    assert_eq!(rows[0]["paper_time_s"], 0.67);
    assert_eq!(rows[1]["paper_time_s"], 2.54);
    for r in rows {
        assert_eq!(r["runs"], 2);
        assert_eq!(r["success_rate"], 1.0);
        assert!(r["time_ms"]["median"].as_f64().is_some_and(|t| t > 0.0));
    }
    assert_eq!(rows[0]["rejection_samples"], Value::Null);
    assert_eq!(rows[1]["rejection_samples"], 32);
    assert_eq!(
        rows[1]["cost"]["median"], 1.1,
        "32 samples find the one-push plan"
    );
    // The paper's rejection check refuses a sample whose push slips: on
    // the rect it never finds the single push the sampled twists do.
    let paper = json(&[
        "bench",
        "assets/scenarios/rect-regrasp.toml",
        "--seeds",
        "2",
        "--baseline-samples",
        "0",
        "--json",
    ]);
    let base = &paper["rows"][1];
    assert_eq!(base["rejection_samples"], 0);
    assert_eq!(base["success_rate"], 1.0);
    assert_eq!(base["cost"]["median"], 2.0);
    assert_eq!(
        paper["rows"][0]["cost"], rows[0]["cost"],
        "the motion cone is unchanged"
    );
}

#[test]
fn a_closed_pipe_ends_quietly() {
    // `mcone … | head`: the reader goes away after the first bytes. The
    // output (MBs of curved faces) is far larger than a pipe's buffer.
    use std::io::Read;
    let mut child = Command::new(env!("CARGO_BIN_EXE_mcone"))
        .args(["cone", RECT, "--samples", "4000", "--json"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(first[0], b'{');
    assert_eq!(out.status.code(), Some(0));
    assert!(out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn command_line_values_are_refused_like_the_files_values() {
    // The file refuses |θ| > 360°, so --pose does too.
    refused(
        &["check", RECT, "--pose=0,0,1000", "--twist=1,0,0"],
        "--pose: θ = 1000 deg",
    );
    refused(&["plan", RECT, "--cost-threshold", "nan"], "--cost-threshold");
    refused(&["plan", RECT, "--cost-threshold", "-1"], "--cost-threshold");
    // Negative numbers need no `=`, and reach our own range check.
    refused(&["cone", RECT, "--grip", "-5"], "--grip: -5 N is out of range");
    // A grip too weak to plan with names the flag, or the file's field.
    refused(
        &["plan", RECT, "--grip", "0.1"],
        "--grip: the grasp does not hold",
    );
    let weak = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/rect-validation.toml"
    ))
    .unwrap()
    .replacen("force = 45", "force = 0.1", 1);
    let p = scratch("weak.toml", &weak);
    refused(
        &["plan", p.to_str().unwrap()],
        "weak.toml: grasp.force: the grasp does not hold",
    );
}

#[test]
fn extreme_twists_keep_their_direction_and_print_compactly() {
    let verdicts = |t: &str| {
        let d = json(&["check", RECT, &format!("--twist={t}"), "--json"]);
        d["pushers"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["results"][0]["sticks"].as_bool().unwrap())
            .collect::<Vec<_>>()
    };
    let unit = verdicts("1,0.1,-0.2");
    assert_eq!(unit, [true, false, false]);
    assert_eq!(verdicts("1e300,1e299,-2e299"), unit);
    assert_eq!(verdicts("1e-300,1e-301,-2e-301"), unit);
    let text = String::from_utf8(mcone(&["check", RECT, "--twist=1e300,0,0"]).stdout).unwrap();
    assert!(text.lines().all(|l| l.chars().count() < 100), "{text}");
    assert!(text.contains("1.00e300"), "{text}");
}

#[test]
fn tables_fit_long_pusher_names() {
    let long = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/rect-validation.toml"
    ))
    .unwrap()
    .replacen("name = \"left\"", "name = \"left-side-wall-fixture\"", 1);
    let p = scratch("long.toml", &long);
    let text = String::from_utf8(mcone(&["check", p.to_str().unwrap(), "--twist=1,0,0"]).stdout).unwrap();
    // Every row's verdict column starts where the header's "exact" does.
    let lines: Vec<&str> = text.lines().skip_while(|l| !l.starts_with("pusher")).collect();
    let col = lines[0].find("exact").unwrap();
    for row in &lines[1..] {
        let v = row.find("sticks").or_else(|| row.find("slips")).unwrap();
        assert_eq!(
            row[..v].chars().count(),
            lines[0][..col].chars().count(),
            "{text}"
        );
    }
}

#[test]
fn help_and_messages_read_well() {
    let help = String::from_utf8(mcone(&["--help"]).stdout).unwrap();
    assert!(help.starts_with("motion cones for prehensile pushing"), "{help}");
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/rect-validation.toml"
    ))
    .unwrap();
    // A unitless number: no double space before "is out of range".
    let p = scratch("c.toml", &base.replacen("c = 0.6", "c = 1.5", 1));
    refused(
        &["cone", p.to_str().unwrap()],
        "grasp.c: 1.5 is out of range [0.1, 1]",
    );
    // No negative zero in a printed normal.
    let p = scratch("n.toml", &base.replacen("normal = [0, 1]", "normal = [1, 0]", 1));
    let err = String::from_utf8(mcone(&["cone", p.to_str().unwrap()]).stderr).unwrap();
    assert!(err.contains("inward normal [0.000, 1.000]"), "{err}");
    // An unreadable (binary) file names the file and the reason, no "-" field.
    let bin = std::env::temp_dir().join(format!("mcone-bin-{}.toml", std::process::id()));
    std::fs::write(&bin, [0u8, 0xff, 0xfe, 0x00]).unwrap();
    let err = String::from_utf8(mcone(&["cone", bin.to_str().unwrap()]).stderr).unwrap();
    assert!(err.contains(".toml: cannot read: not a text file"), "{err}");
    assert!(!err.contains(": -:"), "{err}");
}

/// `mcone plan --json` of `scenario` with `extra` flags, saved to a scratch file.
fn saved_plan(name: &str, scenario: &str, extra: &[&str]) -> PathBuf {
    let mut args = vec!["plan", scenario, "--json"];
    args.extend_from_slice(extra);
    let out = mcone(&args);
    assert!(
        out.status.code() == Some(0) || out.status.code() == Some(1),
        "{args:?}"
    );
    scratch(name, std::str::from_utf8(&out.stdout).unwrap())
}

#[test]
fn every_shipped_plan_replays_bit_for_bit() {
    for (name, extra) in [
        ("square-offset-high-friction", &[][..]),
        ("square-offset-low-friction", &["--tree"][..]),
        ("rect-regrasp", &[][..]),
        ("t-shape-regrasp", &["--tree"][..]),
        ("t-shape-regrasp", &["--baseline", "--seed", "3"][..]),
        // Cut short: no plan, replayed by its iteration count.
        ("t-shape-regrasp", &["--iterations", "1"][..]),
        // The analyses of a plan are not the plan.
        (
            "rect-regrasp",
            &["--uncertainty", "friction=0.1", "--monte-carlo", "50"][..],
        ),
    ] {
        let scenario = format!("assets/scenarios/{name}.toml");
        let saved = saved_plan("plan.json", &scenario, extra);
        let d = json(&["plan", "--replay", saved.to_str().unwrap(), "--json"]);
        assert_eq!(
            d["identical"], true,
            "{name} {extra:?}: {}",
            d["first_difference"]
        );
        assert_eq!(d["scenario_file_unchanged"], true);
        // The report records what a re-run needs.
        let rec: Value = serde_json::from_str(&std::fs::read_to_string(&saved).unwrap()).unwrap();
        assert_eq!(rec["settings"]["grip"], rec["scenario_file"]["grasp"]["force"]);
        assert_eq!(rec["settings"]["budget_ms"], 1000.0);
        assert_eq!(rec["scenario_sha256"].as_str().unwrap().len(), 64);
    }
}

#[test]
fn a_changed_replay_says_where_and_an_edited_report_is_refused() {
    let saved = saved_plan("plan.json", "assets/scenarios/t-shape-regrasp.toml", &[]);
    let mut rec: Value = serde_json::from_str(&std::fs::read_to_string(&saved).unwrap()).unwrap();
    // Another seed is a legitimate re-run that plans differently.
    rec["settings"]["seed"] = 5.into();
    rec["settings"]["planner"] = "rejection-check".into();
    rec["settings"]["rejection_samples"] = 32.into();
    let other = scratch("other.json", &rec.to_string());
    let out = mcone(&["plan", "--replay", other.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{text}");
    assert!(text.contains("replay: DIFFERENT"), "{text}");
    // Editing the recorded scenario breaks its hash.
    rec["scenario_file"]["object"]["mass"] = 70.0.into();
    let edited = scratch("edited.json", &rec.to_string());
    refused(&["plan", "--replay", edited.to_str().unwrap()], "scenario_sha256");
    let junk = scratch("junk.json", "{\"found\": true}");
    refused(&["plan", "--replay", junk.to_str().unwrap()], "junk.json");
}

#[test]
fn the_trajectory_gives_the_gripper_in_each_pushers_frame() {
    let csv = std::env::temp_dir().join(format!("mcone-traj-{}.csv", std::process::id()));
    let scenario = "assets/scenarios/t-shape-regrasp.toml";
    let d = json(&["plan", scenario, "--json", "--trajectory", csv.to_str().unwrap()]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .starts_with("t_s,push,pusher,switch,gripper_x_mm")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let pushes = d["pushes"].as_array().unwrap();
    let at = [27.0, 15.0]; // grasp.at of the T, mm
    let rot = |th: f64, p: [f64; 2]| {
        let (s, c) = th.to_radians().sin_cos();
        [c * p[0] - s * p[1], s * p[0] + c * p[1]]
    };
    for r in &rows {
        let f = |i: usize| r[i].parse::<f64>().unwrap();
        let push = &pushes[r[1].parse::<usize>().unwrap() - 1];
        assert_eq!(push["pusher"], r[2]);
        // Back from the gripper in the pusher's frame to the object in the
        // grasp: θ = −(φ + α), finger = origin + R(α) p, (X, Z) = R(θ)(at − finger).
        let alpha = push["frame"]["angle"].as_f64().unwrap();
        let origin = [
            push["frame"]["origin"][0].as_f64().unwrap(),
            push["frame"]["origin"][1].as_f64().unwrap(),
        ];
        let theta = -(f(6) + alpha);
        let p = rot(alpha, [f(4), f(5)]);
        let finger = [origin[0] + p[0], origin[1] + p[1]];
        let xz = rot(theta, [at[0] - finger[0], at[1] - finger[1]]);
        assert!(
            (xz[0] - f(7)).abs() < 1e-4 && (xz[1] - f(8)).abs() < 1e-4,
            "{r:?}"
        );
        assert!((theta - f(9)).abs() < 1e-4, "{r:?}");
    }
    // Whole seconds are the plan's poses; a switch opens every push but the first.
    let path = d["path"].as_array().unwrap();
    for (k, step) in path.iter().enumerate() {
        let r = rows
            .iter()
            .rev()
            .find(|r| (r[0].parse::<f64>().unwrap() - k as f64).abs() < 1e-9)
            .unwrap();
        for i in 0..3 {
            assert!(
                (r[7 + i].parse::<f64>().unwrap() - step["pose"][i].as_f64().unwrap()).abs() < 1e-5,
                "{r:?} {step}"
            );
        }
    }
    assert_eq!(rows.iter().filter(|r| r[3] == "1").count(), pushes.len() - 1);
    assert!(pushes.len() >= 2 && pushes[1]["switch"]["contact_in_gripper"].is_array());
    // While a line pusher sticks the object is still: the gripper's motion in
    // the pusher's frame is the inverse of the object's in the grasp, so the
    // first push of the T (left, along the bar) moves the gripper along −X
    // of the object as the object moves +X in the grasp.
    let first: Vec<&Vec<&str>> = rows.iter().filter(|r| r[1] == "1").collect();
    let (a, b) = (first[0], first[first.len() - 1]);
    let dx_obj = b[7].parse::<f64>().unwrap() - a[7].parse::<f64>().unwrap();
    let dz_grip = b[5].parse::<f64>().unwrap() - a[5].parse::<f64>().unwrap();
    assert!(dx_obj > 5.0 && dz_grip < -5.0, "{a:?} {b:?}");
}

/// `rect-validation.toml` with `[uncertainty]` appended.
fn with_box(name: &str, table: &str) -> PathBuf {
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/rect-validation.toml"
    ))
    .unwrap();
    scratch(name, &format!("{base}\n[uncertainty]\n{table}\n"))
}

#[test]
fn check_adds_robust_verdicts_whenever_an_uncertainty_is_set() {
    let run = |extra: &[&str]| {
        let mut args = vec!["check", RECT, "--json", "--twists", "assets/twists.txt"];
        args.extend_from_slice(extra);
        json(&args)
    };
    let results = |d: &Value| -> Vec<Value> {
        d["pushers"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|p| p["results"].as_array().unwrap().clone())
            .collect()
    };
    // Without an uncertainty nothing robust is reported.
    let plain = run(&[]);
    assert!(plain.get("uncertainty").is_none());
    assert!(results(&plain).iter().all(|r| r.get("robust_sticks").is_none()));
    // All half-widths 0: robust_sticks is there and equals sticks.
    let zero = run(&["--uncertainty", "friction=0,grip=0,mass=0"]);
    assert_eq!(zero["robust_holds"], true);
    for r in results(&zero) {
        assert_eq!(r["robust_sticks"], r["sticks"], "{r}");
        assert_eq!(r["robust_grip_interval"], r["grip_interval"], "{r}");
    }
    // A box: robust implies nominal, and the near-edge push of the core's
    // example sticks nominally but not robustly.
    let boxed = run(&["--uncertainty", "friction=0.15,grip=0.1,mass=0.1"]);
    assert_eq!(boxed["uncertainty"]["friction"], 0.15);
    for r in results(&boxed) {
        assert!(r["robust_sticks"].is_boolean());
        assert!(!(r["robust_sticks"] == true && r["sticks"] == false), "{r}");
    }
    let one = json(&[
        "check",
        RECT,
        "--twist=10,-3.225,0",
        "--uncertainty",
        "friction=0.15,grip=0.1,mass=0.1",
        "--json",
    ]);
    let left = &one["pushers"][0]["results"][0];
    assert_eq!(
        (left["sticks"].clone(), left["robust_sticks"].clone()),
        (Value::Bool(true), Value::Bool(false))
    );
    // The file's table does the same, and the flag replaces it.
    let p = with_box("robust-check.toml", "friction = 0.15\ngrip = 0.1\nmass = 0.1");
    let from_file = json(&["check", p.to_str().unwrap(), "--twist=10,-3.225,0", "--json"]);
    assert_eq!(from_file["pushers"][0]["results"][0]["robust_sticks"], false);
    let replaced = json(&[
        "check",
        p.to_str().unwrap(),
        "--twist=10,-3.225,0",
        "--uncertainty",
        "friction=0",
        "--json",
    ]);
    assert_eq!(replaced["uncertainty"]["grip"], 0.0);
    assert_eq!(replaced["pushers"][0]["results"][0]["robust_sticks"], true);
    // The table gets a robust column.
    let out = mcone(&["check", p.to_str().unwrap(), "--twist=10,-3.225,0"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("robust  polyhedral") && text.contains("exact test and outcome"),
        "{text}"
    );
    assert!(
        text.contains("slips   inside") && text.contains("sticks (certain)"),
        "{text}"
    );
    assert!(
        text.contains("box       friction ±15 %, grip ±10 %, mass ±10 %"),
        "{text}"
    );
}

#[test]
fn cone_adds_each_pushers_robust_cone() {
    let d = json(&[
        "cone",
        RECT,
        "--uncertainty",
        "friction=0.15,grip=0.1,mass=0.1",
        "--json",
    ]);
    let length = d["characteristic_length"].as_f64().unwrap();
    assert_eq!(d["robust_holds"], true);
    for p in d["pushers"].as_array().unwrap() {
        let robust = &p["robust"];
        assert_eq!(robust["holds"], true);
        let faces = robust["curved"].as_array().unwrap();
        // The weak corner's faces, then the strong corner's.
        assert_eq!(faces.len(), 2 * p["facets"].as_array().unwrap().len());
        let rays: Vec<&Value> = faces.iter().flat_map(|f| f.as_array().unwrap()).collect();
        assert!(!rays.is_empty() && rays.len() < 2 * 4 * 16);
        for r in rays {
            // Scaled like `edges`: |(vx, vz, ω·L)| = 1 with ω in rad/s.
            let v: Vec<f64> = r
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            let w = v[2].to_radians() * length;
            assert!(
                ((v[0] * v[0] + v[1] * v[1] + w * w).sqrt() - 1.0).abs() < 1e-9,
                "{v:?}"
            );
        }
    }
    // Without an uncertainty there is no `robust`.
    let plain = json(&["cone", RECT, "--json"]);
    assert!(plain["pushers"][0].get("robust").is_none());
    // A box whose weak corner cannot hold: said so, with what would hold.
    let weak = json(&[
        "cone",
        RECT,
        "--grip",
        "1.3",
        "--uncertainty",
        "friction=0.1,grip=0.1",
        "--json",
    ]);
    assert_eq!(weak["holds"], true);
    assert_eq!(weak["robust_holds"], false);
    for p in weak["pushers"].as_array().unwrap() {
        assert_eq!(p["robust"]["holds"], false);
        assert!(p["robust"]["curved"].as_array().unwrap().is_empty());
    }
    let largest = &weak["largest_holding_half_width"];
    // 1.109 N needed, 1.3 N given: (1 − f)(1 − 0.1) > 0.8527 ⇔ f < 0.0526.
    assert_eq!(largest["friction"], 0.052);
    assert_eq!(largest["grip"], 0.052);
    assert!(largest["mass"].is_null());
    let out = mcone(&[
        "cone",
        RECT,
        "--grip",
        "1.3",
        "--uncertainty",
        "friction=0.1,grip=0.1",
    ]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("every robust cone is empty"), "{text}");
    assert!(text.contains("friction ≤ 0.052, grip ≤ 0.052"), "{text}");
}

#[test]
fn uncertainty_is_refused_like_every_other_value() {
    let p = with_box("robust-bad-grip.toml", "grip = 0.95");
    refused(
        &["cone", p.to_str().unwrap()],
        "robust-bad-grip.toml: uncertainty.grip: 0.95 is out of range [0, 0.9]",
    );
    let p = with_box("robust-bad-key.toml", "frition = 0.1");
    refused(
        &["check", p.to_str().unwrap(), "--twist=1,0,0"],
        "uncertainty.frition",
    );
    let p = with_box("robust-bad-mass.toml", "mass = -0.1");
    refused(
        &["plan", p.to_str().unwrap()],
        "uncertainty.mass: -0.1 is out of range",
    );
    refused(
        &["cone", RECT, "--uncertainty", "grip=0.95"],
        "--uncertainty: grip: 0.95 is out of range [0, 0.9]",
    );
    refused(
        &["check", RECT, "--twist=1,0,0", "--uncertainty", "frction=0.1"],
        "--uncertainty: unknown key \"frction\"",
    );
    refused(
        &["plan", RECT, "--uncertainty", "mass=heavy"],
        "--uncertainty: mass: \"heavy\" is not a number",
    );
    refused(
        &["cone", RECT, "--uncertainty", "mass=0.1,mass=0.2"],
        "mass: given twice",
    );
    refused(&["cone", RECT, "--uncertainty", "0.1"], "is not key=value");
    // On a table there is no grip to be uncertain about.
    let table = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/rect-validation.toml"
    ))
    .unwrap()
    .replacen("force = 45", "", 1)
    .replacen("fingers = 2", "", 1)
    .replacen("plane = \"vertical\"", "plane = \"horizontal\"", 1);
    let p = scratch(
        "robust-table.toml",
        &format!("{table}\n[uncertainty]\ngrip = 0.1\n"),
    );
    refused(
        &["cone", p.to_str().unwrap()],
        "uncertainty.grip: a table has no grip force",
    );
    let p = scratch("robust-table-ok.toml", &table);
    refused(
        &[
            "check",
            p.to_str().unwrap(),
            "--twist=1,0,0",
            "--uncertainty",
            "grip=0.1",
        ],
        "--uncertainty: grip: a table has no grip force",
    );
    let d = json(&[
        "check",
        p.to_str().unwrap(),
        "--twist=1,0,0",
        "--uncertainty",
        "friction=0.2,mass=0.3",
        "--json",
    ]);
    assert_eq!(d["robust_holds"], true);
}

#[test]
fn plan_refuses_a_box_that_cannot_hold_and_replays_under_the_box() {
    // Exit 2 naming the flag and the largest half-widths that would hold.
    let weak_box = [
        "plan",
        RECT,
        "--grip",
        "1.3",
        "--uncertainty",
        "friction=0.1,grip=0.1",
    ];
    for says in [
        "--uncertainty: the box (friction ±10 %, grip ±10 %, mass ±0 %) cannot hold the object at the start",
        "friction ≤ 0.052, grip ≤ 0.052",
    ] {
        refused(&weak_box, says);
    }
    let p = with_box("robust-plan-weak.toml", "friction = 0.1\ngrip = 0.1");
    let text = std::fs::read_to_string(&p)
        .unwrap()
        .replacen("force = 45", "force = 1.3", 1);
    let p = scratch("robust-plan-weak.toml", &text);
    refused(
        &["plan", p.to_str().unwrap()],
        "robust-plan-weak.toml: uncertainty: the box",
    );
    // A grip too weak even nominally is still the planner's refusal.
    refused(
        &["plan", RECT, "--grip", "0.1", "--uncertainty", "friction=0.1"],
        "--grip: the grasp does not hold",
    );

    let square = "assets/scenarios/square-offset-low-friction.toml";
    let run = |extra: &[&str]| {
        let mut args = vec!["plan", square, "--json", "--monte-carlo", "500"];
        args.extend_from_slice(extra);
        json(&args)
    };
    let d = run(&["--uncertainty", "friction=0.2,grip=0.2,mass=0.2"]);
    let mc = &d["monte_carlo"];
    assert_eq!(mc["samples"], 500);
    let slipping = mc["slipping_samples"].as_u64().unwrap();
    assert!(slipping > 0 && slipping <= 500, "{mc}");
    let worst = &mc["worst_edge"];
    let edge = worst["edge"].as_u64().unwrap() as usize;
    assert!(edge >= 1 && edge < d["path"].as_array().unwrap().len());
    assert_eq!(worst["pusher"], d["path"][edge]["pusher"]);
    assert!(worst["slipping_samples"].as_u64().unwrap() <= slipping);
    assert_eq!(d["uncertainty"]["mass"], 0.2);
    // Seeded: the same run gives the same count; the plan is the plain one.
    assert_eq!(
        run(&["--uncertainty", "friction=0.2,grip=0.2,mass=0.2"])["monte_carlo"],
        *mc
    );
    let plain = json(&["plan", square, "--json"]);
    assert_eq!(plain["path"], d["path"]);
    assert!(plain.get("monte_carlo").is_none() && plain.get("uncertainty").is_none());
    // A zero box replays the nominal plan, which sticks with a margin.
    let zero = run(&[]);
    assert_eq!(zero["monte_carlo"]["slipping_samples"], 0);
    assert!(zero["monte_carlo"]["worst_edge"].is_null());
    // The summary has a line for it.
    let out = mcone(&[
        "plan",
        square,
        "--monte-carlo",
        "100",
        "--uncertainty",
        "friction=0.2",
    ]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("monte carlo: 100 sample(s) in the box (friction ±20 %, grip ±0 %, mass ±0 %)"),
        "{text}"
    );
    refused(
        &["plan", square, "--monte-carlo", "0"],
        "--monte-carlo: 0 is out of range",
    );
}

#[test]
fn plan_robust_sticks_for_the_box_and_replays_bit_for_bit() {
    let square = "assets/scenarios/square-offset-low-friction.toml";
    let boxed = ["--robust", "--uncertainty", "friction=0.1,grip=0.1,mass=0.1"];
    let mut args = vec!["plan", square, "--json", "--monte-carlo", "2000"];
    args.extend_from_slice(&boxed);
    let d = json(&args);
    assert_eq!(d["found"], true);
    assert_eq!(d["robust"], true);
    assert_eq!(d["settings"]["uncertainty"]["friction"], 0.1);
    assert_eq!(d["settings"]["uncertainty"]["grip"], 0.1);
    assert_eq!(d["settings"]["uncertainty"]["mass"], 0.1);
    assert_eq!(d["monte_carlo"]["slipping_samples"], 0, "{}", d["monte_carlo"]);
    // The nominal plan of the same task slips in the same box, and says
    // nothing robust.
    let nominal = json(&[
        "plan",
        square,
        "--json",
        "--monte-carlo",
        "2000",
        "--uncertainty",
        "friction=0.1,grip=0.1,mass=0.1",
    ]);
    assert!(nominal["monte_carlo"]["slipping_samples"].as_u64().unwrap() > 0);
    assert!(nominal.get("robust").is_none() && nominal["settings"].get("uncertainty").is_none());
    assert_ne!(nominal["path"], d["path"]);
    // The box is in the settings: the replay plans robustly again.
    for extra in [
        &boxed[..],
        &[
            "--robust",
            "--uncertainty",
            "friction=0.2,grip=0.2,mass=0.2",
            "--seed",
            "2",
        ][..],
    ] {
        let saved = saved_plan("robust-plan.json", "assets/scenarios/t-shape-regrasp.toml", extra);
        let r = json(&["plan", "--replay", saved.to_str().unwrap(), "--json"]);
        assert_eq!(r["identical"], true, "{extra:?}: {}", r["first_difference"]);
        assert_eq!(r["report"]["robust"], true);
    }
    // --robust needs a box; a box that cannot hold is refused as without it.
    refused(
        &["plan", square, "--robust"],
        "low-friction.toml has no [uncertainty] table; give the box with --uncertainty",
    );
    refused(
        &[
            "plan",
            RECT,
            "--grip",
            "1.3",
            "--robust",
            "--uncertainty",
            "friction=0.1,grip=0.1",
        ],
        "friction ≤ 0.052, grip ≤ 0.052",
    );
}

#[test]
fn check_lists_every_outcome_and_says_which_pushes_are_certain() {
    let d = json(&["check", RECT, "--twist=10,0,0", "--json"]);
    let result = |k: usize| d["pushers"][k]["results"][0].clone();
    // Left: sticks, and nothing else can happen; the pusher carries the
    // fingers' friction (2 μ_c N = 45 N) and the weight (1.109 N).
    let left = result(0);
    assert_eq!(left["certain"], true);
    let outcomes = left["outcomes"].as_array().unwrap();
    assert_eq!(outcomes.len(), 1, "{left}");
    assert_eq!(outcomes[0]["mode"], "stick");
    assert_eq!(outcomes[0]["twist"], serde_json::json!([10.0, 0.0, 0.0]));
    let f = outcomes[0]["force"].as_array().unwrap();
    assert!(
        (f[0].as_f64().unwrap() - 45.0).abs() < 1e-9 && (f[1].as_f64().unwrap() - 0.113 * 9.81).abs() < 1e-9
    );
    // Right: the fingers carry the object away from it.
    let right = result(1);
    assert_eq!(right["certain"], false);
    assert_eq!(right["outcomes"][0]["mode"], "ride-along");
    assert_eq!(right["outcomes"][0]["force"], serde_json::json!([0.0, 0.0, 0.0]));
    // Twists come back at the commanded speed: 100 mm/s, ten times the
    // outcome twists of 10 mm/s.
    let slow = json(&["check", RECT, "--twist=10,5,0", "--json"]);
    let fast = json(&["check", RECT, "--twist=100,50,0", "--json"]);
    let bottom = |d: &Value| d["pushers"][2]["results"][0]["outcomes"][0].clone();
    assert_eq!(bottom(&slow)["mode"], "slide +t");
    for k in 0..3 {
        let (a, b) = (
            bottom(&slow)["twist"][k].as_f64().unwrap(),
            bottom(&fast)["twist"][k].as_f64().unwrap(),
        );
        assert!((10.0 * a - b).abs() < 1e-9 * b.abs().max(1.0), "{a} {b}");
    }
    // The table says it in words.
    let text = String::from_utf8(mcone(&["check", RECT, "--twist=10,5,0"]).stdout).unwrap();
    assert!(text.contains("slips: slides toward +t"), "{text}");
    let text = String::from_utf8(mcone(&["check", RECT, "--twist=10,0,0"]).stdout).unwrap();
    assert!(
        text.contains("sticks (certain)") && text.contains("slips: rides along"),
        "{text}"
    );
}

#[test]
fn without_gravity_a_sticking_push_sticks_at_every_grip() {
    // Issue 20: with g = 0 the left pusher's interval was "none".
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/rect-validation.toml"
    ))
    .unwrap()
    .replace("g = 9.81", "g = 0");
    let p = scratch("g0.toml", &text);
    let d = json(&["check", p.to_str().unwrap(), "--twist=10,0,0", "--json"]);
    let left = &d["pushers"][0]["results"][0];
    assert_eq!(left["sticks"], true);
    assert_eq!(left["grip_interval"], serde_json::json!([0.0, null]));
    let out = String::from_utf8(mcone(&["check", p.to_str().unwrap(), "--twist=10,0,0"]).stdout).unwrap();
    assert!(
        out.contains("0.000 .. ∞") && !out.contains("inside      none"),
        "{out}"
    );
}

#[test]
fn plan_certain_is_recorded_and_replays_bit_for_bit() {
    let saved = saved_plan("certain-plan.json", RECT, &["--certain"]);
    let d: Value = serde_json::from_str(&std::fs::read_to_string(&saved).unwrap()).unwrap();
    assert_eq!(d["found"], true);
    assert_eq!(d["settings"]["certain"], true);
    // Every push of the plan is certain where it starts: `check` agrees.
    let csv = |v: &Value| {
        let items: Vec<String> = v.as_array().unwrap().iter().map(|x| x.to_string()).collect();
        items.join(",")
    };
    for push in d["pushes"].as_array().unwrap() {
        let (pose, twist) = (csv(&push["from"]), csv(&push["twist"]));
        let c = json(&[
            "check",
            RECT,
            &format!("--pose={pose}"),
            &format!("--twist={twist}"),
            "--json",
        ]);
        let k = c["pushers"]
            .as_array()
            .unwrap()
            .iter()
            .position(|p| p["name"] == push["pusher"])
            .unwrap();
        assert_eq!(c["pushers"][k]["results"][0]["certain"], true, "{push}");
    }
    let r = json(&["plan", "--replay", saved.to_str().unwrap(), "--json"]);
    assert_eq!(r["identical"], true, "{}", r["first_difference"]);
    assert_eq!(r["report"]["settings"]["certain"], true);
    // Without the flag, the settings say nothing of it.
    let plain = json(&["plan", RECT, "--json"]);
    assert!(plain["settings"].get("certain").is_none());
    let text = String::from_utf8(mcone(&["plan", RECT, "--certain"]).stdout).unwrap();
    assert!(text.contains("certain pushes only"), "{text}");
}

/// The stderr of a refused `mcone` run (exit 2, nothing on stdout).
/// The shipped prism with `from` replaced by `to`, as `name`.
fn edited_rect(name: &str, from: &str, to: &str) -> PathBuf {
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/rect-validation.toml"
    ))
    .unwrap();
    assert!(base.contains(from), "{from}");
    scratch(name, &base.replacen(from, to, 1))
}

#[test]
fn refusals_read_well() {
    let cases: [(&str, &str, &str, &str); 5] = [
        (
            "closed.toml",
            "[-40, 19]]",
            "[-40, 19], [-40, -19]]",
            "object.polygon: the outline ends by repeating vertex 0 (leave the closing vertex out: the edge back to vertex 0 is implied)",
        ),
        (
            "heavy.toml",
            "mass = 113",
            "mass = 1e300",
            "object.mass: 1e300 g is out of range [0.001, 1000000]",
        ),
        (
            "lean.toml",
            "normal = [1, 0]",
            "normal = [0.9995598601193840, 0.029666244085110757]",
            "pusher[0].normal: must push into the object along its face's inward normal [1.000, 0.000], within 1°: it leans 1.70°",
        ),
        (
            "nopolygon.toml",
            "polygon = [[-40, -19], [40, -19], [40, 19], [-40, 19]]\n",
            "",
            "object.polygon: missing field `polygon`",
        ),
        (
            "tiny-c.toml",
            "c = 0.6 ",
            "c = 1e-308 ",
            "grasp.c: 1e-308 is out of range [0.1, 1]",
        ),
    ];
    for (name, from, to, want) in cases {
        let p = edited_rect(name, from, to);
        let err = refusal(&["cone", p.to_str().unwrap()]);
        assert_eq!(err.trim_end(), format!("mcone: {}: {want}", p.display()));
        assert!(!err.contains("NaN"), "{err}");
    }
    // Flags echo huge values in a few digits too.
    let err = refusal(&["cone", RECT, "--pose", "1e300,0,0"]);
    assert_eq!(
        err.trim_end(),
        "mcone: --pose: X = 1e300 mm is out of range [-10000, 10000]"
    );
    let err = refusal(&["plan", RECT, "--cost-threshold=-1e300"]);
    assert!(
        err.starts_with("mcone: --cost-threshold: -1e300 is not a cost"),
        "{err}"
    );
}

#[test]
fn a_small_grip_is_shown_with_its_digits() {
    let out = mcone(&["check", RECT, "--twist", "1,0,0", "--grip", "0.001"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("; grip 0.001 N"), "{text}");
    let out = mcone(&["cone", RECT, "--grip", "0.001"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("grip      0.001 N per finger"), "{text}");
    // From 1 N up, two decimals as before.
    let out = mcone(&["check", RECT, "--twist", "1,0,0"]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("; grip 45.00 N"));
    // Below the smallest accepted grip, the range is said.
    let err = refusal(&["cone", RECT, "--grip", "1e-300"]);
    assert_eq!(
        err.trim_end(),
        "mcone: --grip: 1e-300 N is out of range [0.001, 100000]"
    );
}

#[test]
fn a_bad_twist_in_a_twist_file_names_the_file_and_line() {
    let p = scratch("zero-twists.txt", "# a comment\n1,0,0\n\n0, 0, 0\n");
    let err = refusal(&["check", RECT, "--twists", p.to_str().unwrap()]);
    assert_eq!(
        err.trim_end(),
        format!(
            "mcone: {}: line 4: [0, 0, 0] is the zero twist; it has no direction to test",
            p.display()
        )
    );
    let err = refusal(&["check", RECT, "--twist=0,0,0"]);
    assert_eq!(
        err.trim_end(),
        "mcone: --twist: [0, 0, 0] is the zero twist; it has no direction to test"
    );
}

#[test]
fn negative_seeds_and_counts_are_refused_for_what_they_are() {
    for (args, flag) in [
        (&["plan", RECT, "--seed", "-1"][..], "'--seed <SEED>'"),
        (&["validate", RECT, "--seed", "-1"][..], "'--seed <SEED>'"),
        (&["validate", RECT, "--pushes", "-5"][..], "'--pushes <PUSHES>'"),
        (
            &["plan", RECT, "--iterations", "-2"][..],
            "'--iterations <ITERATIONS>'",
        ),
    ] {
        let err = refusal(args);
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(
            err.contains("a whole number 0 or greater is needed, not the negative -"),
            "{err}"
        );
        assert!(!err.contains("use '--"), "clap's hint: {err}");
    }
}

#[test]
fn validate_and_plan_name_a_weak_grip_alike() {
    let plan = refusal(&["plan", RECT, "--grip", "0.5"]);
    let validate = refusal(&["validate", RECT, "--grip", "0.5"]);
    assert_eq!(validate, plan);
    assert!(
        plan.starts_with("mcone: --grip: the grasp does not hold the object at the start"),
        "{plan}"
    );
    // Without --grip both name the file's field.
    let p = edited_rect("weak.toml", "force = 45", "force = 0.5");
    let plan = refusal(&["plan", p.to_str().unwrap()]);
    let validate = refusal(&["validate", p.to_str().unwrap()]);
    assert_eq!(validate, plan);
    assert!(plan.contains("weak.toml: grasp.force: "), "{plan}");
}

#[test]
fn monte_carlo_without_a_plan_says_it_ran_over_the_partial_path() {
    let square = "assets/scenarios/square-offset-low-friction.toml";
    let args = [
        "plan",
        square,
        "--robust",
        "--uncertainty",
        "friction=0.2,grip=0.2,mass=0.2",
        "--monte-carlo",
        "50",
        "--iterations",
        "300",
    ];
    let out = mcone(&args);
    assert_eq!(out.status.code(), Some(1), "no robust plan is expected here");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains(
            "monte carlo over the partial path to the closest node (no plan was found): 50 sample(s)"
        ),
        "{text}"
    );
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let out = mcone(&with_json);
    let d: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(d["found"], false);
    assert_eq!(d["monte_carlo"]["over"], "closest_node_path");
    // A found plan says "plan".
    let d = json(&[
        "plan",
        RECT,
        "--uncertainty",
        "friction=0.1",
        "--monte-carlo",
        "20",
        "--json",
    ]);
    assert_eq!(d["monte_carlo"]["over"], "plan");
}

#[test]
fn the_summary_counts_propagations_in_the_plan_tabs_words() {
    let out = mcone(&["plan", "assets/scenarios/t-shape-regrasp.toml"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains(" projected onto the exact cone, "), "{text}");
    let out = mcone(&["plan", "assets/scenarios/rect-regrasp.toml", "--baseline"]);
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text.lines().find(|l| l.starts_with("propagation:")).unwrap();
    assert!(line.contains(" sampled (a random twist that stuck)"), "{line}");
    assert!(
        !line.contains("projected"),
        "the baseline projects nothing: {line}"
    );
}

#[test]
fn documents_carry_no_negative_zero_or_rounding_noise() {
    for name in [
        "square-offset-low-friction.toml",
        "t-shape-regrasp.toml",
        "z-bracket-route.toml",
    ] {
        let scenario = format!("assets/scenarios/{name}");
        let csv = scratch(&format!("{name}.csv"), "");
        let out = mcone(&["plan", &scenario, "--json", "--trajectory", csv.to_str().unwrap()]);
        let text = std::fs::read_to_string(&csv).unwrap();
        assert!(!text.contains("-0.000000"), "{name}: {text}");
        fn walk(v: &Value, name: &str) {
            match v {
                Value::Number(n) => {
                    let x = n.as_f64().unwrap();
                    assert!(x == 0.0 || x.abs() >= 1e-9, "{name}: {x:e} in the JSON");
                    assert!(!(x == 0.0 && x.is_sign_negative()), "{name}: -0 in the JSON");
                }
                Value::Array(a) => a.iter().for_each(|x| walk(x, name)),
                Value::Object(o) => o.values().for_each(|x| walk(x, name)),
                _ => {}
            }
        }
        let d: Value = serde_json::from_slice(&out.stdout).unwrap();
        walk(&d["path"], name);
        walk(&d["pushes"], name);
    }
}

#[test]
fn plan_start_and_goal_replace_the_task_are_recorded_and_replay() {
    const REGRASP: &str = "assets/scenarios/rect-regrasp.toml";
    let file = json(&["plan", REGRASP, "--json"]);
    assert!(file.get("task").is_none(), "no override, no task field");
    let saved = saved_plan("task-plan.json", REGRASP, &["--goal=-10,0,0", "--start=5,0,0"]);
    let d: Value = serde_json::from_str(&std::fs::read_to_string(&saved).unwrap()).unwrap();
    assert_eq!(d["task"]["goal"], serde_json::json!([-10.0, 0.0, 0.0]));
    assert_eq!(d["task"]["start"], serde_json::json!([5.0, 0.0, 0.0]));
    assert_eq!(d["goal"], serde_json::json!([-10.0, 0.0, 0.0]), "planned for it");
    assert_eq!(
        d["path"][0]["pose"],
        serde_json::json!([5.0, 0.0, 0.0]),
        "from it"
    );
    // The file is recorded as read: the same hash as a plan of the file's task.
    assert_eq!(d["scenario_sha256"], file["scenario_sha256"]);
    assert_eq!(d["scenario_file"]["task"], file["scenario_file"]["task"]);
    let r = json(&["plan", "--replay", saved.to_str().unwrap(), "--json"]);
    assert_eq!(r["identical"], true, "{}", r["first_difference"]);
    assert_eq!(r["report"]["task"], d["task"]);
    let text =
        String::from_utf8(mcone(&["plan", REGRASP, "--goal=-10,0,0", "--start=5,0,0"]).stdout).unwrap();
    assert!(text.contains("(--goal, not the file's)"), "{text}");
    assert!(
        text.contains("start     X 5.00 mm, Z 0.00 mm, θ 0.00°  (--start, not the file's)"),
        "{text}"
    );
    // Checked as the file's task is, naming the flag.
    let e = refusal(&["plan", REGRASP, "--goal=500,0,0"]);
    assert!(e.starts_with("mcone: --goal: "), "{e}");
    let e = refusal(&["plan", REGRASP, "--start=1,2"]);
    assert!(
        e.contains("--start") && e.contains("three comma-separated numbers"),
        "{e}"
    );
}

/// An L bracket whose only pusher on top is a point pusher, and a foot.
const L_POINT_TOP: &str = "tests/fixtures/l-bracket-point-top.toml";

#[test]
fn no_plan_says_why_a_point_pusher_on_top_slips_at_every_grip() {
    let out = mcone(&["plan", L_POINT_TOP]);
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("NO PLAN") && text.contains("\nwhy:\n"), "{text}");
    assert!(
        text.contains(
            "at the start, no push of top sticks at 20.000 N: a point pusher's push sticks at one grip"
        ),
        "{text}"
    );
    let d = json_allowing_1(&["plan", L_POINT_TOP, "--json"]);
    let diag = &d["diagnosis"];
    let top = &diag["start"]["pushers"][0];
    assert_eq!(
        (top["name"].as_str(), top["sticks_at_grip"].as_bool()),
        (Some("top"), Some(false))
    );
    assert_eq!(
        diag["start"]["pushers"][1]["sticks_at_grip"], true,
        "the foot does"
    );
    assert_eq!(diag["grip"], 20.0);
    assert!(diag["sentences"].as_array().unwrap().len() >= 2);
    // A found plan has none, unless asked for.
    let t = json(&["plan", "assets/scenarios/t-shape-regrasp.toml", "--json"]);
    assert!(t.get("diagnosis").is_none());
    let t = json(&[
        "plan",
        "assets/scenarios/t-shape-regrasp.toml",
        "--json",
        "--diagnose",
    ]);
    assert_eq!(t["diagnosis"]["sentences"], serde_json::json!([]));
}

#[test]
fn no_plan_says_when_the_goal_needs_a_pusher_the_file_lacks() {
    // The T with `right` alone: the goal is 10 mm to +X, which only `left`
    // (pushing +X) could do.
    let t = std::fs::read_to_string("assets/scenarios/t-shape-regrasp.toml").unwrap();
    let head = &t[..t.find("[[pusher]]").unwrap()];
    let text = format!(
        "{head}[[pusher]]\nname = \"right\"\na = [35, 8]\nb = [35, 22]\nnormal = [-1, 0]\nfriction = 0.8\n\n\
         [task]\nstart = [0, 0, 0]\ngoal = [10, 0, 0]\n"
    );
    let f = scratch("t-right-only.toml", &text);
    let d = json_allowing_1(&["plan", f.to_str().unwrap(), "--json"]);
    assert_eq!(d["found"], false);
    assert_eq!(d["diagnosis"]["start"]["toward"], false);
    let said = d["diagnosis"]["sentences"].to_string();
    assert!(
        said.contains("at the start, no pusher's sticking push heads toward the goal"),
        "{said}"
    );
    assert_eq!(d["diagnosis"]["closest"]["one_push_by"], serde_json::json!([]));
}

#[test]
fn no_plan_says_when_the_grip_is_too_low_to_hold_at_the_goal() {
    // rect-regrasp with only its side pushers, at 2 N: it holds at the
    // start, not with the fingers where the goal puts them.
    let r = std::fs::read_to_string("assets/scenarios/rect-regrasp.toml").unwrap();
    let (i, j) = (
        r.find("[[pusher]]\nname = \"bottom\"").unwrap(),
        r.find("[task]").unwrap(),
    );
    let f = scratch("rect-sides.toml", &format!("{}{}", &r[..i], &r[j..]));
    let d = json_allowing_1(&["plan", f.to_str().unwrap(), "--grip", "2", "--json"]);
    assert_eq!(d["found"], false);
    let g = &d["diagnosis"]["goal"];
    assert_eq!(g["holds"], false);
    assert!(g["needs_grip"].as_f64().unwrap() > 2.0);
    let said = d["diagnosis"]["sentences"].to_string();
    assert!(
        said.contains("at the goal, the fingers cannot hold the object at 2.000 N: it needs"),
        "{said}"
    );
}

/// The JSON of a run that may exit 1 (no plan).
fn json_allowing_1(args: &[&str]) -> Value {
    let out = mcone(args);
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}
