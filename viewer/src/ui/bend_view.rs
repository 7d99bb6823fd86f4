//! The curvature window: one pusher's exact cone, face by face, against the
//! flat faces the polyhedral cone puts through the same edges. Each face is
//! unrolled onto its flat face — across, the angle along the flat face from
//! its first edge; up, the angle out of it — so that a bend of a few
//! degrees, invisible in 3D, shows as a bump over a straight line. The
//! numbers are the core's (`FaceBend`, DESIGN §3.5); while the window is
//! open the twist view labels the pusher's edges `e1…e4`.

use super::twist_view::color32;
use crate::model::Model;
use crate::scenes::color_of;
use egui::{Color32, FontId, Pos2, Rect, RichText, Sense, Stroke, Vec2, vec2};
use motioncone_core::face_bend::FaceBend;

/// The window's state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct BendView {
    /// The window is open (the twist tab's *Curved faces* toggle).
    pub open: bool,
    /// The pusher shown (file order).
    pub pusher: usize,
}

/// The name of edge `i` (0-based) as the window and the 3D labels say it.
pub fn edge_name(i: usize) -> String {
    format!("e{}", i + 1)
}

/// The largest bend of pusher `i`'s faces, in degrees; `None` without an
/// exact cone.
pub fn largest_deg(model: &Model, i: usize) -> Option<f64> {
    let p = model.pushers.get(i)?;
    p.curved.as_ref()?;
    Some(
        p.bends
            .iter()
            .flatten()
            .map(|b| b.max)
            .fold(0.0, f64::max)
            .to_degrees(),
    )
}

/// The sentence beside the pictures: the largest bend and what it depends on.
pub fn bend_sentence(model: &Model, i: usize) -> String {
    let name = model.pushers.get(i).map_or("?", |p| p.name.as_str());
    match largest_deg(model, i) {
        None => format!("{name} has no exact cone here, so there are no faces to compare."),
        Some(d) if d < 0.005 => format!(
            "{name}'s faces are flat (largest bend {d:.2}°): no weight acts in the plane of the push, so \
             the exact cone is the polyhedral one."
        ),
        Some(d) => format!(
            "{name}'s faces bend up to {d:.2}° away from the flat faces through the same edges. The weight \
             in the plane does it: the bend is 0 on a horizontal table or without gravity, and it grows as \
             the grip drops."
        ),
    }
}

/// The window, while `view.open`.
pub fn show(ctx: &egui::Context, view: &mut BendView, model: &Model) {
    let mut open = view.open;
    egui::Window::new("Curved faces: exact against polyhedral")
        .open(&mut open)
        .resizable(false)
        // Over the grasp panel, so the 3D view (with its labelled edges) and
        // the slice stay in sight.
        .pivot(egui::Align2::RIGHT_TOP)
        .default_pos(ctx.content_rect().right_top() + vec2(-8.0, 30.0))
        .default_width(320.0)
        .show(ctx, |ui| body(ui, view, model));
    view.open = open;
}

fn body(ui: &mut egui::Ui, view: &mut BendView, model: &Model) {
    ui.set_max_width(320.0);
    ui.label(
        "Each face of the exact cone lies between two neighbouring edges (the rays e1…e4, labelled in \
         the 3D view). The polyhedral cone replaces it by the flat face through the same two edges. \
         Below, each face is unrolled onto that flat face: across, the angle along it from its first \
         edge; up, the angle out of it (above the line: the exact face bulges outward).",
    );
    ui.horizontal(|ui| {
        egui::ComboBox::new("bend pusher", "pusher")
            .selected_text(model.pushers.get(view.pusher).map_or("—", |p| p.name.as_str()))
            .show_ui(ui, |ui| {
                for (i, p) in model.pushers.iter().enumerate() {
                    ui.selectable_value(&mut view.pusher, i, &p.name);
                }
            });
    });
    let i = view.pusher.min(model.pushers.len().saturating_sub(1));
    let color = color32(color_of(&model.scenario, i));
    ui.label(RichText::new(bend_sentence(model, i)).color(color).strong());
    let Some(p) = model.pushers.get(i) else { return };
    let facets = model.scenario.pushers[i].friction_cone.facets();
    for (bend, &(a, b)) in p.bends.iter().zip(facets) {
        let title = format!("{} to {}", edge_name(a), edge_name(b));
        match bend {
            Some(bend) => {
                ui.label(format!("{title}: up to {:.2}°", bend.max.to_degrees()));
                face_plot(ui, bend, color);
            }
            None => {
                ui.label(format!("{title}: edges opposite, no flat face"));
            }
        }
    }
    ui.label(
        RichText::new(
            "The vertical scale is stretched to the largest bend (its value at the top), so even a small \
             bend shows; across, the scale is the face's whole angle.",
        )
        .weak(),
    );
}

/// One face unrolled: the flat face as a straight line, the exact face as a
/// curve, the gap between them shaded.
fn face_plot(ui: &mut egui::Ui, bend: &FaceBend, color: Color32) {
    let (rect, _) = ui.allocate_exact_size(vec2(300.0, 78.0), Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, Color32::WHITE);
    let plot = Rect::from_min_max(rect.min + vec2(34.0, 10.0), rect.max - vec2(8.0, 16.0));
    // Stretched so the largest |bend| fills the half-height; at least 0.5°
    // full scale, so that a flat face stays visibly flat.
    let top = bend.max.to_degrees().max(0.5);
    let lo = bend.profile.iter().map(|p| p[1].to_degrees()).fold(0.0, f64::min);
    let bottom = if lo < -1e-6 { -top } else { -top * 0.25 };
    let to_screen = |along: f64, out: f64| -> Pos2 {
        let x = plot.left() + (along / bend.span.max(1e-12)) as f32 * plot.width();
        let y = plot.bottom() - ((out - bottom) / (top - bottom)) as f32 * plot.height();
        Pos2::new(x, y)
    };
    let curve: Vec<Pos2> = bend
        .profile
        .iter()
        .map(|p| to_screen(p[0], p[1].to_degrees()))
        .collect();
    for w in curve.windows(2) {
        let (a, b) = (w[0], w[1]);
        let base = |p: Pos2| Pos2::new(p.x, to_screen(0.0, 0.0).y);
        painter.add(egui::Shape::convex_polygon(
            vec![a, b, base(b), base(a)],
            color.gamma_multiply(0.25),
            Stroke::NONE,
        ));
    }
    let flat = [to_screen(0.0, 0.0), to_screen(bend.span, 0.0)];
    painter.line_segment(flat, Stroke::new(2.0, Color32::from_gray(90)));
    painter.add(egui::Shape::line(curve, Stroke::new(2.0, color)));
    let font = FontId::proportional(11.0);
    let ink = Color32::from_gray(70);
    painter.text(
        Pos2::new(plot.left() - 3.0, to_screen(0.0, top).y),
        egui::Align2::RIGHT_CENTER,
        format!("{top:.1}°"),
        font.clone(),
        ink,
    );
    painter.text(
        Pos2::new(plot.left() - 3.0, flat[0].y),
        egui::Align2::RIGHT_CENTER,
        "0°",
        font.clone(),
        ink,
    );
    painter.text(
        Pos2::new(plot.right(), rect.bottom() - 2.0),
        egui::Align2::RIGHT_BOTTOM,
        format!("{:.0}° along the flat face", bend.span.to_degrees()),
        font.clone(),
        ink,
    );
    painter.text(
        flat[1] + Vec2::new(-2.0, 3.0),
        egui::Align2::RIGHT_TOP,
        "flat face",
        font,
        Color32::from_gray(90),
    );
}
