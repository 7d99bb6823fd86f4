//! The validation window (the paper's Fig. 10): opened from the twist tab, its
//! four counts are the core's own experiment for the settings on screen,
//! and they follow the grip and the chosen cone. No rendering (the
//! snapshot is in `snapshots.rs`).

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_core::Pose;
use motioncone_core::experiment::{Table, classify};
use motioncone_viewer::ViewerApp;
use motioncone_viewer::ui::validation_view::{PUSHES, count_lines};

mod common;
use common::texts;

/// The core's table for what the app shows: its scenario and grip, the
/// experiment started from the configuration on screen.
fn core_table(h: &Harness<'_, ViewerApp>) -> Table {
    let app = h.state();
    let mut s = app.doc.settings.scenario().expect("valid");
    s.task.start = Pose::from_display(app.doc.settings.pose);
    let v = &app.twist.validation;
    let refine = (v.refine > 0).then_some(v.refine);
    Table::of(&classify(&s, v.pusher, app.doc.settings.grip, PUSHES, 0, refine).expect("an experiment"))
}

/// The window's four count lines, in order.
fn shown_counts(h: &Harness<'_, ViewerApp>) -> Vec<String> {
    texts(h)
        .into_iter()
        .filter(|t| t.starts_with("inside, ") || t.starts_with("outside, "))
        .collect()
}

#[test]
fn the_window_counts_what_the_core_counts_and_follows_grip_and_cone() {
    let mut h = common::harness_at([1280.0, 800.0]);
    assert!(shown_counts(&h).is_empty(), "the window starts closed");
    h.get_by_label("Validation: 2000 pushes").click();
    h.run();
    assert!(h.state().twist.validation.open);
    let firm = core_table(&h);
    assert_eq!(
        firm.total(),
        PUSHES,
        "no push of the T's experiment is degenerate"
    );
    assert_eq!(shown_counts(&h), count_lines(&firm).to_vec());
    // The default plane is Vx across, ωy up; each axis says the range of
    // its pushes (and the origin) as the core sampled them.
    let app = h.state();
    let mut sc = app.doc.settings.scenario().expect("valid");
    sc.task.start = Pose::from_display(app.doc.settings.pose);
    let pushes = classify(
        &sc,
        app.twist.validation.pusher,
        app.doc.settings.grip,
        PUSHES,
        0,
        None,
    )
    .expect("an experiment");
    let span = |k: usize| {
        let vs = pushes.iter().map(|p| p.twist.to_mm_deg()[k]);
        let lo = vs.clone().fold(0.0_f64, f64::min);
        format!("{lo:.1} to {:.1}", vs.fold(0.0_f64, f64::max))
    };
    let shown = texts(&h);
    for label in [
        format!("across: Vx [mm/s], {}", span(0)),
        format!("up: ωy [deg/s], {}", span(2)),
    ] {
        assert!(shown.contains(&label), "{label} not in {shown:?}");
    }
    assert!(
        firm.disagreements() > 0,
        "the polyhedral cone is exact here? {firm:?}"
    );

    // A lower grip: other verdicts, still the core's.
    h.state_mut().doc.settings.grip = 10.0;
    h.state_mut().edited();
    h.run();
    let loose = core_table(&h);
    assert_ne!(loose, firm, "the grip changed nothing");
    assert_eq!(shown_counts(&h), count_lines(&loose).to_vec());

    // A refined cone: the same pushes and verdicts, fewer disagreements.
    h.state_mut().twist.validation.refine = 16;
    h.run();
    let refined = core_table(&h);
    assert_eq!(shown_counts(&h), count_lines(&refined).to_vec());
    assert_eq!(
        refined.inside_stick + refined.outside_stick,
        loose.inside_stick + loose.outside_stick,
        "the exact verdicts do not depend on the cone"
    );
    assert!(
        refined.disagreements() < loose.disagreements(),
        "K = 16 disagrees {} times, the polyhedral cone {}",
        refined.disagreements(),
        loose.disagreements()
    );
}
