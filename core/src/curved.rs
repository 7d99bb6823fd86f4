//! The exact (curved) motion cone boundary and the refined cone built from it,
//! DESIGN §3.5.
//!
//! Each facet `(e_i, e_j)` of the pusher's wrench cone is swept as
//! `e(s) = (1−s) e_i + s e_j` and every direction is mapped through the same
//! [`WrenchSet::ray`] that gives the polyhedral edges, so the curved faces are
//! ruled surfaces that meet the polyhedral cone in its edges.
//!
//! The *refined* cone goes one step past the paper: the polyhedral cone
//! through `K` boundary rays per facet. It need not be convex, nor even lie in
//! a half-space (a wide bottom pusher turns the object both ways), so it is
//! handled on the unit sphere: its boundary is a closed loop of great-circle
//! arcs (each planar sector between two rays is one arc), and a direction is
//! inside when the arc to it from a known interior direction crosses the loop
//! an even number of times. As `K` grows it converges to the exact cone.

use crate::friction_cone::FrictionCone;
use crate::spatial::{Twist, Vec3, Wrench};
use crate::spherical::SphericalLoop;
use crate::wrench_set::{Ray, WrenchSet};

/// The exact cone's boundary, sampled (DESIGN §3.5): one ruled face per
/// facet of the pusher's wrench cone, each ray computed by
/// [`WrenchSet::ray`].
///
/// Frame and units: each ray's twist is at the **COM**, along the
/// **object's axes**, relative to the gripper, unit SI norm (m/s, m/s,
/// rad/s); its support wrench is at the contact (N, N, N·m).
///
/// ```
/// use motioncone_core::{CurvedCone, MotionCone, Scenario, WrenchSet, stick_margin};
///
/// let scenario = Scenario::from_toml(
///     include_str!("../../assets/scenarios/rect-validation.toml"),
///     "rect-validation.toml",
/// )?;
/// let grasp = scenario.grasp_at(&scenario.task.start, scenario.grasp.force);
/// let set = WrenchSet::new(&grasp).ok_or("the grasp does not hold")?;
/// let left = &scenario.pusher("left").ok_or("no left pusher")?.friction_cone;
///
/// let curved = CurvedCone::new(&set, left, 16);
/// assert_eq!(curved.faces.len(), left.facets().len());
/// // Every sampled ray is on the exact cone's boundary ...
/// for ray in curved.faces.iter().flatten() {
///     assert!(stick_margin(&grasp, left, ray.twist).abs() < 1e-9);
/// }
/// // ... and each face starts at an edge of the polyhedral cone.
/// let cone = MotionCone::polyhedral(&set, left)?;
/// for (face, &(i, _)) in curved.faces.iter().zip(left.facets()) {
///     assert!((face[0].twist.0 - cone.edges()[i].0).norm() < 1e-12);
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CurvedCone {
    /// One face per facet of the wrench cone (same order as
    /// [`FrictionCone::facets`]); each holds `samples` rays from `e_i` to `e_j`.
    pub faces: Vec<Vec<Ray>>,
}

/// Rays of a face, `samples` of them from its first edge to its last (both
/// included), spaced evenly in angle ([`even_params`]) rather than evenly in
/// the wrench parameter `s`: a nearly flat face can sweep most of its half
/// turn within a few percent of `s`, and even-`s` rays drew it as a sliver.
fn sample_face(
    set: &WrenchSet,
    pusher: &FrictionCone,
    facet: (usize, usize),
    samples: usize,
    out: &mut Vec<Ray>,
) {
    let g = pusher.generators();
    let (ei, ej) = (g[facet.0].0, g[facet.1].0);
    let ray = |s: f64| set.ray(Wrench(ei * (1.0 - s) + ej * s));
    let last = (samples - 1).max(1);
    // The angle table at as many even-`s` rays as are drawn: twice the rays
    // of even-`s` sampling, well inside the budget (DESIGN §7).
    let params = even_params(set, &ray, samples.max(64), samples, last);
    for s in params.unwrap_or_else(|| (0..samples).map(|k| k as f64 / last as f64).collect()) {
        if let Some(r) = ray(s) {
            out.push(r);
        }
    }
}

/// Wrench parameters `s_m`, `m = 0..count`, at angle fractions `m / denom`
/// of a face's whole turn, the angle measured between support wrenches on the
/// normalised limit surface (there the twist is the surface normal, so this
/// is the angle the twists turn through) on a table of `dense + 1` even `s`,
/// interpolated linearly between its entries. `None` when a ray fails.
fn even_params(
    set: &WrenchSet,
    ray: &dyn Fn(f64) -> Option<Ray>,
    dense: usize,
    count: usize,
    denom: usize,
) -> Option<Vec<f64>> {
    let ls = set.grasp().surface;
    let axes = Vec3::new(ls.force, ls.force, ls.moment);
    let unit = |s: f64| ray(s).map(|r| r.support.0.component_div(&axes).normalize());
    // Cumulative angle along the face at `dense + 1` uniform s.
    let mut angle = Vec::with_capacity(dense + 1);
    let mut prev = unit(0.0)?;
    angle.push(0.0);
    for i in 1..=dense {
        let u = unit(i as f64 / dense as f64)?;
        let step = prev.cross(&u).norm().atan2(prev.dot(&u));
        angle.push(angle[i - 1] + step);
        prev = u;
    }
    let total = angle[dense];
    let mut seg = 0;
    let mut out = Vec::with_capacity(count);
    for m in 0..count {
        let target = total * m as f64 / denom.max(1) as f64;
        while seg + 1 < dense && angle[seg + 1] < target {
            seg += 1;
        }
        let span = angle[seg + 1] - angle[seg];
        let frac = if span > 0.0 {
            ((target - angle[seg]) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push((seg as f64 + frac) / dense as f64);
    }
    Some(out)
}

impl CurvedCone {
    /// The boundary of `pusher`'s exact cone with `samples ≥ 2` rays per face
    /// (ends included: the first and last are polyhedral edges).
    pub fn new(set: &WrenchSet, pusher: &FrictionCone, samples: usize) -> Self {
        let samples = samples.max(2);
        let faces = pusher
            .facets()
            .iter()
            .map(|&f| {
                let mut face = Vec::with_capacity(samples);
                sample_face(set, pusher, f, samples, &mut face);
                face
            })
            .collect();
        Self { faces }
    }

    /// True when the sampled exact cone is convex: every boundary arc has all
    /// other boundary rays, and the cone's interior, on one side (within `tol`,
    /// a cosine). Low-curvature faces make this a real question, not a given.
    /// `None` for a point pusher, whose cone is a surface.
    pub fn is_convex(&self, set: &WrenchSet, pusher: &FrictionCone, tol: f64) -> Option<bool> {
        if self.faces.len() < 3 {
            return None;
        }
        let rays: Vec<Vec3> = self
            .faces
            .iter()
            .flat_map(|f| f.iter().take(f.len().saturating_sub(1)).map(|r| r.twist.0))
            .collect();
        let inner = interior_rays(set, pusher)?;
        Some(SphericalLoop::new(rays, inner).is_convex(tol))
    }
}

/// Two directions inside the exact cone: the rays of two interior pusher
/// wrenches (the generators' mean, and a mix leaning to the first one).
pub(crate) fn interior_rays(set: &WrenchSet, pusher: &FrictionCone) -> Option<[Vec3; 2]> {
    let g = pusher.generators();
    let mean: Vec3 = g.iter().map(|w| w.0).sum::<Vec3>() / g.len() as f64;
    let lean = mean * 0.7 + g[0].0 * 0.3;
    Some([set.ray(Wrench(mean))?.twist.0, set.ray(Wrench(lean))?.twist.0])
}

/// `k` rays of a face, from its first edge on (the last edge belongs to the
/// next face), spaced evenly in angle ([`even_params`]) rather than evenly in
/// the wrench parameter `s`: near the minimum grip a face can sweep most of
/// its turn within a few percent of `s`, and even-`s` rays would cut that
/// corner.
fn even_face_rays(
    set: &WrenchSet,
    pusher: &FrictionCone,
    facet: (usize, usize),
    k: usize,
    out: &mut Vec<Vec3>,
) -> Option<()> {
    let g = pusher.generators();
    let (ei, ej) = (g[facet.0].0, g[facet.1].0);
    let ray = |s: f64| set.ray(Wrench(ei * (1.0 - s) + ej * s));
    for s in even_params(set, &ray, (16 * k).max(64), k, k)? {
        out.push(ray(s)?.twist.0);
    }
    Some(())
}

/// The polyhedral cone through `K` exact boundary rays per wrench-cone facet.
/// `K = 1` uses the edges only (the paper's polyhedral cone when that is
/// convex); larger `K` follows the curved faces.
#[derive(Debug, Clone, PartialEq)]
pub struct RefinedCone {
    boundary: SphericalLoop,
    rays_per_facet: usize,
}

impl RefinedCone {
    /// The refined cone of `pusher` with `k ≥ 1` rays per facet; `None` for a
    /// point pusher, whose cone is a surface, not a solid.
    pub fn new(set: &WrenchSet, pusher: &FrictionCone, k: usize) -> Option<Self> {
        if pusher.hull().is_wedge() {
            return None;
        }
        let k = k.max(1);
        let mut rays = Vec::with_capacity(k * pusher.facets().len());
        for &f in pusher.facets() {
            even_face_rays(set, pusher, f, k, &mut rays)?;
        }
        Some(Self {
            boundary: SphericalLoop::new(rays, interior_rays(set, pusher)?),
            rays_per_facet: k,
        })
    }

    /// Rays per facet `K`.
    pub fn rays_per_facet(&self) -> usize {
        self.rays_per_facet
    }

    /// True when twist `v` is inside the refined cone.
    pub fn contains(&self, v: Twist) -> bool {
        self.boundary.contains(&v.0)
    }
}
