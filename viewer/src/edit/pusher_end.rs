//! A pusher's contact dragged along the outline, where the file format
//! wants it (DESIGN §5.4): a point pusher snaps to the closest boundary
//! point, taking that edge's inward normal; an end of a line pusher slides
//! along its own edge and stays at least [`MIN_LINE_MM`] from the other end.

use super::{Handle, Place, normal_file};
use crate::model::Settings;
use motioncone_core::Scenario;
use motioncone_core::friction_cone::PusherShape;
use motioncone_core::geometry::Polygon;
use motioncone_core::spatial::Vec2;

/// The shortest line pusher a drag leaves (mm): the format refuses one
/// shorter than its boundary tolerance, and a pusher of a millimetre is
/// still easy to grab.
pub const MIN_LINE_MM: f64 = 1.0;

/// Every pusher end of `s`, with where it is.
pub fn handles(s: &Scenario) -> Vec<(Handle, Place)> {
    let mut out = Vec::new();
    for (pusher, p) in s.pushers.iter().enumerate() {
        let ends = match p.shape {
            PusherShape::Point(a) => vec![a],
            PusherShape::Line(a, b) => vec![a, b],
        };
        for (end, at) in ends.into_iter().enumerate() {
            out.push((Handle::PusherEnd { pusher, end }, Place::Object(at)));
        }
    }
    out
}

/// A point on edge `edge` in the file's millimetres, rounded to 0.1 mm when
/// the rounded point is still on the edge (it is on an axis-aligned one),
/// so that a dragged file reads `at = [12.3, -25]`, not seventeen digits.
pub(super) fn on_edge_mm(polygon: &Polygon, edge: usize, q: Vec2) -> [f64; 2] {
    let mm = [q.x * 1e3, q.y * 1e3];
    let rounded = mm.map(|v| (v * 10.0).round() / 10.0 + 0.0);
    let back = Vec2::new(rounded[0], rounded[1]) * 1e-3;
    if (polygon.closest_on_edge(edge, back) - back).norm() < 1e-10 {
        rounded
    } else {
        mm
    }
}

/// Drag end `end` of pusher `pusher` of `s` (the scenario the settings
/// describe now) to `to` (object coordinates, m): the change to
/// `settings.file`. Nothing changes for a pusher `s` no longer has.
pub fn drag(settings: &mut Settings, s: &Scenario, pusher: usize, end: usize, to: Vec2) {
    let (Some(p), Some(file)) = (s.pushers.get(pusher), settings.file.pusher.get_mut(pusher)) else {
        return;
    };
    let polygon = &s.object.polygon;
    match p.shape {
        PusherShape::Point(_) => {
            let Some((edge, q)) = polygon.closest_on_boundary(to) else {
                return;
            };
            file.at = Some(on_edge_mm(polygon, edge, q));
            file.normal = normal_file(polygon.inward_normal(edge));
        }
        PusherShape::Line(a, b) => {
            let Some(edge) = polygon.edge_containing_segment(a, b, 1e-6) else {
                return;
            };
            let (moved, other) = if end == 0 { (a, b) } else { (b, a) };
            let mut q = polygon.closest_on_edge(edge, to);
            let min = MIN_LINE_MM * 1e-3;
            if (q - other).norm() < min {
                // Keep the side of the other end the end was on.
                let (e0, e1) = polygon.edge(edge);
                let along = (e1 - e0).normalize();
                let side = if (moved - other).dot(&along) >= 0.0 {
                    1.0
                } else {
                    -1.0
                };
                q = polygon.closest_on_edge(edge, other + along * side * min);
            }
            let at = Some(on_edge_mm(polygon, edge, q));
            if end == 0 {
                file.a = at;
            } else {
                file.b = at;
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact values are the point here
mod tests {
    use super::*;
    use crate::assets::SCENARIOS;

    use crate::model::t_shape as t;

    fn mm(x: f64, z: f64) -> Vec2 {
        Vec2::new(x, z) * 1e-3
    }

    #[test]
    fn a_line_pusher_s_end_slides_along_its_edge_only() {
        let mut st = t();
        let s = st.scenario().unwrap();
        // left is a = [-35, 8], b = [-35, 22] on the edge x = -35.
        drag(&mut st, &s, 0, 1, mm(-30.0, 18.34));
        assert_eq!(
            st.file.pusher[0].b,
            Some([-35.0, 18.3]),
            "projected onto x = -35, rounded"
        );
        assert!(st.scenario().is_ok());
        // Past the edge's end it stops at the corner.
        drag(&mut st, &s, 0, 1, mm(-35.0, 60.0));
        assert_eq!(st.file.pusher[0].b, Some([-35.0, 25.0]));
        // Onto the other end: a millimetre short of it, on its own side.
        drag(&mut st, &s, 0, 1, mm(-35.0, 8.4));
        assert_eq!(st.file.pusher[0].b, Some([-35.0, 9.0]));
        assert!(st.scenario().is_ok());
    }

    #[test]
    fn a_point_pusher_snaps_to_the_closest_edge_and_takes_its_normal() {
        let (name, text) = SCENARIOS[0];
        let text = text.replacen("a = [-12, -25]\nb = [12, -25]", "at = [0, -25]", 1);
        let mut st = Settings::from_toml(&text, name).unwrap();
        let s = st.scenario().unwrap();
        let bottom = s.pushers.iter().position(|p| p.name == "bottom").unwrap();
        // Near the stem's right side (x = 15, from z = -25 to 5).
        drag(&mut st, &s, bottom, 0, mm(17.0, -10.0));
        assert_eq!(st.file.pusher[bottom].at, Some([15.0, -10.0]));
        assert_eq!(st.file.pusher[bottom].normal, [-1.0, 0.0]);
        let moved = st.scenario().unwrap();
        assert_eq!(moved.pushers[bottom].normal, Vec2::new(-1.0, 0.0));
    }

    #[test]
    fn every_pusher_end_is_a_handle() {
        let s = t().scenario().unwrap();
        assert_eq!(handles(&s).len(), 6, "three line pushers, two ends each");
    }
}
