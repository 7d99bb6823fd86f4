//! What the viewer's kittest files share: a harness on the whole app at a
//! window size, and the text a person sees on screen.
#![allow(dead_code)] // each test file uses its own part

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT as _, Queryable as _};
use motioncone_viewer::ViewerApp;

/// The app in a `size` window (points), after its first frame.
pub fn harness_at(size: [f32; 2]) -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size(size)
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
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
