//! The viewer plays a run (issue 27 item 5): a run file opened or dropped
//! is read by the core, its scenario found among the shipped ones, and the
//! Plan tab shows the executed path beside the planned one, the replans
//! and the estimate over time; a bad file is refused naming the field, a
//! run of another file's version is played with a warning.

#![allow(clippy::unwrap_used, clippy::float_cmp)]

mod common;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_core::control::RunFile;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;

const IDEAL: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../tests/fixtures/runs/ideal-square-low-weak-corner.json"
);

fn harness(ppp: f32) -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size([1280.0, 800.0])
        .with_pixels_per_point(ppp)
        .with_theme(egui::Theme::Light)
        .wgpu()
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
}

/// Open a run file's bytes as a drop does, paused (a playing run repaints
/// every frame).
fn open(h: &mut Harness<'_, ViewerApp>, name: &str, bytes: Vec<u8>) {
    h.state_mut().open_bytes(name.to_string(), Ok(bytes));
    if let Some(r) = h.state_mut().plan.run.as_mut() {
        r.playing = false;
    }
    h.run();
}

/// Open the ideal-world run, paused just after its second replan.
fn opened_after_second_replan(ppp: f32) -> (Harness<'static, ViewerApp>, RunFile) {
    let text = std::fs::read_to_string(IDEAL).expect("the fixture");
    let run = RunFile::from_json(&text, IDEAL).expect("a valid run");
    let mut h = harness(ppp);
    open(&mut h, IDEAL, text.into_bytes());
    assert_eq!(h.state().error(), None);
    {
        let app = h.state_mut();
        let view = app.plan.run.as_mut().expect("the run is shown");
        view.time = run.replans[1].t + 0.05;
        view.playing = false;
        app.refresh();
    }
    h.run();
    (h, run)
}

#[test]
fn a_run_plays_on_the_plan_tab_with_its_replans_and_estimate() {
    let (mut h, run) = opened_after_second_replan(1.0);
    assert!(run.replans.len() >= 2, "the weak corner replans");
    let app = h.state();
    assert_eq!(app.doc.tab, Tab::Plan);
    assert_eq!(app.doc.settings.source, "square-offset-low-friction.toml");
    let view = app.plan.run.as_ref().expect("the run");
    assert_eq!(view.warning, None, "the shipped file hashes as the run recorded");
    // The grasp and the cones are at the run's true pose now.
    let row = run.row_at(view.time).expect("a row");
    let frame = app.plan.frame().expect("a frame");
    // To the display units and back (mm → m → mm): equal to rounding.
    let shown = frame.pose.to_display();
    assert!(
        (0..3).all(|k| (shown[k] - row.true_pose[k]).abs() < 1e-9),
        "{shown:?} {:?}",
        row.true_pose
    );
    // The model (the cones, the grasp view) is at the frame's pose: the
    // time slider does not round the clock to its 0.01 s (it did, and the
    // model was a row behind the frame read after it).
    assert_eq!(app.model().expect("a model").pose, frame.pose);
    assert_eq!(view.time, run.replans[1].t + 0.05, "the clock as set");
    assert!(frame.push.is_some(), "a push is in progress");
    // The run's summary, and how many replans are behind the cursor.
    h.get_by_label_contains(&format!("{} replans;", run.replans.len()));
    h.get_by_label(&format!("2 of {} replans so far", run.replans.len()));
    h.get_by_label_contains("The estimate over time (solid) against the truth (dashed)");
    // Both pictures drew the paths: the grasp view fits them, the tree too.
    for view in ["grasp", "tree"] {
        assert!(common::painted_view(&h, view).is_some(), "{view} not drawn");
    }
    h.snapshot("run_replans");
}

#[test]
fn a_run_at_two_pixels_per_point() {
    let (mut h, _) = opened_after_second_replan(2.0);
    h.snapshot("run_replans_2x");
}

#[test]
fn a_replan_s_mark_says_why() {
    let run = RunFile::from_json(&std::fs::read_to_string(IDEAL).unwrap(), "run.json").unwrap();
    let words = motioncone_viewer::ui::run_view::replan_words(0, &run.replans[0]);
    assert!(
        words.starts_with(&format!("Replan 1 at {:.2} s: ", run.replans[0].t)),
        "{words}"
    );
    assert!(words.contains("did something else (slide -t)"), "{words}");
    let words = motioncone_viewer::ui::run_view::replan_words(1, &run.replans[1]);
    assert!(words.contains("left the plan's prediction"), "{words}");
}

#[test]
fn a_bad_run_is_refused_naming_the_field_and_another_file_s_run_is_warned_of() {
    let text = std::fs::read_to_string(IDEAL).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut h = harness(1.0);
    v["version"] = 7.into();
    open(&mut h, "broken.json", v.to_string().into_bytes());
    let e = h.state().error().expect("refused");
    assert!(e.starts_with("broken.json: version: is 7;"), "{e}");
    assert!(h.state().plan.run.is_none());
    v["version"] = 1.into();
    v["scenario_hash"] = "0123".into();
    open(&mut h, "edited.json", v.to_string().into_bytes());
    assert_eq!(h.state().error(), None);
    let w = (h.state().plan.run.as_ref())
        .and_then(|r| r.warning.clone())
        .expect("a warning");
    assert!(w.starts_with("edited.json: scenario_hash: "), "{w}");
    h.get_by_label(&w);
    v["scenario_file"] = "no-such-scenario.toml".into();
    open(&mut h, "lost.json", v.to_string().into_bytes());
    let e = h.state().error().expect("refused");
    assert!(
        e.starts_with("lost.json: scenario_file: \"no-such-scenario.toml\""),
        "{e}"
    );
}

/// The MuJoCo closed loop's run (helper hA's `motioncone.mujoco.run`, the
/// weak corner of ±30 % on the low-friction square): it reads, its
/// scenario hashes as on screen, and it plays with its replans.
#[test]
fn the_mujoco_run_plays_too() {
    const MUJOCO: &str = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/fixtures/runs/square-low-weak-corner.json"
    );
    let text = std::fs::read_to_string(MUJOCO).expect("the fixture");
    let run = RunFile::from_json(&text, MUJOCO).expect("a valid run");
    assert!(run.simulator.starts_with("mujoco"), "{}", run.simulator);
    assert!(!run.replans.is_empty() && run.within_tolerance);
    let mut h = harness(1.0);
    open(&mut h, MUJOCO, text.into_bytes());
    assert_eq!(h.state().error(), None);
    let view = h.state().plan.run.as_ref().expect("the run");
    assert_eq!(view.warning, None);
    {
        let app = h.state_mut();
        let view = app.plan.run.as_mut().expect("the run");
        // Past both replans, halfway through the run.
        view.time = 0.5 * (run.replans[run.replans.len() - 1].t + run.span().1);
        app.refresh();
    }
    h.run();
    h.get_by_label_contains("in mujoco");
    let n = run.replans.len();
    h.get_by_label(&format!("{n} of {n} replans so far"));
    h.snapshot("run_mujoco");
}

/// Playing at 0.1× moves the clock by a tenth of the screen's time at 60
/// frames a second: 1.7 ms a frame, which the time slider's rounding to
/// 0.01 s used to undo every frame (playback froze).
#[test]
fn a_run_plays_at_a_tenth_of_real_time() {
    let text = std::fs::read_to_string(IDEAL).expect("the fixture");
    let mut h = common::harness_with_dt([1280.0, 800.0], 1.0 / 60.0);
    open(&mut h, IDEAL, text.into_bytes());
    let t0 = {
        let view = h.state_mut().plan.run.as_mut().expect("the run");
        view.speed = 0.1;
        view.playing = true;
        view.time
    };
    for _ in 0..30 {
        h.step();
    }
    let t = h.state().plan.run.as_ref().expect("the run").time;
    assert!(
        (t - t0 - 30.0 / 60.0 * 0.1).abs() < 2e-3,
        "the clock moved {:.4} s in 30 frames at 0.1×",
        t - t0
    );
}
