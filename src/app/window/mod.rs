//! The desktop window: a winit 0.30 [`ApplicationHandler`] that owns the window and runs its
//! event loop. Each frame: take the planner's reports
//! ([`ViewerState::update`](crate::app::state::ViewerState::update)), lay out the UI
//! ([`ViewerUi::show`]), render the 3-D views at the size the UI gave them and paint egui into
//! the surface (`paint`), write a screenshot when one is due (`screenshot`), then schedule the
//! next frame (`pacing`: planner first, frames per second, frame-time statistics). It knows
//! the planner only through the state.

mod pacing;
mod paint;
mod screenshot;

pub use pacing::FrameTimes;

use super::ui::ViewerUi;
use super::viewer::Viewer;
use crate::render::RenderError;
use pacing::{FrameDone, Pacing};
use paint::Graphics;
use std::path::PathBuf;
use web_time::Instant;
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::WindowId;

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
    /// Turn the camera round the scene every frame, once over `frames` (else a degree a
    /// frame): a scripted orbit, to time frames with the camera moving.
    pub orbit: bool,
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
    /// Each run's numbers at the end: one run, or RRT then T-RRT in compare mode.
    pub runs: Vec<RunReport>,
    /// Segments in the first 3-D view's tree buffer at the end.
    pub tree_segments: u64,
    /// Uploads into the tree buffer over the session (one per frame that brought new nodes).
    pub tree_writes: u64,
    /// Times the tree buffer was reallocated to grow.
    pub tree_grows: u64,
    /// How the first 3-D view's tree layer was drawn, frame by frame.
    pub tree_layer: crate::render::tree_layer::LayerStats,
    /// The median time the window spent drawing a frame (UI, 3-D views, presenting), ms,
    /// over the frames drawn while a planner was expanding and over the others; `None` where
    /// there were none.
    pub frame_ms: FrameTimes,
}

/// A widget of the UI: its role and label, where it is (logical pixels from the top left:
/// CSS pixels in the browser) and, for a slider, its value and range.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Widget {
    /// `Button`, `Slider`, `CheckBox`, … (AccessKit's role).
    pub role: String,
    /// Its text.
    pub label: String,
    /// x, y, width, height.
    pub rect: [f32; 4],
    /// A slider's value.
    pub value: Option<f64>,
    /// A slider's range.
    pub min: Option<f64>,
    /// A slider's range.
    pub max: Option<f64>,
}

/// The labelled widgets of an egui accessibility tree.
#[cfg(target_arch = "wasm32")]
fn widgets(update: Option<egui::accesskit::TreeUpdate>) -> Vec<Widget> {
    let Some(update) = update else {
        return Vec::new();
    };
    let by_id: std::collections::HashMap<_, _> =
        update.nodes.iter().map(|(i, n)| (*i, n)).collect();
    // A slider names itself through the label beside it; a label's text is its value.
    let label = |node: &egui::accesskit::Node| {
        node.label()
            .map(str::to_string)
            .or_else(|| {
                let by = node.labelled_by().iter();
                by.filter_map(|id| by_id.get(id).and_then(|n| n.label().or_else(|| n.value())))
                    .next()
                    .map(str::to_string)
            })
            .or_else(|| {
                (node.role() == egui::accesskit::Role::Label)
                    .then(|| node.value().map(str::to_string))
                    .flatten()
            })
    };
    update
        .nodes
        .iter()
        .filter_map(|(_, node)| {
            let (label, b) = (label(node)?, node.bounds()?);
            Some(Widget {
                role: format!("{:?}", node.role()),
                label,
                rect: [b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0].map(|v| v as f32),
                value: node.numeric_value(),
                min: node.min_numeric_value(),
                max: node.max_numeric_value(),
            })
        })
        .collect()
}

/// What a host does around each frame: the browser page opens the scenes the user drops on
/// it and mirrors the viewer's status into the page. The window knows nothing else of it.
pub trait FrameHook {
    /// Once, when the window has opened: the adapter drawing it, in words.
    fn opened(&mut self, adapter: &str);
    /// Before the frame is laid out.
    fn before_frame(&mut self, viewer: &mut Viewer, ui: &mut ViewerUi);
    /// After it was presented: the frames so far and the UI's widgets.
    fn after_frame(&mut self, viewer: &Viewer, ui: &mut ViewerUi, frames: u64, widgets: &[Widget]);
}

/// One planner run's numbers when the window closed.
#[derive(Clone, Debug, PartialEq)]
pub struct RunReport {
    /// Its planner as the paper writes it: `RRT`, `T-RRT`.
    pub name: String,
    /// Expansion attempts (X).
    pub expansions: u64,
    /// Nodes in its trees (N).
    pub nodes: usize,
    /// Its expanding time, s.
    pub expanding_s: f64,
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
    let mut app = App::new(state, options, None);
    event_loop
        .run_app(&mut app)
        .map_err(|e| WindowError::EventLoop(e.to_string()))?;
    match app.error.take() {
        Some(e) => Err(e),
        None => Ok(app.report()),
    }
}

/// Opens the viewer in the page's canvas, drawn by `gpu` where the page made one (else
/// WebGL2), and returns at once: the browser runs its frames (and `hook` around each).
/// Errors go to the page's console.
#[cfg(target_arch = "wasm32")]
pub fn spawn(
    state: Viewer,
    options: WindowOptions,
    hook: Box<dyn FrameHook>,
    gpu: Option<crate::render::Gpu>,
) -> Result<(), WindowError> {
    use winit::platform::web::EventLoopExtWebSys;
    let event_loop = EventLoop::new().map_err(|e| WindowError::EventLoop(e.to_string()))?;
    let mut app = App::new(state, options, Some(hook));
    app.made = gpu;
    event_loop.spawn_app(app);
    Ok(())
}

struct App {
    hook: Option<Box<dyn FrameHook>>,
    /// The GPU the host made for the window, until it opens.
    made: Option<crate::render::Gpu>,
    /// The screenshot on its way back from the GPU.
    screenshot: Option<screenshot::Pending>,
    state: Viewer,
    ui: ViewerUi,
    options: WindowOptions,
    graphics: Option<Graphics>,
    error: Option<WindowError>,
    /// Frames presented.
    frames: u64,
    pacing: Pacing,
}

impl App {
    fn new(state: Viewer, options: WindowOptions, hook: Option<Box<dyn FrameHook>>) -> Self {
        Self {
            hook,
            made: None,
            screenshot: None,
            state,
            ui: ViewerUi::default(),
            options,
            graphics: None,
            error: None,
            frames: 0,
            pacing: Pacing::new(),
        }
    }

    /// Ends the session on `e` (in the browser, where nobody reads the report, the error
    /// goes to the page's console).
    fn fail(&mut self, e: WindowError, event_loop: &ActiveEventLoop) {
        #[cfg(target_arch = "wasm32")]
        web_sys::console::error_1(&format!("flycrane: {e}").into());
        self.error = Some(e);
        event_loop.exit();
    }

    /// What the session did, once the window has closed.
    fn report(&mut self) -> WindowReport {
        let (adapter, surface_format) = self
            .graphics
            .as_ref()
            .map(Graphics::describe)
            .unwrap_or_default();
        let (tree_segments, tree_writes, tree_grows) = self
            .graphics
            .as_ref()
            .and_then(Graphics::tree_buffer)
            .unwrap_or_default();
        let runs = self
            .state
            .run_names()
            .into_iter()
            .zip(self.state.run_numbers())
            .map(|(name, (expansions, nodes, expanding_s))| RunReport {
                name: name.to_string(),
                expansions,
                nodes,
                expanding_s,
            })
            .collect();
        WindowReport {
            frames: self.frames,
            frames_per_s: self.pacing.session_frames_per_s(self.frames),
            adapter,
            surface_format,
            runs,
            tree_segments,
            tree_writes,
            tree_grows,
            tree_layer: self
                .graphics
                .as_ref()
                .and_then(Graphics::layer_stats)
                .unwrap_or_default(),
            frame_ms: self.pacing.medians(),
        }
    }

    /// One frame; `Ok(true)` when the window should close.
    fn frame(&mut self) -> Result<bool, WindowError> {
        let started = Instant::now();
        let Some(g) = self.graphics.as_mut() else {
            return Ok(false);
        };
        if let Some(hook) = &mut self.hook {
            hook.before_frame(&mut self.state, &mut self.ui);
        }
        let updating = Instant::now();
        self.state.update();
        // The drawing's own time leaves out taking the reports (in the browser, the
        // planner's batch).
        let started = started + updating.elapsed();
        self.state.advance_playback(self.pacing.playback_step());
        if self.options.orbit {
            let turn = self
                .options
                .frames
                .map_or(1f32.to_radians(), |n| std::f32::consts::TAU / n as f32);
            let mut camera = self.state.open().camera();
            camera.orbit(turn, 0.0);
            self.state.open_mut().set_camera(camera);
        }
        let pass = g.run_ui(&mut self.ui, &mut self.state);
        g.render_views(&self.state, pass.view_px, self.ui.view.legend)?;
        if g.present(&pass) {
            self.frames += 1;
        }
        let last_frame = self.options.frames.is_some_and(|n| self.frames >= n);
        if let Some(path) = screenshot::due(pass.actions.screenshot, last_frame, &self.options) {
            match g.screenshot(path, &pass, last_frame) {
                Ok(pending) => self.screenshot = Some(pending),
                Err(e) if last_frame => return Err(e),
                Err(e) => self.ui.view.screenshot_note = Some(e.to_string()),
            }
        }
        if let Some(pending) = &self.screenshot
            && let Some(note) = g.screenshot_done(pending)
        {
            self.screenshot = None;
            self.ui.view.screenshot_note = Some(note?);
        }
        if let Some(hook) = &mut self.hook {
            hook.after_frame(&self.state, &mut self.ui, self.frames, &pass.widgets);
        }
        let (quit, repaint_now) = (pass.actions.quit || last_frame, pass.repaint_now);
        g.finish(pass);
        self.pace(started, repaint_now);
        Ok(quit)
    }

    /// Measures the frame that began at `started` and schedules the next (at once where
    /// `repaint_now`: egui animates).
    fn pace(&mut self, started: Instant, repaint_now: bool) {
        if let Some(fps) = self.pacing.frames_per_s(self.frames) {
            self.ui.view.frames_per_s = fps;
        }
        // A screenshot on its way back is looked for at the next frames.
        let busy = self.state.is_busy()
            || self.options.frames.is_some()
            || repaint_now
            || self.screenshot.is_some();
        self.pacing.frame_done(FrameDone {
            took: started.elapsed(),
            planning: self.state.is_planning(),
            busy,
            planner_first: self.ui.view.planner_first,
        });
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.graphics.is_some() {
            return;
        }
        match Graphics::new(event_loop, self.options.size, self.made.take()) {
            Ok(g) => {
                if let Some(hook) = &mut self.hook {
                    hook.opened(&g.describe().0);
                }
                let size = g.window.inner_size();
                self.state
                    .fit_camera(size.width.max(1) as f32 / size.height.max(1) as f32);
                g.window.request_redraw();
                self.graphics = Some(g);
                self.pacing.start();
                if self.options.run {
                    self.state.run();
                }
            }
            Err(e) => self.fail(e, event_loop),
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
                Err(e) => self.fail(e, event_loop),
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
        let next_frame = self.pacing.next_frame();
        if cfg!(target_arch = "wasm32") && self.state.is_planning() && Instant::now() < next_frame {
            // The browser has no planner thread: until the next frame is due ("planner
            // first" leaves it a few frames' time) the planner expands, a batch of a few ms
            // at a time, the page's events handled between batches (a timer, not `Poll`:
            // Chromium would run nothing else between them).
            self.state.update();
            let breath = Instant::now() + std::time::Duration::from_millis(1);
            event_loop.set_control_flow(ControlFlow::WaitUntil(breath.min(next_frame)));
            return;
        }
        if Instant::now() >= next_frame {
            g.window.request_redraw();
            event_loop.set_control_flow(ControlFlow::Wait);
        } else {
            event_loop.set_control_flow(ControlFlow::WaitUntil(next_frame));
        }
    }
}
