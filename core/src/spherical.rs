//! Regions of the unit sphere bounded by loops of great-circle arcs: the
//! cross-section of a polyhedral cone that need not be convex, nor lie in a
//! half-space. Each planar sector between two consecutive rays is one minor
//! arc; a direction is inside when the arc to it from a known interior
//! direction crosses the loop an even number of times.

use crate::spatial::Vec3;

/// A region of the unit sphere bounded by a closed loop of minor arcs, with
/// two directions known to be inside. `R` stores the loop's unit rays: a
/// `Vec` for refined cones, [`FixedRays`] where building must not allocate.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SphericalLoop<R = Vec<Vec3>> {
    rays: R,
    inner: [Vec3; 2],
}

/// Up to [`FixedRays::CAPACITY`] rays inline: the loop of a polyhedral cone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FixedRays {
    rays: [Vec3; FixedRays::CAPACITY],
    n: usize,
}

impl FixedRays {
    /// Four facets of up to four sectors each.
    pub(crate) const CAPACITY: usize = 16;
}

impl AsRef<[Vec3]> for FixedRays {
    fn as_ref(&self) -> &[Vec3] {
        &self.rays[..self.n]
    }
}

fn unit(v: &Vec3) -> Vec3 {
    v.try_normalize(0.0).unwrap_or_else(Vec3::zeros)
}

/// Do the minor arcs `a–b` and `c–d` (unit vectors) cross?
#[inline]
pub(crate) fn arcs_cross(a: &Vec3, b: &Vec3, c: &Vec3, d: &Vec3) -> bool {
    let n1 = a.cross(b);
    let (sc, sd) = (n1.dot(c), n1.dot(d));
    if (sc > 0.0) == (sd > 0.0) {
        return false;
    }
    let n2 = c.cross(d);
    let (sa, sb) = (n2.dot(a), n2.dot(b));
    if (sa > 0.0) == (sb > 0.0) {
        return false;
    }
    // Each arc meets the other's great circle once; the arcs cross when those
    // two points coincide rather than being antipodal.
    let x = c * (-sd) + d * sc; // on c–d, in the plane of a–b (both weights > 0 up to sign)
    let y = a * (-sb) + b * sa; // on a–b, in the plane of c–d
    (x * (sc - sd).signum()).dot(&(y * (sa - sb).signum())) > 0.0
}

impl SphericalLoop {
    /// A loop through `rays` (any lengths) around the interior directions `inner`.
    pub(crate) fn new(rays: Vec<Vec3>, inner: [Vec3; 2]) -> Self {
        Self {
            rays: rays.iter().map(unit).collect(),
            inner: inner.map(|v| unit(&v)),
        }
    }
}

impl SphericalLoop<FixedRays> {
    /// A loop through at most [`FixedRays::CAPACITY`] rays, stored inline;
    /// extra rays are dropped.
    pub(crate) fn fixed(rays: &[Vec3], inner: [Vec3; 2]) -> Self {
        let mut fixed = FixedRays {
            rays: [Vec3::zeros(); FixedRays::CAPACITY],
            n: rays.len().min(FixedRays::CAPACITY),
        };
        for (f, r) in fixed.rays.iter_mut().zip(rays) {
            *f = unit(r);
        }
        Self {
            rays: fixed,
            inner: inner.map(|v| unit(&v)),
        }
    }
}

impl<R: AsRef<[Vec3]>> SphericalLoop<R> {
    /// Consecutive pairs of the loop's unit rays, closing the loop.
    pub(crate) fn arcs(&self) -> impl Iterator<Item = (&Vec3, &Vec3)> {
        let r = self.rays.as_ref();
        let n = r.len();
        (0..n).map(move |i| (&r[i], &r[(i + 1) % n]))
    }

    /// Crossing parity of the arc from an interior direction to `v`.
    pub(crate) fn contains(&self, v: &Vec3) -> bool {
        let Some(q) = v.try_normalize(0.0) else {
            return false;
        };
        // The arc from c to q is undefined only when q is opposite c.
        let c = if self.inner[0].dot(&q) > -1.0 + 1e-9 {
            &self.inner[0]
        } else {
            &self.inner[1]
        };
        let crossings = self.arcs().filter(|(a, b)| arcs_cross(c, &q, a, b)).count();
        crossings % 2 == 0
    }

    /// Every arc has the other rays and the interior on the same side.
    pub(crate) fn is_convex(&self, tol: f64) -> bool {
        self.arcs().all(|(a, b)| {
            let Some(n) = a.cross(b).try_normalize(0.0) else {
                return true;
            };
            let side = n.dot(&self.inner[0]).signum();
            self.rays.as_ref().iter().all(|r| side * n.dot(r) >= -tol)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minor_arcs_cross_only_where_they_meet() {
        let n = |x: f64, y: f64, z: f64| Vec3::new(x, y, z).normalize();
        let (a, b) = (n(1.0, 0.0, 0.0), n(0.0, 1.0, 0.0));
        // Crossing the xy-plane inside the first quadrant.
        assert!(arcs_cross(&a, &b, &n(1.0, 1.0, 1.0), &n(1.0, 1.0, -1.0)));
        // Crossing it at the antipode of the arc: no.
        assert!(!arcs_cross(&a, &b, &n(-1.0, -1.0, 1.0), &n(-1.0, -1.0, -1.0)));
        // Not reaching the plane.
        assert!(!arcs_cross(&a, &b, &n(1.0, 1.0, 1.0), &n(1.0, 1.0, 0.5)));
    }

    #[test]
    fn loop_membership_handles_a_region_wider_than_a_hemisphere() {
        // A band around the equator's +y half, from −z round to +z: contains
        // both poles' neighbourhoods' +y sides and +y, not −y.
        let n = |x: f64, y: f64, z: f64| Vec3::new(x, y, z).normalize();
        let rays = vec![
            n(0.3, -0.1, -1.0),
            n(0.3, 1.0, 0.0),
            n(0.3, -0.1, 1.0),
            n(-0.3, -0.1, 1.0),
            n(-0.3, 1.0, 0.0),
            n(-0.3, -0.1, -1.0),
        ];
        let l = SphericalLoop::new(rays, [n(0.0, 1.0, 0.0), n(0.0, 0.5, 0.5)]);
        assert!(l.contains(&Vec3::y()));
        assert!(l.contains(&Vec3::z()) && l.contains(&-Vec3::z()));
        assert!(!l.contains(&-Vec3::y()));
        assert!(!l.contains(&Vec3::x()));
        assert!(!l.is_convex(1e-9));
    }
}
