//! The outline edited on the picture: a vertex dragged (it snaps to a
//! [`SNAP_MM`] grid, so hand-made edges come out straight), a vertex
//! inserted where a click on an edge's "+" says, and a vertex deleted by a
//! double-click. The pushers on the faces that change go with them: on a
//! moved vertex's two faces each contact keeps its place along its face (as
//! a fraction of the face's length) and takes the face's new normal; on a
//! deleted vertex's faces each contact goes to the closest point of the
//! face that replaces them.
//!
//! These work on the file's own vertex list (`object.polygon`, mm), not the
//! core's polygon: the core merges a vertex in the middle of a straight run
//! (`Polygon::new`), and a vertex just inserted is one until it is dragged.

use super::{Handle, Place, from_mm, normal_file, round_to, to_mm};
use motioncone_core::scenario::ScenarioFile;
use motioncone_core::scenario::file::PusherFile;
use motioncone_core::spatial::Vec2;

/// The grid a dragged vertex snaps to (mm).
pub const SNAP_MM: f64 = 0.5;
/// Within this of a face (mm) a pusher's point is on it: the file format's
/// tolerance of "on the outline" (DESIGN §5.4).
const ON_FACE_MM: f64 = 1e-3;
/// The shortest free stretch of an edge that gets a "+" (mm): a vertex
/// squeezed between two pushers could not be dragged without one of them.
const MIN_STRETCH_MM: f64 = 2.0;

/// A point of the file, mm.
pub(super) type Mm = [f64; 2];

pub(super) fn lerp(a: Mm, b: Mm, t: f64) -> Mm {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
}

/// Where `p` lies along the segment `a`–`b`, as a fraction of its length,
/// if it lies on it.
pub(super) fn along(a: Mm, b: Mm, p: Mm) -> Option<f64> {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    if len2 == 0.0 {
        return None;
    }
    let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0);
    let q = lerp(a, b, t);
    ((q[0] - p[0]).hypot(q[1] - p[1]) <= ON_FACE_MM).then_some(t)
}

/// The inward normal of the counter-clockwise outline's face `a`–`b`.
pub(super) fn inward(a: Mm, b: Mm) -> Vec2 {
    let d = (from_mm(b) - from_mm(a)).normalize();
    Vec2::new(-d.y, d.x)
}

/// A point the file writes: a ten-thousandth of a millimetre, far inside
/// the format's tolerance of "on the outline".
pub(super) fn tidy(p: Mm) -> Mm {
    p.map(|v| round_to(v, 1e-4))
}

/// The file's edge `k`: from vertex `k` to the next one.
pub(super) fn edge(poly: &[Mm], k: usize) -> (Mm, Mm) {
    (poly[k], poly[(k + 1) % poly.len()])
}

/// A pusher's contact points in the file, `a` and `b` or `at`.
fn points_mut(p: &mut PusherFile) -> impl Iterator<Item = &mut Mm> {
    [p.a.as_mut(), p.b.as_mut(), p.at.as_mut()].into_iter().flatten()
}

/// The longest stretch of edge `k` free of every pusher's contact, as
/// fractions of the edge, if it is at least `MIN_STRETCH_MM` long.
pub fn free_stretch(file: &ScenarioFile, k: usize) -> Option<(f64, f64)> {
    let poly = &file.object.polygon;
    let (a, b) = edge(poly, k);
    let mut taken: Vec<(f64, f64)> = Vec::new();
    for p in &file.pusher {
        let ts: Vec<f64> = [p.a, p.b, p.at]
            .into_iter()
            .flatten()
            .filter_map(|q| along(a, b, q))
            .collect();
        if let (Some(lo), Some(hi)) = (
            ts.iter().copied().reduce(f64::min),
            ts.iter().copied().reduce(f64::max),
        ) {
            taken.push((lo, hi));
        }
    }
    taken.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut best: Option<(f64, f64)> = None;
    let mut from = 0.0;
    for (lo, hi) in taken.into_iter().chain([(1.0, 1.0)]) {
        if best.is_none_or(|(s, e)| lo - from > e - s) {
            best = Some((from, lo));
        }
        from = f64::max(from, hi);
    }
    let length = (b[0] - a[0]).hypot(b[1] - a[1]);
    best.filter(|(s, e)| (e - s) * length >= MIN_STRETCH_MM)
}

/// The most vertices an outline may have for its vertices to be edited on
/// screen: beyond it (a traced CAD outline of thousands) the handles would
/// cover the picture and cost more than a frame, so the outline is edited
/// in its file; the pushers, the patch and the poses stay draggable.
pub const MAX_EDITABLE_VERTICES: usize = 1000;

/// The outline's handles: each vertex, and each edge's "+" in the middle of
/// its longest free stretch; none past [`MAX_EDITABLE_VERTICES`].
pub fn handles(file: &ScenarioFile) -> Vec<(Handle, Place)> {
    let poly = &file.object.polygon;
    if poly.len() > MAX_EDITABLE_VERTICES {
        return Vec::new();
    }
    let mut out: Vec<(Handle, Place)> = (0..poly.len())
        .filter_map(|k| {
            let (s, e) = free_stretch(file, k)?;
            let (a, b) = edge(poly, k);
            Some((
                Handle::NewVertex(k),
                Place::Object(from_mm(lerp(a, b, 0.5 * (s + e)))),
            ))
        })
        .collect();
    out.extend(
        poly.iter()
            .enumerate()
            .map(|(k, v)| (Handle::Vertex(k), Place::Object(from_mm(*v)))),
    );
    out
}

/// Move vertex `k` to `to` (object coordinates, m), snapped to the grid;
/// the pushers on its two faces keep their places along them.
pub fn move_vertex(file: &mut ScenarioFile, k: usize, to: Vec2) {
    let n = file.object.polygon.len();
    if k >= n {
        return;
    }
    let old = file.object.polygon.clone();
    file.object.polygon[k] = to_mm(to).map(|v| round_to(v, SNAP_MM));
    let new = &file.object.polygon;
    let faces = [(k + n - 1) % n, k];
    for p in &mut file.pusher {
        // The face holding every contact of the pusher, if one does: the
        // pusher then takes its new normal. A line pusher across a vertex
        // in the middle of a straight run has an end on each face.
        let all: Vec<Mm> = [p.a, p.b, p.at].into_iter().flatten().collect();
        let whole = faces.iter().copied().find(|&f| {
            let (a, b) = edge(&old, f);
            all.iter().all(|q| along(a, b, *q).is_some())
        });
        let mut moved = false;
        for q in points_mut(p) {
            let Some((f, t)) = whole.into_iter().chain(faces).find_map(|f| {
                let (a, b) = edge(&old, f);
                along(a, b, *q).map(|t| (f, t))
            }) else {
                continue;
            };
            let (a, b) = edge(new, f);
            *q = tidy(lerp(a, b, t));
            moved = true;
        }
        if let Some(f) = whole.filter(|_| moved) {
            let (a, b) = edge(new, f);
            p.normal = normal_file(inward(a, b));
        }
    }
}

/// Insert a vertex on edge `k`, in the middle of its longest free stretch
/// (the place of its "+"); the outline's shape does not change until it is
/// dragged.
pub fn insert_vertex(file: &mut ScenarioFile, k: usize) {
    let poly = &file.object.polygon;
    if k >= poly.len() {
        return;
    }
    let (s, e) = free_stretch(file, k).unwrap_or((0.0, 1.0));
    let (a, b) = edge(poly, k);
    let at = tidy(lerp(a, b, 0.5 * (s + e)));
    file.object.polygon.insert(k + 1, at);
}

/// Delete vertex `k`: its two faces become one, and the pushers on them go
/// to its closest points. The core refuses an outline of fewer than three
/// vertices, with its reason.
pub fn delete_vertex(file: &mut ScenarioFile, k: usize) {
    let n = file.object.polygon.len();
    if k >= n {
        return;
    }
    let old = file.object.polygon.clone();
    let (prev, next) = (old[(k + n - 1) % n], old[(k + 1) % n]);
    let faces = [(k + n - 1) % n, k];
    for p in &mut file.pusher {
        let mut moved = false;
        for q in points_mut(p) {
            let on = faces.iter().any(|&f| {
                let (a, b) = edge(&old, f);
                along(a, b, *q).is_some()
            });
            if on {
                let d = [next[0] - prev[0], next[1] - prev[1]];
                let len2 = (d[0] * d[0] + d[1] * d[1]).max(f64::MIN_POSITIVE);
                let t = (((q[0] - prev[0]) * d[0] + (q[1] - prev[1]) * d[1]) / len2).clamp(0.0, 1.0);
                *q = tidy(lerp(prev, next, t));
                moved = true;
            }
        }
        if moved && (prev[0] - next[0]).hypot(prev[1] - next[1]) > 0.0 {
            p.normal = normal_file(inward(prev, next));
        }
    }
    file.object.polygon.remove(k);
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact values are the point here
mod tests {
    use super::*;

    use crate::model::t_shape as t;

    /// A 60 × 40 mm plate whose top is a zigzag of `n` teeth of 0.1 mm.
    pub(crate) fn zigzag(n: usize) -> Vec<[f64; 2]> {
        let mut p = vec![[-30.0, -20.0], [30.0, -20.0], [30.0, 20.0]];
        p.extend((0..n).map(|k| {
            [
                30.0 - 60.0 * (k + 1) as f64 / (n + 1) as f64,
                20.0 - 0.1 * (k % 2) as f64,
            ]
        }));
        p.push([-30.0, 20.0]);
        p
    }

    #[test]
    fn an_outline_too_big_to_edit_on_screen_has_no_vertex_handles() {
        let mut st = t();
        let small = handles(&st.file);
        assert_eq!(
            small.iter().filter(|h| matches!(h.0, Handle::Vertex(_))).count(),
            st.file.object.polygon.len()
        );
        st.file.object.polygon = zigzag(MAX_EDITABLE_VERTICES);
        assert!(handles(&st.file).is_empty(), "beyond the limit: none");
        st.file.object.polygon = zigzag(MAX_EDITABLE_VERTICES - 10);
        assert!(!handles(&st.file).is_empty(), "within it: all");
    }

    #[test]
    fn a_hundred_thousand_vertices_draw_as_at_most_two_thousand_and_a_plain_outline_whole() {
        let to_p = |v: &[[f64; 2]]| v.iter().map(|p| from_mm(*p)).collect::<Vec<_>>();
        let big = to_p(&zigzag(99_996));
        let drawn = crate::ui::grasp_view::drawn_outline(&big);
        assert!(drawn.len() <= 2000 && drawn.len() > 100, "{}", drawn.len());
        // The drawing keeps the plate's corners, so its box is the plate's.
        for corner in [[-30.0, -20.0], [30.0, -20.0], [30.0, 20.0]] {
            assert!(drawn.contains(&from_mm(corner)), "{corner:?}");
        }
        let plain = to_p(&t().file.object.polygon);
        assert_eq!(crate::ui::grasp_view::drawn_outline(&plain), plain);
    }

    #[test]
    fn a_moved_vertex_takes_the_pushers_on_its_faces_along() {
        let mut st = t();
        // Vertex 5 is the bar's top-left corner [-35, 25]; `left` lies on
        // its face down to [-35, 5], from z = 8 to 22.
        move_vertex(&mut st.file, 5, Vec2::new(-0.04512, 0.025));
        assert_eq!(st.file.object.polygon[5], [-45.0, 25.0], "snapped to the grid");
        let left = &st.file.pusher[0];
        // The face now runs from [-45, 25] down to [-35, 5]: the ends keep
        // their fractions 0.85 and 0.15 of it, and the normal is the face's.
        assert_eq!(left.a, Some([-36.5, 8.0]));
        assert_eq!(left.b, Some([-43.5, 22.0]));
        let n = left.normal;
        assert!(
            (n[0] - 0.8944).abs() < 1e-4 && (n[1] - 0.4472).abs() < 1e-4,
            "{n:?}"
        );
        assert!(st.scenario().is_ok(), "{:?}", st.scenario().err());
        assert_eq!(st.file.pusher[1], t().file.pusher[1], "right is on no moved face");
    }

    #[test]
    fn an_inserted_vertex_changes_no_shape_and_a_deleted_one_merges_its_faces() {
        let mut st = t();
        let before = st.scenario().unwrap();
        // Edge 2 is [15, 5] → [35, 5], the bar's underside, free of pushers.
        insert_vertex(&mut st.file, 2);
        assert_eq!(st.file.object.polygon[3], [25.0, 5.0]);
        let after = st.scenario().unwrap();
        assert_eq!(after.object.polygon, before.object.polygon, "merged by the core");
        // Drag it down: the bar's underside gets a corner.
        move_vertex(&mut st.file, 3, Vec2::new(0.025, 0.0));
        assert!(st.scenario().is_ok());
        delete_vertex(&mut st.file, 3);
        assert_eq!(st.file.object.polygon, t().file.object.polygon);
    }

    #[test]
    fn deleting_a_corner_brings_its_pushers_onto_the_new_face() {
        let mut st = t();
        // Vertex 0 is the stem's bottom-left corner [-15, -25]; `bottom`
        // lies on its face to [15, -25]. The new face runs from [-15, 5]
        // to [15, -25], and bottom's ends go to their closest points on it.
        delete_vertex(&mut st.file, 0);
        let bottom = &st.file.pusher[2];
        let n = bottom.normal;
        let s = std::f64::consts::FRAC_1_SQRT_2;
        assert!((n[0] - s).abs() < 1e-4 && (n[1] - s).abs() < 1e-4, "{n:?}");
        let on = |q: Mm| (q[0] + q[1] + 10.0).abs() < 1e-3;
        assert!(on(bottom.a.unwrap()) && on(bottom.b.unwrap()), "{bottom:?}");
        assert!(st.scenario().is_ok(), "{:?}", st.scenario().err());
    }

    #[test]
    fn an_edge_full_of_pusher_gets_no_plus() {
        let st = t();
        // Edge 0 is the stem's bottom, 30 mm with `bottom` over 24 of it:
        // 3 mm free at each end.
        let (s, e) = free_stretch(&st.file, 0).unwrap();
        assert!((s - 0.0).abs() < 1e-12 && (e - 0.1).abs() < 1e-12, "{s} {e}");
        let mut narrow = st.clone();
        narrow.file.pusher[2].a = Some([-14.0, -25.0]);
        narrow.file.pusher[2].b = Some([14.0, -25.0]);
        assert_eq!(free_stretch(&narrow.file, 0), None, "1 mm left at each end");
        let plus = handles(&st.file)
            .iter()
            .filter(|h| matches!(h.0, Handle::NewVertex(_)))
            .count();
        assert_eq!(plus, 8, "every edge of the T has room");
    }
}
