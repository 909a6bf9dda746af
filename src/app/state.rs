//! The desktop viewer's state, with no window in it: the scene (a [`Problem`]), the start and
//! goal being planned between (editable), one planner run on its worker thread — or two, RRT
//! beside T-RRT, in compare mode — each with its tree mirrored from the worker's node events
//! (the drawn segments only ever appended), its path and playback; the camera the views share,
//! the planner's settings and the live statistics. The UI ([`super::ui`]) reads and changes
//! it, the window ([`super::window`]) draws it; tests drive it directly. It never waits on a
//! planner: [`ViewerState::update`] takes what has arrived.

use super::frame_builder::{TreeSegments, share_scale};
use crate::bench::Ranges;
use crate::model::Configuration;
use crate::planner::metrics::{PathMetrics, arc_lengths, path_metrics, point_at};
use crate::planner::parameters::{ParameterError, Settings, lookup};
use crate::planner::smoothing::{self, Smoothing};
use crate::planner::trace::StepTrace;
use crate::planner::worker::{Command, NodeEvent, Report, Status, Worker};
use crate::planner::{Algorithm, Limits, Outcome, Planner, Space, StartError};
use crate::problem::{FlyCraneProblem, Moment, Problem, StateOf, StepPoints};
use crate::render::{Camera, FrameDesc};
use crate::scene::Scene;
use crate::validity::Inspection;
use std::sync::Arc;
use std::sync::mpsc::{self, Receiver, TryRecvError};

/// The space the viewer's planners run in (shared with the UI thread for costs and checks).
pub type SharedSpace<D> = Arc<<D as Problem>::Space>;

/// The FlyCrane viewer's space.
pub type ViewerSpace = SharedSpace<FlyCraneProblem>;

/// Why the viewer cannot plan on a scene.
#[derive(Debug, thiserror::Error)]
pub enum ViewerError {
    /// The start or the goal is invalid.
    #[error("{scene}: {error}: {}", reasons.join("; "))]
    Start {
        /// The scene's source (file or built-in name).
        scene: String,
        /// Which end is invalid.
        error: StartError,
        /// What it violates.
        reasons: Vec<String>,
    },
    /// The scene file cannot be loaded.
    #[error(transparent)]
    Scene(#[from] crate::scene::SceneError),
    /// The scene cannot become a problem.
    #[error(transparent)]
    Kind(#[from] crate::kinds::KindError),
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
    /// Tension and force ranges, `None` where infeasible (or where the domain has none).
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

/// The planner's name as the paper writes it: `RRT`, `T-RRT`.
pub fn algorithm_title(algorithm: Algorithm) -> &'static str {
    match algorithm {
        Algorithm::Rrt => "RRT",
        Algorithm::Trrt => "T-RRT",
    }
}

/// Which end of the problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// The start.
    Start = 0,
    /// The goal.
    Goal = 1,
}

impl End {
    /// `start` or `goal`.
    pub fn name(self) -> &'static str {
        match self {
            End::Start => "start",
            End::Goal => "goal",
        }
    }
}

/// One planner on its worker thread and what it has shown so far.
pub struct PlannerRun<D: Problem> {
    algorithm: Algorithm,
    worker: Worker<SharedSpace<D>>,
    /// Drawn positions and costs of every node received, per tree (roots first).
    nodes: Vec<Vec<([f32; 3], f64)>>,
    tree: TreeSegments,
    status: Option<Status>,
    finished: Option<Outcome>,
    limits: Limits,
    path: Option<Vec<StateOf<D>>>,
    /// The path smoothed by random shortcuts (by length), once its thread is done.
    smoothed: Option<Vec<StateOf<D>>>,
    smoothing: Option<Receiver<Vec<StateOf<D>>>>,
    playback: Option<Playback>,
    /// avgC, maxC, MW, IC and length of the path shown.
    metrics: Option<PathMetrics>,
    temperature_history: Vec<[f64; 2]>,
    /// The last expansion's trace, in step-by-step mode.
    trace: Option<StepTrace<StateOf<D>>>,
}

impl<D: Problem> PlannerRun<D> {
    /// avgC, maxC, MW, IC and length (DESIGN.md §5) of the path shown, once there is one.
    pub fn metrics(&self) -> Option<&PathMetrics> {
        self.metrics.as_ref()
    }

    /// The last expansion's trace (q_rand, q_near, q_new, the transition test, the
    /// temperatures), once a step was made in step-by-step mode.
    pub fn trace(&self) -> Option<&StepTrace<StateOf<D>>> {
        self.trace.as_ref()
    }

    /// RRT or T-RRT.
    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }

    /// The drawn tree's segments.
    pub fn tree(&self) -> &TreeSegments {
        &self.tree
    }

    /// Nodes received so far, roots included (equals the planner's N once the reports are in).
    pub fn nodes_drawn(&self) -> usize {
        self.nodes.iter().map(Vec::len).sum()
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

    /// The raw path as the planner found it.
    pub fn raw_path(&self) -> Option<&[StateOf<D>]> {
        self.path.as_deref()
    }

    /// The smoothed path, once its thread is done.
    pub fn smoothed_path(&self) -> Option<&[StateOf<D>]> {
        self.smoothed.as_deref()
    }

    /// The path shown: smoothed when asked and ready, else raw.
    fn path_shown(&self, smoothed: bool) -> Option<&[StateOf<D>]> {
        match (&self.smoothed, smoothed) {
            (Some(s), true) => Some(s),
            _ => self.path.as_deref(),
        }
    }

    /// The path's playback, once there is a path of two waypoints or more.
    pub fn playback(&self) -> Option<&Playback> {
        self.playback.as_ref()
    }

    /// (expansions X, temperature of the start tree) after each batch.
    pub fn temperature_history(&self) -> &[[f64; 2]] {
        &self.temperature_history
    }

    /// Whether the worker reported itself expanding.
    pub fn is_running(&self) -> bool {
        self.status.as_ref().is_some_and(|s| s.running)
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

    fn add_node(&mut self, domain: &D, event: &NodeEvent<StateOf<D>>) {
        if self.nodes.len() <= event.tree {
            self.nodes.resize(event.tree + 1, Vec::new());
        }
        let child = (domain.node_point(&event.state), event.cost);
        let tree = &mut self.nodes[event.tree];
        if let Some(&parent) = tree.get(event.parent as usize) {
            self.tree.push_edge(parent, child);
        }
        tree.push(child);
    }

    /// The configuration a fraction of the way along the shown path, if there is one.
    fn shown(&self, space: &SharedSpace<D>, smoothed: bool) -> Option<StateOf<D>> {
        let (path, p) = (self.path_shown(smoothed)?, self.playback.as_ref()?);
        let total = p.arc.last().copied().unwrap_or(0.0);
        Some(point_at(space, path, &p.arc, p.fraction * total).1)
    }
}

/// The viewer's state.
pub struct ViewerState<D: Problem = FlyCraneProblem> {
    domain: D,
    settings: Settings,
    seed: u64,
    /// The start and goal the next planner is made with (the scene's, or edited).
    ends: [StateOf<D>; 2],
    /// What each end violates (empty: valid).
    end_violations: [Vec<String>; 2],
    /// One run, or RRT and T-RRT in compare mode.
    runs: Vec<PlannerRun<D>>,
    compare: bool,
    /// Step-by-step mode: the planners trace each expansion.
    tracing: bool,
    generation: u64,
    show_smoothed: bool,
    /// The camera of the 3-D view (both views in compare mode).
    pub camera: Camera,
    /// A note for the user (a parameter that applies on reset, a refused value), shown once.
    pub notice: Option<String>,
}

impl ViewerState<FlyCraneProblem> {
    /// The viewer on the FlyCrane `scene` with `algorithm` and `seed`, the scene's `[planner]`
    /// settings, the planner paused.
    pub fn new(scene: Scene, algorithm: Algorithm, seed: u64) -> Result<Self, ViewerError> {
        Self::with_domain(FlyCraneProblem::new(scene), algorithm, seed)
    }

    /// The scene.
    pub fn scene(&self) -> &Scene {
        self.domain.scene()
    }

    /// Statics, tension and thrust ranges, cost and violations at `q` (what `inspect` prints).
    pub fn inspect(&self, q: &Configuration) -> Inspection {
        self.domain.inspect(q)
    }
}

impl<D: Problem> ViewerState<D> {
    /// The viewer on `domain` with `algorithm` and `seed`, the scene's `[planner]` settings,
    /// the planner paused.
    pub fn with_domain(domain: D, algorithm: Algorithm, seed: u64) -> Result<Self, ViewerError> {
        let settings = domain.settings();
        Self::with_settings(domain, settings, algorithm, seed)
    }

    /// The viewer on `domain` with `settings` (the scene's with the caller's on top),
    /// `algorithm` and `seed`, the planner paused.
    pub fn with_settings(
        domain: D,
        mut settings: Settings,
        algorithm: Algorithm,
        seed: u64,
    ) -> Result<Self, ViewerError> {
        settings.params.algorithm = algorithm;
        let ends = domain.ends();
        let run = spawn(&domain, &ends, &settings, algorithm, seed, 1)?;
        Ok(Self {
            camera: domain.camera(16.0 / 10.0),
            settings,
            seed,
            end_violations: [Vec::new(), Vec::new()],
            ends,
            runs: vec![run],
            compare: false,
            tracing: false,
            generation: 1,
            show_smoothed: true,
            notice: None,
            domain,
        })
    }

    /// The scene, as the viewer sees it.
    pub fn domain(&self) -> &D {
        &self.domain
    }

    /// The planning space (shared with the workers).
    pub fn space(&self) -> &SharedSpace<D> {
        self.domain.space()
    }

    /// The settings the next planner is made with (the live ones also hold now).
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The planner chosen (used at the next reset outside compare mode).
    pub fn algorithm(&self) -> Algorithm {
        self.settings.params.algorithm
    }

    /// The seed of the current planners (or of the next, after [`Self::set_seed`]).
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The runs: one, or RRT then T-RRT in compare mode.
    pub fn runs(&self) -> &[PlannerRun<D>] {
        &self.runs
    }

    /// Whether RRT and T-RRT run side by side.
    pub fn is_comparing(&self) -> bool {
        self.compare
    }

    /// Switches compare mode: RRT and T-RRT on the same scene, start, goal and seed, side by
    /// side; or back to the chosen planner alone. The runs start afresh, paused.
    pub fn set_compare(&mut self, compare: bool) -> Result<(), ViewerError> {
        if self.compare == compare {
            return Ok(());
        }
        self.compare = compare;
        self.reset()
    }

    /// Whether step-by-step mode is on.
    pub fn is_tracing(&self) -> bool {
        self.tracing
    }

    /// Step-by-step mode: each expansion is traced (q_rand, q_near, q_new, the transition
    /// test's branch, the temperatures) and the last one shown, with its caption; off, the
    /// planners record nothing.
    pub fn set_tracing(&mut self, on: bool) {
        self.tracing = on;
        self.send(Command::SetTracing(on));
        if !on {
            for run in &mut self.runs {
                run.trace = None;
            }
        }
    }

    fn send(&self, command: Command) {
        for run in &self.runs {
            run.worker.send(command);
        }
    }

    /// Expand continuously.
    pub fn run(&mut self) {
        self.send(Command::Run);
    }

    /// Stop expanding.
    pub fn pause(&mut self) {
        self.send(Command::Pause);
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
        self.send(Command::Step(n));
    }

    /// Whether a worker reported itself expanding.
    pub fn is_running(&self) -> bool {
        self.runs.iter().any(PlannerRun::is_running)
    }

    /// Fresh planners (the settings, algorithm, start, goal and seed now chosen), paused; the
    /// trees are cleared (the renderer's buffer starts over for each new tree's id). With an
    /// invalid start or goal nothing changes and the error says which.
    pub fn reset(&mut self) -> Result<(), ViewerError> {
        let algorithms = if self.compare {
            vec![Algorithm::Rrt, Algorithm::Trrt]
        } else {
            vec![self.algorithm()]
        };
        let mut runs = Vec::with_capacity(algorithms.len());
        for algorithm in algorithms {
            self.generation += 1;
            runs.push(spawn(
                &self.domain,
                &self.ends,
                &self.settings,
                algorithm,
                self.seed,
                self.generation,
            )?);
        }
        self.runs = runs;
        if self.tracing {
            self.send(Command::SetTracing(true));
        }
        Ok(())
    }

    /// Sets parameter `name` (checked against the parameter table). A live parameter goes to
    /// the running planners at once; the others apply at the next reset (a notice says so).
    pub fn set_parameter(&mut self, name: &str, value: f64) -> Result<(), ParameterError> {
        let p = lookup(name)?;
        self.settings.set(name, value)?;
        if p.live {
            for run in &self.runs {
                let mut params = self.settings.params;
                params.algorithm = run.algorithm;
                run.worker.send(Command::SetParams(params));
            }
        } else {
            self.notice = Some(format!("{} applies at the next reset", p.symbol));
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

    /// The start or the goal the next planner is made with.
    pub fn end(&self, end: End) -> &StateOf<D> {
        &self.ends[end as usize]
    }

    /// What `end` violates, in words (empty where it is valid).
    pub fn end_violations(&self, end: End) -> &[String] {
        &self.end_violations[end as usize]
    }

    /// Moves `end` to `s` (drawn at once, red while invalid; planned from at the next reset).
    pub fn set_end(&mut self, end: End, s: StateOf<D>) {
        self.end_violations[end as usize] = self.domain.violations(&s);
        self.ends[end as usize] = s;
        self.notice = Some(format!("{} edited: applies at the next reset", end.name()));
    }

    /// Puts `end` back where the scene has it.
    pub fn restore_end(&mut self, end: End) {
        let s = self.domain.ends()[end as usize].clone();
        self.set_end(end, s);
    }

    /// Takes every report that has arrived (never waits): appends the new nodes to the drawn
    /// trees, keeps the latest status and, once, the outcome and the path. Returns the number
    /// of nodes appended.
    pub fn update(&mut self) -> usize {
        let mut added = 0;
        for k in 0..self.runs.len() {
            added += self.update_run(k);
        }
        if self.runs.len() > 1 {
            // One colour scale for the trees side by side: the same colour, the same cost.
            let mut trees: Vec<_> = self.runs.iter_mut().map(|r| &mut r.tree).collect();
            share_scale(&mut trees);
        }
        added
    }

    fn update_run(&mut self, k: usize) -> usize {
        let mut added = 0;
        let reports = self.runs[k].worker.drain();
        for report in reports {
            let run = &mut self.runs[k];
            match report {
                Report::Nodes(batch) => {
                    added += batch.len();
                    for event in &batch {
                        run.add_node(&self.domain, event);
                    }
                }
                Report::Status(status) => {
                    if let Some(t) = status.temperatures.first() {
                        let x = status.expansions as f64;
                        if run.temperature_history.last().is_none_or(|p| p[0] < x) {
                            run.temperature_history.push([x, *t]);
                        }
                    }
                    run.status = Some(status);
                }
                Report::Finished(outcome, path) => {
                    run.finished = Some(outcome);
                    if let Some(p) = &path {
                        run.smoothing = Some(smooth_in_background(
                            self.domain.space(),
                            &self.settings,
                            self.seed,
                            p.clone(),
                        ));
                    }
                    run.path = path;
                    self.refresh_playback(k);
                }
                Report::Trace(trace) => run.trace = Some(trace),
            }
        }
        let run = &mut self.runs[k];
        if let Some(rx) = &run.smoothing {
            match rx.try_recv() {
                Ok(smoothed) => {
                    run.smoothed = Some(smoothed);
                    run.smoothing = None;
                    self.refresh_playback(k);
                }
                Err(TryRecvError::Empty) => {}
                Err(TryRecvError::Disconnected) => run.smoothing = None,
            }
        }
        added
    }

    /// Run `k`'s playback of the path it shows, keeping the shared place along the paths.
    fn refresh_playback(&mut self, k: usize) {
        let (fraction, playing) = self
            .runs
            .iter()
            .find_map(|r| r.playback.as_ref())
            .map_or((0.5, false), |p| (p.fraction, p.playing));
        let path = self.runs[k].path_shown(self.show_smoothed);
        let resolution = self.settings.params.edge_resolution;
        let metrics = path.map(|p| path_metrics(self.domain.space(), p, resolution));
        let playback = path.filter(|p| p.len() >= 2).map(|p| self.playback_of(p));
        let run = &mut self.runs[k];
        run.playback = playback;
        run.metrics = metrics;
        if let Some(p) = &mut run.playback {
            p.fraction = fraction;
            p.playing = playing;
        }
    }

    fn playback_of(&self, path: &[StateOf<D>]) -> Playback {
        let space = self.domain.space();
        let arc = arc_lengths(space, path);
        let total = arc.last().copied().unwrap_or(0.0);
        let profile = (0..PROFILE_STEPS)
            .map(|k| {
                let fraction = k as f64 / (PROFILE_STEPS - 1) as f64;
                let q = point_at(space, path, &arc, fraction * total).1;
                ProfilePoint {
                    fraction,
                    cost: self.domain.cost(&q),
                    ranges: self.domain.ranges(&q),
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

    /// Whether the smoothed paths (once there are) are shown instead of the raw ones.
    pub fn shows_smoothed(&self) -> bool {
        self.show_smoothed
    }

    /// Shows the smoothed paths (when ready) or the raw ones.
    pub fn set_show_smoothed(&mut self, smoothed: bool) {
        if self.show_smoothed != smoothed {
            self.show_smoothed = smoothed;
            for k in 0..self.runs.len() {
                self.refresh_playback(k);
            }
        }
    }

    /// The first run (the only one outside compare mode).
    fn primary(&self) -> &PlannerRun<D> {
        &self.runs[0]
    }

    /// The first run's raw path.
    pub fn raw_path(&self) -> Option<&[StateOf<D>]> {
        self.primary().raw_path()
    }

    /// The first run's smoothed path, once its thread is done.
    pub fn smoothed_path(&self) -> Option<&[StateOf<D>]> {
        self.primary().smoothed_path()
    }

    /// The first run's nodes received so far.
    pub fn nodes_drawn(&self) -> usize {
        self.primary().nodes_drawn()
    }

    /// The first run's drawn tree.
    pub fn tree(&self) -> &TreeSegments {
        self.primary().tree()
    }

    /// The first run's latest status.
    pub fn status(&self) -> Option<&Status> {
        self.primary().status()
    }

    /// How the first run's search ended, once it has.
    pub fn finished(&self) -> Option<Outcome> {
        self.primary().finished()
    }

    /// The first run's outcome in words.
    pub fn outcome_text(&self) -> Option<String> {
        self.primary().outcome_text()
    }

    /// The first run's path shown: smoothed once ready (unless the raw one is asked for),
    /// else raw.
    pub fn path(&self) -> Option<&[StateOf<D>]> {
        self.primary().path_shown(self.show_smoothed)
    }

    /// Run `k`'s path shown.
    pub fn path_of(&self, k: usize) -> Option<&[StateOf<D>]> {
        self.runs.get(k)?.path_shown(self.show_smoothed)
    }

    /// The first run's playback.
    pub fn playback(&self) -> Option<&Playback> {
        self.primary().playback()
    }

    /// Moves every shown configuration to `fraction` (0..=1) of its path's length.
    pub fn set_playback(&mut self, fraction: f64) {
        for p in self.runs.iter_mut().filter_map(|r| r.playback.as_mut()) {
            p.fraction = fraction.clamp(0.0, 1.0);
        }
    }

    /// Plays (from the start when at the end) or pauses the playbacks.
    pub fn toggle_playback(&mut self) {
        for p in self.runs.iter_mut().filter_map(|r| r.playback.as_mut()) {
            p.playing = !p.playing;
            if p.playing && p.fraction >= 1.0 {
                p.fraction = 0.0;
            }
        }
    }

    /// Advances playing playbacks by `dt_s` seconds (each stops at its path's end).
    pub fn advance_playback(&mut self, dt_s: f64) {
        for p in self.runs.iter_mut().filter_map(|r| r.playback.as_mut()) {
            if p.playing {
                p.fraction = (p.fraction + dt_s / PLAYBACK_S).min(1.0);
                p.playing = p.fraction < 1.0;
            }
        }
    }

    /// Whether a playback is moving.
    pub fn is_playing(&self) -> bool {
        self.runs
            .iter()
            .any(|r| r.playback.as_ref().is_some_and(|p| p.playing))
    }

    /// The configuration the first run's crane is drawn at: the playback's place on its
    /// path, else the start.
    pub fn shown_configuration(&self) -> StateOf<D> {
        self.shown_of(0)
    }

    /// Run `k`'s shown configuration.
    pub fn shown_of(&self, k: usize) -> StateOf<D> {
        self.runs
            .get(k)
            .and_then(|r| r.shown(self.domain.space(), self.show_smoothed))
            .unwrap_or_else(|| self.ends[0].clone())
    }

    /// The first run's temperature history.
    pub fn temperature_history(&self) -> &[[f64; 2]] {
        self.primary().temperature_history()
    }

    /// The first run's live statistics.
    pub fn stats(&self) -> Stats {
        self.primary().stats()
    }

    /// Fits the camera to the scene at `aspect` (width / height).
    pub fn fit_camera(&mut self, aspect: f32) {
        let (min, max) = self.domain.view_box();
        self.camera.fit_box(min, max, aspect);
    }

    /// The first run's frame at `height_px` pixels tall (see [`Self::frame_of`]).
    pub fn frame(&self, height_px: u32, legend: bool) -> FrameDesc<'_> {
        self.frame_of(0, height_px, legend)
    }

    /// Run `k`'s frame at `height_px` pixels tall: the scene, its tree, its path and the
    /// crane at its shown configuration, the start and goal being planned between (red where
    /// invalid), with the overlay's legends when `legend`.
    pub fn frame_of(&self, k: usize, height_px: u32, legend: bool) -> FrameDesc<'_> {
        let k = k.min(self.runs.len() - 1);
        let run = &self.runs[k];
        let status = legend.then(|| {
            if self.compare {
                vec![format!(
                    "{} · seed {}",
                    algorithm_title(run.algorithm),
                    self.seed
                )]
            } else {
                Vec::new()
            }
        });
        self.domain.frame(&Moment {
            camera: self.camera,
            shown: Some(self.shown_of(k)),
            ends: [
                (&self.ends[0], self.end_violations[0].is_empty()),
                (&self.ends[1], self.end_violations[1].is_empty()),
            ],
            tree: Some(&run.tree),
            path: run.path_shown(self.show_smoothed),
            status,
            height_px,
            step: run.trace.as_ref().map(|t| StepPoints {
                q_rand: t.q_rand.clone(),
                q_near: t.extension.q_near.clone(),
                q_new: t.extension.q_new.clone(),
            }),
        })
    }

    /// Stops the workers and hands the first planner back (tests look at its parameters).
    pub fn into_planner(self) -> Option<Planner<SharedSpace<D>>> {
        self.runs.into_iter().next()?.worker.stop()
    }
}

/// Smooths `path` by length on its own thread (the UI never waits for it).
fn smooth_in_background<S: Space + 'static>(
    space: &Arc<S>,
    settings: &Settings,
    seed: u64,
    path: Vec<S::State>,
) -> Receiver<Vec<S::State>> {
    let (tx, rx) = mpsc::channel();
    let space = Arc::clone(space);
    let resolution = settings.params.edge_resolution;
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

/// A paused worker with a new `algorithm` planner from `ends[0]` to `ends[1]`, its trees'
/// roots drawn; `id` names its tree for the renderer.
fn spawn<D: Problem>(
    domain: &D,
    ends: &[StateOf<D>; 2],
    settings: &Settings,
    algorithm: Algorithm,
    seed: u64,
    id: u64,
) -> Result<PlannerRun<D>, ViewerError> {
    let mut params = settings.params;
    params.algorithm = algorithm;
    let planner = Planner::new(
        Arc::clone(domain.space()),
        ends[0].clone(),
        ends[1].clone(),
        params,
        seed,
    )
    .map_err(|error| {
        let end = match error {
            StartError::InvalidStart => &ends[0],
            StartError::InvalidGoal => &ends[1],
        };
        ViewerError::Start {
            scene: domain.source().to_string(),
            error,
            reasons: domain.violations(end),
        }
    })?;
    let nodes = planner
        .trees()
        .iter()
        .map(|t| {
            t.nodes()
                .iter()
                .map(|n| (domain.node_point(&n.state), n.cost))
                .collect()
        })
        .collect();
    let limits = settings.limits();
    Ok(PlannerRun {
        algorithm,
        worker: Worker::spawn(planner, limits),
        nodes,
        tree: TreeSegments::new(id),
        status: None,
        finished: None,
        limits,
        path: None,
        smoothed: None,
        smoothing: None,
        playback: None,
        metrics: None,
        temperature_history: Vec::new(),
        trace: None,
    })
}
