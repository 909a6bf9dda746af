//! Rendering without a window: a texture to draw into, read back ([`super::readback`]) as an
//! [`image::RgbaImage`] (then PNG). It refuses to hand back a picture of one colour: a blank
//! image means something drew nothing.

use super::frame::FrameDesc;
use super::gpu::{Gpu, RenderError};
use super::readback::read_texture;
use super::renderer::{RenderTarget, Renderer};

/// The texture's format (bytes as a PNG stores them), the view egui draws into.
pub const TEXTURE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// The sRGB view of [`TEXTURE_FORMAT`] the 3-D pass draws into. Where the adapter cannot view
/// a texture in another format (GL), the texture itself has this format and egui draws into
/// it too (blending in linear space, a slightly different look).
pub const SCENE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// The formats of the (scene, overlay) views on `gpu`'s adapter.
pub fn view_formats(gpu: &Gpu) -> (wgpu::TextureFormat, wgpu::TextureFormat) {
    let flags = gpu.adapter.get_downlevel_capabilities().flags;
    if flags.contains(wgpu::DownlevelFlags::VIEW_FORMATS) {
        (SCENE_FORMAT, TEXTURE_FORMAT)
    } else {
        (SCENE_FORMAT, SCENE_FORMAT)
    }
}

/// An offscreen target.
pub struct Offscreen {
    texture: wgpu::Texture,
    scene_view: wgpu::TextureView,
    overlay_view: wgpu::TextureView,
    size: [u32; 2],
}

impl Offscreen {
    /// A `width × height` target (each between 1 and the device's texture limit).
    pub fn new(gpu: &Gpu, width: u32, height: u32) -> Result<Self, RenderError> {
        Self::with_usage(gpu, width, height, wgpu::TextureUsages::empty())
    }

    /// A target that can also be sampled ([`Offscreen::texture_view`]): the viewer shows it
    /// in its egui window as an image.
    pub fn sampled(gpu: &Gpu, width: u32, height: u32) -> Result<Self, RenderError> {
        Self::with_usage(gpu, width, height, wgpu::TextureUsages::TEXTURE_BINDING)
    }

    fn with_usage(
        gpu: &Gpu,
        width: u32,
        height: u32,
        extra_usage: wgpu::TextureUsages,
    ) -> Result<Self, RenderError> {
        let max = gpu.device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::Size {
                width,
                height,
                reason: format!("each side must be between 1 and {max} pixels on this adapter"),
            });
        }
        let (scene_format, overlay_format) = view_formats(gpu);
        let extra_views: &[wgpu::TextureFormat] = if scene_format == overlay_format {
            &[]
        } else {
            &[SCENE_FORMAT]
        };
        gpu.checked(|| {
            let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("offscreen"),
                size: wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: overlay_format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::COPY_SRC
                    | extra_usage,
                view_formats: extra_views,
            });
            let view = |format| {
                texture.create_view(&wgpu::TextureViewDescriptor {
                    format: Some(format),
                    ..Default::default()
                })
            };
            Ok(Self {
                scene_view: view(scene_format),
                overlay_view: view(overlay_format),
                texture,
                size: [width, height],
            })
        })
    }

    /// The target to render into.
    pub fn target(&self) -> RenderTarget<'_> {
        RenderTarget {
            scene_view: &self.scene_view,
            overlay_view: &self.overlay_view,
            size: self.size,
        }
    }

    /// The size in pixels.
    pub fn size(&self) -> [u32; 2] {
        self.size
    }

    /// The non-sRGB view of the texture (`Rgba8Unorm` where the adapter can view a texture in
    /// another format), which egui samples as an image of bytes.
    pub fn texture_view(&self) -> &wgpu::TextureView {
        &self.overlay_view
    }

    /// Copies the texture back (rows padded to 256 bytes on the GPU, unpadded here).
    pub fn read(&self, gpu: &Gpu) -> Result<image::RgbaImage, RenderError> {
        read_texture(gpu, &self.texture)
    }
}

/// True when every pixel of `image` is the same.
pub fn is_uniform(image: &image::RgbaImage) -> bool {
    let mut pixels = image.pixels();
    match pixels.next() {
        Some(first) => pixels.all(|p| p == first),
        None => true,
    }
}

/// A renderer and an adapter for making pictures without a window.
pub struct Headless {
    /// The adapter and device.
    pub gpu: Gpu,
    /// The renderer (keeps the tree's buffer and uploaded geometries between frames).
    pub renderer: Renderer,
}

impl Headless {
    /// Picks an adapter (see [`Gpu::headless`]) and makes the renderer.
    pub fn new() -> Result<Self, RenderError> {
        let gpu = Gpu::headless()?;
        let (scene_format, overlay_format) = view_formats(&gpu);
        let renderer = Renderer::new(&gpu, scene_format, overlay_format)?;
        Ok(Self { gpu, renderer })
    }

    /// Renders `frame` at `width × height` and reads it back; a picture of one colour is an
    /// error ([`RenderError::Blank`]).
    pub fn render(
        &mut self,
        frame: &FrameDesc<'_>,
        width: u32,
        height: u32,
    ) -> Result<image::RgbaImage, RenderError> {
        let target = Offscreen::new(&self.gpu, width, height)?;
        let renderer = &mut self.renderer;
        self.gpu.checked(|| {
            renderer.render(frame, &target.target());
            Ok(())
        })?;
        let image = target.read(&self.gpu)?;
        if is_uniform(&image) {
            return Err(RenderError::Blank);
        }
        Ok(image)
    }
}
