//! The wrench set `W̃_c` and the rays of the motion cone, DESIGN §3.5.
//!
//! For a unit pusher wrench direction `e`, the pusher magnitude `k > 0` that
//! puts `W = J⁻ᵀ (k e + w_g)` on the limit surface solves
//! `α k² + β k + γ = 0`. `W` is a point of the wrench set and `J⁻¹ H⁻¹ W` the
//! twist of that ray. Every cone in the crate — polyhedral edges, curved faces,
//! the refined cone — is built from [`WrenchSet::ray`].

use crate::grasp::Grasp;
use crate::spatial::{Twist, Vec3, Wrench};

/// The intersection of the limit surface with the shifted pusher cone, as a
/// map from pusher wrench directions to support wrenches and twists
/// (DESIGN §3.5).
///
/// Frames and units: pusher wrench directions `e` at the **COM** (N, N, N·m,
/// any scale); each [`Ray`]'s support wrench at the **contact** (N, N, N·m),
/// its pusher magnitude `k` in N and its twist at the COM, in object axes,
/// relative to the gripper (unit SI norm: m/s, m/s, rad/s).
///
/// ```
/// use motioncone_core::{Scenario, WrenchSet};
///
/// let scenario = Scenario::from_toml(
///     include_str!("../../assets/scenarios/rect-validation.toml"),
///     "rect-validation.toml",
/// )?;
/// let grasp = scenario.grasp_at(&scenario.task.start, scenario.grasp.force);
/// let set = WrenchSet::new(&grasp).ok_or("the grasp does not hold")?;
///
/// // Each generator of the left pusher maps to one ray: the pusher force
/// // that, with gravity, puts the support wrench on the limit surface.
/// let left = &scenario.pusher("left").ok_or("no left pusher")?.friction_cone;
/// for &e in left.generators() {
///     let ray = set.ray(e).ok_or("a zero direction")?;
///     assert!(ray.k > 0.0);
///     assert!((grasp.surface.level(ray.support) - 1.0).abs() < 1e-9);
///     assert!((ray.twist.norm() - 1.0).abs() < 1e-12);
/// }
///
/// // Below the grip that holds the object against its weight there is none.
/// assert!(WrenchSet::new(&grasp.with_grip(0.5 * grasp.min_grip_to_hold())).is_none());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WrenchSet {
    grasp: Grasp,
    /// `b = J⁻ᵀ w_g`.
    b: Vec3,
    /// `H⁻¹` (diagonal).
    h_inv: Vec3,
    /// `γ = bᵀ H⁻¹ b − 1 < 0`.
    gamma: f64,
}

/// One ray of the cone: pusher wrench `k e`, support wrench `W`, twist `v`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Pusher force magnitude `k` (N) for the unit direction `e`.
    pub k: f64,
    /// Support wrench on the limit surface, contact frame (N, N, N·m).
    pub support: Wrench,
    /// Twist direction at the COM, unit SI norm.
    pub twist: Twist,
}

impl WrenchSet {
    /// The wrench set of `grasp`; `None` when the support does not hold the
    /// object against its weight (`γ ≥ 0`): then there is no cone at all.
    pub fn new(grasp: &Grasp) -> Option<Self> {
        let b = grasp.jacobian.wrench_at_contact(grasp.gravity).0;
        let h_inv = grasp.surface.h_inv();
        let gamma = b.component_mul(&b).dot(&h_inv) - 1.0;
        (gamma < 0.0 && h_inv.iter().all(|x| x.is_finite())).then_some(Self {
            grasp: *grasp,
            b,
            h_inv,
            gamma,
        })
    }

    /// The grasp this set was built from.
    pub fn grasp(&self) -> &Grasp {
        &self.grasp
    }

    /// The ray for pusher wrench direction `e` (any positive scale). `None`
    /// only for a zero or non-finite `e`.
    #[inline]
    pub fn ray(&self, e: Wrench) -> Option<Ray> {
        let e = e.normalized()?;
        let j = &self.grasp.jacobian;
        let u = j.wrench_at_contact(e).0;
        let hu = u.component_mul(&self.h_inv);
        let alpha = u.dot(&hu);
        let beta = 2.0 * hu.dot(&self.b);
        // γ < 0 < α, so the discriminant is positive and exactly one root is
        // positive. The form 2γ / (−β − √Δ) avoids cancellation when β > 0.
        let disc = (beta * beta - 4.0 * alpha * self.gamma).sqrt();
        let k = if beta > 0.0 {
            2.0 * self.gamma / (-beta - disc)
        } else {
            (-beta + disc) / (2.0 * alpha)
        };
        let support = Wrench(u * k + self.b);
        let vc = self.grasp.surface.twist_of(support);
        let twist = j.twist_at_com(vc).normalized()?;
        Some(Ray { k, support, twist })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::ContactJacobian;
    use crate::limit_surface::LimitSurface;
    use crate::spatial::Vec2;

    fn grasp(grip: f64) -> Grasp {
        Grasp {
            surface: LimitSurface::from_contact(2, 0.5, grip, 0.005, 0.6),
            jacobian: ContactJacobian {
                d: Vec2::new(0.01, -0.004),
            },
            gravity: Wrench::new(0.0, -0.113 * 9.81, 0.0),
            grip,
        }
    }

    #[test]
    fn rays_sit_on_the_limit_surface_and_balance() {
        let g = grasp(20.0);
        let set = WrenchSet::new(&g).expect("holds");
        for e in [
            Wrench::new(1.0, 0.2, 0.003),
            Wrench::new(0.0, 1.0, -0.01),
            Wrench::new(-0.3, 0.5, 0.0),
        ] {
            let r = set.ray(e).expect("ray");
            assert!(r.k > 0.0);
            assert!((g.surface.level(r.support) - 1.0).abs() < 1e-12);
            // The twist of the ray needs exactly k ê from the pusher.
            let need = g.required_wrench(r.twist).expect("moving");
            let e_hat = e.normalized().expect("nonzero");
            assert!((need.0 - e_hat.0 * r.k).norm() < 1e-9 * r.k.max(1.0));
        }
    }

    #[test]
    fn no_wrench_set_when_the_grasp_slips() {
        let g = grasp(20.0);
        let n = g.min_grip_to_hold();
        assert!(WrenchSet::new(&g.with_grip(n * 0.999)).is_none());
        assert!(WrenchSet::new(&g.with_grip(n * 1.001)).is_some());
    }
}
