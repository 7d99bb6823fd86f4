//! Snapshots of the 3D twist view with a pusher in focus (egui_kittest on
//! wgpu; on CI, Mesa's lavapipe), at 1280×800 and pixels_per_point 2: the
//! cone in focus solid in its colour, the others faint; with a box, its
//! robust directions dark on the cap. Each test also counts the pixels its
//! picture must show.

use egui_kittest::Harness;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::scenes::{pusher_color, robust_color};

mod common;

fn harness() -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size([1280.0, 800.0])
        .with_pixels_per_point(2.0)
        .with_theme(egui::Theme::Light)
        .wgpu()
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
}

/// The twist view's part of the last render.
fn view(h: &mut Harness<'_, ViewerApp>) -> image::RgbaImage {
    let rect = common::painted_view(h, "twist").expect("the twist view").rect;
    let img = h.render().expect("render");
    let (x, y) = ((rect.left() * 2.0) as u32, (rect.top() * 2.0) as u32);
    let (w, hh) = ((rect.width() * 2.0) as u32, (rect.height() * 2.0) as u32);
    image::imageops::crop_imm(&img, x, y, w, hh).to_image()
}

/// Pixels within a few levels of colour `c` lit anywhere from 55 % to full
/// (the shader's two-sided Lambert): a solid surface in that colour.
fn solid_pixels(img: &image::RgbaImage, c: [f32; 3]) -> usize {
    img.pixels()
        .filter(|p| {
            let shade: Vec<f32> = (0..3)
                .filter(|&k| c[k] > 0.2)
                .map(|k| f32::from(p.0[k]) / (c[k] * 255.0))
                .collect();
            let s = shade.first().copied().unwrap_or(0.0);
            (0.5..=1.02).contains(&s) && (0..3).all(|k| (f32::from(p.0[k]) - s * c[k] * 255.0).abs() < 14.0)
        })
        .count()
}

#[test]
fn the_pusher_in_focus_is_solid_and_the_others_faint() {
    let mut h = harness();
    for (i, name) in [(0, "focus_left"), (1, "focus_right"), (2, "focus_bottom")] {
        h.state_mut().twist.focus = i;
        h.run();
        let img = view(&mut h);
        let names = ["left", "right", "bottom"];
        let focused = solid_pixels(&img, pusher_color(names[i]));
        let other = solid_pixels(&img, pusher_color(names[(i + 1) % 3]));
        assert!(focused > 10_000, "pusher {i} in focus is solid: {focused} px");
        assert!(
            other < focused / 10,
            "the others are faint: {other} vs {focused} px"
        );
        h.snapshot(name);
    }
}

/// Purple pixels: red and blue well above green, as the not-certain
/// purple is, solid on the cap or showing through the cone's walls (no
/// pusher colour is so: orange lacks blue, blue lacks red, green is green).
fn purple_pixels(img: &image::RgbaImage) -> usize {
    img.pixels()
        .filter(|p| {
            let [r, g, b, _] = p.0.map(i32::from);
            r > g + 15 && b > g + 15
        })
        .count()
}

/// Turn the camera to look along the middle of pusher `i`'s cone, onto
/// its cap.
fn look_at_cone(h: &mut Harness<'_, ViewerApp>, i: usize) {
    let m = h.state().model().expect("model").clone();
    let cap = motioncone_viewer::focus::cap_region(&m, i).expect("a cap");
    let c = motioncone_viewer::focus::surface(&m.pushers[i], m.length, Some(&cap))
        .expect("a cone")
        .centre;
    h.state_mut().twist.camera = motioncone_viewer::render::OrbitCamera {
        yaw: c.x.atan2(c.z),
        pitch: c.y.asin().clamp(-1.4, 1.4),
        ..Default::default()
    };
    h.run();
}

/// Bottom's not-certain directions (the T at 25 N): hatched purple on its
/// cap, and their walls showing through its solid walls, seen along the
/// middle of its cone.
#[test]
fn the_not_certain_directions_are_hatched_on_the_cap() {
    let mut h = harness();
    h.state_mut().twist.focus = 2;
    let m = h.state().model().expect("model").clone();
    let share = m.pushers[2].uncertain.as_ref().map_or(0.0, |u| u.share);
    assert!(share > 0.01, "bottom has not-certain pushes: {share}");
    look_at_cone(&mut h, 2);
    let img = view(&mut h);
    h.snapshot("focus_bottom_not_certain");
    let purple = purple_pixels(&img);
    assert!(purple > 2_000, "the not-certain part shows: {purple} px");
    // Hidden with its layer.
    h.state_mut().doc.layers.uncertain = false;
    h.run();
    let none = purple_pixels(&view(&mut h));
    assert!(none < purple / 10, "none without its layer: {none} px");
}

#[test]
fn with_a_box_the_robust_directions_are_dark_on_the_cap() {
    let mut h = harness();
    motioncone_viewer::ui::controls::set_uncertainty(&mut h.state_mut().doc.settings, 0.1, 0.1, 0.1);
    h.state_mut().refresh();
    h.state_mut().twist.focus = 1;
    look_at_cone(&mut h, 1);
    let m = h.state().model().expect("model").clone();
    assert!(m.pushers[1].robust.is_some(), "right has a robust cone");
    let img = view(&mut h);
    h.snapshot("focus_right_robust_box");
    let dark = solid_pixels(&img, robust_color(pusher_color("right")));
    assert!(dark > 2_000, "right's robust directions show: {dark} px");
}
