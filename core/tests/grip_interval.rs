//! Property test of the grip-force interval (DESIGN §3.5, §3.7) over random
//! scenarios on every gravity plane, `g = 0` included (issue 20): whenever a
//! twist sticks at a grip `G`, `G` lies in the interval `grip_interval`
//! reports, and likewise for the robust interval of a random box.
//!
//! Scenarios are written as TOML and loaded, so the grasps are the loader's.
//! Twists are drawn two ways: uniformly on the sphere (most slip for a point
//! pusher, whose sticking twists are a curve), and as rays of the pusher's
//! own wrench cone at one grip (which stick there by construction, also for
//! a point pusher), then judged at grips across six decades.

#![allow(clippy::unwrap_used)]

mod common;
use common::config;
use motioncone_core::robust::{RobustScenario, Uncertainty};
use motioncone_core::spatial::Vec3;
use motioncone_core::{GripInterval, Pose, Scenario, Twist, Wrench, WrenchSet, grip_interval, sticks};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// One random scenario: an 80 × 38 mm box, one line and one point pusher.
#[derive(Debug, Clone)]
struct Case {
    /// 0 vertical, 1 tilted, 2 inclined, 3 horizontal.
    plane: usize,
    /// Tilt or incline (deg), for planes 1 and 2.
    angle: f64,
    /// m/s²; 0 for a third of the cases (on fingers only: a table needs g > 0).
    g: f64,
    /// Gravity direction angle from straight down (rad).
    gravity_angle: f64,
    /// Grasp point (mm).
    at: [f64; 2],
    mu_c: f64,
    mu_line: f64,
    mu_point: f64,
    mass: f64,
    /// Faces of the line and the point pusher (0 left, 1 right, 2 bottom, 3 top).
    faces: [usize; 2],
    /// Where along its face the point pusher sits, in (0, 1).
    along: f64,
    /// The box: friction, grip, mass half-widths.
    half_widths: [f64; 3],
    seed: u64,
}

/// A point of face `face` at fraction `s` along it (mm), and the inward normal.
fn on_face(face: usize, s: f64) -> ([f64; 2], [f64; 2]) {
    let (x, z) = (-40.0 + 80.0 * s, -19.0 + 38.0 * s);
    match face {
        0 => ([-40.0, z], [1.0, 0.0]),
        1 => ([40.0, z], [-1.0, 0.0]),
        2 => ([x, -19.0], [0.0, 1.0]),
        _ => ([x, 19.0], [0.0, -1.0]),
    }
}

impl Case {
    fn toml(&self) -> String {
        let table = self.plane >= 2;
        let plane = ["vertical", "tilted", "inclined", "horizontal"][self.plane];
        let angle = if self.plane == 1 || self.plane == 2 {
            format!("angle = {}\n", self.angle)
        } else {
            String::new()
        };
        let g = if table { self.g.max(1.0) } else { self.g };
        let grasp_force = if table {
            String::new()
        } else {
            "force = 20\n".to_string()
        };
        let (la, n) = on_face(self.faces[0], 0.2);
        let (lb, _) = on_face(self.faces[0], 0.8);
        let (p, pn) = on_face(self.faces[1], self.along);
        let (dx, dz) = (self.gravity_angle.sin(), -self.gravity_angle.cos());
        format!(
            "[object]\nname = \"box\"\npolygon = [[-40, -19], [40, -19], [40, 19], [-40, 19]]\nmass = {mass}\n\
             [grasp]\nat = [{ax}, {az}]\n{grasp_force}friction = {mu_c}\npatch_radius = 5\n\
             [gravity]\nplane = \"{plane}\"\n{angle}g = {g}\ndirection = [{dx}, {dz}]\n\
             [[pusher]]\nname = \"line\"\na = [{lax}, {laz}]\nb = [{lbx}, {lbz}]\nnormal = [{nx}, {nz}]\nfriction = {mu_line}\n\
             [[pusher]]\nname = \"point\"\nat = [{px}, {pz}]\nnormal = [{pnx}, {pnz}]\nfriction = {mu_point}\n\
             [task]\ngoal = [0, 0, 0]\n",
            mass = self.mass,
            ax = self.at[0],
            az = self.at[1],
            mu_c = self.mu_c,
            lax = la[0],
            laz = la[1],
            lbx = lb[0],
            lbz = lb[1],
            nx = n[0],
            nz = n[1],
            mu_line = self.mu_line,
            px = p[0],
            pz = p[1],
            pnx = pn[0],
            pnz = pn[1],
            mu_point = self.mu_point,
        )
    }

    fn scenario(&self) -> Result<Scenario, TestCaseError> {
        Scenario::from_toml(&self.toml(), "random.toml").map_err(|e| TestCaseError::fail(e.to_string()))
    }

    fn table(&self) -> bool {
        self.plane >= 2
    }
}

prop_compose! {
    fn case()(
        plane in 0usize..4,
        angle in 5.0f64..85.0,
        g_zero in 0usize..3,
        g in 1.0f64..20.0,
        gravity_angle in -std::f64::consts::PI..std::f64::consts::PI,
        ax in -25.0f64..25.0,
        az in -10.0f64..10.0,
        mu_c in 0.2f64..1.0,
        mu_line in 0.0f64..1.2,
        mu_point in 0.0f64..1.2,
        mass in 20.0f64..300.0,
        faces in (0usize..4, 0usize..4),
        along in 0.05f64..0.95,
        half_widths in (0.0f64..0.3, 0.0f64..0.3, 0.0f64..0.3),
        seed in any::<u64>(),
    ) -> Case {
        Case {
            plane,
            angle,
            g: if g_zero == 0 { 0.0 } else { g },
            gravity_angle,
            at: [ax, az],
            mu_c,
            mu_line,
            mu_point,
            mass,
            faces: [faces.0, faces.1],
            along,
            half_widths: [half_widths.0, half_widths.1, half_widths.2],
            seed,
        }
    }
}

/// True when `grip` lies in `interval`, up to a relative `1e-9` (a point
/// pusher pins the grip to one value computed by a division).
fn contains(interval: Option<GripInterval>, grip: f64) -> bool {
    interval.is_some_and(|i| {
        grip >= i.min * (1.0 - 1e-9) - 1e-12 && i.max.is_none_or(|m| grip <= m * (1.0 + 1e-9))
    })
}

/// Twists to judge: uniform directions, and rays of each pusher's wrench
/// cone at `grasp`'s grip (they stick there), when the grasp holds.
fn twists(rng: &mut ChaCha8Rng, scenario: &Scenario, set: Option<WrenchSet>) -> Vec<Twist> {
    let mut out: Vec<Twist> = (0..40)
        .map(|_| {
            let v = Vec3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-30.0..30.0),
            );
            Twist(v)
        })
        .collect();
    if let Some(set) = set {
        for p in &scenario.pushers {
            for _ in 0..20 {
                let e: Vec3 = p
                    .friction_cone
                    .generators()
                    .iter()
                    .map(|g| g.0 * rng.random_range(0.0..1.0))
                    .sum();
                if let Some(r) = set.ray(Wrench(e)) {
                    out.push(r.twist);
                }
            }
        }
    }
    out
}

proptest! {
    #![proptest_config(config(96))]

    /// Nominal: sticks at `G` ⇒ `G ∈ grip_interval`. On fingers `G` runs
    /// over six decades around the file's grip; on a table the support
    /// force is the weight's, so only that one.
    #[test]
    fn a_twist_that_sticks_at_a_grip_has_it_in_its_interval(c in case()) {
        let s = c.scenario()?;
        let mut rng = ChaCha8Rng::seed_from_u64(c.seed);
        let pose = Pose::default();
        let base = s.grasp_at(&pose, s.grasp.force);
        let grips: Vec<f64> = if c.table() {
            vec![base.grip]
        } else {
            (-6..=12).map(|e| s.grasp.force * 2f64.powi(e)).collect()
        };
        for v in twists(&mut rng, &s, WrenchSet::new(&base)) {
            for &grip in &grips {
                let g = s.grasp_at(&pose, grip);
                for p in &s.pushers {
                    if sticks(&g, &p.friction_cone, v) {
                        let i = grip_interval(&g, &p.friction_cone, v);
                        prop_assert!(contains(i, g.grip),
                            "{} sticks at {} N but its interval is {:?} (twist {:?}, g = {}, plane {})",
                            p.name, g.grip, i, v, c.g, c.plane);
                    }
                }
            }
        }
    }

    /// Robust: the whole box sticks at nominal grip `G` ⇒ `G` lies in
    /// `RobustGrasp::grip_interval`.
    #[test]
    fn a_twist_that_sticks_for_the_box_has_its_grip_in_the_robust_interval(c in case()) {
        let s = c.scenario()?;
        let [f, grip_w, m] = c.half_widths;
        let u = Uncertainty { friction: f, grip: if c.table() { 0.0 } else { grip_w }, mass: m };
        let robust = RobustScenario::new(&s, u).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let mut rng = ChaCha8Rng::seed_from_u64(c.seed);
        let pose = Pose::default();
        let base = s.grasp_at(&pose, s.grasp.force);
        let grips: Vec<f64> = if c.table() {
            vec![s.grasp.force]
        } else {
            (-6..=12).map(|e| s.grasp.force * 2f64.powi(e)).collect()
        };
        for v in twists(&mut rng, &s, WrenchSet::new(&base)) {
            for &grip in &grips {
                let g = robust.grasp_at(&pose, grip);
                for (k, p) in s.pushers.iter().enumerate() {
                    let low = robust.pusher_cone(k);
                    if g.sticks(low, v) {
                        let i = g.grip_interval(low, v);
                        prop_assert!(contains(i, grip),
                            "{} sticks for the box at {} N but its robust interval is {:?} (twist {:?}, g = {}, plane {})",
                            p.name, grip, i, v, c.g, c.plane);
                    }
                }
            }
        }
    }
}

/// The case of issue 20: `rect-validation.toml` with `g = 0`, 10 mm/s to
/// the right, sticks for the left pusher at every grip.
#[test]
fn without_gravity_the_left_pusher_sticks_at_every_grip() {
    let text = include_str!("../../assets/scenarios/rect-validation.toml").replace("g = 9.81", "g = 0");
    let s = Scenario::from_toml(&text, "g0.toml").unwrap();
    let g = s.grasp_at(&s.task.start, s.grasp.force);
    let left = &s.pusher("left").unwrap().friction_cone;
    let v = Twist::from_mm_deg(10.0, 0.0, 0.0);
    assert!(sticks(&g, left, v));
    let i = grip_interval(&g, left, v).unwrap();
    assert!(i.min == 0.0 && i.max.is_none(), "{i:?}");
}
