//! "Every state the viewer shows tells one consistent truth, and nothing
//! overlaps" (issue 10), checked through what a person sees: the text of
//! every widget (egui's accessibility tree), the rectangles of widgets and
//! panels, and the label and mark rectangles each picture records as it
//! paints (`ui::labels`). No rendering, so these run without a GPU.

use egui::Rect;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT as _, Queryable as _};
use motioncone_core::robust::{RobustScenario, Uncertainty};
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;
use motioncone_viewer::assets::SCENARIOS;
use motioncone_viewer::files::ScriptedDialogs;
use motioncone_viewer::model::GraspState;
use motioncone_viewer::ui::controls::{set_plane, set_uncertainty};
use motioncone_viewer::ui::labels::painted;
use std::path::PathBuf;

fn harness_at(size: [f32; 2], ppp: f32) -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size(size)
        .with_pixels_per_point(ppp)
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
}

fn harness() -> Harness<'static, ViewerApp> {
    harness_at([1500.0, 900.0], 1.0)
}

/// Every text on screen (labels, buttons, values) with its rectangle.
fn texts(h: &Harness<'_, ViewerApp>) -> Vec<(String, Rect)> {
    h.query_all(By::new().include_labels())
        .filter_map(|n| {
            let a = n.accesskit_node();
            // A label's text runs (one per wrapped line) repeat its text.
            if a.role() == Role::TextRun {
                return None;
            }
            let text = a.label().or_else(|| a.value())?;
            Some((text, n.rect()))
        })
        .collect()
}

fn count(h: &Harness<'_, ViewerApp>, needle: &str) -> usize {
    texts(h).iter().filter(|(t, _)| t.contains(needle)).count()
}

fn rows_of(h: &Harness<'_, ViewerApp>, needle: &str) -> Vec<Rect> {
    texts(h)
        .into_iter()
        .filter(|(t, _)| t == needle)
        .map(|(_, r)| r)
        .collect()
}

fn edit(h: &mut Harness<'_, ViewerApp>, f: impl FnOnce(&mut ViewerApp)) {
    f(h.state_mut());
    h.state_mut().edited();
    h.run();
}

#[test]
fn patch_1mm_banner_table_and_picture_tell_the_same_story() {
    let mut h = harness();
    h.get_by_role_and_label(Role::Slider, "patch radius")
        .set_value_accesskit(1.0);
    h.run();
    let m = h.state().model().expect("model").clone();
    assert_eq!(m.state, GraspState::NeedsPusher);
    // The headline is said twice, in the side panel and over the picture,
    // and nothing says the opposite.
    assert_eq!(count(&h, "The fingers alone cannot hold the object here"), 2);
    assert_eq!(count(&h, "every push slips"), 0);
    assert_eq!(count(&h, "holds the object"), 0);
    assert_eq!(count(&h, "Pushes by left, right, bottom can stick"), 2);
    // The table: right sticks, and no polyhedral cone exists for anyone.
    assert_eq!(rows_of(&h, "sticks").len(), 1);
    assert_eq!(rows_of(&h, "none here").len(), 3);
    // The picture draws right's set of sticking twists.
    assert!(m.pushers[1].probe.expect("judged").sticks);
    assert!(m.pushers[1].region.as_ref().is_some_and(|r| !r.is_empty()));
}

#[test]
fn a_refused_edit_reverts_its_control_and_says_why_right_under_it() {
    let mut h = harness();
    let mass = h.get_by_role_and_label(Role::Slider, "mass").rect();
    let link = h.get_by_label("Copy link").rect();
    h.get_by_role_and_label(Role::Slider, "patch radius")
        .set_value_accesskit(15.0);
    h.run();
    // The message floats: nothing in the panel moves, so the next drag
    // lands on the control that was under the pointer.
    assert_eq!(h.get_by_role_and_label(Role::Slider, "mass").rect(), mass);
    assert_eq!(h.get_by_label("Copy link").rect(), link);
    let app = h.state();
    let shown = app.model().expect("model").scenario.grasp.patch_radius * 1e3;
    // The control shows the state the picture and table show.
    assert!((app.doc.settings.file.grasp.patch_radius - shown).abs() < 1e-9);
    assert!((shown - 4.0).abs() < 1e-9, "{shown}");
    let e = app.error().expect("refused");
    assert!(
        e.contains("radius 15 mm") && e.contains("is not wholly on the object"),
        "{e}"
    );
    let slider = h.get_by_role_and_label(Role::Slider, "patch radius").rect();
    let why = h
        .get_by_label_contains("Refused, kept the last valid value")
        .rect();
    // Beside the panel, level with the slider (the window has room).
    assert!(
        why.left() > slider.right() && why.top() < slider.bottom() && why.bottom() > slider.top() - 30.0,
        "{why:?} beside {slider:?}"
    );
    // The next accepted edit clears it.
    h.get_by_role_and_label(Role::Slider, "patch radius")
        .set_value_accesskit(3.0);
    h.run();
    assert!(h.state().error().is_none());
    assert_eq!(count(&h, "Refused"), 0);
}

#[test]
fn off_the_object_every_text_says_the_grasp_is_lost() {
    let mut h = harness();
    edit(&mut h, |a| a.doc.settings.pose = [15.0, 0.0, 30.0]);
    let m = h.state().model().expect("model").clone();
    assert_eq!(m.state, GraspState::Lost);
    assert_eq!(count(&h, "Grasp lost"), 2);
    assert_eq!(count(&h, "Finger patch: OFF the object, the grasp is lost."), 1);
    assert_eq!(count(&h, "holds the object"), 0);
    assert_eq!(rows_of(&h, "— (grasp lost)").len(), 3);
    assert!(m.pushers.iter().all(|p| p.curved.is_none() && p.region.is_none()));
}

#[test]
fn tables_say_what_supports_the_object_and_what_the_last_column_means() {
    let mut h = harness();
    edit(&mut h, |a| set_plane(&mut a.doc.settings, "horizontal"));
    assert_eq!(count(&h, "The table carries the object"), 1);
    assert!(
        h.query_by_role_and_label(Role::Slider, "grip force").is_none(),
        "no grip control claims a grip on a table"
    );
    assert_eq!(count(&h, "per finger"), 0, "no grip force on a table");
    assert_eq!(count(&h, "needs ≥"), 0);
    assert_eq!(count(&h, "what presses the object"), 1);
    let m = h.state().model().expect("model").clone();
    let cell = format!("the table, {:.2} N", m.grip);
    assert_eq!(rows_of(&h, &cell).len(), 3);
    assert_eq!(count(&h, "each cone equals its gravity-free cone"), 1);
    assert_eq!(count(&h, "finger patch"), 0, "no finger on a table");
    assert_eq!(count(&h, "the table supports it under its centre of mass"), 1);

    edit(&mut h, |a| set_plane(&mut a.doc.settings, "inclined"));
    let m = h.state().model().expect("model").clone();
    assert_eq!(m.state, GraspState::NeedsPusher, "μ 0.5 < tan 30°");
    assert_eq!(
        count(&h, "The table's friction cannot hold the object on this slope"),
        2
    );
    assert_eq!(count(&h, "per finger"), 0);
    // Under the greyed grip control, and under the grasp picture.
    assert_eq!(count(&h, "nothing grips the object"), 2);
    assert_eq!(
        count(&h, "Lying on a table inclined"),
        0,
        "one sentence per setting"
    );
    assert_eq!(count(&h, "Lying on an inclined table"), 1);
}

#[test]
fn the_plan_tab_s_legend_names_the_planned_push() {
    let mut h = harness();
    h.state_mut().doc.tab = Tab::Plan;
    h.run();
    // No plan yet: no rod, and no legend for one.
    assert_eq!(count(&h, "black rod"), 0);
    h.state_mut().plan_blocking();
    h.state_mut().plan.time = 0.5;
    h.state_mut().plan.playing = false;
    h.state_mut().refresh();
    h.run();
    assert_eq!(count(&h, "black rod: the planned push now playing"), 1);
    assert_eq!(count(&h, "probe twist"), 0);
    // The q controls do not claim a pose the playback is not showing.
    assert_eq!(count(&h, "The Plan tab shows the plan's playback"), 1);
    let x = h.get_by_label("start").accesskit_node();
    assert!(
        x.is_disabled(),
        "q's buttons are off while the playback shows its own pose"
    );
}

#[test]
fn the_tabs_and_buttons_stay_put_whatever_the_scenario_s_name() {
    let mut h = harness();
    let where_ = |h: &Harness<'_, ViewerApp>| -> Vec<Rect> {
        ["Twist space", "Wrench space", "Plan", "File", "Undo", "Redo"]
            .iter()
            .map(|l| h.get_by_label(l).rect())
            .collect()
    };
    let first = where_(&h);
    for (name, text) in SCENARIOS {
        h.state_mut().load(name, text);
        h.run();
        assert_eq!(where_(&h), first, "{name}");
    }
    // A long name, too.
    let (_, text) = SCENARIOS[0];
    h.state_mut()
        .load("a-scenario-with-a-really-quite-long-file-name-indeed.toml", text);
    h.run();
    assert_eq!(where_(&h), first);
}

#[test]
fn secondary_lines_are_body_text_and_explain_themselves() {
    let mut h = harness();
    h.state_mut().doc.tab = Tab::Plan;
    h.state_mut().plan_blocking();
    h.state_mut().plan.playing = false;
    h.run();
    let line = h.get_by_label_contains("The search toward random samples").rect();
    let body = h.get_by_label_contains("Cones at the").rect();
    assert!(line.height() >= body.height() - 0.5, "{line:?} vs {body:?}");
    h.get_by_label_contains("The search toward random samples")
        .hover();
    h.run();
    assert_eq!(count(&h, "Every time the tree grew toward a random sample"), 1);

    h.state_mut().doc.tab = Tab::WrenchSpace;
    h.run();
    // One line of body text (the "Pusher:" label) against the scale line,
    // which may wrap: each of its lines is as tall as body text.
    let body = h.get_by_label("Pusher:").rect().height();
    let scale = h.get_by_label_contains("Scale: 1 unit =").rect();
    let lines = (scale.height() / body).round().max(1.0);
    assert!(scale.height() / lines >= body - 0.5, "{scale:?} vs body {body}");
}

#[test]
fn the_wrench_lesson_magnifies_the_weight_it_is_about_and_says_so() {
    let mut h = harness();
    h.state_mut().doc.tab = Tab::WrenchSpace;
    h.state_mut().doc.lesson_step = 3;
    h.run();
    assert_eq!(count(&h, "The weight's shift is drawn ×"), 1);
    h.state_mut().doc.lesson_step = 2;
    h.run();
    assert_eq!(count(&h, "The weight's shift is drawn ×"), 0);
}

/// Click the File menu's item `label`.
fn file_menu(h: &mut Harness<'_, ViewerApp>, label: &str) {
    // "File •" while the document has unsaved edits.
    let file = if h.state().unsaved() { "File •" } else { "File" };
    h.get_by_label(file).click();
    h.run();
    h.get_by_label(label).click();
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("motioncone-viewer-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

#[test]
fn exports_ask_where_and_confirm() {
    let mut h = harness();
    let png = temp("view.png");
    let json = temp("plan.json");
    h.state_mut().dialogs = Box::new(ScriptedDialogs {
        saves: vec![None, Some(png.clone())],
        ..ScriptedDialogs::default()
    });
    file_menu(&mut h, "Export PNG");
    h.run();
    assert_eq!(h.state().status(), Some("Export PNG cancelled"));
    file_menu(&mut h, "Export PNG");
    h.run();
    // The harness answers the screenshot request; the status line says
    // where the picture went, and it is there.
    let saved = format!("saved {}", png.display());
    assert_eq!(count(&h, &saved), 1);
    assert!(image::open(&png).expect("a PNG").width() > 0);
    // Until the screenshot arrives the line says it is being taken.
    let target = temp("view2.png");
    h.state_mut().dialogs = Box::new(ScriptedDialogs {
        saves: vec![Some(target.clone()), Some(json.clone())],
        ..ScriptedDialogs::default()
    });
    file_menu(&mut h, "Export PNG");
    h.step();
    assert_eq!(h.state().status(), Some("Export PNG: taking the screenshot…"));
    let image = egui::ColorImage::new([4, 3], vec![egui::Color32::RED; 12]);
    h.state_mut().screenshot_arrived(&image);
    assert_eq!(
        h.state().status(),
        Some(format!("saved {}", target.display()).as_str())
    );
    assert_eq!(image::open(&target).expect("a PNG").width(), 4);

    h.state_mut().plan_blocking();
    h.state_mut().plan.playing = false;
    h.run();
    file_menu(&mut h, "Export plan JSON");
    h.run();
    assert_eq!(
        h.state().status(),
        Some(format!("saved {}", json.display()).as_str())
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("written")).expect("JSON");
    assert_eq!(doc["found"], true);
}

#[test]
fn open_loads_a_file_and_a_bad_one_shows_the_core_s_field_and_reason() {
    let mut h = harness();
    let good = temp("mine.toml");
    let (_, text) = SCENARIOS[3];
    std::fs::write(&good, text).expect("write");
    let bad = temp("bad.toml");
    std::fs::write(&bad, text.replace("friction = 0.5", "friction = -0.5")).expect("write");
    h.state_mut().dialogs = Box::new(ScriptedDialogs {
        opens: vec![Some(good.clone()), Some(bad.clone())],
        ..ScriptedDialogs::default()
    });
    file_menu(&mut h, "Open…");
    h.run();
    let m = h.state().model().expect("model").clone();
    assert_eq!(m.scenario.source, good.display().to_string());
    assert!(h.state().error().is_none());
    file_menu(&mut h, "Open…");
    h.run();
    let e = h.state().error().expect("refused");
    assert!(
        e.starts_with(&format!("{}: grasp.friction: ", bad.display())),
        "{e}"
    );
    assert_eq!(count(&h, &format!("Refused file: {e}")), 1);
    // The good file is still shown.
    assert_eq!(
        h.state().model().expect("model").scenario.source,
        good.display().to_string()
    );
}

#[test]
fn the_fine_grip_control_steps_a_hundredth_of_a_newton_per_point() {
    let mut h = harness();
    let grip = h.state().doc.settings.grip;
    let fine = h.get_by_role_and_label(Role::SpinButton, "fine grip:").rect();
    let at = fine.center();
    h.drag_at(at);
    h.run();
    for k in 1..=10 {
        h.hover_at(at - egui::vec2(5.0 * k as f32, 0.0));
        h.run();
    }
    h.drop_at(at - egui::vec2(50.0, 0.0));
    h.run();
    let moved = grip - h.state().doc.settings.grip;
    // 50 points of drag: 0.5 N, so the 6.87–7.93 N window is ~100 points wide.
    assert!((moved - 0.5).abs() < 0.06, "{moved}");
}

/// Every painted label and mark of the frame inside its view, no two labels
/// intersecting, no label over a mark.
fn check_painted(h: &Harness<'_, ViewerApp>, what: &str) {
    let p = painted(&h.ctx);
    assert!(!p.views.is_empty(), "{what}: nothing painted");
    for v in &p.views {
        let view = v.rect.expand(0.5);
        for (name, r) in v.labels.iter().chain(&v.marks).chain(&v.extents) {
            assert!(
                view.contains_rect(*r),
                "{what}: {} {name} {r:?} outside {view:?}",
                v.view
            );
        }
        for (i, (a, ra)) in v.labels.iter().enumerate() {
            for (b, rb) in v.labels.iter().skip(i + 1).chain(&v.marks) {
                assert!(
                    !ra.intersects(*rb),
                    "{what}: {} label {a} {ra:?} over {b} {rb:?}",
                    v.view
                );
            }
        }
    }
}

#[test]
fn labels_never_overlap_and_marks_stay_in_view_for_every_scenario_at_start_and_goal() {
    let mut h = harness();
    for (name, text) in SCENARIOS {
        h.state_mut().load(name, text);
        h.state_mut().doc.tab = Tab::TwistSpace;
        let task = h.state().model().expect("model").scenario.task;
        for (at, q) in [("start", task.start), ("goal", task.goal)] {
            edit(&mut h, |a| a.doc.settings.pose = q.to_display());
            check_painted(&h, &format!("{name} at {at}"));
        }
        // The plan tab: the tree, the grasp at the end of the plan, and the
        // 3D view's axis labels clear of the legend above it.
        h.state_mut().doc.tab = Tab::Plan;
        h.state_mut().plan_blocking();
        let end = h
            .state()
            .plan
            .outcome
            .as_ref()
            .map_or(0.0, |o| motioncone_viewer::playback::duration(&o.result.steps));
        h.state_mut().plan.time = end;
        h.state_mut().plan.playing = false;
        h.state_mut().refresh();
        h.run();
        check_painted(&h, &format!("{name} plan"));
        let legend = h.get_by_label("black rod: the planned push now playing").rect();
        for v in painted(&h.ctx).views.iter().filter(|v| v.view == "twist") {
            assert!(
                !v.rect.intersects(legend),
                "{name}: the 3D view covers its legend"
            );
        }
    }
}

#[test]
fn the_layout_fits_at_1280x800_1024x700_and_at_two_pixels_per_point() {
    for (size, ppp) in [
        ([1280.0, 800.0], 1.0),
        ([1024.0, 700.0], 1.0),
        ([1280.0, 800.0], 2.0),
    ] {
        let mut h = harness_at(size, ppp);
        for tab in [Tab::TwistSpace, Tab::WrenchSpace, Tab::Plan] {
            h.state_mut().doc.tab = tab;
            if tab == Tab::Plan {
                h.state_mut().plan_blocking();
                h.state_mut().plan.playing = false;
            }
            h.run();
            let what = format!("{size:?} at {ppp} px/pt, {tab:?}");
            let p = h.state().panels();
            let screen = Rect::from_min_size(egui::Pos2::ZERO, egui::Vec2::from(size)).expand(0.5);
            let columns = [("left", p.left), ("central", p.central), ("right", p.right)];
            for (name, r) in columns.iter().chain([&("top", p.top)]) {
                assert!(screen.contains_rect(*r), "{what}: {name} panel {r:?} off screen");
            }
            for w in columns.windows(2) {
                assert!(
                    w[0].1.right() <= w[1].1.left() + 0.5,
                    "{what}: {} overlaps {}",
                    w[0].0,
                    w[1].0
                );
            }
            assert!(
                p.central.width() >= 360.0,
                "{what}: central panel {}",
                p.central.width()
            );
            // No widget pokes out of its column into the next one.
            for (text, r) in texts(&h) {
                if r.top() < p.top.bottom() || r.width() <= 0.0 {
                    continue;
                }
                if let Some((name, col)) = columns.iter().find(|(_, c)| c.x_range().contains(r.center().x)) {
                    assert!(
                        r.left() >= col.left() - 1.0 && r.right() <= col.right() + 1.0,
                        "{what}: {text:?} {r:?} pokes out of the {name} panel {col:?}"
                    );
                }
            }
            check_painted(&h, &what);
        }
    }
}

/// The probe table's robust cells, top to bottom (one per pusher row).
fn robust_cells(h: &Harness<'_, ViewerApp>) -> Vec<String> {
    let mut cells: Vec<(String, Rect)> = texts(h)
        .into_iter()
        .filter(|(t, _)| t == "sticks for all" || t == "slips for some")
        .collect();
    cells.sort_by(|a, b| a.1.top().total_cmp(&b.1.top()));
    cells.into_iter().map(|(t, _)| t).collect()
}

/// What the core says of the probe for every member of the box, per pusher.
fn core_robust_verdicts(h: &Harness<'_, ViewerApp>, u: Uncertainty) -> Vec<String> {
    let app = h.state();
    let m = app.model().expect("model");
    let robust = RobustScenario::new(&m.scenario, u).expect("box");
    let grasp = robust.grasp_at(&m.pose, app.doc.settings.grip);
    (0..m.pushers.len())
        .map(|i| {
            if grasp.sticks(robust.pusher_cone(i), m.probe) {
                "sticks for all".to_string()
            } else {
                "slips for some".to_string()
            }
        })
        .collect()
}

#[test]
fn the_robust_column_is_the_core_s_robust_verdict_and_appears_only_with_a_box() {
    let mut h = harness();
    // No box: no column, no robust cone, no robust toggle text.
    assert!(h.state().doc.settings.file.uncertainty.is_none());
    assert_eq!(rows_of(&h, "robust").len(), 0);
    assert!(robust_cells(&h).is_empty());
    assert!(
        h.state()
            .model()
            .expect("model")
            .pushers
            .iter()
            .all(|p| p.robust.is_none())
    );
    // The sliders write the file's [uncertainty], which the core validates.
    for (label, pct) in [("± friction", 5.0), ("± grip", 5.0), ("± mass", 5.0)] {
        h.get_by_role_and_label(Role::Slider, label)
            .set_value_accesskit(pct);
        h.run();
    }
    let u = h
        .state()
        .model()
        .expect("model")
        .scenario
        .uncertainty
        .expect("a box");
    assert!((u.friction - 0.05).abs() < 1e-9 && (u.grip - 0.05).abs() < 1e-9 && (u.mass - 0.05).abs() < 1e-9);
    assert_eq!(rows_of(&h, "robust").len(), 1, "the column's header");
    let small = robust_cells(&h);
    assert_eq!(small, core_robust_verdicts(&h, u));
    assert!(
        h.state()
            .model()
            .expect("model")
            .pushers
            .iter()
            .all(|p| p.robust.is_some())
    );
    // A wider box: the default probe (pushed by `right`) no longer sticks
    // for all of it, and the table follows the core.
    edit(&mut h, |app| {
        set_uncertainty(&mut app.doc.settings, 0.3, 0.3, 0.3)
    });
    let u = h
        .state()
        .model()
        .expect("model")
        .scenario
        .uncertainty
        .expect("a box");
    let large = robust_cells(&h);
    assert_eq!(large, core_robust_verdicts(&h, u));
    assert_eq!(
        (small[1].as_str(), large[1].as_str()),
        ("sticks for all", "slips for some")
    );
    // Back to zero: the column goes.
    edit(&mut h, |app| {
        set_uncertainty(&mut app.doc.settings, 0.0, 0.0, 0.0)
    });
    assert_eq!(rows_of(&h, "robust").len(), 0);
    assert!(robust_cells(&h).is_empty());
}

#[test]
fn on_a_table_there_is_no_grip_half_width_to_set() {
    let mut h = harness();
    edit(&mut h, |app| {
        set_uncertainty(&mut app.doc.settings, 0.1, 0.1, 0.1)
    });
    assert_eq!(h.query_all_by_role_and_label(Role::Slider, "± grip").count(), 1);
    // Switching to a table drops the grip half-width the core would refuse.
    edit(&mut h, |app| set_plane(&mut app.doc.settings, "horizontal"));
    assert!(h.state().error().is_none(), "{:?}", h.state().error());
    assert_eq!(h.query_all_by_role_and_label(Role::Slider, "± grip").count(), 0);
    assert_eq!(
        h.query_all_by_role_and_label(Role::Slider, "± friction").count(),
        1
    );
    let u = h
        .state()
        .model()
        .expect("model")
        .scenario
        .uncertainty
        .expect("a box");
    assert!(u.grip <= 0.0, "{}", u.grip);
    assert_eq!(robust_cells(&h), core_robust_verdicts(&h, u));
}

#[test]
fn the_plan_tab_s_robust_toggle_plans_with_the_box() {
    let mut h = harness();
    h.state_mut().doc.tab = Tab::Plan;
    h.run();
    edit(&mut h, |app| {
        set_uncertainty(&mut app.doc.settings, 0.1, 0.1, 0.1)
    });
    h.state_mut().plan.robust = true;
    h.state_mut().plan.budget_ms = 300;
    h.state_mut().plan_blocking();
    h.state_mut().plan.playing = false;
    h.state_mut().refresh();
    h.run();
    let o = h.state().plan.outcome.clone().expect("a run");
    let u = h.state().model().expect("model").scenario.uncertainty;
    assert!(u.is_some());
    assert_eq!(o.config.robust, u);
    assert_eq!(count(&h, "robust over ±10 % friction, ±10 % grip, ±10 % mass"), 1);
}

#[test]
fn save_as_toml_writes_the_scenario_as_edited_for_mcone() {
    let mut h = harness();
    let path = temp("saved.toml");
    h.state_mut().dialogs = Box::new(ScriptedDialogs {
        saves: vec![None, Some(path.clone())],
        ..ScriptedDialogs::default()
    });
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(9.0);
    h.get_by_role_and_label(Role::Slider, "mass")
        .set_value_accesskit(40.0);
    h.run();
    file_menu(&mut h, "Save as TOML…");
    h.run();
    assert_eq!(h.state().status(), Some("Save as TOML cancelled"));
    file_menu(&mut h, "Save as TOML…");
    h.run();
    assert_eq!(
        h.state().status(),
        Some(format!("saved {}", path.display()).as_str())
    );
    let text = std::fs::read_to_string(&path).expect("written");
    let back = motioncone_viewer::model::Settings::from_toml(&text, "saved.toml").expect("mcone's format");
    assert!((back.grip - 9.0).abs() < 1e-12, "the grip shown is saved");
    assert!((back.file.object.mass - 40.0).abs() < 1e-12);
    assert_eq!(back.file, h.state().doc.settings.to_file());
    assert!(
        text.contains("mass = 40") && text.contains("# g"),
        "units in comments:\n{text}"
    );
}

#[test]
fn without_a_file_dialog_open_offers_a_path_field_the_folder_s_files_and_recent_ones() {
    let mut h = harness();
    h.state_mut().dialogs = Box::new(ScriptedDialogs {
        unavailable: true,
        ..ScriptedDialogs::default()
    });
    let memory = temp("recent-files");
    let _ = std::fs::remove_file(&memory);
    h.state_mut().open_window.remember_in(memory.clone());
    file_menu(&mut h, "Open…");
    h.run();
    assert!(
        h.state().open_window.open,
        "the Open window stands in for the dialog"
    );
    let status = h.state().status().expect("a status").to_string();
    let bar = h.state().panels().top;
    assert!(
        h.get_by_label(&status).rect().right() <= bar.right(),
        "the status line is whole: {status}"
    );
    // The tests run in viewer/, whose one .toml is its Cargo.toml; none
    // recent yet.
    h.get_by_label("Cargo.toml");
    h.get_by_label("none yet");

    // A path typed into the field.
    let (_, text) = SCENARIOS[3];
    let mine = temp("typed.toml");
    std::fs::write(&mine, text).expect("write");
    let bad = temp("typed-bad.toml");
    std::fs::write(&bad, "not = [toml").expect("write");
    h.get_by_role_and_label(Role::TextInput, "path:").click();
    h.run();
    h.get_by_role_and_label(Role::TextInput, "path:")
        .type_text(&bad.display().to_string());
    h.run();
    assert_eq!(h.state().open_window.path, bad.display().to_string());
    h.get_by_label("Open").click();
    h.run();
    let e = h.state().open_window.error.clone().expect("refused");
    assert!(e.starts_with(&bad.display().to_string()), "{e}");
    assert!(h.state().open_window.open, "a refused file keeps the window open");
    assert_eq!(count(&h, &e), 2, "in the window and under the controls");

    h.state_mut().open_window.path = mine.display().to_string();
    h.run();
    h.get_by_label("Open").click();
    h.run();
    assert!(!h.state().open_window.open);
    assert_eq!(h.state().doc.settings.source, mine.display().to_string());
    assert_eq!(h.state().open_window.recent(), std::slice::from_ref(&mine));
    assert!(
        std::fs::read_to_string(&memory)
            .expect("kept")
            .contains("typed.toml")
    );

    // Next time the recent file is one click away.
    file_menu(&mut h, "Open…");
    h.run();
    h.state_mut().load(SCENARIOS[0].0, SCENARIOS[0].1);
    h.run();
    h.get_by_label(&mine.display().to_string()).click();
    h.run();
    assert_eq!(h.state().doc.settings.source, mine.display().to_string());
    // Escape closes it.
    file_menu(&mut h, "Open…");
    h.run();
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(!h.state().open_window.open);
}
