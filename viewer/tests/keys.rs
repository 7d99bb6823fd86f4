//! The keyboard, driven by key events through egui_kittest: each shortcut
//! of `ui::keys::SHORTCUTS` does what the Keys window says, none fires
//! while a text field has the focus, Escape closes the topmost window (or
//! the drawer) and otherwise only drops the focus, and the focus ring is
//! drawn around what has the keyboard focus. No rendering needed.

use egui::Key;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;
use motioncone_viewer::ui::keys::{SHORTCUTS, focus_ring_rect};

mod common;

fn harness() -> Harness<'static, ViewerApp> {
    common::harness_at([1280.0, 800.0])
}

/// Press and release `key`, then a few frames (stepped: a playing plan
/// repaints every frame).
fn press(h: &mut Harness<'_, ViewerApp>, key: Key) {
    h.key_press(key);
    h.run_steps(3);
}

/// A plan of the default T, paused at its start.
fn planned(h: &mut Harness<'_, ViewerApp>) {
    h.state_mut().doc.tab = Tab::Plan;
    h.state_mut().plan_blocking();
    h.state_mut().plan.playing = false;
    h.run_steps(3);
}

#[test]
fn number_keys_and_t_switch_tabs() {
    let mut h = harness();
    press(&mut h, Key::Num2);
    assert_eq!(h.state().doc.tab, Tab::WrenchSpace);
    press(&mut h, Key::Num3);
    assert_eq!(h.state().doc.tab, Tab::Plan);
    press(&mut h, Key::Num1);
    assert_eq!(h.state().doc.tab, Tab::TwistSpace);
    press(&mut h, Key::T);
    assert_eq!(h.state().doc.tab, Tab::WrenchSpace);
    press(&mut h, Key::T);
    press(&mut h, Key::T);
    assert_eq!(h.state().doc.tab, Tab::TwistSpace, "T wraps around");
    h.key_press_modifiers(egui::Modifiers::SHIFT, Key::T);
    h.run();
    assert_eq!(h.state().doc.tab, Tab::Plan, "Shift+T goes back");
}

#[test]
fn p_plans_a_regrasp_on_the_plan_tab() {
    let mut h = harness();
    assert!(h.state().plan.outcome.is_none());
    h.key_press(Key::P);
    h.step();
    assert_eq!(h.state().doc.tab, Tab::Plan);
    // The T plans within the first 8 ms slice: running, or already done.
    let plan = &h.state().plan;
    assert!(plan.running() || plan.outcome.is_some(), "P starts the search");
    common::step_until_planned(&mut h);
    assert!(h.state().plan.outcome.as_ref().is_some_and(|o| o.result.found));
}

#[test]
fn space_and_k_play_and_pause() {
    let mut h = harness();
    planned(&mut h);
    assert!(!h.state().plan.playing);
    // The harness steps 0.1 s a frame, and the T's plan lasts 0.5 s at
    // speed 1: each check starts from the plan's start.
    for key in [Key::K, Key::Space] {
        h.state_mut().plan.time = 0.0;
        press(&mut h, key);
        assert!(h.state().plan.playing, "{key:?} plays");
        press(&mut h, key);
        assert!(!h.state().plan.playing, "{key:?} pauses");
        assert!(
            h.state().plan.time < 1.9,
            "{key:?}: the pause was the key's, not the end's"
        );
    }
}

/// Space with a button focused presses that button only (here Play, which
/// plays once), not the button and the shortcut (which would cancel out).
#[test]
fn space_on_a_focused_button_is_that_button_s() {
    let mut h = harness();
    planned(&mut h);
    h.get_by_label("Play").focus();
    h.run_steps(2);
    h.state_mut().plan.time = 0.0;
    press(&mut h, Key::Space);
    assert!(h.state().plan.playing, "the focused Play button played, once");
}

#[test]
fn comma_and_period_step_from_push_to_push() {
    let mut h = harness();
    planned(&mut h);
    // The T's plan: left, then bottom (two pushes); each step lands at the
    // start of a push, paused.
    let index = |h: &Harness<'_, ViewerApp>| h.state().plan.push_index();
    press(&mut h, Key::Period);
    assert_eq!(index(&h), Some((1, 2)));
    assert!(!h.state().plan.playing);
    let start = h.state().model().expect("model").pose;
    press(&mut h, Key::Period);
    assert_eq!(index(&h), Some((2, 2)));
    press(&mut h, Key::Period);
    let end = h.state().plan.time;
    press(&mut h, Key::Period);
    assert!((h.state().plan.time - end).abs() < 1e-9, "the end stays the end");
    press(&mut h, Key::Comma);
    assert_eq!(index(&h), Some((2, 2)));
    press(&mut h, Key::Comma);
    assert_eq!(index(&h), Some((1, 2)));
    // The grasp shows the start of the first push again.
    assert_eq!(h.state().model().expect("model").pose, start);
    press(&mut h, Key::Comma);
    assert_eq!(index(&h), Some((0, 2)));
}

#[test]
fn c_g_and_question_mark_toggle_the_drawer_glossary_and_keys() {
    let mut h = common::harness_at([390.0, 844.0]);
    assert!(!h.state().controls_open);
    press(&mut h, Key::C);
    assert!(h.state().controls_open);
    h.get_by_role_and_label(Role::Slider, "grip force");
    press(&mut h, Key::C);
    assert!(!h.state().controls_open);
    press(&mut h, Key::G);
    assert!(h.state().glossary);
    press(&mut h, Key::Questionmark);
    assert!(h.state().keys_help);
    // The Keys window lists every shortcut.
    for (keys, what) in SHORTCUTS {
        h.get_by_label(keys);
        h.get_by_label(what);
    }
}

/// Typing a number into the probe's Vx field: the digits and letters go
/// into the field, not to the shortcuts (no tab switch, no plan).
#[test]
fn no_shortcut_fires_while_a_text_field_has_the_focus() {
    let mut h = harness();
    h.get_by_role_and_label(Role::SpinButton, "Vx mm/s").focus();
    h.run();
    for k in [Key::Num3, Key::P, Key::T, Key::G, Key::C, Key::Questionmark] {
        press(&mut h, k);
    }
    let app = h.state();
    assert_eq!(app.doc.tab, Tab::TwistSpace);
    assert!(!app.plan.running() && app.plan.outcome.is_none());
    assert!(!app.glossary && !app.keys_help && !app.controls_open);
    // The field has the focus still (a shortcut would have taken the key).
    assert!(h.ctx.text_edit_focused());
}

#[test]
fn escape_closes_the_topmost_window_then_the_next() {
    let mut h = harness();
    press(&mut h, Key::Questionmark);
    h.get_by_label("Glossary").click();
    h.run();
    assert!(h.state().keys_help && h.state().glossary);
    // The glossary opened last: it is on top.
    press(&mut h, Key::Escape);
    assert!(h.state().keys_help && !h.state().glossary);
    press(&mut h, Key::Escape);
    assert!(!h.state().keys_help);
    // Opened again, the glossary first and then Keys: Keys is on top.
    press(&mut h, Key::G);
    press(&mut h, Key::Questionmark);
    press(&mut h, Key::Escape);
    assert!(h.state().glossary && !h.state().keys_help);
}

#[test]
fn escape_closes_the_drawer_on_a_phone() {
    let mut h = common::harness_at([390.0, 844.0]);
    h.get_by_label("Controls").click();
    h.run();
    assert!(h.state().controls_open);
    press(&mut h, Key::Escape);
    assert!(!h.state().controls_open);
}

/// With nothing open, Escape only drops the focus: the tab, the windows,
/// the settings stay as they were.
#[test]
fn escape_with_nothing_open_only_drops_the_focus() {
    let mut h = harness();
    h.get_by_label("Wrench space").focus();
    h.run();
    assert!(h.ctx.memory(|m| m.focused()).is_some());
    let (tab, grip) = (h.state().doc.tab, h.state().doc.settings.grip);
    press(&mut h, Key::Escape);
    assert!(h.ctx.memory(|m| m.focused()).is_none());
    let app = h.state();
    assert_eq!((app.doc.tab, app.doc.settings.grip), (tab, grip));
    assert!(!app.glossary && !app.keys_help && !app.twist.validation.open);
}

/// Where the ring round the widget labelled `label` is: its rectangle,
/// kept 6 points inside the screen (the ring's reach).
fn ringed(h: &Harness<'_, ViewerApp>, label: &str) -> egui::Rect {
    let (r, s) = (h.get_by_label(label).rect(), h.ctx.content_rect().shrink(6.0));
    egui::Rect::from_min_max(r.min.max(s.min), r.max.min(s.max))
}

/// Tab moves the focus from the top bar's first widget on, and the ring
/// follows it; a pointer press hides the ring (as `:focus-visible`).
#[test]
fn the_focus_ring_follows_the_keyboard_focus() {
    let mut h = harness();
    assert!(focus_ring_rect(&h.ctx).is_none());
    press(&mut h, Key::Tab);
    let first = focus_ring_rect(&h.ctx).expect("a ring after Tab");
    assert_eq!(first, ringed(&h, "Twist space"));
    press(&mut h, Key::Tab);
    let second = focus_ring_rect(&h.ctx).expect("a ring");
    assert_eq!(second, ringed(&h, "Wrench space"));
    // The Keys button is reachable from the start in a few presses.
    let mut presses = 2;
    while focus_ring_rect(&h.ctx) != Some(ringed(&h, "Keys")) && presses < 15 {
        press(&mut h, Key::Tab);
        presses += 1;
    }
    assert!(presses < 15, "Keys not reached in 15 Tab presses");
    press(&mut h, Key::Enter);
    assert!(h.state().keys_help, "Enter on Keys opens the list");
    h.get_by_label("Plan").click();
    h.run();
    assert!(focus_ring_rect(&h.ctx).is_none(), "no ring after a click");
}
