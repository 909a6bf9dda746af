//! Screenshots of the whole window: which file (one asked for with the side panel's button,
//! named by the time; the `--screenshot` path on the last of `--frames`), the texture of the
//! surface's format and size that the frame is painted into once more, and its read-back into
//! a PNG (waited for on the desktop; in the browser, polled at the next frames and then
//! downloaded). A failed screenshot is a note in the side panel, except on the last frame of
//! a smoke test, where it fails the window.

use super::{WindowError, WindowOptions};
use crate::render::Gpu;
use crate::render::readback::Readback;
use std::path::PathBuf;

/// The file this frame's screenshot goes to, if one is due: `asked` from the side panel, or
/// the options' screenshot on the `last_frame`.
pub(super) fn due(asked: bool, last_frame: bool, options: &WindowOptions) -> Option<PathBuf> {
    if last_frame && let Some(p) = &options.screenshot {
        return Some(p.clone());
    }
    asked.then(|| {
        PathBuf::from(format!(
            "flycrane-{}.png",
            web_time::SystemTime::now()
                .duration_since(web_time::UNIX_EPOCH)
                .map_or(0, |d| d.as_secs())
        ))
    })
}

/// A texture of the surface's `format` and `size` to paint the screenshot into.
pub(super) fn texture(gpu: &Gpu, format: wgpu::TextureFormat, size: [u32; 2]) -> wgpu::Texture {
    gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("screenshot"),
        size: wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    })
}

/// A screenshot on its way back from the GPU, to be written to `path` once it is.
pub(super) struct Pending {
    path: PathBuf,
    readback: Readback,
    /// Taken on the last frame of a smoke test: a failure fails the window.
    last_frame: bool,
}

impl Pending {
    /// Reads `texture` (painted for the screenshot) back, for `path`.
    pub(super) fn start(
        gpu: &Gpu,
        texture: &wgpu::Texture,
        path: PathBuf,
        last_frame: bool,
    ) -> Result<Self, WindowError> {
        let readback = Readback::start(gpu, texture).map_err(|e| WindowError::Screenshot {
            path: path.clone(),
            message: e.to_string(),
        })?;
        Ok(Self {
            path,
            readback,
            last_frame,
        })
    }

    /// The side panel's note once the picture is back and written (a download in the
    /// browser); `None` while it is on its way (on the browser's WebGPU; elsewhere it is
    /// waited for). On the last frame of a smoke test a failure is the window's error
    /// instead.
    pub(super) fn poll(&self, gpu: &Gpu) -> Option<Result<String, WindowError>> {
        let image = self.readback.poll(gpu)?;
        let written = image.map_err(|e| e.to_string()).and_then(|image| {
            let mut png = std::io::Cursor::new(Vec::new());
            image
                .write_to(&mut png, image::ImageFormat::Png)
                .map_err(|e| e.to_string())?;
            crate::app::deliver::deliver(&self.path, png.get_ref(), "image/png")
                .map_err(|e| e.to_string())
        });
        Some(written.or_else(|message| {
            let e = WindowError::Screenshot {
                path: self.path.clone(),
                message,
            };
            if self.last_frame {
                Err(e)
            } else {
                Ok(e.to_string())
            }
        }))
    }
}
