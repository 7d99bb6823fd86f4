//! The Plan tab's words (issue 28 items 2 and 4): a robust plan is not
//! contradicted by the cones' sentence, the step text words twists by
//! direction, one counting of steps and pushes, the tree's scale is the
//! task's.
#![allow(clippy::unwrap_used)]

mod common;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_core::planner::Reached;
use motioncone_viewer::ViewerApp;

fn harness() -> Harness<'static, ViewerApp> {
    common::harness_at([1280.0, 800.0])
}

/// Play a plan push by push: at each push's start, `check` the app and
/// the texts on screen.
fn at_each_push(h: &mut Harness<'_, ViewerApp>, mut check: impl FnMut(&ViewerApp, &[String])) {
    let (_, n) = h.state().plan.push_index().unwrap();
    assert!(n > 1, "a plan of more than one push");
    for _ in 0..n {
        h.state_mut().plan.step_push(true);
        h.state_mut().refresh();
        h.run();
        check(h.state(), &common::texts(h));
    }
}

/// Issue 28 item 2: the robust plan of the low-friction square (box
/// ±20 % friction). At the second push's start the weak corner's fingers
/// alone cannot hold the object; the page said "No robust cone … the
/// support cannot hold the object" beside "FOUND · robust". Now it says
/// what the core decides: the push sticks for the whole box, and the cones'
/// sentence says only that they form no cone there.
#[test]
fn a_robust_plan_is_not_contradicted_where_the_weak_corner_needs_the_pusher() {
    let mut h = harness();
    h.state_mut()
        .open_link("scenario=square-offset-low-friction&tab=plan&uncertainty=0.2,0,0");
    h.run();
    h.state_mut().plan.robust = true;
    h.state_mut().plan_blocking();
    h.state_mut().plan.playing = false;
    h.run();
    let o = h.state().plan.outcome.clone().unwrap();
    assert!(o.result.found && o.config.robust.is_some());
    h.get_by_label_contains("FOUND · motion-cone planner · robust over ±20 % friction");
    let mut k = 0;
    at_each_push(&mut h, |app, texts| {
        k += 1;
        let any = |s: &str| texts.iter().any(|t| t.contains(s));
        assert!(!any("No robust cone"), "push {k}: {texts:#?}");
        assert!(!any("Not robust here"), "push {k}: {texts:#?}");
        assert!(
            any("sticks for every member of the box (±20 % friction)"),
            "push {k}"
        );
        // Where the weak corner needs the pusher, the cones' sentence says
        // so, and no more.
        if app.model().unwrap().robust_holds == Some(false) {
            assert!(any(
                "At the weakest corner of the box (±20 % friction) the fingers alone cannot hold"
            ));
        }
    });
    // The reader met this at a switch of pushers; plans now switch only
    // where the fingers hold over the box (DESIGN §4, "Switching pushers"),
    // so this plan may no longer pass such a pose. Where it does, the
    // sentence above is checked; none of its pushes may contradict it.
}

/// Issue 28 item 4: the slider, the playback and the step text count
/// alike ("step k of n · push j of m"), and the step text words twists by
/// direction.
#[test]
fn the_plan_counts_one_way_and_words_twists_by_direction() {
    let mut h = harness();
    h.state_mut().open_link("scenario=t-shape-regrasp&tab=plan");
    h.run();
    h.state_mut().plan.baseline = true;
    h.state_mut().plan_blocking();
    h.state_mut().plan.playing = false;
    h.run();
    let o = h.state().plan.outcome.clone().unwrap();
    let steps = o.result.steps.len() - 1;
    let (_, pushes) = h.state().plan.push_index().unwrap();
    let mut scaled = 0;
    at_each_push(&mut h, |app, texts| {
        let position = app.plan.position();
        assert!(position.starts_with("step ") && position.contains(&format!(" of {steps} · push ")));
        assert!(position.ends_with(&format!(" of {pushes}")), "{position}");
        assert!(texts.contains(&position), "the slider's label: {position}");
        // The step text starts with the same counting, capitalised.
        let step = texts
            .iter()
            .find(|t| t.starts_with("Step "))
            .unwrap_or_else(|| panic!("no step text in {texts:#?}"));
        assert!(
            step.starts_with(&format!("S{}:", &position[1..])),
            "{step} / {position}"
        );
        assert!(!texts.iter().any(|t| t.contains("edges")), "{texts:#?}");
        // Directions, never speeds: no mm/s inside the step's brackets.
        assert!(step.contains("direction") || step.contains("wanted"), "{step}");
        assert!(!step.contains("mm/s"), "{step}");
        // The reader's case: the baseline's step that stuck as wanted,
        // scaled down to its length (a parallel twist), reads as wanted.
        let f = app.plan.frame().unwrap();
        let origin = o.result.origins()[f.step];
        if origin.reached == Reached::Inside && Some(origin.wanted) != f.push.map(|p| p.1) {
            scaled += 1;
            assert!(step.contains("as wanted") && !step.contains("slipped"), "{step}");
        }
    });
    assert!(
        scaled > 0,
        "no step of the baseline's plan was scaled: {:?}",
        o.result.origins()
    );
}
