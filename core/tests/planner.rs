//! The planner (DESIGN §4) on the paper's examples: the outcomes its Sec. VII
//! reports, exactness of every returned edge, determinism, and the grasp kept
//! on the non-convex T; and on the routing tasks (issue 14), whose goals are
//! re-derived here by the route generator; and robust plans (issue 12),
//! checked against the box's two corners and by a Monte-Carlo replay.
#![allow(clippy::unwrap_used, missing_docs)]

use motioncone_core::Scenario;
use motioncone_core::kinematics::Pose;
use motioncone_core::planner::route::{Waypoint, route};
use motioncone_core::planner::{
    FEASIBLE_MARGIN, Metric, PlanResult, PlanStep, PlannerConfig, Propagation, plan,
};
use motioncone_core::robust::{RobustScenario, Uncertainty, monte_carlo};
use motioncone_core::spatial::{Twist, Vec2};
use motioncone_core::stick::sticks;

mod common;
use common::load;

fn run(s: &Scenario, seed: u64, propagation: Propagation) -> PlanResult {
    let c = PlannerConfig {
        seed,
        propagation,
        ..PlannerConfig::for_scenario(s)
    };
    plan(s, &c, &mut |_| false).unwrap()
}

fn pusher_names(s: &Scenario, r: &PlanResult) -> Vec<String> {
    r.pushes()
        .iter()
        .map(|p| s.pushers[p.pusher].name.clone())
        .collect()
}

/// Every edge sticks by the exact test at its start and at every tenth of
/// the way, and the patch stays on the object all along.
fn assert_exact_and_held(s: &Scenario, r: &PlanResult) {
    assert_steps_exact_and_held(s, &r.steps);
}

/// [`assert_exact_and_held`] for any chain of steps.
fn assert_steps_exact_and_held(s: &Scenario, steps: &[PlanStep]) {
    let (at, com) = (s.grasp.at, s.object.com);
    for w in steps.windows(2) {
        let push = w[1].push.unwrap();
        let end = w[0].pose.integrate(push.twist, 1.0, at, com);
        assert!((end.x - w[1].pose.x).abs() < 1e-9 && (end.theta - w[1].pose.theta).abs() < 1e-9);
        for k in 0..=10 {
            let q = w[0].pose.integrate(push.twist, f64::from(k) / 10.0, at, com);
            assert!(s.grasp_maintained(&q), "patch off the object at {q:?}");
            if k < 10 {
                let g = s.grasp_at(&q, s.grasp.force);
                assert!(
                    sticks(&g, &s.pushers[push.pusher].friction_cone, push.twist),
                    "edge slips at {q:?}"
                );
            }
        }
    }
}

fn reached(s: &Scenario, r: &PlanResult) -> bool {
    let (q, g, t) = (r.steps.last().unwrap().pose, s.task.goal, s.task.tolerance);
    (q.x - g.x).abs() <= t.x && (q.z - g.z).abs() <= t.z && (q.theta - g.theta).abs() <= t.theta
}

#[test]
fn high_friction_square_is_one_side_push() {
    let s = load("square-offset-high-friction.toml");
    let r = run(&s, 0, Propagation::MotionCone);
    assert!(r.found && reached(&s, &r));
    let names = pusher_names(&s, &r);
    assert!(names == ["left"] || names == ["right"], "{names:?}");
    assert_exact_and_held(&s, &r);
}

#[test]
fn low_friction_square_needs_the_bottom_and_a_side_pusher() {
    let s = load("square-offset-low-friction.toml");
    for seed in 0..5 {
        let r = run(&s, seed, Propagation::MotionCone);
        assert!(r.found && reached(&s, &r), "seed {seed}");
        let names = pusher_names(&s, &r);
        assert!(names.iter().any(|n| n == "bottom"), "seed {seed}: {names:?}");
        assert!(
            names.iter().any(|n| n == "left" || n == "right"),
            "seed {seed}: {names:?}"
        );
        assert_exact_and_held(&s, &r);
    }
}

#[test]
fn t_shape_plan_goes_around_the_corner() {
    let s = load("t-shape-regrasp.toml");
    for seed in 0..8 {
        let r = run(&s, seed, Propagation::MotionCone);
        assert!(r.found && reached(&s, &r), "seed {seed}");
        // The patch stays on the T along every push (the straight path would
        // leave it: `scenarios.rs`), so the plan slides along the bar with
        // `left` and down the stem with `bottom`.
        assert_exact_and_held(&s, &r);
        let names = pusher_names(&s, &r);
        assert!(
            names.iter().any(|n| n == "left") && names.iter().any(|n| n == "bottom"),
            "{names:?}"
        );
    }
}

#[test]
fn rect_regrasp_has_a_single_pusher_plan() {
    let s = load("rect-regrasp.toml");
    for seed in 0..5 {
        // The first plan found may switch pushers (it is accepted as soon as
        // it reaches the goal); asking for a cost below 2 — one switch-free
        // push — is the paper's cost threshold, and the planner finds one.
        let c = PlannerConfig {
            seed,
            cost_threshold: 1.95,
            ..PlannerConfig::for_scenario(&s)
        };
        let r = plan(&s, &c, &mut |_| false).unwrap();
        assert!(r.found && reached(&s, &r), "seed {seed}");
        assert!(r.cost() < 2.0, "seed {seed}: cost {}", r.cost());
        let names = pusher_names(&s, &r);
        assert_eq!(names.len(), 1, "seed {seed}: {names:?}");
        assert_exact_and_held(&s, &r);
    }
    // And `left` alone, with the other pushers removed, does it too.
    let mut only_left = s.clone();
    only_left.pushers.retain(|p| p.name == "left");
    let r = run(&only_left, 0, Propagation::MotionCone);
    assert!(r.found && reached(&only_left, &r));
    assert_exact_and_held(&only_left, &r);
}

#[test]
fn the_baseline_plans_the_same_tasks() {
    for name in [
        "square-offset-low-friction.toml",
        "rect-regrasp.toml",
        "t-shape-regrasp.toml",
    ] {
        let s = load(name);
        let r = run(&s, 1, Propagation::BASELINE);
        assert!(r.found && reached(&s, &r), "{name}");
        assert_exact_and_held(&s, &r);
    }
}

/// A route's leg: pusher, finger position on the part at its end (mm).
type Leg = (&'static str, f64, f64);

/// The routing scenarios and the waypoints their goals were made with (the
/// comments of each file): pusher and finger position on the part (mm).
const ROUTES: [(&str, &[Leg]); 2] = [
    (
        "u-channel-route.toml",
        &[
            ("bottom", -33.0, -18.0),
            ("right", 33.0, -18.0),
            ("top", 33.0, 15.0),
        ],
    ),
    (
        "z-bracket-route.toml",
        &[("web", 0.0, -18.0), ("top", 0.0, 18.0), ("end", 33.0, 18.0)],
    ),
];

#[test]
fn routing_goals_are_feasible_by_construction() {
    for (name, waypoints) in ROUTES {
        let s = load(name);
        let wp: Vec<Waypoint> = waypoints
            .iter()
            .map(|&(p, x, z)| Waypoint {
                pusher: p.into(),
                finger: Vec2::new(x, z) * 1e-3,
            })
            .collect();
        let r = route(&s, s.grasp.force, &wp).unwrap();
        // The file's goal is the route's end, as route_goal prints it.
        let (g, q) = (s.task.goal.to_display(), r.goal.to_display());
        for k in 0..3 {
            assert!(
                (g[k] - q[k]).abs() <= 0.005 + 1e-9,
                "{name}: goal {g:?}, route ends at {q:?}"
            );
        }
        // One push per leg at least, each exact and held all along.
        assert!(r.pushes.len() >= waypoints.len(), "{name}");
        assert_steps_exact_and_held(&s, &r.steps(s.task.start));
        // And the task is a routing task: the straight push takes the patch
        // off the part.
        let (at, com) = (s.grasp.at, s.object.com);
        let v = s.task.start.twist_to(&s.task.goal, at, com);
        let off =
            (0..=100).any(|k| !s.grasp_maintained(&s.task.start.integrate(v, f64::from(k) / 100.0, at, com)));
        assert!(off, "{name}: the straight push keeps the patch on");
    }
}

#[test]
fn routing_tasks_are_planned_for_every_seed() {
    // Issue 14's bar: the motion-cone planner finds all 25 seeds.
    for (name, _) in ROUTES {
        let s = load(name);
        for seed in 0..25 {
            let r = run(&s, seed, Propagation::MotionCone);
            assert!(r.found && reached(&s, &r), "{name}, seed {seed}");
        }
    }
}

#[test]
fn every_plan_is_exact_and_held_over_many_seeds() {
    // The greedy finish keeps a push up to where its walk stopped and lends
    // that walk's verdict to the shortcut, and so does a held extension;
    // every edge must still pass the exact test everywhere, for both
    // planners.
    for name in [
        "square-offset-low-friction.toml",
        "rect-regrasp.toml",
        "t-shape-regrasp.toml",
        "u-channel-route.toml",
        "z-bracket-route.toml",
    ] {
        let s = load(name);
        for seed in 0..12 {
            for propagation in [Propagation::MotionCone, Propagation::BASELINE] {
                let r = run(&s, seed, propagation);
                assert!(r.found && reached(&s, &r), "{name}, seed {seed}, {propagation:?}");
                assert_exact_and_held(&s, &r);
            }
        }
    }
}

#[test]
fn a_seed_reproduces_its_plan() {
    let s = load("t-shape-regrasp.toml");
    let (a, b) = (
        run(&s, 7, Propagation::MotionCone),
        run(&s, 7, Propagation::MotionCone),
    );
    assert_eq!(a.steps, b.steps);
    assert_eq!(a.iterations, b.iterations);
    let poses = |r: &PlanResult| r.tree.nodes.iter().map(|n| n.pose).collect::<Vec<_>>();
    assert_eq!(poses(&a), poses(&b));
    // Another seed grows another tree. The motion-cone planner often
    // finishes greedily within an iteration or two, so two of its seeds can
    // agree; the baseline takes tens of iterations on the T.
    let (a, b, c) = (
        run(&s, 7, Propagation::BASELINE),
        run(&s, 7, Propagation::BASELINE),
        run(&s, 8, Propagation::BASELINE),
    );
    assert_eq!(a.steps, b.steps);
    assert_eq!(poses(&a), poses(&b));
    assert_ne!(poses(&a), poses(&c));
}

#[test]
fn a_budget_that_runs_out_returns_the_closest_node() {
    let s = load("u-channel-route.toml");
    // Both planners need tens of iterations or more around the U channel
    // (on the paper's examples a handful can suffice).
    let c = PlannerConfig {
        max_iterations: 5,
        propagation: Propagation::BASELINE,
        ..PlannerConfig::for_scenario(&s)
    };
    let r = plan(&s, &c, &mut |_| false).unwrap();
    assert!(!r.found);
    assert!(r.iterations <= 5);
    let d = |q: &Pose| (q.x - s.task.goal.x).hypot(q.z - s.task.goal.z);
    let end = r.steps.last().unwrap().pose;
    // The plan ends at the tree node closest to the goal (in the metric).
    let m = Metric {
        length: s.object.characteristic_length(),
    };
    let best = r
        .tree
        .nodes
        .iter()
        .map(|n| m.distance(&n.pose, &s.task.goal))
        .fold(f64::INFINITY, f64::min);
    assert!((m.distance(&end, &s.task.goal) - best).abs() < 1e-12);
    assert!(d(&end) < d(&s.task.start) + 1e-12);
    // And a stop request is honoured at once.
    let r = plan(&s, &PlannerConfig::for_scenario(&s), &mut |_| true).unwrap();
    assert_eq!(r.iterations, 0);
}

#[test]
fn a_grasp_that_cannot_hold_is_refused_with_the_minimum_grip() {
    let s = load("t-shape-regrasp.toml");
    let c = PlannerConfig {
        grip: 1.0,
        ..PlannerConfig::for_scenario(&s)
    };
    let e = plan(&s, &c, &mut |_| false).unwrap_err();
    assert!(e.to_string().contains("6.869"), "{e}");
}

/// The planner's check points of every edge (DESIGN §4, `feasibility.rs`):
/// its start, its end and every quarter step between (4 to 256 intervals).
fn check_points(s: &Scenario, c: &PlannerConfig, r: &PlanResult) -> Vec<(usize, Pose, Twist)> {
    let (at, com) = (s.grasp.at, s.object.com);
    let metric = Metric {
        length: s.object.characteristic_length(),
    };
    let mut out = Vec::new();
    for w in r.steps.windows(2) {
        let push = w[1].push.unwrap();
        let from = w[0].pose;
        let end = from.integrate(push.twist, 1.0, at, com);
        let n = (4.0 * metric.distance(&from, &end) / c.step)
            .ceil()
            .clamp(4.0, 256.0) as u32;
        for k in 0..=n {
            let q = from.integrate(push.twist, f64::from(k) / f64::from(n), at, com);
            out.push((push.pusher, q, push.twist));
        }
    }
    out
}

fn robust_config(s: &Scenario, u: Uncertainty) -> PlannerConfig {
    PlannerConfig {
        robust: Some(u),
        ..PlannerConfig::for_scenario(s)
    }
}

/// `plan --robust` (DESIGN §3.7, §4) on the paper's tasks: a plan is found,
/// every edge sticks for the whole box at every point the planner checks it
/// (asserted with the two corner grasps directly) and is exact nominally,
/// and a Monte-Carlo replay in the box finds no slip — where the nominal
/// plan of the same task slips (the high-friction square at ±10 %, the rect
/// at ±20 %).
#[test]
fn robust_plans_stick_for_the_whole_box_at_every_check_point() {
    for (name, w, nominal_slips) in [
        ("square-offset-high-friction.toml", 0.1, true),
        ("square-offset-low-friction.toml", 0.1, true),
        ("rect-regrasp.toml", 0.1, false),
        ("rect-regrasp.toml", 0.2, true),
        ("t-shape-regrasp.toml", 0.1, false),
        ("t-shape-regrasp.toml", 0.2, false),
    ] {
        let s = load(name);
        let u = Uncertainty {
            friction: w,
            grip: w,
            mass: w,
        };
        let c = robust_config(&s, u);
        let r = plan(&s, &c, &mut |_| false).unwrap();
        assert!(r.found && reached(&s, &r), "{name} ±{w}: no robust plan");
        assert_exact_and_held(&s, &r);
        let box_ = RobustScenario::new(&s, u).unwrap();
        for (pusher, q, v) in check_points(&s, &c, &r) {
            let g = box_.grasp_at(&q, c.grip);
            assert!(
                g.stick_margin(box_.pusher_cone(pusher), v) >= FEASIBLE_MARGIN * 0.5,
                "{name} ±{w}: not robust at {q:?}"
            );
        }
        let mc = monte_carlo(&s, &r, &c, &u, 2000, 0).unwrap();
        assert_eq!(mc.slipping_samples, 0, "{name} ±{w}: {mc:?}");
        let nominal = PlannerConfig::for_scenario(&s);
        let rn = plan(&s, &nominal, &mut |_| false).unwrap();
        let mn = monte_carlo(&s, &rn, &nominal, &u, 2000, 0).unwrap();
        assert_eq!(
            mn.slipping_samples > 0,
            nominal_slips,
            "{name} ±{w}: nominal {mn:?}"
        );
    }
}

/// A zero box is the nominal test bit for bit, so the robust planner plans
/// the nominal plan; a box whose weak corner cannot hold is refused with the
/// nominal grip it needs; the low-friction square has no robust plan at
/// ±20 %: its side pushers' robust cones are empty there.
#[test]
fn a_zero_box_plans_the_nominal_plan_and_a_weak_box_is_refused() {
    for name in [
        "square-offset-low-friction.toml",
        "t-shape-regrasp.toml",
        "u-channel-route.toml",
    ] {
        let s = load(name);
        let nominal = plan(&s, &PlannerConfig::for_scenario(&s), &mut |_| false).unwrap();
        let zero = plan(&s, &robust_config(&s, Uncertainty::ZERO), &mut |_| false).unwrap();
        assert_eq!(zero.steps, nominal.steps, "{name}");
        assert_eq!(zero.iterations, nominal.iterations, "{name}");
        assert_eq!(zero.tree.nodes.len(), nominal.tree.nodes.len(), "{name}");
    }
    let s = load("t-shape-regrasp.toml");
    let c = PlannerConfig {
        grip: 8.0,
        ..robust_config(
            &s,
            Uncertainty {
                friction: 0.3,
                grip: 0.3,
                mass: 0.3,
            },
        )
    };
    let e = plan(&s, &c, &mut |_| false).unwrap_err();
    assert!(e.to_string().contains("weak corner"), "{e}");
    let s = load("square-offset-low-friction.toml");
    let u = Uncertainty {
        friction: 0.2,
        grip: 0.2,
        mass: 0.2,
    };
    let c = PlannerConfig {
        max_iterations: 2000,
        ..robust_config(&s, u)
    };
    assert!(!plan(&s, &c, &mut |_| false).unwrap().found);
}
