//! One planning job on a scene, as `plan`, `bench` and the viewer run it: the scene's
//! settings with the caller's overrides → [`Planner`] (RRT or T-RRT, Section IV, Algorithms
//! 1–3) over a [`FlyCraneSpace`] or a 2-D [`CostMap`] → smoothing → metrics (avgC, maxC, MW,
//! IC; DESIGN.md §5) → the path report of DESIGN.md §7 (serialisable as the path JSON). The
//! run itself ([`run_planner`]) is generic over the [`Space`]; only the waypoints of the report
//! differ by space.

use crate::model::Configuration;
use crate::planner::metrics::{PathMetrics, path_metrics};
use crate::planner::parameters::Settings;
use crate::planner::smoothing::{self, Smoothing};
use crate::planner::{Algorithm, Counters, Observer, Outcome, Planner, Space, StartError};
use crate::scene::{CostMapScene, Scene};
use crate::spaces::{CostMap, FlyCraneSpace};
use crate::validity::Validator;
use serde::Serialize;
use std::time::Instant;

/// What to run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Job {
    /// Parameters and limits.
    pub settings: Settings,
    /// The seed of the planner's random numbers (and of the smoothing's).
    pub seed: u64,
    /// How the path is smoothed afterwards.
    pub smoothing: Smoothing,
    /// Shortcut attempts.
    pub smoothing_attempts: usize,
}

impl Job {
    /// The scene's settings for `algorithm`, seeded, smoothed by length.
    pub fn for_scene(scene: &Scene, algorithm: Algorithm, seed: u64) -> Self {
        let mut settings = scene.planner.settings();
        settings.params.algorithm = algorithm;
        Self {
            settings,
            seed,
            smoothing: Smoothing::Length,
            smoothing_attempts: smoothing::DEFAULT_ATTEMPTS,
        }
    }

    /// The cost-map scene's settings (δ and the edge resolution scaled to the map unless the
    /// scene sets them, see [`CostMapScene::settings`]) for `algorithm`, seeded, smoothed by
    /// length.
    pub fn for_costmap(scene: &CostMapScene, algorithm: Algorithm, seed: u64) -> Self {
        let mut settings = scene.settings();
        settings.params.algorithm = algorithm;
        Self {
            settings,
            seed,
            smoothing: Smoothing::Length,
            smoothing_attempts: smoothing::DEFAULT_ATTEMPTS,
        }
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

    /// The planner's name as reports give it: `trrt`, `rrt`, with `-1tree` for the paper's
    /// single tree.
    pub fn planner_name(&self) -> String {
        let p = &self.settings.params;
        let trees = if p.bidirectional { "" } else { "-1tree" };
        format!("{}{trees}", p.algorithm.name())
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
}

/// The planner `job` describes on `scene`, from its start to its goal, not yet run (a viewer
/// runs it step by step).
pub fn planner(scene: &Scene, job: &Job) -> Result<Planner<FlyCraneSpace>, StartError> {
    Planner::new(
        FlyCraneSpace::new(scene),
        scene.start,
        scene.goal,
        job.settings.params,
        job.seed,
    )
}

/// Plans on `scene`; `observer` watches every iteration (a progress bar, a viewer).
pub fn run(
    scene: &Scene,
    job: &Job,
    observer: &mut impl Observer<FlyCraneSpace>,
) -> Result<Run, StartError> {
    Ok(run_planner(planner(scene, job)?, job, observer))
}

/// The planner `job` describes on a cost-map scene, from its start to its goal, not yet run.
pub fn costmap_planner(scene: &CostMapScene, job: &Job) -> Result<Planner<CostMap>, StartError> {
    Planner::new(
        scene.map.clone(),
        scene.start,
        scene.goal,
        job.settings.params,
        job.seed,
    )
}

/// Plans on a cost-map scene; `observer` watches every iteration.
pub fn run_costmap(
    scene: &CostMapScene,
    job: &Job,
    observer: &mut impl Observer<CostMap>,
) -> Result<Run<[f64; 2]>, StartError> {
    Ok(run_planner(costmap_planner(scene, job)?, job, observer))
}

/// Runs `planner` to the job's limits, smooths its path as the job says and measures it (at
/// the job's edge resolution): the part of a job that any [`Space`] shares.
pub fn run_planner<S: Space>(
    mut planner: Planner<S>,
    job: &Job,
    observer: &mut impl Observer<S>,
) -> Run<S::State> {
    let started = Instant::now();
    let outcome = planner.run(&job.settings.limits(), observer);
    let time_s = started.elapsed().as_secs_f64();
    let raw_path = planner.path();
    let resolution = job.settings.params.edge_resolution;
    let started = Instant::now();
    let path = raw_path.as_ref().map(|p| job.smooth(planner.space(), p));
    let smoothing_time_s = started.elapsed().as_secs_f64();
    let metrics = path
        .as_ref()
        .map(|p| path_metrics(planner.space(), p, resolution));
    Run {
        outcome,
        time_s,
        smoothing_time_s,
        nodes: planner.nodes(),
        expansions: planner.expansions(),
        counters: *planner.counters(),
        temperature: planner.temperature(),
        raw_path,
        path,
        metrics,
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
    /// `none`, `length` or `cost`.
    pub smoothing: &'static str,
    /// Smoothing wall time, s.
    pub smoothing_time_s: f64,
    /// Waypoints before smoothing.
    pub raw_waypoints: usize,
    /// The start tree's final temperature (T-RRT).
    pub temperature: f64,
    /// What the planner counted: transition-test verdicts, refinement and validity rejections.
    pub counters: Counters,
}

/// One waypoint of the path JSON.
#[derive(Clone, Debug, Serialize)]
pub struct Waypoint {
    /// Platform reference point, m.
    pub position: [f64; 3],
    /// φ, θ, σ, degrees.
    pub tilt_torsion_deg: [f64; 3],
    /// α16, α23, α45, degrees.
    pub alpha_deg: [f64; 3],
    /// c(q) (null where invalid, which a returned path never is).
    pub cost: Option<f64>,
    /// Robot positions, m.
    pub robots: [[f64; 3]; 3],
}

/// One waypoint of a cost-map scene's path JSON.
#[derive(Clone, Debug, Serialize)]
pub struct CostMapWaypoint {
    /// The point, in the map's units.
    pub position: [f64; 2],
    /// Its cost (null where invalid, which a returned path never is).
    pub cost: Option<f64>,
}

/// The path JSON (DESIGN.md §7), with waypoints `W`: [`Waypoint`] for FlyCrane scenes,
/// [`CostMapWaypoint`] for cost maps.
#[derive(Clone, Debug, Serialize)]
pub struct PathReport<W = Waypoint> {
    /// Scene name.
    pub scene: String,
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
    /// The path, start to goal (empty when not solved).
    pub waypoints: Vec<W>,
}

impl PathReport {
    /// The report of `run` on `scene`.
    pub fn new(scene: &Scene, job: &Job, run: &Run) -> Self {
        let validator = Validator::new(scene);
        let waypoints = run
            .path
            .iter()
            .flatten()
            .map(|q| {
                let r = validator.inspect(q);
                let deg = |v: [f64; 3]| v.map(f64::to_degrees);
                Waypoint {
                    position: [q.position.x, q.position.y, q.position.z],
                    tilt_torsion_deg: deg([
                        q.tilt_torsion.phi,
                        q.tilt_torsion.theta,
                        q.tilt_torsion.sigma,
                    ]),
                    alpha_deg: deg(q.alpha),
                    cost: r.cost,
                    robots: r.robots,
                }
            })
            .collect();
        PathReport::assemble(&scene.name, job, run, waypoints)
    }
}

impl PathReport<CostMapWaypoint> {
    /// The report of `run` on a cost-map scene.
    pub fn for_costmap(scene: &CostMapScene, job: &Job, run: &Run<[f64; 2]>) -> Self {
        let waypoints = run
            .path
            .iter()
            .flatten()
            .map(|p| CostMapWaypoint {
                position: *p,
                cost: scene.map.cost(p),
            })
            .collect();
        PathReport::assemble(&scene.name, job, run, waypoints)
    }
}

impl<W> PathReport<W> {
    /// The report of `run` on the scene called `scene`, with its path already turned into
    /// `waypoints`.
    pub fn assemble<T>(scene: &str, job: &Job, run: &Run<T>, waypoints: Vec<W>) -> Self {
        let m = run.metrics;
        let parameters = job.settings.to_json();
        Self {
            scene: scene.to_string(),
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
                smoothing_time_s: run.smoothing_time_s,
                raw_waypoints: run.raw_path.as_ref().map_or(0, Vec::len),
                temperature: run.temperature,
                counters: run.counters,
            },
            parameters,
            waypoints,
        }
    }
}
