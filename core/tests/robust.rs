//! Property tests of the robust cones (DESIGN §3.7): the two-corner verdict
//! of `RobustGrasp::sticks` against brute force over the parameter box, on
//! the shipped scenarios and on the two tables.
//!
//! The brute force builds every member's grasp and pusher cone itself
//! (`Scenario::grasp_with_factors`, `FrictionCone::new` at the member's
//! friction) and runs the plain exact test, so it shares nothing with the
//! corner argument but the stick test.

#![allow(clippy::unwrap_used, missing_docs)]

mod common;
use common::{config, load};
use motioncone_core::robust::{Factors, RobustScenario, Uncertainty};
use motioncone_core::stick::sticks;
use motioncone_core::{FrictionCone, Pose, Scenario, Twist, Wrench, WrenchSet};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const SHIPPED: [&str; 5] = [
    "rect-validation.toml",
    "rect-regrasp.toml",
    "square-offset-high-friction.toml",
    "square-offset-low-friction.toml",
    "t-shape-regrasp.toml",
];

/// Pusher `i`'s cone with its friction times `factor`.
fn cone(s: &Scenario, i: usize, factor: f64) -> FrictionCone {
    let p = &s.pushers[i];
    FrictionCone::new(p.shape, p.normal, p.friction * factor, s.object.com).unwrap()
}

/// Does `v` stick for pusher `i` at the member `(μ_c, N, m, μ_p)` factors?
fn member_sticks(s: &Scenario, pose: &Pose, i: usize, v: Twist, f: [f64; 4]) -> bool {
    let factors = Factors {
        finger_friction: f[0],
        grip: f[1],
        mass: f[2],
        pusher_friction: f[3],
    };
    let finger = pose.finger_on_object(s.grasp.at);
    let grasp = s.grasp_with_factors(finger, s.grasp.force, &factors);
    sticks(&grasp, &cone(s, i, f[3]), v)
}

/// The 3 × 3 × 3 × 3 grid of the box (`μ_c`, `N`, `m`, `μ_p`), corners
/// included.
fn grid(u: &Uncertainty) -> Vec<[f64; 4]> {
    let three = |x: f64| [1.0 - x, 1.0, 1.0 + x];
    let mut out = Vec::with_capacity(81);
    for a in three(u.friction) {
        for b in three(u.grip) {
            for c in three(u.mass) {
                for d in three(u.friction) {
                    out.push([a, b, c, d]);
                }
            }
        }
    }
    out
}

/// A twist that sticks nominally for pusher `i` (the ray of a random pusher
/// wrench inside `W_p`), or, for `inside = false`, any direction.
fn twist(s: &Scenario, pose: &Pose, i: usize, inside: bool, rng: &mut ChaCha8Rng) -> Twist {
    if inside {
        let grasp = s.grasp_at(pose, s.grasp.force);
        if let Some(set) = WrenchSet::new(&grasp) {
            let gens = s.pushers[i].friction_cone.generators();
            let mut e = Wrench::default();
            for g in gens {
                e = Wrench(e.0 + g.0 * rng.random::<f64>());
            }
            if let Some(r) = set.ray(e) {
                return r.twist;
            }
        }
    }
    Twist::new(
        rng.random::<f64>() - 0.5,
        rng.random::<f64>() - 0.5,
        40.0 * (rng.random::<f64>() - 0.5),
    )
}

proptest! {
    #![proptest_config(config(64))]

    /// Two corners decide the whole box: the robust verdict holds iff every
    /// point of a 3⁴ grid of the box (corners included) sticks.
    #[test]
    fn two_corners_decide_the_dense_grid(
        scenario in 0..SHIPPED.len(),
        at_goal in any::<bool>(),
        f in 0.0..0.3f64,
        g in 0.0..0.3f64,
        h in 0.0..0.3f64,
        seed in any::<u64>(),
    ) {
        let s = load(SHIPPED[scenario]);
        let pose = if at_goal { s.task.goal } else { s.task.start };
        let u = Uncertainty { friction: f, grip: g, mass: h };
        let robust = RobustScenario::new(&s, u).unwrap();
        let rg = robust.grasp_at(&pose, s.grasp.force);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let points = grid(&u);
        for i in 0..s.pushers.len() {
            for k in 0..6 {
                let v = twist(&s, &pose, i, k % 3 != 0, &mut rng);
                let corners = rg.sticks(robust.pusher_cone(i), v);
                let everywhere = points.iter().all(|p| member_sticks(&s, &pose, i, v, *p));
                prop_assert_eq!(corners, everywhere, "pusher {} twist {:?}", i, v);
            }
        }
    }

    /// Each robust verdict agrees with sampling the box: a robust twist
    /// sticks at every random member (each pusher's friction drawn on its
    /// own); a twist that is not robust slips at some member, among the
    /// random ones or the box's 16 vertices.
    #[test]
    fn robust_verdicts_agree_with_sampling_the_box(
        scenario in 0..SHIPPED.len(),
        f in 0.0..0.3f64,
        g in 0.0..0.3f64,
        h in 0.0..0.3f64,
        seed in any::<u64>(),
    ) {
        let s = load(SHIPPED[scenario]);
        let pose = s.task.start;
        let u = Uncertainty { friction: f, grip: g, mass: h };
        let robust = RobustScenario::new(&s, u).unwrap();
        let rg = robust.grasp_at(&pose, s.grasp.force);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut members: Vec<[f64; 4]> = (0..200)
            .map(|_| {
                let mut d = |x: f64| 1.0 + x * (2.0 * rng.random::<f64>() - 1.0);
                [d(f), d(g), d(h), d(f)]
            })
            .collect();
        for bits in 0..16u32 {
            let side = |k: u32, x: f64| if bits & (1 << k) == 0 { 1.0 - x } else { 1.0 + x };
            members.push([side(0, f), side(1, g), side(2, h), side(3, f)]);
        }
        for i in 0..s.pushers.len() {
            for _ in 0..4 {
                let v = twist(&s, &pose, i, true, &mut rng);
                let all = members.iter().all(|m| member_sticks(&s, &pose, i, v, *m));
                prop_assert_eq!(rg.sticks(robust.pusher_cone(i), v), all);
            }
        }
    }
}

/// The property is not vacuous: on the shipped scenarios at ±10 % some
/// nominally sticking twists survive the box and some do not.
#[test]
fn the_box_separates_nominal_sticking_twists() {
    let u = Uncertainty {
        friction: 0.1,
        grip: 0.1,
        mass: 0.1,
    };
    let (mut robust_n, mut fragile_n) = (0, 0);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for name in SHIPPED {
        let s = load(name);
        let r = RobustScenario::new(&s, u).unwrap();
        let rg = r.grasp_at(&s.task.start, s.grasp.force);
        for i in 0..s.pushers.len() {
            for _ in 0..50 {
                let v = twist(&s, &s.task.start, i, true, &mut rng);
                if rg.sticks(r.pusher_cone(i), v) {
                    robust_n += 1;
                } else {
                    fragile_n += 1;
                }
            }
        }
    }
    assert!(
        robust_n > 100 && fragile_n > 50,
        "{robust_n} robust, {fragile_n} fragile"
    );
}

/// The rectangle on a table (DESIGN §3.3) with `plane` (and `angle`).
fn table(plane: &str, uncertainty: &str) -> Result<Scenario, motioncone_core::ScenarioError> {
    let text = include_str!("../../assets/scenarios/rect-validation.toml")
        .replace("force = 45", "")
        .replace("plane = \"vertical\"", plane)
        .replace("fingers = 2", "");
    Scenario::from_toml(&format!("{text}\n[uncertainty]\n{uncertainty}\n"), "table.toml")
}

#[test]
fn on_a_table_grip_is_refused_and_the_mass_cancels() {
    let plane = "plane = \"inclined\"\nangle = 20";
    let err = table(plane, "grip = 0.1").unwrap_err();
    assert_eq!(err.field, "uncertainty.grip");
    assert!(err.reason.contains("a table has no grip force"), "{}", err.reason);
    // Inclined: ρ = μ_c cot φ, so the mass half-width changes no verdict.
    let s = table(plane, "friction = 0.2\nmass = 0.5").unwrap();
    let with_mass = RobustScenario::new(&s, s.uncertainty.unwrap()).unwrap();
    let without = RobustScenario::new(
        &s,
        Uncertainty {
            mass: 0.0,
            ..s.uncertainty.unwrap()
        },
    )
    .unwrap();
    let (a, b) = (
        with_mass.grasp_at(&s.task.start, 0.0),
        without.grasp_at(&s.task.start, 0.0),
    );
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut differ_from_nominal = 0;
    let nominal = s.grasp_at(&s.task.start, 0.0);
    for i in 0..s.pushers.len() {
        for _ in 0..300 {
            let v = twist(&s, &s.task.start, i, true, &mut rng);
            let robust = a.sticks(with_mass.pusher_cone(i), v);
            assert_eq!(robust, b.sticks(without.pusher_cone(i), v));
            differ_from_nominal += usize::from(robust != sticks(&nominal, &s.pushers[i].friction_cone, v));
        }
    }
    assert!(
        differ_from_nominal > 0,
        "the friction half-width matters on an incline"
    );
}

#[test]
fn on_a_horizontal_table_only_the_pusher_friction_matters() {
    let s = table("plane = \"horizontal\"", "friction = 0.3\nmass = 0.4").unwrap();
    let u = s.uncertainty.unwrap();
    let r = RobustScenario::new(&s, u).unwrap();
    let rg = r.grasp_at(&s.task.start, 0.0);
    assert!(rg.holds());
    // The nominal support against the low-friction pushers: the same verdicts.
    let nominal = s.grasp_at(&s.task.start, 0.0);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for i in 0..s.pushers.len() {
        let low = cone(&s, i, 1.0 - u.friction);
        for _ in 0..300 {
            let v = twist(&s, &s.task.start, i, true, &mut rng);
            assert_eq!(rg.sticks(r.pusher_cone(i), v), sticks(&nominal, &low, v));
        }
    }
}
