//! Undo and Redo over the one document (`motioncone_viewer::document`),
//! driven as a person would: a slider set, a slider dragged in one press,
//! a scenario picked, a link opened, a tour step; each undone and redone by
//! the top bar's buttons and by Ctrl+Z / Ctrl+Shift+Z. A view change alone
//! and a refused edit are no steps. No rendering needed.

use egui::accesskit::Role;
use egui::{Key, Modifiers};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;

mod common;

fn harness() -> Harness<'static, ViewerApp> {
    common::harness_at([1500.0, 900.0])
}

fn grip(h: &Harness<'_, ViewerApp>) -> f64 {
    h.state().doc.settings.grip
}

fn enabled(h: &Harness<'_, ViewerApp>, label: &str) -> bool {
    !h.get_by_label(label).accesskit_node().is_disabled()
}

fn click(h: &mut Harness<'_, ViewerApp>, label: &str) {
    h.get_by_label(label).click();
    h.run();
}

#[test]
fn a_slider_edit_is_undone_and_redone_by_the_buttons_and_the_keys() {
    let mut h = harness();
    assert!(
        !enabled(&h, "Undo") && !enabled(&h, "Redo"),
        "nothing to undo at start"
    );
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(7.5);
    h.run();
    assert!((grip(&h) - 7.5).abs() < 1e-9);
    assert!(enabled(&h, "Undo") && !enabled(&h, "Redo"));

    click(&mut h, "Undo");
    assert!((grip(&h) - 25.0).abs() < 1e-9, "back to the file's 25 N");
    // The model follows the document: the probe sticks again at 25 N.
    assert!(
        h.state().model().expect("model").pushers[1]
            .probe
            .expect("probe")
            .sticks
    );
    assert!(!enabled(&h, "Undo") && enabled(&h, "Redo"));
    click(&mut h, "Redo");
    assert!((grip(&h) - 7.5).abs() < 1e-9);

    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert!((grip(&h) - 25.0).abs() < 1e-9, "Ctrl+Z");
    h.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    h.run();
    assert!((grip(&h) - 7.5).abs() < 1e-9, "Ctrl+Shift+Z");
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    h.key_press_modifiers(Modifiers::COMMAND, Key::Y);
    h.run();
    assert!((grip(&h) - 7.5).abs() < 1e-9, "Ctrl+Y");
}

#[test]
fn one_drag_across_a_slider_is_one_step() {
    let mut h = harness();
    let slider = h.get_by_role_and_label(Role::Slider, "grip force").rect();
    let y = slider.center().y;
    let from = egui::pos2(slider.left() + 0.2 * slider.width(), y);
    h.hover_at(from);
    h.run();
    h.drag_at(from);
    h.run();
    for k in 3..=6 {
        h.hover_at(egui::pos2(slider.left() + 0.1 * k as f32 * slider.width(), y));
        h.run();
    }
    h.drop_at(egui::pos2(slider.left() + 0.6 * slider.width(), y));
    h.run();
    assert!(
        (grip(&h) - 25.0).abs() > 1.0,
        "the drag moved the grip: {}",
        grip(&h)
    );
    click(&mut h, "Undo");
    assert!(
        (grip(&h) - 25.0).abs() < 1e-9,
        "one Undo undoes the whole drag: {}",
        grip(&h)
    );
    assert!(!enabled(&h, "Undo"));
}

#[test]
fn picking_a_scenario_and_opening_a_link_are_undone_whole() {
    let mut h = harness();
    let t = h.state().doc.settings.source.clone();
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(12.0);
    h.run();
    h.state_mut().open_link("scenario=rect-regrasp&grip=9&tab=wrench");
    h.run();
    assert!(h.state().doc.settings.source.contains("rect-regrasp"));
    assert_eq!(h.state().doc.tab, Tab::WrenchSpace);
    click(&mut h, "Undo");
    let app = h.state();
    assert_eq!(app.doc.settings.source, t, "the link's scenario is undone");
    assert!((app.doc.settings.grip - 12.0).abs() < 1e-9);
    assert_eq!(app.doc.tab, Tab::TwistSpace, "with the view it had");
    assert_eq!(
        app.model().expect("model").scenario.source,
        t,
        "and the pictures follow"
    );
    click(&mut h, "Undo");
    assert!((grip(&h) - 25.0).abs() < 1e-9);
    click(&mut h, "Redo");
    click(&mut h, "Redo");
    assert!(h.state().doc.settings.source.contains("rect-regrasp"));
    assert!((grip(&h) - 9.0).abs() < 1e-9);
}

#[test]
fn a_view_change_alone_and_a_refused_edit_are_no_steps() {
    let mut h = harness();
    click(&mut h, "Wrench space");
    click(&mut h, "Plan");
    assert!(!enabled(&h, "Undo"), "switching tabs changes nothing to undo");
    click(&mut h, "Twist space");
    h.get_by_role_and_label(Role::Slider, "patch radius")
        .set_value_accesskit(15.0);
    h.run();
    assert!(h.state().error().is_some(), "15 mm is refused");
    assert!(!enabled(&h, "Undo"), "a refused edit changed nothing");
}

#[test]
fn a_new_edit_after_undo_drops_redo() {
    let mut h = harness();
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(10.0);
    h.run();
    click(&mut h, "Undo");
    h.get_by_role_and_label(Role::Slider, "mass")
        .set_value_accesskit(40.0);
    h.run();
    assert!(!enabled(&h, "Redo"));
    click(&mut h, "Undo");
    assert!((h.state().doc.settings.file.object.mass - 62.0).abs() < 1e-9);
    assert!((grip(&h) - 25.0).abs() < 1e-9);
}

#[test]
fn a_tour_step_is_a_step_too() {
    let mut h = harness();
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(40.0);
    h.run();
    let ctx = h.ctx.clone();
    h.state_mut()
        .apply(&ctx, motioncone_viewer::command::Command::TourGo(3));
    h.run();
    assert_eq!(h.state().doc.tab, Tab::WrenchSpace);
    assert!((grip(&h) - 25.0).abs() < 1e-9, "the step sets 25 N");
    click(&mut h, "Undo");
    assert!(
        (grip(&h) - 40.0).abs() < 1e-9,
        "Undo goes back to before the step"
    );
    assert_eq!(h.state().doc.tab, Tab::TwistSpace);
}

/// The finger friction's value field, beside its slider on the same row.
fn friction_field(h: &Harness<'_, ViewerApp>) -> egui::Rect {
    let slider = h.get_by_role_and_label(Role::Slider, "finger friction μc").rect();
    h.get_all_by_role(Role::SpinButton)
        .map(|n| n.rect())
        .find(|r| r.left() >= slider.right() - 1.0 && (r.center().y - slider.center().y).abs() < 4.0)
        .expect("the friction slider's value field")
}

fn friction(h: &Harness<'_, ViewerApp>) -> f64 {
    h.state().doc.settings.file.grasp.friction
}

/// Typing `0.2` into the friction's field passes through `0` (clamped to
/// 0.05) and `0.`: one Undo goes back to the value before the typing, and
/// one Redo to 0.2 (item 9 of issue 28: it used to leave 0.05).
#[test]
fn typing_into_a_field_is_one_step() {
    let mut h = harness();
    let before = friction(&h);
    assert!((before - 0.2).abs() > 0.01 && (before - 0.05).abs() > 0.01);
    let field = friction_field(&h);
    h.drag_at(field.center());
    h.run();
    h.drop_at(field.center());
    h.run();
    assert!(h.ctx.text_edit_focused(), "the click put the caret in the field");
    // Typed one key a frame, as a person does; the field selected its text
    // on gaining the focus, so the first key replaces it.
    let mut seen = Vec::new();
    for c in ["0", ".", "2"] {
        h.event(egui::Event::Text(c.into()));
        h.run();
        seen.push(friction(&h));
    }
    assert!(
        seen.iter().any(|f| (f - 0.05).abs() < 1e-9),
        "the typing passed through 0.05 midway: {seen:?}"
    );
    assert!((friction(&h) - 0.2).abs() < 1e-9, "{seen:?}");
    h.key_press(Key::Enter);
    h.run();
    assert!(!h.ctx.text_edit_focused());
    click(&mut h, "Undo");
    assert!(
        (friction(&h) - before).abs() < 1e-9,
        "one Undo restores {before}, not a keystroke: {}",
        friction(&h)
    );
    assert!(!enabled(&h, "Undo"), "the typing was the only step");
    click(&mut h, "Redo");
    assert!((friction(&h) - 0.2).abs() < 1e-9);
}

/// Two fields typed one after the other (Tab between them) are two steps.
#[test]
fn tabbing_to_the_next_field_starts_a_step() {
    let mut h = harness();
    let before = friction(&h);
    let field = friction_field(&h);
    h.drag_at(field.center());
    h.run();
    h.drop_at(field.center());
    h.run();
    for c in ["0", ".", "3"] {
        h.event(egui::Event::Text(c.into()));
        h.run();
    }
    assert!((friction(&h) - 0.3).abs() < 1e-9);
    let first = h.state().doc.settings.clone();
    // Tab on to the next field (the patch radius's slider comes first,
    // then its field).
    h.key_press(Key::Tab);
    h.run();
    assert!(!h.ctx.text_edit_focused(), "the slider has the focus");
    h.key_press(Key::Tab);
    h.run();
    assert!(h.ctx.text_edit_focused(), "Tab moved into the next field");
    h.event(egui::Event::Text("1".into()));
    h.run();
    h.key_press(Key::Enter);
    h.run();
    assert!(
        (h.state().doc.settings.file.grasp.patch_radius - 1.0).abs() < 1e-9,
        "the patch radius was typed"
    );
    click(&mut h, "Undo");
    assert!(
        h.state().doc.settings == first,
        "the first Undo takes back the second field only"
    );
    click(&mut h, "Undo");
    assert!(
        (friction(&h) - before).abs() < 1e-9,
        "the second the first field's typing"
    );
}
