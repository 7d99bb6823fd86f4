//! The explorable's explanations (issue 17): the curved faces against the
//! flat ones, why the polyhedral cone fails where it does, and a plan
//! played push by push with its wanted, chosen and straight-to-goal twists.
//! Snapshots at the laptop size; each test asserts what its picture shows.

mod common;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;
use motioncone_viewer::ui::bend_view::largest_deg;
use motioncone_viewer::ui::plan_explain::push_bounds;
use motioncone_viewer::ui::plan_view::SECONDS_PER_PUSH;

fn harness() -> Harness<'static, ViewerApp> {
    common::rendering_harness_at([1280.0, 800.0])
}

/// The labels painted in the twist view this frame.
fn twist_labels(h: &Harness<'_, ViewerApp>) -> Vec<String> {
    common::painted_view(h, "twist")
        .into_iter()
        .flat_map(|v| v.labels.into_iter().map(|(t, _)| t))
        .collect()
}

#[test]
fn the_curvature_window_unrolls_each_face_onto_its_flat_face() {
    let mut h = harness();
    h.state_mut().open_link("scenario=t-shape-regrasp&grip=12");
    h.get_by_label("Curved faces").click();
    h.run();
    h.run();
    let m = h.state().model().expect("a model").clone();
    let bend = largest_deg(&m, 0).expect("left has an exact cone");
    assert!(bend > 1.0, "left's faces bend at 12 N: {bend}°");
    // The sentence beside the plots gives the core's largest bend.
    h.get_by_label_contains(&format!("left's faces bend up to {bend:.2}°"));
    // Every face is titled by its edges and its own bend.
    for (b, &(i, j)) in m.pushers[0]
        .bends
        .iter()
        .zip(m.scenario.pushers[0].friction_cone.facets())
    {
        let b = b.as_ref().expect("a flat face to compare with");
        h.get_by_label(&format!(
            "e{} to e{}: up to {:.2}°",
            i + 1,
            j + 1,
            b.max.to_degrees()
        ));
    }
    // The 3D view names the four edge rays the flat faces span.
    let labels = twist_labels(&h);
    for e in ["e1", "e2", "e3", "e4"] {
        assert!(labels.iter().any(|l| l == e), "{e} not in {labels:?}");
    }
    h.snapshot("curvature_window");

    // Without gravity in the plane the faces are flat, and it says so.
    h.state_mut()
        .open_link("scenario=t-shape-regrasp&gravity=horizontal");
    h.run();
    h.run();
    let m = h.state().model().expect("a model").clone();
    assert!(largest_deg(&m, 0).expect("a cone") < 0.005);
    h.get_by_label_contains("left's faces are flat");
}

#[test]
fn the_t_s_left_polyhedral_failure_is_explained_beside_the_slice() {
    let mut h = harness();
    h.state_mut()
        .open_link("scenario=t-shape-regrasp&tab=twist&grip=25&omega=0");
    h.run();
    let m = h.state().model().expect("a model").clone();
    let slice = m.slice.as_ref().expect("a slice");
    let left = &slice.pushers[0];
    assert!(left.disagree_share > 0.03, "{}", left.disagree_share);
    // The sentence is the core's cause: the T's left edges lie on one line.
    h.get_by_label_contains("Why: left's edges lie within");
    h.get_by_label_contains("in opposite pairs. Flat faces through them");
    // `right` agrees to well under 3 % and gets no sentence.
    assert!(h.query_by_label_contains("Why: right").is_none());
    h.snapshot("polyhedral_failure_explained");

    // The T's bottom: at 12 N its cone is on one line, and the sentence
    // names the grip below which it folds.
    h.state_mut()
        .open_link("scenario=t-shape-regrasp&tab=twist&grip=12&omega=0");
    h.run();
    h.get_by_label_contains("Why: bottom's edges lie within");
    h.get_by_label_contains("Below 11.");
}

#[test]
fn a_plan_steps_push_by_push_with_its_wanted_chosen_and_straight_twists() {
    let mut h = harness();
    h.state_mut().doc.tab = Tab::Plan;
    h.state_mut().plan_blocking();
    if let Some(o) = h.state_mut().plan.outcome.as_mut() {
        o.ms = 1.0;
    }
    let r = h.state().plan.outcome.clone().expect("a plan").result;
    assert!(r.found);
    let bounds = push_bounds(&r);
    let n = bounds.len() - 1;
    let steps = r.steps.len() - 1;
    assert!(n >= 2, "the T needs two pushes");
    h.state_mut().plan.playing = false;
    h.run();
    h.get_by_label("Next push").click();
    h.run();
    assert_eq!(h.state().plan.push_index(), Some((1, n)));
    assert!(!h.state().plan.playing, "stepping pauses");
    // The T's plan is two straight pushes, and the straight push to the
    // goal slips for every pusher at the start: in no cone, so it turns.
    // One counting beside the slider and in the step's text (issue 28).
    h.get_by_label_contains(&format!(
        "Step 1 of {steps} · push 1 of {n}: a straight push by left in direction"
    ));
    h.get_by_label_contains("in no cone, and that is why the plan turns");
    h.get_by_label(&format!("step 1 of {steps} · push 1 of {n}"));
    h.get_by_label("Next push").click();
    h.run();
    assert_eq!(h.state().plan.push_index(), Some((2, n)));
    h.get_by_label("Previous push").click();
    h.run();
    assert_eq!(h.state().plan.push_index(), Some((1, n)));

    // At 1× a push plays for SECONDS_PER_PUSH, however many edges it has.
    let plan = &mut h.state_mut().plan;
    plan.time = 0.0;
    plan.playing = true;
    let ctx = egui::Context::default();
    let ticks = (SECONDS_PER_PUSH / 0.05).round() as usize;
    for _ in 0..ticks - 1 {
        plan.tick(0.05, &ctx);
    }
    assert!(plan.time < bounds[1], "{} of {}", plan.time, bounds[1]);
    plan.tick(0.05, &ctx);
    assert!(
        (plan.time - bounds[1]).abs() < 1e-6,
        "{} against {}",
        plan.time,
        bounds[1]
    );
}

/// The rectangle's first step was projected: the picture draws the wanted
/// twist (grey), the push (black) and the straight push to the goal (red).
#[test]
fn a_projected_step_draws_the_wanted_the_chosen_and_the_straight_twist() {
    let mut h = harness();
    h.state_mut().open_link("scenario=rect-regrasp&tab=plan");
    h.state_mut().plan_blocking();
    if let Some(o) = h.state_mut().plan.outcome.as_mut() {
        o.ms = 1.0;
    }
    h.state_mut().plan.playing = false;
    h.run();
    let r = h.state().plan.outcome.clone().expect("a plan").result;
    assert_eq!(
        r.origins()[1].reached,
        motioncone_core::planner::Reached::Projected
    );
    h.get_by_label("Next push").click();
    h.run();
    h.get_by_label_contains(": the wanted direction [");
    h.get_by_label_contains("(grey rod) slipped for every pusher; pushed [");
    h.get_by_label_contains("Red rod: Straight to the goal");
    let labels = twist_labels(&h);
    for l in ["wanted", "to goal"] {
        assert!(labels.iter().any(|x| x == l), "{l} not in {labels:?}");
    }
    h.snapshot("plan_step_twists");
}

/// Below the grip that holds the T, the lesson's last step says in whole
/// sentences why it has no picture, and no longer claims that no push can
/// stick while the side panel lists pushes that can.
#[test]
fn the_lesson_below_the_holding_grip_says_why_in_whole_sentences() {
    let mut h = harness();
    h.state_mut()
        .open_link("scenario=t-shape-regrasp&tab=wrench&step=5&grip=1.7");
    h.run();
    let texts = common::texts(&h);
    assert!(
        texts.iter().any(|t| t.contains("there is no picture to draw")),
        "{texts:?}"
    );
    for t in &texts {
        assert!(!t.contains("  "), "a gap in {t:?}");
        assert!(!t.contains("no push can stick"), "{t:?}");
    }
}
