//! The guided tour, driven through the UI: each step sets the state it
//! names, frames what it points at, and shows its confirmation (a painted
//! ✓ and a line starting *Confirmed:*) only once the core's verdict in the
//! model says the asked-for action worked. Also the first-visit
//! invitation, Back / Leave, the card's fit at 1024×700, and the `tour`
//! link key.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_core::gravity::SupportKind;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;
use motioncone_viewer::model::{GraspState, SLICE_GRID, Slice};
use motioncone_viewer::tour::{STEPS, Spot, TOUR_STEPS, marked};
use motioncone_viewer::ui::controls::set_plane;
use motioncone_viewer::ui::slice_view::SliceFrame;

mod common;
use common::texts;

fn harness() -> Harness<'static, ViewerApp> {
    common::harness_at([1280.0, 800.0])
}

/// The confirmation line on screen, if any.
fn confirmed(h: &Harness<'_, ViewerApp>) -> Option<String> {
    texts(h).into_iter().find(|t| t.starts_with("Confirmed:"))
}

fn assert_unconfirmed(h: &Harness<'_, ViewerApp>, k: usize) {
    assert_eq!(h.state().tour_step(), Some(k));
    assert_eq!(confirmed(h), None, "step {k} confirmed before its action");
    assert!(h.state().tour_confirmation().is_none());
    let title = format!("Tour, step {k} of {TOUR_STEPS}: {}", STEPS[k - 1].title);
    assert!(texts(h).contains(&title), "{title:?} on screen");
    for &spot in STEPS[k - 1].spots {
        assert!(
            marked(&h.ctx, spot).is_some(),
            "step {k}: {spot:?} is on screen to be framed"
        );
    }
}

fn assert_confirmed(h: &Harness<'_, ViewerApp>, k: usize) -> String {
    let c = confirmed(h).unwrap_or_else(|| panic!("step {k} not confirmed: {:?}", texts(h)));
    assert_eq!(Some(c.clone()), h.state().tour_confirmation());
    c
}

fn next(h: &mut Harness<'_, ViewerApp>) {
    h.get_by_label("Next step").click();
    h.run();
}

fn probe_is(h: &Harness<'_, ViewerApp>, p: [f64; 3]) {
    let now = h.state().doc.settings.probe;
    assert!(
        now.iter().zip(p).all(|(a, b)| (a - b).abs() < 1e-9),
        "probe {now:?}, expected {p:?}"
    );
}

/// Click the slice at a grid cell for which `want(pusher verdicts)` holds,
/// as do its four neighbours (so the rounding of the click cannot cross a
/// boundary); `want` gets the cell index. Returns the cell clicked.
fn click_slice(h: &mut Harness<'_, ViewerApp>, want: impl Fn(usize) -> bool) -> usize {
    let slice = h.state().model().and_then(|m| m.slice.clone()).expect("a slice");
    let n = SLICE_GRID;
    let on_disc: Vec<usize> = Slice::samples(slice.omega).map(|(k, _)| k).collect();
    let inner = |k: usize| on_disc.contains(&k) && want(k);
    let cells: Vec<usize> = (n..n * n - n)
        .filter(|&k| k % n > 0 && k % n < n - 1)
        .filter(|&k| [k, k - 1, k + 1, k - n, k + n].into_iter().all(inner))
        .collect();
    assert!(!cells.is_empty(), "no such cell in the slice");
    let k = cells[cells.len() / 2];
    let rect = marked(&h.ctx, Spot::Slice).expect("the slice is drawn");
    let at = SliceFrame::new(rect).to_screen(Slice::point(k / n, k % n));
    h.drag_at(at);
    h.run();
    h.drop_at(at);
    h.run();
    k
}

/// `(Vx, Vz)` (mm/s) of the slice's lattice point `k`.
fn at(k: usize) -> [f64; 2] {
    Slice::point(k / SLICE_GRID, k % SLICE_GRID)
}

fn sticks(h: &Harness<'_, ViewerApp>, i: usize) -> bool {
    h.state().model().expect("model").pushers[i]
        .probe
        .expect("judged")
        .sticks
}

#[test]
fn the_invitation_is_offered_once_and_learn_starts_the_tour() {
    let mut h = harness();
    assert!(texts(&h).contains(&"New here?".to_string()), "{:?}", texts(&h));
    assert_eq!(h.state().tour_step(), None);
    h.get_by_label("No thanks").click();
    h.run();
    assert!(!texts(&h).contains(&"New here?".to_string()));
    assert_eq!(h.state().tour_step(), None, "dismissing starts nothing");
    h.get_by_label("Learn").click();
    h.run();
    assert_unconfirmed(&h, 1);

    let mut fresh = harness();
    fresh.get_by_label("Start the tour").click();
    fresh.run();
    assert_eq!(fresh.state().tour_step(), Some(1));
    assert!(!texts(&fresh).contains(&"New here?".to_string()));
}

#[test]
fn on_the_desktop_a_dismissed_invitation_stays_dismissed_where_the_binary_remembers_it() {
    let dir = std::env::temp_dir().join(format!("motioncone-tour-{}", std::process::id()));
    let file = dir.join("config/motioncone/tour-invitation-dismissed");
    let _ = std::fs::remove_dir_all(&dir);
    let mut first = harness();
    first.state_mut().tour.remember_in(file.clone());
    first.run();
    assert!(
        texts(&first).contains(&"New here?".to_string()),
        "nothing remembered yet"
    );
    first.get_by_label("No thanks").click();
    first.run();
    assert!(file.exists(), "the dismissal is written to {}", file.display());
    let mut next = harness();
    next.state_mut().tour.remember_in(file.clone());
    next.run();
    assert!(
        !texts(&next).contains(&"New here?".to_string()),
        "{:?}",
        texts(&next)
    );
    // Without a file named (the library's default, as in every other test)
    // the invitation is offered whatever was dismissed before.
    assert!(texts(&harness()).contains(&"New here?".to_string()));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn every_step_sets_its_state_and_confirms_its_action_from_the_core_s_verdicts() {
    let mut h = harness();
    // A user's edits beforehand: the tour sets its own state over them.
    h.state_mut().doc.settings.grip = 40.0;
    h.state_mut().doc.tab = Tab::WrenchSpace;
    h.state_mut().edited();
    h.get_by_label("Learn").click();
    h.run();

    // 1: the probe points down: every pusher slips; a click in a filled
    // wedge of the slice gives a twist inside a cone.
    assert_unconfirmed(&h, 1);
    assert_eq!(h.state().doc.tab, Tab::TwistSpace);
    assert!(h.state().doc.settings.source.contains("t-shape-regrasp"));
    assert!((h.state().doc.settings.grip - 25.0).abs() < 1e-9);
    probe_is(&h, [0.0, -10.0, 0.0]);
    assert!((0..3).all(|i| !sticks(&h, i)));
    let slice = h.state().model().and_then(|m| m.slice.clone()).expect("slice");
    click_slice(&mut h, |k| slice.pushers[1].exact_at(at(k)));
    assert!(sticks(&h, 1), "the core says right's push sticks there");
    assert!(assert_confirmed(&h, 1).starts_with("Confirmed: right's row says sticks"));

    // 2: right's push sticks at 25 N; below its threshold it slips.
    next(&mut h);
    assert_unconfirmed(&h, 2);
    probe_is(&h, [-10.0, 5.0, 0.0]);
    assert!(sticks(&h, 1));
    let min = h.state().model().expect("model").pushers[1]
        .probe
        .and_then(|r| r.interval)
        .expect("an interval")
        .min;
    let action = h.state().tour_action();
    assert!(action.contains(&format!("below {min:.1} N")), "{action}");
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(min - 0.3);
    h.run();
    assert!(!sticks(&h, 1), "the core says it slips at {} N", min - 0.3);
    assert_eq!(h.state().model().expect("model").state, GraspState::Holds);
    assert!(assert_confirmed(&h, 2).contains("the right row says slips"));

    // 3: the wrench lesson from its step 1; Next > to step 4.
    next(&mut h);
    assert_unconfirmed(&h, 3);
    assert_eq!(
        (h.state().doc.tab, h.state().doc.lesson_step),
        (Tab::WrenchSpace, 1)
    );
    assert!((h.state().doc.settings.grip - 25.0).abs() < 1e-9);
    for step in 2..=4 {
        if step == 4 {
            assert_eq!(
                confirmed(&h),
                None,
                "not yet at step {}",
                h.state().doc.lesson_step
            );
        }
        h.get_by_label("Next >").click();
        h.run();
    }
    assert_eq!(h.state().doc.lesson_step, 4);
    assert!(
        h.state().model().expect("model").pushers[0]
            .construction
            .is_some()
    );
    assert!(assert_confirmed(&h, 3).starts_with("Confirmed: Step 4"));

    // 4: a light grip, the gravity-free cones drawn; on a table no weight
    // acts in the plane.
    next(&mut h);
    assert_unconfirmed(&h, 4);
    assert_eq!(h.state().doc.tab, Tab::TwistSpace);
    assert!((h.state().doc.settings.grip - 10.0).abs() < 1e-9);
    assert!(h.state().doc.layers.gravity_free);
    assert!(h.state().model().expect("model").weight > 0.0);
    set_plane(&mut h.state_mut().doc.settings, "horizontal");
    h.state_mut().edited();
    h.run();
    let m = h.state().model().expect("model").clone();
    assert_eq!((m.support, m.weight), (SupportKind::Table, 0.0));
    assert_confirmed(&h, 4);

    // 5: back in the fingers; each pusher's cone in turn.
    next(&mut h);
    assert_unconfirmed(&h, 5);
    assert_eq!(h.state().model().expect("model").support, SupportKind::Fingers);
    probe_is(&h, [0.0, -10.0, 0.0]);
    let slice = h.state().model().and_then(|m| m.slice.clone()).expect("slice");
    for i in 0..3 {
        assert_eq!(confirmed(&h), None, "confirmed with {i} of 3 pushers found");
        click_slice(&mut h, |k| slice.pushers[i].exact_at(at(k)));
        assert!(sticks(&h, i), "pusher {i} sticks where the slice says");
        let progress = texts(&h)
            .into_iter()
            .find(|t| t.starts_with("So far:"))
            .expect("progress");
        let name = &h.state().model().expect("model").pushers[i].name;
        assert!(progress.contains(&format!("{name} found")), "{progress}");
    }
    assert_confirmed(&h, 5);

    // 6: the probe agrees with the polyhedral cone for every pusher; a
    // hatched cell disagrees.
    next(&mut h);
    assert_unconfirmed(&h, 6);
    let m = h.state().model().expect("model").clone();
    assert!(
        m.pushers
            .iter()
            .all(|p| p.probe.is_some_and(|r| r.sticks == r.in_polyhedral))
    );
    let slice = m.slice.expect("slice");
    let cells = &slice.pushers[0];
    assert!(cells.polyhedral.is_some(), "a polyhedral cone");
    click_slice(&mut h, |k| cells.exact_at(at(k)) != cells.polyhedral_at(at(k)));
    let r = h.state().model().expect("model").pushers[0]
        .probe
        .expect("judged");
    assert_ne!(r.sticks, r.in_polyhedral, "the core's two verdicts differ there");
    assert!(assert_confirmed(&h, 6).starts_with("Confirmed: left:"));

    // 7: the Plan tab; Plan regrasp, and it plays.
    next(&mut h);
    assert_unconfirmed(&h, 7);
    assert_eq!(h.state().doc.tab, Tab::Plan);
    assert!(h.state().plan.outcome.is_none());
    assert!(
        h.state().doc.settings.pose.iter().all(|v| v.abs() < 1e-12),
        "from the start pose"
    );
    h.get_by_label("Plan regrasp").click();
    common::step_until_planned(&mut h);
    h.run_steps(3);
    assert!(h.state().plan.outcome.as_ref().expect("a plan").result.found);
    assert!(assert_confirmed(&h, 7).starts_with("Confirmed: The planner found a regrasp"));

    // Back resets the previous step's state; leaving keeps what is shown.
    h.get_by_label("Previous step").click();
    h.run();
    assert_unconfirmed(&h, 6);
    probe_is(&h, [0.0, -10.0, 0.0]);
    h.state_mut().doc.settings.probe = [3.0, 4.0, 5.0];
    h.state_mut().edited();
    h.run();
    h.get_by_label("Leave tour").click();
    h.run();
    assert_eq!(h.state().tour_step(), None);
    assert!(!texts(&h).iter().any(|t| t.starts_with("Tour, step")));
    probe_is(&h, [3.0, 4.0, 5.0]);
    assert_eq!(h.state().doc.tab, Tab::TwistSpace);
}

#[test]
fn the_tour_step_is_in_the_link_and_a_bad_one_is_named() {
    let mut h = harness();
    h.get_by_label("Learn").click();
    h.run();
    next(&mut h);
    next(&mut h);
    let link = h.state().link();
    assert!(link.ends_with("&tour=3"), "{link}");
    // Opened elsewhere: the same step, the same state.
    let mut other = harness();
    other.state_mut().open_link(&link);
    other.run();
    assert_eq!(other.state().tour_step(), Some(3));
    assert_eq!(other.state().doc.tab, Tab::WrenchSpace);
    assert!(texts(&other).iter().any(|t| t.starts_with("Tour, step 3 of")));
    assert_eq!(other.state().link(), link);
    // Step 4's wire cones are not in a link: opening its link shows them.
    let mut wires = harness();
    wires.state_mut().open_link(&link.replace("&tour=3", "&tour=4"));
    assert!(wires.state().doc.layers.gravity_free);
    // Leaving drops the key.
    h.get_by_label("Leave tour").click();
    h.run();
    assert!(!h.state().link().contains("tour="));
    // A link with the step alone (typed by hand) sets the step up as the
    // tour does: step 4's card speaks of 10 N and the gravity-free wires.
    let mut typed = harness();
    typed.state_mut().doc.settings.grip = 40.0;
    typed.state_mut().open_link("tour=4");
    typed.run();
    assert_eq!(typed.state().tour_step(), Some(4));
    assert!((typed.state().doc.settings.grip - 10.0).abs() < 1e-9);
    assert!(typed.state().doc.layers.gravity_free);
    let link = typed.state().link();
    assert!(link.contains("&grip=10&") && link.ends_with("&tour=4"), "{link}");
    // A malformed step is ignored, and named on screen.
    other.state_mut().open_link("tour=12&grip=9");
    other.run();
    assert_eq!(other.state().tour_step(), None);
    assert!((other.state().doc.settings.grip - 9.0).abs() < 1e-9);
    assert!(
        texts(&other)
            .iter()
            .any(|t| t.starts_with("Link: ignored `tour`")),
        "{:?}",
        texts(&other)
    );
}

#[test]
fn at_1024x700_every_step_s_card_fits_under_the_grasp_view() {
    let mut h = common::harness_at([1024.0, 700.0]);
    h.get_by_label("Learn").click();
    h.run();
    for k in 1..=TOUR_STEPS {
        if k > 1 {
            next(&mut h);
        }
        assert_eq!(h.state().tour_step(), Some(k));
        let grasp = motioncone_viewer::ui::labels::painted(&h.ctx)
            .views
            .into_iter()
            .find(|v| v.view == "grasp")
            .expect("the grasp view")
            .rect;
        let right = h.state().panels().right;
        let title = format!("Tour, step {k} of {TOUR_STEPS}: {}", STEPS[k - 1].title);
        let top = h.get_by_label(&title).rect();
        let leave = h.get_by_label("Leave tour").rect();
        assert!(
            top.top() >= grasp.bottom(),
            "step {k}: the card {top:?} covers the grasp view {grasp:?}"
        );
        assert!(
            leave.bottom() <= 700.0,
            "step {k}: Leave tour {leave:?} below the window"
        );
        assert!(
            top.left() >= right.left() && leave.right() <= right.right(),
            "step {k}: the card leaves the grasp panel {right:?}"
        );
    }
}

/// *Learn* in the middle of a plan, then *Restore what I had*: the plan
/// comes back with the document (issue 28: the tour's steps open other
/// scenarios and dropped it for good).
#[test]
fn restoring_after_the_tour_brings_the_plan_back() {
    let mut h = harness();
    h.state_mut().open_link("scenario=t-shape-regrasp&tab=plan");
    h.run();
    h.state_mut().plan_blocking();
    h.state_mut().plan.playing = false;
    h.run();
    let before = h
        .state()
        .plan
        .outcome
        .as_ref()
        .expect("a plan")
        .result
        .steps
        .len();
    let link = h.state().link();
    h.get_by_label("Learn").click();
    h.run();
    assert_eq!(h.state().tour_step(), Some(1));
    h.get_by_label("Leave tour").click();
    h.run();
    h.get_by_label("Restore what I had").click();
    h.run();
    let o = h.state().plan.outcome.as_ref().expect("the plan is back");
    assert_eq!(o.result.steps.len(), before);
    assert_eq!(h.state().doc.tab, Tab::Plan);
    assert_eq!(h.state().link(), link);
    // Keeping what the tour left drops the stashed plan instead.
    h.get_by_label("Learn").click();
    h.run();
    h.get_by_label("Leave tour").click();
    h.run();
    h.get_by_label("Keep this").click();
    h.run();
    assert_eq!(h.state().tour_step(), None);
}

/// The last step's words say where the tree is: under the planner's
/// buttons and above the cones (issue 28: "grows below" read as under the
/// picture, where the cones are), and the Plan tab has it so.
#[test]
fn the_plan_step_says_where_the_tree_grows() {
    let step = STEPS.last().expect("steps");
    assert!(
        step.text.contains("under the planner's buttons, above the cones"),
        "{}",
        step.text
    );
    assert!(!step.text.contains("below"), "{}", step.text);
    let mut h = harness();
    h.state_mut().open_link(step.setup);
    h.run();
    let tree = h
        .get_by_label_contains("Tree in configuration space, X and Z in mm")
        .rect();
    let plan = h.get_by_label("Plan regrasp").rect();
    let cones = h.get_by_label("Cones at the start.").rect();
    assert!(
        plan.bottom() <= tree.top() && tree.bottom() < cones.top(),
        "{plan:?} {tree:?} {cones:?}"
    );
}
