//! Rendering without a window: a wgpu device on whatever adapter the machine
//! has (Mesa's lavapipe on CI) and readback of a texture into an image. Used
//! by the renderer's own test and the frame-time benchmark.

use eframe::egui_wgpu::wgpu;

/// A device and queue with no surface.
pub struct Headless {
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// Which adapter was chosen (e.g. "llvmpipe", Vulkan).
    pub adapter: wgpu::AdapterInfo,
}

impl Headless {
    /// The first adapter wgpu finds, preferring a software (CPU) one so that
    /// results match CI.
    pub fn new() -> Result<Self, String> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
        let mut adapters = pollster::block_on(instance.enumerate_adapters(wgpu::Backends::all()));
        adapters.sort_by_key(|a| a.get_info().device_type != wgpu::DeviceType::Cpu);
        let adapter = adapters
            .into_iter()
            .next()
            .ok_or("no wgpu adapter: install mesa-vulkan-drivers (lavapipe)")?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
            .map_err(|e| format!("cannot open the wgpu device: {e}"))?;
        Ok(Self {
            device,
            queue,
            adapter: adapter.get_info(),
        })
    }

    /// Wait for all submitted work.
    pub fn wait(&self) -> Result<(), String> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| format!("device poll failed: {e}"))
    }

    /// Copy an RGBA8 texture back to the CPU.
    pub fn read_rgba(&self, texture: &wgpu::Texture) -> Result<image::RgbaImage, String> {
        let (w, h) = (texture.width(), texture.height());
        let row = 4 * w;
        let padded = row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let buffer = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("motioncone readback"),
            size: u64::from(padded) * u64::from(h),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut encoder = self.device.create_command_encoder(&Default::default());
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: None,
                },
            },
            texture.size(),
        );
        self.queue.submit([encoder.finish()]);
        let (tx, rx) = std::sync::mpsc::channel();
        buffer
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |r| drop(tx.send(r)));
        self.wait()?;
        rx.recv()
            .map_err(|e| e.to_string())?
            .map_err(|e| format!("readback failed: {e}"))?;
        let data = buffer
            .slice(..)
            .get_mapped_range()
            .map_err(|e| format!("readback failed: {e}"))?;
        let pixels: Vec<u8> = data
            .chunks_exact(padded as usize)
            .flat_map(|r| &r[..row as usize])
            .copied()
            .collect();
        image::RgbaImage::from_raw(w, h, pixels).ok_or_else(|| "readback has the wrong size".into())
    }
}
