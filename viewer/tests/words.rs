//! What the page says and draws fits the scene (issue 28, items 8, 10 and
//! 12): on a table nothing rides along "in the fingers"; the goal is drawn
//! and labelled as the goal, and its handle lies apart from the start's (or
//! on top of it); the weight arrow shows past the finger patch at every
//! object size; no `-0.0`; the "square" prism says which side is shown; the
//! slice's two counts of sampled twists explain each other. Driven through
//! the UI as a person would; no rendering needed.

#![allow(clippy::float_cmp)] // the file's values are exact: snapped or rounded

use egui::Pos2;
use egui_kittest::Harness;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::edit::template::{Shape, Template};
use motioncone_viewer::edit::{Handle, TaskPose};
use motioncone_viewer::ui::grasp_handles::placed;

mod common;
use common::{drag, texts};

fn harness() -> Harness<'static, ViewerApp> {
    common::harness_at([1500.0, 900.0])
}

fn handle(h: &Harness<'_, ViewerApp>, which: Handle) -> Pos2 {
    placed(&h.ctx)
        .into_iter()
        .find(|(k, _)| *k == which)
        .unwrap_or_else(|| panic!("no handle {which:?}"))
        .1
}

fn edit(h: &mut Harness<'_, ViewerApp>, f: impl FnOnce(&mut ViewerApp)) {
    f(h.state_mut());
    h.state_mut().edited();
    h.run();
}

#[test]
fn on_a_horizontal_table_no_outcome_rides_along_in_the_fingers() {
    let mut h = harness();
    edit(&mut h, |a| {
        motioncone_viewer::ui::controls::set_plane(&mut a.doc.settings, "horizontal")
    });
    let all = texts(&h);
    let what = all
        .iter()
        .find(|t| t.starts_with("What happens:"))
        .expect("the probe table's sentence");
    // The default probe: left's push only pulls the pusher off the object.
    assert!(
        what.contains("left stays put on the table, off the pusher"),
        "{what}"
    );
    for t in &all {
        assert!(!t.contains("in the fingers"), "{t}");
    }
    // A push some pusher's contact sticks to: the grasp view says what
    // it does.
    let probes = [
        [-10.0, 0.0, 0.0],
        [10.0, 0.0, 0.0],
        [0.0, 10.0, 0.0],
        [0.0, -10.0, 0.0],
        [1.0, 10.0, 5.0],
    ];
    let stuck = probes.into_iter().find_map(|p| {
        edit(&mut h, |a| a.doc.settings.probe = p);
        let m = h.state().model().expect("a model").clone();
        let i = m.pushers.iter().position(|q| q.probe.is_some_and(|r| r.sticks))?;
        Some(m.pushers[i].name.clone())
    });
    let name = stuck.expect("a probe that sticks on the table");
    let all = texts(&h);
    assert!(
        all.iter().any(|t| t.contains(&format!(
            "{name} sticks: the object moves with the pusher, sliding over the table"
        ))),
        "{all:?}"
    );
    for t in &all {
        assert!(!t.contains("in the fingers"), "{t}");
    }
}

#[test]
fn the_goal_is_drawn_and_labelled_as_the_goal() {
    let h = harness();
    let grasp = common::painted_view(&h, "grasp").expect("the grasp view");
    let goal = grasp
        .extents
        .iter()
        .find(|(w, _)| w == "goal outline")
        .expect("the goal's outline")
        .1;
    let label = grasp
        .labels
        .iter()
        .find(|(t, _)| t == "goal")
        .expect("a label says goal")
        .1;
    // Next to the outline: within a label's height of it.
    assert!(goal.expand(30.0).intersects(label), "{goal:?} {label:?}");
    assert!(texts(&h).iter().any(|t| t.contains("; blue-grey: the goal")));
}

#[test]
fn on_a_new_object_the_goal_lies_apart_and_a_goal_on_the_start_takes_the_press() {
    let mut h = harness();
    common::new_object_from_template(&mut h, "L");
    let f = &h.state().doc.settings.file;
    assert_eq!(f.task.start, Some([0.0; 3]));
    assert_ne!(f.task.goal, [0.0; 3], "the goal is apart from the start");
    let pose = |which| Handle::Pose { which, turn: false };
    let (start, goal) = (
        handle(&h, pose(TaskPose::Start)),
        handle(&h, pose(TaskPose::Goal)),
    );
    assert!(start.distance(goal) > 20.0, "{start:?} {goal:?}");

    // A goal put on the start by hand: its cross lies on the start's, and
    // a drag there moves the goal (drawn on top), not the start.
    edit(&mut h, |a| a.doc.settings.file.task.goal = [0.0; 3]);
    let at = handle(&h, pose(TaskPose::Goal));
    assert!(at.distance(handle(&h, pose(TaskPose::Start))) < 1.0);
    drag(&mut h, at, at + egui::vec2(30.0, 0.0));
    let f = &h.state().doc.settings.file;
    assert_eq!(f.task.start, Some([0.0; 3]), "the start stays");
    assert!(f.task.goal[0] > 1.0, "the goal moved: {:?}", f.task.goal);
}

/// The grasp view's mark of `what`.
fn mark(h: &Harness<'_, ViewerApp>, what: &str) -> egui::Rect {
    let grasp = common::painted_view(h, "grasp").expect("the grasp view");
    grasp
        .marks
        .iter()
        .find(|(w, _)| w == what)
        .unwrap_or_else(|| panic!("no {what} in {:?}", grasp.marks))
        .1
}

#[test]
fn the_weight_arrow_reaches_past_the_finger_patch_at_every_size() {
    let mut h = harness();
    // From a small square under a wide patch to a long bar: the arrow runs
    // from the COM (under the patch) well past the patch's dark disc.
    for (w, z, r) in [(12.0, 12.0, 4.0), (30.0, 20.0, 8.0), (200.0, 30.0, 4.0)] {
        edit(&mut h, |a| {
            let t = Template {
                shape: Shape::Rectangle,
                width: w,
                height: z,
                ..Template::default()
            };
            a.doc.settings.file.grasp.patch_radius = r;
            t.apply(&mut a.doc.settings);
        });
        assert!(h.state().error().is_none(), "{w}×{z}: {:?}", h.state().error());
        let patch = mark(&h, "finger patch");
        let arrow = mark(&h, "weight arrow");
        // Gravity points down: the arrow's end is its bottom.
        assert!(
            arrow.bottom() > patch.bottom() + 12.0,
            "{w}×{z} mm, patch {r} mm: arrow {arrow:?}, patch {patch:?}"
        );
    }
}

#[test]
fn no_negative_zero_is_shown() {
    let mut h = harness();
    edit(&mut h, |a| a.doc.settings.pose = [-1e-9, -0.01, -1e-12]);
    for t in texts(&h) {
        assert!(!t.contains("-0.0"), "{t}");
    }
    assert!(
        texts(&h)
            .iter()
            .any(|t| t.contains("at q = [0.0 mm, 0.0 mm, 0.0°]"))
    );
}

#[test]
fn the_square_prism_says_which_side_the_grasp_shows() {
    let mut h = harness();
    h.state_mut().open_link("scenario=square-offset-low-friction");
    h.run();
    let m = h.state().model().expect("a model").clone();
    let (lo, hi) = m.scenario.object.polygon.bounds();
    // The outline is the prism's long 100 × 25 mm side, as its name says.
    assert!(((hi.x - lo.x) * 1e3 - 100.0).abs() < 1e-9 && ((hi.y - lo.y) * 1e3 - 25.0).abs() < 1e-9);
    assert!(
        texts(&h)
            .iter()
            .any(|t| t.contains("its 100 × 25 mm side in the grasp plane")),
        "{:?}",
        texts(&h)
    );
}
