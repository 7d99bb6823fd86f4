//! Viewer benchmarks (DESIGN §7): the frame time of the default scene drawn
//! offscreen at 1280×720 through the app's own renderer on whatever adapter
//! the machine has (lavapipe on CI), and the recompute a slider drag causes.
//! Run: `cargo bench -p motioncone-viewer --bench render`.

use criterion::{Criterion, criterion_group, criterion_main};
use motioncone_core::Pose;
use motioncone_viewer::assets::SCENARIOS;
use motioncone_viewer::model::{Model, Settings};
use motioncone_viewer::render::offscreen::Headless;
use motioncone_viewer::render::{OrbitCamera, SceneRenderer, callback::BACKGROUND, scene::COLOR_FORMAT};
use motioncone_viewer::scenes::{TwistLayers, twist_mesh};
use std::hint::black_box;

fn default_model() -> (Settings, Model) {
    let (name, text) = SCENARIOS[0];
    let s = Settings::from_toml(text, name).expect("default scenario");
    let m = s.model().expect("valid");
    (s, m)
}

fn slider_recompute(c: &mut Criterion) {
    let (mut s, _) = default_model();
    let mut grip = 20.0;
    c.bench_function(
        "slider drag: validate + all cones (3 pushers × 128 per face) + meshes",
        |b| {
            b.iter(|| {
                // Alternate the grip so nothing can be cached.
                grip = if grip > 20.0 { 20.0 } else { 30.0 };
                s.grip = grip;
                let m = s.model().expect("valid");
                black_box(twist_mesh(&m, &TwistLayers::default()))
            });
        },
    );
}

/// What the purple part costs a slider drag: the same recompute without
/// `Model::with_uncertain` (the Twist tab's model before issue 20), for a
/// same-run ratio.
fn slider_recompute_without_uncertain(c: &mut Criterion) {
    let (mut s, _) = default_model();
    let mut grip = 20.0;
    c.bench_function("slider drag without the not-certain part", |b| {
        b.iter(|| {
            grip = if grip > 20.0 { 20.0 } else { 30.0 };
            s.grip = grip;
            let scenario = s.scenario().expect("valid");
            let m = Model::compute(scenario, Pose::from_display(s.pose), s.grip, s.probe)
                .with_slice(s.slice_omega);
            black_box(twist_mesh(&m, &TwistLayers::default()))
        });
    });
}

fn frame(c: &mut Criterion) {
    let gpu = match Headless::new() {
        Ok(g) => g,
        Err(e) => {
            eprintln!("skipping the frame benchmark: {e}");
            return;
        }
    };
    eprintln!("adapter: {} ({:?})", gpu.adapter.name, gpu.adapter.backend);
    let (_, model) = default_model();
    let mesh = twist_mesh(&model, &TwistLayers::default());
    let mut camera = OrbitCamera::default();
    // With and without multisampling, in one run: the ratio says what smooth
    // edges cost on this adapter (the app uses none on software adapters).
    for (label, samples) in [("4x MSAA (GPUs)", 4), ("no MSAA (software adapters)", 1)] {
        let mut renderer = SceneRenderer::with_samples(&gpu.device, COLOR_FORMAT, BACKGROUND, samples);
        c.bench_function(&format!("frame 1280x720, default scene, {label}"), |b| {
            b.iter(|| {
                // Orbit a little each frame so the translucent sort is redone.
                camera.orbit(3.0, 0.0);
                let mut encoder = gpu.device.create_command_encoder(&Default::default());
                renderer.render(&gpu.device, &gpu.queue, &mut encoder, &mesh, &camera, [1280, 720]);
                gpu.queue.submit([encoder.finish()]);
                gpu.wait().expect("gpu");
            });
        });
    }
}

criterion_group!(
    benches,
    slider_recompute,
    slider_recompute_without_uncertain,
    frame
);
criterion_main!(benches);
