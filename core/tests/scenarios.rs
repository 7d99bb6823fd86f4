//! The shipped scenarios (`assets/scenarios/`) say what their comments claim:
//! they load, the paper's outcomes that depend only on the mechanics hold at
//! the start, and the exact cone's convexity is measured, not assumed.
#![allow(clippy::unwrap_used, missing_docs)]

use motioncone_core::stick::sticks;
use motioncone_core::units::twist_from_display;
use motioncone_core::{CurvedCone, MotionCone, Pose, RefinedCone, Scenario, WrenchSet};
use std::path::Path;

mod common;
use common::load;

#[test]
fn every_shipped_scenario_loads_with_left_right_bottom() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenarios");
    let mut n = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let s = Scenario::load(&e.unwrap().path()).unwrap();
        let names: Vec<&str> = s.pushers.iter().map(|p| p.name.as_str()).collect();
        // The routing tasks (`*-route.toml`, issue 14) name their pushers
        // after the faces their routes need; core/tests/planner.rs checks
        // their goals.
        if !s.source.ends_with("-route.toml") {
            assert_eq!(names, ["left", "right", "bottom"], "{}", s.source);
        }
        assert!(s.grasp_at(&s.task.start, s.grasp.force).holds(), "{}", s.source);
        n += 1;
    }
    assert_eq!(n, 7);
}

#[test]
fn high_friction_square_slides_on_the_side_pusher_alone() {
    let s = load("square-offset-high-friction.toml");
    let g = s.grasp_at(&s.task.start, s.grasp.force);
    let v = s.task.start.twist_to(&s.task.goal, s.grasp.at, s.object.com);
    let left = &s.pusher("left").unwrap().friction_cone;
    assert!(sticks(&g, left, v));
    let set = WrenchSet::new(&g).unwrap();
    assert!(RefinedCone::new(&set, left, 16).unwrap().contains(v));
    // The paper's polyhedral cone misses it: the edges are rotations of
    // either sign (the face friction acts 50 mm from a 5 mm finger patch), so
    // their hull is a thin wedge that does not reach pure translation.
    assert!(!MotionCone::polyhedral(&set, left).unwrap().contains(v));
}

#[test]
fn low_friction_square_sags_when_pushed_sideways() {
    let s = load("square-offset-low-friction.toml");
    let g = s.grasp_at(&s.task.start, s.grasp.force);
    let v = s.task.start.twist_to(&s.task.goal, s.grasp.at, s.object.com);
    for p in &s.pushers {
        assert!(!sticks(&g, &p.friction_cone, v), "{} should slip", p.name);
    }
    // Pushing up on the bottom pusher is always stable.
    assert!(sticks(
        &g,
        &s.pusher("bottom").unwrap().friction_cone,
        twist_from_display([0.0, 10.0, 0.0])
    ));
}

#[test]
fn the_straight_t_shape_path_leaves_the_object() {
    let s = load("t-shape-regrasp.toml");
    let (q0, q1) = (s.task.start, s.task.goal);
    assert!(s.grasp_maintained(&q0) && s.grasp_maintained(&q1));
    let v = q0.twist_to(&q1, s.grasp.at, s.object.com);
    let lost =
        (1..100).any(|i| !s.grasp_maintained(&q0.integrate(v, i as f64 / 100.0, s.grasp.at, s.object.com)));
    assert!(lost, "the straight push should drag the patch off the T");
    // And a path around the corner (left along the bar, then down) keeps it.
    let corner = Pose::from_display([25.0, 0.0, 0.0]);
    let around = [(q0, corner), (corner, q1)];
    for (a, b) in around {
        let w = a.twist_to(&b, s.grasp.at, s.object.com);
        for i in 0..=100 {
            assert!(s.grasp_maintained(&a.integrate(w, i as f64 / 100.0, s.grasp.at, s.object.com)));
        }
    }
}

#[test]
fn convexity_is_measured_not_assumed() {
    let s = load("rect-validation.toml");
    let g = s.grasp_at(&s.task.start, s.grasp.force);
    let left = &s.pusher("left").unwrap().friction_cone;
    // Gravity-free, the map is linear: the exact cone is the convex hull.
    let free = WrenchSet::new(&g.without_gravity()).unwrap();
    assert_eq!(
        CurvedCone::new(&free, left, 64).is_convex(&free, left, 1e-9),
        Some(true)
    );
    // With gravity at 45 N it is not convex: some twist inside the
    // polyhedral cone (the hull of exact boundary rays) slips.
    let set = WrenchSet::new(&g).unwrap();
    assert_eq!(
        CurvedCone::new(&set, left, 64).is_convex(&set, left, 1e-9),
        Some(false)
    );
    let poly = MotionCone::polyhedral(&set, left).unwrap();
    let edges = poly.edges();
    let slipping_inside = (0..=20)
        .flat_map(|i| (0..=20).map(move |j| (i, j)))
        .any(|(i, j)| {
            let (a, b) = (i as f64 / 20.0, j as f64 / 20.0);
            let v = edges[0] * ((1.0 - a) * (1.0 - b))
                + edges[1] * (a * (1.0 - b))
                + edges[2] * ((1.0 - a) * b)
                + edges[3] * (a * b);
            poly.contains(v) && !sticks(&g, left, v)
        });
    assert!(slipping_inside);
}

#[test]
fn lowering_onto_the_bottom_pusher_sticks_only_below_the_weight() {
    // Through the scenario's own gravity: at the COM, moving down onto the
    // bottom pusher needs it to carry m g − 2 μ N, so the twist sticks for
    // grips up to m g / (2 μ) and never above.
    let s = load("rect-validation.toml");
    let g = s.grasp_at(&s.task.start, s.grasp.force);
    let bottom = &s.pusher("bottom").unwrap().friction_cone;
    let down = twist_from_display([0.0, -10.0, 0.0]);
    let i = motioncone_core::stick::grip_interval(&g, bottom, down).unwrap();
    let limit = 0.113 * 9.81 / (2.0 * 0.5);
    assert!(
        i.min.abs() < 1e-12 && (i.max.unwrap() - limit).abs() < 1e-9,
        "{i:?}"
    );
    assert!(!sticks(&g, bottom, down));
    assert!(sticks(&g.with_grip(limit * 0.9), bottom, down));
}

#[test]
fn finger_friction_above_the_com_turns_a_sideways_slide_clockwise() {
    // On the T the finger starts at (27, 15) mm, above and right of the COM
    // (0, 5.2). Sliding the object over the fingers, their friction acts at
    // the finger, and so does the force that balances it. Moved to the COM:
    // a +x force 9.8 mm above it turns the object clockwise (negative), a +z
    // force 27 mm right of it counter-clockwise (positive).
    let s = load("t-shape-regrasp.toml");
    let g = s.grasp_at(&s.task.start, s.grasp.force);
    let right = g.friction_wrench(twist_from_display([1.0, 0.0, 0.0])).unwrap();
    assert!(right.angular() < 0.0, "{right:?}");
    let up = g.friction_wrench(twist_from_display([0.0, 1.0, 0.0])).unwrap();
    assert!(up.angular() > 0.0, "{up:?}");
}
