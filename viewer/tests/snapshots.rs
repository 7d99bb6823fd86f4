//! Headless snapshot tests of the viewer (egui_kittest on wgpu; on CI, Mesa's
//! lavapipe). Each test also asserts what its picture must show, so a
//! snapshot cannot pass by showing the wrong thing consistently.
//! Update the PNGs with `UPDATE_SNAPSHOTS=1 cargo test -p motioncone-viewer`.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;
use motioncone_viewer::assets::SCENARIOS;
use motioncone_viewer::model::{GraspState, Model};
use motioncone_viewer::playback;
use motioncone_viewer::ui::controls::set_plane;

const SIZE: [f32; 2] = [1500.0, 900.0];

fn harness() -> Harness<'static, ViewerApp> {
    harness_at(SIZE, 1.0)
}

fn harness_at(size: [f32; 2], ppp: f32) -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size(size)
        .with_pixels_per_point(ppp)
        .with_theme(egui::Theme::Light)
        .wgpu()
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
}

fn model(h: &Harness<'_, ViewerApp>) -> Model {
    h.state().model().expect("a model").clone()
}

/// The colour of the default scenario's pusher `i`: the T's `left`,
/// `right` and `bottom` (every test here opens the T, and `default_view`
/// checks the names), by name as the viewer colours them.
fn pusher_color(i: usize) -> [f32; 3] {
    motioncone_viewer::scenes::pusher_color(T_PUSHERS[i])
}

/// The default scenario's pushers, in the file's order.
const T_PUSHERS: [&str; 3] = ["left", "right", "bottom"];

/// Whether pixel `p` has pusher `i`'s hue, its colour blended at any
/// strength over the light background.
fn has_pusher_hue(p: &image::Rgba<u8>, i: usize) -> bool {
    let c = pusher_color(i).map(|x| x * 255.0);
    // Hue test: the pixel's dominant channel order matches the colour's.
    let [r, g, b, _] = p.0.map(f32::from);
    let (pr, pg, pb) = (r - g.min(b).min(r), g - r.min(b).min(g), b - r.min(g).min(b));
    let (cr, cg, cb) = (
        c[0] - c[1].min(c[2]).min(c[0]),
        c[1] - c[0].min(c[2]).min(c[1]),
        c[2] - c[0].min(c[1]).min(c[2]),
    );
    let sat = pr.max(pg).max(pb);
    sat > 25.0 && {
        let dot = pr * cr + pg * cg + pb * cb;
        let n = (pr * pr + pg * pg + pb * pb).sqrt() * (cr * cr + cg * cg + cb * cb).sqrt();
        dot / n > 0.97
    }
}

/// Pixels of `img` of pusher `i`'s hue: a crude "is this pusher's cone on
/// screen" count.
fn pusher_pixels(img: &image::RgbaImage, i: usize) -> usize {
    img.pixels().filter(|p| has_pusher_hue(p, i)).count()
}

fn differing_pixels(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| p.0.iter().zip(q.0).any(|(x, y)| x.abs_diff(y) > 24))
        .count()
}

#[test]
fn default_view_shows_every_pusher_s_cone_on_the_t_shape() {
    let mut h = harness();
    let m = model(&h);
    assert_eq!(m.scenario.object.name, "T-shape (ABS)");
    let names: Vec<&str> = m.pushers.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, T_PUSHERS);
    assert!(m.holds && m.pushers.iter().all(|p| p.curved.is_some()));
    let img = h.render().expect("render");
    for i in 0..m.pushers.len() {
        assert!(pusher_pixels(&img, i) > 500, "pusher {i} hardly visible");
    }
    h.snapshot("default_view");
}

#[test]
fn low_and_high_grip_force_give_visibly_different_cones() {
    let mut h = harness();
    h.state_mut().doc.settings.grip = 7.5;
    h.state_mut().refresh();
    h.run();
    let low = model(&h);
    let low_img = h.render().expect("render");
    h.snapshot("grip_low_7_5N");

    h.state_mut().doc.settings.grip = 60.0;
    h.state_mut().refresh();
    h.run();
    let high = model(&h);
    let high_img = h.render().expect("render");
    h.snapshot("grip_high_60N");

    assert!(low.holds && high.holds);
    // The default probe is pushed by `right`: it slips at the light grip and
    // sticks at the firm one, and the interval says where it changes.
    let verdict = |m: &Model| m.pushers[1].probe.expect("probe");
    assert!(!verdict(&low).sticks && verdict(&high).sticks);
    let min = verdict(&low).interval.expect("some grip works").min;
    assert!(min > 7.5 && min < 60.0, "{min}");
    // The core's cones differ: the light grip's are further from the
    // gravity-free ones (Theorem 1).
    let spread = |m: &Model| {
        m.pushers[0].polyhedral.as_ref().expect("cone").edges()[0].0
            - m.pushers[0].gravity_free.as_ref().expect("free").faces[0][0]
                .twist
                .0
    };
    assert!(spread(&low).norm() > spread(&high).norm());
    // And the pictures differ where the cones are drawn.
    assert!(differing_pixels(&low_img, &high_img) > 5_000);
}

#[test]
fn wrench_space_lesson_builds_the_cone_step_by_step() {
    let mut h = harness();
    h.state_mut().doc.tab = Tab::WrenchSpace;
    h.run();
    let step1 = h.render().expect("render");
    // At 25 N the weight is tiny next to the ellipsoid; step 3 magnifies
    // its shift, so it does not look like step 2.
    h.state_mut().doc.lesson_step = 2;
    h.run();
    let step2 = h.render().expect("render");
    h.state_mut().doc.lesson_step = 3;
    h.run();
    let step3 = h.render().expect("render");
    // Compared inside the 3D view only, not the step's text.
    let view = motioncone_viewer::ui::labels::painted(&h.ctx)
        .views
        .into_iter()
        .find(|v| v.view == "wrench")
        .expect("the wrench view")
        .rect;
    let shifted = differing_pixels(&crop(&step2, view, 1.0), &crop(&step3, view, 1.0));
    assert!(shifted > 3_000, "steps 2 and 3 differ in {shifted} px only");
    h.state_mut().doc.lesson_step = 5;
    h.run();
    let step5 = h.render().expect("render");
    h.snapshot("wrench_space_step5");
    // Step 5 adds the pusher cone, the weight, the wrench set and normals.
    assert!(pusher_pixels(&step5, 0) > pusher_pixels(&step1, 0) + 500);
    assert!(differing_pixels(&step1, &step5) > 5_000);
}

#[test]
fn regrasp_mid_playback_shows_the_object_partway_and_the_active_pusher() {
    let mut h = harness();
    h.state_mut().doc.tab = Tab::Plan;
    h.state_mut().plan_blocking();
    // The summary line shows the wall-clock planning time; pin it so the
    // snapshot does not depend on the machine's speed or load.
    if let Some(o) = h.state_mut().plan.outcome.as_mut() {
        o.ms = 1.0;
    }
    let outcome = h.state().plan.outcome.clone().expect("a plan");
    assert!(outcome.result.found);
    let steps = &outcome.result.steps;
    let half = playback::duration(steps) / 2.0;
    {
        let app = h.state_mut();
        app.plan.time = half;
        app.plan.playing = false;
        app.refresh();
    }
    h.run();
    let m = model(&h);
    let frame = h.state().plan.frame().expect("frame");
    assert!(frame.push.is_some(), "mid-playback a push is in progress");
    // The model is at the playback pose, neither start nor goal.
    assert_eq!(m.pose, frame.pose);
    assert_ne!(m.pose, steps[0].pose);
    assert_ne!(m.pose, steps[steps.len() - 1].pose);
    // The active pusher's force is drawn, labelled with the force of the
    // core's w_push for the push in progress.
    let (k, v) = frame.push.expect("a push");
    let w = m.grasp.required_wrench(v).expect("a moving push");
    let label = format!("push {:.2} N", w.linear().norm());
    let grasp = motioncone_viewer::ui::labels::painted(&h.ctx)
        .views
        .into_iter()
        .find(|v| v.view == "grasp")
        .expect("the grasp view");
    assert!(
        grasp.labels.iter().any(|(t, _)| *t == label),
        "no {label:?} in {:?}",
        grasp.labels
    );
    let name = &m.pushers[k].name;
    assert!(grasp.marks.iter().any(|(t, _)| *t == format!("{name} force")));
    // The plan push by push, with how each step was found: on the T both
    // pushes are straight pushes of the shortcut (the tree got there by
    // projections, the plan by two straight pushes that stick); two pushes
    // in the list as in the summary's `pushes: left -> bottom`.
    let origins = outcome.result.origins();
    assert_eq!(origins[1].reached, motioncone_core::planner::Reached::Straight);
    let words = motioncone_viewer::ui::plan_explain::step_words(&outcome.result);
    assert_eq!(words, "left (straight) -> bottom (straight)");
    h.get_by_label(&format!("The plan, push by push: {words}"));
    h.snapshot("plan_mid_playback");
}

/// The part of `img` (rendered at `ppp` pixels per point) inside `rect`.
fn crop(img: &image::RgbaImage, rect: egui::Rect, ppp: f32) -> image::RgbaImage {
    let r = rect.intersect(egui::Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(img.width() as f32, img.height() as f32) / ppp,
    ));
    let [x, y, w, h] = [r.left(), r.top(), r.width(), r.height()].map(|v| (v * ppp).round() as u32);
    image::imageops::crop_imm(img, x, y, w, h).to_image()
}

/// The Twist tab at the laptop size the layout tests use, with the 2D
/// slice beside the 3D view: every pusher's exact cone filled in its
/// colour, and the samples where the polyhedral cone disagrees hatched.
#[test]
fn the_twist_tab_s_slice_shades_where_exact_and_polyhedral_disagree() {
    let mut h = harness_at([1280.0, 800.0], 1.0);
    let m = model(&h);
    let slice = m.slice.expect("a slice");
    assert!(
        slice.pushers.iter().all(|c| c.disagree_share > 0.0),
        "every pusher disagrees somewhere at ω = 0"
    );
    let rect = motioncone_viewer::ui::labels::painted(&h.ctx)
        .views
        .iter()
        .find(|v| v.view == "slice")
        .expect("the slice")
        .rect;
    let img = crop(&h.render().expect("render"), rect, 1.0);
    for i in 0..m.pushers.len() {
        assert!(pusher_pixels(&img, i) > 300, "pusher {i}'s slice hardly visible");
    }
    // The hatching: dark pixels (axes and disc are mid-grey, the probe a dot).
    let dark = img.pixels().filter(|p| p.0[..3].iter().all(|&c| c < 110)).count();
    // (Thin lines 5 points apart over the parts that disagree.)
    assert!(dark > 250, "little hatching: {dark} dark pixels");
    h.snapshot("twist_slice");
}

/// The slice's boundaries are the core's curves: at pixels_per_point 2
/// they stay smooth, and with "exact cones" unticked no exact region (nor
/// its hatching) is left in it, only the polyhedral outlines.
#[test]
fn the_slice_is_smooth_at_twice_the_pixels_and_empty_of_exact_cones_when_unticked() {
    let mut h = harness_at([1280.0, 800.0], 2.0);
    h.get_by_role_and_label(Role::Slider, "ω")
        .set_value_accesskit(20.0);
    h.run();
    h.snapshot("twist_slice_2x_omega_20");
    let rect = |h: &Harness<'_, ViewerApp>| {
        motioncone_viewer::ui::labels::painted(&h.ctx)
            .views
            .iter()
            .find(|v| v.view == "slice")
            .expect("the slice")
            .rect
    };
    let full = crop(&h.render().expect("render"), rect(&h), 2.0);
    let dark = |img: &image::RgbaImage| img.pixels().filter(|p| p.0[..3].iter().all(|&c| c < 110)).count();
    let filled = |img: &image::RgbaImage| (0..3).map(|i| pusher_pixels(img, i)).sum::<usize>();
    h.get_by_label("exact cones (surfaces)").click();
    h.run();
    let bare = crop(&h.render().expect("render"), rect(&h), 2.0);
    // The fills went: far fewer pusher-coloured pixels (the outlines stay).
    assert!(
        filled(&bare) * 4 < filled(&full),
        "{} vs {}",
        filled(&bare),
        filled(&full)
    );
    // The hatching went with them: as dark as with the polyhedral cones off
    // too (only the words and the probe are dark then).
    h.get_by_label("polyhedral cones (edges)").click();
    h.run();
    let none = crop(&h.render().expect("render"), rect(&h), 2.0);
    assert!(filled(&none) < 50, "{}", filled(&none));
    assert!(
        dark(&bare) <= dark(&none) + 50,
        "hatching left: {} vs {}",
        dark(&bare),
        dark(&none)
    );
    assert!(
        dark(&full) > dark(&none) + 500,
        "no hatching: {} vs {}",
        dark(&full),
        dark(&none)
    );
}

/// Pusher `i`'s pixels in the 3D twist view (not its legend, the table or
/// the grasp).
fn central_pusher_pixels(h: &mut Harness<'_, ViewerApp>, i: usize) -> usize {
    let view = motioncone_viewer::ui::labels::painted(&h.ctx)
        .views
        .iter()
        .find(|v| v.view == "twist")
        .expect("the twist view")
        .rect;
    let img = h.render().expect("render");
    pusher_pixels(&crop(&img, view, 1.0), i)
}

fn edit(h: &mut Harness<'_, ViewerApp>, f: impl FnOnce(&mut ViewerApp)) {
    f(h.state_mut());
    h.state_mut().edited();
    h.run();
}

/// The states issue 10 found contradictory, one harness for all: each
/// snapshot also asserts the state it names.
#[test]
fn each_grasp_state_is_drawn_as_it_is_described() {
    let mut h = harness();
    // Patch 1 mm: the fingers alone cannot hold the T; the exact sets of
    // sticking twists are drawn, right's among them.
    h.get_by_role_and_label(Role::Slider, "patch radius")
        .set_value_accesskit(1.0);
    h.run();
    assert_eq!(model(&h).state, GraspState::NeedsPusher);
    // Each pusher in focus in turn (the others are faint).
    for i in 0..3 {
        h.state_mut().twist.focus = i;
        h.run();
        assert!(
            central_pusher_pixels(&mut h, i) > 500,
            "pusher {i}'s set is drawn"
        );
    }
    h.state_mut().twist.focus = 0;
    h.run();
    h.snapshot("patch_1mm");

    // A refused edit: the slider is back at the shown 1 mm, the reason under it.
    h.get_by_role_and_label(Role::Slider, "patch radius")
        .set_value_accesskit(15.0);
    h.run();
    assert!(h.state().error().is_some());
    assert!((h.state().doc.settings.file.grasp.patch_radius - 1.0).abs() < 1e-9);
    h.snapshot("refused_edit");

    // Off the object: no cone at all in the 3D view.
    edit(&mut h, |a| {
        a.doc.settings.file.grasp.patch_radius = 4.0;
        a.doc.settings.pose = [15.0, 0.0, 30.0];
    });
    assert_eq!(model(&h).state, GraspState::Lost);
    for i in 0..3 {
        assert!(
            central_pusher_pixels(&mut h, i) < 100,
            "pusher {i} drawn though the grasp is lost"
        );
    }
    h.snapshot("patch_off_object");

    // The horizontal table: every cone, and each equals its gravity-free one.
    edit(&mut h, |a| {
        a.doc.settings.pose = [0.0; 3];
        set_plane(&mut a.doc.settings, "horizontal");
        a.doc.layers.gravity_free = true;
    });
    assert_eq!(model(&h).state, GraspState::Holds);
    for i in 0..3 {
        assert!(central_pusher_pixels(&mut h, i) > 500, "pusher {i} on the table");
    }
    h.snapshot("horizontal_table");

    // The inclined table at 30° with μ 0.5: it slides unless a pusher helps.
    edit(&mut h, |a| {
        a.doc.layers.gravity_free = false;
        set_plane(&mut a.doc.settings, "inclined");
    });
    assert_eq!(model(&h).state, GraspState::NeedsPusher);
    h.snapshot("inclined_plane");
}

/// Each shipped scenario's grasp view at its start: the object, the goal's
/// outline and the pushers all inside the view.
#[test]
fn every_scenario_s_grasp_view_holds_the_object_and_the_goal() {
    let mut h = harness();
    for (name, text) in SCENARIOS {
        h.state_mut().load(name, text);
        h.run();
        let grasp = motioncone_viewer::ui::labels::painted(&h.ctx)
            .views
            .into_iter()
            .find(|v| v.view == "grasp")
            .expect("the grasp view");
        let img = crop(&h.render().expect("render"), grasp.rect, 1.0);
        // The object's fill is on screen, and nothing painted leaves the view.
        let fill = img.pixels().filter(|p| p.0[..3] == [222, 226, 235]).count();
        assert!(fill > 2000, "{name}: object fill {fill} px");
        for v in motioncone_viewer::ui::labels::painted(&h.ctx)
            .views
            .iter()
            .filter(|v| v.view == "grasp")
        {
            for (what, r) in v.marks.iter().chain(&v.extents).chain(&v.labels) {
                assert!(
                    v.rect.expand(0.5).contains_rect(*r),
                    "{name}: {what} leaves the grasp view"
                );
            }
        }
        let stem = name.trim_end_matches(".toml");
        egui_kittest::image_snapshot(&img, format!("grasp_{stem}"));
    }
}

/// Two pixels per point (a HiDPI screen) at 1280×800 points: the panels sit
/// side by side and the picture is rendered at full resolution.
#[test]
fn hidpi_layout_keeps_the_panels_apart() {
    let mut h = harness_at([1280.0, 800.0], 2.0);
    let img = h.render().expect("render");
    assert_eq!((img.width(), img.height()), (2560, 1600));
    let p = h.state().panels();
    assert!(p.left.right() <= p.central.left() + 0.5 && p.central.right() <= p.right.left() + 0.5);
    for i in 0..3 {
        let n = pusher_pixels(&crop(&img, p.central, 2.0), i);
        assert!(n > 2000, "pusher {i}: {n} px at 2 px/pt");
    }
    h.snapshot("hidpi_1280x800_2x");
}

/// Pixels of pusher `i`'s hue (as [`pusher_pixels`]) as dark as the robust
/// cone's shade (half the pusher's colour, 55 % opaque) drawn over the
/// background: in the colour's strongest channel below half-way between
/// the background and the colour. The exact cone alone is a light tint
/// (30 % layers), so only the robust surface and the thin rim lines count.
fn robust_pixels(img: &image::RgbaImage, i: usize) -> usize {
    let c = pusher_color(i);
    let k = (0..3).max_by(|&a, &b| c[a].total_cmp(&c[b])).unwrap_or(0);
    let limit = 0.5 * 255.0 + 0.35 * c[k] * 255.0;
    img.pixels()
        .filter(|p| f32::from(p.0[k]) < limit && has_pusher_hue(p, i))
        .count()
}

/// The robust cone (DESIGN §3.7), drawn darker inside each exact cone,
/// shrinks as the box grows: visible for every pusher at ±5 % and ±30 %,
/// the picture changes between them, and the core's cones are nested. (A
/// pixel count cannot say "smaller": the exact cones of the T are nearly
/// flat fans up to a half turn wide, so a robust fan inside one darkens more
/// layers as it pulls away from it.)
#[test]
fn the_robust_cone_shrinks_inside_the_exact_cone_as_the_box_grows() {
    let mut h = harness();
    let mut shots = Vec::new();
    let mut five = None;
    for (pct, name) in [(5.0, "robust_box_5pct"), (30.0, "robust_box_30pct")] {
        let x = pct / 100.0;
        edit(&mut h, |app| {
            motioncone_viewer::ui::controls::set_uncertainty(&mut app.doc.settings, x, x, x);
        });
        let m = model(&h);
        if five.is_none() {
            five = Some(m.clone());
        }
        assert_eq!(m.robust_holds, Some(true), "±{pct} % holds");
        assert!(
            m.pushers
                .iter()
                .all(|p| p.robust.as_ref().is_some_and(|c| !c.is_empty()))
        );
        let view = motioncone_viewer::ui::labels::painted(&h.ctx)
            .views
            .iter()
            .find(|v| v.view == "twist")
            .expect("the twist view")
            .rect;
        // Each pusher in focus in turn: its robust directions are drawn.
        let mut focused = Vec::new();
        for i in 0..m.pushers.len() {
            h.state_mut().twist.focus = i;
            h.run();
            let img = crop(&h.render().expect("render"), view, 1.0);
            let n = robust_pixels(&img, i);
            assert!(
                n > 300,
                "pusher {i}'s robust cone hardly visible at ±{pct} %: {n} px"
            );
            focused.push(img);
        }
        h.state_mut().twist.focus = 0;
        h.run();
        h.snapshot(name);
        shots.push(focused);
    }
    let changed: usize = (shots[0].iter().zip(&shots[1]))
        .map(|(a, b)| differing_pixels(a, b))
        .sum();
    assert!(
        changed > 3000,
        "the robust cones look the same at ±5 % and ±30 %: {changed} px differ"
    );
    // The core's cones are nested: every boundary ray at ±30 % sticks for
    // the whole ±5 % box.
    let five = five.expect("the ±5 % model");
    for (p30, p5) in model(&h).pushers.iter().zip(&five.pushers) {
        let (c30, c5) = (
            p30.robust.as_ref().expect("cone"),
            p5.robust.as_ref().expect("cone"),
        );
        assert!(c30.faces.iter().flatten().all(|r| c5.contains(r.twist)));
    }
}

/// The validation window (the paper's Fig. 10) over the twist tab, on the
/// paper's own validation prism: pushes of both verdicts drawn.
#[test]
fn the_validation_window_draws_each_push_by_verdict_and_cone() {
    use motioncone_viewer::ui::validation_view::{SLIPS, STICKS};
    let mut h = harness_at([1280.0, 800.0], 1.0);
    let (name, text) = SCENARIOS
        .iter()
        .find(|(n, _)| n.starts_with("rect-validation"))
        .expect("shipped");
    h.state_mut().load(name, text);
    h.state_mut().twist.validation.open = true;
    h.run();
    h.run();
    let rect = motioncone_viewer::ui::labels::painted(&h.ctx)
        .views
        .iter()
        .find(|v| v.view == "validation")
        .expect("the validation plot")
        .rect;
    let img = crop(&h.render().expect("render"), rect, 1.0);
    // Hue, not the exact colour: rings are drawn faint.
    let [r, g, b] = [0, 1, 2];
    let hue = |c: egui::Color32| if c.g() > c.r() { g } else { r };
    let dominant = |p: &image::Rgba<u8>, k: usize| {
        let c = p.0.map(i32::from);
        (0..3).filter(|&j| j != k).all(|j| c[k] > c[j] + 40) && c[b] < 200
    };
    let green = img.pixels().filter(|p| dominant(p, hue(STICKS))).count();
    let red = img.pixels().filter(|p| dominant(p, hue(SLIPS))).count();
    assert!(green > 300 && red > 300, "green {green}, red {red} pixels");
    h.snapshot("validation_window");
}

/// Pixels of `img` (at 1 px/pt) near `colour` on the outline of `rect`
/// grown by `by` points: a drawn frame.
fn frame_pixels(img: &image::RgbaImage, rect: egui::Rect, by: f32, colour: egui::Color32) -> usize {
    let r = rect.expand(by);
    let near = |p: &image::Rgba<u8>| {
        p.0[..3]
            .iter()
            .zip([colour.r(), colour.g(), colour.b()])
            .all(|(a, b)| a.abs_diff(b) < 40)
    };
    img.enumerate_pixels()
        .filter(|(x, y, p)| {
            let (x, y) = (*x as f32 + 0.5, *y as f32 + 0.5);
            let inside = r.expand(3.0).contains(egui::pos2(x, y));
            let deep = r.shrink(3.0).contains(egui::pos2(x, y));
            inside && !deep && near(p)
        })
        .count()
}

/// The tour's second step at the laptop size, after its action: the card
/// at the foot of the grasp panel with the step's confirmation, and the
/// frames around the grip slider and the probe table (docs/tour.png).
#[test]
fn the_tour_card_frames_what_its_step_is_about() {
    use motioncone_viewer::tour::{HIGHLIGHT, Spot, marked};
    let mut h = harness_at([1280.0, 800.0], 1.0);
    h.get_by_label("Learn").click();
    h.run();
    h.get_by_label("Next step").click();
    h.run();
    assert_eq!(h.state().tour_step(), Some(2));
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(7.5);
    h.run();
    // The pointer would leave a tooltip over the picture.
    h.remove_cursor();
    h.run();
    assert!(!model(&h).pushers[1].probe.expect("probe").sticks);
    assert!(h.state().tour_confirmation().is_some());
    let img = h.render().expect("render");
    for spot in [Spot::Grip, Spot::Probe] {
        let r = marked(&h.ctx, spot).expect("framed");
        let n = frame_pixels(&img, r, 4.5, HIGHLIGHT);
        assert!(n as f32 > r.width(), "{spot:?}: {n} px of its frame");
    }
    // The grip's frame goes round its label too, not through it.
    let label = h.get_by_role_and_label(Role::Label, "grip force").rect();
    let framed = marked(&h.ctx, Spot::Grip).expect("framed");
    assert!(framed.expand(1.0).contains_rect(label), "{label:?} in {framed:?}");
    h.snapshot("tour_step_2");
}

/// Phones and tablets (the narrow layout, `app::is_narrow`): with the
/// drawer closed, as at start, the cones are the main thing on screen —
/// every pusher's colour covers a real share of the whole window, not only
/// of the 3D view — and with *Controls* open the sheet holds the grasp and
/// the sliders below them.
#[test]
fn on_a_phone_the_cones_are_the_main_thing_on_screen() {
    the_cones_are_the_main_thing_on_screen([390.0, 844.0], "phone_390x844");
}

/// On a phone the slice, scrolled below the cones, is as wide as the
/// screen allows (it was the 120-point minimum: its side came from the
/// height left on screen, which the 3D view above had taken).
#[test]
fn on_a_phone_the_slice_takes_the_width() {
    let mut h = harness_at([390.0, 844.0], 1.0);
    h.run();
    let slice = h.get_by_label("Slice: click, or arrow keys and Enter").rect();
    assert!(
        slice.width() > 340.0 && (slice.width() - slice.height()).abs() < 1.0,
        "{slice:?}"
    );
}

/// As on a phone, at a tablet's size (upright).
#[test]
fn on_a_tablet_the_cones_are_the_main_thing_on_screen() {
    the_cones_are_the_main_thing_on_screen([768.0, 1024.0], "tablet_768x1024");
}

fn the_cones_are_the_main_thing_on_screen(size: [f32; 2], name: &str) {
    {
        let mut h = harness_at(size, 1.0);
        // The pointer would leave a tooltip over the picture.
        h.remove_cursor();
        h.run();
        assert!(!h.state().controls_open, "{name}: the drawer starts closed");
        let m = model(&h);
        let screen = size[0] * size[1];
        let mut all = 0;
        // Each pusher in focus in turn (the others are faint).
        for i in 0..m.pushers.len() {
            h.state_mut().twist.focus = i;
            h.run();
            let n = pusher_pixels(&h.render().expect("render"), i);
            assert!(n as f32 > 0.004 * screen, "{name}: pusher {i} covers {n} px only");
            all += n;
        }
        let share = all as f32 / screen;
        assert!(
            share > 0.06,
            "{name}: the cones cover {:.1} % of the screen",
            100.0 * share
        );
        h.state_mut().twist.focus = 0;
        h.run();
        h.snapshot(name);

        h.state_mut().controls_open = true;
        h.run();
        let p = h.state().panels();
        let img = h.render().expect("render");
        // The grasp's object fill is in the sheet, and the cones still show.
        let fill = crop(&img, p.right, 1.0)
            .pixels()
            .filter(|q| q.0[..3] == [222, 226, 235])
            .count();
        assert!(fill > 1000, "{name}: object fill {fill} px in the sheet");
        for i in 0..m.pushers.len() {
            h.state_mut().twist.focus = i;
            h.run();
            let img = h.render().expect("render");
            assert!(
                pusher_pixels(&crop(&img, p.central, 1.0), i) > 300,
                "{name}: pusher {i} hidden by the sheet"
            );
        }
        // The 3D view keeps a real size above the sheet (side by side, the
        // tablet's notes had left it a strip about 50 points tall: the tab
        // stacks when it is short, `twist_view::STACK_SHORTER`).
        let view = motioncone_viewer::ui::labels::painted(&h.ctx)
            .views
            .into_iter()
            .find(|v| v.view == "twist")
            .expect("the 3D view is drawn");
        assert!(
            view.rect.height() >= 200.0 && view.rect.width() >= 0.9 * p.central.width(),
            "{name}: the 3D view is {:?} above the sheet",
            view.rect
        );
        h.state_mut().twist.focus = 0;
        h.run();
        h.snapshot(format!("{name}_controls"));
    }
}

/// The keyboard's focus ring (`ui::keys::focus_ring`): three Tab presses
/// from the start focus the Plan tab's button, and a ring of
/// `keys::FOCUS_RING` is drawn all round it, on screen (the button sits 2
/// points below the window's top, and the ring's top was cut off).
#[test]
fn the_keyboard_focus_ring_is_drawn_round_the_focused_widget() {
    use motioncone_viewer::ui::keys::{FOCUS_RING, focus_ring_rect};
    let mut h = harness_at([1280.0, 800.0], 1.0);
    h.remove_cursor();
    for _ in 0..3 {
        h.key_press(egui::Key::Tab);
        h.run();
    }
    let r = focus_ring_rect(&h.ctx).expect("a focus ring");
    let plan = h.get_by_label("Plan").rect();
    assert!(
        plan.contains_rect(r) && (r.width() - plan.width()).abs() < 1e-3,
        "{r:?} in {plan:?}"
    );
    assert!(r.expand(6.0).min.y >= 0.0, "{r:?}: the ring's top on screen");
    let img = h.render().expect("render");
    let n = frame_pixels(&img, r, 4.5, FOCUS_RING);
    let perimeter = 2.0 * (r.width() + r.height());
    assert!(n as f32 > 2.0 * perimeter, "{n} px of ring round {r:?}");
    // Nowhere else: the ring is one.
    let elsewhere = img
        .enumerate_pixels()
        .filter(|(x, y, p)| {
            !r.expand(8.0).contains(egui::pos2(*x as f32, *y as f32))
                && p.0[..3]
                    .iter()
                    .zip([FOCUS_RING.r(), FOCUS_RING.g(), FOCUS_RING.b()])
                    .all(|(a, b)| a.abs_diff(b) < 20)
        })
        .count();
    assert!(elsewhere < 50, "{elsewhere} ring-coloured px elsewhere");
    h.snapshot("focus_ring");
}
