//! Property test of the push outcomes (DESIGN §3.8) on the shipped
//! scenarios at random poses, grips and gravities: every outcome reported
//! is checked against the rules it claims, written out here from the
//! mechanics rather than asked of the code — the pusher wrench balances the
//! fingers and gravity for the reported twist, lies where the mode says
//! (inside `W_p`, in one point's Coulomb cone, on a cone edge), and the
//! object's world motion `ξ = u − v` moves each contact point as the mode
//! says (still, sliding the claimed way, leaving the face). `is_certain`
//! agrees with the list.

#![allow(clippy::unwrap_used)]

mod common;
use common::config;
use motioncone_core::outcome::{Contact, Mode, Outcome, Side, is_certain, outcomes};
use motioncone_core::spatial::{Vec2, Vec3, perp};
use motioncone_core::{Grasp, Pose, PusherShape, Scenario, Twist};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const FILES: [&str; 4] = [
    "rect-validation.toml",
    "t-shape-regrasp.toml",
    "square-offset-low-friction.toml",
    "u-channel-route.toml",
];

/// The velocity of body point `p` under twist `x` (at the COM).
fn at(x: Vec3, p: Vec2, com: Vec2) -> Vec2 {
    Vec2::new(x.x, x.y) + perp(p - com) * x.z
}

/// `f` (a force at `p`) is in the Coulomb cone of normal `n`, within `tol`.
fn in_coulomb(f: Vec2, n: Vec2, mu: f64, tol: f64) -> bool {
    let (fn_, ft) = (f.dot(&n), f.dot(&perp(n)));
    fn_ >= -tol && ft.abs() <= mu * fn_ + tol
}

/// Checks one outcome against its mode's rules; `Err` says which failed.
fn check(g: &Grasp, s: &Scenario, k: usize, v: Twist, o: &Outcome) -> Result<(), String> {
    let p = &s.pushers[k];
    let com = s.object.com;
    let (n, t, mu) = (p.normal, perp(p.normal), p.friction);
    let size = v.norm();
    let xi = o.twist.0 - v.0;
    let fmag = o.force.norm().max(1e-9);
    let tol = 1e-6;
    if o.mode == Mode::RideAlong {
        if o.twist.norm() != 0.0 || o.force.norm() != 0.0 || !g.holds() {
            return Err("ride-along needs u = 0, no force and a grasp that holds".into());
        }
        let pts = match p.shape {
            PusherShape::Point(q) => vec![q],
            PusherShape::Line(a, b) => vec![a, b],
        };
        return match pts.iter().all(|&q| at(xi, q, com).dot(&n) >= -1e-8 * size) {
            true => Ok(()),
            false => Err("a pusher point would penetrate".into()),
        };
    }
    // Balance: the pusher supplies w_push(u).
    let w = g.required_wrench(o.twist).ok_or("zero twist")?;
    if (w.0 - o.force.0).norm() > tol * fmag {
        return Err(format!("force {:?} is not w_push(u) = {:?}", o.force, w));
    }
    // Where the force acts: its moment about point q vanishes.
    let moment_about = |q: Vec2| {
        let f = o.force.linear();
        o.force.angular() - ((q - com).x * f.y - (q - com).y * f.x)
    };
    let f = o.force.linear();
    let slides = |q: Vec2, side: Side| {
        let c = at(xi, q, com);
        c.dot(&t) * side.sign() > 0.0 && c.dot(&n).abs() <= 1e-7 * size
    };
    let on_edge = |side: Side| {
        // Friction opposes the slide: the edge n − sign·μ t.
        let edge = n - t * (mu * side.sign());
        (f.x * edge.y - f.y * edge.x).abs() <= tol * fmag && f.dot(&edge) > 0.0
    };
    let (a, b) = match p.shape {
        PusherShape::Point(q) => (q, None),
        PusherShape::Line(a, b) => (a, Some(b)),
    };
    match o.mode {
        Mode::Stick => {
            if xi.norm() > 1e-12 * size || p.friction_cone.margin(o.force) < -1e-9 {
                return Err("stick must keep u = v with w_push(v) in W_p".into());
            }
        }
        Mode::RideAlong => unreachable!(),
        Mode::Slide(side) => {
            if !on_edge(side) {
                return Err("slide: force not on the edge opposite the slide".into());
            }
            match b {
                // Both ends slide the same way: a translation along t.
                Some(b) => {
                    if xi.z.abs() > 1e-9 * size / 0.01 || !slides(a, side) || !slides(b, side) {
                        return Err("line slide: ξ must translate along the claimed side".into());
                    }
                    if p.friction_cone.margin(o.force) < -1e-9 {
                        return Err("line slide: force off the pusher".into());
                    }
                }
                None => {
                    if !slides(a, side) || moment_about(a).abs() > tol * fmag * 0.05 {
                        return Err(
                            "point slide: the point must slide the claimed way, the force act there".into(),
                        );
                    }
                }
            }
        }
        Mode::Pivot { end, slide } => {
            let (q, other_point) = match (end, b) {
                (0, b) => (a, b),
                (1, Some(b)) => (b, Some(a)),
                _ => return Err("pivot about a missing end".into()),
            };
            if moment_about(q).abs() > tol * fmag * 0.05 {
                return Err("pivot: the force must act at the pivot".into());
            }
            match slide {
                None => {
                    if at(xi, q, com).norm() > 1e-7 * size || !in_coulomb(f, n, mu, tol * fmag) {
                        return Err("pivot: the end must stay still with its force in its cone".into());
                    }
                }
                Some(side) => {
                    if !slides(q, side) || !on_edge(side) {
                        return Err(
                            "pivot-slide: the end must slide the claimed way, force on the edge".into(),
                        );
                    }
                }
            }
            if let Some(o2) = other_point
                && at(xi, o2, com).dot(&n) <= 0.0
            {
                return Err("pivot: the other end must leave the face".into());
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn every_outcome_obeys_its_mode(
        file in 0usize..FILES.len(),
        grip_factor in 0.3f64..5.0,
        g_factor in prop_oneof![Just(0.0), 0.2f64..3.0],
        seed in any::<u64>(),
    ) {
        // The file with its gravity scaled (`g = 9.81` in each of them).
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenarios").join(FILES[file]);
        let text = std::fs::read_to_string(path).unwrap();
        prop_assert!(text.contains("g = 9.81"));
        let text = text.replace("g = 9.81", &format!("g = {}", 9.81 * g_factor));
        let s = Scenario::from_toml(&text, FILES[file]).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let grip = s.grasp.force * grip_factor;
        for _ in 0..30 {
            let pose = Pose::from_mm_deg(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0), rng.random_range(-10.0..10.0));
            if !s.grasp_maintained(&pose) {
                continue;
            }
            let g = s.grasp_at(&pose, grip);
            let v = Twist::from_mm_deg(rng.random_range(-10.0..10.0), rng.random_range(-10.0..10.0), rng.random_range(-40.0..40.0));
            for (k, p) in s.pushers.iter().enumerate() {
                let c = Contact::new(p, s.object.com);
                let list = outcomes(&g, &c, v);
                for o in &list {
                    prop_assert!(o.twist.is_finite() && o.force.is_finite());
                    if let Err(e) = check(&g, &s, k, v, o) {
                        prop_assert!(false, "{} {}: {:?} for v = {:?}: {}", FILES[file], p.name, o, v, e);
                    }
                }
                let only_stick = list.len() == 1 && list[0].mode == Mode::Stick;
                prop_assert_eq!(is_certain(&g, &c, v), only_stick, "{:?}", list);
            }
        }
    }
}
