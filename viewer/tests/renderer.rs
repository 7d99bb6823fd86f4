//! The 3D renderer alone, offscreen, with no egui: the default scene's cones
//! drawn at 640×480 on the machine's adapter (lavapipe on CI) and read back.

use egui_kittest::image_snapshot;
use motioncone_viewer::assets::SCENARIOS;
use motioncone_viewer::model::{Model, Settings};
use motioncone_viewer::render::callback::{BACKGROUND, samples_for};
use motioncone_viewer::render::offscreen::Headless;
use motioncone_viewer::render::scene::COLOR_FORMAT;
use motioncone_viewer::render::{Mesh, OrbitCamera, SceneRenderer};
use motioncone_viewer::scenes::{TwistLayers, pusher_color, twist_mesh};

fn render(gpu: &Headless, mesh: &Mesh, camera: &OrbitCamera) -> image::RgbaImage {
    let mut r = SceneRenderer::with_samples(&gpu.device, COLOR_FORMAT, BACKGROUND, samples_for(&gpu.adapter));
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    r.render(&gpu.device, &gpu.queue, &mut encoder, mesh, camera, [640, 480]);
    gpu.queue.submit([encoder.finish()]);
    gpu.read_rgba(r.color_texture().expect("rendered"))
        .expect("readback")
}

/// Pixels whose colour is a blend of pusher `i`'s colour over the background.
fn tinted_by(img: &image::RgbaImage, m: &Model, i: usize) -> usize {
    let c = pusher_color(&m.pushers[i].name).map(|x| x * 255.0);
    let bg = BACKGROUND.map(|x| x * 255.0);
    img.pixels()
        .filter(|p| {
            let px = [0, 1, 2].map(|k| f32::from(p.0[k]));
            // px ≈ bg + t (c − bg) for one t ∈ (0.15, 1]: same direction from the background.
            let d = [0, 1, 2].map(|k| px[k] - bg[k]);
            let e = [0, 1, 2].map(|k| c[k] - bg[k]);
            let (dd, ee, de) = (
                d.iter().map(|x| x * x).sum::<f32>(),
                e.iter().map(|x| x * x).sum::<f32>(),
                d.iter().zip(&e).map(|(a, b)| a * b).sum::<f32>(),
            );
            dd > (0.15f32 * 0.15 * ee) && de / (dd.sqrt() * ee.sqrt()) > 0.98
        })
        .count()
}

#[test]
fn renders_each_pusher_s_cone_offscreen_with_depth_sorted_blending() {
    let gpu = Headless::new().expect("a wgpu adapter (install mesa-vulkan-drivers)");
    let (name, text) = SCENARIOS[0];
    let m = Settings::from_toml(text, name)
        .expect("default scenario")
        .model()
        .expect("valid");
    let camera = OrbitCamera::default();
    let img = render(&gpu, &twist_mesh(&m, &TwistLayers::default()), &camera);
    assert_eq!(img.dimensions(), (640, 480));
    for i in 0..m.pushers.len() {
        assert!(
            tinted_by(&img, &m, i) > 300,
            "pusher {i}: {} px",
            tinted_by(&img, &m, i)
        );
    }
    // An empty scene is all background: the colour above came from the cones.
    let empty = render(&gpu, &Mesh::default(), &camera);
    assert!((0..m.pushers.len()).all(|i| tinted_by(&empty, &m, i) == 0));
    // Translucent surfaces are sorted per view, so the picture is the same
    // however the mesh lists its triangles.
    let mut reversed = twist_mesh(&m, &TwistLayers::default());
    reversed.translucent.reverse();
    assert_eq!(render(&gpu, &reversed, &camera), img);
    image_snapshot(&img, "renderer_offscreen");
}
