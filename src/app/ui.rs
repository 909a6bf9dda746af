//! The viewer's egui side: the side panel, made of the panels in [`super::panels`] (scene,
//! planner controls, parameters from the one parameter table, start and goal, stats side by
//! side in compare mode, playback, plots, cost slices, view options), scrolled where it does
//! not fit; the 3-D views (the renderer's pictures shown as images, one or two, sharing the
//! camera's mouse controls) and the keyboard shortcuts ([`super::shortcuts`]). It changes
//! the [`Viewer`] and returns what only the window can do (a screenshot, quitting); it draws
//! nothing itself. What differs between kinds of scene is [`ProblemUi`].

use super::ProblemUi;
use super::panels::ends::EndsPanel;
use super::panels::parameters::ParametersPanel;
use super::panels::planner_controls::PlannerControls;
use super::panels::playback::PlaybackPanel;
use super::panels::plots::PlotsPanel;
use super::panels::reset;
use super::panels::scene_picker::ScenePicker;
use super::panels::stats::StatsPanel;
use super::panels::view_options::ViewOptions;
use super::shortcuts::{self, Action};
use super::state::ViewerState;
use super::viewer::Viewer;
use crate::views::View;
use egui::Color32;
use std::any::Any;

/// Width of the side panel, points.
pub const PANEL_WIDTH: f32 = 300.0;

/// What the UI asks of the window this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Actions {
    /// Write a screenshot of the window.
    pub screenshot: bool,
    /// Close the window.
    pub quit: bool,
}

impl Actions {
    pub(super) fn merge(&mut self, other: Actions) {
        self.screenshot |= other.screenshot;
        self.quit |= other.quit;
    }
}

/// The UI's own state: what is shown, not what is planned.
#[derive(Default)]
pub struct ViewerUi {
    /// The scene picker.
    pub scene: ScenePicker,
    /// The sections of the open kind's own (`ProblemUi::Extra`: the FlyCrane's cost-slice
    /// panel), made afresh when a scene of another kind opens.
    extra: Option<Box<dyn Any>>,
    /// The view options (legend, pacing, the last screenshot, the frame rate).
    pub view: ViewOptions,
    /// The playback (and where paths are saved).
    pub playback: PlaybackPanel,
    /// The 3-D view's aspect ratio last frame (for the camera's fit).
    aspect: Aspect,
}

/// The 3-D view's aspect ratio (16:10 until a frame is laid out).
#[derive(Clone, Copy, Debug)]
struct Aspect(f32);

impl Default for Aspect {
    fn default() -> Self {
        Self(16.0 / 10.0)
    }
}

impl ViewerUi {
    /// The open kind's own sections' state, where it is an `E` (the FlyCrane's
    /// [`SlicePanel`](super::SlicePanel)).
    pub fn extra<E: 'static>(&self) -> Option<&E> {
        self.extra.as_ref()?.downcast_ref()
    }

    /// The whole window: the side panel on the left, scrolled, the 3-D views (`viewports`,
    /// the egui textures of the renderer's pictures, once there are) side by side in the
    /// rest. Returns the actions and the size in points of each 3-D view.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        viewer: &mut Viewer,
        viewports: &[egui::TextureId],
    ) -> (Actions, egui::Vec2) {
        let mut actions = Actions::default();
        egui::Panel::left("controls")
            .resizable(false)
            .exact_size(PANEL_WIDTH)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .auto_shrink([false, false])
                    .show(ui, |ui| {
                        actions.merge(self.controls_ui(ui, viewer));
                    });
            });
        let mut size = egui::Vec2::ZERO;
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                size = viewer.open_mut().viewport_ui(self, ui, viewports);
            });
        (actions, size)
    }

    /// The side panel's contents (and the keyboard shortcuts); opens the scene asked for.
    pub fn controls_ui(&mut self, ui: &mut egui::Ui, viewer: &mut Viewer) -> Actions {
        let mut open = None;
        let actions = viewer.open_mut().controls_ui(self, ui, &mut open);
        if let Some(request) = open {
            let opened = open_request(viewer, request.trim());
            self.opened(viewer, opened);
        }
        actions
    }

    /// Opens `scene` (a file the page was handed, in the browser) as the scene picker opens
    /// one: on an error the open scene stays and the picker shows why.
    pub fn open_scene(
        &mut self,
        viewer: &mut Viewer,
        scene: Result<crate::kinds::SceneFile, crate::scene::SceneError>,
    ) {
        let opened = scene
            .map_err(super::ViewerError::from)
            .and_then(|s| viewer.open_scene_file(s));
        self.opened(viewer, opened);
    }

    /// Shows the outcome of opening a scene: its view fitted, or the error.
    fn opened(&mut self, viewer: &mut Viewer, opened: Result<(), super::ViewerError>) {
        match opened {
            Ok(()) => {
                self.scene.error = None;
                viewer.fit_camera(self.aspect.0);
            }
            Err(e) => self.scene.error = Some(e.to_string()),
        }
    }

    /// The keyboard shortcuts of [`shortcuts::SHORTCUTS`] (when no text field has the
    /// keyboard).
    pub(super) fn shortcuts<D: ProblemUi>(
        &mut self,
        ctx: &egui::Context,
        state: &mut ViewerState<D>,
    ) -> Actions {
        let mut actions = Actions::default();
        for action in shortcuts::pressed(ctx) {
            match action {
                Action::RunPause => state.toggle_run(),
                Action::Step => state.step(1),
                Action::Reset => reset(state),
                Action::Fit => state.fit_camera(self.aspect.0),
                Action::Screenshot => actions.screenshot = true,
                Action::Quit => actions.quit = true,
            }
        }
        actions
    }

    /// The panels, top to bottom.
    pub(super) fn panel_ui<D: ProblemUi>(
        &mut self,
        ui: &mut egui::Ui,
        state: &mut ViewerState<D>,
        open: &mut Option<String>,
    ) -> Actions {
        let problem = state.domain();
        self.scene.ui(ui, (problem.name(), problem.source()), open);
        ui.separator();
        PlannerControls.ui(ui, state);
        ui.separator();
        ParametersPanel.ui(ui, state);
        egui::CollapsingHeader::new("Start and goal")
            .default_open(false)
            .show(ui, |ui| EndsPanel.ui(ui, state));
        ui.separator();
        StatsPanel.ui(ui, state);
        ui.separator();
        if state.playback().is_some() {
            self.playback.ui(ui, state);
            ui.separator();
        }
        if !self.extra.as_ref().is_some_and(|e| e.is::<D::Extra>()) {
            self.extra = Some(Box::new(D::Extra::default()));
        }
        if let Some(extra) = self
            .extra
            .as_mut()
            .and_then(|e| e.downcast_mut::<D::Extra>())
        {
            D::extra_ui(ui, extra, state);
        }
        egui::CollapsingHeader::new("Plots")
            .default_open(true)
            .show(ui, |ui| PlotsPanel.ui(ui, state));
        let asked = self.view.ui(ui, &mut state.tree_style);
        if asked.fit {
            state.fit_camera(self.aspect.0);
        }
        Actions {
            screenshot: asked.screenshot,
            quit: false,
        }
    }

    /// The 3-D views side by side (one per run), each the renderer's picture, sharing the
    /// camera's mouse controls (left drag orbits, right or middle drag pans, the wheel
    /// zooms). Returns the size in points of each.
    pub(super) fn viewport_ui<D: View>(
        &mut self,
        ui: &mut egui::Ui,
        state: &mut ViewerState<D>,
        viewports: &[egui::TextureId],
    ) -> egui::Vec2 {
        let rect = ui.available_rect_before_wrap();
        let n = state.runs().len().max(1);
        let gap = if n > 1 { 4.0 } else { 0.0 };
        let width = ((rect.width() - gap * (n - 1) as f32) / n as f32).max(1.0);
        let size = egui::vec2(width, rect.height());
        if rect.height() > 0.0 {
            self.aspect = Aspect(width / rect.height());
        }
        for k in 0..n {
            let min = rect.min + egui::vec2(k as f32 * (width + gap), 0.0);
            let view = egui::Rect::from_min_size(min, size);
            let response = ui.interact(
                view,
                ui.scope_id().with(("view", k)),
                egui::Sense::click_and_drag(),
            );
            if let Some(texture) = viewports.get(k) {
                let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
                ui.painter().image(*texture, view, uv, Color32::WHITE);
            }
            let delta = response.drag_delta();
            let height = view.height().max(1.0);
            if response.dragged_by(egui::PointerButton::Primary) {
                state.camera.orbit(-delta.x * 0.008, delta.y * 0.008);
            } else if response.dragged_by(egui::PointerButton::Secondary)
                || response.dragged_by(egui::PointerButton::Middle)
            {
                state.camera.pan(-delta.x / height, delta.y / height);
            }
            if response.hovered() {
                let scroll = ui.input(|i| i.smooth_scroll_delta.y);
                if scroll != 0.0 {
                    state.camera.zoom((-scroll * 0.002).exp());
                }
            }
        }
        ui.allocate_rect(rect, egui::Sense::hover());
        size
    }
}

/// Opens the scene the scene picker asked for: a file (in the browser, a built-in scene by
/// name; files come from the user's disk through the page, [`crate::web`]).
fn open_request(viewer: &mut Viewer, request: &str) -> Result<(), super::ViewerError> {
    #[cfg(target_arch = "wasm32")]
    {
        viewer.open_scene_file(crate::kinds::builtin_scene(request)?)
    }
    #[cfg(not(target_arch = "wasm32"))]
    viewer.open_scene(std::path::Path::new(request))
}
