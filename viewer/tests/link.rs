//! Shareable links in the app: a parsed link sets what it says (tab, lesson
//! step, grip, probe, scenario) and the screen shows it; a malformed key is
//! named on screen; the app's own link opens the same state again.

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;

mod common;
use common::texts;

fn harness() -> Harness<'static, ViewerApp> {
    common::harness_at([1500.0, 900.0])
}

#[test]
fn a_link_sets_the_tab_step_grip_and_probe_it_names() {
    let mut h = harness();
    h.state_mut()
        .open_link("#scenario=square-offset-low-friction&tab=wrench&step=3&grip=12&probe=4,-3,2");
    h.run();
    let app = h.state();
    assert!(app.link_notes().is_empty(), "{:?}", app.link_notes());
    assert_eq!(app.doc.tab, Tab::WrenchSpace);
    assert_eq!(app.doc.lesson_step, 3);
    assert!((app.doc.settings.grip - 12.0).abs() < 1e-9);
    assert!((app.doc.settings.probe.iter().zip([4.0, -3.0, 2.0])).all(|(a, b)| (a - b).abs() < 1e-12));
    assert!(app.doc.settings.source.contains("square-offset-low-friction"));
    let shown = texts(&h);
    assert!(shown.iter().any(|t| t.starts_with("Step 3 of 5")), "{shown:?}");
    assert!(
        shown.iter().any(|t| t.contains("12.00 N per finger")),
        "the status shows 12 N: {shown:?}"
    );
    let own = h.state().link();
    assert!(
        own.starts_with("scenario=square-offset-low-friction&tab=wrench&step=3&grip=12&probe=4,-3,2&"),
        "{own}"
    );

    // The probe is shown on the Twist tab, judged at 12 N.
    h.get_by_label("Twist space").click();
    h.run();
    for (label, v) in [("Vx mm/s", 4.0), ("Vz mm/s", -3.0), ("ωy deg/s", 2.0)] {
        let node = h.get_by_label(label);
        assert_eq!(node.accesskit_node().numeric_value(), Some(v), "{label}");
    }
    assert!(h.state().link().contains("tab=twist"), "the link follows the tab");

    // Copy link (the side panel's foot) gives the desktop's --view string.
    h.get_by_label("Copy link").click();
    h.run();
    let status = h.state().status().unwrap_or_default().to_string();
    assert_eq!(
        status,
        format!("copied: motioncone --view '{}'", h.state().link())
    );

    // The app's own link, opened in a fresh viewer, is the same state.
    let mut again = harness();
    again.state_mut().open_link(&own);
    again.run();
    assert_eq!(again.state().link(), own);
}

#[test]
fn a_malformed_link_names_each_key_it_ignored_on_screen() {
    let mut h = harness();
    h.state_mut()
        .open_link("grip=lots&tab=sideways&frictions=0.5&scenario=nowhere&step=2");
    h.run();
    assert_eq!(h.state().doc.lesson_step, 2, "the good key applies");
    assert!(
        (h.state().doc.settings.grip - 25.0).abs() < 1e-9,
        "the bad grip is ignored"
    );
    let shown = texts(&h);
    for key in ["grip", "tab", "frictions", "scenario"] {
        assert!(
            shown
                .iter()
                .any(|t| t.starts_with("Link: ignored") && t.contains(&format!("`{key}`"))),
            "{key} named in {shown:?}"
        );
    }
    h.get_by_label("dismiss").click();
    h.run();
    assert!(h.state().link_notes().is_empty());
}

/// The uncertainty box and the plan shown travel in the link: opening the
/// app's own link in a fresh app sets the same box and re-plans the same
/// plan (same planner, seed and iterations), and a box set before loading
/// another scenario is kept and said so.
#[test]
fn a_link_carries_the_box_and_the_plan_on_screen() {
    let mut h = harness();
    h.state_mut()
        .open_link("scenario=rect-regrasp&tab=plan&uncertainty=0.1,0,0.05");
    h.state_mut().plan.seed = 3;
    h.state_mut().plan_blocking();
    h.state_mut().plan.playing = false;
    h.run();
    let first = h.state().plan.outcome.clone().expect("a plan").result;
    let link = h.state().link();
    assert!(link.contains("uncertainty=0.1,0,0.05"), "{link}");
    assert!(
        link.contains(&format!("plan=cones,3,1000,{}", first.iterations)),
        "{link}"
    );

    let mut fresh = harness();
    fresh.state_mut().open_link(&link);
    assert!(
        fresh.state().link_notes().is_empty(),
        "{:?}",
        fresh.state().link_notes()
    );
    common::step_until_planned(&mut fresh);
    let again = fresh.state().plan.outcome.clone().expect("re-planned").result;
    assert_eq!(again.steps, first.steps, "the link re-plans the same plan");
    let u = fresh.state().doc.settings.file.uncertainty.expect("a box");
    assert_eq!((u.friction, u.mass), (Some(0.1), Some(0.05)));

    // Loading another scenario keeps the box, and says so.
    fresh.state_mut().open_link("scenario=t-shape-regrasp");
    fresh.run();
    let u = fresh
        .state()
        .doc
        .settings
        .file
        .uncertainty
        .expect("the box is kept");
    assert_eq!(u.friction, Some(0.1));
    assert!(
        texts(&fresh)
            .iter()
            .any(|t| t.contains("kept the uncertainty box"))
    );
}

/// The T with its left pusher moved 2 mm down its face: no shipped file, so
/// the link carries it whole (`toml=`).
fn moved_pusher(h: &mut Harness<'_, ViewerApp>) -> String {
    let p = &mut h.state_mut().doc.settings.file.pusher[0];
    for end in [&mut p.a, &mut p.b, &mut p.at].into_iter().flatten() {
        end[1] -= 2.0;
    }
    h.state_mut().edited();
    h.run();
    assert!(h.state().error().is_none(), "{:?}", h.state().error());
    h.state().link()
}

#[test]
fn an_edited_scenario_travels_in_its_link_and_opens_the_same_elsewhere() {
    let mut h = harness();
    let link = moved_pusher(&mut h);
    assert!(link.starts_with("toml=") && !link.contains("scenario="), "{link}");
    let sent = h.state().doc.settings.to_file();

    let mut other = harness();
    other.state_mut().open_link(&link);
    other.run();
    let app = other.state();
    assert!(app.link_notes().is_empty(), "{:?}", app.link_notes());
    assert!(app.error().is_none(), "{:?}", app.error());
    assert_eq!(app.doc.settings.file, sent, "the same scenario");
    assert_eq!(app.model().expect("model").scenario.source, "link");
    assert!(
        texts(&other).iter().any(|t| t == "loaded link"),
        "{:?}",
        texts(&other)
    );
    assert_eq!(other.state().link(), link, "and its own link is the same again");
}

#[test]
fn a_refused_or_broken_toml_is_named_as_the_file_link_and_the_default_is_drawn() {
    let mut h = harness();
    h.state_mut().open_link("scenario=rect-regrasp");
    h.run();
    let (name, text) = motioncone_viewer::assets::SCENARIOS[0];
    let bad = text.replacen("friction = ", "friction = -", 1);
    let link = format!("toml={}&tab=wrench", motioncone_viewer::link_toml::encode(&bad));
    h.state_mut().open_link(&link);
    h.run();
    let e = h.state().error().expect("refused").to_string();
    assert!(e.starts_with("link: grasp.friction: "), "{e}");
    assert!(texts(&h).iter().any(|t| t.contains(&e)), "on screen");
    assert_eq!(
        h.state().doc.settings.source,
        name,
        "the default scenario is drawn"
    );

    for (value, why) in [("%%%", "not base64url"), ("AAAA", "not raw DEFLATE")] {
        h.state_mut().open_link(&format!("toml={value}"));
        h.run();
        let e = h.state().error().expect("refused").to_string();
        assert!(e.starts_with(&format!("link: toml: {why}")), "{e}");
    }
}

#[test]
fn a_deflate_bomb_in_a_link_is_refused_without_inflating_it() {
    use base64::Engine as _;
    let mut h = harness();
    // 64 MB of spaces in under 100 kB of link.
    let bomb = miniz_oxide::deflate::compress_to_vec(&vec![b' '; 64 << 20], 9);
    let value = base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(bomb);
    assert!(value.len() < 100_000);
    h.state_mut().open_link(&format!("toml={value}"));
    h.run();
    let e = h.state().error().expect("refused").to_string();
    assert!(e.contains("inflates to more than 64 KiB"), "{e}");
    // Under the cap, a file is read like any other: 60 kB of comments
    // and a valid scenario load.
    let (_, text) = motioncone_viewer::assets::SCENARIOS[0];
    let padded = format!("{}{text}", "# padding\n".repeat(6000));
    assert!(padded.len() > 60_000 && padded.len() < 64 * 1024);
    h.state_mut()
        .open_link(&format!("toml={}", motioncone_viewer::link_toml::encode(&padded)));
    h.run();
    assert!(h.state().error().is_none(), "{:?}", h.state().error());
    assert_eq!(h.state().doc.settings.source, "link");
}

#[test]
fn a_view_applies_to_the_command_line_s_file_unless_the_link_carries_a_scenario() {
    let (_, text) = motioncone_viewer::assets::SCENARIOS[3];
    let mut h = harness();
    h.state_mut()
        .open_file_with_view("mine.toml".into(), text.to_string(), "tab=wrench&grip=9");
    h.run();
    let app = h.state();
    assert_eq!(app.doc.settings.source, "mine.toml");
    assert_eq!(app.doc.tab, Tab::WrenchSpace);
    assert!((app.doc.settings.grip - 9.0).abs() < 1e-9);
    assert_eq!(app.status(), Some("opened mine.toml with the link's view"));
    assert!(app.link_notes().is_empty());

    let mut h = harness();
    h.state_mut().open_file_with_view(
        "mine.toml".into(),
        text.to_string(),
        "scenario=rect-regrasp&tab=plan",
    );
    h.run();
    let app = h.state();
    assert!(app.doc.settings.source.contains("rect-regrasp"));
    let note = "the link carries scenario rect-regrasp: it replaced mine.toml, named on the command line";
    assert_eq!(app.link_notes(), [note.to_string()]);
    assert!(
        texts(&h).iter().any(|t| t == &format!("Link: {note}")),
        "on screen"
    );
}
