//! The grasp in 2D, in the gripper's frame: the finger patch stays put and the
//! object (with the pushers stuck to it) moves to the configuration shown.
//! Also drawn: each pusher's friction cone, gravity, and the object at the
//! goal as a faint outline.

use super::twist_view::color32;
use crate::model::Model;
use crate::scenes::pusher_color;
use egui::{Color32, Pos2, Rect, Sense, Shape, Stroke, Vec2};
use motioncone_core::friction_cone::PusherShape;
use motioncone_core::kinematics::rotate;
use motioncone_core::spatial::Vec2 as P;
use motioncone_core::{Pose, Scenario};

/// Maps object points at a configuration to the screen.
struct View {
    rect: Rect,
    /// Screen points per metre.
    scale: f32,
}

impl View {
    fn new(rect: Rect, scenario: &Scenario) -> Self {
        let at = scenario.grasp.at;
        let reach = scenario
            .object
            .polygon
            .vertices()
            .iter()
            .map(|v| (v - at).norm())
            .fold(0.0, f64::max);
        // Room for the object to slide its own size in any direction.
        let half = (reach * 1.35) as f32;
        Self {
            rect,
            scale: 0.5 * rect.width().min(rect.height()) / half.max(1e-3),
        }
    }

    /// A gripper-frame point (m) on the screen (z up).
    fn screen(&self, p: P) -> Pos2 {
        self.rect.center() + Vec2::new(p.x as f32, -(p.y as f32)) * self.scale
    }

    /// An object point at configuration `q` on the screen: `R(θ)(p − at) + (X, Z)`.
    fn object(&self, scenario: &Scenario, q: &Pose, p: P) -> Pos2 {
        self.screen(rotate(q.theta, p - scenario.grasp.at) + P::new(q.x, q.z))
    }
}

fn filled_polygon(points: &[Pos2], fill: Color32) -> Shape {
    let mut triangles: Vec<u32> = Vec::new();
    earcut::Earcut::new().earcut(points.iter().map(|p| [p.x, p.y]), &[], &mut triangles);
    let mut mesh = egui::Mesh::default();
    for p in points {
        mesh.colored_vertex(*p, fill);
    }
    mesh.indices = triangles;
    Shape::mesh(mesh)
}

/// Draw the grasp at `pose`; `active` is the pusher in use (plan playback).
pub fn show(ui: &mut egui::Ui, model: &Model, pose: &Pose, active: Option<usize>, size: Vec2) {
    let (rect, _) = ui.allocate_exact_size(size, Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 4.0, Color32::from_gray(250));
    let s = &model.scenario;
    let view = View::new(rect, s);
    let outline = |q: &Pose| -> Vec<Pos2> {
        s.object
            .polygon
            .vertices()
            .iter()
            .map(|v| view.object(s, q, *v))
            .collect()
    };

    // The goal, faint and dashed.
    let goal = outline(&s.task.goal);
    let mut closed = goal.clone();
    closed.extend(goal.first().copied());
    painter.extend(Shape::dashed_line(
        &closed,
        Stroke::new(1.0, Color32::from_gray(150)),
        5.0,
        4.0,
    ));

    let now = outline(pose);
    painter.add(filled_polygon(&now, Color32::from_rgb(222, 226, 235)));
    painter.add(Shape::closed_line(now, Stroke::new(1.5, Color32::from_gray(60))));

    for (i, p) in s.pushers.iter().enumerate() {
        let c = color32(pusher_color(i));
        let lit = active.is_none_or(|a| a == i);
        let width = if active == Some(i) { 6.0 } else { 4.0 };
        let ends: Vec<P> = match p.shape {
            PusherShape::Point(a) => vec![a],
            PusherShape::Line(a, b) => vec![a, b],
        };
        let color = if lit { c } else { c.gamma_multiply(0.3) };
        match ends.as_slice() {
            [a, b] => {
                painter.line_segment(
                    [view.object(s, pose, *a), view.object(s, pose, *b)],
                    Stroke::new(width, color),
                );
            }
            [a] => {
                painter.circle_filled(view.object(s, pose, *a), width, color);
            }
            _ => {}
        }
        // Friction cone: the force directions of the core's cone generators,
        // at each contact end, 10 mm long into the object.
        let forces: Vec<P> = p
            .friction_cone
            .generators()
            .iter()
            .map(|g| P::new(g.0.x, g.0.y))
            .collect();
        for end in &ends {
            let apex = view.object(s, pose, *end);
            let tips: Vec<Pos2> = forces
                .iter()
                .take(2)
                .map(|f| view.object(s, pose, *end + f.normalize() * 0.010))
                .collect();
            if let [t0, t1] = tips.as_slice() {
                painter.add(Shape::convex_polygon(
                    vec![apex, *t0, *t1],
                    color.gamma_multiply(0.25),
                    Stroke::new(1.0, color),
                ));
            }
        }
        painter.text(
            view.object(s, pose, ends[0]),
            egui::Align2::RIGHT_BOTTOM,
            &p.name,
            egui::FontId::proportional(12.0),
            color,
        );
    }

    // The finger patch, fixed in the gripper frame.
    let patch_ok = model.on_object;
    let patch_color = if patch_ok {
        Color32::from_rgba_unmultiplied(40, 40, 40, 170)
    } else {
        Color32::from_rgba_unmultiplied(200, 20, 20, 190)
    };
    let r = s.grasp.patch_radius as f32 * view.scale;
    painter.circle_filled(view.screen(P::zeros()), r.max(2.0), patch_color);

    // Gravity at the COM, in object axes turned with the object.
    let com = view.object(s, pose, s.object.com);
    painter.circle_filled(com, 3.0, Color32::BLACK);
    let g = s.gravity.direction;
    if s.gravity.in_plane() > 0.0 {
        let tip = com + Vec2::new(rotate(pose.theta, g).x as f32, -(rotate(pose.theta, g).y as f32)) * 40.0;
        painter.arrow(com, tip - com, Stroke::new(2.0, Color32::from_gray(20)));
        painter.text(
            tip,
            egui::Align2::LEFT_TOP,
            format!("g: {:.2} N", s.object.mass * s.gravity.in_plane()),
            egui::FontId::proportional(12.0),
            Color32::from_gray(20),
        );
    }
    let [x, z, th] = pose.to_display();
    let status = if patch_ok {
        "finger patch on the object"
    } else {
        "finger patch OFF the object: the grasp is lost"
    };
    painter.text(
        rect.left_bottom() + Vec2::new(6.0, -6.0),
        egui::Align2::LEFT_BOTTOM,
        format!("q = [{x:.1} mm, {z:.1} mm, {th:.1}°] · {status} · dashed: goal"),
        egui::FontId::proportional(12.0),
        if patch_ok {
            Color32::from_gray(40)
        } else {
            Color32::from_rgb(190, 20, 20)
        },
    );
}
