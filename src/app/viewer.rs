//! The viewer over any kind of scene: a [`ViewerState`] of whichever [`Kind`] is open, behind
//! one object-safe trait, [`OpenViewer`], so that the window and the side panel never ask
//! which kind it is. Opening a scene file goes through `open`, made from the core's list of
//! kinds, the one place that does.

use super::ProblemUi;
use super::state::{ViewerError, ViewerState, algorithm_title};
use super::ui::{Actions, ViewerUi};
use crate::kinds::Kind;
use crate::kinds::SceneFile;
use crate::planner::parameters::Settings;
use crate::planners::PlannerId;
use crate::render::{Camera, FrameDesc};
use crate::views::{Drawn, TreeStyle};
use std::any::Any;
use std::path::Path;

/// What the window and the side panel do with the open viewer, whatever its kind.
pub trait OpenViewer: Any {
    /// The state, to be downcast to a `ViewerState<P>`.
    fn as_any(&self) -> &dyn Any;
    /// The state, mutably.
    fn as_any_mut(&mut self) -> &mut dyn Any;
    /// The state, taken out.
    fn into_any(self: Box<Self>) -> Box<dyn Any>;
    /// RRT or T-RRT (the first run's, in compare mode).
    fn algorithm(&self) -> PlannerId;
    /// The seed.
    fn seed(&self) -> u64;
    /// Whether RRT runs beside T-RRT.
    fn is_comparing(&self) -> bool;
    /// The camera the views share.
    fn camera(&self) -> Camera;
    /// Sets the camera.
    fn set_camera(&mut self, camera: Camera);
    /// Switches compare mode (see [`ViewerState::set_compare`]).
    fn set_compare(&mut self, compare: bool) -> Result<(), ViewerError>;
    /// The planner beside the chosen one in compare mode (see [`ViewerState::set_versus`]).
    fn set_versus(&mut self, versus: PlannerId) -> Result<(), ViewerError>;
    /// Switches step tracing (the captions) on or off (see [`ViewerState::set_tracing`]).
    fn set_tracing(&mut self, on: bool);
    /// Takes the planners' reports (see [`ViewerState::update`]).
    fn update(&mut self) -> usize;
    /// Advances the playbacks.
    fn advance_playback(&mut self, dt_s: f64);
    /// Expand continuously.
    fn run(&mut self);
    /// Whether a planner is expanding or a playback moving (the window redraws at once).
    fn is_busy(&self) -> bool;
    /// Whether a planner is expanding.
    fn is_planning(&self) -> bool;
    /// Each run's expansions (X), nodes (N) and expanding time in seconds.
    fn run_numbers(&self) -> Vec<(u64, usize, f64)>;
    /// Each run's planner as the paper writes it (`RRT`, `T-RRT`), in the order of
    /// [`Self::run_numbers`].
    fn run_names(&self) -> Vec<&'static str>;
    /// Fits the camera to the scene at `aspect`.
    fn fit_camera(&mut self, aspect: f32);
    /// The state in brief, as JSON: scene, seed, parameters and each run's
    /// [`summary`](super::run::PlannerRun::summary) (the browser page's status).
    fn summary(&self) -> serde_json::Value;
    /// The number of views (runs): one, two in compare mode.
    fn views(&self) -> usize;
    /// Run `k`'s frame (see [`ViewerState::frame_of`]).
    fn frame_of(&self, k: usize, height_px: u32, legend: bool) -> FrameDesc<'_>;
    /// How the 3-D views draw the trees.
    fn tree_style(&self) -> TreeStyle;
    /// Draws the trees as `style` says.
    fn set_tree_style(&mut self, style: TreeStyle);
    /// Plays back the path in a path JSON; its first invalid waypoint, named, where it has one
    /// (see [`ViewerState::load_path_json`]).
    fn load_path_json(
        &mut self,
        text: &str,
    ) -> Result<Option<String>, crate::planning::PathFileError>;
    /// How the scene a path JSON records compares with this one's (see
    /// [`ViewerState::check_path_scene`]).
    fn check_path_scene(
        &self,
        text: &str,
        force: bool,
    ) -> Result<crate::planning::SceneCheck, crate::planning::PathFileError>;
    /// This scene's name and file.
    fn scene_name(&self) -> crate::planning::SceneName;
    /// Names the file the loaded path came from (the playback panel shows it).
    fn set_path_file(&mut self, name: String);
    /// The side panel's contents and the shortcuts; a scene file asked for lands in `open`.
    fn controls_ui(
        &mut self,
        view: &mut ViewerUi,
        ui: &mut egui::Ui,
        open: &mut Option<String>,
    ) -> Actions;
    /// The 3-D views; returns the size in points of each.
    fn viewport_ui(
        &mut self,
        view: &mut ViewerUi,
        ui: &mut egui::Ui,
        viewports: &[egui::TextureId],
    ) -> egui::Vec2;
}

impl<P: ProblemUi> OpenViewer for ViewerState<P> {
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
    fn into_any(self: Box<Self>) -> Box<dyn Any> {
        self
    }
    fn algorithm(&self) -> PlannerId {
        ViewerState::algorithm(self)
    }
    fn seed(&self) -> u64 {
        ViewerState::seed(self)
    }
    fn is_comparing(&self) -> bool {
        ViewerState::is_comparing(self)
    }
    fn camera(&self) -> Camera {
        self.camera
    }
    fn set_camera(&mut self, camera: Camera) {
        self.camera = camera;
    }
    fn set_compare(&mut self, compare: bool) -> Result<(), ViewerError> {
        ViewerState::set_compare(self, compare)
    }
    fn set_versus(&mut self, versus: PlannerId) -> Result<(), ViewerError> {
        ViewerState::set_versus(self, versus)
    }
    fn set_tracing(&mut self, on: bool) {
        ViewerState::set_tracing(self, on)
    }
    fn update(&mut self) -> usize {
        ViewerState::update(self)
    }
    fn advance_playback(&mut self, dt_s: f64) {
        ViewerState::advance_playback(self, dt_s)
    }
    fn run(&mut self) {
        ViewerState::run(self)
    }
    fn is_busy(&self) -> bool {
        self.is_running() || self.is_playing()
    }
    fn is_planning(&self) -> bool {
        self.is_running()
    }
    fn run_numbers(&self) -> Vec<(u64, usize, f64)> {
        self.runs()
            .iter()
            .map(|r| {
                let s = r.stats();
                (s.expansions, s.nodes, s.elapsed_s)
            })
            .collect()
    }
    fn run_names(&self) -> Vec<&'static str> {
        self.runs()
            .iter()
            .map(|r| algorithm_title(r.algorithm()))
            .collect()
    }
    fn fit_camera(&mut self, aspect: f32) {
        ViewerState::fit_camera(self, aspect)
    }
    fn summary(&self) -> serde_json::Value {
        serde_json::json!({
            "scene": self.domain().name(),
            "source": self.domain().source(),
            "seed": self.seed(),
            "parameters": self.settings().to_json(),
            "runs": self.runs().iter().map(|r| r.summary()).collect::<Vec<_>>(),
        })
    }
    fn views(&self) -> usize {
        self.runs().len()
    }
    fn frame_of(&self, k: usize, height_px: u32, legend: bool) -> FrameDesc<'_> {
        ViewerState::frame_of(self, k, height_px, legend)
    }
    fn tree_style(&self) -> TreeStyle {
        self.tree_style
    }
    fn set_tree_style(&mut self, style: TreeStyle) {
        self.tree_style = style;
    }
    fn load_path_json(
        &mut self,
        text: &str,
    ) -> Result<Option<String>, crate::planning::PathFileError> {
        ViewerState::load_path_json(self, text)
    }
    fn check_path_scene(
        &self,
        text: &str,
        force: bool,
    ) -> Result<crate::planning::SceneCheck, crate::planning::PathFileError> {
        ViewerState::check_path_scene(self, text, force)
    }
    fn scene_name(&self) -> crate::planning::SceneName {
        ViewerState::scene_name(self)
    }
    fn set_path_file(&mut self, name: String) {
        ViewerState::set_path_file(self, name);
    }
    fn controls_ui(
        &mut self,
        view: &mut ViewerUi,
        ui: &mut egui::Ui,
        open: &mut Option<String>,
    ) -> Actions {
        let mut a = view.shortcuts(ui.ctx(), self);
        a.merge(view.panel_ui(ui, self, open));
        a
    }
    fn viewport_ui(
        &mut self,
        view: &mut ViewerUi,
        ui: &mut egui::Ui,
        viewports: &[egui::TextureId],
    ) -> egui::Vec2 {
        view.viewport_ui(ui, self, viewports)
    }
}

/// The viewer's state, for the kind of scene open.
pub struct Viewer(Box<dyn OpenViewer>);

/// Makes the viewer of a problem, paused, its settings tuned by `tune`.
struct MakeViewer<F> {
    algorithm: PlannerId,
    seed: u64,
    tune: F,
}

impl<F: FnOnce(Settings) -> Settings> MakeViewer<F> {
    fn make<K: ProblemUi>(self, problem: Drawn<K>) -> Result<Viewer, ViewerError> {
        let settings = (self.tune)(problem.settings());
        ViewerState::with_settings(problem, settings, self.algorithm, self.seed).map(Viewer::new)
    }
}

/// [`open`] from the core's list of kinds: the viewer's match on the kind of scene, which
/// does not compile until every kind has its [`ProblemUi`].
macro_rules! viewer_dispatch {
    ($( $variant:ident => $problem:ty ),+ $(,)?) => {
        /// The viewer of `scene`'s problem, drawn (its kind's `View`) and with its side
        /// panel (its `ProblemUi`).
        fn open<F: FnOnce(Settings) -> Settings>(
            scene: SceneFile,
            make: MakeViewer<F>,
        ) -> Result<Viewer, ViewerError> {
            match scene {
                $(
                    SceneFile::$variant(s) => {
                        make.make(Drawn::new(<$problem as Kind>::from_scene(s)?)?)
                    }
                )+
            }
        }
    };
}

flycrane_core::for_each_kind!(viewer_dispatch);

impl Viewer {
    /// The viewer of `state`.
    pub fn new<P: ProblemUi>(state: ViewerState<P>) -> Self {
        Self(Box::new(state))
    }

    /// The viewer on a scene of any kind, paused.
    pub fn for_scene(
        scene: SceneFile,
        algorithm: impl Into<PlannerId>,
        seed: u64,
    ) -> Result<Self, ViewerError> {
        Self::for_scene_with(scene, algorithm, seed, |s| s)
    }

    /// The viewer on a scene of any kind, paused, with the scene's settings as `tune` makes
    /// them (the command line's flags).
    pub fn for_scene_with(
        scene: SceneFile,
        algorithm: impl Into<PlannerId>,
        seed: u64,
        tune: impl FnOnce(Settings) -> Settings,
    ) -> Result<Self, ViewerError> {
        let algorithm = algorithm.into();
        open(
            scene,
            MakeViewer {
                algorithm,
                seed,
                tune,
            },
        )
    }

    /// The state, when a scene of problem `P` is open.
    pub fn state<P: ProblemUi>(&self) -> Option<&ViewerState<P>> {
        self.0.as_any().downcast_ref()
    }

    /// The state, mutably.
    pub fn state_mut<P: ProblemUi>(&mut self) -> Option<&mut ViewerState<P>> {
        self.0.as_any_mut().downcast_mut()
    }

    /// The state, taken out, when a scene of problem `P` is open.
    pub fn into_state<P: ProblemUi>(self) -> Option<ViewerState<P>> {
        self.0.into_any().downcast().ok().map(|b| *b)
    }

    /// The open viewer, whatever its kind.
    pub fn open(&self) -> &dyn OpenViewer {
        self.0.as_ref()
    }

    /// The open viewer, mutably.
    pub fn open_mut(&mut self) -> &mut dyn OpenViewer {
        self.0.as_mut()
    }

    /// Replaces the scene by the one in `path`, with new planners (the algorithm, seed,
    /// compare mode, camera and tree style kept, the new scene's `[planner]` settings), paused. On any
    /// error (unreadable or invalid file, an invalid start or goal) nothing changes and the
    /// error says why.
    pub fn open_scene(&mut self, path: &Path) -> Result<(), ViewerError> {
        self.open_scene_file(crate::kinds::load_any_file(path)?)
    }

    /// Replaces the scene by `scene`, as [`Viewer::open_scene`] does.
    pub fn open_scene_file(&mut self, scene: SceneFile) -> Result<(), ViewerError> {
        let mut next = Viewer::for_scene(scene, self.0.algorithm(), self.0.seed())?;
        next.0.set_compare(self.0.is_comparing())?;
        next.0.set_camera(self.0.camera());
        next.0.set_tree_style(self.0.tree_style());
        *self = next;
        Ok(())
    }

    /// Switches compare mode (see [`ViewerState::set_compare`]).
    pub fn set_compare(&mut self, compare: bool) -> Result<(), ViewerError> {
        self.0.set_compare(compare)
    }

    /// The planner beside the chosen one in compare mode (see [`ViewerState::set_versus`]).
    pub fn set_versus(&mut self, versus: impl Into<PlannerId>) -> Result<(), ViewerError> {
        let versus = versus.into();
        self.0.set_versus(versus)
    }

    /// Takes the planners' reports (see [`ViewerState::update`]).
    pub fn update(&mut self) -> usize {
        self.0.update()
    }

    /// Advances the playbacks.
    pub fn advance_playback(&mut self, dt_s: f64) {
        self.0.advance_playback(dt_s)
    }

    /// Expand continuously.
    pub fn run(&mut self) {
        self.0.run()
    }

    /// Whether a planner is expanding or a playback moving (the window redraws at once).
    pub fn is_busy(&self) -> bool {
        self.0.is_busy()
    }

    /// Whether a planner is expanding.
    pub fn is_planning(&self) -> bool {
        self.0.is_planning()
    }

    /// Each run's expansions (X), nodes (N) and expanding time in seconds.
    pub fn run_numbers(&self) -> Vec<(u64, usize, f64)> {
        self.0.run_numbers()
    }

    /// Each run's planner as the paper writes it (`RRT`, `T-RRT`).
    pub fn run_names(&self) -> Vec<&'static str> {
        self.0.run_names()
    }

    /// Fits the camera to the scene at `aspect`.
    pub fn fit_camera(&mut self, aspect: f32) {
        self.0.fit_camera(aspect)
    }

    /// The number of views (runs): one, two in compare mode.
    pub fn views(&self) -> usize {
        self.0.views()
    }

    /// Run `k`'s frame (see [`ViewerState::frame_of`]).
    pub fn frame_of(&self, k: usize, height_px: u32, legend: bool) -> FrameDesc<'_> {
        self.0.frame_of(k, height_px, legend)
    }
}
