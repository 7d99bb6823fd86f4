//! The polyhedral motion cone (the paper's `V̄_obj`, DESIGN §3.5) and the
//! projection of a twist onto it, which the planner's `motionCone_push` uses.
//!
//! Edges are the rays of the pusher's wrench generators through
//! [`WrenchSet::ray`]; the cone is their conic hull. Building one costs four
//! square roots per generator and no allocation.

use crate::cone_hull::{ConeHull, HullError};
use crate::curved::interior_rays;
use crate::friction_cone::FrictionCone;
use crate::spatial::{Twist, Vec3, Wrench};
use crate::spherical::{FixedRays, SphericalLoop};
use crate::wrench_set::{Ray, WrenchSet};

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
/// Its edges are the rays of the pusher's generators. Usually the cone is
/// their conic hull (DESIGN §3.5) and membership is a few dot products. The
/// nonlinear map can make that hull meaningless, though: a wide bottom
/// pusher's edges surround the origin, so their hull would contain a line or
/// all of space. Such a *folded* cone is bounded instead by the sectors
/// between the edges of each wrench-cone facet — split at the facet's middle
/// ray while two neighbours are far apart on the limit surface, so that no
/// sector is ill-defined — and membership uses that loop on the unit sphere.
///
/// Frame and units: twists of the object **relative to the gripper**, at
/// the **COM**, along the **object's axes**, in m/s, m/s, rad/s (DESIGN §2).
/// Membership depends on direction only; the edges have unit SI norm.
///
/// ```
/// use motioncone_core::{MotionCone, Scenario, Twist, WrenchSet, stick_margin};
///
/// let scenario = Scenario::from_toml(
///     include_str!("../../assets/scenarios/rect-validation.toml"),
///     "rect-validation.toml",
/// )?;
/// let grasp = scenario.grasp_at(&scenario.task.start, scenario.grasp.force);
/// let set = WrenchSet::new(&grasp).ok_or("the grasp does not hold")?;
/// let left = &scenario.pusher("left").ok_or("no left pusher")?.friction_cone;
/// let cone = MotionCone::polyhedral(&set, left)?;
///
/// // Its edges lie on the exact cone's boundary: stick margin zero.
/// assert_eq!(cone.edges().len(), 4);
/// for &edge in cone.edges() {
///     assert!(stick_margin(&grasp, left, edge).abs() < 1e-9);
/// }
/// assert!(cone.contains(Twist::from_mm_deg(10.0, 0.0, 0.0)));
///
/// // Pulling the object left is no push for the left pusher; the closest
/// // direction in the cone (ω weighed by the object's radius of gyration):
/// let wanted = Twist::from_mm_deg(-10.0, 0.0, 0.0);
/// assert!(!cone.contains(wanted));
/// let length = scenario.object.characteristic_length(); // m
/// let p = cone.project(wanted, length).ok_or("a zero twist")?;
/// assert!(p.cos_angle < 1.0 && cone.margin(p.twist) > -1e-9);
///
/// // A grip too weak to hold the object has no cone.
/// assert!(MotionCone::for_grasp(&grasp.with_grip(1.0), left).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MotionCone {
    edges: [Twist; 4],
    n: usize,
    facets: [(usize, usize); 4],
    n_facets: usize,
    /// The boundary as a closed loop of rays; consecutive rays bound a sector.
    boundary: SphericalLoop<FixedRays>,
    /// The conic hull when it is the cone (convex, pointed or a wedge).
    hull: Option<ConeHull>,
}

/// Largest angle (cosine) between neighbouring boundary rays of a folded
/// cone, measured between their support wrenches on the normalised limit
/// surface; wider sectors are split at their middle ray.
const SPLIT_COS: f64 = 0.5;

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

impl MotionCone {
    /// The polyhedral cone of `pusher` for the grasp behind `set`.
    pub fn polyhedral(set: &WrenchSet, pusher: &FrictionCone) -> Result<Self, ConeError> {
        let gens = pusher.generators();
        let n = gens.len();
        let mut edge_rays = [None; 4];
        for (r, g) in edge_rays.iter_mut().zip(gens) {
            *r = Some(set.ray(*g).ok_or(HullError::BadRays)?);
        }
        let edges = edge_rays.map(|r| r.map_or_else(Twist::default, |r| r.twist));
        let rays = edges.map(|t| t.0);
        let mut facets = [(0, 0); 4];
        let (boundary, hull, n_facets) = match ConeHull::new(&rays[..n]) {
            Ok(h) if h.is_pointed() || h.is_wedge() => {
                let f = h.facets();
                facets[..f.len()].copy_from_slice(f);
                // The boundary goes once around: each facet's first ray (a
                // wedge's two rays bound its one sector, both ways).
                let (cycle, n_loop) = if h.is_wedge() {
                    ([rays[f[0].0], rays[f[0].1], Vec3::zeros(), Vec3::zeros()], 2)
                } else {
                    (
                        [0, 1, 2, 3].map(|k| f.get(k).map_or_else(Vec3::zeros, |&(i, _)| rays[i])),
                        f.len(),
                    )
                };
                let boundary = SphericalLoop::fixed(&cycle[..n_loop], [Vec3::zeros(); 2]);
                (boundary, Some(h), f.len())
            }
            _ => {
                let wp = pusher.facets();
                facets[..wp.len()].copy_from_slice(wp);
                let inner = interior_rays(set, pusher).ok_or(HullError::BadRays)?;
                (
                    SphericalLoop::fixed(&folded_loop(set, pusher, &edge_rays)?, inner),
                    None,
                    wp.len(),
                )
            }
        };
        Ok(Self {
            edges,
            n,
            facets,
            n_facets,
            boundary,
            hull,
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

    /// Facets as edge-index pairs: the hull's facets when convex, else the
    /// pusher's wrench-cone facets (whose sectors may be split).
    pub fn facets(&self) -> &[(usize, usize)] {
        &self.facets[..self.n_facets]
    }

    /// The boundary's planar sectors, each as its two bounding rays (unit),
    /// going once around the cone: the hull's facets when convex; for a
    /// folded cone the wrench-cone facets' sectors, split where needed.
    pub fn sectors(&self) -> impl Iterator<Item = (Twist, Twist)> + '_ {
        self.boundary.arcs().map(|(a, b)| (Twist(*a), Twist(*b)))
    }

    /// True when the cone is the conic hull of its edges; false when the map
    /// from wrenches folded it.
    pub fn is_convex(&self) -> bool {
        self.hull.is_some()
    }

    /// Signed membership margin, scale-free: `≥ 0` inside. For a convex cone
    /// the smallest `n̂·v̂` over its facet planes; for a folded one the sine of
    /// the angle to the nearest boundary sector, signed by membership.
    #[inline]
    pub fn margin(&self, v: Twist) -> f64 {
        if let Some(h) = &self.hull {
            return h.margin(&v.0);
        }
        let Some(vh) = v.0.try_normalize(0.0) else {
            return -1.0;
        };
        let (cos, p) = self.nearest_on_boundary(vh, Vec3::new(1.0, 1.0, 1.0));
        // The sine straight from the cross product keeps full precision near 0.
        let sin = if cos >= 0.0 { vh.cross(&p).norm() } else { 1.0 };
        if self.boundary.contains(&v.0) { sin } else { -sin }
    }

    /// True when `v` is inside the polyhedral cone (boundary included, up to
    /// rounding).
    #[inline]
    pub fn contains(&self, v: Twist) -> bool {
        match &self.hull {
            Some(h) => h.contains(&v.0, 1e-12),
            None => self.margin(v) >= -1e-12,
        }
    }

    /// Largest cosine from unit `vs_hat` to the boundary (its rays and
    /// sectors), in the metric scaled by `scale`, and the unit boundary
    /// direction there (scaled).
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
        for (a, b) in self.boundary.arcs() {
            let (a, b) = (a.component_mul(&scale), b.component_mul(&scale));
            consider(a);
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

/// The boundary loop of a folded cone: each wrench-cone facet from its first
/// edge toward the next, split at middle rays (up to four sectors per facet)
/// where neighbours are more than 60° apart on the normalised limit surface.
fn folded_loop(
    set: &WrenchSet,
    pusher: &FrictionCone,
    edges: &[Option<Ray>; 4],
) -> Result<Vec3Loop, HullError> {
    let ls = set.grasp().surface;
    let axes = Vec3::new(ls.force, ls.force, ls.moment);
    let on_sphere = |r: &Ray| r.support.0.component_div(&axes).normalize();
    let far = |a: &Ray, b: &Ray| on_sphere(a).dot(&on_sphere(b)) < SPLIT_COS;
    let g = pusher.generators();
    let mut out = Vec3Loop::default();
    for &(i, j) in pusher.facets() {
        let ray = |s: f64| {
            set.ray(Wrench(g[i].0 * (1.0 - s) + g[j].0 * s))
                .ok_or(HullError::BadRays)
        };
        let (Some(a), Some(b)) = (edges[i], edges[j]) else {
            return Err(HullError::BadRays);
        };
        out.push(a.twist.0);
        // Only the rays the spacing needs: the middle, then the quarters.
        if far(&a, &b) {
            let mid = ray(0.5)?;
            if far(&a, &mid) {
                out.push(ray(0.25)?.twist.0);
            }
            out.push(mid.twist.0);
            if far(&mid, &b) {
                out.push(ray(0.75)?.twist.0);
            }
        }
    }
    Ok(out)
}

/// Up to 16 rays on the stack: four facets of up to four sectors each.
#[derive(Default)]
struct Vec3Loop {
    rays: [Vec3; 16],
    n: usize,
}

impl Vec3Loop {
    fn push(&mut self, r: Vec3) {
        if self.n < self.rays.len() {
            self.rays[self.n] = r;
            self.n += 1;
        }
    }
}

impl std::ops::Deref for Vec3Loop {
    type Target = [Vec3];
    fn deref(&self) -> &[Vec3] {
        &self.rays[..self.n]
    }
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
