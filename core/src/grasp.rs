//! The support contact at one pose: limit surface, where it sits relative to
//! the COM, and gravity — everything that turns a twist into the wrench the
//! pusher must supply (DESIGN §3.1, §3.4).

use crate::limit_surface::LimitSurface;
use crate::spatial::{Twist, Vec2, Wrench};

/// The Jacobian `J` between the COM and a contact at offset `d = p_f − com`
/// (DESIGN §3.1): `v_c = J v`, and a contact wrench `W` acts at the COM as
/// `Jᵀ W`. Stored as `d`; the four maps are written out because `J` is
/// unit-triangular and a dense 3×3 product would waste the hot path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactJacobian {
    /// Contact centre relative to the COM, object axes (m).
    pub d: Vec2,
}

impl ContactJacobian {
    /// `J v = (v_x − d_z ω, v_z + d_x ω, ω)`: the object's twist at the contact.
    #[inline]
    pub fn twist_at_contact(&self, v: Twist) -> Twist {
        let w = v.0.z;
        Twist::new(v.0.x - self.d.y * w, v.0.y + self.d.x * w, w)
    }

    /// `J⁻¹ v_c`: a contact twist moved back to the COM.
    #[inline]
    pub fn twist_at_com(&self, vc: Twist) -> Twist {
        let w = vc.0.z;
        Twist::new(vc.0.x + self.d.y * w, vc.0.y - self.d.x * w, w)
    }

    /// `Jᵀ W = (W_x, W_z, W_m + d × W_f)`: a contact wrench moved to the COM.
    #[inline]
    pub fn wrench_at_com(&self, w: Wrench) -> Wrench {
        let (fx, fz) = (w.0.x, w.0.y);
        Wrench::new(fx, fz, w.0.z - self.d.y * fx + self.d.x * fz)
    }

    /// `J⁻ᵀ w`: a COM wrench moved to the contact.
    #[inline]
    pub fn wrench_at_contact(&self, w: Wrench) -> Wrench {
        let (fx, fz) = (w.0.x, w.0.y);
        Wrench::new(fx, fz, w.0.z + self.d.y * fx - self.d.x * fz)
    }
}

/// The support (fingers or table) at one configuration, with gravity: all
/// that turns a twist into the wrench the pusher must supply (DESIGN §3.4).
/// Built by [`Scenario::grasp_at`](crate::Scenario::grasp_at).
///
/// Frames and units: twists in and wrenches out are at the **COM**, along
/// the **object's axes** (m/s, m/s, rad/s; N, N, N·m); the limit surface is
/// at the contact; `grip` is N per finger.
///
/// ```
/// use motioncone_core::{Scenario, Twist};
///
/// let scenario = Scenario::from_toml(
///     include_str!("../../assets/scenarios/rect-validation.toml"),
///     "rect-validation.toml",
/// )?;
/// let grasp = scenario.grasp_at(&scenario.task.start, scenario.grasp.force);
///
/// // Gravity: 113 g straight down in object axes, at the COM (N).
/// assert!((grasp.gravity.linear().y + 0.113 * 9.81).abs() < 1e-12);
/// // Held at the COM, the grip must carry m g through two fingers at
/// // μ_c = 0.5: N_hold = m g / (n_f μ_c) ≈ 1.109 N, well below 45 N.
/// assert!(grasp.holds());
/// assert!((grasp.min_grip_to_hold() - 0.113 * 9.81 / (2.0 * 0.5)).abs() < 1e-12);
///
/// // To lift the object in the fingers, the pusher supplies the fingers'
/// // friction (2 μ_c N = 45 N) plus the weight, straight up.
/// let w = grasp.required_wrench(Twist::from_mm_deg(0.0, 10.0, 0.0)).ok_or("zero twist")?;
/// assert!((w.linear().y - (45.0 + 0.113 * 9.81)).abs() < 1e-9);
/// assert!(w.linear().x.abs() < 1e-12 && w.angular().abs() < 1e-12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grasp {
    /// Limit surface at the current grip force.
    pub surface: LimitSurface,
    /// Where the support sits relative to the COM.
    pub jacobian: ContactJacobian,
    /// Gravity wrench `w_g` at the COM (DESIGN §3.3).
    pub gravity: Wrench,
    /// Normal force of each finger `N` (N) that `surface` was built with.
    pub grip: f64,
}

impl Grasp {
    /// The same grasp at another grip force (the limit surface scales with `N`).
    pub fn with_grip(&self, grip: f64) -> Self {
        let s = grip / self.grip;
        Self {
            surface: LimitSurface {
                force: self.surface.force * s,
                moment: self.surface.moment * s,
            },
            grip,
            ..*self
        }
    }

    /// The same grasp with gravity removed: the gravity-free case of §3.5.
    pub fn without_gravity(&self) -> Self {
        Self {
            gravity: Wrench::default(),
            ..*self
        }
    }

    /// `Jᵀ Ŵ(v)`: the wrench at the COM that balances the support's friction
    /// while the object slides with twist `v` (DESIGN §3.4). `None` for a zero
    /// twist.
    #[inline]
    pub fn friction_wrench(&self, v: Twist) -> Option<Wrench> {
        let vc = self.jacobian.twist_at_contact(v);
        self.surface
            .resisted_wrench(vc)
            .map(|w| self.jacobian.wrench_at_com(w))
    }

    /// `w_push(v) = Jᵀ Ŵ(v) − w_g`: the wrench the pusher must supply for the
    /// object to move with twist `v` (DESIGN §3.4). `None` for a zero twist.
    #[inline]
    pub fn required_wrench(&self, v: Twist) -> Option<Wrench> {
        self.friction_wrench(v).map(|w| w - self.gravity)
    }

    /// `bᵀ H⁻¹ b` with `b = J⁻ᵀ w_g`: how much of the limit surface gravity
    /// alone uses. Below 1 the support holds the object still (`γ < 0` in §3.5).
    #[inline]
    pub fn gravity_level(&self) -> f64 {
        self.surface.level(self.jacobian.wrench_at_contact(self.gravity))
    }

    /// True when the support holds the object against its weight, so that
    /// every motion cone exists.
    pub fn holds(&self) -> bool {
        self.gravity_level() < 1.0
    }

    /// The smallest grip force (N) at which the support holds the object:
    /// `bᵀ H⁻¹ b` scales as `1/N²`, so it is `N sqrt(bᵀ H⁻¹ b)`.
    pub fn min_grip_to_hold(&self) -> f64 {
        self.grip * self.gravity_level().sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::Vec3;

    fn grasp(d: Vec2) -> Grasp {
        let grip = 10.0;
        Grasp {
            surface: LimitSurface::from_contact(2, 0.5, grip, 0.005, 0.6),
            jacobian: ContactJacobian { d },
            gravity: Wrench::new(0.0, -0.113 * 9.81, 0.0),
            grip,
        }
    }

    #[test]
    fn jacobian_maps_are_inverse_pairs() {
        let j = ContactJacobian {
            d: Vec2::new(0.013, -0.021),
        };
        let v = Twist::new(0.1, -0.2, 3.0);
        assert!((j.twist_at_com(j.twist_at_contact(v)).0 - v.0).norm() < 1e-15);
        let w = Wrench::new(1.0, 2.0, 0.05);
        assert!((j.wrench_at_contact(j.wrench_at_com(w)).0 - w.0).norm() < 1e-15);
        // Power is frame-free: (Jᵀ W)·v = W·(J v).
        let p1 = j.wrench_at_com(w).0.dot(&v.0);
        let p2 = w.0.dot(&j.twist_at_contact(v).0);
        assert!((p1 - p2).abs() < 1e-14);
    }

    #[test]
    fn rotating_about_the_finger_needs_a_pure_moment() {
        // Finger 20 mm right of the COM: spinning about the finger moves the
        // COM downward for positive ω (ω perp(com − p_f) = ω·(0, −d_x)).
        let g = grasp(Vec2::new(0.02, 0.0));
        let v = Twist::new(0.0, -0.02, 1.0);
        assert!(g.jacobian.twist_at_contact(v).linear().norm() < 1e-15);
        let w = g.friction_wrench(v).expect("sliding");
        assert!(w.linear().norm() < 1e-12);
        assert!((w.angular() - g.surface.moment).abs() < 1e-12);
    }

    #[test]
    fn translating_with_an_offset_finger_needs_a_moment_at_the_com() {
        // Finger 20 mm above the COM, object slides +x: the friction force acts
        // at the finger, so the balancing force at the finger (+x, above the
        // COM) turns the object clockwise: negative moment at the COM.
        let g = grasp(Vec2::new(0.0, 0.02));
        let w = g.friction_wrench(Twist::new(1.0, 0.0, 0.0)).expect("sliding");
        assert!((w.0 - Vec3::new(g.surface.force, 0.0, -0.02 * g.surface.force)).norm() < 1e-12);
    }

    #[test]
    fn lifting_needs_friction_plus_weight() {
        let g = grasp(Vec2::zeros());
        let w = g.required_wrench(Twist::new(0.0, 1.0, 0.0)).expect("sliding");
        assert!((w.0.y - (g.surface.force + 0.113 * 9.81)).abs() < 1e-12);
    }

    #[test]
    fn min_grip_to_hold_is_where_gravity_meets_the_surface() {
        // At the COM: 2 μ N = m g.
        let g = grasp(Vec2::zeros());
        let expect = 0.113 * 9.81 / (2.0 * 0.5);
        assert!((g.min_grip_to_hold() - expect).abs() < 1e-12);
        assert!(g.holds());
        assert!(!g.with_grip(expect * 0.99).holds());
        assert!(g.with_grip(expect * 1.01).holds());
        // Off the COM the weight also twists the patch: more grip needed.
        assert!(grasp(Vec2::new(0.02, 0.0)).min_grip_to_hold() > expect);
    }
}
