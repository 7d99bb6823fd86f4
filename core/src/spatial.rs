//! Planar twists and wrenches, and the two planar products the mechanics use.
//!
//! Both are 3-vectors `(x, z, rotation)` in SI. They are distinct types because
//! adding a twist to a wrench, or feeding one where the other is expected, is a
//! unit bug the compiler should catch (DESIGN §2).

use nalgebra::{Vector2, Vector3};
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

/// Velocity of the object relative to the gripper, at the COM, in object axes:
/// `(v_x, v_z, ω)` in m/s, m/s, rad/s (DESIGN §2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Twist(pub Vec3);

/// A wrench on the object expressed at the COM in object axes:
/// `(f_x, f_z, m)` in N, N, N·m (DESIGN §2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Wrench(pub Vec3);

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

impl Wrench {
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
    fn normalized_refuses_zero_and_nan() {
        assert!(Twist::new(0.0, 0.0, 0.0).normalized().is_none());
        assert!(Twist::new(f64::NAN, 0.0, 1.0).normalized().is_none());
        let t = Twist::new(3.0, 4.0, 0.0).normalized();
        assert_eq!(t, Some(Twist::new(0.6, 0.8, 0.0)));
    }
}
