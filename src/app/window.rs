//! The desktop window: a winit 0.30 [`ApplicationHandler`] that owns the window, its wgpu
//! surface (reconfigured on resize, HiDPI through egui-winit's scale factor), egui's input
//! and painter, and the offscreen target the renderer draws the 3-D view into (with depth and
//! MSAA, as in headless mode), shown in egui as a native texture. Each frame: take the
//! planner's reports ([`ViewerState::update`](crate::app::state::ViewerState::update)), lay out the UI ([`ViewerUi::show`]), render
//! the 3-D view at the size the UI gave it, paint egui into the surface. A screenshot paints
//! the same frame once more into a texture and reads it back. It knows the planner only
//! through the state.

use super::ui::{Actions, ViewerUi};
use super::viewer::Viewer;
use crate::render::offscreen::{Offscreen, read_texture, view_formats};
use crate::render::{Gpu, RenderError, Renderer};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Window, WindowId};

/// The longest the window sleeps between frames while nothing happens (the planner's
/// reports after a step still show within this).
const IDLE_FRAME: Duration = Duration::from_millis(100);

/// With "planner first" on, while a planner runs the window waits this many times as long
/// as its last frame took before drawing the next, so that drawing (on a software renderer,
/// all the cores for a while) takes at most a sixth of the time and the planner keeps its
/// speed; on a GPU, where a frame costs a few milliseconds, the wait stays under a frame.
const PLANNER_FIRST_WAIT: u32 = 5;

/// How the window runs.
#[derive(Clone, Debug, Default)]
pub struct WindowOptions {
    /// Inner size, logical pixels.
    pub size: [u32; 2],
    /// Start the planner running.
    pub run: bool,
    /// Close after this many frames (smoke tests).
    pub frames: Option<u64>,
    /// Write a screenshot here when closing after `frames`.
    pub screenshot: Option<PathBuf>,
}

/// What a window session did.
#[derive(Clone, Debug, PartialEq)]
pub struct WindowReport {
    /// Frames presented.
    pub frames: u64,
    /// Frames per second over the session.
    pub frames_per_s: f64,
    /// The adapter used.
    pub adapter: String,
    /// The surface's format.
    pub surface_format: String,
    /// Nodes in the planner's trees at the end (N).
    pub nodes: usize,
    /// Segments in the renderer's tree buffer at the end.
    pub tree_segments: u64,
    /// Uploads into the tree buffer over the session (one per frame that brought new nodes).
    pub tree_writes: u64,
    /// Times the tree buffer was reallocated to grow.
    pub tree_grows: u64,
    /// The first run's expansions (X) when the window closed.
    pub expansions: u64,
    /// The first run's expanding time, s.
    pub expanding_s: f64,
    /// The median time the window spent drawing a frame (UI, 3-D views, presenting), ms,
    /// over the frames drawn while a planner was expanding and over the others; `None` where
    /// there were none.
    pub frame_ms: FrameTimes,
}

/// Median frame times, ms (the drawing's own time, not the pacing between frames).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameTimes {
    /// While a planner was expanding.
    pub planning: Option<f64>,
    /// With every planner stopped (solved, paused or at a limit).
    pub stopped: Option<f64>,
}

fn median_ms(times: &mut [Duration]) -> Option<f64> {
    times.sort();
    times.get(times.len() / 2).map(|t| t.as_secs_f64() * 1e3)
}

/// What went wrong with the window.
#[derive(Debug, thiserror::Error)]
pub enum WindowError {
    /// No display (or winit could not reach it).
    #[error("cannot open a window: {0}")]
    EventLoop(String),
    /// The window could not be made.
    #[error("cannot create the window: {0}")]
    Window(String),
    /// No surface or no adapter that can present to it.
    #[error("cannot draw into the window: {0}")]
    Surface(String),
    /// The renderer failed.
    #[error(transparent)]
    Render(#[from] RenderError),
    /// A screenshot could not be written.
    #[error("cannot write the screenshot {path}: {message}")]
    Screenshot {
        /// Where.
        path: PathBuf,
        /// Why not.
        message: String,
    },
}

/// Opens the window on `state` and runs it until it is closed (or `options.frames` ran).
pub fn run(state: Viewer, options: WindowOptions) -> Result<WindowReport, WindowError> {
    let event_loop = EventLoop::new().map_err(|e| WindowError::EventLoop(e.to_string()))?;
    let mut app = App {
        state,
        ui: ViewerUi::default(),
        options,
        graphics: None,
        error: None,
        frames: 0,
        started: None,
        fps_window: (Instant::now(), 0),
        next_frame: Instant::now(),
        last_frame: Instant::now(),
        frame_times: [Vec::new(), Vec::new()],
    };
    event_loop
        .run_app(&mut app)
        .map_err(|e| WindowError::EventLoop(e.to_string()))?;
    if let Some(e) = app.error {
        return Err(e);
    }
    let seconds = app.started.map_or(0.0, |t| t.elapsed().as_secs_f64());
    let (adapter, surface_format) = app
        .graphics
        .as_ref()
        .map(|g| (g.gpu.describe(), format!("{:?}", g.config.format)))
        .unwrap_or_default();
    let tree = app
        .graphics
        .as_ref()
        .and_then(|g| g.views.first())
        .map(|v| v.renderer.tree_buffer());
    let numbers = app.state.run_numbers();
    let (expansions, nodes, expanding_s) = numbers.first().copied().unwrap_or_default();
    Ok(WindowReport {
        frames: app.frames,
        frames_per_s: if seconds > 0.0 {
            app.frames as f64 / seconds
        } else {
            0.0
        },
        adapter,
        surface_format,
        nodes,
        tree_segments: tree.map_or(0, |t| t.len()),
        tree_writes: tree.map_or(0, |t| t.writes()),
        tree_grows: tree.map_or(0, |t| t.grows()),
        expansions,
        expanding_s,
        frame_ms: FrameTimes {
            planning: median_ms(&mut app.frame_times[0]),
            stopped: median_ms(&mut app.frame_times[1]),
        },
    })
}

struct App {
    state: Viewer,
    ui: ViewerUi,
    options: WindowOptions,
    graphics: Option<Graphics>,
    error: Option<WindowError>,
    frames: u64,
    started: Option<Instant>,
    /// Start and frame count of the current frames-per-second measurement.
    fps_window: (Instant, u64),
    next_frame: Instant,
    last_frame: Instant,
    /// How long each frame took to draw, while planning and not.
    frame_times: [Vec<Duration>; 2],
}

/// Everything that needs the window.
struct Graphics {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    gpu: Gpu,
    /// The formats the 3-D views' renderers draw in (scene, overlay).
    view_formats: (wgpu::TextureFormat, wgpu::TextureFormat),
    egui_ctx: egui::Context,
    egui_state: egui_winit::State,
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

impl Graphics {
    fn new(event_loop: &ActiveEventLoop, size: [u32; 2]) -> Result<Self, WindowError> {
        let attributes = Window::default_attributes()
            .with_title("flycrane")
            .with_inner_size(winit::dpi::LogicalSize::new(size[0], size[1]));
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| WindowError::Window(e.to_string()))?,
        );
        let mut desc = wgpu::InstanceDescriptor::new_with_display_handle_from_env(Box::new(
            event_loop.owned_display_handle(),
        ));
        desc.flags = wgpu::InstanceFlags::empty().with_env();
        let instance = wgpu::Instance::new(desc);
        let surface = instance
            .create_surface(Arc::clone(&window))
            .map_err(|e| WindowError::Surface(e.to_string()))?;
        let options = wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: Some(&surface),
            apply_limit_buckets: false,
        };
        let adapter = pollster::block_on(instance.request_adapter(&options)).map_err(|e| {
            WindowError::Surface(format!(
                "no graphics adapter can present to this window ({e}); {}",
                crate::render::gpu::SOFTWARE_RENDERER_HINT
            ))
        })?;
        let gpu = Gpu::from_adapter(instance, adapter)?;
        let physical = window.inner_size();
        let mut config = surface
            .get_default_config(&gpu.adapter, physical.width.max(1), physical.height.max(1))
            .ok_or_else(|| {
                WindowError::Surface("the adapter cannot present to this window".into())
            })?;
        // egui paints in gamma space: a non-sRGB format where the surface offers one.
        let caps = surface.get_capabilities(&gpu.adapter);
        if let Some(f) = caps.formats.iter().find(|f| !f.is_srgb()) {
            config.format = *f;
        }
        config.present_mode = wgpu::PresentMode::AutoVsync;
        gpu.checked(|| {
            surface.configure(&gpu.device, &config);
            Ok(())
        })?;
        let view_formats = view_formats(&gpu);
        // Fail now, not at the first frame, where the renderer cannot be made.
        let first = Renderer::new(&gpu, view_formats.0, view_formats.1)?;
        let egui_ctx = egui::Context::default();
        egui_ctx.set_visuals(egui::Visuals::dark());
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

    fn resize(&mut self, width: u32, height: u32) {
        if width == 0 || height == 0 {
            return;
        }
        self.config.width = width;
        self.config.height = height;
        self.surface.configure(&self.gpu.device, &self.config);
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
            self.views.push(View {
                renderer: Renderer::new(&self.gpu, scene, overlay)?,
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

    /// Paints `primitives` into `view` (cleared first).
    fn paint_egui(
        &mut self,
        view: &wgpu::TextureView,
        primitives: &[egui::ClippedPrimitive],
        screen: &egui_wgpu::ScreenDescriptor,
    ) {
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
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("egui"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                })
                .forget_lifetime();
            self.egui_renderer.render(&mut pass, primitives, screen);
        }
        self.gpu
            .queue
            .submit(extra.into_iter().chain([encoder.finish()]));
    }

    /// Paints `primitives` once more into a texture of the surface's format and size and
    /// writes it as a PNG.
    fn screenshot(
        &mut self,
        path: &Path,
        primitives: &[egui::ClippedPrimitive],
        screen: &egui_wgpu::ScreenDescriptor,
    ) -> Result<(), WindowError> {
        let fail = |message: String| WindowError::Screenshot {
            path: path.to_path_buf(),
            message,
        };
        let texture = self.gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("screenshot"),
            size: wgpu::Extent3d {
                width: self.config.width,
                height: self.config.height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: self.config.format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        self.paint_egui(&view, primitives, screen);
        let image = read_texture(&self.gpu, &texture).map_err(|e| fail(e.to_string()))?;
        image
            .save_with_format(path, image::ImageFormat::Png)
            .map_err(|e| fail(e.to_string()))
    }
}

impl App {
    /// One frame; `Ok(true)` when the window should close.
    fn frame(&mut self) -> Result<bool, WindowError> {
        let frame_started = Instant::now();
        let Some(g) = self.graphics.as_mut() else {
            return Ok(false);
        };
        self.state.update();
        let now = Instant::now();
        self.state
            .advance_playback(now.duration_since(self.last_frame).as_secs_f64());
        self.last_frame = now;
        let input = g.egui_state.take_egui_input(&g.window);
        let textures: Vec<egui::TextureId> = g
            .views
            .iter()
            .filter_map(|v| v.target.as_ref().map(|(_, id)| *id))
            .collect();
        let mut actions = Actions::default();
        let mut view_points = egui::Vec2::ZERO;
        let mut output = g.egui_ctx.run_ui(input, |ui| {
            (actions, view_points) = self.ui.show(ui, &mut self.state, &textures);
        });
        // egui's textures: uploaded now, freed after painting; the delta is emptied here so
        // that no error path drops it unapplied.
        let mut textures = std::mem::take(&mut output.textures_delta);
        for (id, deltas) in textures.set.drain() {
            for delta in &deltas {
                g.egui_renderer
                    .update_texture(&g.gpu.device, &g.gpu.queue, id, delta);
            }
        }
        let freed = std::mem::take(&mut textures.free);
        textures.clear();
        g.egui_state
            .handle_platform_output(&g.window, output.platform_output);
        let ppp = output.pixels_per_point;

        // The 3-D views, at the size the UI gave them.
        let view_px = [
            ((view_points.x * ppp).round() as u32).max(1),
            ((view_points.y * ppp).round() as u32).max(1),
        ];
        g.ensure_views(self.state.views(), view_px)?;
        for (k, view) in g.views.iter_mut().enumerate() {
            if let Some((target, _)) = &view.target {
                let frame = self.state.frame_of(k, view_px[1], self.ui.view.legend);
                let renderer = &mut view.renderer;
                g.gpu.checked(|| {
                    renderer.render(&frame, &target.target());
                    Ok(())
                })?;
            }
        }

        let primitives = g.egui_ctx.tessellate(output.shapes, ppp);
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [g.config.width, g.config.height],
            pixels_per_point: ppp,
        };
        let surface_texture = match g.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => Some(t),
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                let size = g.window.inner_size();
                g.resize(size.width, size.height);
                None
            }
            _ => None,
        };
        if let Some(texture) = surface_texture {
            let view = texture.texture.create_view(&Default::default());
            g.paint_egui(&view, &primitives, &screen);
            g.window.pre_present_notify();
            g.gpu.queue.present(texture);
            self.frames += 1;
        }

        let last_frame = self.options.frames.is_some_and(|n| self.frames >= n);
        let mut screenshot = None;
        if actions.screenshot {
            screenshot = Some(PathBuf::from(format!(
                "flycrane-{}.png",
                std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map_or(0, |d| d.as_secs())
            )));
        }
        if last_frame && let Some(p) = &self.options.screenshot {
            screenshot = Some(p.clone());
        }
        if let Some(path) = screenshot {
            match g.screenshot(&path, &primitives, &screen) {
                Ok(()) => self.ui.view.screenshot_note = Some(format!("wrote {}", path.display())),
                Err(e) if last_frame => return Err(e),
                Err(e) => self.ui.view.screenshot_note = Some(e.to_string()),
            }
        }
        for id in &freed {
            g.egui_renderer.free_texture(id);
        }

        // Frames per second, over about a second.
        let (since, count) = self.fps_window;
        let seconds = since.elapsed().as_secs_f64();
        if seconds >= 1.0 {
            self.ui.view.frames_per_s = (self.frames - count) as f64 / seconds;
            self.fps_window = (Instant::now(), self.frames);
        }
        let busy = self.state.is_busy()
            || self.options.frames.is_some()
            || output
                .viewport_output
                .get(&egui::ViewportId::ROOT)
                .is_some_and(|v| v.repaint_delay.is_zero());
        let planning = self.state.is_planning();
        let took = frame_started.elapsed();
        self.frame_times[usize::from(!planning)].push(took);
        let wait = if self.ui.view.planner_first && planning {
            took * PLANNER_FIRST_WAIT
        } else {
            Duration::ZERO
        };
        self.next_frame = Instant::now() + if busy { wait } else { IDLE_FRAME.max(wait) };
        Ok(actions.quit || last_frame)
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.graphics.is_some() {
            return;
        }
        match Graphics::new(event_loop, self.options.size) {
            Ok(g) => {
                let size = g.window.inner_size();
                self.state
                    .fit_camera(size.width.max(1) as f32 / size.height.max(1) as f32);
                g.window.request_redraw();
                self.graphics = Some(g);
                self.started = Some(Instant::now());
                self.fps_window = (Instant::now(), 0);
                if self.options.run {
                    self.state.run();
                }
            }
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let Some(g) = self.graphics.as_mut() else {
            return;
        };
        let response = g.egui_state.on_window_event(&g.window, &event);
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                g.resize(size.width, size.height);
                g.window.request_redraw();
            }
            WindowEvent::RedrawRequested => match self.frame() {
                Ok(true) => event_loop.exit(),
                Ok(false) => {}
                Err(e) => {
                    self.error = Some(e);
                    event_loop.exit();
                }
            },
            _ => {
                if response.repaint {
                    g.window.request_redraw();
                }
            }
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        let Some(g) = &self.graphics else {
            return;
        };
        if Instant::now() >= self.next_frame {
            g.window.request_redraw();
            event_loop.set_control_flow(ControlFlow::Wait);
        } else {
            event_loop.set_control_flow(ControlFlow::WaitUntil(self.next_frame));
        }
    }
}
