//! The renderer: draws a [`FrameDesc`] into a [`RenderTarget`] (an offscreen texture here, the
//! window's surface in the viewer). The 3-D picture has depth and MSAA 4×: opaque meshes, the
//! tree in one call (two with its outline), the other lines, translucent meshes back to front.
//! With MSAA the first two live in the kept [`super::tree_layer`] (only new edges drawn onto
//! it), copied into the frame's targets before the rest is drawn over them; without, one pass
//! draws all. The picture is resolved into the target's sRGB view, then the egui overlay is
//! drawn over it into the target's non-sRGB view. It owns
//! the per-frame uniforms, the MSAA and depth targets (remade when the size changes) and the
//! pipelines of [`super::meshes`], [`super::lines`] and [`super::overlay`].

use super::frame::{FrameDesc, LineSegment};
use super::gpu::{Gpu, RenderError};
use super::lines::{Lines, TreeBuffer};
use super::meshes::Meshes;
use super::overlay::OverlayRenderer;
use super::tree_layer::{LayerKey, LayerStats, LayerWork, TreeLayer};
use bytemuck::{Pod, Zeroable};

pub use super::gpu::DEPTH_FORMAT;
/// MSAA samples, where the adapter supports them (else 1).
pub const MSAA_SAMPLES: u32 = 4;
/// Lines are pulled towards the eye by this much clip-space depth (times w), so a line on a
/// surface (the grid on the ground, a cable at its attachment) wins the depth test.
const LINE_DEPTH_BIAS: f32 = 2e-5;

/// The per-frame uniforms (`Globals` in the shaders).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct Globals {
    clip_from_world: [[f32; 4]; 4],
    eye: [f32; 4],
    light_towards: [f32; 4],
    viewport_and_tree_range: [f32; 4],
    tree_width_and_bias: [f32; 4],
    tree_outline_color: [f32; 4],
}

/// Where a frame goes: the same texture seen twice, as sRGB (the 3-D pass writes linear
/// colour into it) and as plain bytes (egui blends in gamma space).
#[derive(Clone, Copy, Debug)]
pub struct RenderTarget<'a> {
    /// The sRGB view of the target ([`Renderer::scene_format`]).
    pub scene_view: &'a wgpu::TextureView,
    /// The non-sRGB view of the same texture ([`Renderer::overlay_format`]).
    pub overlay_view: &'a wgpu::TextureView,
    /// Its size in pixels.
    pub size: [u32; 2],
}

struct Targets {
    size: [u32; 2],
    msaa: Option<(wgpu::Texture, wgpu::TextureView)>,
    depth: (wgpu::Texture, wgpu::TextureView),
    /// The tree's kept layer (with MSAA only: the frame's own colour target is then the
    /// renderer's, so the layer can be copied into it).
    layer: Option<TreeLayer>,
}

/// Draws frames.
pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    scene_format: wgpu::TextureFormat,
    overlay_format: wgpu::TextureFormat,
    samples: u32,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    meshes: Meshes,
    lines: Lines,
    overlay: OverlayRenderer,
    targets: Option<Targets>,
    /// With the camera moving, draw at most this many of the tree's newest segments.
    level_of_detail: Option<u64>,
    /// The last frame's camera and size (to tell a moving camera).
    last_view: Option<(crate::Camera, [u32; 2])>,
}

impl Renderer {
    /// A renderer for targets whose 3-D view has `scene_format` (sRGB) and whose overlay view
    /// has `overlay_format`.
    pub fn new(
        gpu: &Gpu,
        scene_format: wgpu::TextureFormat,
        overlay_format: wgpu::TextureFormat,
    ) -> Result<Self, RenderError> {
        let supports = |f: wgpu::TextureFormat| {
            gpu.adapter
                .get_texture_format_features(f)
                .flags
                .sample_count_supported(MSAA_SAMPLES)
        };
        // WebGL2 multisamples only renderbuffers, which cannot be copied: the kept tree
        // layer copies its targets, so WebGL2 draws without MSAA (WebGPU with).
        let webgl = cfg!(target_arch = "wasm32") && !gpu.is_browser_webgpu();
        let samples = if !webgl && supports(scene_format) && supports(DEPTH_FORMAT) {
            MSAA_SAMPLES
        } else {
            1
        };
        gpu.checked(|| {
            let device = &gpu.device;
            let globals = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("globals"),
                size: std::mem::size_of::<Globals>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let bind_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("globals"),
                entries: &[wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                }],
            });
            let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("globals"),
                layout: &bind_layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: globals.as_entire_binding(),
                }],
            });
            let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("scene"),
                bind_group_layouts: &[Some(&bind_layout)],
                immediate_size: 0,
            });
            Ok(Self {
                device: device.clone(),
                queue: gpu.queue.clone(),
                scene_format,
                overlay_format,
                samples,
                globals,
                bind_group,
                meshes: Meshes::new(device, &layout, scene_format, samples),
                lines: Lines::new(device, &layout, scene_format, samples),
                overlay: OverlayRenderer::new(device, overlay_format),
                targets: None,
                level_of_detail: None,
                last_view: None,
            })
        })
    }

    /// The format of the 3-D pass's target view.
    pub fn scene_format(&self) -> wgpu::TextureFormat {
        self.scene_format
    }

    /// The format of the overlay's target view.
    pub fn overlay_format(&self) -> wgpu::TextureFormat {
        self.overlay_format
    }

    /// MSAA samples used (4, or 1 where the adapter cannot).
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// The tree's GPU buffer (its length, capacity and write count).
    pub fn tree_buffer(&self) -> &TreeBuffer {
        &self.lines.tree
    }

    /// Forgets the tree held on the GPU, so that the next frame uploads its tree in full
    /// whatever its id: for drawing unrelated frames one after the other (a comparison of
    /// two plans), whose trees may share an id.
    pub fn forget_tree(&mut self) {
        self.lines.tree.clear();
    }

    /// While the camera moves, draw only the newest `budget` segments of the tree (`None`,
    /// the default: always all of them); the first frame with the camera still draws all.
    pub fn set_level_of_detail(&mut self, budget: Option<u64>) {
        self.level_of_detail = budget;
    }

    /// How often the tree's layer was drawn whole, appended to or reused (zero without
    /// MSAA, which draws every frame whole).
    pub fn layer_stats(&self) -> LayerStats {
        self.targets
            .as_ref()
            .and_then(|t| t.layer.as_ref())
            .map_or_else(LayerStats::default, TreeLayer::stats)
    }

    /// Geometries held on the GPU.
    pub fn cached_geometries(&self) -> usize {
        self.meshes.cached_geometries()
    }

    fn ensure_targets(&mut self, size: [u32; 2]) {
        if self.targets.as_ref().is_none_or(|t| t.size != size) {
            let extent = wgpu::Extent3d {
                width: size[0],
                height: size[1],
                depth_or_array_layers: 1,
            };
            let texture = |label, format, copy| {
                self.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: self.samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT | copy,
                    view_formats: &[],
                })
            };
            let with_view = |t: wgpu::Texture| {
                let v = t.create_view(&Default::default());
                (t, v)
            };
            let (src, dst) = (wgpu::TextureUsages::COPY_SRC, wgpu::TextureUsages::COPY_DST);
            let msaa = self.samples > 1;
            self.targets = Some(Targets {
                size,
                msaa: msaa.then(|| with_view(texture("msaa colour", self.scene_format, dst))),
                depth: with_view(texture("depth", DEPTH_FORMAT, dst)),
                layer: msaa.then(|| {
                    TreeLayer::new(
                        texture("tree layer colour", self.scene_format, src),
                        texture("tree layer depth", DEPTH_FORMAT, src),
                    )
                }),
            });
        }
    }

    /// Draws `frame` into `target` and submits the work.
    pub fn render(&mut self, frame: &FrameDesc<'_>, target: &RenderTarget<'_>) {
        let [w, h] = target.size;
        let aspect = w as f32 / h.max(1) as f32;
        let (low, high) = frame.tree.value_range;
        let globals = Globals {
            clip_from_world: frame.camera.clip_from_world(aspect).to_cols_array_2d(),
            eye: frame.camera.eye().extend(1.0).to_array(),
            light_towards: frame
                .light_towards
                .normalize_or(glam::Vec3::Z)
                .extend(0.0)
                .to_array(),
            viewport_and_tree_range: [w as f32, h as f32, low, high],
            tree_width_and_bias: [
                frame.tree.width_px,
                LINE_DEPTH_BIAS,
                frame.tree_outline.map_or(0.0, |o| o.width_px),
                frame.tree.alpha.clamp(0.0, 1.0),
            ],
            tree_outline_color: frame.tree_outline.map_or([0.0; 4], |o| o.color),
        };
        self.queue
            .write_buffer(&self.globals, 0, bytemuck::bytes_of(&globals));
        self.meshes
            .prepare(&self.device, &self.queue, &frame.meshes, frame.camera.eye());
        let batches: Vec<(&[LineSegment], bool)> = frame
            .lines
            .iter()
            .map(|b| (b.segments.as_slice(), b.writes_depth))
            .collect();
        self.lines
            .prepare(&self.device, &self.queue, &batches, &frame.tree);

        self.ensure_targets(target.size);
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            });
        let clear = wgpu::Color {
            r: f64::from(frame.background[0]),
            g: f64::from(frame.background[1]),
            b: f64::from(frame.background[2]),
            a: f64::from(frame.background[3]),
        };
        let outline = frame.tree_outline.is_some();
        let view = (frame.camera, target.size);
        let moving = self.last_view.is_some_and(|v| v != view);
        self.last_view = Some(view);
        if let Some(targets) = self.targets.as_mut() {
            match (&targets.msaa, targets.layer.as_mut()) {
                (Some(msaa), Some(layer)) => {
                    let key = LayerKey::of(frame, target.size);
                    let (generation, len) = (self.lines.tree.generation(), self.lines.tree.len());
                    let work = layer.work(key, generation, len, outline);
                    let reduced = match (work, self.level_of_detail) {
                        (LayerWork::Whole, Some(budget)) if moving && len > budget => {
                            Some(len - budget)
                        }
                        _ => None,
                    };
                    // How the layer's pass starts, and the first segment it draws.
                    let layer_pass = match work {
                        LayerWork::Whole => Some((
                            wgpu::LoadOp::Clear(clear),
                            wgpu::LoadOp::Clear(1.0),
                            reduced.unwrap_or(0),
                        )),
                        LayerWork::Append(from) => {
                            Some((wgpu::LoadOp::Load, wgpu::LoadOp::Load, from))
                        }
                        LayerWork::None => None,
                    };
                    if let Some((load, depth_load, first)) = layer_pass {
                        let mut pass = scene_pass(
                            &mut encoder,
                            "tree layer",
                            (&layer.color, None, load),
                            (&layer.depth, depth_load, wgpu::StoreOp::Store),
                        );
                        pass.set_bind_group(0, &self.bind_group, &[]);
                        if work == LayerWork::Whole {
                            self.meshes.draw_opaque(&mut pass);
                        }
                        self.lines.draw_tree_from(&mut pass, outline, first);
                    }
                    if reduced.is_some() {
                        layer.drawn_reduced();
                    } else {
                        layer.drawn(work, key, generation, len);
                    }
                    layer.copy_into(&mut encoder, &msaa.0, &targets.depth.0);
                    let mut pass = scene_pass(
                        &mut encoder,
                        "scene over the tree layer",
                        (&msaa.1, Some(target.scene_view), wgpu::LoadOp::Load),
                        (&targets.depth.1, wgpu::LoadOp::Load, wgpu::StoreOp::Discard),
                    );
                    pass.set_bind_group(0, &self.bind_group, &[]);
                    self.lines.draw_batches(&mut pass);
                    self.meshes.draw_translucent(&mut pass);
                }
                (msaa, _) => {
                    let (view, resolve) = match msaa {
                        Some((_, v)) => (v, Some(target.scene_view)),
                        None => (target.scene_view, None),
                    };
                    let mut pass = scene_pass(
                        &mut encoder,
                        "scene",
                        (view, resolve, wgpu::LoadOp::Clear(clear)),
                        (
                            &targets.depth.1,
                            wgpu::LoadOp::Clear(1.0),
                            wgpu::StoreOp::Discard,
                        ),
                    );
                    pass.set_bind_group(0, &self.bind_group, &[]);
                    self.meshes.draw_opaque(&mut pass);
                    self.lines.draw_tree(&mut pass, outline);
                    self.lines.draw_batches(&mut pass);
                    self.meshes.draw_translucent(&mut pass);
                }
            }
        }
        if let Some(overlay) = &frame.overlay {
            self.overlay.render(
                &self.device,
                &self.queue,
                &mut encoder,
                target.overlay_view,
                target.size,
                overlay,
            );
        }
        self.queue.submit([encoder.finish()]);
    }
}

/// A 3-D render pass: `color` (its view, where it resolves to, how it starts) and `depth`
/// (its view, how it starts, whether it is kept).
fn scene_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    label: &'static str,
    (view, resolve, load): (
        &'e wgpu::TextureView,
        Option<&'e wgpu::TextureView>,
        wgpu::LoadOp<wgpu::Color>,
    ),
    (depth, depth_load, depth_store): (&'e wgpu::TextureView, wgpu::LoadOp<f32>, wgpu::StoreOp),
) -> wgpu::RenderPass<'e> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: resolve,
            ops: wgpu::Operations {
                load,
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
            view: depth,
            depth_ops: Some(wgpu::Operations {
                load: depth_load,
                store: depth_store,
            }),
            stencil_ops: None,
        }),
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}
