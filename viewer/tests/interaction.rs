//! The controls, driven the way a person would (through egui's
//! accessibility tree and pointer events), each checked against the core's
//! numbers. No rendering needed, so these run without a GPU.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;

mod common;

fn harness() -> Harness<'static, ViewerApp> {
    common::harness_at([1500.0, 900.0])
}

#[test]
fn the_grip_slider_recomputes_the_cones_and_the_probe_verdict() {
    let mut h = harness();
    let before = h.state().model().expect("model").clone();
    assert!(before.pushers[1].probe.expect("probe").sticks);
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(7.5);
    h.run();
    let after = h.state().model().expect("model").clone();
    assert!((h.state().doc.settings.grip - 7.5).abs() < 1e-9);
    assert!(
        !after.pushers[1].probe.expect("probe").sticks,
        "the probe slips at 7.5 N"
    );
    assert_ne!(
        before.pushers[0].polyhedral.as_ref().expect("cone").edges(),
        after.pushers[0].polyhedral.as_ref().expect("cone").edges()
    );
}

#[test]
fn a_pusher_friction_slider_changes_only_that_pusher_s_cone() {
    let mut h = harness();
    let before = h.state().model().expect("model").clone();
    h.get_by_role_and_label(Role::Slider, "bottom friction μp")
        .set_value_accesskit(0.2);
    h.run();
    let after = h.state().model().expect("model").clone();
    let edges = |m: &motioncone_viewer::model::Model, i: usize| {
        m.pushers[i].polyhedral.as_ref().map(|c| c.edges().to_vec())
    };
    assert_eq!(edges(&before, 0), edges(&after, 0));
    assert_ne!(edges(&before, 2), edges(&after, 2));
}

#[test]
fn tabs_switch_and_dragging_the_3d_view_orbits_the_camera() {
    let mut h = harness();
    let yaw = h.state().twist.camera.yaw;
    let centre = egui::pos2(650.0, 350.0);
    h.drag_at(centre);
    h.run();
    for k in 1..=5 {
        h.hover_at(centre + egui::vec2(12.0 * k as f32, 0.0));
        h.run();
    }
    h.drop_at(centre + egui::vec2(60.0, 0.0));
    h.run();
    assert!((h.state().twist.camera.yaw - yaw).abs() > 0.1, "drag orbits");

    h.get_by_label("Wrench space").click();
    h.run();
    assert_eq!(h.state().doc.tab, Tab::WrenchSpace);
    h.get_by_label("Next >").click();
    h.run();
    assert_eq!(h.state().doc.lesson_step, 2);
}

#[test]
fn planning_from_the_plan_tab_runs_in_slices_and_plays_back() {
    let mut h = harness();
    h.get_by_label("Plan").click();
    h.run();
    h.get_by_label("Plan regrasp").click();
    // A slice per frame: keep stepping until the search has ended.
    common::step_until_planned(&mut h);
    let outcome = h.state().plan.outcome.clone().expect("a plan within the budget");
    assert!(outcome.result.found);
    assert!(h.state().plan.playing, "playback starts by itself");
    h.get_by_label("Pause").click();
    // The tree keeps growing in for a moment: step rather than settle.
    h.run_steps(3);
    assert!(!h.state().plan.playing);
    let json = serde_json::to_value(h.state().plan.report().expect("a report")).expect("serializes");
    assert_eq!(json["found"], true);
    assert_eq!(json["planner"], "motion-cone");
    // The budget recorded is the one the budget button edits (1000 ms).
    assert_eq!(json["settings"]["budget_ms"], h.state().plan.budget_ms as f64);
    assert_eq!(h.state().plan.budget_ms, 1000);
    assert!(json["tree"]["edges"].as_array().is_some_and(|e| !e.is_empty()));
    assert!(json["pushes"].as_array().is_some_and(|p| !p.is_empty()));
}

/// While a search runs the tree view shows the tree so far (its growth,
/// poll by poll, is `plan_job`'s test): the frame that starts the search
/// draws "searching", before any outcome exists.
#[test]
fn the_tree_view_says_searching_while_the_search_runs() {
    let mut h = harness();
    h.state_mut().doc.tab = Tab::Plan;
    h.run();
    h.get_by_label("Plan regrasp").click();
    h.step();
    assert!(h.state().plan.running() && h.state().plan.outcome.is_none());
    // The start and whatever the first try to finish from it added.
    let nodes = h.state().plan.searching_nodes().expect("a search in progress");
    h.get_by_label(&format!(
        "Tree in configuration space, X and Z in mm (the task's box, one scale for every plan): searching, \
         {nodes} nodes so far"
    ));
}

#[test]
fn a_refused_edit_names_the_field_and_keeps_the_last_good_model() {
    let mut h = harness();
    h.state_mut().doc.settings.file.grasp.patch_radius = 40.0;
    h.state_mut().refresh();
    h.run();
    let e = h.state().error().expect("refused").to_string();
    assert!(e.contains("grasp.patch_radius"), "{e}");
    assert!(h.state().model().is_some());
}

/// The Plan tab's push-by-push list groups steps into pushes as the summary
/// (`PlanResult::pushes`) does, with one word per step, and the tally counts
/// the same words: for every shipped task its counts add up to the plan's
/// steps and agree word for word with the list. On the U channel a push
/// spans several steps.
#[test]
fn the_plan_is_listed_push_by_push_and_the_tally_adds_up_for_every_task() {
    use motioncone_core::planner::{PlannerConfig, plan};
    use motioncone_viewer::assets::SCENARIOS;
    use motioncone_viewer::ui::plan_explain::{how_word, step_words, tally, tally_text};
    for (name, text) in SCENARIOS {
        let s = motioncone_core::Scenario::from_toml(text, name).expect("valid");
        let r = plan(&s, &PlannerConfig::for_scenario(&s), &mut |_| false).expect("plans");
        assert!(r.found, "{name}: the default plan is found");
        let pushes = r.pushes();
        let steps = r.steps.iter().filter(|s| s.push.is_some()).count();
        if name.ends_with("u-channel-route.toml") {
            assert!(steps > pushes.len(), "no push spans two steps: {steps} steps");
        }
        let words = step_words(&r);
        let listed: Vec<&str> = words.split(" -> ").collect();
        assert_eq!(listed.len(), pushes.len(), "{name}: {words}");
        let mut all: Vec<&str> = Vec::new();
        for (w, p) in listed.iter().zip(&pushes) {
            let inner = w
                .strip_prefix(&format!("{} (", p.name))
                .and_then(|w| w.strip_suffix(')'))
                .unwrap_or_else(|| panic!("{w} is not {}'s push", p.name));
            assert_eq!(inner.split(", ").count(), p.twists.len(), "{w}");
            all.extend(inner.split(", "));
        }
        assert_eq!(all.len(), steps, "{name}");
        let counts = tally(&r);
        assert_eq!(
            counts.iter().map(|(_, n)| n).sum::<usize>(),
            steps,
            "{name}: {counts:?}"
        );
        for (kind, n) in counts {
            let word = how_word(kind);
            assert_eq!(
                all.iter().filter(|w| **w == word).count(),
                n,
                "{name}: {word} in {words}"
            );
        }
        let text = tally_text(&r);
        assert!(
            text.starts_with(&format!("{steps} step")) && text.contains(&format!("in {} push", pushes.len())),
            "{name}: {text}"
        );
    }
}

/// On a phone the plan's scrub slider leaves its label room: "step 1 of
/// 2 · push 1 of 2" stays on one line beside it (under a 240-point slider
/// it wrapped mid-phrase).
#[test]
fn on_a_phone_the_plan_s_step_label_keeps_one_line() {
    let mut h = common::harness_at([390.0, 844.0]);
    h.get_by_label("Plan").click();
    h.run();
    h.get_by_label("Plan regrasp").click();
    common::step_until_planned(&mut h);
    assert!(h.state().plan.outcome.as_ref().is_some_and(|o| o.result.found));
    {
        let plan = &mut h.state_mut().plan;
        plan.playing = false;
        plan.time = 0.5;
    }
    h.run_steps(8);
    let label = h.get_by_label_contains("step 1 of ").rect();
    let line = h.get_by_label("Next push").rect().height();
    assert!(
        label.height() < 1.5 * line,
        "{label:?}: one line is a button's {line}"
    );
    assert!(label.right() <= 390.0, "{label:?}");
}

/// Before any plan the Plan tab's tree shows the task: the start and the
/// goal's box where the tree will grow (it was a blank panel).
#[test]
fn before_a_plan_the_tree_shows_the_task() {
    let mut h = common::harness_at([1280.0, 800.0]);
    h.get_by_label("Plan").click();
    h.run();
    assert!(h.state().plan.outcome.is_none());
    let tree = common::painted_view(&h, "tree").expect("the tree is drawn");
    let marks: Vec<&str> = tree.marks.iter().map(|(m, _)| m.as_str()).collect();
    assert!(marks.contains(&"goal box") && marks.len() >= 2, "{marks:?}");
    h.get_by_label_contains("Plan regrasp grows the tree here");
}
