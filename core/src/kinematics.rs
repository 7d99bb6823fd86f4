//! Configurations of the object in the grasp and exact integration of pushes,
//! DESIGN §3.6.
//!
//! A configuration `q = (X, Z, θ)` places the object's grasp point `at` at
//! `(X, Z)` in the gripper frame, turned by `θ`. The finger centre, fixed in the
//! gripper, therefore sits at `p_f(q) = at − R(θ)ᵀ (X, Z)` on the object. The
//! COM moves as an SE(2) body, so a constant body twist is integrated with the
//! SE(2) exponential, not by Euler steps.

use crate::spatial::{Twist, Vec2, perp};
use crate::units;

/// A configuration `q = (X, Z, θ)` of the object in the grasp, counted from
/// the initial grasp (DESIGN §3.6): the object's grasp point `at` sits at
/// `(X, Z)` in the **gripper frame** (origin at the finger centre, `x` right,
/// `z` up as seen in the initial grasp), and the object is turned by `θ`
/// relative to the gripper, counter-clockwise.
///
/// Units: SI inside, **m, m, rad**. Scenario files, the command line and
/// JSON use mm, mm, deg: [`Pose::from_mm_deg`] and [`Pose::to_mm_deg`] (or
/// the array forms [`Pose::from_display`] and [`Pose::to_display`]).
///
/// ```
/// use motioncone_core::{Pose, Twist};
/// use motioncone_core::spatial::Vec2;
///
/// // The object slid 10 mm right in the grasp: the fingers, fixed in the
/// // gripper, now sit 10 mm left of the grasp point on the object.
/// let q = Pose::from_mm_deg(10.0, 0.0, 0.0);
/// assert!((q.x - 0.010).abs() < 1e-15 && q.z == 0.0 && q.theta == 0.0); // m inside
/// let at = Vec2::zeros(); // grasp point, object coordinates (m)
/// assert!((q.finger_on_object(at) - Vec2::new(-0.010, 0.0)).norm() < 1e-15);
///
/// // Holding a twist of 10 mm/s for 1 s from the start gets there exactly
/// // (SE(2) exponential, not an Euler step).
/// let com = Vec2::zeros();
/// let end = Pose::default().integrate(Twist::from_mm_deg(10.0, 0.0, 0.0), 1.0, at, com);
/// let [x, z, theta] = end.to_mm_deg();
/// assert!((x - 10.0).abs() < 1e-12 && z.abs() < 1e-12 && theta.abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    /// X (m).
    pub x: f64,
    /// Z (m).
    pub z: f64,
    /// θ (rad), counter-clockwise from +x toward +z.
    pub theta: f64,
}

/// `R(θ) a`.
#[inline]
pub fn rotate(theta: f64, a: Vec2) -> Vec2 {
    let (s, c) = theta.sin_cos();
    Vec2::new(c * a.x - s * a.y, s * a.x + c * a.y)
}

impl Pose {
    /// From SI components.
    pub const fn new(x: f64, z: f64, theta: f64) -> Self {
        Self { x, z, theta }
    }

    /// From the paper's units: `x_mm`, `z_mm` in mm, `theta_deg` in degrees.
    pub fn from_mm_deg(x_mm: f64, z_mm: f64, theta_deg: f64) -> Self {
        Self::from_display([x_mm, z_mm, theta_deg])
    }

    /// In the paper's units: `[X, Z]` in mm, `θ` in degrees.
    pub fn to_mm_deg(&self) -> [f64; 3] {
        self.to_display()
    }

    /// [`from_mm_deg`](Self::from_mm_deg) of an array `[X mm, Z mm, θ deg]`,
    /// the form scenario files and the command line give.
    pub fn from_display(p: [f64; 3]) -> Self {
        Self::new(units::mm(p[0]), units::mm(p[1]), p[2].to_radians())
    }

    /// The same as [`to_mm_deg`](Self::to_mm_deg): `[X mm, Z mm, θ deg]`.
    pub fn to_display(&self) -> [f64; 3] {
        // × 1000 (exact) rather than units::to_mm's ÷ 1e-3: the two can differ
        // in the last bit, and every printed and exported pose has always
        // been computed this way.
        [self.x * 1e3, self.z * 1e3, self.theta.to_degrees()]
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.z.is_finite() && self.theta.is_finite()
    }

    /// Where the finger centre is on the object, given the grasp point `at`
    /// (object coordinates, m) at `q = 0`.
    #[inline]
    pub fn finger_on_object(&self, at: Vec2) -> Vec2 {
        at - rotate(-self.theta, Vec2::new(self.x, self.z))
    }

    /// The COM's frame in the gripper frame: position and angle.
    #[inline]
    fn com_frame(&self, at: Vec2, com: Vec2) -> (Vec2, f64) {
        (
            rotate(self.theta, com - at) + Vec2::new(self.x, self.z),
            self.theta,
        )
    }

    /// The configuration whose COM frame is `(p, θ)`.
    #[inline]
    fn from_com_frame(p: Vec2, theta: f64, at: Vec2, com: Vec2) -> Self {
        let xz = p - rotate(theta, com - at);
        Self::new(xz.x, xz.y, theta)
    }

    /// The configuration after holding body twist `v` (at the COM, object
    /// axes) for time `t` (s), by the SE(2) exponential.
    pub fn integrate(&self, v: Twist, t: f64, at: Vec2, com: Vec2) -> Self {
        let (p, th) = self.com_frame(at, com);
        let step = exp_translation(v.linear() * t, v.angular() * t);
        Self::from_com_frame(p + rotate(th, step), th + v.angular() * t, at, com)
    }

    /// The finger centre on the object (object coordinates) at `n + 1` evenly
    /// spaced times `t = k / n`, `k = 0..=n`, while body twist `v` is held
    /// from this configuration for unit time. Seen from the object the
    /// gripper-fixed finger moves with the inverse twist, a time-invariant
    /// affine flow, so each point is the previous one under one constant map
    /// (two trigonometric evaluations in all, not a full SE(2) integration
    /// per point). Agrees with [`integrate`](Self::integrate) followed by
    /// [`finger_on_object`](Self::finger_on_object) to rounding.
    pub fn finger_path(&self, v: Twist, n: u32, at: Vec2, com: Vec2) -> impl Iterator<Item = Vec2> {
        let n = n.max(1);
        let dt = 1.0 / f64::from(n);
        // u = p_f − com obeys u̇ = −v_lin − ω perp(u): over dt,
        // u ← R(−ω dt) u − V(−ω dt) v_lin dt.
        let phi = -v.angular() * dt;
        let (s, c) = phi.sin_cos();
        let b = -exp_translation(v.linear() * dt, phi);
        let mut u = self.finger_on_object(at) - com;
        (0..=n).map(move |k| {
            if k > 0 {
                u = Vec2::new(c * u.x - s * u.y, s * u.x + c * u.y) + b;
            }
            com + u
        })
    }

    /// The configurations at `n + 1` evenly spaced times `t = k / n`,
    /// `k = 0..=n`, while body twist `v` is held for unit time: the SE(2)
    /// exponential applied step by step with one constant step (two
    /// trigonometric evaluations per point for the pose's own rotation are
    /// replaced by one constant rotation). Agrees with
    /// [`integrate`](Self::integrate) to rounding.
    pub fn path(&self, v: Twist, n: u32, at: Vec2, com: Vec2) -> impl Iterator<Item = Self> {
        let n = n.max(1);
        let dt = 1.0 / f64::from(n);
        let (mut p, theta0) = self.com_frame(at, com);
        let dphi = v.angular() * dt;
        let step = exp_translation(v.linear() * dt, dphi);
        let (ds, dc) = dphi.sin_cos();
        let (mut s, mut c) = theta0.sin_cos();
        let arm = com - at;
        (0..=n).map(move |k| {
            if k > 0 {
                p += Vec2::new(c * step.x - s * step.y, s * step.x + c * step.y);
                (s, c) = (s * dc + c * ds, c * dc - s * ds);
            }
            let theta = theta0 + dphi * f64::from(k);
            let xz = p - Vec2::new(c * arm.x - s * arm.y, s * arm.x + c * arm.y);
            Self::new(xz.x, xz.y, theta)
        })
    }

    /// The constant body twist that carries this configuration to `goal` in
    /// unit time (the SE(2) logarithm): the twist of a straight push.
    pub fn twist_to(&self, goal: &Self, at: Vec2, com: Vec2) -> Twist {
        let (p0, t0) = self.com_frame(at, com);
        let (p1, t1) = goal.com_frame(at, com);
        let dth = t1 - t0;
        let local = rotate(-t0, p1 - p0);
        let v = log_translation(local, dth);
        Twist::new(v.x, v.y, dth)
    }

    /// Body twist of a path through this configuration with rate `q̇`
    /// (DESIGN §3.6): `ω = θ̇`, `(v_x, v_z) = R(θ)ᵀ (Ẋ, Ż) + ω perp(com − at)`.
    pub fn body_twist(&self, rate: &Self, at: Vec2, com: Vec2) -> Twist {
        let w = rate.theta;
        let lin = rotate(-self.theta, Vec2::new(rate.x, rate.z)) + perp(com - at) * w;
        Twist::new(lin.x, lin.y, w)
    }
}

/// `V(φ) u` where `V(φ) = [[sin φ/φ, −(1−cos φ)/φ], [(1−cos φ)/φ, sin φ/φ]]`:
/// the displacement of a body moving with linear velocity `u` while turning by
/// `φ` over unit time. Series near `φ = 0` keep it accurate.
#[inline]
fn exp_translation(u: Vec2, phi: f64) -> Vec2 {
    let (a, b) = if phi.abs() < 1e-6 {
        (1.0 - phi * phi / 6.0, phi / 2.0)
    } else {
        (phi.sin() / phi, (1.0 - phi.cos()) / phi)
    };
    Vec2::new(a * u.x - b * u.y, b * u.x + a * u.y)
}

/// Inverse of [`exp_translation`].
#[inline]
fn log_translation(p: Vec2, phi: f64) -> Vec2 {
    let (a, b) = if phi.abs() < 1e-6 {
        (1.0 - phi * phi / 6.0, phi / 2.0)
    } else {
        (phi.sin() / phi, (1.0 - phi.cos()) / phi)
    };
    let det = a * a + b * b;
    Vec2::new((a * p.x + b * p.y) / det, (-b * p.x + a * p.y) / det)
}

#[cfg(test)]
mod tests {
    use super::*;

    const AT: Vec2 = Vec2::new(0.003, -0.002);
    const COM: Vec2 = Vec2::new(0.0, 0.001);

    #[test]
    fn finger_moves_opposite_to_the_object() {
        // Object moved 20 mm right in the grasp: the finger is 20 mm left on it.
        let q = Pose::new(0.02, 0.0, 0.0);
        assert!((q.finger_on_object(Vec2::zeros()) - Vec2::new(-0.02, 0.0)).norm() < 1e-15);
        // Turning about the grasp point leaves the finger where it was.
        let q = Pose::new(0.0, 0.0, 0.7);
        assert!((q.finger_on_object(AT) - AT).norm() < 1e-15);
    }

    #[test]
    fn finger_path_matches_integration() {
        let q = Pose::new(0.004, -0.01, 0.3);
        for v in [
            Twist::new(0.02, -0.01, 0.8),
            Twist::new(-0.01, 0.03, 0.0),
            Twist::new(0.0, 0.0, -1.5),
            Twist::new(0.01, 0.0, 1e-9),
        ] {
            let n = 37;
            let path: Vec<Vec2> = q.finger_path(v, n, AT, COM).collect();
            assert_eq!(path.len(), 38);
            for (k, p) in path.iter().enumerate() {
                let t = k as f64 / f64::from(n);
                let exact = q.integrate(v, t, AT, COM).finger_on_object(AT);
                assert!(
                    (p - exact).norm() < 1e-15 + 1e-12 * exact.norm(),
                    "{v:?} at {t}: {p} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn path_matches_integration() {
        let q = Pose::new(0.004, -0.01, 0.3);
        for v in [
            Twist::new(0.02, -0.01, 0.8),
            Twist::new(-0.01, 0.03, 0.0),
            Twist::new(0.0, 0.0, -1.5),
        ] {
            let n = 32;
            for (k, p) in q.path(v, n, AT, COM).enumerate() {
                let e = q.integrate(v, k as f64 / f64::from(n), AT, COM);
                assert!(
                    (p.x - e.x).abs() < 1e-15 && (p.z - e.z).abs() < 1e-15,
                    "{p:?} vs {e:?}"
                );
                assert!((p.theta - e.theta).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn log_and_exp_are_inverse() {
        let q0 = Pose::new(0.004, -0.01, 0.3);
        for q1 in [
            Pose::new(0.015, -0.013, 45f64.to_radians()),
            Pose::new(0.02, 0.0, 0.0),
            Pose::new(-0.01, 0.005, -1.2),
        ] {
            let v = q0.twist_to(&q1, AT, COM);
            let back = q0.integrate(v, 1.0, AT, COM);
            assert!((back.x - q1.x).abs() < 1e-14, "{back:?} vs {q1:?}");
            assert!((back.z - q1.z).abs() < 1e-14);
            assert!((back.theta - q1.theta).abs() < 1e-14);
        }
    }

    #[test]
    fn small_steps_match_the_body_twist_of_the_path() {
        let q = Pose::new(0.004, -0.01, 0.3);
        let rate = Pose::new(0.01, -0.02, 0.5);
        let v = q.body_twist(&rate, AT, COM);
        let h = 1e-6;
        let next = q.integrate(v, h, AT, COM);
        assert!(((next.x - q.x) / h - rate.x).abs() < 1e-6);
        assert!(((next.z - q.z) / h - rate.z).abs() < 1e-6);
        assert!(((next.theta - q.theta) / h - rate.theta).abs() < 1e-9);
    }

    #[test]
    fn pure_rotation_is_a_circle_not_a_line() {
        // Spinning about the COM a quarter turn: the grasp point swings on a
        // circle around the COM, so (X, Z) changes although v = 0.
        let q = Pose::default();
        let end = q.integrate(
            Twist::new(0.0, 0.0, std::f64::consts::FRAC_PI_2),
            1.0,
            Vec2::new(0.01, 0.0),
            Vec2::zeros(),
        );
        // COM stays at (-0.01, 0) in the gripper frame; `at` is now above it.
        assert!((end.x - -0.01).abs() < 1e-15);
        assert!((end.z - 0.01).abs() < 1e-15);
    }
}
