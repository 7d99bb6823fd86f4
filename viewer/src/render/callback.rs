//! The bridge into egui: a paint callback that renders a view's mesh
//! offscreen while egui prepares its frame, then blits it into the view's
//! rectangle (egui's `custom3d_wgpu` pattern). A frame that asks for the
//! image the view already holds (the same mesh, camera and size: a hover,
//! a frame egui adds after each input, an edit elsewhere on the page) only
//! blits it.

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
    views: HashMap<&'static str, View>,
}

/// One 3D view's renderer, and what the image it holds shows.
struct View {
    renderer: SceneRenderer,
    drawn: Option<Drawn>,
}

/// What a view's last rendered image shows: its mesh, from which camera,
/// at which size (physical pixels, as rendered).
#[derive(Debug, Clone)]
struct Drawn {
    mesh: Arc<Mesh>,
    camera: OrbitCamera,
    size: [u32; 2],
}

impl Drawn {
    /// Whether this image is the one `mesh` seen by `camera` at `size`
    /// gives. Compared by value: the views build their mesh anew every
    /// frame, and comparing a few thousand vertices costs microseconds
    /// where rendering them costs milliseconds on a software rasteriser.
    fn shows(&self, mesh: &Arc<Mesh>, camera: &OrbitCamera, size: [u32; 2]) -> bool {
        self.size == size && self.camera == *camera && (Arc::ptr_eq(&self.mesh, mesh) || self.mesh == *mesh)
    }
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
    /// A drag goes on (a slider, the orbit): on a software rasteriser the
    /// view is drawn at half its resolution until the pointer is released
    /// ([`drawn_size`]).
    pub coarse: bool,
}

/// The size the offscreen image is rendered at: `size`, or half of it while
/// `coarse` on a software rasteriser (one sample), where filling the
/// translucent cones' pixels is most of a frame (docs/BENCHMARKS.md,
/// 2026-12-24): a drag keeps following the pointer, and its release draws
/// the view sharp again. The blit stretches the image over the view.
pub fn drawn_size(size: [u32; 2], coarse: bool, samples: u32) -> [u32; 2] {
    if coarse && samples == 1 {
        size.map(|n| n.div_ceil(2).max(1))
    } else {
        size
    }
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
        let view = r.views.entry(self.view).or_insert_with(|| View {
            renderer: SceneRenderer::with_samples(device, format, BACKGROUND, samples),
            drawn: None,
        });
        let size = drawn_size(self.size, self.coarse, samples);
        if !(view.drawn.as_ref()).is_some_and(|d| d.shows(&self.mesh, &self.camera, size)) {
            (view.renderer).render(device, queue, encoder, &self.mesh, &self.camera, size);
            view.drawn = Some(Drawn {
                mesh: Arc::clone(&self.mesh),
                camera: self.camera,
                size,
            });
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(v) = resources.get::<Renderers>().and_then(|r| r.views.get(self.view)) {
            v.renderer.blit(pass);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Drawn, Mesh, OrbitCamera, drawn_size};
    use glam::Vec3;
    use std::sync::Arc;

    /// The held image is reused only for the same mesh (by value, not only
    /// the same allocation), the same camera and the same size.
    #[test]
    fn an_image_is_reused_only_for_the_same_mesh_camera_and_size() {
        let mut mesh = Mesh::default();
        mesh.line(Vec3::ZERO, Vec3::X, [0.0, 0.0, 0.0, 1.0]);
        let mesh = Arc::new(mesh);
        let camera = OrbitCamera::default();
        let drawn = Drawn {
            mesh: Arc::clone(&mesh),
            camera,
            size: [800, 600],
        };
        assert!(drawn.shows(&mesh, &camera, [800, 600]));
        // Built anew with the same content: the same picture.
        assert!(drawn.shows(&Arc::new((*mesh).clone()), &camera, [800, 600]));
        let mut other = (*mesh).clone();
        other.line(Vec3::ZERO, Vec3::Y, [0.0, 0.0, 0.0, 1.0]);
        assert!(!drawn.shows(&Arc::new(other), &camera, [800, 600]));
        let mut turned = camera;
        turned.orbit(5.0, 0.0);
        assert!(!drawn.shows(&mesh, &turned, [800, 600]));
        assert!(!drawn.shows(&mesh, &camera, [400, 300]));
    }

    /// Half the pixels each way only while a drag goes on, and only on a
    /// software rasteriser (one sample); never an empty image.
    #[test]
    fn a_drag_draws_coarse_on_a_software_rasteriser_only() {
        assert_eq!(drawn_size([801, 600], true, 1), [401, 300]);
        assert_eq!(drawn_size([801, 600], false, 1), [801, 600]);
        assert_eq!(drawn_size([801, 600], true, 4), [801, 600]);
        assert_eq!(drawn_size([1, 1], true, 1), [1, 1]);
    }
}
