//! The ellipsoidal limit surface of the grasp (or table) contact, DESIGN §3.1.
//!
//! `H = diag(a_f², a_f², a_m²)` with `a_f = n_f μ_c N` and `a_m = a_f r c`.
//! Everything here is in the *contact* frame (at the finger centre); the
//! mapping to the COM is [`crate::grasp::ContactJacobian`].

use crate::spatial::{Twist, Vec3, Wrench};

/// The ellipsoid `Wᵀ H⁻¹ W = 1` of friction wrenches a contact can supply
/// (DESIGN §3.1).
///
/// Frame and units: wrenches and twists here are taken **at the contact**
/// (the finger centre, or the table's pressure disc), not at the COM; forces
/// in N, moments in N·m, twists in m/s and rad/s. [`ContactJacobian`]
/// moves them to the COM.
///
/// [`ContactJacobian`]: crate::grasp::ContactJacobian
///
/// ```
/// use motioncone_core::{LimitSurface, Twist, Wrench};
///
/// // Two fingers, μ_c = 0.5, 45 N each, patches of 5 mm radius, c = 0.6.
/// let ls = LimitSurface::from_contact(2, 0.5, 45.0, 0.005, 0.6);
/// assert!((ls.force - 45.0).abs() < 1e-12); // a_f = n_f μ_c N (N)
/// assert!((ls.moment - 0.135).abs() < 1e-12); // a_m = a_f r c (N·m)
///
/// // A 20 N load is held without sliding; 50 N is more than friction gives.
/// assert!(ls.level(Wrench::new(20.0, 0.0, 0.0)) < 1.0);
/// assert!(ls.level(Wrench::new(50.0, 0.0, 0.0)) > 1.0);
///
/// // While the contact slides, friction lies on the surface, and the sliding
/// // twist is the surface's normal there (maximum dissipation).
/// let vc = Twist::new(0.01, 0.0, 0.2);
/// let w = ls.resisted_wrench(vc).ok_or("a zero twist")?;
/// assert!((ls.level(w) - 1.0).abs() < 1e-12);
/// let normal = ls.twist_of(w).normalized().ok_or("zero")?;
/// assert!((normal.0 - vc.normalized().ok_or("zero")?.0).norm() < 1e-12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitSurface {
    /// Force semi-axis `a_f = n_f μ_c N` (N).
    pub force: f64,
    /// Moment semi-axis `a_m = a_f r c` (N·m).
    pub moment: f64,
}

impl LimitSurface {
    /// The limit surface of `fingers` patches of radius `radius` (m), each
    /// pressed with `grip` (N) at coefficient `friction`, integration constant
    /// `c` (DESIGN §3.1).
    pub fn from_contact(fingers: u32, friction: f64, grip: f64, radius: f64, c: f64) -> Self {
        let force = f64::from(fingers) * friction * grip;
        Self {
            force,
            moment: force * radius * c,
        }
    }

    /// Diagonal of `H`.
    #[inline]
    pub fn h(&self) -> Vec3 {
        Vec3::new(
            self.force * self.force,
            self.force * self.force,
            self.moment * self.moment,
        )
    }

    /// Diagonal of `H⁻¹`.
    #[inline]
    pub fn h_inv(&self) -> Vec3 {
        self.h().map(|x| 1.0 / x)
    }

    /// `Wᵀ H⁻¹ W`: below 1 the contact holds `W` without sliding, 1 on the surface.
    #[inline]
    pub fn level(&self, w: Wrench) -> f64 {
        w.0.component_mul(&w.0).dot(&self.h_inv())
    }

    /// The friction wrench the contact exerts *against* a sliding contact twist
    /// is `−H v_c / sqrt(v_cᵀ H v_c)`; this returns the positive part
    /// `H v_c / sqrt(v_cᵀ H v_c)` (on the surface, normal ∝ `v_c`), which is the
    /// wrench the rest of the system must supply to keep the slide going.
    /// `None` when `v_c` is zero (the contact does not slide).
    #[inline]
    pub fn resisted_wrench(&self, v_c: Twist) -> Option<Wrench> {
        let hv = v_c.0.component_mul(&self.h());
        let s = v_c.0.dot(&hv);
        (s > 0.0 && s.is_finite()).then(|| Wrench(hv / s.sqrt()))
    }

    /// The contact twist direction `H⁻¹ W` for a wrench on the surface: by
    /// maximum dissipation the twist is the surface normal there.
    #[inline]
    pub fn twist_of(&self, w: Wrench) -> Twist {
        Twist(w.0.component_mul(&self.h_inv()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ls() -> LimitSurface {
        LimitSurface::from_contact(2, 0.5, 10.0, 0.005, 0.6)
    }

    #[test]
    fn axes_follow_the_design() {
        let l = ls();
        assert!((l.force - 10.0).abs() < 1e-12);
        assert!((l.moment - 10.0 * 0.003).abs() < 1e-15);
    }

    #[test]
    fn resisted_wrench_lies_on_the_surface_and_maps_back_to_its_twist() {
        let l = ls();
        let v = Twist::new(0.01, -0.02, 0.7);
        let w = l.resisted_wrench(v).expect("sliding");
        assert!((l.level(w) - 1.0).abs() < 1e-12);
        let back = l.twist_of(w).normalized().expect("nonzero");
        let v_hat = v.normalized().expect("nonzero");
        assert!((back.0 - v_hat.0).norm() < 1e-12);
    }

    #[test]
    fn pure_translation_meets_pure_force_and_spin_meets_pure_moment() {
        let l = ls();
        let w = l.resisted_wrench(Twist::new(1.0, 0.0, 0.0)).expect("sliding");
        assert!((w.0 - Vec3::new(l.force, 0.0, 0.0)).norm() < 1e-12);
        let w = l.resisted_wrench(Twist::new(0.0, 0.0, -2.0)).expect("sliding");
        assert!((w.0 - Vec3::new(0.0, 0.0, -l.moment)).norm() < 1e-12);
        assert!(l.resisted_wrench(Twist::default()).is_none());
    }
}
