//! Planar twists and wrenches, and the two planar products the mechanics use.
//!
//! Both are 3-vectors `(x, z, rotation)` in SI. They are distinct types because
//! adding a twist to a wrench, or feeding one where the other is expected, is a
//! unit bug the compiler should catch (DESIGN §2).

use crate::units;
use nalgebra::{Vector2, Vector3};
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// A 2-vector in the `(x, z)` plane (m, or a unit direction).
pub type Vec2 = Vector2<f64>;
/// A raw 3-vector; [`Twist`] and [`Wrench`] wrap it with a meaning.
pub type Vec3 = Vector3<f64>;

/// `perp(a) = (−a_z, a_x)`: `a` turned a quarter counter-clockwise (DESIGN §2).
#[inline]
pub fn perp(a: Vec2) -> Vec2 {
    Vec2::new(-a.y, a.x)
}

/// Planar cross product `a_x b_z − a_z b_x`: the moment of force `b` applied
/// at offset `a` (DESIGN §2).
#[inline]
pub fn cross2(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Velocity of the object **relative to the gripper**: the linear part is the
/// velocity of the centre of mass, and all three components lie along the
/// **object's own axes** (DESIGN §2).
///
/// Units: SI inside, `(v_x, v_z, ω)` in **m/s, m/s, rad/s**, `ω`
/// counter-clockwise from `+x` toward `+z`. The paper's display units
/// (mm/s, mm/s, deg/s) are one call away: [`Twist::from_mm_deg`] and
/// [`Twist::to_mm_deg`]. Whether a twist sticks depends on its direction
/// only, so the speed is free.
///
/// ```
/// use motioncone_core::Twist;
///
/// // 10 mm/s to the right while turning 5°/s counter-clockwise.
/// let v = Twist::from_mm_deg(10.0, 0.0, 5.0);
/// assert!((v.linear().x - 0.010).abs() < 1e-15); // m/s inside
/// assert!((v.angular() - 5f64.to_radians()).abs() < 1e-15); // rad/s inside
/// let [vx, _, w] = v.to_mm_deg();
/// assert!((vx - 10.0).abs() < 1e-12 && (w - 5.0).abs() < 1e-12);
///
/// // Debug names the components and their units.
/// assert_eq!(
///     format!("{:?}", Twist::new(0.01, 0.0, 0.5)),
///     "Twist { vx: 0.01, vz: 0.0, w: 0.5 } (m/s, m/s, rad/s)"
/// );
/// ```
#[derive(Clone, Copy, PartialEq, Default)]
pub struct Twist(pub Vec3);

/// A force and a moment on the object: the force along the **object's
/// axes**, the moment taken **about the COM** (DESIGN §2). Twists and
/// wrenches are distinct types because mixing them is a unit bug.
///
/// Units: SI inside, `(f_x, f_z, m)` in **N, N, N·m**, `m` positive
/// counter-clockwise (`m = d × f`, DESIGN §2). [`Wrench::from_n_nmm`] and
/// [`Wrench::to_n_nmm`] convert from and to the JSON's N, N, N·mm.
///
/// ```
/// use motioncone_core::Wrench;
/// use motioncone_core::spatial::Vec2;
///
/// // 2 N upward applied 25 mm right of the COM turns the object
/// // counter-clockwise: moment +0.05 N·m, i.e. +50 N·mm.
/// let w = Wrench::from_force_at(Vec2::new(0.0, 2.0), Vec2::new(0.025, 0.0));
/// assert!((w.angular() - 0.05).abs() < 1e-15);
/// assert!((w.to_n_nmm()[2] - 50.0).abs() < 1e-12);
/// assert_eq!(
///     format!("{:.2?}", w),
///     "Wrench { fx: 0.00, fz: 2.00, m: 0.05 } (N, N, N·m)"
/// );
/// ```
#[derive(Clone, Copy, PartialEq, Default)]
pub struct Wrench(pub Vec3);

// Debug by hand: the derived one would print nalgebra's raw column matrix,
// with neither the component names nor the units. The formatter's flags
// (precision, `#`) reach the components through `debug_struct`.
impl fmt::Debug for Twist {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Twist")
            .field("vx", &self.0.x)
            .field("vz", &self.0.y)
            .field("w", &self.0.z)
            .finish()?;
        f.write_str(" (m/s, m/s, rad/s)")
    }
}

impl fmt::Debug for Wrench {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Wrench")
            .field("fx", &self.0.x)
            .field("fz", &self.0.y)
            .field("m", &self.0.z)
            .finish()?;
        f.write_str(" (N, N, N·m)")
    }
}

macro_rules! planar_vector {
    ($t:ident) => {
        impl $t {
            /// From components in SI.
            #[inline]
            pub const fn new(x: f64, z: f64, rot: f64) -> Self {
                Self(Vec3::new(x, z, rot))
            }
            /// The linear part `(x, z)`.
            #[inline]
            pub fn linear(&self) -> Vec2 {
                Vec2::new(self.0.x, self.0.y)
            }
            /// The rotational part (ω or moment).
            #[inline]
            pub fn angular(&self) -> f64 {
                self.0.z
            }
            /// Euclidean norm of the raw SI components.
            #[inline]
            pub fn norm(&self) -> f64 {
                self.0.norm()
            }
            /// Scaled to unit SI norm; `None` for the zero vector or non-finite input.
            pub fn normalized(&self) -> Option<Self> {
                let n = self.0.norm();
                (n.is_finite() && n > 0.0).then(|| Self(self.0 / n))
            }
            /// True when every component is finite.
            pub fn is_finite(&self) -> bool {
                self.0.iter().all(|c| c.is_finite())
            }
        }
        impl Add for $t {
            type Output = Self;
            #[inline]
            fn add(self, o: Self) -> Self {
                Self(self.0 + o.0)
            }
        }
        impl Sub for $t {
            type Output = Self;
            #[inline]
            fn sub(self, o: Self) -> Self {
                Self(self.0 - o.0)
            }
        }
        impl Neg for $t {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                Self(-self.0)
            }
        }
        impl Mul<f64> for $t {
            type Output = Self;
            #[inline]
            fn mul(self, s: f64) -> Self {
                Self(self.0 * s)
            }
        }
    };
}
planar_vector!(Twist);
planar_vector!(Wrench);

impl Twist {
    /// From the paper's display units: `vx_mm_s`, `vz_mm_s` in mm/s and
    /// `w_deg_s` in deg/s (DESIGN §2); stored in SI.
    pub fn from_mm_deg(vx_mm_s: f64, vz_mm_s: f64, w_deg_s: f64) -> Self {
        units::twist_from_display([vx_mm_s, vz_mm_s, w_deg_s])
    }

    /// In the paper's display units: `[v_x, v_z]` in mm/s, `ω` in deg/s.
    pub fn to_mm_deg(&self) -> [f64; 3] {
        units::twist_to_display(*self)
    }
}

impl Wrench {
    /// From the units of the JSON documents: forces in N, the moment
    /// `m_n_mm` in N·mm (DESIGN §2); stored in SI (N·m).
    pub fn from_n_nmm(fx_n: f64, fz_n: f64, m_n_mm: f64) -> Self {
        units::wrench_from_display([fx_n, fz_n, m_n_mm])
    }

    /// In the units of the JSON documents: `[f_x, f_z]` in N, `m` in N·mm.
    pub fn to_n_nmm(&self) -> [f64; 3] {
        units::wrench_to_display(*self)
    }

    /// The wrench at the COM of force `f` applied at offset `arm` from the COM:
    /// moment `arm × f` (DESIGN §2).
    #[inline]
    pub fn from_force_at(f: Vec2, arm: Vec2) -> Self {
        Self::new(f.x, f.y, cross2(arm, f))
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point here
mod tests {
    use super::*;

    #[test]
    fn moment_follows_the_design_sign() {
        // A rightward push above the COM turns the object clockwise (negative θ).
        let w = Wrench::from_force_at(Vec2::new(1.0, 0.0), Vec2::new(0.0, 0.5));
        assert_eq!(w.angular(), -0.5);
        // An upward push right of the COM turns it counter-clockwise.
        let w = Wrench::from_force_at(Vec2::new(0.0, 2.0), Vec2::new(0.25, 0.0));
        assert_eq!(w.angular(), 0.5);
    }

    #[test]
    fn perp_is_a_quarter_turn_counter_clockwise() {
        assert_eq!(perp(Vec2::new(1.0, 0.0)), Vec2::new(0.0, 1.0));
        assert_eq!(perp(Vec2::new(0.0, 1.0)), Vec2::new(-1.0, 0.0));
    }

    #[test]
    fn debug_names_components_and_units() {
        // Not nalgebra's column matrix: named components, SI units spelled out.
        let v = Twist::new(0.01, -0.002, 0.5);
        assert_eq!(
            format!("{v:?}"),
            "Twist { vx: 0.01, vz: -0.002, w: 0.5 } (m/s, m/s, rad/s)"
        );
        let w = Wrench::new(1.5, 0.0, -0.25);
        assert_eq!(
            format!("{w:?}"),
            "Wrench { fx: 1.5, fz: 0.0, m: -0.25 } (N, N, N·m)"
        );
        // The precision reaches the components.
        assert_eq!(
            format!("{:.3?}", Twist::new(1.0, 2.0, 3.0)),
            "Twist { vx: 1.000, vz: 2.000, w: 3.000 } (m/s, m/s, rad/s)"
        );
        // Types holding twists print them the same way.
        assert_eq!(
            format!("{:?}", Some(Twist::default())),
            "Some(Twist { vx: 0.0, vz: 0.0, w: 0.0 } (m/s, m/s, rad/s))"
        );
    }

    #[test]
    fn display_unit_constructors_round_trip() {
        let v = Twist::from_mm_deg(12.0, -3.5, 45.0);
        assert!((v.0.x - 0.012).abs() < 1e-15 && (v.0.y + 0.0035).abs() < 1e-15);
        assert!((v.0.z - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
        let back = v.to_mm_deg();
        for (b, e) in back.iter().zip([12.0, -3.5, 45.0]) {
            assert!((b - e).abs() < 1e-12);
        }
        let w = Wrench::from_n_nmm(1.0, -2.0, 30.0);
        assert_eq!(w.0.x, 1.0);
        assert!((w.0.z - 0.03).abs() < 1e-15);
        assert!((w.to_n_nmm()[2] - 30.0).abs() < 1e-12);
    }

    #[test]
    fn normalized_refuses_zero_and_nan() {
        assert!(Twist::new(0.0, 0.0, 0.0).normalized().is_none());
        assert!(Twist::new(f64::NAN, 0.0, 1.0).normalized().is_none());
        let t = Twist::new(3.0, 4.0, 0.0).normalized();
        assert_eq!(t, Some(Twist::new(0.6, 0.8, 0.0)));
    }
}
