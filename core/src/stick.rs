//! The exact stick test and the grip-force interval of a twist, DESIGN §3.4
//! and §3.5 (the paper's Theorem 1).

use crate::friction_cone::FrictionCone;
use crate::grasp::Grasp;
use crate::spatial::Twist;

/// Margin below which a push counts as slipping. The margin is a cosine, so
/// this admits rays exactly on the boundary up to rounding and nothing else.
pub const STICK_TOL: f64 = 1e-9;

/// Signed margin of the exact stick test for twist `v`: how far inside `W_p`
/// the required pusher wrench `w_push(v)` lies (`≥ 0` sticks). `-1` for a zero
/// or non-finite twist. Depends only on the direction of `v`.
#[inline]
pub fn stick_margin(grasp: &Grasp, pusher: &FrictionCone, v: Twist) -> f64 {
    match grasp.required_wrench(v) {
        Some(w) => pusher.margin(w),
        None => -1.0,
    }
}

/// The exact stick test (DESIGN §3.4): does the pusher stick while the
/// object moves with twist `v`?
#[inline]
pub fn sticks(grasp: &Grasp, pusher: &FrictionCone, v: Twist) -> bool {
    stick_margin(grasp, pusher, v) >= -STICK_TOL
}

/// The grip forces `N` (per finger, N) for which a twist sticks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GripInterval {
    /// Smallest grip force (N), `≥ 0`.
    pub min: f64,
    /// Largest grip force (N); `None` when unbounded.
    pub max: Option<f64>,
}

/// The interval of grip forces that make `v` stick (DESIGN §3.5):
/// `w_push(N) = N·JᵀŴ₁(v) − w_g` is affine in `N`, and each facet of `W_p`
/// bounds `N` on one side. `None` when no grip force works.
pub fn grip_interval(grasp: &Grasp, pusher: &FrictionCone, v: Twist) -> Option<GripInterval> {
    let a = grasp.friction_wrench(v)?.0 / grasp.grip;
    let wg = grasp.gravity.0;
    let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
    // Each facet: n·(N a − w_g) ≥ 0  ⇔  N (n·a) ≥ n·w_g.
    let mut bound = |na: f64, nw: f64| {
        let scale = na.abs().max(nw.abs());
        if na.abs() <= 1e-12 * scale || scale == 0.0 {
            // Independent of N: holds for every N or for none.
            if nw > 1e-12 * scale {
                hi = -1.0;
            }
        } else if na > 0.0 {
            lo = lo.max(nw / na);
        } else {
            hi = hi.min(nw / na);
        }
    };
    let hull = pusher.hull();
    for n in hull.normals() {
        bound(n.dot(&a), n.dot(&wg));
    }
    if hull.is_wedge() {
        // A point pusher: the wrench must also lie in the wedge's plane,
        // which pins N to one value (or leaves it free if gravity is in-plane).
        // `a` counts as in the plane when it is within the stick test's
        // own tolerance of it (a cosine, `STICK_TOL`): without gravity
        // `p·w_g = 0` and rounding alone must not pin `N` to 0.
        let p = hull.plane();
        let (pa, pw) = (p.dot(&a), p.dot(&wg));
        if pa.abs() > STICK_TOL * a.norm() {
            let n = pw / pa;
            lo = lo.max(n);
            hi = hi.min(n);
        } else if pw.abs() > STICK_TOL * wg.norm() {
            return None;
        }
    }
    // N = 0 removes friction and gravity alike (w_push = −w_g); a real grip is positive.
    if !(lo <= hi && hi > 0.0 && lo.is_finite()) {
        return None;
    }
    // A solid cone pins N to one value only where w_push passes through the
    // apex (no pusher force at all): the object then hangs in the fingers,
    // which is not a push. Only a finite `hi` can pin it: without gravity
    // every sticking twist has `[0, ∞)`, and `∞ − 0 ≤ 1e-12 · ∞` must not
    // count as a single grip (issue 20).
    if !hull.is_wedge() && hi.is_finite() && hi - lo <= 1e-12 * hi {
        let w = a * lo - wg;
        if w.norm() <= 1e-9 * (a.norm() * lo + wg.norm()) {
            return None;
        }
    }
    Some(GripInterval {
        min: lo,
        max: hi.is_finite().then_some(hi),
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact values are the point here
mod tests {
    use super::*;
    use crate::friction_cone::PusherShape;
    use crate::grasp::ContactJacobian;
    use crate::limit_surface::LimitSurface;
    use crate::spatial::{Vec2, Wrench};

    const MASS: f64 = 0.202;
    const G: f64 = 9.81;

    fn grasp(grip: f64) -> Grasp {
        Grasp {
            surface: LimitSurface::from_contact(2, 0.5, grip, 0.005, 0.6),
            jacobian: ContactJacobian { d: Vec2::zeros() },
            gravity: Wrench::new(0.0, -MASS * G, 0.0),
            grip,
        }
    }

    fn bottom() -> FrictionCone {
        FrictionCone::new(
            PusherShape::Line(Vec2::new(-0.03, -0.0125), Vec2::new(0.03, -0.0125)),
            Vec2::new(0.0, 1.0),
            0.8,
            Vec2::zeros(),
        )
        .unwrap()
    }

    #[test]
    fn lifting_on_the_bottom_pusher_always_sticks() {
        let up = Twist::new(0.0, 1.0, 0.0);
        for grip in [2.0, 20.0, 200.0] {
            assert!(sticks(&grasp(grip), &bottom(), up));
        }
        let i = grip_interval(&grasp(20.0), &bottom(), up).unwrap();
        assert_eq!(i.min, 0.0);
        assert_eq!(i.max, None);
    }

    #[test]
    fn lowering_onto_the_bottom_pusher_sticks_only_below_the_weight() {
        // Moving down relative to the fingers while resting on the pusher: the
        // pusher must push up with m g − 2 μ N, so it sticks iff 2 μ N < m g.
        let down = Twist::new(0.0, -1.0, 0.0);
        let limit = MASS * G / (2.0 * 0.5);
        assert!(sticks(&grasp(limit * 0.99), &bottom(), down));
        assert!(!sticks(&grasp(limit * 1.01), &bottom(), down));
        let i = grip_interval(&grasp(10.0), &bottom(), down).unwrap();
        assert_eq!(i.min, 0.0);
        assert!((i.max.unwrap() - limit).abs() < 1e-12);
    }

    #[test]
    fn without_gravity_a_sticking_twist_sticks_at_every_grip() {
        // The rect-validation case of issue 20 with g = 0: 10 mm/s right
        // against a left pusher.
        let left = FrictionCone::new(
            PusherShape::Line(Vec2::new(-0.04, -0.012), Vec2::new(-0.04, 0.012)),
            Vec2::new(1.0, 0.0),
            0.8,
            Vec2::zeros(),
        )
        .unwrap();
        let g = Grasp {
            gravity: Wrench::default(),
            ..grasp(45.0)
        };
        let v = Twist::new(0.01, 0.0, 0.0);
        assert!(sticks(&g, &left, v));
        let i = grip_interval(&g, &left, v).unwrap();
        assert_eq!(i.min, 0.0);
        assert_eq!(i.max, None);
        // A point pusher under the COM, lifting straight up: in its plane.
        let under = FrictionCone::new(
            PusherShape::Point(Vec2::new(0.0, -0.0125)),
            Vec2::new(0.0, 1.0),
            0.8,
            Vec2::zeros(),
        )
        .unwrap();
        let up = Twist::new(0.0, 0.01, 0.0);
        assert!(sticks(&g, &under, up));
        assert_eq!(grip_interval(&g, &under, up).unwrap().max, None);
    }

    #[test]
    fn pulling_away_never_sticks() {
        let v = Twist::new(0.0, -1.0, 0.0);
        let g = Grasp {
            gravity: Wrench::default(),
            ..grasp(10.0)
        };
        assert!(!sticks(&g, &bottom(), v));
        assert!(grip_interval(&g, &bottom(), v).is_none());
        assert!(!sticks(&g, &bottom(), Twist::default()));
    }
}
