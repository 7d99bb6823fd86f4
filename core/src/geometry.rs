//! Planar polygon geometry for the outline of a grasped object.
//!
//! In prehensile pushing the object is a simple polygon in the (x, z) plane
//! (z up) held between the gripper's fingers. Two questions come up again and
//! again: does the circular finger contact patch stay wholly inside the
//! outline (asked once per node by the planner, so [`Polygon::contains_disc`]
//! is allocation-free and linear), and which face of the outline does a
//! pusher lie on (so its inward normal can be used for the friction cone).
//! Objects may be non-convex (a T shape is the standard example), so nothing
//! here assumes convexity.
//!
//! A [`Polygon`] can only be built through [`Polygon::new`], which refuses
//! outlines that would make those answers meaningless (too few, too many,
//! non-finite or repeated vertices, zero area, clockwise order,
//! self-intersection) and merges straight runs of vertices into one edge;
//! every query can therefore rely on a simple, counter-clockwise outline with
//! distinct vertices and no straight angle. Units are the caller's (the core
//! uses metres): tolerances inside are relative to the outline's size.
//!
//! Validation is O(n log n) (the self-intersection sweep of `intersect.rs`);
//! the queries are O(n) per call.

mod intersect;
mod merge;
#[cfg(test)]
mod reference;

use intersect::{cross, edges_touch, first_self_intersection, point_segment_distance};
use nalgebra::Vector2;

/// A point (or vector) in the (x, z) plane: `.x` is x and `.y` is z (up).
pub type Point = Vector2<f64>;

/// Relative tolerance of validation and of "on the boundary": a fraction of
/// the bounding-box diagonal for lengths, of its square for areas. Small
/// enough never to reject a real outline, large enough to absorb rounding.
const REL_TOL: f64 = 1e-12;

/// Most vertices an outline may have. Validation would cope with more (it is
/// O(n log n)), but every patch and boundary query walks all edges and the
/// planner asks thousands of them; an outline this fine is a scan or a
/// tessellated curve that should be simplified before it is used.
pub const MAX_VERTICES: usize = 100_000;

/// Why a vertex list is not a valid object outline.
///
/// Indices refer to the vertex list given to [`Polygon::new`] (the file's,
/// for a scenario), not to the merged outline of [`Polygon::vertices`]. Edge
/// `i` runs from vertex `i` to vertex `i + 1` (mod the vertex count); where
/// straight runs were merged, it names the run's first edge.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PolygonError {
    /// Fewer than three vertices cannot enclose any area.
    #[error("needs at least 3 vertices, got {count}")]
    TooFewVertices {
        /// How many vertices were given.
        count: usize,
    },
    /// More than [`MAX_VERTICES`] vertices.
    #[error("has {count} vertices; at most {MAX_VERTICES} are accepted: simplify the outline")]
    TooManyVertices {
        /// How many vertices were given.
        count: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("vertex {index} is not finite")]
    NonFinite {
        /// The first offending vertex.
        index: usize,
    },
    /// A vertex coincides (within 1e-12 of the outline's size) with the one
    /// before it, cyclically: index 0 means the last vertex repeats the first,
    /// the usual result of closing the ring explicitly.
    #[error("{}", repeated_vertex_message(*.index))]
    RepeatedVertex {
        /// The later vertex of the coinciding pair.
        index: usize,
    },
    /// The outline encloses (next to) no area: all vertices on one line, or
    /// an area below 1e-12 of the bounding-box diagonal squared.
    #[error("has zero area")]
    ZeroArea,
    /// The signed (shoelace) area is negative.
    #[error("is clockwise; list the vertices counter-clockwise")]
    Clockwise,
    /// Two edges that are not neighbours touch or cross, or two neighbouring
    /// edges overlap (the outline folds back on itself).
    #[error("edges {edge_a} and {edge_b} cross or touch (the outline must not self-intersect)")]
    SelfIntersecting {
        /// The lower-numbered edge.
        edge_a: usize,
        /// The higher-numbered edge.
        edge_b: usize,
    },
}

/// Index 0 gets its own wording because "the previous one" of vertex 0 is the
/// last vertex, which readers would not guess from the plain message.
fn repeated_vertex_message(index: usize) -> String {
    if index == 0 {
        "ends by repeating vertex 0 (leave the closing vertex out: the edge back to vertex 0 is implied)"
            .to_owned()
    } else {
        format!(
            "has vertex {index} equal to vertex {} (consecutive vertices must differ)",
            index - 1
        )
    }
}

/// A simple, counter-clockwise polygon with no straight angles.
///
/// Simple means no edge touches another except a neighbour at their shared
/// vertex. Area, centroid, bounding box and the boundary tolerance are
/// computed once in [`Polygon::new`], so the queries only walk the edges.
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    vertices: Vec<Point>,
    area: f64,
    centroid: Point,
    min: Point,
    max: Point,
    /// Distance within which a point counts as on the boundary. Without it a
    /// point exactly on an edge would be in or out depending on rounding.
    boundary_tol: f64,
}

impl Polygon {
    /// Validates `vertices` (counter-clockwise, not closed: the last vertex
    /// is joined back to the first implicitly) and builds the polygon.
    ///
    /// Checks run in the order of the [`PolygonError`] variants, except that
    /// an outline whose vertices all lie on one line is reported as
    /// [`PolygonError::ZeroArea`] rather than as the fold-back it also is.
    /// Between the repeated-vertex check and the self-intersection test,
    /// every vertex that lies on the straight run through its neighbours
    /// (within 1e-12 of the outline's size, and between them, not where the
    /// outline turns back) is dropped, so each straight face is one edge:
    /// see [`Polygon::vertices`].
    ///
    /// Coordinates beyond about 1e150 in magnitude are accepted but make
    /// [`Polygon::signed_area`] overflow to infinity; the centroid stays finite.
    pub fn new(vertices: Vec<Point>) -> Result<Self, PolygonError> {
        let n = vertices.len();
        if n < 3 {
            return Err(PolygonError::TooFewVertices { count: n });
        }
        if n > MAX_VERTICES {
            return Err(PolygonError::TooManyVertices { count: n });
        }
        if let Some(index) = vertices.iter().position(|v| !is_finite(*v)) {
            return Err(PolygonError::NonFinite { index });
        }

        let (min, max) = bounding_box(&vertices);
        // Halving before subtracting keeps these finite even for coordinates
        // near f64::MAX, where `max - min` would overflow.
        let half = Point::new(max.x * 0.5 - min.x * 0.5, max.y * 0.5 - min.y * 0.5);
        let centre = Point::new(min.x * 0.5 + max.x * 0.5, min.y * 0.5 + max.y * 0.5);
        let scale = half.x.max(half.y);
        if scale <= 0.0 {
            // Every vertex is the same point.
            return Err(PolygonError::RepeatedVertex { index: 1 });
        }

        // Validate in coordinates centred on the box and scaled to [-1, 1]:
        // the tests become independent of units and of where the object sits,
        // and the shoelace sum does not lose digits to a far-away origin.
        let unit: Vec<Point> = vertices.iter().map(|v| (v - centre) / scale).collect();
        let diag = 2.0 * (half.x / scale).hypot(half.y / scale);
        let tol = REL_TOL * diag;

        for i in 0..n {
            let next = (i + 1) % n;
            if (unit[next] - unit[i]).norm() <= tol {
                return Err(PolygonError::RepeatedVertex { index: next });
            }
        }

        if all_collinear(&unit, tol) {
            return Err(PolygonError::ZeroArea);
        }

        // `kept[i]` is the given index of merged vertex `i`, ascending;
        // errors name given edges, found through it (`given_edges`).
        let kept = merge::merge_collinear(&unit, tol);
        if kept.len() < 3 {
            return Err(PolygonError::ZeroArea);
        }
        let merged: Vec<Point> = kept.iter().map(|&i| unit[i]).collect();
        if let Some(pair) = first_self_intersection(&merged, tol) {
            let (edge_a, edge_b) = given_edges(&unit, &kept, pair, tol);
            return Err(PolygonError::SelfIntersecting { edge_a, edge_b });
        }
        let unit = merged;
        let vertices: Vec<Point> = kept.iter().map(|&i| vertices[i]).collect();
        let n = unit.len();

        let mut twice_area = 0.0;
        let mut moment = Point::zeros();
        for i in 0..n {
            let (u, w) = (unit[i], unit[(i + 1) % n]);
            let c = cross(u, w);
            twice_area += c;
            moment += (u + w) * c;
        }
        let unit_area = 0.5 * twice_area;
        if unit_area.abs() < REL_TOL * diag * diag {
            return Err(PolygonError::ZeroArea);
        }
        if unit_area < 0.0 {
            return Err(PolygonError::Clockwise);
        }
        let area = unit_area * scale * scale;
        if area <= 0.0 {
            // Tiny coordinates (around 1e-160 and below): the area underflows,
            // and a polygon claiming zero area would break `signed_area() > 0`.
            return Err(PolygonError::ZeroArea);
        }
        let centroid = centre + moment * (scale / (6.0 * unit_area));
        // Dropped vertices lie between kept ones, so the box is the same up
        // to the tolerance; recomputed so that it is exactly the outline's.
        let (min, max) = bounding_box(&vertices);

        Ok(Self {
            vertices,
            area,
            centroid,
            min,
            max,
            boundary_tol: tol * scale,
        })
    }

    /// The vertices of the outline, counter-clockwise: those given to
    /// [`Polygon::new`], in the same order and with the same coordinates,
    /// less the ones merged away (vertices in the middle of a straight run).
    /// It starts at the first given vertex that was kept. For an outline
    /// without straight angles (every hand-made one) this is the list given.
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// End points of edge `i` (from vertex `i` to vertex `i + 1`); `i` is
    /// taken modulo the number of edges, so any index is valid.
    pub fn edge(&self, i: usize) -> (Point, Point) {
        let n = self.vertices.len();
        (self.vertices[i % n], self.vertices[(i + 1) % n])
    }

    /// Number of edges, equal to the number of (merged) vertices (at least 3).
    pub fn edge_count(&self) -> usize {
        self.vertices.len()
    }

    /// Area by the shoelace formula; always positive because clockwise
    /// outlines are refused.
    pub fn signed_area(&self) -> f64 {
        self.area
    }

    /// Centroid of the enclosed area (not the mean of the vertices, which
    /// shifts towards wherever vertices happen to cluster).
    pub fn centroid(&self) -> Point {
        self.centroid
    }

    /// Whether `p` is inside the polygon or on its boundary (within 1e-12 of
    /// the bounding-box diagonal). Works for non-convex outlines. Non-finite
    /// points are outside.
    pub fn contains(&self, p: Point) -> bool {
        if !is_finite(p) {
            return false;
        }
        let tol = self.boundary_tol;
        if p.x < self.min.x - tol
            || p.x > self.max.x + tol
            || p.y < self.min.y - tol
            || p.y > self.max.y + tol
        {
            return false;
        }
        self.disc_inside(p, 0.0)
    }

    /// Smallest distance from `p` to any edge segment; never negative, and
    /// the same whether `p` is inside or outside. NaN if `p` has a NaN
    /// coordinate, infinite if it is otherwise non-finite.
    pub fn distance_to_boundary(&self, p: Point) -> f64 {
        if p.x.is_nan() || p.y.is_nan() {
            return f64::NAN;
        }
        if !is_finite(p) {
            return f64::INFINITY;
        }
        (0..self.edge_count())
            .map(|i| {
                let (a, b) = self.edge(i);
                point_segment_distance(p, a, b)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The point of edge `i`'s segment (`i` modulo the edge count) closest
    /// to `p`.
    pub fn closest_on_edge(&self, i: usize, p: Point) -> Point {
        let (a, b) = self.edge(i);
        intersect::closest_on_segment(p, a, b)
    }

    /// The boundary point closest to `p`, with its edge's index (the lowest
    /// among equally close ones, e.g. at a vertex); `None` when `p` is not
    /// finite. What a point dragged onto the outline snaps to.
    pub fn closest_on_boundary(&self, p: Point) -> Option<(usize, Point)> {
        if !is_finite(p) {
            return None;
        }
        (0..self.edge_count())
            .map(|i| (i, self.closest_on_edge(i, p)))
            .min_by(|x, y| (x.1 - p).norm().total_cmp(&(y.1 - p).norm()))
    }

    /// Whether the whole closed disc of `radius` about `centre` lies inside
    /// the polygon: the centre is contained and no edge comes closer than
    /// `radius`. A negative, NaN or infinite radius, or a non-finite centre,
    /// gives `false`.
    ///
    /// Allocation-free and a single pass over the edges.
    pub fn contains_disc(&self, centre: Point, radius: f64) -> bool {
        self.disc_clearance(centre, radius).is_some()
    }

    /// [`contains_disc`](Self::contains_disc) with how much room is left:
    /// `Some(c)` when the disc is inside, `c ≥ 0` the distance from its rim
    /// to the nearest edge, so that the disc about any centre less than `c`
    /// from `centre` is inside too (a walk along a path need not test again
    /// until it has moved that far); `None` when it is not inside, or for
    /// the arguments `contains_disc` refuses. The same single pass.
    pub fn disc_clearance(&self, centre: Point, radius: f64) -> Option<f64> {
        if !is_finite(centre) || !radius.is_finite() || radius < 0.0 {
            return None;
        }
        self.disc_room(centre, radius)
    }

    /// Index of an edge containing the whole segment `a`–`b`, within `tol`
    /// distance (both end points within `tol` of that edge's segment).
    ///
    /// Checking the end points suffices: distance to a segment is convex, so
    /// every point between them is at least as close. When several edges
    /// qualify (a short segment at a corner) the closest wins, and among
    /// equals the lowest index. Non-finite input or a NaN `tol` gives `None`.
    pub fn edge_containing_segment(&self, a: Point, b: Point, tol: f64) -> Option<usize> {
        if !is_finite(a) || !is_finite(b) || tol.is_nan() {
            return None;
        }
        let mut best: Option<(usize, f64)> = None;
        for i in 0..self.edge_count() {
            let (p, q) = self.edge(i);
            let worst = point_segment_distance(a, p, q).max(point_segment_distance(b, p, q));
            if worst <= tol && best.is_none_or(|(_, w)| worst < w) {
                best = Some((i, worst));
            }
        }
        best.map(|(i, _)| i)
    }

    /// Unit inward normal of edge `i` (`i` modulo the edge count): for a
    /// counter-clockwise outline the interior lies to the left of each edge,
    /// so this is the edge direction (dx, dz) turned a quarter left,
    /// (-dz, dx), normalised.
    pub fn inward_normal(&self, i: usize) -> Point {
        let (a, b) = self.edge(i);
        let mut d = b - a;
        if !is_finite(d) {
            // Huge coordinates of opposite sign: halve first.
            d = b * 0.5 - a * 0.5;
        }
        // Dividing by the largest component first keeps the norm from
        // overflowing or underflowing at extreme scales.
        let m = d.x.abs().max(d.y.abs());
        if m <= 0.0 {
            // Unreachable for a validated polygon (its vertices are distinct);
            // a zero vector is the least surprising answer.
            return Point::zeros();
        }
        let d = d / m;
        let d = d / d.norm();
        Point::new(-d.y, d.x)
    }

    /// Radius of gyration of the enclosed area about `p`: `sqrt(J_p / A)`
    /// with `J_p = ∫|r − p|² dA`. The natural length for comparing a rotation
    /// rate with a speed on this object.
    pub fn radius_of_gyration(&self, p: Point) -> f64 {
        let v = &self.vertices;
        let mut j = 0.0;
        for i in 0..v.len() {
            let (a, b) = (v[i] - p, v[(i + 1) % v.len()] - p);
            let cross = a.x * b.y - b.x * a.y;
            j += cross * (a.x * a.x + a.x * b.x + b.x * b.x + a.y * a.y + a.y * b.y + b.y * b.y);
        }
        (j / 12.0 / self.area).sqrt()
    }

    /// Axis-aligned bounding box as (min corner, max corner).
    pub fn bounds(&self) -> (Point, Point) {
        (self.min, self.max)
    }

    /// One pass over the edges answering both halves of "disc inside":
    /// is the centre inside or on the boundary, and is every edge at least
    /// `radius` away. With `radius` 0 this is plain point containment.
    ///
    /// Points within the boundary tolerance are settled by distance, which
    /// is what makes the crossing test safe: only points clearly off every
    /// edge reach it, and for them the orientation signs are reliable.
    fn disc_inside(&self, p: Point, radius: f64) -> bool {
        self.disc_room(p, radius).is_some()
    }

    /// [`disc_inside`](Self::disc_inside) with the room left between the
    /// disc's rim and the nearest edge (`Some`, never negative) when it is
    /// inside.
    fn disc_room(&self, p: Point, radius: f64) -> Option<f64> {
        let mut on_boundary = false;
        let mut inside = false;
        let mut nearest = f64::INFINITY;
        for i in 0..self.edge_count() {
            let (a, b) = self.edge(i);
            let d = point_segment_distance(p, a, b);
            if d < radius {
                return None;
            }
            nearest = nearest.min(d);
            if d <= self.boundary_tol {
                on_boundary = true;
                continue;
            }
            // Ray from p towards +x; half-open in z so a ray through a vertex
            // counts once. Even-odd rather than winding: identical for a
            // simple outline and a bool cannot overflow.
            let upward = a.y <= p.y && p.y < b.y;
            let downward = b.y <= p.y && p.y < a.y;
            if upward || downward {
                let side = cross(b - a, p - a);
                // Left of an upward edge or right of a downward one means the
                // edge crosses the ray to the right of p.
                if (upward && side > 0.0) || (downward && side < 0.0) {
                    inside = !inside;
                }
            }
        }
        (inside || on_boundary).then_some(nearest - radius)
    }
}

fn is_finite(p: Point) -> bool {
    p.x.is_finite() && p.y.is_finite()
}

fn bounding_box(vertices: &[Point]) -> (Point, Point) {
    let mut min = Point::repeat(f64::INFINITY);
    let mut max = Point::repeat(f64::NEG_INFINITY);
    for v in vertices {
        min = min.inf(v);
        max = max.sup(v);
    }
    (min, max)
}

/// Most pairs of given edges [`given_edges`] tests: enough for any straight
/// faces a CAD file splits, few enough to stay instant (two runs of 1000).
const MAX_REFINED_PAIRS: usize = 1_000_000;

/// The given edges to name for the touching merged edges `(a, b)`: the
/// lowest pair of given edges within those two runs that touch, so the
/// message names two edges of the file that really do touch. Without merged
/// vertices that is `(a, b)` itself, the all-pairs test's answer. With them
/// it can differ from what the all-pairs test on the given outline would
/// name (that may lie in another pair of runs, which the sweep did not
/// report first), but it is never a pair that does not touch. Where the runs
/// are too long to search, or the touch appears only once merged (within the
/// tolerance), the runs' first edges.
fn given_edges(unit: &[Point], kept: &[usize], (a, b): (usize, usize), tol: f64) -> (usize, usize) {
    let n = unit.len();
    // Given edges of merged edge `m`: from its first vertex up to, not
    // including, the next kept one; the last run wraps past vertex n - 1.
    let run = |m: usize| {
        let end = kept.get(m + 1).copied().unwrap_or(kept[0] + n);
        (kept[m]..end).map(move |i| i % n)
    };
    let first = (kept[a], kept[b]);
    if run(a).len() * run(b).len() > MAX_REFINED_PAIRS {
        return first;
    }
    let mut best: Option<(usize, usize)> = None;
    for i in run(a) {
        for j in run(b) {
            let pair = (i.min(j), i.max(j));
            if best.is_none_or(|b| pair < b) && edges_touch(unit, pair.0, pair.1, tol) {
                best = Some(pair);
            }
        }
    }
    best.unwrap_or((first.0.min(first.1), first.0.max(first.1)))
}

/// Whether every vertex lies within `tol` of the line through vertex 0 and
/// the vertex farthest from it (the longest chord from 0 gives the most
/// reliable direction).
fn all_collinear(unit: &[Point], tol: f64) -> bool {
    let Some(&origin) = unit.first() else {
        return true;
    };
    let mut axis = Point::zeros();
    for u in unit {
        let d = u - origin;
        if d.norm_squared() > axis.norm_squared() {
            axis = d;
        }
    }
    let len = axis.norm();
    unit.iter().all(|u| cross(axis, u - origin).abs() <= tol * len)
}

#[cfg(test)]
mod tests;
