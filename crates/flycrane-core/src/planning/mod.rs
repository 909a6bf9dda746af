//! One planning job on a problem, as `plan`, `bench` and `--render` run it: the problem's
//! settings with the caller's overrides → the job's planner ([`PlannerId`]: RRT, T-RRT, …, Section IV, Algorithms
//! 1–3) over its space → smoothing → metrics (avgC, maxC, MW, IC; docs/design.md §Metrics)
//! → the path report of docs/design.md §Interface (serialisable as the path JSON). Written
//! once over [`Problem`]; the run itself ([`run_planner`]) is generic over the [`Space`].

use crate::kinds::{Kind, PlannerMade};
use crate::model::Configuration;
use crate::planner::metrics::{PathMetrics, path_metrics};
use crate::planner::parameters::Settings;
use crate::planner::smoothing::{self, Smoothing};
use crate::planner::{Counters, Improvement, Observer, Outcome, Planner, Space, StartError};
use crate::planners::PlannerId;
use crate::problem::{Problem, StateOf};
use serde::Serialize;
use std::sync::Arc;
use web_time::Instant;

pub mod path_file;
pub mod race;
pub use path_file::{
    OtherScene, PathFileError, RecordedScene, SceneCheck, SceneName, check_scene, read_path,
};
pub use race::RaceReport;

/// What to run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Job {
    /// The planner.
    pub planner: PlannerId,
    /// Parameters and limits.
    pub settings: Settings,
    /// The seed of the planner's random numbers (and of the smoothing's).
    pub seed: u64,
    /// How the path is smoothed afterwards.
    pub smoothing: Smoothing,
    /// Shortcut attempts.
    pub smoothing_attempts: usize,
    /// Planners raced on the problem, one per thread (1: a single run; [`race`]).
    pub threads: usize,
}

impl Job {
    /// `settings` for `planner`, seeded, smoothed as the planner's default
    /// ([`Smoothing::default_for`]).
    pub fn new(settings: Settings, planner: impl Into<PlannerId>, seed: u64) -> Self {
        let planner = planner.into();
        Self {
            planner,
            settings,
            seed,
            smoothing: Smoothing::default_for(planner.is_anytime()),
            smoothing_attempts: smoothing::DEFAULT_ATTEMPTS,
            threads: 1,
        }
    }

    /// The problem's settings for `planner`, seeded, smoothed as the planner's default.
    pub fn for_problem<P: Problem>(problem: &P, planner: impl Into<PlannerId>, seed: u64) -> Self {
        Self::new(problem.settings(), planner, seed)
    }

    /// `path` smoothed as this job says (seeded by its seed, edges checked at its resolution).
    pub fn smooth<S: Space>(&self, space: &S, path: &[S::State]) -> Vec<S::State> {
        smoothing::shortcut(
            space,
            path,
            self.settings.params.edge_resolution,
            self.smoothing,
            self.smoothing_attempts,
            self.seed,
        )
    }

    /// The planner's name as reports give it: `trrt`, `rrt`, `rrtstar`, …, with `-1tree`
    /// for the paper's single tree.
    pub fn planner_name(&self) -> String {
        self.planner.report_name(&self.settings.params)
    }
}

/// What a job produced, with states `T` (FlyCrane configurations unless said otherwise).
#[derive(Clone, Debug)]
pub struct Run<T = Configuration> {
    /// How planning ended.
    pub outcome: Outcome,
    /// Planning wall time, s (smoothing excluded).
    pub time_s: f64,
    /// Smoothing wall time, s.
    pub smoothing_time_s: f64,
    /// Nodes in the trees (N).
    pub nodes: usize,
    /// Expansion attempts (X).
    pub expansions: u64,
    /// What the planner counted.
    pub counters: Counters,
    /// The start tree's final temperature.
    pub temperature: f64,
    /// The path as planned.
    pub raw_path: Option<Vec<T>>,
    /// The path after smoothing (the raw path when smoothing is `none`).
    pub path: Option<Vec<T>>,
    /// Metrics of `path`.
    pub metrics: Option<PathMetrics>,
    /// The best path's cost (docs/design.md §Path cost) when planning ended, unsmoothed.
    pub best_cost: Option<f64>,
    /// The first path: when it was found and its metrics (unsmoothed).
    pub first_solution: Option<(Improvement, PathMetrics)>,
    /// Metrics of the path as planned (unsmoothed).
    pub raw_metrics: Option<PathMetrics>,
    /// Metrics of the first path after the job's smoothing (the smoothed path's own for a
    /// planner that stops at its first path).
    pub first_smoothed: Option<PathMetrics>,
    /// Each fall of the best path's cost.
    pub progress: Vec<Improvement>,
    /// The race, where the job raced several planners ([`race`]).
    pub race: Option<RaceReport>,
}

/// The planner `job` describes on `problem`, from its start to its goal, not yet run (a
/// viewer runs it step by step).
pub fn planner<P: Kind>(problem: &P, job: &Job) -> PlannerMade<P> {
    let [start, goal] = problem.ends();
    job.planner.make::<P>(
        Arc::clone(problem.space()),
        start,
        goal,
        job.settings.params,
        job.seed,
    )
}

/// Plans on `problem`; `observer` watches every iteration (a progress bar, a viewer): with
/// `job.threads` > 1, thread 0's planner of the [`race`].
pub fn run<P: Kind>(
    problem: &P,
    job: &Job,
    observer: &mut impl Observer<Arc<P::Space>>,
) -> Result<Run<StateOf<P>>, StartError> {
    if job.threads <= 1 {
        return Ok(run_planner(planner(problem, job)?, job, observer));
    }
    Ok(race::race(planners(problem, job)?, job, observer))
}

/// A race's planners on problem `P`, thread 0's first.
pub type Racers<P> = Vec<Box<dyn Planner<Arc<<P as Problem>::Space>>>>;

/// The planners of a race of `job.threads` (at least one, at most [`race::MAX_THREADS`]):
/// thread k's seeded with [`race::thread_seed`]`(job.seed, k)`.
pub fn planners<P: Kind>(problem: &P, job: &Job) -> Result<Racers<P>, StartError> {
    (0..job.threads.clamp(1, race::MAX_THREADS))
        .map(|k| {
            let own = Job {
                seed: race::thread_seed(job.seed, k),
                ..*job
            };
            planner(problem, &own)
        })
        .collect()
}

/// Runs `planner` to the job's limits, smooths its path as the job says and measures it (at
/// the job's edge resolution): the part of a job that any [`Space`] shares.
pub fn run_planner<S: Space>(
    mut planner: Box<dyn Planner<S>>,
    job: &Job,
    observer: &mut impl Observer<S>,
) -> Run<S::State> {
    let started = Instant::now();
    let outcome = planner.run(&job.settings.limits(), observer);
    let time_s = started.elapsed().as_secs_f64();
    finish(planner.as_ref(), job, outcome, time_s)
}

/// The rest of a job once `planner` has run (stopped by `outcome` after `time_s` seconds):
/// its path smoothed as the job says and measured, with its counters. A caller that runs
/// the planner itself (to keep its trees, or to stop it on a signal before smoothing) ends
/// with this, as [`run_planner`] does.
pub fn finish<S: Space>(
    planner: &dyn Planner<S>,
    job: &Job,
    outcome: Outcome,
    time_s: f64,
) -> Run<S::State> {
    let raw_path = planner.path();
    let resolution = job.settings.params.edge_resolution;
    let started = Instant::now();
    let path = raw_path.as_ref().map(|p| job.smooth(planner.space(), p));
    let smoothing_time_s = started.elapsed().as_secs_f64();
    let metrics = path
        .as_ref()
        .map(|p| path_metrics(planner.space(), p, resolution));
    let measure = |p: &[S::State]| path_metrics(planner.space(), p, resolution);
    let first_smoothed = match planner.first_solution() {
        _ if !job.planner.is_anytime() => metrics,
        Some(first) => Some(measure(&job.smooth(planner.space(), &first.path))),
        None => None,
    };
    Run {
        first_smoothed,
        best_cost: planner.best_cost(),
        // A planner that keeps no first path of its own: its path, found at its first
        // improvement.
        first_solution: match (planner.first_solution(), planner.progress().first()) {
            (Some(f), _) => Some((f.at, measure(&f.path))),
            (None, Some(&at)) => raw_path.as_deref().map(|p| (at, measure(p))),
            (None, None) => None,
        },
        raw_metrics: raw_path.as_deref().map(measure),
        progress: planner.progress().to_vec(),
        outcome,
        time_s,
        smoothing_time_s,
        nodes: planner.nodes(),
        expansions: planner.expansions(),
        counters: *planner.counters(),
        temperature: planner.temperatures().first().copied().unwrap_or(f64::NAN),
        raw_path,
        path,
        metrics,
        race: None,
    }
}

/// `stats` of the path JSON.
#[derive(Clone, Debug, Serialize)]
pub struct Stats {
    /// Planning wall time, s.
    pub time_s: f64,
    /// Nodes (N).
    pub nodes: usize,
    /// Expansion attempts (X).
    pub expansions: u64,
    /// avgC.
    pub avg_cost: Option<f64>,
    /// maxC.
    pub max_cost: Option<f64>,
    /// MW.
    pub mechanical_work: Option<f64>,
    /// IC.
    pub integral_cost: Option<f64>,
    /// Path length, m of the configuration distance.
    pub length: Option<f64>,
    /// `none`, `length` or `cost`: how the path (and the metrics above) were smoothed.
    pub smoothing: &'static str,
    /// MW of the path as planned, before smoothing.
    pub raw_mechanical_work: Option<f64>,
    /// Smoothing wall time, s.
    pub smoothing_time_s: f64,
    /// Waypoints before smoothing.
    pub raw_waypoints: usize,
    /// The start tree's final temperature (T-RRT).
    pub temperature: f64,
    /// What the planner counted: transition-test verdicts, refinement and validity rejections.
    pub counters: Counters,
    /// The best path's cost, unsmoothed: its mechanical work plus w × length
    /// (docs/design.md §Path cost).
    pub best_cost: Option<f64>,
}

/// `first_solution` of the path JSON: when the first path was found and its metrics
/// (unsmoothed).
#[derive(Clone, Debug, Serialize)]
pub struct FirstSolutionReport {
    /// Seconds after the planner started.
    pub time_s: f64,
    /// Nodes then (N).
    pub nodes: usize,
    /// Expansion attempts then (X).
    pub expansions: u64,
    /// Its path cost.
    pub cost: f64,
    /// avgC.
    pub avg_cost: f64,
    /// maxC.
    pub max_cost: f64,
    /// MW.
    pub mechanical_work: f64,
    /// IC.
    pub integral_cost: f64,
    /// Length.
    pub length: f64,
    /// Its MW after the run's smoothing (`stats.smoothing` names it), where there is one.
    pub smoothed_mechanical_work: Option<f64>,
}

/// The path JSON (docs/design.md §Interface), with the problem's waypoints `W`.
#[derive(Clone, Debug, Serialize)]
pub struct PathReport<W> {
    /// Scene name.
    pub scene: String,
    /// The scene's file as given (`null` for a scene built into the binary).
    pub scene_file: Option<String>,
    /// The scene's fingerprint: what the path's validity depends on, hashed
    /// (`crate::scene::fingerprint`).
    pub scene_hash: String,
    /// `rrt` or `trrt` (with `-1tree` for the paper's single tree).
    pub planner: String,
    /// The seed.
    pub seed: u64,
    /// Whether a path was found.
    pub solved: bool,
    /// Why planning ended, in words.
    pub outcome: String,
    /// Numbers of the run and the path.
    pub stats: Stats,
    /// Every parameter by its table name (∞ written as null).
    pub parameters: serde_json::Map<String, serde_json::Value>,
    /// The first path found (also for planners that stop there).
    pub first_solution: Option<FirstSolutionReport>,
    /// Each fall of the best path's cost: time, expansions, nodes and cost.
    pub progress: Vec<Improvement>,
    /// The race of `--threads N` (absent for one thread): which thread's path this is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub race: Option<RaceReport>,
    /// The path, start to goal (empty when not solved).
    pub waypoints: Vec<W>,
}

impl<W: Serialize> PathReport<W> {
    /// The report of `run` on `problem`.
    pub fn new<P: Problem<Waypoint = W>>(problem: &P, job: &Job, run: &Run<StateOf<P>>) -> Self {
        let waypoints = run
            .path
            .iter()
            .flatten()
            .map(|s| problem.waypoint(s))
            .collect();
        PathReport::assemble(
            &SceneName::of(problem),
            problem.fingerprint(),
            job,
            run,
            waypoints,
        )
    }
}

impl<W> PathReport<W> {
    /// The report of `run` on `scene` (of fingerprint `hash`), with its path already turned
    /// into `waypoints`.
    pub fn assemble<T>(
        scene: &SceneName,
        hash: &str,
        job: &Job,
        run: &Run<T>,
        waypoints: Vec<W>,
    ) -> Self {
        let m = run.metrics;
        // As the planner ran them (RRT* grows one tree whatever was asked).
        let mut settings = job.settings;
        if let Some(algorithm) = job.planner.built_in() {
            settings.params = algorithm.effective(settings.params);
        }
        let parameters = settings.to_json();
        Self {
            scene: scene.name.clone(),
            scene_file: scene.file.clone(),
            scene_hash: hash.to_string(),
            planner: job.planner_name(),
            seed: job.seed,
            solved: run.path.is_some(),
            outcome: run.outcome.describe(&job.settings.limits()),
            stats: Stats {
                time_s: run.time_s,
                nodes: run.nodes,
                expansions: run.expansions,
                avg_cost: m.map(|m| m.avg_cost),
                max_cost: m.map(|m| m.max_cost),
                mechanical_work: m.map(|m| m.mechanical_work),
                integral_cost: m.map(|m| m.integral_cost),
                length: m.map(|m| m.length),
                smoothing: job.smoothing.name(),
                raw_mechanical_work: run.raw_metrics.map(|m| m.mechanical_work),
                smoothing_time_s: run.smoothing_time_s,
                raw_waypoints: run.raw_path.as_ref().map_or(0, Vec::len),
                temperature: run.temperature,
                counters: run.counters,
                best_cost: run.best_cost,
            },
            parameters,
            first_solution: run.first_solution.map(|(at, m)| FirstSolutionReport {
                time_s: at.time_s,
                nodes: at.nodes,
                expansions: at.expansions,
                cost: at.cost,
                avg_cost: m.avg_cost,
                max_cost: m.max_cost,
                mechanical_work: m.mechanical_work,
                integral_cost: m.integral_cost,
                length: m.length,
                smoothed_mechanical_work: run.first_smoothed.map(|m| m.mechanical_work),
            }),
            progress: run.progress.clone(),
            race: run.race,
            waypoints,
        }
    }
}
