//! A drag does not stall (issue 28, item 13): while the pointer is held,
//! the model's slice (half of a recompute) is kept from before the drag, as
//! the not-certain part is, and both are recomputed on release, to exactly
//! what the core gives for the new settings. A drag of the slice's own ω
//! recomputes the slice at every step. No rendering needed.

use egui_kittest::Harness;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::model::Model;

mod common;

fn model(h: &Harness<'_, ViewerApp>) -> Model {
    h.state().model().expect("a model").clone()
}

fn press(pressed: bool) -> egui::Event {
    egui::Event::PointerButton {
        pos: egui::pos2(5.0, 300.0),
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    }
}

/// Hold the pointer, run `edit` on the app as a slider's drag would, and
/// step two frames.
fn during_a_drag(h: &mut Harness<'_, ViewerApp>, edit: impl FnOnce(&mut ViewerApp)) {
    h.event(egui::Event::PointerMoved(egui::pos2(5.0, 300.0)));
    h.event(press(true));
    h.step();
    edit(h.state_mut());
    h.state_mut().edited();
    h.step();
    h.step();
}

#[test]
fn during_a_drag_the_slice_is_kept_and_recomputed_on_release() {
    let mut h = common::harness_at([1280.0, 800.0]);
    let before = model(&h).slice.expect("a slice at start");
    during_a_drag(&mut h, |app| app.doc.settings.grip = 8.0);
    let now = model(&h);
    assert!((now.grip - 8.0).abs() < 1e-12, "the cones follow the drag");
    assert_eq!(
        now.slice.as_ref(),
        Some(&before),
        "the slice is kept while dragging"
    );
    h.event(press(false));
    h.run();
    let fresh = h.state().doc.settings.model().expect("valid");
    let now = model(&h);
    assert_eq!(
        now.slice, fresh.slice,
        "recomputed on release, as the core gives it"
    );
    assert_ne!(now.slice.as_ref(), Some(&before), "8 N changes the slice");
}

#[test]
fn a_drag_of_the_slice_s_own_omega_recomputes_it_at_every_step() {
    let mut h = common::harness_at([1280.0, 800.0]);
    during_a_drag(&mut h, |app| app.doc.settings.slice_omega = 30.0);
    let slice = model(&h).slice.expect("a slice");
    assert!(
        (slice.omega - 30.0).abs() < 1e-12,
        "the slice follows its ω during the drag"
    );
    let fresh = h.state().doc.settings.model().expect("valid");
    assert_eq!(Some(slice), fresh.slice);
}
