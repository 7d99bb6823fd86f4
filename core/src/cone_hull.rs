//! The conic hull of at most four rays in 3-space, with its facets.
//!
//! One small routine serves both the pusher's generalized friction cone (rays =
//! wrench generators, DESIGN §3.2) and the polyhedral motion cone (rays = edge
//! twists, §3.5), so the two are built and tested the same way. Capacity is
//! fixed because a cone is built per pusher per planner node: the hot path must
//! not allocate (DESIGN §7). Written by hand because it is tiny and hot, and
//! no geometry crate offers an allocation-free hull of four rays.

use crate::spatial::Vec3;

/// A 3×3 matrix (a linear map of twists or wrenches).
pub type Mat3 = nalgebra::Matrix3<f64>;

/// Most rays a hull holds: a line pusher has four generators.
pub const MAX_RAYS: usize = 4;

/// Relative tolerance for "on the facet plane" when finding facets.
const PLANAR_TOL: f64 = 1e-12;

/// Why rays do not span a pointed cone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum HullError {
    /// Fewer than two rays, more than [`MAX_RAYS`], or a zero / non-finite ray.
    #[error("a cone needs 2 to 4 finite, non-zero rays")]
    BadRays,
    /// The rays surround the origin (or, for two, are opposite): their hull
    /// would be a line or all of space.
    #[error("the rays do not span a cone (they surround the origin)")]
    NotPointed,
}

/// A polyhedral cone: the conic hull of 2–4 rays. It may contain a line
/// (not pointed) but not be the whole space.
///
/// With two rays (a point pusher) the hull is a planar wedge; membership then
/// also requires lying in its plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConeHull {
    rays: [Vec3; MAX_RAYS],
    n_rays: usize,
    /// Facets as index pairs `(i, j)`; for a pointed cone ordered so that
    /// consecutive facets share a ray: `(r0, r1), (r1, r2), …` once around.
    facets: [(usize, usize); MAX_RAYS],
    /// Unit inward normal of each facet.
    normals: [Vec3; MAX_RAYS],
    n_facets: usize,
    /// For a wedge: unit normal of its plane; zero for a solid cone.
    plane: Vec3,
    /// Solid and contained in an open half-space (no line inside).
    pointed: bool,
}

impl ConeHull {
    /// The conic hull of `rays` (any positive scale).
    pub fn new(rays: &[Vec3]) -> Result<Self, HullError> {
        let n = rays.len();
        if !(2..=MAX_RAYS).contains(&n) {
            return Err(HullError::BadRays);
        }
        let mut unit = [Vec3::zeros(); MAX_RAYS];
        for (u, r) in unit.iter_mut().zip(rays) {
            let norm = r.norm();
            if !(norm.is_finite() && norm > 0.0) {
                return Err(HullError::BadRays);
            }
            *u = r / norm;
        }
        let mut hull = Self {
            rays: unit,
            n_rays: n,
            facets: [(0, 0); MAX_RAYS],
            normals: [Vec3::zeros(); MAX_RAYS],
            n_facets: 0,
            plane: Vec3::zeros(),
            pointed: false,
        };
        if n == 2 || hull.is_planar() {
            hull.build_wedge()?;
        } else {
            hull.build_solid()?;
        }
        Ok(hull)
    }

    fn is_planar(&self) -> bool {
        let r = &self.rays[..self.n_rays];
        // All rays in one plane through the origin iff every triple is.
        (0..r.len()).all(|i| {
            (i + 1..r.len()).all(|j| (j + 1..r.len()).all(|k| r[i].cross(&r[j]).dot(&r[k]).abs() < 1e-12))
        })
    }

    /// A planar set of rays: keep the two extreme ones (largest angle apart).
    fn build_wedge(&mut self) -> Result<(), HullError> {
        let r = &self.rays[..self.n_rays];
        let (mut a, mut b, mut best) = (0, 1, f64::INFINITY);
        for i in 0..r.len() {
            for j in i + 1..r.len() {
                let c = r[i].dot(&r[j]);
                if c < best {
                    (a, b, best) = (i, j, c);
                }
            }
        }
        let plane = r[a].cross(&r[b]);
        let pn = plane.norm();
        if pn < 1e-12 {
            return Err(HullError::NotPointed);
        }
        let plane = plane / pn;
        // Every other ray must lie between a and b.
        let na = plane.cross(&r[a]); // in-plane, inward from a (toward b)
        let nb = r[b].cross(&plane); // in-plane, inward from b (toward a)
        if r.iter().any(|x| na.dot(x) < -1e-12 || nb.dot(x) < -1e-12) {
            return Err(HullError::NotPointed);
        }
        self.plane = plane;
        self.facets[0] = (a, b);
        self.normals[0] = na;
        self.normals[1] = nb;
        self.n_facets = 1;
        Ok(())
    }

    /// Facets of a solid cone: pairs with all other rays on one side.
    fn build_solid(&mut self) -> Result<(), HullError> {
        let n = self.n_rays;
        let mut found = 0;
        let mut pairs = [(0, 0); 6];
        let mut normals = [Vec3::zeros(); 6];
        for i in 0..n {
            for j in i + 1..n {
                let c = self.rays[i].cross(&self.rays[j]);
                let cn = c.norm();
                if cn < 1e-12 {
                    continue;
                }
                let c = c / cn;
                let (mut pos, mut neg) = (false, false);
                for k in (0..n).filter(|&k| k != i && k != j) {
                    let s = c.dot(&self.rays[k]);
                    pos |= s > PLANAR_TOL;
                    neg |= s < -PLANAR_TOL;
                }
                if pos && neg {
                    continue;
                }
                if found == pairs.len() {
                    return Err(HullError::NotPointed);
                }
                pairs[found] = (i, j);
                normals[found] = if neg { -c } else { c };
                found += 1;
            }
        }
        if found == 0 || found > MAX_RAYS {
            // No supporting plane: the rays surround the origin.
            return Err(HullError::NotPointed);
        }
        // Pointed iff some c has c·r > 0 for every ray; the sum of the inward
        // facet normals is such a c when one exists (it is ⊥ to any line in
        // the hull). A motion cone need not be pointed (a wide bottom pusher
        // spins the object both ways); its hull then holds a line but is
        // still a cone.
        let c: Vec3 = normals[..found].iter().sum();
        self.pointed = found >= 3 && self.rays[..n].iter().all(|r| c.dot(r) > 1e-9);
        // Order the facets into a cycle around the cone when they form one.
        let mut order = [usize::MAX; 6];
        order[0] = 0;
        let mut cur = pairs[0].1;
        let mut chained = true;
        for slot in 1..found {
            let next =
                (0..found).find(|&f| !order[..slot].contains(&f) && (pairs[f].0 == cur || pairs[f].1 == cur));
            let Some(f) = next else {
                chained = false;
                break;
            };
            if pairs[f].0 != cur {
                pairs[f] = (pairs[f].1, pairs[f].0);
            }
            cur = pairs[f].1;
            order[slot] = f;
        }
        if !chained {
            order = [0, 1, 2, 3, 4, 5];
        }
        for (slot, &f) in order[..found].iter().enumerate() {
            self.facets[slot] = pairs[f];
            self.normals[slot] = normals[f];
        }
        self.n_facets = found;
        Ok(())
    }

    /// The unit rays, in input order (not all need be extreme).
    pub fn rays(&self) -> &[Vec3] {
        &self.rays[..self.n_rays]
    }

    /// Facets as ray-index pairs, cyclic when pointed (one pair for a wedge).
    pub fn facets(&self) -> &[(usize, usize)] {
        &self.facets[..self.n_facets]
    }

    /// Unit inward facet normals, one per facet (two in-plane normals for a wedge).
    pub fn normals(&self) -> &[Vec3] {
        let n = if self.is_wedge() { 2 } else { self.n_facets };
        &self.normals[..n]
    }

    /// Unit normal of a wedge's plane; zero for a solid cone.
    pub fn plane(&self) -> &Vec3 {
        &self.plane
    }

    /// True for a solid cone inside an open half-space, whose facets then
    /// chain once around it.
    pub fn is_pointed(&self) -> bool {
        self.pointed
    }

    /// True for a planar wedge (two extreme rays).
    pub fn is_wedge(&self) -> bool {
        self.plane != Vec3::zeros()
    }

    /// Signed membership margin of direction `v`: the smallest cosine-like
    /// distance `n̂·v̂` to a facet plane; `≥ 0` inside, `< 0` outside. For a
    /// wedge the out-of-plane distance counts against it. Scale-free; `-1`
    /// for the zero vector.
    #[inline]
    pub fn margin(&self, v: &Vec3) -> f64 {
        let norm = v.norm();
        if !(norm > 0.0 && norm.is_finite()) {
            return -1.0;
        }
        let mut m = f64::INFINITY;
        for n in self.normals() {
            m = m.min(n.dot(v));
        }
        if self.is_wedge() {
            m = m.min(-self.plane.dot(v).abs());
        }
        m / norm
    }

    /// True when `v` is in the closed cone, up to `tol` on the margin.
    #[inline]
    pub fn contains(&self, v: &Vec3, tol: f64) -> bool {
        self.margin(v) >= -tol
    }

    /// The unit direction of the cone closest to `w` in the metric
    /// `|map (x − w)|`: the Euclidean projection of `map w` onto the hull of
    /// the mapped rays (an invertible linear map keeps the hull's facets),
    /// mapped back. That projection lies on a facet, on a ray or at the apex; the
    /// candidates are enumerated (at most four facets and four rays, no
    /// allocation). `w` itself when it is inside; the ray at the smallest
    /// angle to it when the projection is the apex (`w` in the polar cone).
    /// Exact for pointed cones and wedges (a pusher's `W_p` is one of them);
    /// `None` for a zero or non-finite `w` or scale.
    pub fn closest_direction(&self, w: &Vec3, map: &Mat3) -> Option<Vec3> {
        let inv = map.try_inverse()?;
        if !(w.iter().chain(map.iter()).all(|x| x.is_finite())) {
            return None;
        }
        if self.contains(w, 0.0) {
            return w.try_normalize(0.0);
        }
        let ws = map * w;
        let rays = self.rays();
        let g = |i: usize| map * rays[i];
        // Best candidate by `p·w_s` (= |p|² for an orthogonal projection, so
        // the largest is the closest), as a scaled point.
        let mut best: Option<(f64, Vec3)> = None;
        let mut offer = |score: f64, p: Vec3| {
            if score > 0.0 && best.is_none_or(|(b, _)| score > b) {
                best = Some((score, p));
            }
        };
        for &(i, j) in self.facets() {
            let (a, b) = (g(i), g(j));
            let (aa, ab, bb) = (a.dot(&a), a.dot(&b), b.dot(&b));
            let (aw, bw) = (a.dot(&ws), b.dot(&ws));
            let det = aa * bb - ab * ab;
            if det <= 1e-300 {
                continue;
            }
            let (x, y) = ((bb * aw - ab * bw) / det, (aa * bw - ab * aw) / det);
            if x >= 0.0 && y >= 0.0 {
                let p = a * x + b * y;
                offer(p.dot(&ws), p);
            }
        }
        for i in 0..rays.len() {
            let a = g(i);
            let aw = a.dot(&ws);
            if aw > 0.0 {
                offer(aw * aw / a.dot(&a), a * (aw / a.dot(&a)));
            }
        }
        match best {
            Some((_, p)) => (inv * p).try_normalize(0.0),
            None => {
                // The apex: no direction of the cone is within 90° of `w`.
                let cos = |i: usize| g(i).dot(&ws) / g(i).norm();
                (0..rays.len())
                    .max_by(|&i, &j| cos(i).total_cmp(&cos(j)))
                    .map(|i| rays[i])
            }
        }
    }

    /// Unit vector on the cone's axis (normalised mean of its rays).
    pub fn axis(&self) -> Vec3 {
        let s: Vec3 = self.rays().iter().sum();
        s.normalize()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn square_cone() -> ConeHull {
        ConeHull::new(&[
            Vec3::new(1.0, 1.0, 1.0),
            Vec3::new(-1.0, -1.0, 1.0),
            Vec3::new(1.0, -1.0, 1.0),
            Vec3::new(-1.0, 1.0, 1.0),
        ])
        .unwrap()
    }

    #[test]
    fn square_pyramid_has_four_cyclic_facets() {
        let h = square_cone();
        assert_eq!(h.facets().len(), 4);
        for w in 0..4 {
            let (_, b) = h.facets()[w];
            let (c, _) = h.facets()[(w + 1) % 4];
            assert_eq!(b, c, "facets must chain around the cone");
        }
        // The diagonal pairs (0,1) and (2,3) are not facets.
        assert!(!h.facets().iter().any(|&(a, b)| (a.min(b), a.max(b)) == (0, 1)));
    }

    #[test]
    fn membership() {
        let h = square_cone();
        assert!(h.contains(&Vec3::new(0.0, 0.0, 1.0), 0.0));
        assert!(h.contains(&Vec3::new(0.9, 0.9, 1.0), 0.0));
        assert!(!h.contains(&Vec3::new(1.1, 0.0, 1.0), 0.0));
        assert!(!h.contains(&Vec3::new(0.0, 0.0, -1.0), 0.0));
        // Scale-free.
        let v = Vec3::new(0.3, -0.2, 1.0);
        assert!((h.margin(&v) - h.margin(&(v * 1e6))).abs() < 1e-12);
        // Rays are on the boundary.
        for r in h.rays() {
            assert!(h.margin(r).abs() < 1e-12);
        }
    }

    #[test]
    fn interior_ray_is_not_a_facet_end() {
        let h = ConeHull::new(&[
            Vec3::new(1.0, 0.0, 1.0),
            Vec3::new(-1.0, 1.0, 1.0),
            Vec3::new(-1.0, -1.0, 1.0),
            Vec3::new(0.0, 0.0, 1.0),
        ])
        .unwrap();
        assert_eq!(h.facets().len(), 3);
        assert!(h.facets().iter().all(|&(a, b)| a != 3 && b != 3));
    }

    #[test]
    fn closest_direction_is_the_projection() {
        let h = square_cone();
        let one = Vec3::new(1.0, 1.0, 1.0);
        let id = Mat3::identity();
        // Inside: itself.
        let v = Vec3::new(0.1, 0.2, 1.0);
        assert!((h.closest_direction(&v, &id).unwrap() - v.normalize()).norm() < 1e-15);
        // Beyond the facet x = z: onto that facet, keeping y.
        let c = h.closest_direction(&Vec3::new(2.0, 0.0, 1.0), &id).unwrap();
        assert!((c - Vec3::new(1.5, 0.0, 1.5).normalize()).norm() < 1e-12);
        // Beyond a corner: onto the ray.
        let c = h.closest_direction(&Vec3::new(3.0, 3.0, 1.0), &id).unwrap();
        assert!((c - one.normalize()).norm() < 1e-12);
        // In the polar cone: the ray at the smallest angle.
        let c = h.closest_direction(&Vec3::new(0.1, 0.0, -1.0), &id).unwrap();
        assert!(h.margin(&c).abs() < 1e-12 && c.x > 0.0);
        // A scaled metric changes which point is closest but not the cone:
        // the result is on the boundary and no farther (scaled) than any ray.
        let s = Vec3::new(1.0, 1.0, 10.0);
        let w = Vec3::new(2.0, 0.3, 1.0);
        let c = h.closest_direction(&w, &Mat3::from_diagonal(&s)).unwrap();
        assert!(h.margin(&c).abs() < 1e-12);
        let ang = |d: &Vec3| {
            d.component_mul(&s)
                .normalize()
                .dot(&w.component_mul(&s).normalize())
        };
        for r in h.rays() {
            assert!(ang(&c) >= ang(r) - 1e-12);
        }
        // A wedge: off its plane, onto it.
        let wedge = ConeHull::new(&[Vec3::new(1.0, 0.0, 1.0), Vec3::new(-1.0, 0.0, 1.0)]).unwrap();
        let c = wedge.closest_direction(&Vec3::new(0.2, 0.5, 1.0), &id).unwrap();
        assert!((c - Vec3::new(0.2, 0.0, 1.0).normalize()).norm() < 1e-12);
    }

    #[test]
    fn wedge_needs_the_plane() {
        let h = ConeHull::new(&[Vec3::new(1.0, 0.0, 1.0), Vec3::new(-1.0, 0.0, 1.0)]).unwrap();
        assert!(h.is_wedge());
        assert!(h.contains(&Vec3::new(0.2, 0.0, 1.0), 1e-12));
        assert!(!h.contains(&Vec3::new(0.2, 0.01, 1.0), 1e-6));
        assert!(!h.contains(&Vec3::new(2.0, 0.0, 1.0), 1e-12));
    }

    #[test]
    fn unpointed_rays_are_refused() {
        let opposite = [Vec3::new(1.0, 0.0, 0.0), Vec3::new(-1.0, 0.0, 0.0)];
        assert_eq!(ConeHull::new(&opposite), Err(HullError::NotPointed));
        assert_eq!(ConeHull::new(&[Vec3::x()]), Err(HullError::BadRays));
        let nan = [Vec3::x(), Vec3::new(f64::NAN, 0.0, 0.0)];
        assert_eq!(ConeHull::new(&nan), Err(HullError::BadRays));
    }

    #[test]
    fn a_hull_containing_a_line_is_still_a_cone() {
        // The wedge y ≥ |x| around the whole z axis.
        let h = ConeHull::new(&[
            Vec3::new(0.0, 0.0, 1.0),
            Vec3::new(0.0, 0.0, -1.0),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(-1.0, 1.0, 0.0),
        ])
        .unwrap();
        assert!(!h.is_pointed());
        assert!(h.contains(&Vec3::z(), 1e-12) && h.contains(&-Vec3::z(), 1e-12));
        assert!(h.contains(&Vec3::y(), 0.0));
        assert!(!h.contains(&-Vec3::y(), 0.0));
        assert!(square_cone().is_pointed());
    }
}
