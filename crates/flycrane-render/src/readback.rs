//! A texture's copy back from the GPU: copied into a buffer with rows padded to 256 bytes,
//! mapped, and unpadded into an [`image::RgbaImage`]. The map completes when the device is
//! polled, except on the browser's WebGPU, where it completes only once the page's thread has
//! returned to the browser: there [`Readback::poll`] is asked again at a later frame instead
//! of waited on.

use super::gpu::{Gpu, RenderError};
use std::sync::{Arc, Mutex};

/// How the map ended, once it has.
type Mapped = Arc<Mutex<Option<Result<(), wgpu::BufferAsyncError>>>>;

/// A texture's copy on its way back.
pub struct Readback {
    buffer: wgpu::Buffer,
    size: [u32; 2],
    /// Bytes in a row of the buffer (a row of texels padded to 256).
    padded: u64,
    /// Whether the texels are BGRA (a window's surface format), to swap into RGBA.
    bgra: bool,
    mapped: Mapped,
}

/// Copies a 2-D texture of 8-bit RGBA or BGRA texels into a buffer and waits for it: the
/// texture as an RGBA image. It needs `COPY_SRC` usage.
pub fn read_texture(gpu: &Gpu, texture: &wgpu::Texture) -> Result<image::RgbaImage, RenderError> {
    Readback::start(gpu, texture)?
        .poll(gpu)
        .unwrap_or_else(|| Err(RenderError::Readback("the GPU did not map the copy".into())))
}

impl Readback {
    /// Copies `texture` (8-bit RGBA or BGRA, `COPY_SRC` usage) into a buffer and asks for
    /// the buffer's map.
    pub fn start(gpu: &Gpu, texture: &wgpu::Texture) -> Result<Self, RenderError> {
        use wgpu::TextureFormat as F;
        let bgra = match texture.format() {
            F::Rgba8Unorm | F::Rgba8UnormSrgb => false,
            F::Bgra8Unorm | F::Bgra8UnormSrgb => true,
            other => {
                return Err(RenderError::Readback(format!(
                    "cannot read back a texture of format {other:?}"
                )));
            }
        };
        let (width, height) = (texture.width(), texture.height());
        let padded = (width as u64 * 4).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT as u64);
        let buffer = gpu.checked(|| {
            let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("readback"),
                size: padded * height as u64,
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            });
            let mut encoder = gpu
                .device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("readback"),
                });
            encoder.copy_texture_to_buffer(
                texture.as_image_copy(),
                wgpu::TexelCopyBufferInfo {
                    buffer: &buffer,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(padded as u32),
                        rows_per_image: Some(height),
                    },
                },
                texture.size(),
            );
            gpu.queue.submit([encoder.finish()]);
            Ok(buffer)
        })?;
        let mapped: Mapped = Arc::default();
        let slot = Arc::clone(&mapped);
        buffer.map_async(wgpu::MapMode::Read, .., move |r| {
            if let Ok(mut slot) = slot.lock() {
                *slot = Some(r);
            }
        });
        Ok(Self {
            buffer,
            size: [width, height],
            padded,
            bgra,
            mapped,
        })
    }

    /// The picture once the copy is mapped, waited for where the device can be (everywhere
    /// but the browser's WebGPU); there `None` while it is still on its way.
    pub fn poll(&self, gpu: &Gpu) -> Option<Result<image::RgbaImage, RenderError>> {
        let how = if !gpu.is_browser_webgpu() {
            wgpu::PollType::wait_indefinitely()
        } else {
            wgpu::PollType::Poll
        };
        if let Err(e) = gpu.device.poll(how) {
            return Some(Err(RenderError::Readback(e.to_string())));
        }
        let ended = self.mapped.lock().ok()?.take()?;
        Some(
            ended
                .map_err(|e| RenderError::Readback(e.to_string()))
                .and_then(|()| self.unpadded()),
        )
    }

    /// The mapped buffer's rows, unpadded, as RGBA.
    fn unpadded(&self) -> Result<image::RgbaImage, RenderError> {
        let [width, height] = self.size;
        let row = width as usize * 4;
        let mut pixels = Vec::with_capacity(row * height as usize);
        {
            let view = self
                .buffer
                .get_mapped_range(..)
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            for r in 0..height as usize {
                let start = r * self.padded as usize;
                pixels.extend_from_slice(&view[start..start + row]);
            }
        }
        self.buffer.unmap();
        if self.bgra {
            for texel in pixels.chunks_exact_mut(4) {
                texel.swap(0, 2);
            }
        }
        image::RgbaImage::from_raw(width, height, pixels)
            .ok_or_else(|| RenderError::Readback("the pixels do not fill the image".into()))
    }
}
