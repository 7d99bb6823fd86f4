//! What a push does (issue 20, DESIGN §3.8), on screen: a slipping probe's
//! predicted motion in the grasp view, the part of each cone where a push
//! may stick but need not (purple), the probe table's "what happens", and
//! the Plan tab's *certain* toggle. Snapshots at the laptop size; each test
//! asserts what its picture shows.

mod common;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_core::outcome::{Contact, Mode, is_certain};
use motioncone_core::units::twist_to_display;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;
use motioncone_viewer::model::{Model, view_twist};
use motioncone_viewer::scenes::UNCERTAIN;
use motioncone_viewer::verdict::{mode_words, outcome_cell};

fn harness() -> Harness<'static, ViewerApp> {
    common::rendering_harness_at([1280.0, 800.0])
}

/// The sentence under the probe table up to and including pusher `i`'s part.
fn outcome_sentence_part(m: &Model, i: usize) -> String {
    (0..=i)
        .map(|k| format!("{} {}", m.pushers[k].name, outcome_cell(m, k)))
        .collect::<Vec<_>>()
        .join("; ")
}

fn model(h: &Harness<'_, ViewerApp>) -> Model {
    h.state().model().expect("a model").clone()
}

/// Pixels close to the purple of the uncertain pushes inside the 3D twist
/// view (the legend's words are purple too, and the tour card's frame is
/// near it).
fn purple_pixels(h: &mut Harness<'_, ViewerApp>) -> usize {
    let img = h.render().expect("render");
    let rect = common::painted_view(h, "twist").expect("the twist view").rect;
    let c = UNCERTAIN.map(|x| x * 255.0);
    img.enumerate_pixels()
        .filter(|(x, y, _)| rect.contains(egui::pos2(*x as f32, *y as f32)))
        .map(|(_, _, p)| p)
        .filter(|p| {
            let [r, g, b, _] = p.0.map(f32::from);
            // Red and blue well above green, in the purple's proportion.
            g + 40.0 < r.min(b) && (r / b.max(1.0) - c[0] / c[2]).abs() < 0.35
        })
        .count()
}

#[test]
fn a_slipping_probe_push_draws_what_the_object_does_instead() {
    let mut h = harness();
    // The T at 25 N with the default probe: left and bottom slip.
    let m = model(&h);
    let slipping: Vec<usize> = (0..m.pushers.len())
        .filter(|&i| m.pushers[i].probe.is_some_and(|r| !r.sticks))
        .collect();
    assert_eq!(slipping, [0, 2], "left and bottom slip the default probe");
    let grasp = common::painted_view(&h, "grasp").expect("the grasp view");
    for &i in &slipping {
        let p = &m.pushers[i];
        let first = p.outcomes.first().expect("a slipping push still has an outcome");
        assert_ne!(first.mode, Mode::Stick);
        // The probe table says what happens instead, in the grasp's words.
        let words = mode_words(&m, i, first.mode);
        assert!(outcome_cell(&m, i).starts_with(&words), "{}", outcome_cell(&m, i));
        h.get_by_label_contains(&format!("What happens: {}", outcome_sentence_part(&m, i)));
        // Where it moves the object in the grasp, its ghost outline and
        // label are painted inside the grasp view, and the caption names
        // the mode; riding along leaves the object where it is.
        let ghost = grasp.extents.iter().find(|(w, _)| *w == format!("ghost {i}"));
        if first.mode == Mode::RideAlong {
            assert!(ghost.is_none(), "{}", p.name);
            assert!(words.starts_with("rides along"));
            continue;
        }
        assert!(
            ghost.is_some_and(|(_, r)| grasp.rect.contains_rect(*r)),
            "{i}: {:?}",
            grasp.extents
        );
        assert!(
            grasp
                .labels
                .iter()
                .any(|(t, _)| *t == format!("{} slips", p.name))
        );
        let caption = common::texts(&h)
            .into_iter()
            .find(|t| t.starts_with("The probe's push by each pusher alone"))
            .expect("the grasp view's caption");
        assert!(caption.contains(&format!("{} {words}", p.name)), "{caption}");
    }
    // On the T, left's push of this probe only pulls the pusher away.
    assert_eq!(
        m.pushers[0].outcomes.first().map(|o| o.mode),
        Some(Mode::RideAlong)
    );
    assert!(grasp.extents.iter().any(|(w, _)| w == "ghost 2"));
    // The sticking pusher's push has its ghost too, grey, labelled and
    // worded as sticking (issue 28, item 8).
    assert!(grasp.extents.iter().any(|(w, _)| w == "ghost 1"));
    assert!(
        grasp.labels.iter().any(|(t, _)| t == "right sticks"),
        "{:?}",
        grasp.labels
    );
    h.get_by_label_contains("right sticks: the object stays on the pusher and slides in the fingers");
    h.snapshot("slipping_probe");

    // No probe (the zero twist): no verdict, no ghost.
    h.state_mut().open_link("scenario=t-shape-regrasp&probe=0,0,0");
    h.run();
    let grasp = common::painted_view(&h, "grasp");
    assert!(grasp.is_some_and(|g| !g.extents.iter().any(|(w, _)| w.starts_with("ghost"))));
}

#[test]
fn the_part_of_a_cone_where_a_push_may_stick_but_need_not_is_purple() {
    let mut h = harness();
    let m = model(&h);
    // The T's bottom: a few per cent of its cone, where the object may
    // also ride along in the fingers; left and right have none.
    let u = m.pushers[2]
        .uncertain
        .as_ref()
        .expect("asked for on the Twist tab");
    assert!(!u.region.is_empty());
    assert!((0.005..0.08).contains(&u.share), "share {}", u.share);
    assert!(u.others.contains(&Mode::RideAlong), "{:?}", u.others);
    for i in [0, 1] {
        let other = m.pushers[i].uncertain.as_ref().expect("asked for");
        assert!(other.region.is_empty(), "{}", m.pushers[i].name);
    }
    // The sampled region is what the core says: its triangles' centres
    // stick and are not certain.
    let s = &m.scenario;
    let contact = Contact::new(&s.pushers[2], s.object.com);
    let centres: Vec<_> = u
        .region
        .inside
        .iter()
        .map(|t| view_twist((t[0] + t[1] + t[2]).as_dvec3().normalize(), m.length))
        .collect();
    let uncertain = centres
        .iter()
        .filter(|v| !is_certain(&m.grasp, &contact, **v))
        .count();
    assert!(
        uncertain * 10 >= centres.len() * 9,
        "{uncertain} of {}",
        centres.len()
    );
    // The legend says it in words.
    h.get_by_label_contains("Purple, ambiguous: pushes with more than one outcome");
    h.get_by_label_contains(&format!("bottom: {:.1} % of its cone", u.share * 100.0));
    // Purple is on screen (hatched on bottom's cone in focus), and its
    // layer takes it away.
    h.state_mut().twist.focus = 2;
    h.run();
    let on = purple_pixels(&mut h);
    assert!(on > 40, "purple pixels: {on}");
    h.snapshot("uncertain_pushes");
    h.get_by_label(motioncone_viewer::verdict::AMBIGUOUS_LAYER)
        .click();
    h.run();
    let off = purple_pixels(&mut h);
    assert!(off * 4 < on, "purple left with the layer off: {off} of {on}");

    // A probe in the purple part: the table says it sticks, or rides along.
    let t = u.region.inside[u.region.inside.len() / 2];
    let v = view_twist((t[0] + t[1] + t[2]).as_dvec3().normalize() * 0.02, m.length);
    let [vx, vz, w] = twist_to_display(v);
    h.state_mut()
        .open_link(&format!("scenario=t-shape-regrasp&probe={vx},{vz},{w}"));
    h.run();
    let m = model(&h);
    let cell = outcome_cell(&m, 2);
    assert!(cell.starts_with("ambiguous: sticks, or "), "{cell}");
    assert!(cell.contains("rides along in the fingers"), "{cell}");
    h.get_by_label_contains(&format!("bottom {cell}"));
}

#[test]
fn a_probe_with_only_one_outcome_is_certain() {
    let h = harness();
    // The default probe sticks for right at 25 N, and nothing else balances.
    let m = model(&h);
    assert!(m.pushers[1].probe.is_some_and(|r| r.sticks));
    assert_eq!(outcome_cell(&m, 1), "sticks (certain)");
    h.get_by_label_contains("right sticks (certain)");
}

#[test]
fn the_plan_tab_plans_with_certain_pushes_only() {
    let mut h = harness();
    h.state_mut().open_link("scenario=t-shape-regrasp&tab=plan");
    h.run();
    h.state_mut().plan.certain = true;
    h.state_mut().plan_blocking();
    h.state_mut().plan.playing = false;
    h.run();
    let o = h.state().plan.outcome.as_ref().expect("a plan").clone();
    assert!(o.config.certain && o.result.found);
    // Every push of the plan is certain where it starts, by the core.
    let s = &o.scenario;
    for push in o.result.pushes() {
        let g = s.grasp_at(&push.from, o.config.grip);
        let c = Contact::new(&s.pushers[push.pusher], s.object.com);
        assert!(is_certain(&g, &c, push.twists[0]), "{push:?}");
    }
    h.get_by_label_contains("certain pushes");
    // The link carries it, and opening it plans the same way.
    let link = h.state().link();
    assert!(link.contains(",certain"), "{link}");
    let mut g = harness();
    g.state_mut().open_link(&link);
    assert!(g.state().plan.certain);
    assert_eq!(g.state().doc.tab, Tab::Plan);
}

#[test]
fn during_a_drag_the_purple_is_kept_and_recomputed_on_release() {
    let mut h = harness();
    let before = model(&h).pushers[2].uncertain.clone().expect("computed at start");
    let press = |pressed| egui::Event::PointerButton {
        pos: egui::pos2(5.0, 300.0),
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    };
    // A drag is under way (the pointer held) when the grip changes.
    h.event(egui::Event::PointerMoved(egui::pos2(5.0, 300.0)));
    h.event(press(true));
    h.step();
    h.state_mut().doc.settings.grip = 8.0;
    h.state_mut().edited();
    h.step();
    h.step();
    assert!((model(&h).grip - 8.0).abs() < 1e-12);
    assert_eq!(
        model(&h).pushers[2].uncertain.as_ref(),
        Some(&before),
        "kept while dragging"
    );
    // Released: the part is recomputed for the new grip, as the core says.
    h.event(press(false));
    h.run();
    let fresh = h.state().doc.settings.model().expect("valid");
    let now = model(&h);
    for (p, q) in now.pushers.iter().zip(&fresh.pushers) {
        assert_eq!(p.uncertain, q.uncertain, "{}", p.name);
    }
    assert_ne!(
        now.pushers[2].uncertain.as_ref(),
        Some(&before),
        "8 N changes bottom's part"
    );
}
