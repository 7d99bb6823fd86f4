//! Editing the scenario on the grasp view, driven by the pointer: a line
//! pusher's end dragged along its face moves the pusher in the file, the
//! cones follow, the drag is one undo step, and the link then carries the
//! edited scenario whole. No rendering needed.

use egui::{Pos2, Rect};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_viewer::ViewerApp;

mod common;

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

/// Press at `from`, move to `to` in steps, release.
fn drag(h: &mut Harness<'_, ViewerApp>, from: Pos2, to: Pos2) {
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
