//! What the viewer's kittest files share: a harness on the whole app at a
//! window size, and the text a person sees on screen.
#![allow(dead_code)] // each test file uses its own part

use egui::Pos2;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT as _, Queryable as _};
use motioncone_viewer::ViewerApp;
use motioncone_viewer::ui::labels::{PaintedView, painted};

/// The app in a `size` window (points), after its first frame.
pub fn harness_at(size: [f32; 2]) -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size(size)
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
}

/// The app in a `size` window with frames `dt` seconds apart (the
/// harness's default is 0.25 s: too slow for a double click), after its
/// first frame.
pub fn harness_with_dt(size: [f32; 2], dt: f32) -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size(size)
        .with_step_dt(dt)
        .with_max_steps(60)
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
}

/// The app in a `size` window drawn through wgpu (lavapipe on CI) in the
/// light theme, after its first frame: for tests that render or snapshot.
pub fn rendering_harness_at(size: [f32; 2]) -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size(size)
        .with_theme(egui::Theme::Light)
        .wgpu()
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
}

/// What picture `name` (`"grasp"`, `"twist"`, …) painted in the last frame,
/// if it was drawn.
pub fn painted_view(h: &Harness<'_, ViewerApp>, name: &str) -> Option<PaintedView> {
    painted(&h.ctx).views.into_iter().find(|v| v.view == name)
}

/// Every label's and value's text on screen.
pub fn texts(h: &Harness<'_, ViewerApp>) -> Vec<String> {
    h.query_all(By::new().include_labels())
        .filter_map(|n| {
            let a = n.accesskit_node();
            (a.role() != Role::TextRun).then(|| a.label().or_else(|| a.value()))?
        })
        .collect()
}

/// Step frames (the search runs a slice per frame) until the Plan tab's
/// search has ended, or 2000 frames have passed.
pub fn step_until_planned(h: &mut Harness<'_, ViewerApp>) {
    let mut steps = 0;
    while h.state().plan.outcome.is_none() && steps < 2000 {
        h.step();
        std::thread::sleep(std::time::Duration::from_millis(5));
        steps += 1;
    }
}

/// The side panel's *New object from the template* on template `shape`
/// (`"L"`, `"T"`, …), the Outline section opened first.
pub fn new_object_from_template(h: &mut Harness<'static, ViewerApp>, shape: &str) {
    h.get_by_label("Outline and templates").click();
    h.run();
    h.get_by_label("template").click();
    h.run();
    h.get_by_label(shape).click();
    h.run();
    h.get_by_label("New object from the template").click();
    h.run();
}

/// Press at `from`, move to `to` in steps, release.
pub fn drag(h: &mut Harness<'_, ViewerApp>, from: Pos2, to: Pos2) {
    h.hover_at(from);
    h.run();
    h.drag_at(from);
    h.run();
    for k in 1..=6 {
        h.hover_at(from + (to - from) * (k as f32 / 6.0));
        h.run();
    }
    h.drop_at(to);
    h.run();
}
