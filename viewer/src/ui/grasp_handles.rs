//! The grasp view's handles (`crate::edit`): which one a press takes, what
//! the pointer does with it, and the marks that show what can be dragged.

use super::grasp_view::View;
use super::twist_view::color32;
use crate::edit::{self, Gesture, Handle, Place, Pointer, TaskPose};
use crate::model::Settings;
use crate::scenes::color_of;
use egui::{Color32, Pos2, Rect, Sense, Stroke, Vec2};
use motioncone_core::kinematics::rotate;
use motioncone_core::spatial::Vec2 as P;
use motioncone_core::{Pose, Scenario};

/// How near a press must be to a handle to take it (points): half the
/// side of its square, where no other handle is nearer.
const GRAB: f32 = 12.0;
/// The least half side of a handle's square (points): handles that nearly
/// coincide (a pusher's end on a vertex) still get one each, the later on top.
const MIN_GRAB: f32 = 4.0;
/// Handles closer than this (points) are one on the other: only the later
/// one can be taken.
const COINCIDENT: f32 = 1.0;
/// How far a turning knob is from the centre it turns about (points).
const KNOB: f32 = 34.0;
/// The goal's marks: the colour of its outline.
const GOAL: Color32 = super::grasp_view::GOAL;
/// The start's and the grasp's marks.
const DARK: Color32 = Color32::from_gray(40);

/// Where `place` is on the screen.
pub(super) fn screen(view: &View, s: &Scenario, pose: &Pose, place: Place) -> Pos2 {
    match place {
        Place::Object(p) => view.object(s, pose, p),
        Place::Gripper(g) => view.screen(g),
        Place::Knob { centre, theta } => {
            let up = rotate(theta, P::new(0.0, 1.0));
            view.screen(centre) + Vec2::new(up.x as f32, -(up.y as f32)) * KNOB
        }
    }
}

fn placed_key() -> egui::Id {
    egui::Id::unique("motioncone-grasp-handles")
}

/// Where the grasp view put each handle in the last frame it was editable,
/// on the screen: what a test presses to use one.
pub fn placed(ctx: &egui::Context) -> Vec<(Handle, Pos2)> {
    ctx.data(|d| d.get_temp(placed_key())).unwrap_or_default()
}

/// What the pointer does to a handle this frame. Each handle is a small
/// widget of its own (a square at most `2·GRAB` points wide), so a press elsewhere
/// on the picture — a finger scrolling the phone's drawer — is not taken;
/// egui keeps a drag on the handle's id while the handle follows the
/// pointer. Later handles lie on top.
pub(super) fn interact(
    ui: &egui::Ui,
    picture: &egui::Response,
    view: &View,
    settings: &Settings,
    s: &Scenario,
    pose: &Pose,
) -> Option<Gesture> {
    let mut gesture = None;
    let placed: Vec<(Handle, Pos2)> = edit::handles(settings, s)
        .into_iter()
        .map(|(h, place)| (h, screen(view, s, pose, place)))
        .collect();
    let halves = grab_halves(&placed);
    for (&(h, at), &half) in placed.iter().zip(&halves) {
        if half <= 0.0 {
            continue;
        }
        let area = Rect::from_center_size(at, Vec2::splat(2.0 * half));
        let sense = match h {
            Handle::NewVertex(_) => Sense::click(),
            Handle::Vertex(_) => Sense::click_and_drag(),
            _ => Sense::drag(),
        };
        let r = ui.interact(area, picture.id.with(h), sense);
        if r.dragged() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
            if let Some(p) = r.interact_pointer_pos() {
                let to = Pointer {
                    object: view.object_at(s, pose, p),
                    gripper: view.gripper_at(p),
                };
                gesture = Some(Gesture::Drag(h, to));
            }
        } else if r.double_clicked() {
            gesture = Some(Gesture::DoubleClick(h));
        } else if r.clicked() {
            gesture = Some(Gesture::Click(h));
        } else if r.hovered() {
            let icon = if matches!(h, Handle::NewVertex(_)) {
                egui::CursorIcon::PointingHand
            } else {
                egui::CursorIcon::Grab
            };
            ui.ctx().set_cursor_icon(icon);
        }
        if matches!(h, Handle::Vertex(_) | Handle::NewVertex(_)) {
            let tip = match h {
                Handle::NewVertex(_) => "Click to add a vertex here, then drag it.",
                _ => "Drag to move this vertex (the pushers on its faces follow); double-click to delete it.",
            };
            r.on_hover_text(tip);
        }
    }
    ui.data_mut(|d| d.insert_temp(placed_key(), placed));
    gesture
}

/// Each handle's half side: as large as [`GRAB`] but no larger than half
/// the way to the nearest other handle (in the max norm, so no two squares
/// overlap), so a press takes the handle nearest it; 0 (none) for one
/// that a later handle lies on ([`COINCIDENT`]). Only handles within
/// `2·GRAB` across can limit one: sorted by x, each looks only that far
/// either way (a thousand-vertex outline has four thousand handles, and
/// all pairs of them cost more than a frame).
fn grab_halves(placed: &[(Handle, Pos2)]) -> Vec<f32> {
    let mut order: Vec<usize> = (0..placed.len()).collect();
    order.sort_by(|&a, &b| placed[a].1.x.total_cmp(&placed[b].1.x));
    let mut halves = vec![GRAB; placed.len()];
    for (i, &k) in order.iter().enumerate() {
        let at = placed[k].1;
        for &j in order[i + 1..]
            .iter()
            .take_while(|&&j| placed[j].1.x - at.x < 2.0 * GRAB)
        {
            let p = placed[j].1;
            let d = (p.x - at.x).abs().max((p.y - at.y).abs());
            if d < COINCIDENT {
                // One on the other (a new object's goal on its start):
                // only the later, drawn on top, takes a press, so a drag
                // there moves what is seen on top.
                halves[k.min(j)] = 0.0;
                continue;
            }
            let h = (0.5 * d).clamp(MIN_GRAB, GRAB);
            halves[k] = halves[k].min(h);
            halves[j] = halves[j].min(h);
        }
    }
    halves
}

/// The handles' marks while the pointer is over the picture, so what can
/// be dragged is seen; the one under the pointer (or held) filled.
pub(super) fn draw(
    painter: &egui::Painter,
    picture: &egui::Response,
    view: &View,
    (settings, s, pose): (&Settings, &Scenario, &Pose),
    held: Option<Handle>,
) {
    if !(picture.contains_pointer() || held.is_some()) {
        return;
    }
    let hover = picture.ctx.pointer_hover_pos();
    let handles = edit::handles(settings, s);
    for &(h, place) in &handles {
        let c = screen(view, s, pose, place);
        let lit = held == Some(h) || (held.is_none() && hover.is_some_and(|p| p.distance(c) <= GRAB));
        let fill = |colour: Color32| if lit { colour } else { Color32::WHITE };
        match h {
            Handle::PusherEnd { pusher, .. } => {
                let colour = color32(color_of(s, pusher));
                painter.circle(c, 5.0, fill(colour), Stroke::new(2.0, colour));
            }
            Handle::Vertex(_) => {
                let square = Rect::from_center_size(c, Vec2::splat(7.0));
                painter.rect(
                    square,
                    0.0,
                    fill(DARK),
                    Stroke::new(1.5, DARK),
                    egui::StrokeKind::Middle,
                );
            }
            Handle::NewVertex(_) => {
                let colour = if lit { DARK } else { Color32::from_gray(150) };
                let stroke = Stroke::new(1.5, colour);
                painter.line_segment([c - Vec2::X * 4.0, c + Vec2::X * 4.0], stroke);
                painter.line_segment([c - Vec2::Y * 4.0, c + Vec2::Y * 4.0], stroke);
            }
            Handle::Patch => {
                let r = (s.grasp.patch_radius as f32 * view.scale()).max(2.0) + 4.0;
                let colour = if lit { DARK } else { Color32::from_gray(110) };
                painter.circle_stroke(c, r, Stroke::new(if lit { 2.5 } else { 1.5 }, colour));
            }
            Handle::Pose { which, turn } => {
                let colour = if which == TaskPose::Goal { GOAL } else { DARK };
                if turn {
                    // The knob's arm from the pose's centre of mass.
                    let centre = handles
                        .iter()
                        .find(|(k, _)| *k == Handle::Pose { which, turn: false })
                        .map(|(_, p)| screen(view, s, pose, *p));
                    if let Some(o) = centre {
                        painter.line_segment([o, c], Stroke::new(1.0, colour));
                    }
                    painter.circle(c, 4.5, fill(colour), Stroke::new(1.5, colour));
                } else {
                    let stroke = Stroke::new(1.5, colour);
                    painter.circle(c, 6.0, fill(colour).gamma_multiply(0.6), stroke);
                    painter.line_segment([c - Vec2::X * 9.0, c + Vec2::X * 9.0], stroke);
                    painter.line_segment([c - Vec2::Y * 9.0, c + Vec2::Y * 9.0], stroke);
                }
            }
        }
    }
}
