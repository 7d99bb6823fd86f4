//! New outlines from templates — a rectangle, a T, an L, a U and a hexagon,
//! sized in mm — with pushers, grasp point and task to match, so the file
//! stays valid: three line pushers on the outermost faces pushing right,
//! left and up (`left`, `right`, `bottom`, as on the shipped T), the finger
//! patch where the object gives it the most room, and the start at q = 0.
//! The goal is kept where the patch stays on the new object there;
//! otherwise it is the start.

use super::outline::{Mm, edge, inward, lerp, tidy};
use super::{from_mm, normal_file, round_to, to_mm};
use crate::model::Settings;
use motioncone_core::geometry::Polygon;
use motioncone_core::scenario::file::PusherFile;
use motioncone_core::spatial::Vec2;

/// A template's shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// Width × height.
    Rectangle,
    /// A bar across the top of a stem; the bar and the stem are `thickness` thick.
    T,
    /// An upright and a foot to its right, each `thickness` thick.
    L,
    /// A channel open at the top, its walls and floor `thickness` thick.
    U,
    /// A regular hexagon `width` across its corners, two faces upright.
    Hexagon,
}

/// Every shape, in the order the panel offers them.
pub const SHAPES: [Shape; 5] = [Shape::Rectangle, Shape::T, Shape::L, Shape::U, Shape::Hexagon];

impl Shape {
    /// Its name on screen and in the object's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Rectangle => "rectangle",
            Self::T => "T",
            Self::L => "L",
            Self::U => "U",
            Self::Hexagon => "hexagon",
        }
    }

    /// Whether its size has a height and a thickness besides the width.
    pub fn sizes(self) -> (bool, bool) {
        match self {
            Self::Rectangle => (true, false),
            Self::T | Self::L | Self::U => (true, true),
            Self::Hexagon => (false, false),
        }
    }
}

/// A template and its sizes (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Template {
    /// The shape.
    pub shape: Shape,
    /// Overall width (the hexagon's across its corners).
    pub width: f64,
    /// Overall height.
    pub height: f64,
    /// The T's, L's and U's bars.
    pub thickness: f64,
}

impl Default for Template {
    /// A T of the shipped T's size, 70 × 50 mm with a 20 mm bar (a
    /// template's stem is as thick as its bar; the shipped T's is 30 mm).
    fn default() -> Self {
        Self {
            shape: Shape::T,
            width: 70.0,
            height: 50.0,
            thickness: 20.0,
        }
    }
}

impl Template {
    /// The outline, counter-clockwise, its bounding box centred on the origin (mm).
    pub fn outline(&self) -> Vec<Mm> {
        let (w, h, t) = (0.5 * self.width, 0.5 * self.height, self.thickness);
        let s = 0.5 * t;
        match self.shape {
            Shape::Rectangle => vec![[-w, -h], [w, -h], [w, h], [-w, h]],
            Shape::T => vec![
                [-s, -h],
                [s, -h],
                [s, h - t],
                [w, h - t],
                [w, h],
                [-w, h],
                [-w, h - t],
                [-s, h - t],
            ],
            Shape::L => vec![[-w, -h], [w, -h], [w, t - h], [t - w, t - h], [t - w, h], [-w, h]],
            Shape::U => vec![
                [-w, -h],
                [w, -h],
                [w, h],
                [w - t, h],
                [w - t, t - h],
                [t - w, t - h],
                [t - w, h],
                [-w, h],
            ],
            Shape::Hexagon => (0..6)
                .map(|k| {
                    let a = (30.0 + 60.0 * f64::from(k)).to_radians();
                    [w * a.cos(), w * a.sin()].map(|v| round_to(v, 1e-4))
                })
                .collect(),
        }
    }

    /// Put this template's object in `settings`: the outline, named after
    /// the template, its centre of mass the centroid, the mass kept; the
    /// pushers, grasp point and task as the module says. The pushers keep
    /// the first one's friction.
    pub fn apply(&self, settings: &mut Settings) {
        let outline = self.outline();
        let f = &mut settings.file;
        f.object.name = match self.shape.sizes() {
            (true, _) => format!("{} {} × {} mm", self.shape.name(), self.width, self.height),
            (false, _) => format!("{} {} mm", self.shape.name(), self.width),
        };
        f.object.com = None;
        let friction = f.pusher.first().map_or(0.5, |p| p.friction);
        f.pusher = [
            ("left", [1.0, 0.0]),
            ("right", [-1.0, 0.0]),
            ("bottom", [0.0, 1.0]),
        ]
        .into_iter()
        .map(|(name, push)| outer_face_pusher(&outline, name, push, friction))
        .collect();
        f.object.polygon = outline;
        if let Ok(p) = Polygon::new(f.object.polygon.iter().map(|v| from_mm(*v)).collect()) {
            let r = f.grasp.patch_radius * 1e-3;
            f.grasp.at = to_mm(roomiest(&p, r)).map(|v| round_to(v, 0.1));
        }
        f.task.start = Some([0.0; 3]);
        settings.pose = [0.0; 3];
        if settings.scenario().is_err() {
            settings.file.task.goal = [0.0; 3];
        }
    }
}

/// A line pusher called `name` over the middle 60 % of the outermost face
/// that pushes along `push`: of the faces whose inward normal is nearest
/// `push`, the one farthest against it (the T's bar end, not its stem side).
fn outer_face_pusher(outline: &[Mm], name: &str, push: [f64; 2], friction: f64) -> PusherFile {
    let dir = Vec2::new(push[0], push[1]);
    let score = |k: usize| {
        let (a, b) = edge(outline, k);
        let along = inward(a, b).dot(&dir);
        let mid = from_mm(lerp(a, b, 0.5));
        // Normals within a degree tie; then the farthest face wins.
        ((along * 60.0).round(), -mid.dot(&dir))
    };
    let k = (0..outline.len())
        .max_by(|&x, &y| {
            score(x)
                .partial_cmp(&score(y))
                .unwrap_or(std::cmp::Ordering::Equal)
        })
        .unwrap_or(0);
    let (a, b) = edge(outline, k);
    PusherFile {
        name: name.into(),
        a: Some(tidy(lerp(a, b, 0.2))),
        b: Some(tidy(lerp(a, b, 0.8))),
        at: None,
        normal: normal_file(inward(a, b)),
        friction,
    }
}

/// The point of `p` farthest from its outline, on a 40 × 40 grid over its
/// bounding box: the finger patch of radius `r` fits there if anywhere.
fn roomiest(p: &Polygon, r: f64) -> Vec2 {
    let (lo, hi) = p.bounds();
    let n = 40;
    let mut best = (f64::NEG_INFINITY, p.centroid());
    for i in 0..=n {
        for j in 0..=n {
            let q = lo + (hi - lo).component_mul(&Vec2::new(f64::from(i), f64::from(j))) / f64::from(n);
            if let Some(room) = p.disc_clearance(q, r)
                && room > best.0
            {
                best = (room, q);
            }
        }
    }
    best.1
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn every_template_gives_a_valid_scenario() {
        for shape in SHAPES {
            let (name, text) = crate::assets::SCENARIOS[0];
            let mut st = Settings::from_toml(text, name).unwrap();
            let t = Template {
                shape,
                ..Template::default()
            };
            t.apply(&mut st);
            let s = st.scenario().unwrap_or_else(|e| panic!("{}: {e}", shape.name()));
            assert_eq!(s.pushers.len(), 3, "{}", shape.name());
            assert_eq!(
                s.object.polygon.vertices().len(),
                t.outline().len(),
                "{}",
                shape.name()
            );
        }
    }

    #[test]
    fn the_t_template_at_the_shipped_sizes_puts_pushers_where_the_shipped_t_has_them() {
        let t = Template::default();
        let o = t.outline();
        let left = outer_face_pusher(&o, "left", [1.0, 0.0], 0.8);
        // The bar's end face, x = -35, from z = 25 down to 5.
        assert_eq!(
            (left.a, left.b, left.normal),
            (Some([-35.0, 21.0]), Some([-35.0, 9.0]), [1.0, 0.0])
        );
        let bottom = outer_face_pusher(&o, "bottom", [0.0, 1.0], 0.8);
        assert_eq!((bottom.a, bottom.b), (Some([-6.0, -25.0]), Some([6.0, -25.0])));
    }
}
