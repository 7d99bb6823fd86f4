//! Merging runs of collinear vertices into one edge.
//!
//! CAD exports split straight faces at points that are not corners (where a
//! fillet was removed, where two sketch lines met). Left in, such a vertex
//! cuts a face in two and a line pusher spanning it lies on no single edge.
//! [`merge_collinear`] drops every vertex that lies, within the tolerance, on
//! the chord of the run it belongs to and between its neighbours along it.
//! A vertex where the outline turns back along itself (a fold-back) is not
//! "between" and is kept, so the self-intersection test still refuses it.

use super::Point;
use super::intersect::cross;

/// Indices (ascending) of the vertices of `unit` that remain once every
/// straight run is one edge. `unit` must have distinct consecutive vertices
/// (more than `tol` apart) and not lie on one line.
///
/// A run from a kept vertex `P` grows while every vertex dropped into it is
/// within `tol` of the line from `P` to the run's current end and the run
/// advances along that line at every step. Testing each dropped vertex
/// against its *local* chord only would let a gently curving polyline (each
/// vertex within `tol` of its neighbours' chord) collapse into one edge far
/// from its middle vertices; instead each dropped vertex `v` narrows a cone
/// of directions from `P` (half-angle `asin(tol / |v − P|)` about `v − P`)
/// that the run's end must stay in, so the whole run stays within `tol` of
/// its chord in O(1) per vertex.
///
/// The walk starts at the lexicographically lowest vertex, a corner of the
/// convex hull, which cannot be the middle of a straight run.
pub(super) fn merge_collinear(unit: &[Point], tol: f64) -> Vec<usize> {
    let n = unit.len();
    let start = (0..n)
        .min_by(|&i, &j| {
            unit[i]
                .x
                .total_cmp(&unit[j].x)
                .then(unit[i].y.total_cmp(&unit[j].y))
        })
        .unwrap_or(0);
    let mut kept = Vec::with_capacity(n);
    kept.push(start);
    let mut run = Run::new(unit[start]);
    let mut last = (start + 1) % n;
    for k in 2..=n {
        // The candidate end; the last one is `start` again, closing the ring.
        let end = (start + k) % n;
        if !run.extend(unit[last], unit[end], tol) {
            kept.push(last);
            run = Run::new(unit[last]);
        }
        last = end;
    }
    kept.sort_unstable();
    kept
}

/// A straight run being grown from its first vertex.
struct Run {
    /// The run's first vertex (kept).
    from: Point,
    /// The last vertex dropped into the run, or `from`.
    prev: Point,
    /// Directions from `from` the run's end may take, as (clockwise,
    /// counter-clockwise) boundary unit vectors; `None` before the first
    /// vertex is dropped (any direction).
    cone: Option<(Point, Point)>,
}

impl Run {
    fn new(from: Point) -> Self {
        Self {
            from,
            prev: from,
            cone: None,
        }
    }

    /// Drops `mid` into the run if the run may then end at `end`: `mid` (and
    /// every vertex dropped before) within `tol` of the line `from`–`end`,
    /// and the run advancing along it through `prev`, `mid` and `end`.
    fn extend(&mut self, mid: Point, end: Point, tol: f64) -> bool {
        let d = mid - self.from;
        let r = d.norm();
        if r <= tol {
            return false;
        }
        let s = tol / r;
        let c = (1.0 - s * s).sqrt();
        let dir = d / r;
        let cw = Point::new(c * dir.x + s * dir.y, c * dir.y - s * dir.x);
        let ccw = Point::new(c * dir.x - s * dir.y, c * dir.y + s * dir.x);
        let (cw, ccw) = match self.cone {
            None => (cw, ccw),
            // Intersect: the more counter-clockwise of the clockwise
            // boundaries, the more clockwise of the counter-clockwise ones.
            Some((lo, hi)) => (
                if cross(lo, cw) > 0.0 { cw } else { lo },
                if cross(hi, ccw) < 0.0 { ccw } else { hi },
            ),
        };
        let u = end - self.from;
        // Every cone here is narrower than a half-turn, so two half-plane
        // tests pick out exactly the wedge between the boundaries.
        let inside = cross(cw, ccw) >= 0.0 && cross(cw, u) >= 0.0 && cross(u, ccw) >= 0.0;
        let advances = (mid - self.prev).dot(&u) > 0.0 && (end - mid).dot(&u) > 0.0;
        if inside && advances {
            self.cone = Some((cw, ccw));
            self.prev = mid;
            true
        } else {
            false
        }
    }
}
