//! Editing the scenario on the grasp view and in the side panel, driven by
//! the pointer as a person would: a line pusher's end dragged along its
//! face, a vertex dragged, added and deleted, the finger patch and the task
//! poses dragged and turned, pushers added, renamed, switched and removed,
//! and a template. Each edit changes the file, keeps it valid (or is
//! refused with its reason), and is one undo step that Redo gives back.
//! No rendering needed.

#![allow(clippy::float_cmp)] // the file's values are exact: snapped, rounded or kept

use egui::{Pos2, Rect};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::edit::{Handle, TaskPose};
use motioncone_viewer::ui::grasp_handles::placed;

mod common;
use common::drag;

fn harness() -> Harness<'static, ViewerApp> {
    common::harness_at([1500.0, 900.0])
}

/// Where the grasp view drew pusher `name` (its mark: the contact's
/// bounds, grown by the line's width of 4 points).
fn pusher_mark(h: &Harness<'_, ViewerApp>, name: &str) -> Rect {
    let grasp = common::painted_view(h, "grasp").expect("the grasp view");
    let (_, r) = grasp
        .marks
        .iter()
        .find(|(w, _)| w == &format!("pusher {name}"))
        .expect("the pusher's mark")
        .clone();
    r.shrink(4.0)
}

#[test]
fn dragging_a_line_pusher_s_end_moves_it_along_its_face_and_undo_puts_it_back() {
    let mut h = harness();
    let before = h.state().doc.settings.file.pusher[0].clone();
    assert_eq!(before.b, Some([-35.0, 22.0]), "the T's left pusher");
    let cone = h.state().model().expect("model").pushers[0].polyhedral.clone();
    // left is vertical on screen (x = -35 mm): its upper end is b.
    let mark = pusher_mark(&h, "left");
    let top = Pos2::new(mark.center().x, mark.top());
    // Down and a little off the face: the end slides down the face.
    drag(&mut h, top, top + egui::vec2(15.0, 25.0));
    let after = h.state().doc.settings.file.pusher[0].clone();
    let b = after.b.expect("still a line pusher");
    assert!((b[0] + 35.0).abs() < 1e-9, "kept on its face: {b:?}");
    assert!(b[1] < 22.0 && b[1] > 8.0, "moved down the face: {b:?}");
    assert_eq!(after.a, before.a, "the other end stays");
    assert!(h.state().error().is_none(), "{:?}", h.state().error());
    let model = h.state().model().expect("model");
    assert_ne!(model.pushers[0].polyhedral, cone, "the cone follows the pusher");
    assert!(
        h.state().link().starts_with("toml="),
        "the link carries the edited file"
    );

    h.get_by_label("Undo").click();
    h.run();
    assert_eq!(
        h.state().doc.settings.file.pusher[0],
        before,
        "one drag, one step"
    );
}

#[test]
fn a_press_away_from_every_handle_moves_nothing() {
    let mut h = harness();
    let before = h.state().doc.settings.file.clone();
    let grasp = common::painted_view(&h, "grasp").expect("the grasp view").rect;
    let corner = grasp.left_top() + egui::vec2(6.0, 6.0);
    drag(&mut h, corner, corner + egui::vec2(40.0, 40.0));
    assert_eq!(h.state().doc.settings.file, before);
}

/// Where handle `which` is on the screen (the grasp view must have been
/// drawn with the pointer over it or not: handles are always placed).
fn handle(h: &Harness<'_, ViewerApp>, which: Handle) -> Pos2 {
    placed(&h.ctx)
        .into_iter()
        .find(|(k, _)| *k == which)
        .unwrap_or_else(|| panic!("no handle {which:?}"))
        .1
}

/// A click (a tap) at `at`.
fn click(h: &mut Harness<'_, ViewerApp>, at: Pos2) {
    h.hover_at(at);
    h.run();
    h.drag_at(at);
    h.run();
    h.drop_at(at);
    h.run();
}

/// A double click (a double tap) at `at`: two clicks well inside egui's
/// 0.3 s, in a harness whose frames are short enough (`harness_with_dt`).
fn double_click(h: &mut Harness<'_, ViewerApp>, at: Pos2) {
    h.hover_at(at);
    h.run();
    for pressed in [true, false, true, false] {
        h.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        h.step();
    }
    h.run();
}

/// Undo, then Redo: the file before and after `edit` comes back each time.
fn undo_redo(h: &mut Harness<'_, ViewerApp>, before: &motioncone_core::scenario::ScenarioFile) {
    let after = h.state().doc.settings.file.clone();
    assert_ne!(&after, before, "the edit changed the file");
    h.get_by_label("Undo").click();
    h.run();
    assert_eq!(
        &h.state().doc.settings.file,
        before,
        "Undo puts it back in one step"
    );
    h.get_by_label("Redo").click();
    h.run();
    assert_eq!(h.state().doc.settings.file, after, "Redo gives it back");
}

fn no_error(h: &Harness<'_, ViewerApp>) {
    assert!(h.state().error().is_none(), "{:?}", h.state().error());
}

#[test]
fn a_dragged_vertex_moves_and_takes_the_pushers_on_its_faces() {
    let mut h = harness();
    let before = h.state().doc.settings.file.clone();
    // Vertex 5, the bar's top-left corner [-35, 25]: drag it left.
    let v = handle(&h, Handle::Vertex(5));
    drag(&mut h, v, v + egui::vec2(-30.0, 0.0));
    no_error(&h);
    let f = &h.state().doc.settings.file;
    let moved = f.object.polygon[5];
    assert!(moved[0] < -40.0 && (moved[1] - 25.0).abs() < 1.0, "{moved:?}");
    let left = &f.pusher[0];
    assert!(
        left.normal[1] > 0.1,
        "left turned with its face: {:?}",
        left.normal
    );
    undo_redo(&mut h, &before);
}

#[test]
fn a_click_on_a_plus_adds_a_vertex_and_a_double_click_deletes_one() {
    let mut h = common::harness_with_dt([1500.0, 900.0], 1.0 / 60.0);
    let before = h.state().doc.settings.file.clone();
    // Edge 2 is the bar's underside on the right, free of pushers.
    let plus = handle(&h, Handle::NewVertex(2));
    click(&mut h, plus);
    no_error(&h);
    assert_eq!(h.state().doc.settings.file.object.polygon[3], [25.0, 5.0]);
    undo_redo(&mut h, &before);
    // Drag the new vertex down: the underside gets a corner.
    let added = h.state().doc.settings.file.clone();
    let v = handle(&h, Handle::Vertex(3));
    drag(&mut h, v, v + egui::vec2(0.0, 12.0));
    no_error(&h);
    assert!(h.state().doc.settings.file.object.polygon[3][1] < 4.0);
    // Double-click it: gone again.
    let dragged = h.state().doc.settings.file.clone();
    let v = handle(&h, Handle::Vertex(3));
    double_click(&mut h, v);
    no_error(&h);
    assert_eq!(
        h.state().doc.settings.file.object.polygon,
        added.object.polygon[..3]
            .iter()
            .chain(&added.object.polygon[4..])
            .copied()
            .collect::<Vec<_>>()
    );
    undo_redo(&mut h, &dragged);
}

#[test]
fn the_finger_patch_moves_on_the_object_and_off_it_is_refused() {
    let mut h = harness();
    let before = h.state().doc.settings.file.clone();
    let patch = handle(&h, Handle::Patch);
    let corner = handle(&h, Handle::Vertex(0));
    // Left along the bar: the object stays put on the screen meanwhile.
    h.hover_at(patch);
    h.run();
    h.drag_at(patch);
    h.run();
    for k in 1..=4 {
        h.hover_at(patch + egui::vec2(-8.0 * k as f32, 0.0));
        h.run();
    }
    assert!(
        handle(&h, Handle::Vertex(0)).distance(corner) < 0.5,
        "the object held still"
    );
    h.drop_at(patch + egui::vec2(-32.0, 0.0));
    h.run();
    no_error(&h);
    let at = h.state().doc.settings.file.grasp.at;
    assert!(at[0] < 25.0 && (at[1] - 15.0).abs() < 0.5, "{at:?}");
    undo_redo(&mut h, &before);
    // Down past the bar's underside, beside the stem: refused, with why;
    // the patch stays where it last was wholly on the object.
    let patch = handle(&h, Handle::Patch);
    drag(&mut h, patch, patch + egui::vec2(0.0, 60.0));
    let at = h.state().doc.settings.file.grasp.at;
    assert!(
        at[1] >= 9.0 - 1e-9,
        "the 4 mm patch is still on the 5 mm high bar: {at:?}"
    );
    let e = h.state().error().expect("the reason is shown");
    assert!(
        e.contains("grasp.at") && e.contains("not wholly on the object"),
        "{e}"
    );
}

#[test]
fn the_goal_moves_by_its_cross_and_turns_by_its_knob() {
    let mut h = harness();
    let before = h.state().doc.settings.file.clone();
    let cross = handle(
        &h,
        Handle::Pose {
            which: TaskPose::Goal,
            turn: false,
        },
    );
    drag(&mut h, cross, cross + egui::vec2(-10.0, 0.0));
    no_error(&h);
    let g = h.state().doc.settings.file.task.goal;
    assert!(g[0] < 24.0 && (g[1] - 17.5).abs() < 0.05 && g[2] == 0.0, "{g:?}");
    undo_redo(&mut h, &before);
    let moved = h.state().doc.settings.file.clone();
    // The knob a little to the right of straight up: turned clockwise.
    let knob = handle(
        &h,
        Handle::Pose {
            which: TaskPose::Goal,
            turn: true,
        },
    );
    drag(&mut h, knob, knob + egui::vec2(4.0, 0.0));
    no_error(&h);
    let g = h.state().doc.settings.file.task.goal;
    assert!(g[2] < -2.0 && g[2] > -15.0, "{g:?}");
    undo_redo(&mut h, &moved);
}

#[test]
fn the_start_moves_and_the_object_shown_goes_with_it() {
    let mut h = harness();
    let before = h.state().doc.settings.file.clone();
    let cross = handle(
        &h,
        Handle::Pose {
            which: TaskPose::Start,
            turn: false,
        },
    );
    drag(&mut h, cross, cross + egui::vec2(0.0, -8.0));
    no_error(&h);
    let st = &h.state().doc.settings;
    let start = st.file.task.start.expect("a start");
    assert!(start[1] > 1.0 && start[0].abs() < 0.05, "{start:?}");
    assert_eq!(st.pose, start, "the configuration shown is the start");
    undo_redo(&mut h, &before);
}

#[test]
fn pushers_are_added_renamed_switched_and_removed_from_the_panel() {
    let mut h = harness();
    let before = h.state().doc.settings.file.clone();
    h.get_by_label("Add a pusher").click();
    h.run();
    no_error(&h);
    assert_eq!(
        h.state().model().expect("model").pushers.len(),
        4,
        "the cone view has it too"
    );
    let p = h.state().doc.settings.file.pusher[3].clone();
    assert_eq!((p.name.as_str(), p.at), ("pusher 4", Some([0.0, 25.0])));
    undo_redo(&mut h, &before);

    // Rename it.
    let added = h.state().doc.settings.file.clone();
    h.get_by_label("pusher 4 name").click();
    h.run();
    h.key_press(egui::Key::End);
    h.run();
    h.get_by_label("pusher 4 name").type_text("X");
    h.run();
    no_error(&h);
    assert_eq!(h.state().doc.settings.file.pusher[3].name, "pusher 4X");
    undo_redo(&mut h, &added);

    // A line, then removed.
    let renamed = h.state().doc.settings.file.clone();
    h.get_all_by_label("line")
        .nth(3)
        .expect("the fourth pusher's line")
        .click();
    h.run();
    no_error(&h);
    let p = &h.state().doc.settings.file.pusher[3];
    assert_eq!((p.a, p.b, p.at), (Some([5.0, 25.0]), Some([-5.0, 25.0]), None));
    undo_redo(&mut h, &renamed);
    let line = h.state().doc.settings.file.clone();
    h.get_all_by_label("remove")
        .next()
        .expect("left's remove")
        .click();
    h.run();
    no_error(&h);
    let names: Vec<String> = h
        .state()
        .doc
        .settings
        .file
        .pusher
        .iter()
        .map(|p| p.name.clone())
        .collect();
    assert_eq!(names, ["right", "bottom", "pusher 4X"]);
    undo_redo(&mut h, &line);
}

#[test]
fn a_template_makes_a_new_valid_object_and_undo_brings_the_t_back() {
    let mut h = harness();
    let before = h.state().doc.settings.file.clone();
    common::new_object_from_template(&mut h, "L");
    no_error(&h);
    let f = &h.state().doc.settings.file;
    assert!(f.object.name.starts_with("L 70 × 50 mm"), "{}", f.object.name);
    assert_eq!(f.object.polygon.len(), 6);
    assert_eq!(h.state().model().expect("model").pushers.len(), 3);
    undo_redo(&mut h, &before);
}
