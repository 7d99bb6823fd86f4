//! A 3D view inside egui: camera interaction (pointer, touch and keys), the
//! paint callback, and text labels projected from 3D onto the picture
//! (placed clear of each other by a [`Placer`], which the caller finishes
//! after adding its own marks). How to use it is written inside the view
//! while the pointer is over it, not in a tooltip that would cover what is
//! below the view.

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

/// The line of sight under screen point `at` of `rect`, from the near
/// plane: `(origin, unit direction)` in the scene.
pub fn ray(camera: &OrbitCamera, rect: Rect, at: Pos2) -> (Vec3, Vec3) {
    let inverse = camera.view_proj(rect.aspect_ratio()).inverse();
    let x = (at.x - rect.left()) / rect.width() * 2.0 - 1.0;
    let y = 1.0 - (at.y - rect.top()) / rect.height() * 2.0;
    let unproject = |depth: f32| {
        let p = inverse * glam::Vec4::new(x, y, depth, 1.0);
        p.truncate() / p.w
    };
    // From the near plane (depth 0) to the far (1).
    let near = unproject(0.0);
    (near, (unproject(1.0) - near).normalize_or_zero())
}

/// The point of the unit sphere (where every cone's rim is drawn) under
/// screen point `at` of `rect`, on the side facing the camera; `None` when
/// the line of sight misses the sphere.
pub fn pick_on_sphere(camera: &OrbitCamera, rect: Rect, at: Pos2) -> Option<Vec3> {
    let (near, d) = ray(camera, rect, at);
    // The eye is outside the sphere, so the smaller root is the front.
    let b = near.dot(d);
    let disc = b * b - (near.length_squared() - 1.0);
    (disc >= 0.0).then(|| near + d * (-b - disc.sqrt()))
}

/// How far one key turns the view (points of drag: 0.01 rad each).
const TURN_STEP: f32 = 8.7;

/// The view's keys while it has the keyboard focus: Shift+arrows turn it
/// (plain arrows too unless `probe_keys`, where they move the probe),
/// `+`/`-` zoom, Home resets.
fn keys(ui: &egui::Ui, camera: &mut OrbitCamera, probe_keys: bool) {
    use egui::{Key, Modifiers};
    let count = |m: Modifiers, k: Key| ui.input_mut(|i| i.count_and_consume_key(m, k)) as f32;
    let mut dx = count(Modifiers::SHIFT, Key::ArrowRight) - count(Modifiers::SHIFT, Key::ArrowLeft);
    let mut dy = count(Modifiers::SHIFT, Key::ArrowDown) - count(Modifiers::SHIFT, Key::ArrowUp);
    if !probe_keys {
        dx += count(Modifiers::NONE, Key::ArrowRight) - count(Modifiers::NONE, Key::ArrowLeft);
        dy += count(Modifiers::NONE, Key::ArrowDown) - count(Modifiers::NONE, Key::ArrowUp);
    }
    if dx != 0.0 || dy != 0.0 {
        camera.orbit(dx * TURN_STEP, dy * TURN_STEP);
    }
    let zoom = count(Modifiers::NONE, Key::Plus) + count(Modifiers::NONE, Key::Equals)
        - count(Modifiers::NONE, Key::Minus);
    if zoom != 0.0 {
        camera.zoom_by(1.2f32.powf(zoom));
    }
    if count(Modifiers::NONE, Key::Home) > 0.0 {
        *camera = OrbitCamera::default();
    }
}

/// Draw `mesh` in a `size` area: drag (one finger) to orbit, right- or
/// shift-drag to pan, scroll or pinch (two fingers, a trackpad, Ctrl+scroll)
/// to zoom, double-click (double-tap) to reset; with the keyboard focus
/// (Tab, or a click) Shift+arrows turn it, +/- zoom, Home resets. A click
/// or tap is the caller's; `probe_click`: the hint also says a click sets
/// the probe and the plain arrows are left to the caller (they move the
/// probe). `labels` are drawn on top; the returned placer holds them (call
/// [`Placer::finish`] when done).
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
    if response.clicked() || response.drag_started() {
        response.request_focus();
    }
    if response.has_focus() {
        hold_arrows(ui, response.id);
        keys(ui, camera, probe_click);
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
    if response.hovered() || response.has_focus() {
        hint(&painter, &mut placer, rect, probe_click, response.has_focus());
    }
    (response, placer)
}

/// How to use the view, in its lower left corner (inside it, so it covers
/// nothing else on the page), while the pointer is over it or it has the
/// keyboard focus.
fn hint(painter: &egui::Painter, placer: &mut Placer, rect: Rect, probe: bool, focused: bool) {
    let mut text =
        String::from("Drag: orbit · right/shift-drag: pan · scroll or pinch: zoom · double-click: reset");
    if probe {
        text.push_str(" · click a cone: the probe inside it, that pusher in focus");
    }
    text.push_str(if focused {
        if probe {
            " · arrows: move the probe · [ ]: along the rim · Shift+arrows: turn · + -: zoom · Home: reset"
        } else {
            " · arrows: turn · + -: zoom · Home: reset"
        }
    } else {
        " · Tab or click here for keys"
    });
    let galley = painter.layout(
        text,
        FontId::proportional(11.0),
        Color32::from_gray(70),
        (rect.width() - 12.0).max(40.0),
    );
    let at = rect.left_bottom() + Vec2::new(6.0, -6.0 - galley.size().y);
    let back = Rect::from_min_size(at, galley.size()).expand(2.0);
    painter.rect_filled(back, 2.0, Color32::from_white_alpha(210));
    placer.mark("view hint", back);
    painter.galley(at, galley, Color32::from_gray(70));
}

/// While widget `id` has the focus, the arrow keys are its own (the 3D view,
/// the slice), not a move of the focus to the next widget.
pub fn hold_arrows(ui: &egui::Ui, id: egui::Id) {
    ui.memory_mut(|m| {
        m.set_focus_lock_filter(
            id,
            egui::EventFilter {
                horizontal_arrows: true,
                vertical_arrows: true,
                ..Default::default()
            },
        );
    });
}
