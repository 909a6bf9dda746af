//! The desktop viewer's state, with no window in it: the scene and its frame builder, the
//! planner on its worker thread, the tree mirrored from the worker's node events (the drawn
//! segments only ever appended), the camera, the planner's settings and the live statistics.
//! The UI ([`super::ui`]) reads and changes it, the window ([`super::window`]) draws it; tests
//! drive it directly. It never waits on the planner: [`ViewerState::update`] takes what has
//! arrived.

use super::frame_builder::{FrameBuilder, FrameContent, TreeSegments};
use crate::bench::{Ranges, ranges};
use crate::model::Configuration;
use crate::planner::metrics::{arc_lengths, point_at};
use crate::planner::parameters::{Settings, parameter};
use crate::planner::smoothing::{self, Smoothing};
use crate::planner::worker::{Command, NodeEvent, Report, Status, Worker};
use crate::planner::{Algorithm, Limits, Outcome, Planner, StartError};
use crate::planning::Job;
use crate::render::{Camera, FrameDesc};
use crate::scene::Scene;
use crate::spaces::FlyCraneSpace;
use crate::validity::Inspection;
use std::path::Path;
use std::sync::Arc;
use std::sync::mpsc::{self, Receiver, TryRecvError};

/// The space the viewer's planner runs in (shared with the UI thread for costs and checks).
pub type ViewerSpace = Arc<FlyCraneSpace>;

/// Why the viewer cannot plan on a scene.
#[derive(Debug, thiserror::Error)]
pub enum ViewerError {
    /// The start or the goal is invalid.
    #[error("{scene}: {error}; run `flycrane check` on it for the reasons")]
    Start {
        /// The scene's source (file or built-in name).
        scene: String,
        /// Which end is invalid.
        error: StartError,
    },
}

/// Steps along the path of its profile (cost, tension and force ranges).
pub const PROFILE_STEPS: usize = 100;

/// One step of the path's profile (the paper's Fig. 6 for this path, and the cost).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfilePoint {
    /// The fraction of the path's length, 0..=1.
    pub fraction: f64,
    /// c(q), `None` where infeasible.
    pub cost: Option<f64>,
    /// Tension and force ranges, `None` where infeasible.
    pub ranges: Option<Ranges>,
}

/// Seconds a playback takes from the start of the path to its end.
pub const PLAYBACK_S: f64 = 8.0;

/// Where along the solution path the crane is shown.
#[derive(Clone, Debug, PartialEq)]
pub struct Playback {
    /// Arc length at each waypoint (the space's distance), from 0.
    arc: Vec<f64>,
    /// The fraction of the path's length travelled, 0..=1.
    pub fraction: f64,
    /// Moving on its own.
    pub playing: bool,
    /// Cost and ranges at [`PROFILE_STEPS`] evenly spaced steps.
    pub profile: Vec<ProfilePoint>,
}

/// The counters the side panel shows.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    /// Nodes in all trees (N).
    pub nodes: usize,
    /// Expansion attempts (X).
    pub expansions: u64,
    /// Each tree's temperature.
    pub temperatures: Vec<f64>,
    /// Lowest and highest node cost.
    pub cost_bounds: Option<(f64, f64)>,
    /// Uphill moves accepted.
    pub uphill_accepted: u64,
    /// Uphill moves rejected.
    pub uphill_rejected: u64,
    /// Time spent expanding, s.
    pub elapsed_s: f64,
    /// Expansions per second of expanding time.
    pub expansions_per_s: f64,
    /// The worker is expanding now.
    pub running: bool,
}

/// The viewer's state.
pub struct ViewerState {
    scene: Scene,
    builder: FrameBuilder,
    space: ViewerSpace,
    settings: Settings,
    seed: u64,
    worker: Worker<ViewerSpace>,
    /// Platform positions and costs of every node received, per tree (roots first).
    nodes: Vec<Vec<([f32; 3], f64)>>,
    tree: TreeSegments,
    generation: u64,
    status: Option<Status>,
    finished: Option<Outcome>,
    limits: Limits,
    path: Option<Vec<Configuration>>,
    /// The path smoothed by random shortcuts (by length), once its thread is done.
    smoothed: Option<Vec<Configuration>>,
    smoothing: Option<Receiver<Vec<Configuration>>>,
    show_smoothed: bool,
    playback: Option<Playback>,
    temperature_history: Vec<[f64; 2]>,
    /// The camera of the 3-D view.
    pub camera: Camera,
    /// A note for the user (a parameter that applies on reset, a refused value), shown once.
    pub notice: Option<String>,
}

fn position(q: &Configuration) -> [f32; 3] {
    [
        q.position.x as f32,
        q.position.y as f32,
        q.position.z as f32,
    ]
}

impl ViewerState {
    /// The viewer on `scene` with `algorithm` and `seed`, the scene's `[planner]` settings,
    /// the planner paused.
    pub fn new(scene: Scene, algorithm: Algorithm, seed: u64) -> Result<Self, ViewerError> {
        let job = Job::for_scene(&scene, algorithm, seed);
        let space: ViewerSpace = Arc::new(FlyCraneSpace::new(&scene));
        let builder = FrameBuilder::new(&scene);
        let camera = builder.camera(16.0 / 10.0);
        let (worker, nodes, limits) = spawn(&scene, &space, &job.settings, seed)?;
        Ok(Self {
            scene,
            builder,
            space,
            settings: job.settings,
            seed,
            worker,
            nodes,
            tree: TreeSegments::new(1),
            generation: 1,
            status: None,
            finished: None,
            limits,
            path: None,
            smoothed: None,
            smoothing: None,
            show_smoothed: true,
            playback: None,
            temperature_history: Vec::new(),
            camera,
            notice: None,
        })
    }

    /// The scene.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The planning space (shared with the worker).
    pub fn space(&self) -> &ViewerSpace {
        &self.space
    }

    /// The settings the next planner is made with (the live ones also hold now).
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The planner in use (or used at the next reset).
    pub fn algorithm(&self) -> Algorithm {
        self.settings.params.algorithm
    }

    /// The seed of the current planner (or of the next, after [`Self::set_seed`]).
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Expand continuously.
    pub fn run(&mut self) {
        self.worker.send(Command::Run);
    }

    /// Stop expanding.
    pub fn pause(&mut self) {
        self.worker.send(Command::Pause);
    }

    /// Run when paused, pause when running.
    pub fn toggle_run(&mut self) {
        if self.is_running() {
            self.pause();
        } else {
            self.run();
        }
    }

    /// `n` more expansions, then pause.
    pub fn step(&mut self, n: u64) {
        self.worker.send(Command::Step(n));
    }

    /// Whether the worker reported itself expanding.
    pub fn is_running(&self) -> bool {
        self.status.as_ref().is_some_and(|s| s.running)
    }

    /// A fresh planner (the settings, algorithm and seed now chosen), paused; the tree is
    /// cleared (the renderer's buffer starts over for the new tree's id).
    pub fn reset(&mut self) -> Result<(), ViewerError> {
        let (worker, nodes, limits) = spawn(&self.scene, &self.space, &self.settings, self.seed)?;
        self.worker = worker;
        self.nodes = nodes;
        self.limits = limits;
        self.generation += 1;
        self.tree = TreeSegments::new(self.generation);
        self.status = None;
        self.finished = None;
        self.path = None;
        self.smoothed = None;
        self.smoothing = None;
        self.playback = None;
        self.temperature_history.clear();
        Ok(())
    }

    /// Sets parameter `name` (checked against the parameter table). A live parameter goes to
    /// the running planner at once; the others apply at the next reset (a notice says so).
    pub fn set_parameter(&mut self, name: &str, value: f64) -> Result<(), String> {
        self.settings.set(name, value)?;
        match parameter(name) {
            Some(p) if p.live => self.worker.send(Command::SetParams(self.settings.params)),
            Some(p) => self.notice = Some(format!("{} applies at the next reset", p.symbol)),
            None => {}
        }
        Ok(())
    }

    /// Chooses RRT or T-RRT for the next reset.
    pub fn set_algorithm(&mut self, algorithm: Algorithm) {
        if self.settings.params.algorithm != algorithm {
            self.settings.params.algorithm = algorithm;
            self.notice = Some(format!("{} from the next reset", algorithm.name()));
        }
    }

    /// Chooses the seed for the next reset.
    pub fn set_seed(&mut self, seed: u64) {
        if self.seed != seed {
            self.seed = seed;
            self.notice = Some(format!("seed {seed} from the next reset"));
        }
    }

    /// Replaces the scene by the one in `path`, with a new planner (the algorithm and seed
    /// kept, the new scene's `[planner]` settings), paused. On any error (unreadable or
    /// invalid file, an invalid start or goal) nothing changes and the message says why.
    pub fn open_scene(&mut self, path: &Path) -> Result<(), String> {
        let scene = crate::scene::load_file(path).map_err(|e| e.to_string())?;
        let next =
            ViewerState::new(scene, self.algorithm(), self.seed).map_err(|e| e.to_string())?;
        let camera = self.camera;
        *self = next;
        self.camera = camera;
        Ok(())
    }

    /// Takes every report that has arrived (never waits): appends the new nodes to the drawn
    /// tree, keeps the latest status and, once, the outcome and the path. Returns the number
    /// of nodes appended.
    pub fn update(&mut self) -> usize {
        let mut added = 0;
        for report in self.worker.drain() {
            match report {
                Report::Nodes(batch) => {
                    added += batch.len();
                    for event in &batch {
                        self.add_node(event);
                    }
                }
                Report::Status(status) => {
                    if let Some(t) = status.temperatures.first() {
                        let x = status.expansions as f64;
                        if self.temperature_history.last().is_none_or(|p| p[0] < x) {
                            self.temperature_history.push([x, *t]);
                        }
                    }
                    self.status = Some(status);
                }
                Report::Finished(outcome, path) => {
                    self.finished = Some(outcome);
                    if let Some(p) = &path {
                        self.smoothing = Some(self.smooth_in_background(p.clone()));
                    }
                    self.path = path;
                    self.refresh_playback();
                }
            }
        }
        if let Some(rx) = &self.smoothing {
            match rx.try_recv() {
                Ok(smoothed) => {
                    self.smoothed = Some(smoothed);
                    self.smoothing = None;
                    self.refresh_playback();
                }
                Err(TryRecvError::Empty) => {}
                Err(TryRecvError::Disconnected) => self.smoothing = None,
            }
        }
        added
    }

    /// Smooths `path` by length on its own thread (the UI never waits for it).
    fn smooth_in_background(&self, path: Vec<Configuration>) -> Receiver<Vec<Configuration>> {
        let (tx, rx) = mpsc::channel();
        let space = Arc::clone(&self.space);
        let (resolution, seed) = (self.settings.params.edge_resolution, self.seed);
        // Where no thread can be made, the sender is dropped and the raw path stays shown.
        let _ = std::thread::Builder::new()
            .name("flycrane-smoothing".into())
            .spawn(move || {
                let smoothed = smoothing::shortcut(
                    &space,
                    &path,
                    resolution,
                    Smoothing::Length,
                    smoothing::DEFAULT_ATTEMPTS,
                    seed,
                );
                let _ = tx.send(smoothed);
            });
        rx
    }

    /// The playback of the path shown, keeping its place.
    fn refresh_playback(&mut self) {
        let fraction = self.playback.as_ref().map_or(0.5, |p| p.fraction);
        self.playback = self
            .path()
            .filter(|p| p.len() >= 2)
            .map(|p| self.playback_of(p));
        if let Some(p) = &mut self.playback {
            p.fraction = fraction;
        }
    }

    /// Whether the smoothed path (once there is one) is shown instead of the raw one.
    pub fn shows_smoothed(&self) -> bool {
        self.show_smoothed
    }

    /// Shows the smoothed path (when ready) or the raw one.
    pub fn set_show_smoothed(&mut self, smoothed: bool) {
        if self.show_smoothed != smoothed {
            self.show_smoothed = smoothed;
            self.refresh_playback();
        }
    }

    /// The raw path as the planner found it.
    pub fn raw_path(&self) -> Option<&[Configuration]> {
        self.path.as_deref()
    }

    /// The smoothed path, once its thread is done.
    pub fn smoothed_path(&self) -> Option<&[Configuration]> {
        self.smoothed.as_deref()
    }

    fn playback_of(&self, path: &[Configuration]) -> Playback {
        let arc = arc_lengths(&self.space, path);
        let total = arc.last().copied().unwrap_or(0.0);
        let profile = (0..PROFILE_STEPS)
            .map(|k| {
                let fraction = k as f64 / (PROFILE_STEPS - 1) as f64;
                let q = point_at(&self.space, path, &arc, fraction * total).1;
                let report = self.inspect(&q);
                ProfilePoint {
                    fraction,
                    cost: report.cost,
                    ranges: ranges(&report),
                }
            })
            .collect();
        Playback {
            arc,
            fraction: 0.5,
            playing: false,
            profile,
        }
    }

    fn add_node(&mut self, event: &NodeEvent<Configuration>) {
        if self.nodes.len() <= event.tree {
            self.nodes.resize(event.tree + 1, Vec::new());
        }
        let child = (position(&event.state), event.cost);
        let tree = &mut self.nodes[event.tree];
        if let Some(&parent) = tree.get(event.parent as usize) {
            self.tree.push_edge(parent, child);
        }
        tree.push(child);
    }

    /// Nodes received so far, roots included (equals the planner's N once the reports are in).
    pub fn nodes_drawn(&self) -> usize {
        self.nodes.iter().map(Vec::len).sum()
    }

    /// The drawn tree's segments.
    pub fn tree(&self) -> &TreeSegments {
        &self.tree
    }

    /// The latest status from the worker.
    pub fn status(&self) -> Option<&Status> {
        self.status.as_ref()
    }

    /// How the search ended, once it has.
    pub fn finished(&self) -> Option<Outcome> {
        self.finished
    }

    /// The outcome in words (`solved`, `stopped by the limit of …`).
    pub fn outcome_text(&self) -> Option<String> {
        self.finished.map(|o| match o {
            Outcome::Solved => "solved".to_string(),
            other => format!("stopped by {}", other.describe(&self.limits)),
        })
    }

    /// The solution path shown: smoothed once ready (unless the raw one is asked for), else
    /// raw.
    pub fn path(&self) -> Option<&[Configuration]> {
        match (&self.smoothed, self.show_smoothed) {
            (Some(s), true) => Some(s),
            _ => self.path.as_deref(),
        }
    }

    /// The path's playback, once there is a path of two waypoints or more.
    pub fn playback(&self) -> Option<&Playback> {
        self.playback.as_ref()
    }

    /// Moves the shown configuration to `fraction` (0..=1) of the path's length.
    pub fn set_playback(&mut self, fraction: f64) {
        if let Some(p) = &mut self.playback {
            p.fraction = fraction.clamp(0.0, 1.0);
        }
    }

    /// Plays (from the start when at the end) or pauses the playback.
    pub fn toggle_playback(&mut self) {
        if let Some(p) = &mut self.playback {
            p.playing = !p.playing;
            if p.playing && p.fraction >= 1.0 {
                p.fraction = 0.0;
            }
        }
    }

    /// Advances a playing playback by `dt_s` seconds (it stops at the path's end).
    pub fn advance_playback(&mut self, dt_s: f64) {
        if let Some(p) = &mut self.playback
            && p.playing
        {
            p.fraction = (p.fraction + dt_s / PLAYBACK_S).min(1.0);
            p.playing = p.fraction < 1.0;
        }
    }

    /// The configuration the crane is drawn at: the playback's place on the path, else the
    /// start.
    pub fn shown_configuration(&self) -> Configuration {
        match (self.path(), &self.playback) {
            (Some(path), Some(p)) => {
                let total = p.arc.last().copied().unwrap_or(0.0);
                point_at(&self.space, path, &p.arc, p.fraction * total).1
            }
            _ => self.scene.start,
        }
    }

    /// Statics, tension and thrust ranges, cost and violations at `q` (what `inspect` prints).
    pub fn inspect(&self, q: &Configuration) -> Inspection {
        self.space.validator().inspect(q)
    }

    /// (expansions X, temperature of the start tree) after each batch.
    pub fn temperature_history(&self) -> &[[f64; 2]] {
        &self.temperature_history
    }

    /// The live statistics.
    pub fn stats(&self) -> Stats {
        let Some(s) = &self.status else {
            return Stats {
                nodes: self.nodes_drawn(),
                ..Stats::default()
            };
        };
        let elapsed_s = s.elapsed.as_secs_f64();
        Stats {
            nodes: s.nodes,
            expansions: s.expansions,
            temperatures: s.temperatures.clone(),
            cost_bounds: (s.cost_bounds.0 <= s.cost_bounds.1).then_some(s.cost_bounds),
            uphill_accepted: s.counters.uphill_accepted,
            uphill_rejected: s.counters.uphill_rejected,
            elapsed_s,
            expansions_per_s: if elapsed_s > 0.0 {
                s.expansions as f64 / elapsed_s
            } else {
                0.0
            },
            running: s.running,
        }
    }

    /// Fits the camera to the scene at `aspect` (width / height).
    pub fn fit_camera(&mut self, aspect: f32) {
        let (min, max) = self.builder.view_box();
        self.camera.fit_box(min, max, aspect);
    }

    /// The frame to draw at `height_px` pixels tall: the scene, the tree, the path and the
    /// crane ([`Self::shown_configuration`]), with the overlay's legends when `legend`.
    pub fn frame(&self, height_px: u32, legend: bool) -> FrameDesc<'_> {
        let content = FrameContent {
            camera: self.camera,
            crane_at: Some(self.shown_configuration()),
            tree: Some(&self.tree),
            path: self.path(),
            status: legend.then(Vec::new),
            height_px,
        };
        self.builder.frame(&content)
    }

    /// Stops the worker and hands its planner back (tests look at its parameters).
    pub fn into_planner(self) -> Option<Planner<ViewerSpace>> {
        self.worker.stop()
    }
}

/// A paused worker with a new planner, the roots of its trees, its limits.
#[allow(clippy::type_complexity)]
fn spawn(
    scene: &Scene,
    space: &ViewerSpace,
    settings: &Settings,
    seed: u64,
) -> Result<(Worker<ViewerSpace>, Vec<Vec<([f32; 3], f64)>>, Limits), ViewerError> {
    let planner = Planner::new(
        Arc::clone(space),
        scene.start,
        scene.goal,
        settings.params,
        seed,
    )
    .map_err(|error| ViewerError::Start {
        scene: scene.source.clone(),
        error,
    })?;
    let roots = planner
        .trees()
        .iter()
        .map(|t| {
            t.nodes()
                .iter()
                .map(|n| (position(&n.state), n.cost))
                .collect()
        })
        .collect();
    let limits = settings.limits();
    Ok((Worker::spawn(planner, limits), roots, limits))
}
