//! The grasp view's handles (`crate::edit`): which one a press takes and
//! where the pointer drags it, and the rings that show what can be dragged.

use super::grasp_view::View;
use super::twist_view::color32;
use crate::edit::{self, Handle};
use crate::scenes::pusher_color;
use egui::{Color32, Rect, Sense, Stroke, Vec2};
use motioncone_core::spatial::Vec2 as P;
use motioncone_core::{Pose, Scenario};

/// How near a press must be to a handle to grab it (points): half the
/// side of its square.
const GRAB: f32 = 12.0;

/// The drag of a handle: which handle is dragged, and where the pointer is
/// now in object coordinates. Each handle is a small widget of its own (a
/// square `2·GRAB` points wide), so a press elsewhere on the picture — a
/// finger scrolling the phone's drawer — is not taken; egui keeps the drag
/// on the handle's id while the handle follows the pointer.
pub(super) fn drag(
    ui: &egui::Ui,
    picture: &egui::Response,
    view: &View,
    s: &Scenario,
    pose: &Pose,
) -> Option<(Handle, P)> {
    let mut dragged = None;
    for (k, (h, at)) in edit::handles(s).into_iter().enumerate() {
        let area = Rect::from_center_size(view.object(s, pose, at), Vec2::splat(2.0 * GRAB));
        let r = ui.interact(area, picture.id.with(("handle", k)), Sense::drag());
        if r.dragged() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
            if let Some(p) = r.interact_pointer_pos() {
                dragged = Some((h, view.object_at(s, pose, p)));
            }
        } else if r.hovered() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
        }
    }
    dragged
}

/// Rings on the handles while the pointer is over the picture, so what can
/// be dragged is seen; the one under the pointer (or held) filled.
pub(super) fn draw(
    painter: &egui::Painter,
    picture: &egui::Response,
    view: &View,
    s: &Scenario,
    pose: &Pose,
    held: Option<Handle>,
) {
    if !(picture.contains_pointer() || held.is_some()) {
        return;
    }
    let hover = picture.ctx.pointer_hover_pos();
    for (h, at) in edit::handles(s) {
        let c = view.object(s, pose, at);
        let Handle::PusherEnd { pusher, .. } = h;
        let near = hover.is_some_and(|p| p.distance(c) <= GRAB);
        let colour = color32(pusher_color(pusher));
        let fill = if held == Some(h) || (held.is_none() && near) {
            colour
        } else {
            Color32::WHITE
        };
        painter.circle(c, 5.0, fill, Stroke::new(2.0, colour));
    }
}
