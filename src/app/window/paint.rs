//! Everything that needs the window to draw: its wgpu surface (reconfigured on resize, HiDPI
//! through egui-winit's scale factor), egui's input and painter, and the 3-D views, each drawn
//! by its own renderer into an offscreen target (with depth and MSAA, as in headless mode)
//! that egui shows as a native texture. A frame goes: one egui pass ([`Graphics::run_ui`]),
//! the 3-D views at the size it gave them ([`Graphics::render_views`]), egui painted into the
//! surface and presented ([`Graphics::present`]).

use super::WindowError;
use super::screenshot;
use crate::app::ui::{Actions, ViewerUi};
use crate::app::viewer::Viewer;
use crate::render::offscreen::{Offscreen, view_formats};
use crate::render::overlay::paint_egui;
use crate::render::{Gpu, Renderer};
use std::path::PathBuf;
use std::sync::Arc;
use winit::event_loop::ActiveEventLoop;
use winit::window::Window;

/// Everything that needs the window.
pub(super) struct Graphics {
    pub(super) window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    gpu: Gpu,
    /// The formats the 3-D views' renderers draw in (scene, overlay).
    view_formats: (wgpu::TextureFormat, wgpu::TextureFormat),
    egui_ctx: egui::Context,
    pub(super) egui_state: egui_winit::State,
    egui_renderer: egui_wgpu::Renderer,
    /// The 3-D views: one, two in compare mode.
    views: Vec<View>,
}

/// One 3-D view: its renderer (which keeps its tree's GPU buffer), its target and the
/// target's egui texture.
struct View {
    renderer: Renderer,
    target: Option<(Offscreen, egui::TextureId)>,
}

/// A view's level of detail while the camera moves: on a software renderer (lavapipe), the
/// newest 10,000 segments of the tree (orbiting a million-node tree then takes about 220 ms a
/// frame at 1280 × 720 under Xvfb, against 180 ms with no tree to speak of); on a GPU, every
/// segment.
fn level_of_detail(gpu: &Gpu) -> Option<u64> {
    (gpu.adapter.get_info().device_type == wgpu::DeviceType::Cpu).then_some(10_000)
}

/// One egui pass, laid out and tessellated: what the UI asked for and what to paint.
pub(super) struct UiPass {
    /// The buttons and shortcuts used.
    pub(super) actions: Actions,
    /// The size the UI gave the 3-D views, pixels.
    pub(super) view_px: [u32; 2],
    /// egui asked to be repainted at once (an animation).
    pub(super) repaint_now: bool,
    primitives: Vec<egui::ClippedPrimitive>,
    screen: egui_wgpu::ScreenDescriptor,
    /// egui's textures to free once painted.
    freed: Vec<egui::TextureId>,
    /// The UI's widgets as its accessibility tree has them (in the browser; none on the
    /// desktop, which does not build that tree).
    pub(super) widgets: Vec<super::Widget>,
}

/// The window's surface configuration for `gpu`: its default at the window's size, in a
/// non-sRGB format where it offers one (egui paints in gamma space), vsynced.
fn surface_config(
    surface: &wgpu::Surface<'static>,
    gpu: &Gpu,
    window: &Window,
) -> Result<wgpu::SurfaceConfiguration, WindowError> {
    let physical = window.inner_size();
    let mut config = surface
        .get_default_config(&gpu.adapter, physical.width.max(1), physical.height.max(1))
        .ok_or_else(|| WindowError::Surface("the adapter cannot present to this window".into()))?;
    let caps = surface.get_capabilities(&gpu.adapter);
    if let Some(f) = caps.formats.iter().find(|f| !f.is_srgb()) {
        config.format = *f;
    }
    config.present_mode = wgpu::PresentMode::AutoVsync;
    Ok(config)
}

/// The window at `size` logical pixels; in the browser, the page's canvas
/// `#flycrane-canvas` (sized by the page) or, where it has none, one appended to it.
fn window_attributes(size: [u32; 2]) -> winit::window::WindowAttributes {
    let attributes = Window::default_attributes().with_title("flycrane");
    #[cfg(target_arch = "wasm32")]
    {
        use wasm_bindgen::JsCast;
        use winit::platform::web::WindowAttributesExtWebSys;
        let canvas = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("flycrane-canvas"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok());
        let append = canvas.is_none();
        let _ = size;
        attributes.with_canvas(canvas).with_append(append)
    }
    #[cfg(not(target_arch = "wasm32"))]
    attributes.with_inner_size(winit::dpi::LogicalSize::new(size[0], size[1]))
}

/// A surface on `window` and a GPU that can present to it: `made`'s where the host made
/// one (the browser's WebGPU, whose requests are promises), else one found here.
fn surface_and_gpu(
    event_loop: &ActiveEventLoop,
    window: &Arc<Window>,
    made: Option<Gpu>,
) -> Result<(wgpu::Surface<'static>, Gpu), WindowError> {
    if let Some(gpu) = made {
        let surface = gpu
            .instance
            .create_surface(Arc::clone(window))
            .map_err(|e| WindowError::Surface(e.to_string()))?;
        return Ok((surface, gpu));
    }
    let mut desc = wgpu::InstanceDescriptor::new_with_display_handle_from_env(Box::new(
        event_loop.owned_display_handle(),
    ));
    desc.flags = wgpu::InstanceFlags::empty().with_env();
    if cfg!(target_arch = "wasm32") {
        // WebGL2, through wgpu's own GL backend, whose requests complete at once (the
        // page makes WebGPU's before the window opens).
        desc.backends = wgpu::Backends::GL;
    }
    let instance = wgpu::Instance::new(desc);
    let surface = instance
        .create_surface(Arc::clone(window))
        .map_err(|e| WindowError::Surface(e.to_string()))?;
    let options = crate::render::gpu::adapter_options(Some(&surface));
    let adapter = pollster::block_on(instance.request_adapter(&options)).map_err(|e| {
        WindowError::Surface(format!(
            "no graphics adapter can present to this window ({e}); {}",
            crate::render::gpu::SOFTWARE_RENDERER_HINT
        ))
    })?;
    Ok((surface, Gpu::from_adapter(instance, adapter)?))
}

impl Graphics {
    /// Opens the window at `size` logical pixels, with its surface, egui and one 3-D view,
    /// on the `made` GPU where the host made one.
    pub(super) fn new(
        event_loop: &ActiveEventLoop,
        size: [u32; 2],
        made: Option<Gpu>,
    ) -> Result<Self, WindowError> {
        let attributes = window_attributes(size);
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| WindowError::Window(e.to_string()))?,
        );
        let (surface, gpu) = surface_and_gpu(event_loop, &window, made)?;
        let config = surface_config(&surface, &gpu, &window)?;
        gpu.checked(|| {
            surface.configure(&gpu.device, &config);
            Ok(())
        })?;
        let view_formats = view_formats(&gpu);
        // Fail now, not at the first frame, where the renderer cannot be made.
        let mut first = Renderer::new(&gpu, view_formats.0, view_formats.1)?;
        first.set_level_of_detail(level_of_detail(&gpu));
        let egui_ctx = egui::Context::default();
        egui_ctx.set_visuals(egui::Visuals::dark());
        #[cfg(target_arch = "wasm32")]
        egui_ctx.enable_accesskit();
        let max_side = gpu.device.limits().max_texture_dimension_2d as usize;
        let egui_state = egui_winit::State::new(
            egui_ctx.clone(),
            egui::ViewportId::ROOT,
            &*window,
            Some(window.scale_factor() as f32),
            window.theme(),
            Some(max_side),
        );
        let egui_renderer =
            egui_wgpu::Renderer::new(&gpu.device, config.format, Default::default());
        Ok(Self {
            window,
            surface,
            config,
            gpu,
            view_formats,
            egui_ctx,
            egui_state,
            egui_renderer,
            views: vec![View {
                renderer: first,
                target: None,
            }],
        })
    }

    /// The adapter and the surface's format, in words.
    pub(super) fn describe(&self) -> (String, String) {
        (self.gpu.describe(), format!("{:?}", self.config.format))
    }

    /// The first 3-D view's tree buffer: (segments, writes, grows).
    pub(super) fn tree_buffer(&self) -> Option<(u64, u64, u64)> {
        let tree = self.views.first()?.renderer.tree_buffer();
        Some((tree.len(), tree.writes(), tree.grows()))
    }

    /// How often the first 3-D view's tree layer was drawn whole, appended to, reused and
    /// reduced.
    pub(super) fn layer_stats(&self) -> Option<crate::render::tree_layer::LayerStats> {
        Some(self.views.first()?.renderer.layer_stats())
    }

    /// Reconfigures the surface at `width` × `height` pixels (not at zero).
    pub(super) fn resize(&mut self, width: u32, height: u32) {
        if width == 0 || height == 0 {
            return;
        }
        self.config.width = width;
        self.config.height = height;
        self.surface.configure(&self.gpu.device, &self.config);
    }

    /// One egui pass of `ui` over `state`: lays out, uploads egui's new textures, hands its
    /// platform output (cursor, clipboard) to the window and tessellates its shapes.
    pub(super) fn run_ui(&mut self, ui: &mut ViewerUi, state: &mut Viewer) -> UiPass {
        let input = self.egui_state.take_egui_input(&self.window);
        let textures: Vec<egui::TextureId> = self
            .views
            .iter()
            .filter_map(|v| v.target.as_ref().map(|(_, id)| *id))
            .collect();
        let mut actions = Actions::default();
        let mut view_points = egui::Vec2::ZERO;
        let mut output = self.egui_ctx.run_ui(input, |egui_ui| {
            (actions, view_points) = ui.show(egui_ui, state, &textures);
        });
        let freed = self.upload_textures(std::mem::take(&mut output.textures_delta));
        #[cfg(target_arch = "wasm32")]
        let widgets = super::widgets(output.platform_output.accesskit_update.take());
        #[cfg(not(target_arch = "wasm32"))]
        let widgets = Vec::new();
        self.egui_state
            .handle_platform_output(&self.window, output.platform_output);
        let ppp = output.pixels_per_point;
        let repaint_now = output
            .viewport_output
            .get(&egui::ViewportId::ROOT)
            .is_some_and(|v| v.repaint_delay.is_zero());
        UiPass {
            actions,
            // Never larger than the surface: before the window has a size (a browser's
            // canvas before its first layout) egui lays out a huge screen.
            view_px: [
                ((view_points.x * ppp).round() as u32).clamp(1, self.config.width.max(1)),
                ((view_points.y * ppp).round() as u32).clamp(1, self.config.height.max(1)),
            ],
            repaint_now,
            primitives: self.egui_ctx.tessellate(output.shapes, ppp),
            screen: egui_wgpu::ScreenDescriptor {
                size_in_pixels: [self.config.width, self.config.height],
                pixels_per_point: ppp,
            },
            freed,
            widgets,
        }
    }

    /// Uploads egui's new textures now; returns those to free after painting. The delta is
    /// emptied here so that no error path drops it unapplied.
    fn upload_textures(&mut self, mut textures: egui::TexturesDelta) -> Vec<egui::TextureId> {
        for (id, deltas) in textures.set.drain() {
            for delta in &deltas {
                self.egui_renderer
                    .update_texture(&self.gpu.device, &self.gpu.queue, id, delta);
            }
        }
        let freed = textures.free.drain().collect();
        textures.clear();
        freed
    }

    /// Renders each of `state`'s runs into its 3-D view at `view_px` pixels (the views made
    /// or dropped to match), with the overlay's legends when `legend`.
    pub(super) fn render_views(
        &mut self,
        state: &Viewer,
        view_px: [u32; 2],
        legend: bool,
    ) -> Result<(), WindowError> {
        self.ensure_views(state.views(), view_px)?;
        for (k, view) in self.views.iter_mut().enumerate() {
            if let Some((target, _)) = &view.target {
                let frame = state.frame_of(k, view_px[1], legend);
                let renderer = &mut view.renderer;
                self.gpu.checked(|| {
                    renderer.render(&frame, &target.target());
                    Ok(())
                })?;
            }
        }
        Ok(())
    }

    /// Makes `n` 3-D views with targets of `size` pixels (a new texture keeps its egui id);
    /// a view dropped takes its texture with it.
    fn ensure_views(&mut self, n: usize, size: [u32; 2]) -> Result<(), WindowError> {
        while self.views.len() > n {
            if let Some(View {
                target: Some((_, id)),
                ..
            }) = self.views.pop()
            {
                self.egui_renderer.free_texture(&id);
            }
        }
        while self.views.len() < n {
            let (scene, overlay) = self.view_formats;
            let mut renderer = Renderer::new(&self.gpu, scene, overlay)?;
            renderer.set_level_of_detail(level_of_detail(&self.gpu));
            self.views.push(View {
                renderer,
                target: None,
            });
        }
        for view in &mut self.views {
            if view.target.as_ref().is_some_and(|(o, _)| o.size() == size) {
                continue;
            }
            let target = Offscreen::sampled(&self.gpu, size[0], size[1])?;
            let filter = wgpu::FilterMode::Linear;
            let id = match &view.target {
                Some((_, id)) => {
                    self.egui_renderer.update_egui_texture_from_wgpu_texture(
                        &self.gpu.device,
                        target.texture_view(),
                        filter,
                        *id,
                    );
                    *id
                }
                None => self.egui_renderer.register_native_texture(
                    &self.gpu.device,
                    target.texture_view(),
                    filter,
                ),
            };
            view.target = Some((target, id));
        }
        Ok(())
    }

    /// Paints `pass` into the surface and presents it; `false` where the surface had no
    /// texture to give (it is reconfigured when outdated or lost).
    pub(super) fn present(&mut self, pass: &UiPass) -> bool {
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                let size = self.window.inner_size();
                self.resize(size.width, size.height);
                return false;
            }
            _ => return false,
        };
        let view = texture.texture.create_view(&Default::default());
        self.paint(&view, pass);
        self.window.pre_present_notify();
        self.gpu.queue.present(texture);
        true
    }

    /// Paints `pass` once more into a texture of the surface's format and size and starts
    /// reading it back, for a PNG at `path`.
    pub(super) fn screenshot(
        &mut self,
        path: PathBuf,
        pass: &UiPass,
        last_frame: bool,
    ) -> Result<screenshot::Pending, WindowError> {
        let size = [self.config.width, self.config.height];
        let texture = screenshot::texture(&self.gpu, self.config.format, size);
        self.paint(&texture.create_view(&Default::default()), pass);
        screenshot::Pending::start(&self.gpu, &texture, path, last_frame)
    }

    /// The note on `pending`'s screenshot once it is written; `None` while it is on its way
    /// (the browser's WebGPU maps the copy after the frame; elsewhere it is waited for).
    pub(super) fn screenshot_done(
        &self,
        pending: &screenshot::Pending,
    ) -> Option<Result<String, WindowError>> {
        pending.poll(&self.gpu)
    }

    /// Frees the egui textures `pass` is done with.
    pub(super) fn finish(&mut self, pass: UiPass) {
        for id in &pass.freed {
            self.egui_renderer.free_texture(id);
        }
    }

    /// Paints `pass`'s primitives into `view` (cleared first) and submits.
    fn paint(&mut self, view: &wgpu::TextureView, pass: &UiPass) {
        let (primitives, screen) = (&pass.primitives, &pass.screen);
        let device = &self.gpu.device;
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("egui"),
        });
        let extra = self.egui_renderer.update_buffers(
            device,
            &self.gpu.queue,
            &mut encoder,
            primitives,
            screen,
        );
        let clear = wgpu::LoadOp::Clear(wgpu::Color::BLACK);
        paint_egui(
            &self.egui_renderer,
            &mut encoder,
            view,
            clear,
            primitives,
            screen,
        );
        self.gpu
            .queue
            .submit(extra.into_iter().chain([encoder.finish()]));
    }
}
