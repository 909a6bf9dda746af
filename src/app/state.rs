//! The desktop viewer's state, with no window in it: the scene (a [`Problem`]), the start and
//! goal being planned between (editable), one planner run on its worker thread — or two, RRT
//! beside T-RRT, in compare mode — the camera the views share and the planner's settings.
//! Each run ([`PlannerRun`], in [`super::run`]) mirrors its tree from the worker's node events
//! (the drawn segments only ever appended) and keeps its path, its playback
//! ([`super::playback`]) and its live statistics; what the state shows of them, and their
//! frames, is in `state/shown.rs`. The UI ([`super::ui`]) reads and changes it, the window
//! ([`super::window`]) draws it; tests drive it directly. It never waits on a planner:
//! [`ViewerState::update`] takes what has arrived.

use crate::planner::parameters::{ParameterError, Settings, lookup};
use crate::planner::worker::Command;
use crate::planner::{Algorithm, Planner, StartError};
use crate::planners::PlannerId;
use crate::problem::StateOf;
use crate::render::Camera;
use crate::views::share_scale;
use crate::views::{Drawn, TreeStyle, View};

pub use super::playback::{PLAYBACK_S, PROFILE_STEPS, Playback, ProfilePoint};
pub use super::run::{PlannerRun, SharedSpace, Stats, algorithm_title};

mod path_file;
mod shown;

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
    /// A planner parameter cannot take the value asked for.
    #[error(transparent)]
    Parameter(#[from] crate::planner::parameters::ParameterError),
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

/// The viewer's state.
pub struct ViewerState<D: View> {
    domain: Drawn<D>,
    settings: Settings,
    /// The left planner's settings in compare mode (each side has its own).
    versus_settings: Settings,
    seed: u64,
    /// The start and goal the next planner is made with (the scene's, or edited).
    ends: [StateOf<D>; 2],
    /// What each end violates (empty: valid).
    end_violations: [Vec<String>; 2],
    /// One run, or two in compare mode: `versus` beside the chosen planner.
    runs: Vec<PlannerRun<D>>,
    compare: bool,
    /// The planner on the left in compare mode (RRT unless chosen).
    versus: PlannerId,
    /// The planner (the right one in compare mode).
    planner: PlannerId,
    /// Step-by-step mode: the planners trace each expansion.
    tracing: bool,
    generation: u64,
    show_smoothed: bool,
    /// The camera of the 3-D view (both views in compare mode).
    pub camera: Camera,
    /// A note for the user (a parameter that applies on reset, a refused value), shown once.
    pub notice: Option<String>,
    /// The file the played-back path came from, while it is the one shown (`view --path`).
    path_file: Option<String>,
    /// How the 3-D views draw the trees (faint beneath a path, by default).
    pub tree_style: TreeStyle,
    /// The configuration the first run's crane is drawn at instead of its playback's (the
    /// flight section's place in time).
    shown_override: Option<StateOf<D>>,
}

impl<D: View> ViewerState<D> {
    /// The viewer on `domain` with `algorithm` and `seed`, the scene's `[planner]` settings,
    /// the planner paused.
    pub fn with_domain(
        domain: Drawn<D>,
        algorithm: impl Into<PlannerId>,
        seed: u64,
    ) -> Result<Self, ViewerError> {
        let settings = domain.settings();
        Self::with_settings(domain, settings, algorithm, seed)
    }

    /// The viewer on `domain` with `settings` (the scene's with the caller's on top),
    /// `algorithm` and `seed`, the planner paused.
    pub fn with_settings(
        domain: Drawn<D>,
        settings: Settings,
        algorithm: impl Into<PlannerId>,
        seed: u64,
    ) -> Result<Self, ViewerError> {
        let algorithm = algorithm.into();
        let ends = domain.ends();
        let run = PlannerRun::spawn(&domain, &ends, &settings, algorithm, seed, 1)?;
        Ok(Self {
            camera: domain.camera(16.0 / 10.0),
            versus_settings: settings,
            settings,
            seed,
            end_violations: [Vec::new(), Vec::new()],
            ends,
            runs: vec![run],
            compare: false,
            versus: Algorithm::Rrt.into(),
            planner: algorithm,
            tracing: false,
            generation: 1,
            show_smoothed: true,
            notice: None,
            path_file: None,
            tree_style: TreeStyle::Auto,
            shown_override: None,
            domain,
        })
    }

    /// The scene, as the viewer sees and draws it.
    pub fn domain(&self) -> &Drawn<D> {
        &self.domain
    }

    /// The planning space (shared with the workers).
    pub fn space(&self) -> &SharedSpace<D> {
        self.domain.space()
    }

    /// The settings the next planner is made with (the live ones also hold now); in compare
    /// mode, the right (chosen) planner's.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The settings of run `k`: in compare mode the left planner (0) has its own.
    pub fn side_settings(&self, k: usize) -> &Settings {
        if self.compare && k == 0 {
            &self.versus_settings
        } else {
            &self.settings
        }
    }

    /// The planner chosen (used at the next reset outside compare mode).
    pub fn algorithm(&self) -> PlannerId {
        self.planner
    }

    /// The seed of the current planners (or of the next, after [`Self::set_seed`]).
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The planner beside the chosen one in compare mode (RRT unless chosen).
    pub fn versus(&self) -> PlannerId {
        self.versus
    }

    /// Chooses the planner beside the chosen one in compare mode; when comparing, the runs
    /// start afresh, paused.
    pub fn set_versus(&mut self, versus: PlannerId) -> Result<(), ViewerError> {
        if self.versus == versus {
            return Ok(());
        }
        self.versus = versus;
        if self.compare { self.reset() } else { Ok(()) }
    }

    /// The runs: one, or the `versus` planner then the chosen one in compare mode.
    pub fn runs(&self) -> &[PlannerRun<D>] {
        &self.runs
    }

    /// Whether two planners run side by side.
    pub fn is_comparing(&self) -> bool {
        self.compare
    }

    /// Switches compare mode: the `versus` planner (RRT unless chosen) and the chosen one
    /// (T-RRT unless chosen) on the same scene, start, goal and seed, side by side; or back
    /// to the chosen planner alone. The runs start afresh, paused.
    pub fn set_compare(&mut self, compare: bool) -> Result<(), ViewerError> {
        if self.compare == compare {
            return Ok(());
        }
        self.compare = compare;
        if compare {
            self.versus_settings = self.settings;
        }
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
                run.clear_trace();
            }
        }
    }

    fn send(&self, command: Command) {
        for run in &self.runs {
            run.send(command);
        }
    }

    /// Expand continuously.
    pub fn run(&mut self) {
        // A path the planner finds replaces the one played back from a file.
        self.path_file = None;
        self.send(Command::Run);
    }

    /// The file the played-back path came from (`view --path`), while it is shown.
    pub fn path_file(&self) -> Option<&str> {
        self.path_file.as_deref()
    }

    /// Names the file the path just loaded ([`Self::load_path_json`]) came from.
    pub fn set_path_file(&mut self, name: impl Into<String>) {
        self.path_file = Some(name.into());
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
        self.path_file = None;
        let algorithms = if self.compare {
            vec![self.versus, self.algorithm()]
        } else {
            vec![self.algorithm()]
        };
        let mut runs = Vec::with_capacity(algorithms.len());
        for (k, algorithm) in algorithms.into_iter().enumerate() {
            self.generation += 1;
            runs.push(PlannerRun::spawn(
                &self.domain,
                &self.ends,
                self.side_settings(k),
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

    /// Sets parameter `name` (checked against the parameter table) on every side. A live
    /// parameter goes to the running planners at once; the others apply at the next reset (a
    /// notice says so).
    pub fn set_parameter(&mut self, name: &str, value: f64) -> Result<(), ParameterError> {
        self.settings.set(name, value)?;
        self.versus_settings.set(name, value)?;
        self.applied(name, 0..self.runs.len())
    }

    /// Sets parameter `name` on run `k`'s side only (compare mode: each planner has its own
    /// controls), live or at the next reset as [`Self::set_parameter`].
    pub fn set_side_parameter(
        &mut self,
        k: usize,
        name: &str,
        value: f64,
    ) -> Result<(), ParameterError> {
        if self.compare && k == 0 {
            self.versus_settings.set(name, value)?;
        } else {
            self.settings.set(name, value)?;
        }
        self.applied(name, k..k + 1)
    }

    /// Hands a changed live parameter to runs `runs`, or says when it applies.
    fn applied(&mut self, name: &str, runs: std::ops::Range<usize>) -> Result<(), ParameterError> {
        let p = lookup(name)?;
        if p.live {
            for k in runs.filter(|&k| k < self.runs.len()) {
                self.runs[k].send(Command::SetParams(self.side_settings(k).params));
            }
        } else {
            self.notice = Some(format!("{} applies at the next reset", p.symbol));
        }
        Ok(())
    }

    /// Chooses the planner for the next reset.
    pub fn set_algorithm(&mut self, algorithm: PlannerId) {
        if self.planner != algorithm {
            self.planner = algorithm;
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
            let mut trees: Vec<_> = self.runs.iter_mut().map(PlannerRun::tree_mut).collect();
            share_scale(&mut trees);
        }
        added
    }

    fn update_run(&mut self, k: usize) -> usize {
        let settings = *self.side_settings(k);
        let run = &mut self.runs[k];
        let (added, path_arrived) = run.take_reports(&self.domain, &settings, self.seed);
        if path_arrived {
            self.refresh_playback(k);
        }
        if self.runs[k].take_smoothed() {
            self.refresh_playback(k);
        }
        added
    }

    /// Stops the workers and hands the first planner back (tests look at its parameters).
    pub fn into_planner(self) -> Option<Box<dyn Planner<SharedSpace<D>>>> {
        self.runs.into_iter().next()?.into_planner()
    }
}
