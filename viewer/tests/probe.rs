//! The probe's fields and the 3D twist view, driven as a person would
//! (pointer, keys and typed text through egui_kittest): typing a number and
//! tabbing puts it in the field typed in, Enter keeps the place, the tour
//! started from the keyboard lands in the probe; a click on a cone brings
//! that pusher into focus and sets the probe inside its cone by the core's
//! test, a double-click resets the view without moving the probe, and the
//! keys move the probe and turn the view. No rendering needed.

use egui::Key;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::focus::{cap_region, sticks_for, surface};
use motioncone_viewer::render::OrbitCamera;
use motioncone_viewer::ui::view3d::project;

mod common;

fn harness() -> Harness<'static, ViewerApp> {
    common::harness_at([1280.0, 800.0])
}

fn press(h: &mut Harness<'_, ViewerApp>, key: Key) {
    h.key_press(key);
    h.run_steps(3);
}

fn field<'a>(h: &'a Harness<'_, ViewerApp>, unit: &'a str) -> egui_kittest::Node<'a> {
    h.get_by_role_and_label(Role::SpinButton, unit)
}

/// Type `text` as a keyboard does: a key event and its text per character.
fn type_keys(h: &mut Harness<'_, ViewerApp>, text: &str) {
    for c in text.chars() {
        if let Some(k) = Key::from_name(&c.to_string()) {
            h.key_press(k);
        }
        h.event(egui::Event::Text(c.to_string()));
        h.step();
    }
    h.run_steps(2);
}

fn probe(h: &Harness<'_, ViewerApp>) -> [f64; 3] {
    h.state().doc.settings.probe
}

/// Two probes the same to far below the fields' 0.1 steps.
fn same(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
}

/// The reader's case: a click on Vx, `5`, Tab. A field switching to text
/// editing used to drop its unit and shrink, moving Vz under the pointer,
/// so that a second click (to be sure) landed in Vz and the `5` went there:
/// now the fields keep their places.
#[test]
fn typing_in_vx_and_tabbing_sets_vx_and_moves_to_vz() {
    let mut h = harness();
    let before = probe(&h);
    let rects = ["Vx mm/s", "Vz mm/s", "ωy deg/s"].map(|u| field(&h, u).rect());
    let at = rects[0].center();
    click_at(&mut h, at);
    assert!(field(&h, "Vx mm/s").is_focused());
    let editing = ["Vx mm/s", "Vz mm/s", "ωy deg/s"].map(|u| field(&h, u).rect());
    assert_eq!(editing, rects, "editing moves no field");
    // The second click lands in Vx still.
    click_at(&mut h, at);
    assert!(field(&h, "Vx mm/s").is_focused(), "the second click stays in Vx");
    // Into the field afresh (its text selected, as the first click does).
    press(&mut h, Key::Escape);
    click_at(&mut h, at);
    type_keys(&mut h, "5");
    press(&mut h, Key::Tab);
    assert!(same(&probe(&h), &[5.0, before[1], before[2]]), "{:?}", probe(&h));
    assert!(field(&h, "Vz mm/s").is_focused(), "Tab goes on to Vz");
    // A negative number keeps its sign.
    type_keys(&mut h, "-10");
    press(&mut h, Key::Tab);
    assert!(same(&probe(&h), &[5.0, -10.0, before[2]]), "{:?}", probe(&h));
    assert!(field(&h, "ωy deg/s").is_focused());
}

/// Slow frames: a person's `5`, Tab, `-10` and Tab arrive in one frame.
/// egui moves the focus for a Tab before any field reads the frame's text,
/// so the `5` went to Vz (and text right after a Tab was lost); the fields
/// now take the keys up to each Tab in turn.
#[test]
fn keys_typed_faster_than_the_frames_go_to_the_fields_they_were_typed_in() {
    let mut h = harness();
    field(&h, "Vx mm/s").click();
    h.run();
    // One frame's input (the harness's queue would run a frame per event).
    let key = |key: Key, pressed: bool| egui::Event::Key {
        key,
        pressed,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
        physical_key: None,
    };
    let events = &mut h.input_mut().events;
    for c in "5\t-10\t7\n".chars() {
        let k = match c {
            '\t' => Key::Tab,
            '\n' => Key::Enter,
            _ => Key::from_name(&c.to_string()).expect("a key"),
        };
        events.push(key(k, true));
        if !c.is_whitespace() {
            events.push(egui::Event::Text(c.to_string()));
        }
        events.push(key(k, false));
    }
    // A frame per Tab or Enter and per run of text between them.
    h.run_steps(8);
    assert!(same(&probe(&h), &[5.0, -10.0, 7.0]), "{:?}", probe(&h));
    assert!(field(&h, "ωy deg/s").is_focused(), "two Tabs on, and Enter stays");
}

/// Enter applies the number and keeps the place: the same field keeps the
/// focus, ready for the next number.
#[test]
fn enter_applies_the_number_and_keeps_the_focus() {
    let mut h = harness();
    field(&h, "Vz mm/s").click();
    h.run();
    type_keys(&mut h, "-7.5");
    press(&mut h, Key::Enter);
    h.run();
    assert!(same(&probe(&h)[1..2], &[-7.5]), "{:?}", probe(&h));
    assert!(field(&h, "Vz mm/s").is_focused(), "Enter keeps the place");
    type_keys(&mut h, "3");
    press(&mut h, Key::Tab);
    assert!(same(&probe(&h)[1..2], &[3.0]), "{:?}", probe(&h));
    assert!(field(&h, "ωy deg/s").is_focused());
}

/// Started from the keyboard, the tour's first step (which asks for a
/// typed probe) puts the focus in Vx rather than back at the top.
#[test]
fn the_tour_started_from_the_keyboard_lands_in_the_probe() {
    let mut h = harness();
    let start = h.get_by_label("Start the tour");
    start.focus();
    h.run();
    press(&mut h, Key::Tab);
    press(&mut h, Key::Tab);
    h.get_by_label("Start the tour").focus();
    h.run();
    press(&mut h, Key::Enter);
    h.run();
    assert_eq!(h.state().tour_step(), Some(1));
    assert!(field(&h, "Vx mm/s").is_focused(), "the focus is in Vx");
    type_keys(&mut h, "-10");
    press(&mut h, Key::Tab);
    type_keys(&mut h, "5");
    press(&mut h, Key::Tab);
    assert!(same(&probe(&h)[..2], &[-10.0, 5.0]), "{:?}", probe(&h));
    assert!(h.state().tour_confirmation().is_some(), "step 1 is confirmed");
}

fn twist_rect(h: &Harness<'_, ViewerApp>) -> egui::Rect {
    common::painted_view(h, "twist").expect("the twist view").rect
}

/// A screen point on pusher `i`'s cone surface (its cap), facing the
/// camera, and the sphere direction there.
fn on_cone(h: &Harness<'_, ViewerApp>, i: usize) -> Option<egui::Pos2> {
    let m = h.state().model().expect("model");
    let cap = cap_region(m, i).expect("a cap");
    let s = surface(&m.pushers[i], m.length, Some(&cap)).expect("a cone");
    let camera = h.state().twist.camera;
    let eye = camera.eye();
    let rect = twist_rect(h);
    // Cap points facing the eye, nearest the cap's centre first.
    let mut cap: Vec<glam::Vec3> = s.cap.iter().map(|t| (t[0] + t[1] + t[2]) / 3.0).collect();
    cap.sort_by(|a, b| a.distance(s.centre).total_cmp(&b.distance(s.centre)));
    cap.into_iter()
        .filter(|p| p.dot(eye - *p) > 0.0)
        .find_map(|p| project(&camera, rect, p).filter(|at| rect.shrink(20.0).contains(*at)))
}

fn click_at(h: &mut Harness<'_, ViewerApp>, at: egui::Pos2) {
    h.drag_at(at);
    h.step();
    h.drop_at(at);
    h.run();
}

/// Turn the camera to look along the middle of pusher `i`'s cone.
fn look_at_cone(h: &mut Harness<'_, ViewerApp>, i: usize) {
    let m = h.state().model().expect("model").clone();
    let c = surface(&m.pushers[i], m.length, cap_region(&m, i).as_ref())
        .expect("a cone")
        .centre;
    h.state_mut().twist.camera = OrbitCamera {
        yaw: c.x.atan2(c.z),
        pitch: c.y.asin().clamp(-1.4, 1.4),
        ..OrbitCamera::default()
    };
    h.run();
}

/// A click on the cone in focus sets the probe to a direction inside that
/// cone: the core's stick test says its push sticks, and its row says so.
#[test]
fn a_click_on_a_cone_sets_a_probe_that_sticks_there() {
    let mut h = harness();
    let n = h.state().model().expect("model").pushers.len();
    for i in 0..n {
        h.state_mut().twist.focus = i;
        look_at_cone(&mut h, i);
        let at = on_cone(&h, i).expect("the cone is on screen");
        click_at(&mut h, at);
        assert_eq!(h.state().twist.focus, i, "the clicked cone stays in focus");
        let m = h.state().model().expect("model");
        assert!(sticks_for(m, i, probe(&h)), "pusher {i}: {:?} sticks", probe(&h));
        assert!(
            m.pushers[i].probe.is_some_and(|r| r.sticks),
            "and its row says so"
        );
    }
}

/// A click on a faint cone's wall, where the cone in focus is not, brings
/// that pusher into focus, with the probe inside its cone.
#[test]
fn a_click_on_a_faint_cone_brings_it_into_focus() {
    let mut h = harness();
    h.state_mut().twist.focus = 0;
    look_at_cone(&mut h, 2);
    let at = on_cone(&h, 2).expect("bottom's cone is on screen");
    click_at(&mut h, at);
    assert_eq!(h.state().twist.focus, 2, "bottom is in focus");
    assert!(sticks_for(h.state().model().expect("model"), 2, probe(&h)));
}

/// The legend's names choose the pusher in focus.
#[test]
fn a_legend_name_brings_its_pusher_into_focus() {
    let mut h = harness();
    assert_eq!(h.state().twist.focus, 0);
    h.get_by_role_and_label(Role::Button, "bottom").click();
    h.run();
    assert_eq!(h.state().twist.focus, 2);
}

/// A double-click resets the view and leaves the probe where it was.
#[test]
fn a_double_click_resets_the_view_and_keeps_the_probe() {
    let mut h = common::harness_with_dt([1280.0, 800.0], 0.02);
    let before = probe(&h);
    look_at_cone(&mut h, 1);
    let at = on_cone(&h, 1).expect("right's cone is on screen");
    for _ in 0..2 {
        h.drag_at(at);
        h.step();
        h.drop_at(at);
        h.step();
    }
    h.run();
    assert_eq!(
        h.state().twist.camera,
        OrbitCamera::default(),
        "the view is reset"
    );
    assert!(
        same(&probe(&h), &before),
        "the probe did not move: {:?}",
        probe(&h)
    );
}

/// With the view focused (a click, or Tab), the arrows move the probe's
/// tip, [ and ] walk along the focused cone's rim inside it, Shift+arrows
/// turn the view and Home resets it.
#[test]
fn keys_move_the_probe_and_turn_the_view() {
    let mut h = harness();
    let rect = twist_rect(&h);
    // Focus the view by a drag that does not click (a click would set the
    // probe).
    let c = rect.center();
    h.drag_at(c);
    h.step();
    h.hover_at(c + egui::vec2(4.0, 0.0));
    h.step();
    h.drop_at(c + egui::vec2(4.0, 0.0));
    h.run();
    h.state_mut().twist.camera = OrbitCamera::default();
    h.run();
    let before = probe(&h);
    let m = h.state().model().expect("model").clone();
    let tip = motioncone_viewer::scenes::probe_tip(&m).expect("a probe");
    let at = project(&OrbitCamera::default(), rect, tip).expect("in front");
    press(&mut h, Key::ArrowRight);
    let m = h.state().model().expect("model").clone();
    let moved = motioncone_viewer::scenes::probe_tip(&m).expect("a probe");
    let now = project(&OrbitCamera::default(), rect, moved).expect("in front");
    assert!(now.x > at.x + 1.0, "the tip moved right: {at:?} -> {now:?}");
    assert!((moved.angle_between(tip).to_degrees() - 3.0).abs() < 0.6);
    assert!(!same(&probe(&h), &before));
    // Along the rim of the cone in focus, inside it.
    let focus = h.state().twist.focus;
    press(&mut h, Key::CloseBracket);
    assert!(sticks_for(h.state().model().expect("model"), focus, probe(&h)));
    // Shift+arrows turn the view; Home resets it.
    h.key_press_modifiers(egui::Modifiers::SHIFT, Key::ArrowLeft);
    h.run_steps(3);
    assert!((h.state().twist.camera.yaw - OrbitCamera::default().yaw).abs() > 0.05);
    press(&mut h, Key::Home);
    assert_eq!(h.state().twist.camera, OrbitCamera::default());
}

/// The Keys window lists the 3D view's keys.
#[test]
fn the_keys_window_lists_the_3d_view_s_keys() {
    let mut h = harness();
    press(&mut h, Key::Questionmark);
    assert!(h.state().keys_help);
    for (keys, what) in motioncone_viewer::ui::twist_view::PROBE_KEYS {
        h.get_by_label(keys);
        h.get_by_label(what);
    }
}
