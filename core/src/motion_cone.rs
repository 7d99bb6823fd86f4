//! The polyhedral motion cone (the paper's `V̄_obj`, DESIGN §3.5) and the
//! projection of a twist onto it, which the planner's `motionCone_push` uses.
//!
//! Edges are the rays of the pusher's wrench generators through
//! [`WrenchSet::ray`]; the cone is their conic hull. Building one costs four
//! square roots per generator and no allocation.

use crate::cone_hull::{ConeHull, HullError};
use crate::curved::interior_rays;
use crate::friction_cone::FrictionCone;
use crate::spatial::{Twist, Vec3};
use crate::spherical::{FixedRays, SphericalLoop};
use crate::wrench_set::WrenchSet;

/// Why no motion cone exists.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum ConeError {
    /// The support cannot hold the object against its weight.
    #[error("the grasp does not hold the object: it needs at least {min_grip:.3} N of grip")]
    Slips {
        /// The grip force (N) at which it would hold.
        min_grip: f64,
    },
    /// The edge twists do not span a pointed cone.
    #[error("degenerate cone: {0}")]
    Degenerate(#[from] HullError),
}

/// The polyhedral approximation of one pusher's motion cone.
///
/// Its edges are the rays of the pusher's generators and its facets are the
/// planar sectors between the edges of each wrench-cone facet. Usually that
/// is the conic hull of the edges and membership is a few dot products. The
/// nonlinear map can fold it, though (a wide bottom pusher's edges surround
/// the origin, so their conic hull would be all of space); then the sectors
/// still bound the right region and membership uses their spherical loop.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionCone {
    edges: [Twist; 4],
    n: usize,
    facets: [(usize, usize); 4],
    n_facets: usize,
    shape: Shape,
}

/// The closest direction in a cone to a wanted twist.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    /// The twist in the cone closest in direction, with the wanted twist's
    /// magnitude (in the metric of the projection).
    pub twist: Twist,
    /// Cosine of the angle between the wanted and the projected twist, in
    /// the scaled metric; 1 when the wanted twist is inside.
    pub cos_angle: f64,
}

#[derive(Debug, Clone, PartialEq)]
enum Shape {
    /// The conic hull of the edges, whose facets are exactly the sectors.
    Hull(ConeHull),
    /// A folded (non-convex or non-pointed) cone, bounded by its sectors.
    Folded(SphericalLoop<FixedRays>),
}

impl MotionCone {
    /// The polyhedral cone of `pusher` for the grasp behind `set`.
    pub fn polyhedral(set: &WrenchSet, pusher: &FrictionCone) -> Result<Self, ConeError> {
        let mut edges = [Twist::default(); 4];
        let gens = pusher.generators();
        for (edge, g) in edges.iter_mut().zip(gens) {
            *edge = set.ray(*g).ok_or(HullError::BadRays)?.twist;
        }
        let n = gens.len();
        let mut facets = [(0, 0); 4];
        let wp = pusher.facets();
        facets[..wp.len()].copy_from_slice(wp);
        let rays = edges.map(|t| t.0);
        let shape = match ConeHull::new(&rays[..n]) {
            Ok(hull) if hull.is_wedge() || same_facets(hull.facets(), wp) => Shape::Hull(hull),
            _ => {
                let inner = interior_rays(set, pusher).ok_or(HullError::BadRays)?;
                let cycle = [0, 1, 2, 3].map(|k| wp.get(k).map_or_else(Vec3::zeros, |&(i, _)| rays[i]));
                Shape::Folded(SphericalLoop::fixed(&cycle[..wp.len()], inner))
            }
        };
        Ok(Self {
            edges,
            n,
            facets,
            n_facets: wp.len(),
            shape,
        })
    }

    /// Like [`MotionCone::polyhedral`] but builds the wrench set too, and
    /// reports a grasp that slips.
    pub fn for_grasp(grasp: &crate::grasp::Grasp, pusher: &FrictionCone) -> Result<Self, ConeError> {
        let set = WrenchSet::new(grasp).ok_or(ConeError::Slips {
            min_grip: grasp.min_grip_to_hold(),
        })?;
        Self::polyhedral(&set, pusher)
    }

    /// Edge twists (unit SI norm), one per pusher generator, same order.
    pub fn edges(&self) -> &[Twist] {
        &self.edges[..self.n]
    }

    /// Facets as edge-index pairs: the pusher's wrench-cone facets.
    pub fn facets(&self) -> &[(usize, usize)] {
        &self.facets[..self.n_facets]
    }

    /// True when the cone is the conic hull of its edges (convex); false when
    /// the map from wrenches folded it.
    pub fn is_convex(&self) -> bool {
        matches!(self.shape, Shape::Hull(_))
    }

    /// Signed membership margin, scale-free: `≥ 0` inside. For a convex cone
    /// the smallest `n̂·v̂` over its facet planes; for a folded one the sine of
    /// the angle to the nearest sector, signed by membership.
    #[inline]
    pub fn margin(&self, v: Twist) -> f64 {
        match &self.shape {
            Shape::Hull(h) => h.margin(&v.0),
            Shape::Folded(l) => {
                let Some(vh) = v.0.try_normalize(0.0) else {
                    return -1.0;
                };
                let c = self.nearest_on_boundary(vh, Vec3::new(1.0, 1.0, 1.0)).0;
                let s = (1.0 - c * c).max(0.0).sqrt();
                if l.contains(&v.0) { s } else { -s }
            }
        }
    }

    /// True when `v` is inside the polyhedral cone (boundary included, up to
    /// rounding).
    #[inline]
    pub fn contains(&self, v: Twist) -> bool {
        match &self.shape {
            Shape::Hull(h) => h.contains(&v.0, 1e-12),
            Shape::Folded(l) => l.contains(&v.0) || self.margin(v) > -1e-12,
        }
    }

    /// Largest cosine from unit `vs_hat` to the boundary (edges and sectors),
    /// in the metric scaled by `scale`, and the unit boundary direction there.
    fn nearest_on_boundary(&self, vs_hat: Vec3, scale: Vec3) -> (f64, Vec3) {
        let mut best = (f64::NEG_INFINITY, Vec3::zeros());
        let mut consider = |p: Vec3| {
            if let Some(p_hat) = p.try_normalize(1e-300) {
                let c = p_hat.dot(&vs_hat);
                if c > best.0 {
                    best = (c, p_hat);
                }
            }
        };
        let edges: [Vec3; 4] = self.edges.map(|e| e.0.component_mul(&scale));
        for e in &edges[..self.n] {
            consider(*e);
        }
        for &(i, j) in self.facets() {
            let (a, b) = (edges[i], edges[j]);
            let n = a.cross(&b);
            let Some(n_hat) = n.try_normalize(1e-300) else {
                continue;
            };
            let p = vs_hat - n_hat * n_hat.dot(&vs_hat);
            // On the sector iff p is a non-negative combination of a and b.
            if n.dot(&a.cross(&p)) >= 0.0 && n.dot(&p.cross(&b)) >= 0.0 {
                consider(p);
            }
        }
        best
    }

    /// The twist in the cone closest in direction to `v`, measuring angles
    /// with ω scaled by `length` (m), so that mm/s and rad/s compare as the
    /// caller's metric says. Allocation-free: candidates are `v` itself, its
    /// projection on each facet sector (when it lands inside the sector), and
    /// each edge. `None` for a zero or non-finite `v`.
    pub fn project(&self, v: Twist, length: f64) -> Option<Projection> {
        if !(v.is_finite() && v.norm() > 0.0) {
            return None;
        }
        if self.contains(v) {
            return Some(Projection {
                twist: v,
                cos_angle: 1.0,
            });
        }
        let scale = Vec3::new(1.0, 1.0, length);
        let vs = v.0.component_mul(&scale);
        let v_norm = vs.norm();
        let (cos_angle, p_hat) = self.nearest_on_boundary(vs / v_norm, scale);
        Some(Projection {
            twist: Twist(p_hat.component_div(&scale) * v_norm),
            cos_angle,
        })
    }
}

/// Same facets as unordered pairs.
fn same_facets(a: &[(usize, usize)], b: &[(usize, usize)]) -> bool {
    let key = |&(i, j): &(usize, usize)| (i.min(j), i.max(j));
    a.len() == b.len() && a.iter().all(|f| b.iter().any(|g| key(f) == key(g)))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::friction_cone::PusherShape;
    use crate::grasp::{ContactJacobian, Grasp};
    use crate::limit_surface::LimitSurface;
    use crate::spatial::{Vec2, Wrench};

    fn setup() -> (Grasp, FrictionCone) {
        let grip = 45.0;
        let grasp = Grasp {
            surface: LimitSurface::from_contact(2, 0.5, grip, 0.005, 0.6),
            jacobian: ContactJacobian { d: Vec2::zeros() },
            gravity: Wrench::new(0.0, -0.113 * 9.81, 0.0),
            grip,
        };
        let pusher = FrictionCone::new(
            PusherShape::Line(Vec2::new(-0.04, -0.012), Vec2::new(-0.04, 0.012)),
            Vec2::new(1.0, 0.0),
            0.8,
            Vec2::zeros(),
        )
        .unwrap();
        (grasp, pusher)
    }

    #[test]
    fn edges_are_inside_and_on_the_boundary() {
        let (g, p) = setup();
        let cone = MotionCone::for_grasp(&g, &p).unwrap();
        assert_eq!(cone.edges().len(), 4);
        for e in cone.edges() {
            assert!(cone.margin(*e).abs() < 1e-12);
        }
        // Pushing from the left moves the object to the right.
        assert!(cone.contains(Twist::new(1.0, 0.0, 0.0)));
        assert!(!cone.contains(Twist::new(-1.0, 0.0, 0.0)));
    }

    #[test]
    fn projection_is_identity_inside_and_lands_on_the_boundary_outside() {
        let (g, p) = setup();
        let cone = MotionCone::for_grasp(&g, &p).unwrap();
        let inside = Twist::new(0.01, 0.0, 0.0);
        assert_eq!(cone.project(inside, 0.05).unwrap().twist, inside);
        let outside = Twist::new(0.0, -0.01, 0.3);
        assert!(!cone.contains(outside));
        let pr = cone.project(outside, 0.05).unwrap();
        assert!(cone.margin(pr.twist).abs() < 1e-9);
        assert!(pr.cos_angle < 1.0);
        // No edge is closer than the projection.
        let scale = Vec3::new(1.0, 1.0, 0.05);
        let o = outside.0.component_mul(&scale).normalize();
        for e in cone.edges() {
            let c = e.0.component_mul(&scale).normalize().dot(&o);
            assert!(c <= pr.cos_angle + 1e-12);
        }
    }

    #[test]
    fn slipping_grasp_has_no_cone() {
        let (g, p) = setup();
        let weak = g.with_grip(0.5);
        assert!(matches!(
            MotionCone::for_grasp(&weak, &p),
            Err(ConeError::Slips { .. })
        ));
    }
}
