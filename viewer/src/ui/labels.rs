//! Text painted onto pictures (the grasp view, the 3D views), placed so that
//! no label covers another label or a mark, and recorded per frame so tests
//! can check what was actually painted: every label and mark inside its
//! view, no two labels intersecting, no label over a mark.
//!
//! A view starts a [`Placer`], registers its marks (pushers, cones, the
//! finger patch, arrows: their screen bounding boxes), then places each
//! label at the first free spot among candidates around its anchor. At the
//! end of the view the placer is stored in the frame's [`Painted`] record
//! (egui's per-frame temporary data), which the app clears every frame.

use egui::{Align2, Color32, FontId, Id, Painter, Pos2, Rect, Vec2};

/// One picture's painted text and marks, in screen points.
#[derive(Debug, Clone, PartialEq)]
pub struct PaintedView {
    /// Which view (`"grasp"`, `"twist"`, `"wrench"`).
    pub view: &'static str,
    /// The view's rectangle.
    pub rect: Rect,
    /// `(text, rect)` of each label.
    pub labels: Vec<(String, Rect)>,
    /// `(what, rect)` of each mark labels must avoid.
    pub marks: Vec<(String, Rect)>,
    /// `(what, rect)` of large shapes that must be inside the view but that
    /// labels may overlap (the object's fill, the goal's outline).
    pub extents: Vec<(String, Rect)>,
}

/// Everything painted this frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Painted {
    /// Views in paint order.
    pub views: Vec<PaintedView>,
}

fn key() -> Id {
    Id::unique("motioncone-painted")
}

/// Forget the previous frame's record (the app calls this first each frame).
pub fn clear(ctx: &egui::Context) {
    ctx.data_mut(|d| d.insert_temp(key(), Painted::default()));
}

/// What was painted in the last frame.
pub fn painted(ctx: &egui::Context) -> Painted {
    ctx.data(|d| d.get_temp::<Painted>(key()).unwrap_or_default())
}

/// Places one view's labels.
pub struct Placer {
    record: PaintedView,
}

/// Where a label may go around its anchor, in order of preference:
/// right, left, above, below, then the diagonals, each `gap` points off.
const CANDIDATES: [(Align2, Vec2); 8] = [
    (Align2::LEFT_CENTER, Vec2::new(1.0, 0.0)),
    (Align2::RIGHT_CENTER, Vec2::new(-1.0, 0.0)),
    (Align2::CENTER_BOTTOM, Vec2::new(0.0, -1.0)),
    (Align2::CENTER_TOP, Vec2::new(0.0, 1.0)),
    (Align2::LEFT_BOTTOM, Vec2::new(1.0, -1.0)),
    (Align2::RIGHT_BOTTOM, Vec2::new(-1.0, -1.0)),
    (Align2::LEFT_TOP, Vec2::new(1.0, 1.0)),
    (Align2::RIGHT_TOP, Vec2::new(-1.0, 1.0)),
];

impl Placer {
    /// A placer for view `view` drawn in `rect`.
    pub fn new(view: &'static str, rect: Rect) -> Self {
        Self {
            record: PaintedView {
                view,
                rect,
                labels: Vec::new(),
                marks: Vec::new(),
                extents: Vec::new(),
            },
        }
    }

    /// A mark labels must not cover.
    pub fn mark(&mut self, what: impl Into<String>, rect: Rect) {
        self.record.marks.push((what.into(), rect));
    }

    /// A large shape that must fit in the view; labels may lie over it.
    pub fn extent(&mut self, what: impl Into<String>, rect: Rect) {
        self.record.extents.push((what.into(), rect));
    }

    fn free(&self, r: Rect) -> bool {
        self.record.rect.contains_rect(r)
            && !self
                .record
                .labels
                .iter()
                .chain(&self.record.marks)
                .any(|(_, o)| o.intersects(r))
    }

    /// A free rectangle of `size` near `anchor`, recorded as a label named
    /// `what`; the caller paints into it.
    pub fn spot(&mut self, anchor: Pos2, gap: f32, size: Vec2, what: &str) -> Rect {
        let rect = self.find(anchor, gap, size);
        self.record.labels.push((what.to_string(), rect));
        rect
    }

    /// The first free candidate rectangle of `size` around `anchor`, nearest
    /// first; when none is free, the candidate (moved inside the view) that
    /// covers the least of the others.
    fn find(&self, anchor: Pos2, gap: f32, size: Vec2) -> Rect {
        let spot =
            |(align, dir): (Align2, Vec2), scale: f32| align.anchor_size(anchor + dir * gap * scale, size);
        let view = self.record.rect;
        let candidates: Vec<Rect> = [1.0, 2.5, 4.0, 7.0, 11.0, 16.0]
            .iter()
            .flat_map(|&s| CANDIDATES.iter().map(move |&c| (c, s)))
            .map(|(c, s)| spot(c, s))
            .collect();
        if let Some(r) = candidates.iter().find(|r| self.free(**r)) {
            return *r;
        }
        let covered = |r: &Rect| -> f32 {
            self.record
                .labels
                .iter()
                .chain(&self.record.marks)
                .map(|(_, o)| o.intersect(*r).area().max(0.0))
                .sum()
        };
        candidates
            .iter()
            .map(|r| r.translate(clamp_shift(*r, view)))
            .min_by(|a, b| covered(a).total_cmp(&covered(b)))
            .unwrap_or(Rect::from_min_size(anchor, size))
    }

    /// Paint `text` near `anchor` at the first free candidate spot (the
    /// first spot kept inside the view when none is free), `gap` points away.
    pub fn label(
        &mut self,
        painter: &Painter,
        anchor: Pos2,
        gap: f32,
        text: &str,
        font: FontId,
        color: Color32,
    ) -> Rect {
        let galley = painter.layout_no_wrap(text.to_string(), font, color);
        let rect = self.find(anchor, gap, galley.size());
        // A pale plate under the text: a label is placed clear of other
        // labels and marks, but may still lie over a fill, hatching or a
        // 3D surface, and must read there.
        painter.rect_filled(rect.expand(1.5), 2.0, Color32::from_white_alpha(200));
        painter.galley(rect.min, galley, color);
        self.record.labels.push((text.to_string(), rect));
        rect
    }

    /// Store the record in the frame's [`Painted`].
    pub fn finish(self, ctx: &egui::Context) {
        ctx.data_mut(|d| {
            d.get_temp_mut_or_default::<Painted>(key())
                .views
                .push(self.record)
        });
    }
}

/// The shift that brings `r` inside `view` (as far as it fits).
fn clamp_shift(r: Rect, view: Rect) -> Vec2 {
    let dx = (view.left() - r.left()).max(0.0) + (view.right() - r.right()).min(0.0);
    let dy = (view.top() - r.top()).max(0.0) + (view.bottom() - r.bottom()).min(0.0);
    Vec2::new(dx, dy)
}

/// The bounding box of `points`, grown by `pad` (a mark's rectangle).
pub fn bounds(points: impl IntoIterator<Item = Pos2>, pad: f32) -> Rect {
    let mut r = Rect::NOTHING;
    for p in points {
        r.extend_with(p);
    }
    r.expand(pad)
}
