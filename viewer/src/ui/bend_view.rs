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
         edge; up and down, the angle out of it: above the line the exact face bulges outward, beyond \
         the flat face; below it, inward (the side is the exact stick test's).",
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
            "The vertical scale is stretched to the largest bend (its signed value at the end the curve \
             reaches), so even a small bend shows; across, the scale is the face's whole angle.",
        )
        .weak(),
    );
}

/// The vertical range of a face's plot (degrees, `top > 0 ≥ bottom` or
/// `top ≥ 0 > bottom`): the side the curve is on gets the full height of
/// the largest |bend| (at least 0.5°), the other a quarter of it, or the
/// same when the curve crosses the line. Signed as the core's `FaceBend`:
/// above 0° the exact face bulges outward.
pub fn scale(bend: &FaceBend) -> (f64, f64) {
    let full = bend.max.to_degrees().max(0.5);
    let hi = bend.profile.iter().map(|p| p[1].to_degrees()).fold(0.0, f64::max);
    let lo = bend.profile.iter().map(|p| p[1].to_degrees()).fold(0.0, f64::min);
    let up = if hi > 1e-6 { full } else { full * 0.25 };
    let down = if lo < -1e-6 { full } else { full * 0.25 };
    (up, -down)
}

/// One face unrolled: the flat face as a straight line, the exact face as a
/// curve, the gap between them shaded.
fn face_plot(ui: &mut egui::Ui, bend: &FaceBend, color: Color32) {
    let (rect, _) = ui.allocate_exact_size(vec2(300.0, 78.0), Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, Color32::WHITE);
    let plot = Rect::from_min_max(rect.min + vec2(34.0, 10.0), rect.max - vec2(8.0, 16.0));
    // The scale runs from the lowest to the highest point of the curve
    // (and the 0° line), stretched so the largest |bend| fills the plot; at
    // least 0.5° full scale, so that a flat face stays visibly flat. Each
    // end is labelled with its own signed value.
    let (top, bottom) = scale(bend);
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
    for end in [top, bottom].into_iter().filter(|v| v.abs() > 1e-9) {
        painter.text(
            Pos2::new(plot.left() - 3.0, to_screen(0.0, end).y),
            egui::Align2::RIGHT_CENTER,
            format!("{end:+.1}°"),
            font.clone(),
            ink,
        );
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use motioncone_core::stick::sticks;

    /// Curve, axis and legend agree: every face's curve lies within its
    /// axis, the end it reaches furthest is labelled with that signed bend,
    /// and the side is the exact test's (above the line the cone's inside
    /// lies toward the flat face: an outward bulge). On the T at 25 N,
    /// `left`'s two big faces bend opposite ways, as a thin bent sheet does.
    #[test]
    fn each_face_s_curve_is_on_the_side_its_axis_and_the_stick_test_say() {
        let model = crate::model::t_shape().model().expect("the T");
        let length = model.length;
        for (i, p) in model.pushers.iter().enumerate() {
            let cone = &model.scenario.pushers[i].friction_cone;
            let curved = p.curved.as_ref().expect("held at 25 N");
            for (bend, face) in p.bends.iter().zip(&curved.faces) {
                let Some(bend) = bend else { continue };
                let (top, bottom) = scale(bend);
                let k = (0..bend.profile.len())
                    .max_by(|&a, &b| bend.profile[a][1].abs().total_cmp(&bend.profile[b][1].abs()))
                    .expect("rays");
                let out = bend.profile[k][1].to_degrees();
                for q in &bend.profile {
                    let v = q[1].to_degrees();
                    assert!(
                        v <= top + 1e-9 && v >= bottom - 1e-9,
                        "{}: {v} outside [{bottom}, {top}]",
                        p.name
                    );
                }
                if out.abs() < 0.5 {
                    continue;
                }
                let end = if out > 0.0 { top } else { bottom };
                assert!(
                    (end - out).abs() < 1e-9,
                    "{}: axis end {end} for a bend of {out}",
                    p.name
                );
                // The stick test beside the furthest ray, toward the flat face.
                let d =
                    |t: motioncone_core::Twist| glam::DVec3::new(t.0.x, t.0.y, t.0.z * length).normalize();
                let (e0, e1, ray) = (d(face[0].twist), d(face[face.len() - 1].twist), d(face[k].twist));
                let mut n = e0.cross(e1).normalize();
                if n.dot(ray) < 0.0 {
                    n = -n;
                }
                let toward = (ray - 1e-4 * n).normalize();
                let inside = sticks(&model.grasp, cone, crate::model::view_twist(toward, length));
                assert_eq!(inside, out > 0.0, "{}: {out}°", p.name);
            }
        }
        let left: Vec<f64> = model.pushers[0]
            .bends
            .iter()
            .flatten()
            .filter(|b| b.max.to_degrees() > 1.0)
            .map(|b| {
                b.profile
                    .iter()
                    .map(|q| q[1])
                    .fold(0.0, |a: f64, x| if x.abs() > a.abs() { x } else { a })
            })
            .collect();
        assert_eq!(left.len(), 2, "{left:?}");
        assert!(left[0] * left[1] < 0.0, "one out, one in: {left:?}");
    }
}
