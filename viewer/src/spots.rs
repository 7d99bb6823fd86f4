//! The parts of the screen the guided tour points at, and where each was
//! drawn this frame: the panels record their spots with [`mark`] while they
//! are drawn, and the tour (`crate::tour`) reads them with [`marked`] to
//! frame them. Below both, so that the panels and the tour never import
//! each other for it.

use egui::{Id, Rect};

/// A part of the screen a tour step points at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Spot {
    /// The side panel's grip force slider.
    Grip,
    /// The side panel's gravity plane picker.
    Plane,
    /// The probe's fields and its per-pusher verdicts (Twist space tab).
    Probe,
    /// The 2D slice (Twist space tab).
    Slice,
    /// The 3D twist view.
    TwistView,
    /// The wrench lesson's pusher and step buttons.
    Lesson,
    /// The 3D wrench view.
    WrenchView,
    /// The Plan tab's planner and playback controls.
    PlanControls,
}

/// Where the pointed-at widgets were drawn this frame.
#[derive(Debug, Clone, Default)]
struct Marks(Vec<(Spot, Rect)>);

fn marks_id() -> Id {
    Id::unique("tour marks")
}

/// Forget last frame's marks (at the start of each frame).
pub fn clear_marks(ctx: &egui::Context) {
    ctx.data_mut(|d| d.insert_temp(marks_id(), Marks::default()));
}

/// Record that `spot` was drawn at `rect` in `ui` (clipped to what of it
/// is visible, e.g. in a scrolled panel).
pub fn mark(ui: &egui::Ui, spot: Spot, rect: Rect) {
    let r = rect.intersect(ui.clip_rect());
    if r.is_positive() {
        ui.ctx()
            .data_mut(|d| d.get_temp_mut_or_default::<Marks>(marks_id()).0.push((spot, r)));
    }
}

/// Where `spot` was drawn this frame, if it was.
pub fn marked(ctx: &egui::Context, spot: Spot) -> Option<Rect> {
    ctx.data(|d| d.get_temp::<Marks>(marks_id()))
        .and_then(|m| m.0.iter().find(|(s, _)| *s == spot).map(|(_, r)| *r))
}
