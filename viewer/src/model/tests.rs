//! The model's tests: every grasp state, the sampled sets of sticking
//! twists, and that every control reaches the probe table.

use super::*;
use crate::assets::SCENARIOS;

fn model(grip: f64) -> Model {
    let (name, text) = SCENARIOS[0];
    let mut s = Settings::from_toml(text, name).expect("loads");
    s.grip = grip;
    s.model().expect("valid")
}

#[test]
fn the_default_scenario_has_every_cone() {
    let m = model(25.0);
    assert!(m.holds && m.on_object);
    assert_eq!(m.pushers.len(), 3);
    for p in &m.pushers {
        let curved = p.curved.as_ref().expect("curved");
        assert!(curved.faces.iter().all(|f| f.len() == CURVED_SAMPLES));
        assert!(p.polyhedral.is_some() && p.gravity_free.is_some() && p.construction.is_some());
        assert!(p.probe.is_some());
    }
}

#[test]
fn a_grip_too_light_to_hold_has_no_cones_and_says_what_would() {
    let m = model(1.0);
    assert!(!m.holds);
    assert!(m.min_grip > 1.0 && m.min_grip < 25.0, "{}", m.min_grip);
    assert!(
        m.pushers
            .iter()
            .all(|p| p.curved.is_none() && p.polyhedral.is_none())
    );
    // Without gravity there is always a cone.
    assert!(m.pushers.iter().all(|p| p.gravity_free.is_some()));
}

/// The T-shape with a 1 mm patch: the fingers alone cannot hold it.
fn patch_1mm() -> Model {
    let (name, text) = SCENARIOS[0];
    let mut s = Settings::from_toml(text, name).expect("loads");
    s.file.grasp.patch_radius = 1.0;
    s.model().expect("valid")
}

#[test]
fn when_the_fingers_cannot_hold_a_pusher_s_cone_is_the_exact_set_of_sticking_twists() {
    let m = patch_1mm();
    assert_eq!(m.state, GraspState::NeedsPusher);
    let right = &m.pushers[1];
    assert_eq!(right.name, "right");
    let probe = right.probe.expect("judged");
    assert!(probe.sticks, "the default probe sticks for right at 25 N");
    let region = right.region.as_ref().expect("sampled");
    assert!(region.fraction > 0.01, "{}", region.fraction);
    // The rim is on the exact boundary: the core's margin is ~0 there.
    let p = &m.scenario.pushers[1].friction_cone;
    for d in region.rim.iter().flatten() {
        let margin = stick_margin(&m.grasp, p, view_twist(d.as_dvec3(), m.length));
        assert!(margin.abs() < 1e-4, "rim margin {margin}");
    }
    // The probe's direction is inside a filled piece of the set.
    let dir = crate::scenes::twist_dir(m.probe, m.length).expect("probe");
    let inside = |t: &[glam::Vec3; 3]| (0..3).all(|k| t[k].cross(t[(k + 1) % 3]).dot(dir) >= -1e-6);
    assert!(
        region.inside.iter().any(inside),
        "the sticking probe is drawn inside right's set"
    );
    // No polyhedral cone and no curved boundary exist here.
    assert!(
        m.pushers
            .iter()
            .all(|p| p.polyhedral.is_none() && p.curved.is_none())
    );
}

#[test]
fn off_the_object_the_grasp_is_lost_and_nothing_is_judged() {
    let (name, text) = SCENARIOS[0];
    let mut s = Settings::from_toml(text, name).expect("loads");
    s.pose = [15.0, 0.0, 30.0];
    let m = s.model().expect("valid");
    assert_eq!(m.state, GraspState::Lost);
    assert!(
        m.pushers
            .iter()
            .all(|p| p.curved.is_none() && p.region.is_none() && p.probe.is_none())
    );
}

#[test]
fn on_a_horizontal_table_the_exact_cone_is_the_gravity_free_cone() {
    let (name, text) = SCENARIOS[0];
    let mut s = Settings::from_toml(text, name).expect("loads");
    crate::ui::controls::set_plane(&mut s, "horizontal");
    let m = s.model().expect("valid");
    assert_eq!((m.state, m.weight), (GraspState::Holds, 0.0));
    for p in &m.pushers {
        let (exact, free) = (
            p.curved.as_ref().expect("exact"),
            p.gravity_free.as_ref().expect("free"),
        );
        assert_eq!(exact.faces.len(), free.faces.len());
        for (a, b) in exact.faces.iter().zip(&free.faces) {
            assert_eq!(
                a.len(),
                b.len(),
                "{}: the wire is drawn through the same rays",
                p.name
            );
            for (x, y) in a.iter().zip(b) {
                assert!((x.twist.0 - y.twist.0).norm() < 1e-9);
            }
        }
    }
}

#[test]
fn every_control_recomputes_the_probe_s_verdict() {
    let (name, text) = SCENARIOS[0];
    let base = Settings::from_toml(text, name).expect("loads");
    // A probe that turns as well as slides, so the patch radius matters
    // (a pure translation does not turn the patch).
    let judged = |s: &Settings| -> Vec<(f64, Option<GripInterval>)> {
        let mut s = s.clone();
        s.probe = [-10.0, 5.0, 20.0];
        let m = s.model().expect("valid");
        m.pushers
            .iter()
            .map(|p| p.probe.map(|r| (r.margin, r.interval)).expect("judged"))
            .collect()
    };
    let before = judged(&base);
    type Edit = fn(&mut Settings);
    let edits: [(&str, Edit); 9] = [
        ("grip", |s| s.grip = 12.0),
        ("finger friction", |s| s.file.grasp.friction = 0.3),
        ("patch radius", |s| s.file.grasp.patch_radius = 2.0),
        ("mass", |s| s.file.object.mass = 200.0),
        ("pusher friction", |s| s.file.pusher[1].friction = 0.3),
        ("plane", |s| crate::ui::controls::set_plane(s, "tilted")),
        ("pose", |s| s.pose = [3.0, -2.0, 5.0]),
        ("probe", |s| s.probe = [-10.0, 4.0, 0.0]),
        ("mass again", |s| s.file.object.mass = 20.0),
    ];
    for (what, edit) in edits {
        let mut s = base.clone();
        edit(&mut s);
        let after = if what == "probe" {
            let m = s.model().expect("valid");
            m.pushers
                .iter()
                .map(|p| p.probe.map(|r| (r.margin, r.interval)).expect("judged"))
                .collect()
        } else {
            judged(&s)
        };
        assert_ne!(before, after, "{what} changed nothing in the probe table");
    }
}

#[test]
fn a_row_that_sticks_has_a_grip_interval_holding_the_grip_shown() {
    // The probe table never says "no grip" beside "sticks" (fingers).
    for (name, text) in SCENARIOS {
        let mut s = Settings::from_toml(text, name).expect("loads");
        for probe in [
            [-10.0, 5.0, 0.0],
            [5.0, 0.0, 10.0],
            [0.0, 5.0, -20.0],
            [10.0, -2.0, 0.0],
        ] {
            s.probe = probe;
            let m = s.model().expect("valid");
            for p in &m.pushers {
                let r = p.probe.expect("judged");
                if r.sticks {
                    let iv = r
                        .interval
                        .unwrap_or_else(|| panic!("{name} {probe:?} {}", p.name));
                    assert!(iv.min <= m.grip + 1e-9 && iv.max.is_none_or(|hi| m.grip <= hi + 1e-9));
                }
            }
        }
    }
}

#[test]
fn edited_settings_are_validated_by_the_core() {
    let (name, text) = SCENARIOS[0];
    let mut s = Settings::from_toml(text, name).expect("loads");
    s.file.grasp.friction = -1.0;
    let e = s.scenario().expect_err("negative friction");
    assert_eq!(e.field, "grasp.friction");
}
