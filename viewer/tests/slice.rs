//! The Twist tab's 2D slice and the glossary, checked through what a person
//! sees (widget text, painted rectangles), against the core's own answers.
//! No rendering: these run without a GPU (the snapshot is in `snapshots.rs`).

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use motioncone_core::cone_cut::{self, Plane};
use motioncone_core::motion_cone::MotionCone;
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

/// Per pusher, the share of the slice's disc where the core's exact test
/// and polyhedral cone disagree: the area of the core's own trace of that
/// difference (`cone_cut::disagreement`), asked afresh.
fn core_disagreements(h: &Harness<'_, ViewerApp>, omega: f64) -> Vec<f64> {
    let s = &h.state().doc.settings;
    let scenario = s.scenario().expect("valid");
    let grasp = scenario.grasp_at(&Pose::from_display(s.pose), s.grip);
    let set = WrenchSet::new(&grasp).expect("the T-shape is held at 25 N");
    let plane = Plane {
        omega: omega.to_radians(),
        length: scenario.object.characteristic_length(),
    };
    let window = Slice::window();
    scenario
        .pushers
        .iter()
        .map(|p| {
            let cone = MotionCone::polyhedral(&set, &p.friction_cone).expect("a polyhedral cone");
            cone_cut::disagreement(&grasp, &p.friction_cone, &cone, &plane, &window).area() / window.area()
        })
        .collect()
}

#[test]
fn the_slice_gives_the_disagreement_the_core_finds() {
    let mut h = harness();
    for omega in [0.0, 30.0] {
        h.get_by_role_and_label(Role::Slider, "ω")
            .set_value_accesskit(omega);
        h.run();
        let slice = h.state().model().and_then(|m| m.slice.clone()).expect("a slice");
        assert!((slice.omega - omega).abs() < 1e-12, "{}", slice.omega);
        let expected = core_disagreements(&h, omega);
        for (c, e) in slice.pushers.iter().zip(&expected) {
            assert!(
                (c.disagree_share - e).abs() < 2e-3,
                "at ω {omega}: {} vs {e}",
                c.disagree_share
            );
        }
        assert!(
            expected.iter().any(|&n| n > 0.01),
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
        for (name, c) in names.iter().zip(&slice.pushers) {
            let line = format!(
                "{name}: exact and polyhedral disagree on {:.1} % of the disc",
                100.0 * c.disagree_share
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

/// Whether two probes are the same to rounding.
fn same(a: [f64; 3], b: [f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
}

/// The slice by keyboard: focused, the arrow keys move its cursor one
/// lattice step (Shift: five) and Enter sets the probe there, at the
/// slice's ω; the arrows do not move the focus away.
#[test]
fn the_slice_sets_the_probe_by_keyboard() {
    let mut h = harness();
    h.get_by_role_and_label(Role::Slider, "ω")
        .set_value_accesskit(10.0);
    h.run();
    assert!(same(h.state().doc.settings.probe, [-10.0, 5.0, 0.0]));
    h.get_by_label("Slice: click, or arrow keys and Enter").focus();
    h.run();
    for key in [
        egui::Key::ArrowRight,
        egui::Key::ArrowRight,
        egui::Key::ArrowRight,
        egui::Key::ArrowUp,
    ] {
        h.key_press(key);
        h.run();
    }
    // Nothing is set until Enter.
    assert!(same(h.state().doc.settings.probe, [-10.0, 5.0, 0.0]));
    h.key_press(egui::Key::Enter);
    h.run();
    // From the probe's lattice point (−10, 5): three steps right, one up.
    let c = Slice::cell();
    let want = [
        ((-10.0 + 3.0 * c) * 10.0_f64).round() / 10.0,
        ((5.0 + c) * 10.0_f64).round() / 10.0,
        10.0,
    ];
    let probe = h.state().doc.settings.probe;
    assert!(same(probe, want), "{probe:?} vs {want:?}");
    // Shift moves five steps; the judged twist is the probe's.
    h.key_press_modifiers(egui::Modifiers::SHIFT, egui::Key::ArrowDown);
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
    let probe = h.state().doc.settings.probe;
    assert!(
        (probe[1] - ((5.0 + c - 5.0 * c) * 10.0_f64).round() / 10.0).abs() < 1e-9,
        "{probe:?}"
    );
    let judged = h.state().model().expect("model").probe;
    assert!((judged - twist_from_display(probe)).norm() < 1e-12);
}

/// The slice shows the robust and the not-certain parts as the 3D view
/// does, as the core's cuts: each inside its pusher's exact cut, the robust
/// one smaller, the not-certain one at the slice's own ω.
#[test]
fn the_slice_holds_the_robust_and_the_not_certain_cuts_inside_the_exact_ones() {
    let (name, text) = motioncone_viewer::assets::SCENARIOS[0];
    let mut settings = motioncone_viewer::model::Settings::from_toml(text, name).expect("the T");
    motioncone_viewer::ui::controls::set_uncertainty(&mut settings, 0.1, 0.1, 0.1);
    settings.slice_omega = 30.0;
    let model = settings.model().expect("a model");
    let slice = model.slice.as_ref().expect("a slice");
    let inside = |outer: &cone_cut::Cut, inner: &cone_cut::Cut| {
        // Every vertex of the inner cut lies in or on (within 10 µm/s of an
        // edge of) the outer one.
        let near = |p: [f64; 2]| {
            outer.loops.iter().any(|l| {
                (0..l.len()).any(|k| {
                    let (a, b) = (l[k], l[(k + 1) % l.len()]);
                    let d = [b[0] - a[0], b[1] - a[1]];
                    let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1])
                        / (d[0] * d[0] + d[1] * d[1]).max(1e-30))
                    .clamp(0.0, 1.0);
                    (p[0] - a[0] - t * d[0]).hypot(p[1] - a[1] - t * d[1]) < 1e-5
                })
            })
        };
        inner
            .loops
            .iter()
            .flatten()
            .all(|&p| outer.contains(p) || near(p))
    };
    let mut robust_seen = false;
    let mut purple_seen = false;
    for (cells, p) in slice.pushers.iter().zip(&model.pushers) {
        let robust = cells.robust.as_ref().expect("a robust cut with a box");
        assert!(robust.area() <= cells.exact.area() + 1e-9, "{}", p.name);
        robust_seen |= !robust.is_empty();
        let purple = p
            .uncertain
            .as_ref()
            .and_then(|u| u.slice_at(30.0))
            .expect("the not-certain cut at the slice's ω");
        assert!(p.uncertain.as_ref().and_then(|u| u.slice_at(0.0)).is_none());
        assert!(purple.area() <= cells.exact.area() + 1e-9, "{}", p.name);
        assert!(
            inside(&cells.exact, purple),
            "{}'s purple outside its cone",
            p.name
        );
        purple_seen |= !purple.is_empty();
    }
    assert!(robust_seen, "some robust region on the slice");
    assert!(
        purple_seen,
        "some not-certain region on the slice (the T's bottom)"
    );
}
