//! Segment primitives and the outline's self-intersection test.
//!
//! [`first_self_intersection`] finds the lowest pair of edges that touch
//! where they should not by a sort-and-sweep over the edges' intervals on one
//! axis: O(n log n) for the outlines objects have (only a handful of edges
//! overlap any abscissa), O(n²) only for outlines whose edges nearly all
//! overlap each other on both axes (a star of long spikes). A polygon of
//! 100 000 vertices took 75 s in the all-pairs test this replaces (kept as
//! `reference::first_self_intersection` for the tests and the bench).
//!
//! Hand-written rather than a crate (a sweep-line, an R-tree or a BVH): it
//! is thirty lines, runs once per load, needs only interval overlap, and must
//! reproduce the all-pairs answer *exactly* — the lowest `(a, b)` pair, with
//! the same touching predicate evaluated with the same argument order — so
//! that error messages do not change. A general intersection crate reports
//! *an* intersection (often only proper crossings, without the tolerance and
//! neighbour rules), which would need this filtering anyway.
//!
//! This file depends on nothing but `nalgebra` so that the geometry bench
//! can compile it as its own module (`#[path]`) to time the reference.

use nalgebra::Vector2;

/// The same type as [`crate::geometry::Point`], spelled out so the file
/// compiles on its own.
type Point = Vector2<f64>;

/// z-component of the 3-D cross product: twice the signed area of the
/// triangle (0, u, w), positive when w is counter-clockwise of u.
pub(super) fn cross(u: Point, w: Point) -> f64 {
    u.x * w.y - u.y * w.x
}

/// Distance from `p` to the segment `a`–`b`.
pub(super) fn point_segment_distance(p: Point, a: Point, b: Point) -> f64 {
    (p - closest_on_segment(p, a, b)).norm()
}

/// The point of segment a–b closest to `p`.
pub(super) fn closest_on_segment(p: Point, a: Point, b: Point) -> Point {
    let d = b - a;
    let len2 = d.norm_squared();
    // A zero length only arises from underflow at extreme scales; `a` is
    // then the right answer.
    let t = if len2 > 0.0 {
        ((p - a).dot(&d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    a + d * t
}

/// Distance between segments p0–p1 and q0–q1: zero if they properly cross,
/// otherwise attained at one of the four end points.
fn segment_distance(p0: Point, p1: Point, q0: Point, q1: Point) -> f64 {
    let d1 = cross(p1 - p0, q0 - p0);
    let d2 = cross(p1 - p0, q1 - p0);
    let d3 = cross(q1 - q0, p0 - q0);
    let d4 = cross(q1 - q0, p1 - q0);
    let straddles = |s: f64, t: f64| (s > 0.0 && t < 0.0) || (s < 0.0 && t > 0.0);
    if straddles(d1, d2) && straddles(d3, d4) {
        return 0.0;
    }
    point_segment_distance(q0, p0, p1)
        .min(point_segment_distance(q1, p0, p1))
        .min(point_segment_distance(p0, q0, q1))
        .min(point_segment_distance(p1, q0, q1))
}

/// Whether edges `a < b` of the closed outline `unit` touch where they
/// should not (within `tol`).
///
/// Neighbouring edges share a vertex, so they always "touch"; for them the
/// question is whether either one's far end lies on the other, i.e. the
/// outline doubles back along itself. Both the sweep and the reference call
/// this with the lower index first, so they evaluate the very same
/// floating-point expressions and cannot disagree at the tolerance's edge.
pub(super) fn edges_touch(unit: &[Point], a: usize, b: usize, tol: f64) -> bool {
    let n = unit.len();
    let (p0, p1) = (unit[a], unit[(a + 1) % n]);
    let (q0, q1) = (unit[b], unit[(b + 1) % n]);
    if b == a + 1 {
        // Shared vertex p1 == q0.
        point_segment_distance(p0, q0, q1) <= tol || point_segment_distance(q1, p0, p1) <= tol
    } else if a == 0 && b == n - 1 {
        // Shared vertex p0 == q1.
        point_segment_distance(p1, q0, q1) <= tol || point_segment_distance(q0, p0, p1) <= tol
    } else {
        segment_distance(p0, p1, q0, q1) <= tol
    }
}

/// The lowest pair `(a, b)`, `a < b`, of edges that touch where they should
/// not ([`edges_touch`]), or `None` for a simple outline: the pair the
/// all-pairs scan in index order finds first.
///
/// Two edges within `tol` of each other have projections within `tol` on any
/// axis, so widening every edge's interval by `tol` (twice what is needed,
/// to absorb rounding) and testing only overlapping intervals misses no
/// touching pair. The sweep finds the touching pairs in axis order, not
/// index order, so it keeps the lowest and skips testing pairs that could
/// not beat it. The axis is the one along which the edges' extents sum to
/// less (fewer overlaps: the teeth of a comb are swept across, not along).
pub(super) fn first_self_intersection(unit: &[Point], tol: f64) -> Option<(usize, usize)> {
    let n = unit.len();
    let (mut along_x, mut along_z) = (0.0, 0.0);
    for i in 0..n {
        let d = unit[(i + 1) % n] - unit[i];
        along_x += d.x.abs();
        along_z += d.y.abs();
    }
    let axis = usize::from(along_z < along_x);
    let intervals: Vec<(f64, f64)> = (0..n)
        .map(|i| {
            let (s, t) = (unit[i][axis], unit[(i + 1) % n][axis]);
            (s.min(t) - tol, s.max(t) + tol)
        })
        .collect();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_unstable_by(|&i, &j| intervals[i].0.total_cmp(&intervals[j].0));

    let mut best: Option<(usize, usize)> = None;
    // Edges whose interval may still overlap one that starts later.
    let mut active: Vec<usize> = Vec::new();
    for &e in &order {
        let start = intervals[e].0;
        active.retain(|&f| intervals[f].1 >= start);
        for &f in &active {
            let pair = (e.min(f), e.max(f));
            if best.is_none_or(|b| pair < b) && edges_touch(unit, pair.0, pair.1, tol) {
                best = Some(pair);
            }
        }
        active.push(e);
    }
    best
}
