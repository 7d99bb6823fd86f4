//! The whole app on an outline of 100 000 vertices (the most the format
//! allows, DESIGN §5.1), against the same app on the shipped T in the same
//! run: the first frame after the file arrives, and a frame on the Twist and
//! the Plan tab, drawn through wgpu (lavapipe on a machine without a GPU) in
//! a 1280×800 window. Issue 26 asks for a first frame within 2 s and frames
//! within 50 ms. Run: `cargo bench -p motioncone-viewer --bench big_outline`.

use criterion::{Criterion, criterion_group, criterion_main};
use egui_kittest::Harness;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::app::Tab;
use motioncone_viewer::assets::SCENARIOS;
use std::fmt::Write as _;
use std::time::{Duration, Instant};

/// A 60 × 40 mm plate whose top edge is a zigzag of 0.1 mm teeth: 100 000
/// vertices, and the three straight faces carry the T's three line pushers.
fn zigzag_plate() -> String {
    let n = 100_000;
    let mut poly = String::from("[-30, -20], [30, -20], [30, 20],\n");
    let m = n - 4;
    for k in 0..m {
        let x = 30.0 - 60.0 * (k + 1) as f64 / (m + 1) as f64;
        let z = if k % 2 == 0 { 20.0 } else { 19.9 };
        let _ = writeln!(poly, "[{x:.6}, {z}],");
    }
    poly.push_str("[-30, 20]");
    format!(
        "[object]\nname = \"zigzag plate\"\npolygon = [\n{poly}\n]\nmass = 100\n\n\
         [grasp]\nat = [0, 0]\nforce = 25\nfriction = 0.5\npatch_radius = 4\n\n\
         [[pusher]]\nname = \"left\"\na = [-30, -10]\nb = [-30, 10]\nnormal = [1, 0]\nfriction = 0.5\n\n\
         [[pusher]]\nname = \"right\"\na = [30, -10]\nb = [30, 10]\nnormal = [-1, 0]\nfriction = 0.5\n\n\
         [[pusher]]\nname = \"bottom\"\na = [-20, -20]\nb = [20, -20]\nnormal = [0, 1]\nfriction = 0.5\n\n\
         [task]\ngoal = [5, 0, 0]\n"
    )
}

fn app() -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size([1280.0, 800.0])
        .with_theme(egui::Theme::Light)
        .wgpu()
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
}

fn frames(c: &mut Criterion) {
    let big = zigzag_plate();
    let cases = [("the T", SCENARIOS[0].1.to_string()), ("100 000 vertices", big)];
    let mut group = c.benchmark_group("app frame 1280x800 (lavapipe)");
    group.sample_size(10).measurement_time(Duration::from_secs(10));
    for (label, text) in &cases {
        // The first frame: the file read, checked, the model computed, drawn.
        group.bench_function(format!("first frame after opening, {label}"), |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    let mut h = app();
                    let t = Instant::now();
                    h.state_mut().load("bench.toml", text);
                    h.step();
                    let _ = h.render().expect("rendered");
                    total += t.elapsed();
                }
                total
            });
        });
        for tab in [Tab::TwistSpace, Tab::Plan] {
            let mut h = app();
            h.state_mut().load("bench.toml", text);
            h.state_mut().doc.tab = tab;
            h.run();
            // One frame as the window has it: the app's ui, then egui's
            // tessellation and the wgpu paint (read back, in both cases alike).
            group.bench_function(format!("a frame, {tab:?} tab, {label}"), |b| {
                b.iter(|| {
                    h.step();
                    h.render().expect("rendered")
                });
            });
        }
    }
    group.finish();
}

criterion_group!(benches, frames);
criterion_main!(benches);
