//! [`SceneRenderer`]: draws a [`Mesh`] seen by a camera into its own
//! offscreen colour + depth targets (4× MSAA), then blits the result into
//! whatever pass it is given. Rendering offscreen gives the 3D view a depth
//! buffer whatever egui's pass has, and lets tests and the benchmark use the
//! very same code without a window.
//!
//! Draw order: opaque triangles and lines with depth writes (the triangles
//! pushed back a little, so that a line drawn on a surface wins against
//! it), then the hidden parts of the mesh's x-ray triangles at a third of
//! their strength (depth test "farther than what is drawn": the probe's
//! rod inside a solid cone), then the translucent triangles sorted back to
//! front every frame (depth test on, depth write off), so overlapping cone
//! surfaces blend correctly from any viewpoint.

use super::OrbitCamera;
use super::mesh::{Mesh, Vertex};
use eframe::egui_wgpu::wgpu;
use glam::Vec3;
use wgpu::util::DeviceExt as _;

/// Offscreen colour format (gamma-encoded values, blended as egui does).
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Default multisampling: smooth edges on the thin lines and cone rims.
pub const DEFAULT_SAMPLES: u32 = 4;
/// How strongly a hidden x-ray triangle shows through (0–1).
const XRAY_STRENGTH: f64 = 0.3;

#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Uniforms {
    view_proj: [[f32; 4]; 4],
    light: [f32; 4],
}

struct Targets {
    size: [u32; 2],
    /// Multisampled colour, resolved into `resolved`; `None` without MSAA.
    msaa: Option<wgpu::TextureView>,
    resolved: wgpu::Texture,
    resolved_view: wgpu::TextureView,
    depth: wgpu::TextureView,
    blit_group: wgpu::BindGroup,
}

/// One 3D view's GPU state.
pub struct SceneRenderer {
    opaque: wgpu::RenderPipeline,
    lines: wgpu::RenderPipeline,
    translucent: wgpu::RenderPipeline,
    hidden: wgpu::RenderPipeline,
    blit: wgpu::RenderPipeline,
    blit_layout: wgpu::BindGroupLayout,
    uniforms: wgpu::Buffer,
    uniform_group: wgpu::BindGroup,
    vertices: Option<wgpu::Buffer>,
    indices: Option<wgpu::Buffer>,
    /// Index ranges: opaque triangles, lines, hidden x-ray triangles,
    /// translucent triangles.
    ranges: [std::ops::Range<u32>; 4],
    targets: Option<Targets>,
    /// Scratch for the per-frame depth sort.
    order: Vec<(f32, u32)>,
    background: wgpu::Color,
    samples: u32,
}

/// What a pipeline draws, which decides its depth test and blending.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Pass {
    /// Opaque triangles: depth writes, pushed back behind lines on them.
    Solid,
    /// Lines: depth writes.
    Lines,
    /// X-ray triangles where something nearer hides them, faint.
    Hidden,
    /// Translucent triangles: depth test, no writes.
    Translucent,
}

fn pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    pass: Pass,
    samples: u32,
) -> wgpu::RenderPipeline {
    let topology = if pass == Pass::Lines {
        wgpu::PrimitiveTopology::LineList
    } else {
        wgpu::PrimitiveTopology::TriangleList
    };
    // The hidden pass mixes by the blend constant (XRAY_STRENGTH).
    let faint = wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::Constant,
        dst_factor: wgpu::BlendFactor::OneMinusConstant,
        operation: wgpu::BlendOperation::Add,
    };
    let blend = if pass == Pass::Hidden {
        wgpu::BlendState {
            color: faint,
            alpha: faint,
        }
    } else {
        wgpu::BlendState::ALPHA_BLENDING
    };
    let bias = if pass == Pass::Solid {
        wgpu::DepthBiasState {
            constant: 2,
            slope_scale: 1.0,
            clamp: 0.0,
        }
    } else {
        wgpu::DepthBiasState::default()
    };
    let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("motioncone scene"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_main"),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &attributes,
            })],
            compilation_options: wgpu::PipelineCompilationOptions::default(),
        },
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some("fs_main"),
            targets: &[Some(wgpu::ColorTargetState {
                format: COLOR_FORMAT,
                blend: Some(blend),
                write_mask: wgpu::ColorWrites::ALL,
            })],
            compilation_options: wgpu::PipelineCompilationOptions::default(),
        }),
        primitive: wgpu::PrimitiveState {
            topology,
            cull_mode: None,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(matches!(pass, Pass::Solid | Pass::Lines)),
            depth_compare: Some(if pass == Pass::Hidden {
                wgpu::CompareFunction::Greater
            } else {
                wgpu::CompareFunction::LessEqual
            }),
            stencil: wgpu::StencilState::default(),
            bias,
        }),
        multisample: wgpu::MultisampleState {
            count: samples,
            ..Default::default()
        },
        multiview_mask: None,
        cache: None,
    })
}

impl SceneRenderer {
    /// Pipelines for blitting into a pass whose colour target is
    /// `target_format`, with [`DEFAULT_SAMPLES`] multisampling.
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat, background: [f32; 4]) -> Self {
        Self::with_samples(device, target_format, background, DEFAULT_SAMPLES)
    }

    /// As [`SceneRenderer::new`] with `samples` per pixel (1: no MSAA).
    pub fn with_samples(
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        background: [f32; 4],
        samples: u32,
    ) -> Self {
        let module = device.create_shader_module(wgpu::include_wgsl!("scene.wgsl"));
        let uniform_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("motioncone uniforms"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("motioncone scene"),
            bind_group_layouts: &[Some(&uniform_layout)],
            immediate_size: 0,
        });
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("motioncone uniforms"),
            size: size_of::<Uniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let uniform_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("motioncone uniforms"),
            layout: &uniform_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });

        let blit_module = device.create_shader_module(wgpu::include_wgsl!("blit.wgsl"));
        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("motioncone blit"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            }],
        });
        let blit_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("motioncone blit"),
            bind_group_layouts: &[Some(&blit_layout)],
            immediate_size: 0,
        });
        let blit = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("motioncone blit"),
            layout: Some(&blit_pipeline_layout),
            vertex: wgpu::VertexState {
                module: &blit_module,
                entry_point: Some("vs_blit"),
                buffers: &[],
                compilation_options: wgpu::PipelineCompilationOptions::default(),
            },
            fragment: Some(wgpu::FragmentState {
                module: &blit_module,
                entry_point: Some(if target_format.is_srgb() {
                    "fs_blit_srgb"
                } else {
                    "fs_blit"
                }),
                targets: &[Some(target_format.into())],
                compilation_options: wgpu::PipelineCompilationOptions::default(),
            }),
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            multiview_mask: None,
            cache: None,
        });

        let [r, g, b, a] = background.map(f64::from);
        let make = |pass| pipeline(device, &layout, &module, pass, samples);
        Self {
            opaque: make(Pass::Solid),
            lines: make(Pass::Lines),
            hidden: make(Pass::Hidden),
            translucent: make(Pass::Translucent),
            blit,
            blit_layout,
            uniforms,
            uniform_group,
            vertices: None,
            indices: None,
            ranges: [0..0, 0..0, 0..0, 0..0],
            targets: None,
            order: Vec::new(),
            background: wgpu::Color { r, g, b, a },
            samples,
        }
    }

    fn ensure_targets(&mut self, device: &wgpu::Device, size: [u32; 2]) {
        let size = [size[0].max(1), size[1].max(1)];
        if self.targets.as_ref().is_some_and(|t| t.size == size) {
            return;
        }
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let texture = |label, samples, format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: extent,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let attach = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let msaa = (self.samples > 1).then(|| {
            texture("motioncone msaa", self.samples, COLOR_FORMAT, attach)
                .create_view(&wgpu::TextureViewDescriptor::default())
        });
        let resolved = texture(
            "motioncone colour",
            1,
            COLOR_FORMAT,
            attach | wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_SRC,
        );
        let depth = texture("motioncone depth", self.samples, DEPTH_FORMAT, attach);
        let resolved_view = resolved.create_view(&wgpu::TextureViewDescriptor::default());
        let blit_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("motioncone blit"),
            layout: &self.blit_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(&resolved_view),
            }],
        });
        self.targets = Some(Targets {
            size,
            msaa,
            depth: depth.create_view(&wgpu::TextureViewDescriptor::default()),
            resolved,
            resolved_view,
            blit_group,
        });
    }

    /// Upload `mesh` with its translucent triangles sorted far to near as seen
    /// from `eye`.
    fn upload(&mut self, device: &wgpu::Device, mesh: &Mesh, eye: Vec3) {
        let depth = |t: &[u32; 3]| {
            let c = t
                .iter()
                .map(|&i| Vec3::from(mesh.vertices[i as usize].pos))
                .sum::<Vec3>()
                / 3.0;
            c.distance_squared(eye)
        };
        self.order.clear();
        self.order.extend(
            mesh.translucent
                .iter()
                .enumerate()
                .map(|(i, t)| (depth(t), i as u32)),
        );
        self.order.sort_unstable_by(|a, b| b.0.total_cmp(&a.0));

        let mut indices: Vec<u32> =
            Vec::with_capacity(3 * (mesh.triangle_count() + mesh.xray.len()) + 2 * mesh.lines.len());
        indices.extend(mesh.opaque.iter().flatten());
        let n_opaque = indices.len() as u32;
        indices.extend(mesh.lines.iter().flatten());
        let n_lines = indices.len() as u32;
        indices.extend(mesh.xray.iter().flatten());
        let n_xray = indices.len() as u32;
        indices.extend(self.order.iter().flat_map(|&(_, i)| mesh.translucent[i as usize]));
        let n_all = indices.len() as u32;
        self.ranges = [0..n_opaque, n_opaque..n_lines, n_lines..n_xray, n_xray..n_all];

        // A few thousand vertices: re-creating the buffers each frame costs
        // less than tracking what changed.
        self.vertices = (!mesh.vertices.is_empty()).then(|| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("motioncone vertices"),
                contents: bytemuck::cast_slice(&mesh.vertices),
                usage: wgpu::BufferUsages::VERTEX,
            })
        });
        self.indices = (!indices.is_empty()).then(|| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("motioncone indices"),
                contents: bytemuck::cast_slice(&indices),
                usage: wgpu::BufferUsages::INDEX,
            })
        });
    }

    /// Render `mesh` seen by `camera` into the offscreen target of `size`
    /// pixels, recording into `encoder`.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        mesh: &Mesh,
        camera: &OrbitCamera,
        size: [u32; 2],
    ) {
        let view_proj = camera.view_proj(size[0] as f32 / size[1].max(1) as f32);
        let eye = camera.eye();
        self.ensure_targets(device, size);
        self.upload(device, mesh, eye);
        let light = (eye.normalize_or_zero() + Vec3::Y * 0.6).normalize_or_zero();
        let u = Uniforms {
            view_proj: view_proj.to_cols_array_2d(),
            light: [light.x, light.y, light.z, 0.0],
        };
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&u));
        let Some(t) = &self.targets else { return };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("motioncone scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: t.msaa.as_ref().unwrap_or(&t.resolved_view),
                resolve_target: t.msaa.as_ref().map(|_| &t.resolved_view),
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(self.background),
                    // The multisampled image is only needed for its resolve.
                    store: if t.msaa.is_some() {
                        wgpu::StoreOp::Discard
                    } else {
                        wgpu::StoreOp::Store
                    },
                },
                depth_slice: None,
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &t.depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            occlusion_query_set: None,
            timestamp_writes: None,
            multiview_mask: None,
        });
        let (Some(vb), Some(ib)) = (&self.vertices, &self.indices) else {
            return;
        };
        pass.set_bind_group(0, &self.uniform_group, &[]);
        pass.set_vertex_buffer(0, vb.slice(..));
        pass.set_index_buffer(ib.slice(..), wgpu::IndexFormat::Uint32);
        pass.set_blend_constant(wgpu::Color {
            r: XRAY_STRENGTH,
            g: XRAY_STRENGTH,
            b: XRAY_STRENGTH,
            a: XRAY_STRENGTH,
        });
        for (pipeline, range) in [&self.opaque, &self.lines, &self.hidden, &self.translucent]
            .into_iter()
            .zip(self.ranges.clone())
        {
            if !range.is_empty() {
                pass.set_pipeline(pipeline);
                pass.draw_indexed(range, 0, 0..1);
            }
        }
    }

    /// Draw the last rendered image into `pass` (its viewport set to the view).
    pub fn blit(&self, pass: &mut wgpu::RenderPass<'_>) {
        if let Some(t) = &self.targets {
            pass.set_pipeline(&self.blit);
            pass.set_bind_group(0, &t.blit_group, &[]);
            pass.draw(0..3, 0..1);
        }
    }

    /// The last rendered image (for readback in tests, benchmarks and PNG
    /// export).
    pub fn color_texture(&self) -> Option<&wgpu::Texture> {
        self.targets.as_ref().map(|t| &t.resolved)
    }
}
