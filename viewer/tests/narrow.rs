//! Phones and tablets: the narrow layout (`app::is_narrow`) at 390×844 and
//! 768×1024 — the tab takes the window, the controls are a drawer closed at
//! start, the top bar fits — and touch on the 3D view (one finger orbits,
//! two pinch to zoom, a tap sets the probe), with touch events as eframe's
//! web runner sends them (the first finger also drives the pointer). No
//! rendering needed: the pixels are `snapshots.rs`'s.

use egui::accesskit::Role;
use egui::{Event, Pos2, Rect, TouchDeviceId, TouchId, TouchPhase, vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT as _, Queryable as _};
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::is_narrow;

mod common;

const PHONE: [f32; 2] = [390.0, 844.0];
const TABLET: [f32; 2] = [768.0, 1024.0];

fn twist_view(h: &Harness<'_, ViewerApp>) -> Rect {
    motioncone_viewer::ui::labels::painted(&h.ctx)
        .views
        .into_iter()
        .find(|v| v.view == "twist")
        .expect("the twist view")
        .rect
}

fn screen(size: [f32; 2]) -> Rect {
    Rect::from_min_size(Pos2::ZERO, egui::Vec2::from(size))
}

#[test]
fn phones_and_tablets_get_the_narrow_layout_and_laptops_the_wide_one() {
    assert!(is_narrow(PHONE[0]) && is_narrow(TABLET[0]));
    assert!(!is_narrow(1024.0) && !is_narrow(1280.0));
}

/// At start the drawer is closed and the cones' 3D view is the largest
/// thing on screen: the whole width, and at a phone's size half the window.
#[test]
fn the_cones_fill_the_window_with_the_drawer_closed() {
    for (size, share) in [(PHONE, 0.3), (TABLET, 0.3)] {
        let h = common::harness_at(size);
        let p = h.state().panels();
        assert!(!h.state().controls_open, "{size:?}: the drawer starts closed");
        assert_eq!(p.left, Rect::NOTHING);
        assert!(
            h.query_by_role_and_label(Role::Slider, "grip force").is_none(),
            "{size:?}: no controls on screen"
        );
        assert!(p.central.width() >= size[0] - 1.0, "{size:?}: {:?}", p.central);
        let view = twist_view(&h);
        let area = view.area() / screen(size).area();
        assert!(area > share, "{size:?}: the 3D view is {area:.2} of the window");
        assert!(view.width() > 0.55 * size[0], "{size:?}: view {view:?}");
    }
}

/// Every widget of the top bar is on screen (the bar wraps), and the tabs
/// and Menu are there.
#[test]
fn the_top_bar_fits_a_phone() {
    let mut h = common::harness_at(PHONE);
    let top = h.state().panels().top;
    assert!(screen(PHONE).contains_rect(top), "{top:?}");
    assert!(top.height() < 90.0, "the bar takes {top:?}");
    for label in ["Controls", "Twist space", "Wrench space", "Plan", "Menu", "Keys"] {
        let r = h.get_by_label(label).rect();
        assert!(screen(PHONE).contains_rect(r), "{label} at {r:?}");
        assert!(top.contains_rect(r), "{label} outside the bar");
    }
    // The menu holds the scenario picker and the rest.
    h.get_by_label("Menu").click();
    h.run();
    for label in [
        "rect-regrasp.toml",
        "Undo",
        "Redo",
        "Open…",
        "Save as TOML…",
        "Export PNG",
        "Glossary",
        "Learn",
    ] {
        let r = h.get_by_label(label).rect();
        assert!(screen(PHONE).contains_rect(r), "{label} at {r:?}");
    }
    h.get_by_label("rect-regrasp.toml").click();
    h.run();
    assert!(
        h.state()
            .model()
            .expect("model")
            .scenario
            .object
            .name
            .contains("Delrin")
    );
}

/// On a phone the tour's invitation is a row of the top bar, not a card
/// over the foot of the tab; dismissed, the row goes and the tab grows.
#[test]
fn on_a_phone_the_invitation_is_a_row_of_the_top_bar() {
    let mut h = common::harness_at(PHONE);
    let top = h.state().panels().top;
    for label in ["Start the tour", "No thanks"] {
        let r = h.get_by_label(label).rect();
        assert!(top.contains_rect(r), "{label} at {r:?}, outside the bar {top:?}");
    }
    let tab = h.state().panels().central;
    h.get_by_label("No thanks").click();
    h.run();
    h.run();
    assert_eq!(h.query_by_label("Start the tour").map(|_| ()), None);
    let (top2, tab2) = (h.state().panels().top, h.state().panels().central);
    assert!(top2.height() < top.height() && tab2.height() > tab.height());
}

/// *Controls* opens the drawer: a sheet along the bottom of a portrait
/// window, with the grasp and the sliders; the cones stay above it.
#[test]
fn controls_opens_a_sheet_with_the_grasp_and_the_sliders() {
    for size in [PHONE, TABLET] {
        let mut h = common::harness_at(size);
        h.get_by_label("Controls").click();
        h.run();
        let p = h.state().panels();
        assert!(p.left.is_positive(), "{size:?}: the sheet is open");
        assert!((p.left.bottom() - size[1]).abs() < 1.0 && p.left.width() >= size[0] - 1.0);
        assert!(
            p.left.top() >= p.central.bottom() - 1.0,
            "{size:?}: sheet below the tab"
        );
        assert!(
            p.right.is_positive() && p.left.contains_rect(p.right),
            "{size:?}: grasp in the sheet"
        );
        let grip = h.get_by_role_and_label(Role::Slider, "grip force").rect();
        assert!(p.left.intersects(grip), "{size:?}: grip slider {grip:?}");
        // Dragging the grip in the sheet recomputes the cones above it.
        h.get_by_role_and_label(Role::Slider, "grip force")
            .set_value_accesskit(7.5);
        h.run();
        assert!(
            !h.state().model().expect("model").pushers[1]
                .probe
                .expect("probe")
                .sticks
        );
        assert!(twist_view(&h).bottom() <= p.left.top() + 1.0);
        h.get_by_label("Controls").click();
        h.run();
        assert!(!h.state().controls_open);
    }
}

/// A landscape window that is too narrow for three columns gets the
/// drawer on the left instead.
#[test]
fn a_narrow_landscape_window_gets_the_drawer_on_the_left() {
    let mut h = common::harness_at([900.0, 600.0]);
    h.state_mut().controls_open = true;
    h.run();
    let p = h.state().panels();
    assert!(
        p.left.left() < 1.0 && p.left.right() <= p.central.left() + 0.5,
        "{p:?}"
    );
    assert!(p.left.height() > 500.0);
}

/// Nothing in the narrow layout pokes out of the window, on every tab.
#[test]
fn no_text_leaves_a_phone_s_screen() {
    use motioncone_viewer::app::Tab;
    let mut h = common::harness_at(PHONE);
    for (tab, open) in [
        (Tab::TwistSpace, false),
        (Tab::WrenchSpace, false),
        (Tab::Plan, false),
        (Tab::TwistSpace, true),
    ] {
        h.state_mut().doc.tab = tab;
        h.state_mut().controls_open = open;
        h.run();
        for node in h.query_all(By::new().include_labels()) {
            let Some(b) = node.accesskit_node().bounding_box() else {
                continue;
            };
            let r = Rect::from_min_max(
                egui::pos2(b.x0 as f32, b.y0 as f32),
                egui::pos2(b.x1 as f32, b.y1 as f32),
            );
            let label = node.accesskit_node().label().unwrap_or_default();
            // Clipped by a scroll area: a row below the fold is fine, a
            // button out to the side is not.
            assert!(
                r.left() >= -1.0 && r.right() <= PHONE[0] + 1.0 || r.width() > PHONE[0],
                "{tab:?} (drawer {open}): {label:?} at {r:?}"
            );
        }
    }
}

/// Two probe twists are the same (to far below the fields' 0.1 steps).
fn same(a: [f64; 3], b: [f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
}

fn touch(h: &Harness<'_, ViewerApp>, id: u64, phase: TouchPhase, pos: Pos2) {
    h.event(Event::Touch {
        device_id: TouchDeviceId(1),
        id: TouchId(id),
        phase,
        pos,
        force: None,
    });
}

/// The first finger, as eframe's web runner reports it: a touch event and
/// the pointer's.
fn primary(h: &Harness<'_, ViewerApp>, phase: TouchPhase, pos: Pos2) {
    let pointer = match phase {
        TouchPhase::Start => Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed: true,
            modifiers: Default::default(),
        },
        TouchPhase::Move => Event::PointerMoved(pos),
        _ => Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed: false,
            modifiers: Default::default(),
        },
    };
    if phase == TouchPhase::Start {
        h.event(Event::PointerMoved(pos));
    }
    h.event(pointer);
    if matches!(phase, TouchPhase::End | TouchPhase::Cancel) {
        h.event(Event::PointerGone);
    }
    touch(h, 0, phase, pos);
}

#[test]
fn one_finger_orbits_two_pinch_to_zoom_and_a_tap_sets_the_probe() {
    let mut h = common::harness_at(PHONE);
    let view = twist_view(&h);
    let c = view.center();
    // One finger across the view: the camera turns.
    let cam = h.state().twist.camera;
    let probe = h.state().doc.settings.probe;
    primary(&h, TouchPhase::Start, c);
    h.step();
    for k in 1..=6 {
        primary(&h, TouchPhase::Move, c + vec2(10.0 * k as f32, 0.0));
        h.step();
    }
    primary(&h, TouchPhase::End, c + vec2(60.0, 0.0));
    h.run();
    let turned = h.state().twist.camera;
    assert!((turned.yaw - cam.yaw).abs() > 0.1, "one finger orbits");
    assert!((turned.distance - cam.distance).abs() < 1e-6, "and does not zoom");
    assert!(same(probe, h.state().doc.settings.probe), "a drag is not a tap");

    // Two fingers spreading apart: closer, and no turn.
    let (a, b) = (c - vec2(30.0, 0.0), c + vec2(30.0, 0.0));
    primary(&h, TouchPhase::Start, a);
    touch(&h, 1, TouchPhase::Start, b);
    h.step();
    for k in 1..=6 {
        let d = vec2(8.0 * k as f32, 0.0);
        primary(&h, TouchPhase::Move, a - d);
        touch(&h, 1, TouchPhase::Move, b + d);
        h.step();
    }
    touch(&h, 1, TouchPhase::End, b + vec2(48.0, 0.0));
    primary(&h, TouchPhase::End, a - vec2(48.0, 0.0));
    h.run();
    let pinched = h.state().twist.camera;
    assert!(
        pinched.distance < 0.8 * turned.distance,
        "spreading two fingers zooms in: {} -> {}",
        turned.distance,
        pinched.distance
    );
    assert!((pinched.yaw - turned.yaw).abs() < 0.02, "a pinch does not orbit");

    // A tap on the sphere, off the probe's direction: the probe moves there.
    let before = h.state().doc.settings.probe;
    let at = c + vec2(-view.width() * 0.08, -view.height() * 0.08);
    // A tap is short: one frame down (the harness steps 0.1 s a frame,
    // and a press held for egui's click time is a long press).
    primary(&h, TouchPhase::Start, at);
    h.step();
    primary(&h, TouchPhase::End, at);
    h.run();
    assert!(
        !same(h.state().doc.settings.probe, before),
        "a tap sets the probe"
    );
    assert_eq!(h.state().twist.camera, pinched, "a tap does not move the camera");
}
