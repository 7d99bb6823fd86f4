//! A 3D view inside egui: camera interaction, the paint callback, and text
//! labels projected from 3D onto the picture (placed clear of each other by
//! a [`Placer`], which the caller finishes after adding its own marks).

use super::labels::Placer;
use crate::render::{Mesh, OrbitCamera, SceneCallback};
use eframe::egui_wgpu;
use egui::{Color32, FontId, Pos2, Rect, Sense, Vec2};
use glam::Vec3;
use std::sync::Arc;

/// Where a point of the scene appears in `rect`, if in front of the camera.
pub fn project(camera: &OrbitCamera, rect: Rect, p: Vec3) -> Option<Pos2> {
    let clip = camera.view_proj(rect.aspect_ratio()) * p.extend(1.0);
    (clip.w > 1e-6).then(|| {
        let ndc = clip.truncate() / clip.w;
        Pos2::new(
            rect.left() + (ndc.x + 1.0) * 0.5 * rect.width(),
            rect.top() + (1.0 - ndc.y) * 0.5 * rect.height(),
        )
    })
}

/// The point of the unit sphere (where every cone's rim is drawn) under
/// screen point `at` of `rect`, on the side facing the camera; `None` when
/// the line of sight misses the sphere.
pub fn pick_on_sphere(camera: &OrbitCamera, rect: Rect, at: Pos2) -> Option<Vec3> {
    let inverse = camera.view_proj(rect.aspect_ratio()).inverse();
    let x = (at.x - rect.left()) / rect.width() * 2.0 - 1.0;
    let y = 1.0 - (at.y - rect.top()) / rect.height() * 2.0;
    let unproject = |depth: f32| {
        let p = inverse * glam::Vec4::new(x, y, depth, 1.0);
        p.truncate() / p.w
    };
    // The line of sight from the near plane (depth 0) to the far (1); the
    // eye is outside the sphere, so the smaller root is the front.
    let near = unproject(0.0);
    let d = (unproject(1.0) - near).normalize();
    let b = near.dot(d);
    let disc = b * b - (near.length_squared() - 1.0);
    (disc >= 0.0).then(|| near + d * (-b - disc.sqrt()))
}

/// Draw `mesh` in a `size` area: drag (one finger) to orbit, right- or
/// shift-drag to pan, scroll or pinch (two fingers, a trackpad, Ctrl+scroll)
/// to zoom, double-click (double-tap) to reset; a click or tap is the
/// caller's; `probe_click`: the hover text
/// also says a click sets the probe (the caller acts on it, with
/// [`pick_on_sphere`]). `labels` are drawn on top; the
/// returned placer holds them (call [`Placer::finish`] when done).
pub fn show(
    ui: &mut egui::Ui,
    view: &'static str,
    camera: &mut OrbitCamera,
    mesh: Arc<Mesh>,
    size: Vec2,
    labels: &[(Vec3, String)],
    probe_click: bool,
) -> (egui::Response, Placer) {
    let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
    let (shift, pinch, zoom) = ui.input(|i| (i.modifiers.shift, i.multi_touch(), i.zoom_delta()));
    let delta = response.drag_delta();
    // Two fingers (their first also drives the pointer) pinch to zoom and
    // do not orbit; one finger drags as the mouse does.
    if let Some(touch) = pinch {
        if response.dragged() || rect.contains(touch.center_pos) {
            camera.zoom_by(touch.zoom_delta);
        }
    } else if response.dragged_by(egui::PointerButton::Secondary)
        || (shift && response.dragged_by(egui::PointerButton::Primary))
    {
        camera.pan(delta.x, delta.y, rect.height());
    } else if response.dragged_by(egui::PointerButton::Primary) {
        camera.orbit(delta.x, delta.y);
    }
    if response.hovered() && pinch.is_none() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            camera.zoom(scroll);
        }
        // Ctrl+scroll and a trackpad's pinch arrive as a zoom factor.
        if (zoom - 1.0).abs() > 1e-6 {
            camera.zoom_by(zoom);
        }
    }
    if response.double_clicked() {
        *camera = OrbitCamera::default();
    }
    let ppp = ui.ctx().pixels_per_point();
    let px = [
        (rect.width() * ppp).round().max(1.0) as u32,
        (rect.height() * ppp).round().max(1.0) as u32,
    ];
    ui.painter().add(egui_wgpu::Callback::new_paint_callback(
        rect,
        SceneCallback {
            view,
            mesh,
            camera: *camera,
            size: px,
            coarse: ui.input(|i| i.pointer.any_down()),
        },
    ));
    let painter = ui.painter_at(rect);
    let mut placer = Placer::new(view, rect);
    for (p, text) in labels {
        if let Some(at) = project(camera, rect, *p) {
            placer.label(
                &painter,
                at,
                2.0,
                text,
                FontId::proportional(14.0),
                Color32::from_gray(30),
            );
        }
    }
    let hint = "Drag: orbit · right/shift-drag: pan · scroll or pinch: zoom · double-click: reset";
    let response = if probe_click {
        response.on_hover_text(format!("{hint} · click the sphere: set the probe"))
    } else {
        response.on_hover_text(hint)
    };
    (response, placer)
}
