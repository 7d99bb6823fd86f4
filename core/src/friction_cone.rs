//! Pushers and their generalized friction cones, DESIGN §3.2.
//!
//! A point pusher contributes the two edges of its Coulomb cone; a line pusher
//! is modelled by its two end points, four generators. Each edge force `f`
//! applied at `p` becomes the COM wrench `(f, (p − com) × f)`. The cone `W_p` is
//! their conic hull, whose facets are computed once per pusher.

use crate::cone_hull::{ConeHull, HullError};
use crate::spatial::{Vec2, Wrench, perp};

/// Where a pusher touches the object, in object coordinates (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PusherShape {
    /// A single contact point.
    Point(Vec2),
    /// A flat contact from `a` to `b`, modelled by its two end points.
    Line(Vec2, Vec2),
}

/// The generalized friction cone `W_p` of one pusher: the wrenches it can
/// apply while its contact sticks (DESIGN §3.2).
///
/// Frame and units: wrenches at the object's **COM**, along the **object's
/// axes**, in N, N, N·m; the pusher's geometry in object coordinates (m).
/// Only directions matter (it is a cone), so the generators have unit force.
///
/// ```
/// use motioncone_core::{FrictionCone, PusherShape, Wrench};
/// use motioncone_core::spatial::Vec2;
///
/// // The rectangle's left pusher: a line on the face x = -40 mm from
/// // z = -12 to +12 mm, pushing +x, rubber on Delrin (μ_p = 0.8).
/// let left = FrictionCone::new(
///     PusherShape::Line(Vec2::new(-0.040, -0.012), Vec2::new(-0.040, 0.012)),
///     Vec2::new(1.0, 0.0),
///     0.8,
///     Vec2::zeros(), // the COM, object coordinates (m)
/// )?;
/// assert_eq!(left.generators().len(), 4); // a+, a−, b+, b−
/// // It can push straight along its normal, through the COM ...
/// assert!(left.margin(Wrench::new(1.0, 0.0, 0.0)) > 0.0);
/// // ... but it cannot pull, nor push sideways beyond its friction.
/// assert!(left.margin(Wrench::new(-1.0, 0.0, 0.0)) < 0.0);
/// assert!(left.margin(Wrench::new(1.0, 0.9, 0.0)) < 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionCone {
    hull: ConeHull,
    generators: [Wrench; 4],
    n: usize,
}

impl FrictionCone {
    /// The cone of a pusher of `shape` pushing along unit inward `normal` with
    /// Coulomb coefficient `friction`, for an object whose COM is at `com`.
    pub fn new(shape: PusherShape, normal: Vec2, friction: f64, com: Vec2) -> Result<Self, HullError> {
        let n_hat = normal.try_normalize(0.0).ok_or(HullError::BadRays)?;
        if !(friction.is_finite() && friction >= 0.0) {
            return Err(HullError::BadRays);
        }
        let t = perp(n_hat);
        let edges = [n_hat + t * friction, n_hat - t * friction].map(|f| f.normalize());
        let mut generators = [Wrench::default(); 4];
        let points: &[Vec2] = match &shape {
            PusherShape::Point(p) => std::slice::from_ref(p),
            PusherShape::Line(a, b) => &[*a, *b],
        };
        let mut n = 0;
        for p in points {
            for f in edges {
                generators[n] = Wrench::from_force_at(f, p - com);
                n += 1;
            }
        }
        // A frictionless pusher repeats each edge; the hull copes (it keeps a
        // planar wedge), so no special case here.
        let rays = generators.map(|g| g.0);
        let hull = ConeHull::new(&rays[..n])?;
        // Coulomb forces all press along the normal, so W_p is pointed; the
        // curved faces and the refined cone rely on its facets forming a cycle.
        if !(hull.is_pointed() || hull.is_wedge()) {
            return Err(HullError::NotPointed);
        }
        Ok(Self { hull, generators, n })
    }

    /// Unit-force wrench generators `(f_x, f_z, m)` in N, N, N·m. For a line
    /// pusher: `a+`, `a−`, `b+`, `b−` (± the side of the normal the tangential
    /// friction leans to).
    pub fn generators(&self) -> &[Wrench] {
        &self.generators[..self.n]
    }

    /// The hull (facets, normals, membership).
    pub fn hull(&self) -> &ConeHull {
        &self.hull
    }

    /// Facets of `W_p` as generator-index pairs, in cyclic order.
    pub fn facets(&self) -> &[(usize, usize)] {
        self.hull.facets()
    }

    /// Signed membership margin of wrench `w` (`≥ 0` inside), scale-free.
    #[inline]
    pub fn margin(&self, w: Wrench) -> f64 {
        self.hull.margin(&w.0)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn line_pusher_generators_have_the_design_moments() {
        // Left face of a 80 mm wide box, from z = -12 to +12 mm, pushing +x.
        let cone = FrictionCone::new(
            PusherShape::Line(Vec2::new(-0.04, -0.012), Vec2::new(-0.04, 0.012)),
            Vec2::new(1.0, 0.0),
            0.5,
            Vec2::zeros(),
        )
        .unwrap();
        let g = cone.generators();
        assert_eq!(g.len(), 4);
        let s = (1.0f64 + 0.25).sqrt();
        // a+ : force (1, 0.5)/s at (-0.04, -0.012): m = dx fz - dz fx.
        let expect = (-0.04 * 0.5 - (-0.012) * 1.0) / s;
        assert!((g[0].angular() - expect).abs() < 1e-15);
        assert!((g[0].linear() - Vec2::new(1.0, 0.5) / s).norm() < 1e-15);
        // b- : force (1, -0.5)/s at (-0.04, 0.012).
        let expect = (-0.04 * -0.5 - 0.012 * 1.0) / s;
        assert!((g[3].angular() - expect).abs() < 1e-15);
        assert_eq!(cone.facets().len(), 4);
    }

    #[test]
    fn membership_of_plain_pushes() {
        let cone = FrictionCone::new(
            PusherShape::Line(Vec2::new(-0.04, -0.012), Vec2::new(-0.04, 0.012)),
            Vec2::new(1.0, 0.0),
            0.5,
            Vec2::zeros(),
        )
        .unwrap();
        // Pushing straight through the COM: inside.
        assert!(cone.margin(Wrench::new(1.0, 0.0, 0.0)) > 0.0);
        // Pulling: outside.
        assert!(cone.margin(Wrench::new(-1.0, 0.0, 0.0)) < 0.0);
        // Too much tangential force: outside the Coulomb cone.
        assert!(cone.margin(Wrench::new(1.0, 0.6, 0.04 * 0.6)) < 0.0);
        // A moment the face cannot make (centre of pressure beyond the end).
        assert!(cone.margin(Wrench::new(1.0, 0.0, 0.02)) < 0.0);
    }

    #[test]
    fn point_pusher_is_a_wedge() {
        let cone = FrictionCone::new(
            PusherShape::Point(Vec2::new(-0.3, 0.0)),
            Vec2::new(1.0, 0.0),
            0.45,
            Vec2::zeros(),
        )
        .unwrap();
        assert_eq!(cone.generators().len(), 2);
        assert!(cone.hull().is_wedge());
        assert!(cone.margin(Wrench::new(1.0, 0.0, 0.0)) > -1e-12);
    }

    #[test]
    fn zero_normal_is_refused() {
        let r = FrictionCone::new(
            PusherShape::Point(Vec2::zeros()),
            Vec2::zeros(),
            0.5,
            Vec2::zeros(),
        );
        assert!(r.is_err());
    }
}
