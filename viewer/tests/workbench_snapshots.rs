//! Snapshots of the workbench (issue 19): a pusher being dragged on the
//! grasp view, a scenario of one's own opened from a link (`toml=`), and the
//! Plan tab saying why that scenario's regrasp cannot be planned, with the
//! poses its search reached drawn on the grasp by cost. Each test
//! asserts what its picture must show before it is compared.
//! Update the PNGs with `UPDATE_SNAPSHOTS=1 cargo test -p motioncone-viewer`.

use egui::Pos2;
use egui_kittest::Harness;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;

mod common;

/// An L bracket of one's own: a point pusher on top, a line pusher under
/// its foot; the goal wants the object 10 mm lower in the grasp.
const L_BRACKET: &str = include_str!("../../tests/fixtures/l-bracket-point-top.toml");

fn harness() -> Harness<'static, ViewerApp> {
    common::rendering_harness_at([1500.0, 900.0])
}

fn l_bracket_from_a_link(h: &mut Harness<'_, ViewerApp>) {
    let link = format!("toml={}", motioncone_viewer::link_toml::encode(L_BRACKET));
    h.state_mut().open_link(&link);
    h.run();
}

#[test]
fn a_pusher_dragged_on_the_grasp_shows_its_handles_and_moves_with_the_pointer() {
    let mut h = harness();
    let grasp = common::painted_view(&h, "grasp").expect("the grasp view");
    let (_, mark) = grasp
        .marks
        .iter()
        .find(|(w, _)| w == "pusher left")
        .expect("left")
        .clone();
    let top = Pos2::new(mark.center().x, mark.shrink(4.0).top());
    h.hover_at(top);
    h.run();
    h.drag_at(top);
    h.run();
    for k in 1..=4 {
        h.hover_at(top + egui::vec2(0.0, 6.0 * k as f32));
        h.run();
    }
    // Held, not released: the edit in progress.
    let b = h.state().doc.settings.file.pusher[0].b.expect("a line pusher");
    assert!(
        (b[0] + 35.0).abs() < 1e-9 && b[1] < 21.0,
        "the end follows the pointer down its face: {b:?}"
    );
    let img = h.render().expect("render");
    // The held handle is a filled dot in left's colour (by its name, an
    // orange) under the pointer.
    let at = top + egui::vec2(0.0, 24.0);
    let c = motioncone_viewer::scenes::pusher_color("left").map(|x| x * 255.0);
    let orange = (-3..=3)
        .flat_map(|dx| (-3..=3).map(move |dy| (dx, dy)))
        .filter(|(dx, dy)| {
            let p = img.get_pixel((at.x as i32 + dx) as u32, (at.y as i32 + dy) as u32);
            (0..3).all(|k| (f32::from(p[k]) - c[k]).abs() < 40.0)
        })
        .count();
    assert!(orange > 20, "the held handle is drawn filled ({orange} px)");
    h.snapshot("edit_in_progress");
    h.drop_at(at);
    h.run();
}

#[test]
fn a_scenario_of_one_s_own_opens_from_its_link() {
    let mut h = harness();
    l_bracket_from_a_link(&mut h);
    let app = h.state();
    assert!(app.error().is_none(), "{:?}", app.error());
    let m = app.model().expect("model");
    assert_eq!(
        (m.scenario.object.name.as_str(), m.scenario.source.as_str()),
        ("L bracket", "link")
    );
    let grasp = common::painted_view(&h, "grasp").expect("the grasp view");
    let names: Vec<&str> = grasp.labels.iter().map(|(t, _)| t.as_str()).collect();
    assert!(names.contains(&"top") && names.contains(&"foot"), "{names:?}");
    h.snapshot("custom_scenario_from_link");
}

#[test]
fn a_failed_plan_says_why_in_the_cones_terms() {
    let mut h = harness();
    l_bracket_from_a_link(&mut h);
    h.state_mut().doc.tab = Tab::Plan;
    // The run ends at the iteration cap, not the clock, however loaded
    // the machine: the same tree every time.
    h.state_mut().plan.budget_ms = 60_000;
    h.state_mut().plan_blocking();
    h.state_mut().plan.playing = false;
    // The summary shows the wall-clock planning time: pinned, so the
    // snapshot does not depend on the machine.
    if let Some(o) = h.state_mut().plan.outcome.as_mut() {
        o.ms = 100.0;
    }
    h.run();
    let o = h.state().plan.outcome.as_ref().expect("a run");
    assert!(!o.result.found);
    assert_eq!(o.result.iterations, o.config.max_iterations);
    let shown = common::texts(&h);
    assert!(
        shown.iter().any(|t| t == "Why no plan, in the cones' terms:"),
        "{shown:?}"
    );
    let why = shown
        .iter()
        .find(|t| t.starts_with("• at the start, no push of top sticks"))
        .expect("the point pusher named");
    assert!(why.contains("point pusher"), "{why}");
    assert!(
        shown
            .iter()
            .any(|t| t == "The plan: No step: no push from the start came closer to the goal.")
    );
    h.snapshot("failed_plan_diagnosis");
}
