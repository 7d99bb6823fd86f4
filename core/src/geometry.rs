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
//! outlines that would make those answers meaningless (too few, non-finite or
//! repeated vertices, zero area, clockwise order, self-intersection); every
//! query can therefore rely on a simple, counter-clockwise outline with
//! distinct vertices. Units are the caller's (the core uses metres):
//! tolerances inside are relative to the outline's size.

use nalgebra::Vector2;

/// A point (or vector) in the (x, z) plane: `.x` is x and `.y` is z (up).
pub type Point = Vector2<f64>;

/// Relative tolerance of validation and of "on the boundary": a fraction of
/// the bounding-box diagonal for lengths, of its square for areas. Small
/// enough never to reject a real outline, large enough to absorb rounding.
const REL_TOL: f64 = 1e-12;

/// Why a vertex list is not a valid object outline.
///
/// Edge `i` runs from vertex `i` to vertex `i + 1` (mod the vertex count).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PolygonError {
    /// Fewer than three vertices cannot enclose any area.
    #[error("needs at least 3 vertices, got {count}")]
    TooFewVertices {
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
        "the last vertex repeats vertex 0 (do not close the outline by repeating the first vertex)".to_owned()
    } else {
        format!("vertex {index} repeats the previous one")
    }
}

/// A simple, counter-clockwise polygon.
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
    ///
    /// Coordinates beyond about 1e150 in magnitude are accepted but make
    /// [`Polygon::signed_area`] overflow to infinity; the centroid stays finite.
    pub fn new(vertices: Vec<Point>) -> Result<Self, PolygonError> {
        let n = vertices.len();
        if n < 3 {
            return Err(PolygonError::TooFewVertices { count: n });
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

        if let Some((edge_a, edge_b)) = first_self_intersection(&unit, tol) {
            return Err(PolygonError::SelfIntersecting { edge_a, edge_b });
        }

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

        Ok(Self {
            vertices,
            area,
            centroid,
            min,
            max,
            boundary_tol: tol * scale,
        })
    }

    /// The vertices, counter-clockwise, as given to [`Polygon::new`].
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// End points of edge `i` (from vertex `i` to vertex `i + 1`); `i` is
    /// taken modulo the number of edges, so any index is valid.
    pub fn edge(&self, i: usize) -> (Point, Point) {
        let n = self.vertices.len();
        (self.vertices[i % n], self.vertices[(i + 1) % n])
    }

    /// Number of edges, equal to the number of vertices (at least 3).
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

    /// Whether the whole closed disc of `radius` about `centre` lies inside
    /// the polygon: the centre is contained and no edge comes closer than
    /// `radius`. A negative, NaN or infinite radius, or a non-finite centre,
    /// gives `false`.
    ///
    /// Allocation-free and a single pass over the edges.
    pub fn contains_disc(&self, centre: Point, radius: f64) -> bool {
        if !is_finite(centre) || !radius.is_finite() || radius < 0.0 {
            return false;
        }
        self.disc_inside(centre, radius)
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
        let mut on_boundary = false;
        let mut inside = false;
        for i in 0..self.edge_count() {
            let (a, b) = self.edge(i);
            let d = point_segment_distance(p, a, b);
            if d < radius {
                return false;
            }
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
        inside || on_boundary
    }
}

/// z-component of the 3-D cross product: twice the signed area of the
/// triangle (0, u, w), positive when w is counter-clockwise of u.
fn cross(u: Point, w: Point) -> f64 {
    u.x * w.y - u.y * w.x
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

fn point_segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let d = b - a;
    let len2 = d.norm_squared();
    // A zero length only arises from underflow at extreme scales; the
    // distance to `a` is then the right answer.
    let t = if len2 > 0.0 {
        ((p - a).dot(&d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + d * t)).norm()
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

/// First pair of edges (lower index first) that touch where they should not,
/// or `None` for a simple outline. O(n²), fine for hand-made outlines.
///
/// Neighbouring edges share a vertex, so they always "touch"; for them the
/// question is whether either one's far end lies on the other, i.e. the
/// outline doubles back along itself.
fn first_self_intersection(unit: &[Point], tol: f64) -> Option<(usize, usize)> {
    let n = unit.len();
    for a in 0..n {
        let (p0, p1) = (unit[a], unit[(a + 1) % n]);
        for b in (a + 1)..n {
            let (q0, q1) = (unit[b], unit[(b + 1) % n]);
            let touching = if b == a + 1 {
                // Shared vertex p1 == q0.
                point_segment_distance(p0, q0, q1) <= tol || point_segment_distance(q1, p0, p1) <= tol
            } else if a == 0 && b == n - 1 {
                // Shared vertex p0 == q1.
                point_segment_distance(p1, q0, q1) <= tol || point_segment_distance(q0, p0, p1) <= tol
            } else {
                segment_distance(p0, p1, q0, q1) <= tol
            };
            if touching {
                return Some((a, b));
            }
        }
    }
    None
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn pt(x: f64, z: f64) -> Point {
        Point::new(x, z)
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
    }

    fn close_pt(a: Point, b: Point) -> bool {
        close(a.x, b.x) && close(a.y, b.y)
    }

    fn unit_square() -> Polygon {
        Polygon::new(vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)]).unwrap()
    }

    /// Bar [-35, 10]..[35, 25] on a stem [-12.5, -25]..[12.5, 10], one CCW outline.
    fn t_vertices() -> Vec<Point> {
        vec![
            pt(-12.5, -25.0),
            pt(12.5, -25.0),
            pt(12.5, 10.0),
            pt(35.0, 10.0),
            pt(35.0, 25.0),
            pt(-35.0, 25.0),
            pt(-35.0, 10.0),
            pt(-12.5, 10.0),
        ]
    }

    fn t_shape() -> Polygon {
        Polygon::new(t_vertices()).unwrap()
    }

    #[test]
    fn square_basic_properties() {
        let sq = unit_square();
        assert_eq!(sq.edge_count(), 4);
        assert_eq!(sq.vertices().len(), 4);
        assert!(close(sq.signed_area(), 1.0));
        assert!(close_pt(sq.centroid(), pt(0.5, 0.5)));
        assert_eq!(sq.bounds(), (pt(0.0, 0.0), pt(1.0, 1.0)));
        assert_eq!(sq.edge(1), (pt(1.0, 0.0), pt(1.0, 1.0)));
        // Index wraps.
        assert_eq!(sq.edge(5), sq.edge(1));
        assert_eq!(sq.edge(3), (pt(0.0, 1.0), pt(0.0, 0.0)));
    }

    #[test]
    fn t_area_and_centroid_match_hand_computation() {
        let t = t_shape();
        // Bar 70 x 15 centred at z = 17.5; stem 25 x 35 centred at z = -7.5.
        let (bar_area, bar_z) = (70.0 * 15.0, 17.5);
        let (stem_area, stem_z) = (25.0 * 35.0, -7.5);
        let area = bar_area + stem_area;
        let z = (bar_area * bar_z + stem_area * stem_z) / area;
        assert!(close(t.signed_area(), area), "area {}", t.signed_area());
        assert!(close_pt(t.centroid(), pt(0.0, z)), "centroid {:?}", t.centroid());
        // The vertex mean (z = 5) is a different point; make sure we did not
        // compute that instead.
        let mean_z = t_vertices().iter().map(|v| v.y).sum::<f64>() / 8.0;
        assert!(!close(t.centroid().y, mean_z));
    }

    #[test]
    fn centroid_is_independent_of_offset_and_scale() {
        let shifted: Vec<Point> = t_vertices().iter().map(|v| v * 1e-3 + pt(1e4, -2e4)).collect();
        let t = Polygon::new(shifted).unwrap();
        let expected = t_shape().centroid() * 1e-3 + pt(1e4, -2e4);
        assert!((t.centroid() - expected).norm() < 1e-9);
        assert!((t.signed_area() - 1925.0e-6).abs() < 1e-12);
    }

    #[test]
    fn t_contains_bar_stem_boundary_but_not_notch() {
        let t = t_shape();
        assert!(t.contains(pt(0.0, 20.0)), "bar centre");
        assert!(t.contains(pt(30.0, 20.0)), "bar right end");
        assert!(t.contains(pt(-30.0, 12.0)), "bar left end");
        assert!(t.contains(pt(0.0, -20.0)), "stem");
        assert!(!t.contains(pt(20.0, 0.0)), "right notch");
        assert!(!t.contains(pt(-20.0, 0.0)), "left notch");
        assert!(!t.contains(pt(0.0, 30.0)), "above");
        assert!(!t.contains(pt(40.0, 20.0)), "right of the bar");
        // Boundary: faces and corners, convex and concave.
        assert!(t.contains(pt(35.0, 15.0)));
        assert!(t.contains(pt(0.0, -25.0)));
        assert!(t.contains(pt(20.0, 10.0)));
        assert!(t.contains(pt(12.5, 10.0)));
        assert!(t.contains(pt(-35.0, 25.0)));
        // Rays from these run exactly along horizontal edges and through
        // their vertices, the classic trap for crossing tests.
        assert!(t.contains(pt(0.0, 10.0)));
        assert!(!t.contains(pt(-30.0, -25.0)));
        assert!(!t.contains(pt(30.0, -25.0)));
        assert!(!t.contains(pt(-30.0, 0.0)));
    }

    #[test]
    fn contains_rejects_non_finite_points() {
        let t = t_shape();
        assert!(!t.contains(pt(f64::NAN, 0.0)));
        assert!(!t.contains(pt(0.0, f64::INFINITY)));
        assert!(t.distance_to_boundary(pt(f64::NAN, 0.0)).is_nan());
        let far = t.distance_to_boundary(pt(f64::NEG_INFINITY, 0.0));
        assert!(far.is_infinite() && far > 0.0);
    }

    #[test]
    fn distance_to_boundary_inside_and_outside() {
        let t = t_shape();
        assert!(close(t.distance_to_boundary(pt(0.0, 17.5)), 7.5));
        assert!(close(t.distance_to_boundary(pt(0.0, -20.0)), 5.0));
        // In the notch the nearest boundary is the stem's side or the bar's underside.
        assert!(close(t.distance_to_boundary(pt(20.0, 0.0)), 7.5));
        assert!(close(t.distance_to_boundary(pt(35.0, 15.0)), 0.0));
        // Nearest to a corner, not to a line through an edge.
        assert!(close(t.distance_to_boundary(pt(38.0, 29.0)), 5.0));
    }

    #[test]
    fn contains_disc_deep_in_bar_but_not_into_notch() {
        let t = t_shape();
        assert!(t.contains_disc(pt(0.0, 17.5), 7.0));
        assert!(!t.contains_disc(pt(0.0, 17.5), 8.0), "pokes out of the top");
        // Centre inside the bar, disc dips below z = 10 into the notch.
        let centre = pt(20.0, 12.0);
        assert!(t.contains(centre));
        assert!(!t.contains_disc(centre, 3.0));
        assert!(t.contains_disc(centre, 1.5));
        // A zero radius is plain containment.
        assert!(t.contains_disc(pt(35.0, 15.0), 0.0));
        assert!(!t.contains_disc(pt(20.0, 0.0), 0.0));
        // Centre outside: no radius makes the disc inside.
        assert!(!t.contains_disc(pt(20.0, 0.0), 1.0));
    }

    #[test]
    fn contains_disc_refuses_bad_radius_and_centre() {
        let sq = unit_square();
        assert!(sq.contains_disc(pt(0.5, 0.5), 0.4));
        assert!(!sq.contains_disc(pt(0.5, 0.5), -0.1));
        assert!(!sq.contains_disc(pt(0.5, 0.5), f64::NAN));
        assert!(!sq.contains_disc(pt(0.5, 0.5), f64::INFINITY));
        assert!(!sq.contains_disc(pt(f64::NAN, 0.5), 0.1));
    }

    #[test]
    fn clockwise_refused() {
        let mut v = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
        v.reverse();
        assert_eq!(Polygon::new(v), Err(PolygonError::Clockwise));
        let mut t = t_vertices();
        t.reverse();
        assert_eq!(Polygon::new(t), Err(PolygonError::Clockwise));
    }

    #[test]
    fn bow_tie_refused() {
        let v = vec![pt(0.0, 0.0), pt(1.0, 1.0), pt(1.0, 0.0), pt(0.0, 1.0)];
        assert_eq!(
            Polygon::new(v),
            Err(PolygonError::SelfIntersecting { edge_a: 0, edge_b: 2 })
        );
        // An unequal bow-tie has non-zero signed area, so only the
        // intersection test can catch it.
        let v = vec![pt(0.0, 0.0), pt(2.0, 2.0), pt(2.0, 0.0), pt(0.0, 1.0)];
        assert!(matches!(
            Polygon::new(v),
            Err(PolygonError::SelfIntersecting { .. })
        ));
    }

    #[test]
    fn touching_and_folding_outlines_refused() {
        // Vertex 4 touches edge 0 from above.
        let v = vec![
            pt(0.0, 0.0),
            pt(4.0, 0.0),
            pt(4.0, 2.0),
            pt(3.0, 2.0),
            pt(2.0, 0.0),
            pt(1.0, 2.0),
            pt(0.0, 2.0),
        ];
        assert!(matches!(
            Polygon::new(v),
            Err(PolygonError::SelfIntersecting { .. })
        ));
        // Edge 2 runs back along edge 1.
        let v = vec![
            pt(0.0, 0.0),
            pt(2.0, 0.0),
            pt(2.0, 2.0),
            pt(2.0, 1.0),
            pt(0.0, 1.0),
        ];
        assert_eq!(
            Polygon::new(v),
            Err(PolygonError::SelfIntersecting { edge_a: 1, edge_b: 2 })
        );
    }

    #[test]
    fn collinear_and_flat_refused() {
        let v = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(2.0, 0.0)];
        assert_eq!(Polygon::new(v), Err(PolygonError::ZeroArea));
        let v = vec![pt(0.0, 0.0), pt(1.0, 1.0), pt(3.0, 3.0), pt(2.0, 2.0)];
        assert_eq!(Polygon::new(v), Err(PolygonError::ZeroArea));
        // Not exactly collinear, but far too thin to be an object.
        let v = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(0.5, 1e-13)];
        assert_eq!(Polygon::new(v), Err(PolygonError::ZeroArea));
    }

    #[test]
    fn non_finite_refused() {
        let v = vec![pt(0.0, 0.0), pt(1.0, f64::NAN), pt(1.0, 1.0)];
        assert_eq!(Polygon::new(v), Err(PolygonError::NonFinite { index: 1 }));
        let v = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(f64::INFINITY, 1.0)];
        assert_eq!(Polygon::new(v), Err(PolygonError::NonFinite { index: 2 }));
    }

    #[test]
    fn repeated_vertex_refused() {
        let v = vec![
            pt(0.0, 0.0),
            pt(1.0, 0.0),
            pt(1.0, 1.0),
            pt(1.0, 1.0),
            pt(0.0, 1.0),
        ];
        assert_eq!(Polygon::new(v), Err(PolygonError::RepeatedVertex { index: 3 }));
        // Closing the ring explicitly.
        let v = vec![
            pt(0.0, 0.0),
            pt(1.0, 0.0),
            pt(1.0, 1.0),
            pt(0.0, 1.0),
            pt(0.0, 0.0),
        ];
        assert_eq!(Polygon::new(v), Err(PolygonError::RepeatedVertex { index: 0 }));
        let v = vec![pt(2.0, 2.0); 3];
        assert!(matches!(
            Polygon::new(v),
            Err(PolygonError::RepeatedVertex { .. })
        ));
    }

    #[test]
    fn too_few_vertices_refused() {
        assert_eq!(
            Polygon::new(vec![pt(0.0, 0.0), pt(1.0, 0.0)]),
            Err(PolygonError::TooFewVertices { count: 2 })
        );
        assert_eq!(
            Polygon::new(Vec::new()),
            Err(PolygonError::TooFewVertices { count: 0 })
        );
    }

    #[test]
    fn error_messages_read_well() {
        let msg = |e: PolygonError| e.to_string();
        assert_eq!(
            msg(PolygonError::TooFewVertices { count: 2 }),
            "needs at least 3 vertices, got 2"
        );
        assert_eq!(
            msg(PolygonError::NonFinite { index: 3 }),
            "vertex 3 is not finite"
        );
        assert_eq!(
            msg(PolygonError::RepeatedVertex { index: 4 }),
            "vertex 4 repeats the previous one"
        );
        assert!(msg(PolygonError::RepeatedVertex { index: 0 }).contains("repeats vertex 0"));
        assert_eq!(msg(PolygonError::ZeroArea), "has zero area");
        assert_eq!(
            msg(PolygonError::Clockwise),
            "is clockwise; list the vertices counter-clockwise"
        );
        assert_eq!(
            msg(PolygonError::SelfIntersecting { edge_a: 1, edge_b: 3 }),
            "edges 1 and 3 cross or touch (the outline must not self-intersect)"
        );
    }

    #[test]
    fn edge_containing_segment_finds_faces() {
        let sq = unit_square();
        // Edge 3 runs from (0, 1) down to (0, 0): the left face.
        assert_eq!(
            sq.edge_containing_segment(pt(0.0, 0.2), pt(0.0, 0.8), 1e-9),
            Some(3)
        );
        // Slightly off the face but within tolerance, and reversed.
        assert_eq!(
            sq.edge_containing_segment(pt(1e-7, 0.8), pt(-1e-7, 0.2), 1e-6),
            Some(3)
        );
        // Reaching the corner still belongs to the left face alone.
        assert_eq!(
            sq.edge_containing_segment(pt(0.0, 0.0), pt(0.0, 0.5), 1e-9),
            Some(3)
        );
        assert_eq!(
            sq.edge_containing_segment(pt(0.2, 0.0), pt(0.9, 0.0), 1e-9),
            Some(0)
        );
        // Across the bottom-left corner: each end is on a different face.
        assert_eq!(sq.edge_containing_segment(pt(0.0, 0.5), pt(0.5, 0.0), 1e-6), None);
        // Running past the end of the face.
        assert_eq!(sq.edge_containing_segment(pt(0.0, 0.5), pt(0.0, 1.5), 1e-6), None);
        assert_eq!(
            sq.edge_containing_segment(pt(0.0, 0.2), pt(0.0, 0.8), f64::NAN),
            None
        );
    }

    #[test]
    fn inward_normals_point_inside() {
        let sq = unit_square();
        assert!(close_pt(sq.inward_normal(0), pt(0.0, 1.0)));
        assert!(close_pt(sq.inward_normal(1), pt(-1.0, 0.0)));
        assert!(close_pt(sq.inward_normal(3), pt(1.0, 0.0)));
        let t = t_shape();
        for i in 0..t.edge_count() {
            let n = t.inward_normal(i);
            assert!(close(n.norm(), 1.0));
            let (a, b) = t.edge(i);
            let mid = (a + b) * 0.5;
            assert!(t.contains(mid + n * 0.5), "edge {i} inward");
            assert!(!t.contains(mid - n * 0.5), "edge {i} outward");
        }
    }

    #[test]
    fn extreme_scales_do_not_panic() {
        let big: Vec<Point> = t_vertices().iter().map(|v| v * 1e300).collect();
        let t = Polygon::new(big).unwrap();
        assert!(t.signed_area() > 0.0);
        assert!(t.centroid().x.is_finite() && t.centroid().y.is_finite());
        assert!(close(t.inward_normal(0).norm(), 1.0));
        let _ = t.contains(pt(0.0, 1e301));
        let _ = t.contains_disc(pt(0.0, 1e301), 1e300);
        let _ = t.distance_to_boundary(pt(f64::MAX, -f64::MAX));

        let tiny: Vec<Point> = t_vertices().iter().map(|v| v * 1e-300).collect();
        assert_eq!(Polygon::new(tiny), Err(PolygonError::ZeroArea));
        let small: Vec<Point> = t_vertices().iter().map(|v| v * 1e-100).collect();
        let t = Polygon::new(small).unwrap();
        assert!(t.contains(pt(0.0, 20e-100)));
        assert!(!t.contains(pt(20e-100, 0.0)));
    }

    #[test]
    fn radius_of_gyration_of_a_rectangle() {
        // J = A (w² + h²) / 12 about the centre.
        let r = Polygon::new(vec![
            Point::new(-40.0, -19.0),
            Point::new(40.0, -19.0),
            Point::new(40.0, 19.0),
            Point::new(-40.0, 19.0),
        ])
        .unwrap();
        let expect = ((80.0f64 * 80.0 + 38.0 * 38.0) / 12.0).sqrt();
        assert!((r.radius_of_gyration(Point::zeros()) - expect).abs() < 1e-9);
        // Parallel axes: J_p = J_c + A |p − c|².
        let off = (expect * expect + 25.0).sqrt();
        assert!((r.radius_of_gyration(Point::new(3.0, 4.0)) - off).abs() < 1e-9);
    }
}
