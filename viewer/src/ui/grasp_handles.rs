//! The grasp view's handles (`crate::edit`): which one a press takes and
//! where the pointer drags it, and the rings that show what can be dragged.

use super::grasp_view::View;
use super::twist_view::color32;
use crate::edit::{self, Handle};
use crate::scenes::pusher_color;
use egui::{Color32, Stroke};
use motioncone_core::spatial::Vec2 as P;
use motioncone_core::{Pose, Scenario};

/// How near a press must be to a handle to grab it (points).
const GRAB: f32 = 12.0;

/// The drag of a handle on the picture: which handle the press took (kept
/// in egui's memory from the press to the release), and where the pointer
/// is now in object coordinates.
pub(super) fn drag(
    ui: &egui::Ui,
    response: &egui::Response,
    view: &View,
    s: &Scenario,
    pose: &Pose,
) -> Option<(Handle, P)> {
    let id = response.id.with("handle");
    if response.drag_started()
        && let Some(press) = response.interact_pointer_pos()
    {
        let nearest = edit::handles(s)
            .into_iter()
            .map(|(h, at)| (h, view.object(s, pose, at).distance(press)))
            .filter(|(_, d)| *d <= GRAB)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(h, _)| h);
        ui.data_mut(|d| d.insert_temp(id, nearest));
    }
    let held: Option<Handle> = ui.data(|d| d.get_temp(id)).flatten();
    if response.drag_stopped() {
        ui.data_mut(|d| d.remove::<Option<Handle>>(id));
    }
    let pointer = response.interact_pointer_pos()?;
    Some((held?, view.object_at(s, pose, pointer)))
}

/// Rings on the handles while the pointer is over the picture, so what can
/// be dragged is seen; the one under the pointer (or held) filled.
pub(super) fn draw(
    painter: &egui::Painter,
    response: &egui::Response,
    view: &View,
    s: &Scenario,
    pose: &Pose,
    held: Option<Handle>,
) {
    if !(response.hovered() || held.is_some()) {
        return;
    }
    let hover = response.hover_pos();
    let mut over = false;
    for (h, at) in edit::handles(s) {
        let c = view.object(s, pose, at);
        let Handle::PusherEnd { pusher, .. } = h;
        let near = hover.is_some_and(|p| p.distance(c) <= GRAB);
        over |= near;
        let colour = color32(pusher_color(pusher));
        let fill = if held == Some(h) || (held.is_none() && near) {
            colour
        } else {
            Color32::WHITE
        };
        painter.circle(c, 5.0, fill, Stroke::new(2.0, colour));
    }
    if held.is_some() {
        response.ctx.set_cursor_icon(egui::CursorIcon::Grabbing);
    } else if over {
        response.ctx.set_cursor_icon(egui::CursorIcon::Grab);
    }
}
