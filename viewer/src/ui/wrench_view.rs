//! The wrench-space lesson: how a motion cone is built, one step at a time,
//! each with a sentence or two of explanation. Step 3 magnifies the weight's
//! shift when it is too small to see, and says by how much.

use super::twist_view::WARN;
use super::twist_view::color32;
use super::view3d;
use crate::model::GraspState;
use crate::model::Model;
use crate::render::OrbitCamera;
use crate::scenes::{
    AXIS_LENGTH, LESSON_STEPS, MOMENT_HEIGHT, WrenchScale, pusher_color, shift_magnification, wrench_mesh,
};
use crate::verdict::verdict;
use egui::RichText;
use glam::Vec3;
use std::sync::Arc;

/// What the lesson keeps between frames.
#[derive(Debug, Clone, Default)]
pub struct WrenchView {
    /// The orbit camera.
    pub camera: OrbitCamera,
    /// Which pusher's cone is built.
    pub pusher: usize,
}

/// Title and explanation of each step.
pub const STEPS: [(&str, &str); LESSON_STEPS] = [
    (
        "The fingers' friction: the limit surface",
        "Every force and moment the fingers' friction can resist lies inside this ellipsoid. \
         It grows with the grip force. A wrench on its surface makes the object slide in the grasp.",
    ),
    (
        "The pusher's friction cone",
        "While the object sticks to the pusher, the pusher can press on it with any wrench inside this cone \
         (its contact normal ± friction, at each end of the contact).",
    ),
    (
        "Gravity shifts the cone",
        "The fingers must also carry the object's weight (black arrow), so the cone's tip moves there. \
         A lighter grip shrinks the ellipsoid against the same weight; the picture keeps the ellipsoid's size, so \
         the weight's shift grows instead.",
    ),
    (
        "The wrench set: where cone meets surface",
        "The object slides in the grasp, while sticking to the pusher, exactly when the fingers feel a wrench \
         that is both in the shifted cone and on the ellipsoid: this black curve bounds that set.",
    ),
    (
        "The normals become the motion cone",
        "Friction opposes sliding, so the object moves along the ellipsoid's normal at the wrench it feels. \
         These normals, moved to the centre of mass, are the motion cone of the Twist space tab. \
         If the grip is too light the shifted cone's tip leaves the ellipsoid: the fingers alone cannot hold \
         the object, and a push sticks only while the pusher carries part of the weight.",
    ),
];

impl WrenchView {
    /// The whole tab.
    /// `step`: the lesson's step, 1-based (the document's).
    pub fn show(&mut self, ui: &mut egui::Ui, model: &Model, step: &mut usize) {
        self.pusher = self.pusher.min(model.pushers.len().saturating_sub(1));
        // On a phone the row wraps; elsewhere it is one row of body text.
        let wrap = ui.available_width() < 600.0;
        let row = |ui: &mut egui::Ui| {
            ui.label("Pusher:");
            for (i, p) in model.pushers.iter().enumerate() {
                ui.selectable_value(
                    &mut self.pusher,
                    i,
                    RichText::new(&p.name).color(color32(pusher_color(&p.name))),
                );
            }
            ui.separator();
            if ui.button("< Back").clicked() {
                *step = step.saturating_sub(1).max(1);
            }
            for k in 1..=LESSON_STEPS {
                ui.selectable_value(step, k, format!("{k}"));
            }
            if ui.button("Next >").clicked() {
                *step = (*step + 1).min(LESSON_STEPS);
            }
        };
        let lesson = if wrap {
            ui.horizontal_wrapped(row)
        } else {
            ui.horizontal(row)
        };
        crate::spots::mark(ui, crate::spots::Spot::Lesson, lesson.response.rect);
        *step = (*step).clamp(1, LESSON_STEPS);
        let step = *step;
        let (title, text) = STEPS[step - 1];
        ui.label(RichText::new(format!("Step {} of {LESSON_STEPS}: {title}", step)).heading());
        ui.label(text);
        let Some(c) = model
            .pushers
            .get(self.pusher)
            .and_then(|p| p.construction.as_ref())
        else {
            let v = verdict(model);
            ui.colored_label(WARN, RichText::new(&v.headline).strong());
            let why = match model.state {
                GraspState::NeedsPusher => {
                    "This construction needs a support that holds the object on its own: the weight must put the \
                     shifted cone's tip inside the ellipsoid. Here it lies outside, so a pusher direction \
                     meets the ellipsoid twice or not at all, and there is no picture to draw. Some pushes \
                     can still stick while the pusher carries part of the weight: the Twist space tab draws \
                     them as the sets of twists the exact test accepts."
                }
                _ => "No push is possible here, so there is nothing to construct.",
            };
            ui.colored_label(WARN, why);
            return;
        };
        let k = shift_magnification(c);
        let magnified = step == 3 && k > 1.0;
        let note = magnified.then(|| {
            format!(
                "The weight's shift is drawn ×{k:.0}: it is only {:.1} % of what the fingers' friction can \
                 resist at this grip, too small to see at true scale (steps 4 and 5 are at true scale).",
                100.0 * model.weight / c.surface.force
            )
        });
        let l = AXIS_LENGTH + 0.12;
        let labels = vec![
            (Vec3::X * l, "fx [N]".to_string()),
            (Vec3::Y * l, "fz [N]".to_string()),
            (Vec3::Z * l, "m [N·mm]".to_string()),
        ];
        ui.label(format!(
            "Drawn at the fingers. Scale: 1 unit = {:.2} N of force, {:.2} N·mm of moment (the ellipsoid's \
             semi-axes; its moment axis is drawn {MOMENT_HEIGHT} tall).",
            c.surface.force,
            c.surface.moment * 1e3
        ))
        .on_hover_text(
            "The ellipsoid is scaled to a unit sphere in force so its shape, not its size, shows; the numbers \
             say what one unit is.",
        );
        let mesh = Arc::new(wrench_mesh(model, self.pusher, step));
        // Two lines under the picture are always kept for the step-3 note,
        // so the picture does not move between steps.
        let note_height = 2.0 * ui.text_style_height(&egui::TextStyle::Body) + ui.spacing().item_spacing.y;
        let size = egui::vec2(
            ui.available_width(),
            (ui.available_height() - note_height - ui.spacing().item_spacing.y).max(120.0),
        );
        let camera = self.camera;
        let (response, mut placer) = view3d::show(ui, "wrench", &mut self.camera, mesh, size, &labels, false);
        crate::spots::mark(ui, crate::spots::Spot::WrenchView, response.rect);
        if magnified {
            let s = WrenchScale::new(c.surface.force, c.surface.moment);
            if let Some(tip) = view3d::project(&camera, response.rect, s.point(c.apex) * k) {
                let painter = ui.painter_at(response.rect);
                placer.label(
                    &painter,
                    tip,
                    6.0,
                    &format!("weight, drawn ×{k:.0}"),
                    egui::FontId::proportional(14.0),
                    egui::Color32::from_gray(20),
                );
            }
        }
        placer.finish(ui.ctx());
        let w = ui.available_width();
        ui.allocate_ui(egui::vec2(w, note_height), |ui| {
            ui.set_min_size(egui::vec2(w, note_height));
            if let Some(n) = note {
                ui.label(RichText::new(n).strong());
            }
        });
    }
}
