//! Screenshots of the whole window: which file (one asked for with the side panel's button,
//! named by the time; the `--screenshot` path on the last of `--frames`), the texture of the
//! surface's format and size that the frame is painted into once more, and its read-back into
//! a PNG. A failed screenshot is a note in the side panel, except on the last frame of a smoke
//! test, where it fails the window.

use super::{WindowError, WindowOptions};
use crate::render::Gpu;
use crate::render::offscreen::read_texture;
use std::path::{Path, PathBuf};

/// The file this frame's screenshot goes to, if one is due: `asked` from the side panel, or
/// the options' screenshot on the `last_frame`.
pub(super) fn due(asked: bool, last_frame: bool, options: &WindowOptions) -> Option<PathBuf> {
    if last_frame && let Some(p) = &options.screenshot {
        return Some(p.clone());
    }
    asked.then(|| {
        PathBuf::from(format!(
            "flycrane-{}.png",
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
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

/// Reads `texture` back and writes it to `path` as a PNG.
pub(super) fn save(gpu: &Gpu, texture: &wgpu::Texture, path: &Path) -> Result<(), WindowError> {
    let fail = |message: String| WindowError::Screenshot {
        path: path.to_path_buf(),
        message,
    };
    let image = read_texture(gpu, texture).map_err(|e| fail(e.to_string()))?;
    image
        .save_with_format(path, image::ImageFormat::Png)
        .map_err(|e| fail(e.to_string()))
}

/// The side panel's note on a screenshot to `path`; on the `last_frame` a failure is the
/// window's error instead.
pub(super) fn note(
    written: Result<(), WindowError>,
    path: &Path,
    last_frame: bool,
) -> Result<String, WindowError> {
    match written {
        Ok(()) => Ok(format!("wrote {}", path.display())),
        Err(e) if last_frame => Err(e),
        Err(e) => Ok(e.to_string()),
    }
}
