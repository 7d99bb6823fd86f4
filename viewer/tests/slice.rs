//! The Twist tab's 2D slice and the glossary, checked through what a person
//! sees (widget text, painted rectangles), against the core's own answers.
//! No rendering: these run without a GPU (the snapshot is in `snapshots.rs`).

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use motioncone_core::motion_cone::MotionCone;
use motioncone_core::stick::sticks;
use motioncone_core::units::twist_from_display;
use motioncone_core::{Pose, WrenchSet};
use motioncone_viewer::ViewerApp;
use motioncone_viewer::model::Slice;
use motioncone_viewer::ui::glossary::TERMS;
use motioncone_viewer::ui::labels::painted;
use motioncone_viewer::ui::slice_view::SliceFrame;

mod common;
use common::texts;

fn harness() -> Harness<'static, ViewerApp> {
    common::harness_at([1280.0, 800.0])
}

/// Per pusher, how many of the slice's samples the core's exact test and
/// polyhedral cone disagree on, asked of the core afresh.
fn core_disagreements(h: &Harness<'_, ViewerApp>, omega: f64) -> Vec<usize> {
    let s = &h.state().doc.settings;
    let scenario = s.scenario().expect("valid");
    let grasp = scenario.grasp_at(&Pose::from_display(s.pose), s.grip);
    let set = WrenchSet::new(&grasp).expect("the T-shape is held at 25 N");
    scenario
        .pushers
        .iter()
        .map(|p| {
            let cone = MotionCone::polyhedral(&set, &p.friction_cone).expect("a polyhedral cone");
            Slice::samples(omega)
                .map(|(_, d)| twist_from_display(d))
                .filter(|&v| sticks(&grasp, &p.friction_cone, v) != cone.contains(v))
                .count()
        })
        .collect()
}

#[test]
fn the_slice_counts_the_disagreements_the_core_finds() {
    let mut h = harness();
    for omega in [0.0, 30.0] {
        h.get_by_role_and_label(Role::Slider, "ω")
            .set_value_accesskit(omega);
        h.run();
        let slice = h.state().model().and_then(|m| m.slice.clone()).expect("a slice");
        assert!((slice.omega - omega).abs() < 1e-12, "{}", slice.omega);
        let expected = core_disagreements(&h, omega);
        let shown: Vec<usize> = slice.pushers.iter().map(|c| c.disagree).collect();
        assert_eq!(shown, expected, "at ω {omega}");
        assert!(
            expected.iter().any(|&n| n > 0),
            "at ω {omega} nothing disagrees: {expected:?}"
        );
        let names: Vec<String> = h
            .state()
            .model()
            .expect("model")
            .pushers
            .iter()
            .map(|p| p.name.clone())
            .collect();
        let all = texts(&h);
        for (name, n) in names.iter().zip(&expected) {
            let line = format!(
                "{name}: exact and polyhedral disagree on {n} of {} sampled twists",
                slice.sampled
            );
            assert!(all.iter().any(|t| t.starts_with(&line)), "{line:?} not on screen");
        }
    }
}

#[test]
fn clicking_the_slice_sets_the_probe_to_that_twist() {
    let mut h = harness();
    h.get_by_role_and_label(Role::Slider, "ω")
        .set_value_accesskit(20.0);
    h.run();
    let rect = painted(&h.ctx)
        .views
        .iter()
        .find(|v| v.view == "slice")
        .expect("the slice is painted")
        .rect;
    let at = rect.center() + egui::vec2(0.3, -0.2) * rect.width();
    h.drag_at(at);
    h.run();
    h.drop_at(at);
    h.run();
    let [vx, vz] = SliceFrame::new(rect).from_screen(at);
    let probe = h.state().doc.settings.probe;
    assert!(
        (probe[0] - vx).abs() <= 0.05 && (probe[1] - vz).abs() <= 0.05,
        "{probe:?} vs {vx}, {vz}"
    );
    assert!(probe[0] > 0.0 && probe[1] > 0.0, "right and up: {probe:?}");
    assert!((probe[2] - 20.0).abs() < 1e-12, "the slice's ω: {probe:?}");
    // The probe's fields say so (each a drag value labelled by its unit),
    // and the table judged that twist.
    for (v, unit) in probe.iter().zip(["Vx mm/s", "Vz mm/s", "ωy deg/s"]) {
        let field = h.get_by_role_and_label(Role::SpinButton, unit);
        assert_eq!(field.accesskit_node().numeric_value(), Some(*v), "{unit}");
    }
    let judged = h.state().model().expect("model").probe;
    assert!((judged - twist_from_display(probe)).norm() < 1e-12);
}

#[test]
fn the_glossary_opens_from_the_top_bar_and_explains_every_term() {
    let mut h = harness();
    assert!(h.query_by_label("Limit surface").is_none());
    h.get_by_label("Glossary").click();
    h.run();
    let all = texts(&h);
    for term in [
        "Twist",
        "Wrench",
        "Limit surface",
        "Wrench set",
        "Motion cone",
        "Stick / slip",
        "Polyhedral vs exact",
        "L",
        "Grip interval",
    ] {
        assert!(all.iter().any(|t| t == term), "{term} missing");
        let (_, text) = TERMS.iter().find(|(t, _)| *t == term).expect("a term");
        assert!(all.iter().any(|t| t == text), "{term}'s explanation missing");
    }
}

/// The probe table's headers link to the glossary: a click opens it at the
/// header's term, which then stands in view.
#[test]
fn a_table_header_opens_the_glossary_at_its_term() {
    let mut h = harness();
    for (header, term) in [
        ("exact test", "Stick / slip"),
        ("polyhedral cone", "Polyhedral vs exact"),
        ("grip that makes it stick", "Grip interval"),
    ] {
        h.state_mut().glossary = false;
        h.run();
        assert!(h.query_by_label(term).is_none(), "{term} shown before the click");
        h.get_by_label(header).click();
        h.run();
        h.run();
        assert!(h.state().glossary, "{header}: the glossary did not open");
        let shown = h.get_by_label(term).rect();
        let window = h.get_by_role_and_label(Role::Window, "Glossary").rect();
        assert!(
            window.contains(shown.center()),
            "{term} at {shown:?} is out of the window {window:?}"
        );
    }
}

/// A click on the 3D view's unit sphere sets the probe to the twist drawn
/// there: a click where a point of the sphere facing the camera is drawn
/// makes the probe that direction (project, then pick, round trip), and the
/// table judges the new twist. The exact cones are hidden: a click on a
/// cone picks the cone (tests/probe.rs).
#[test]
fn clicking_the_sphere_in_3d_sets_the_probe_to_the_twist_under_it() {
    use motioncone_viewer::scenes::twist_dir;
    use motioncone_viewer::ui::view3d::project;
    let mut h = harness();
    h.state_mut().doc.layers.curved = false;
    h.run();
    let view = painted(&h.ctx)
        .views
        .iter()
        .find(|v| v.view == "twist")
        .expect("the twist view")
        .rect;
    let before = h.state().model().expect("model").probe;
    let camera = h.state().twist.camera;
    let eye = camera.eye().normalize();
    for side in [glam::Vec3::X, glam::Vec3::Y, -glam::Vec3::Z] {
        // A sphere point on the camera's side, off the line of sight.
        let target = (eye + 0.6 * side.cross(eye).normalize()).normalize();
        let at = project(&camera, view, target).expect("in front");
        h.drag_at(at);
        h.run();
        h.drop_at(at);
        h.run();
        let m = h.state().model().expect("model").clone();
        let dir = twist_dir(m.probe, m.length).expect("a probe");
        // Rounded to 0.1 mm/s and 0.1 deg/s: close, not exact.
        assert!(dir.dot(target) > 0.999, "clicked {target}, probe {dir}");
        let settings = h.state().doc.settings.probe;
        assert!((m.probe - twist_from_display(settings)).norm() < 1e-12);
    }
    assert!((h.state().model().expect("model").probe - before).norm() > 1e-3);
}
