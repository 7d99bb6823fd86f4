//! The twist-space view: every pusher's motion cone in `[Vx, Vz, ωy]`, and a
//! probe twist judged by the exact stick test with the grip-force interval
//! that would make it stick.

use super::view3d;
use crate::model::{Model, Settings};
use crate::render::{Mesh, OrbitCamera};
use crate::scenes::{AXIS_LENGTH, TwistLayers, pusher_color, twist_mesh};
use egui::{Color32, RichText};
use glam::Vec3;
use std::sync::Arc;

/// What the view keeps between frames.
#[derive(Debug, Clone, Default)]
pub struct TwistView {
    /// The orbit camera.
    pub camera: OrbitCamera,
    /// Which cones are drawn.
    pub layers: TwistLayers,
}

/// An RGB triple as an egui colour.
pub fn color32(c: [f32; 3]) -> Color32 {
    let [r, g, b] = c.map(|x| (x.clamp(0.0, 1.0) * 255.0).round() as u8);
    Color32::from_rgb(r, g, b)
}

/// Axis labels for a twist view with characteristic length `length` (m).
pub fn axis_labels() -> Vec<(Vec3, String)> {
    let l = AXIS_LENGTH + 0.12;
    vec![
        (Vec3::X * l, "Vx [mm/s]".into()),
        (Vec3::Y * l, "Vz [mm/s]".into()),
        (Vec3::Z * l, "ωy·L [mm/s]".into()),
    ]
}

impl TwistView {
    /// The 3D picture alone, `height` points tall (also used by the plan view).
    pub fn picture(&mut self, ui: &mut egui::Ui, model: &Model, layers: TwistLayers, height: f32) {
        let mesh: Arc<Mesh> = Arc::new(twist_mesh(model, &layers));
        let size = egui::vec2(ui.available_width(), height.max(120.0));
        let response = view3d::show(ui, "twist", &mut self.camera, mesh, size, &axis_labels());
        let painter = ui.painter_at(response.rect);
        let mut y = response.rect.top() + 6.0;
        let mut line = |text: String, color: Color32, swatch: bool| {
            let x = response.rect.left() + 8.0;
            if swatch {
                painter.rect_filled(
                    egui::Rect::from_min_size(egui::pos2(x, y + 2.0), egui::vec2(10.0, 10.0)),
                    1.0,
                    color,
                );
            }
            painter.text(
                egui::pos2(if swatch { x + 15.0 } else { x }, y),
                egui::Align2::LEFT_TOP,
                text,
                egui::FontId::proportional(13.0),
                color,
            );
            y += 17.0;
        };
        line(
            format!(
                "ω is drawn as ωy·L with L = {:.1} mm (the object's radius of gyration); cones are unit directions",
                model.length * 1e3
            ),
            Color32::from_gray(60),
            false,
        );
        line("black rod: the probe twist".into(), Color32::from_gray(20), true);
        for (i, p) in model.pushers.iter().enumerate() {
            line(p.name.clone(), color32(pusher_color(i)), true);
        }
        if !model.holds {
            line(
                format!(
                    "The grip cannot hold the object here: it needs ≥ {:.2} N per finger. No cone: every push slips.",
                    model.min_grip
                ),
                Color32::from_rgb(190, 20, 20),
                false,
            );
        }
    }

    /// The whole tab. Returns true when the probe changed.
    pub fn show(&mut self, ui: &mut egui::Ui, model: &Model, settings: &mut Settings) -> bool {
        ui.horizontal(|ui| {
            ui.checkbox(&mut self.layers.curved, "exact cones (surfaces)")
                .on_hover_text("The exact motion cone: every twist the pusher can cause while it sticks.");
            ui.checkbox(&mut self.layers.polyhedral, "polyhedral cones (edges)")
                .on_hover_text("The paper's approximation: the conic hull of the cone's edge rays.");
            ui.checkbox(&mut self.layers.gravity_free, "gravity-free cones (wire)")
                .on_hover_text(
                    "The cone without gravity: what the cone tends to as the grip force grows (Theorem 1).",
                );
        });
        let probe_height = 40.0 + 22.0 * model.pushers.len() as f32;
        let height = ui.available_height() - probe_height - 16.0;
        self.picture(ui, model, self.layers, height);
        probe_panel(ui, model, settings)
    }
}

/// The probe's inputs and, per pusher, its verdict.
fn probe_panel(ui: &mut egui::Ui, model: &Model, settings: &mut Settings) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label(RichText::new("Probe twist").strong()).on_hover_text(
            "A twist of the object at its COM, in object axes. Drag the numbers or type them.",
        );
        for (v, unit) in settings.probe.iter_mut().zip(["Vx mm/s", "Vz mm/s", "ωy deg/s"]) {
            changed |= ui
                .add(egui::DragValue::new(v).speed(0.1).suffix(format!(" {unit}")))
                .changed();
        }
    });
    egui::Grid::new("probe").striped(true).show(ui, |ui| {
        ui.label("pusher");
        ui.label("exact test");
        ui.label("polyhedral cone");
        ui.label("grip that makes it stick");
        ui.end_row();
        for (i, p) in model.pushers.iter().enumerate() {
            ui.colored_label(color32(pusher_color(i)), &p.name);
            match p.probe {
                Some(r) => {
                    let (text, color) = if r.sticks {
                        ("sticks", Color32::from_rgb(20, 130, 40))
                    } else {
                        ("slips", Color32::from_rgb(190, 20, 20))
                    };
                    ui.colored_label(color, text);
                    ui.label(if r.in_polyhedral { "inside" } else { "outside" });
                    ui.label(match r.interval {
                        Some(iv) => match iv.max {
                            Some(hi) => format!("{:.2} .. {:.2} N", iv.min, hi),
                            None => format!("≥ {:.2} N", iv.min),
                        },
                        None => "no grip force".into(),
                    });
                }
                None => {
                    ui.label("—");
                    ui.label("—");
                    ui.label("(zero twist)");
                }
            }
            ui.end_row();
        }
    });
    changed
}
