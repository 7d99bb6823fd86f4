//! The bridge into egui: a paint callback that renders a view's mesh
//! offscreen while egui prepares its frame, then blits it into the view's
//! rectangle (egui's `custom3d_wgpu` pattern).

use super::scene::SceneRenderer;
use super::{Mesh, OrbitCamera};
use eframe::egui_wgpu::{self, wgpu};
use std::collections::HashMap;
use std::sync::Arc;

/// Background of every 3D view (gamma-encoded RGBA).
pub const BACKGROUND: [f32; 4] = [0.98, 0.98, 0.97, 1.0];

/// The renderers of all 3D views, kept in egui-wgpu's callback resources
/// because GPU objects must outlive the frame that uses them.
pub struct Renderers {
    target_format: wgpu::TextureFormat,
    samples: u32,
    views: HashMap<&'static str, SceneRenderer>,
}

impl Renderers {
    /// Install into `render_state` (once, when the app starts).
    pub fn install(render_state: &egui_wgpu::RenderState) {
        render_state.renderer.write().callback_resources.insert(Self {
            target_format: render_state.target_format,
            samples: samples_for(&render_state.adapter.get_info()),
            views: HashMap::new(),
        });
    }
}

/// Multisampling for an adapter: 4× on a GPU; none on a software rasteriser
/// (lavapipe, SwiftShader), where it quadruples the frame time
/// (docs/BENCHMARKS.md) and would break the frame budget.
pub fn samples_for(adapter: &wgpu::AdapterInfo) -> u32 {
    if adapter.device_type == wgpu::DeviceType::Cpu {
        1
    } else {
        super::scene::DEFAULT_SAMPLES
    }
}

/// One frame of one 3D view.
pub struct SceneCallback {
    /// Which view (each has its own targets).
    pub view: &'static str,
    /// What to draw.
    pub mesh: Arc<Mesh>,
    /// From where.
    pub camera: OrbitCamera,
    /// The view's size in physical pixels.
    pub size: [u32; 2],
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(r) = resources.get_mut::<Renderers>() else {
            return Vec::new();
        };
        let (format, samples) = (r.target_format, r.samples);
        let renderer = r
            .views
            .entry(self.view)
            .or_insert_with(|| SceneRenderer::with_samples(device, format, BACKGROUND, samples));
        renderer.render(device, queue, encoder, &self.mesh, &self.camera, self.size);
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(r) = resources.get::<Renderers>().and_then(|r| r.views.get(self.view)) {
            r.blit(pass);
        }
    }
}
