//! Headless snapshot tests of the viewer (egui_kittest on wgpu; on CI, Mesa's
//! lavapipe). Each test also asserts what its picture must show, so a
//! snapshot cannot pass by showing the wrong thing consistently.
//! Update the PNGs with `UPDATE_SNAPSHOTS=1 cargo test -p motioncone-viewer`.

use egui_kittest::Harness;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;
use motioncone_viewer::model::Model;
use motioncone_viewer::playback;
use motioncone_viewer::scenes::pusher_color;

const SIZE: [f32; 2] = [1500.0, 900.0];

fn harness() -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_theme(egui::Theme::Light)
        .wgpu()
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
}

fn model(h: &Harness<'_, ViewerApp>) -> Model {
    h.state().model().expect("a model").clone()
}

/// Pixels of `img` within `tol` (per channel, 0–255) of pusher `i`'s colour
/// blended at any strength over the light background: a crude "is this
/// pusher's cone on screen" count.
fn pusher_pixels(img: &image::RgbaImage, i: usize) -> usize {
    let c = pusher_color(i).map(|x| x * 255.0);
    img.pixels()
        .filter(|p| {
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
        })
        .count()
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
    h.state_mut().settings.grip = 7.5;
    h.state_mut().refresh();
    h.run();
    let low = model(&h);
    let low_img = h.render().expect("render");
    h.snapshot("grip_low_7_5N");

    h.state_mut().settings.grip = 60.0;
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
    h.state_mut().tab = Tab::WrenchSpace;
    h.run();
    let step1 = h.render().expect("render");
    h.state_mut().wrench.step = 5;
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
    h.state_mut().tab = Tab::Plan;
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
    h.snapshot("plan_mid_playback");
}
