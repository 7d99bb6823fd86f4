//! New outlines from templates — a rectangle, a T, an L, a U and a hexagon,
//! sized in mm — with pushers, grasp point and task to match, so the file
//! stays valid. How pushers, patch, start and goal are fitted to a new
//! outline is the core's (`scenario::skeleton::fit_outline`, DESIGN §5.10),
//! shared with `mcone import`: three line pushers on the outermost faces
//! pushing right, left and up (`left`, `right`, `bottom`, as on the shipped
//! T), the finger patch where the object gives it the most room, and the
//! start at q = 0; the goal is kept where the patch stays on the new object
//! there, otherwise it is a slide one push makes (apart from the start).
//! Here: the shapes, their outlines, and the pose shown.

use super::outline::Mm;
use super::round_to;
use crate::model::Settings;
use motioncone_core::scenario::skeleton::fit_outline;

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
    /// the template, fitted by the core's `fit_outline` (its centre of mass
    /// the centroid, the mass and grasp forces kept, the pushers with the
    /// first one's friction, patch, start and goal as the module says); the
    /// pose shown is the start.
    pub fn apply(&self, settings: &mut Settings) {
        let f = &mut settings.file;
        f.object.name = match self.shape.sizes() {
            (true, _) => format!("{} {} × {} mm", self.shape.name(), self.width, self.height),
            (false, _) => format!("{} {} mm", self.shape.name(), self.width),
        };
        fit_outline(f, self.outline());
        settings.pose = [0.0; 3];
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // the file's exact numbers are the point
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
            // The goal lies apart from the start, so its handle is not
            // under the start's (issue 28).
            assert_ne!(st.file.task.goal, [0.0; 3], "{}", shape.name());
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
        let (name, text) = crate::assets::SCENARIOS[0];
        let mut st = Settings::from_toml(text, name).unwrap();
        Template::default().apply(&mut st);
        let f = &st.file;
        let left = &f.pusher[0];
        // The bar's end face, x = -35, from z = 25 down to 5.
        assert_eq!(
            (left.name.as_str(), left.a, left.b, left.normal),
            ("left", Some([-35.0, 21.0]), Some([-35.0, 9.0]), [1.0, 0.0])
        );
        let bottom = &f.pusher[2];
        assert_eq!(
            (bottom.name.as_str(), bottom.a, bottom.b),
            ("bottom", Some([-6.0, -25.0]), Some([6.0, -25.0]))
        );
        assert_eq!(f.object.com, None);
        assert_eq!(f.task.start, Some([0.0; 3]));
        assert_eq!(st.pose, [0.0; 3]);
    }
}
