//! The paper's evaluation (Section V): runs × planners × scenes in parallel (rayon, each run
//! single-threaded and seeded), Table I (averages over the solved runs), one record per run,
//! and the data of Fig. 6: along each path, at 100 evenly spaced steps, the tension range
//! (lowest `t_min` and highest `t_max` over the six cables, Eq. 4–6) and the force range
//! (lowest and highest required thrust `m_ij` over the three robots, Eq. 7), then the envelope
//! of each over the runs. Written once over [`Problem`]: a problem without ranges (a 2-D
//! cost map) has Table I's cost, time and tree columns, and its records carry no Fig. 6
//! profile.

use crate::planner::metrics::{PathMetrics, arc_lengths, point_at};
use crate::planner::parameters::{PARAMETERS, Settings};
use crate::planning::{self, Job};
use crate::problem::{Problem, StateOf};
use crate::validity::Inspection;
use rayon::prelude::*;

pub mod anytime;
pub mod plot;

pub use anytime::First;
use std::fmt::Write as _;

/// Steps along each path for Fig. 6.
pub const PROFILE_STEPS: usize = 100;

/// Why a benchmark cannot run.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// A planner cannot start (an invalid start or goal).
    #[error("{scene}: {error}")]
    Start {
        /// The scene's source.
        scene: String,
        /// Which end.
        error: crate::planner::StartError,
    },
    /// The worker threads cannot be started.
    #[error("cannot start the worker threads: {0}")]
    Threads(String),
}

/// One planner's settings in a benchmark, with the name the reports give it.
#[derive(Clone, Debug)]
pub struct Entry {
    /// `rrt`, `trrt`, … (see [`Job::planner_name`]).
    pub name: String,
    /// What to run; the seed is replaced by each run's.
    pub job: Job,
}

/// The tension and force ranges at one step of a path.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Ranges {
    /// Lowest `t_min` over the cables, N.
    pub tension_low: f64,
    /// Highest `t_max` over the cables, N.
    pub tension_high: f64,
    /// Lowest `m_ij` over the robots, N.
    pub force_low: f64,
    /// Highest `m_ij` over the robots, N.
    pub force_high: f64,
}

/// The limits Fig. 6 draws the ranges against (dashed): the lowest `f_min` and highest
/// `f_max` over the cables, the highest `h` over the robots, N.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RangeLimits {
    /// Lowest `tension_min`.
    pub tension_min: f64,
    /// Highest `tension_max`.
    pub tension_max: f64,
    /// Highest `max_thrust`.
    pub thrust_max: f64,
}

/// What one run produced.
#[derive(Clone, Debug)]
pub struct Record {
    /// Index of the scene in the benchmark.
    pub scene: usize,
    /// Index of the entry (planner).
    pub entry: usize,
    /// The run's seed.
    pub seed: u64,
    /// Whether a path was found.
    pub solved: bool,
    /// Planning wall time, s.
    pub time_s: f64,
    /// N.
    pub nodes: usize,
    /// X.
    pub expansions: u64,
    /// Metrics of the (smoothed) path.
    pub metrics: Option<PathMetrics>,
    /// Fig. 6 ranges at [`PROFILE_STEPS`] steps along the path.
    pub profile: Vec<Ranges>,
    /// The parameters it ran with (runs.csv's last columns).
    pub settings: Settings,
    /// The first path: when, and its mechanical work (unsmoothed).
    pub first: Option<First>,
    /// The mechanical work of the path at the end, unsmoothed.
    pub raw_mechanical_work: Option<f64>,
    /// The best path cost at the end (docs/design.md §Path cost).
    pub best_cost: Option<f64>,
    /// Each fall of the best path cost.
    pub progress: Vec<crate::planner::Improvement>,
}

/// The ranges at `steps` states evenly spaced (by distance) along `path` (none where the
/// problem has no ranges).
pub fn profile<P: Problem>(problem: &P, path: &[StateOf<P>], steps: usize) -> Vec<Ranges> {
    let space = problem.space();
    let arc = arc_lengths(space, path);
    let total = arc.last().copied().unwrap_or(0.0);
    (0..steps)
        .filter_map(|k| {
            let s = total * k as f64 / (steps.max(2) - 1) as f64;
            let q = match path {
                [] => return None,
                [only] => only.clone(),
                _ => point_at(space, path, &arc, s).1,
            };
            problem.ranges(&q)
        })
        .collect()
}

/// The tension and force ranges of one inspected configuration (`None` where infeasible).
pub fn ranges(r: &Inspection) -> Option<Ranges> {
    let (lo, hi, m) = (r.tension_min?, r.tension_max?, r.thrust_max?);
    Some(Ranges {
        tension_low: lo.iter().copied().fold(f64::INFINITY, f64::min),
        tension_high: hi.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        force_low: m.iter().copied().fold(f64::INFINITY, f64::min),
        force_high: m.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    })
}

/// Runs every entry `runs` times (seeds 1..=runs) on `problem`, in parallel on `threads`
/// threads (`None`: one per core); `done` is called after each run (for a progress bar).
/// Records come back in (entry, seed) order whatever the threads did, with scene index 0.
pub fn run<P: Problem>(
    problem: &P,
    entries: &[Entry],
    runs: u64,
    threads: Option<usize>,
    done: &(dyn Fn() + Sync),
) -> Result<Vec<Record>, BenchError> {
    run_all(1, entries, runs, threads, done, &|s, job| {
        let r = planning::run(problem, job, &mut crate::planner::Unobserved).map_err(|error| {
            BenchError::Start {
                scene: problem.source().to_string(),
                error,
            }
        })?;
        let profile = r
            .path
            .as_ref()
            .map(|p| profile(problem, p, PROFILE_STEPS))
            .unwrap_or_default();
        Ok(record(s, job, &r, profile))
    })
}

/// The record of run `r` of `job` on scene `scene` (its entry set by the caller).
fn record<T>(scene: usize, job: &Job, r: &planning::Run<T>, profile: Vec<Ranges>) -> Record {
    Record {
        scene,
        entry: 0,
        seed: job.seed,
        solved: r.path.is_some(),
        time_s: r.time_s,
        nodes: r.nodes,
        expansions: r.expansions,
        metrics: r.metrics,
        profile,
        settings: job.settings,
        first: r.first_solution.map(|(at, m)| First {
            time_s: at.time_s,
            expansions: at.expansions,
            mechanical_work: m.mechanical_work,
        }),
        raw_mechanical_work: r.raw_metrics.map(|m| m.mechanical_work),
        best_cost: r.best_cost,
        progress: r.progress.clone(),
    }
}

/// Every (scene, entry, seed) task through `one`, in parallel; records in task order.
fn run_all(
    scenes: usize,
    entries: &[Entry],
    runs: u64,
    threads: Option<usize>,
    done: &(dyn Fn() + Sync),
    one: &(dyn Fn(usize, &Job) -> Result<Record, BenchError> + Sync),
) -> Result<Vec<Record>, BenchError> {
    let tasks: Vec<(usize, usize, u64)> = (0..scenes)
        .flat_map(|s| (0..entries.len()).flat_map(move |e| (1..=runs).map(move |k| (s, e, k))))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| BenchError::Threads(e.to_string()))?;
    pool.install(|| {
        tasks
            .par_iter()
            .map(|&(s, e, seed)| {
                let job = Job {
                    seed,
                    ..entries[e].job
                };
                let result = one(s, &job);
                done();
                let mut r = result?;
                r.entry = e;
                Ok(r)
            })
            .collect()
    })
}

/// One row of Table I.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Row {
    /// Solved runs.
    pub solved: usize,
    /// All runs.
    pub runs: usize,
    /// Means over the solved runs.
    pub avg_cost: f64,
    /// Mean maxC.
    pub max_cost: f64,
    /// Mean MW.
    pub mechanical_work: f64,
    /// Mean IC.
    pub integral_cost: f64,
    /// Mean t, s.
    pub time_s: f64,
    /// Median t, s.
    pub median_time_s: f64,
    /// Mean N.
    pub nodes: f64,
    /// Mean X.
    pub expansions: f64,
}

/// Table I's row for one scene and entry.
pub fn row(records: &[Record], scene: usize, entry: usize) -> Row {
    let mine: Vec<&Record> = records
        .iter()
        .filter(|r| r.scene == scene && r.entry == entry)
        .collect();
    let solved: Vec<&Record> = mine.iter().copied().filter(|r| r.solved).collect();
    let n = solved.len().max(1) as f64;
    let mean = |f: &dyn Fn(&Record) -> f64| solved.iter().map(|r| f(r)).sum::<f64>() / n;
    let metric = |f: fn(&PathMetrics) -> f64| move |r: &Record| r.metrics.as_ref().map_or(0.0, f);
    let mut times: Vec<f64> = solved.iter().map(|r| r.time_s).collect();
    times.sort_by(f64::total_cmp);
    let median_time_s = match times.len() {
        0 => f64::NAN,
        k if k % 2 == 1 => times[k / 2],
        k => 0.5 * (times[k / 2 - 1] + times[k / 2]),
    };
    let nan_if_none = |v: f64| if solved.is_empty() { f64::NAN } else { v };
    Row {
        solved: solved.len(),
        runs: mine.len(),
        avg_cost: nan_if_none(mean(&metric(|m| m.avg_cost))),
        max_cost: nan_if_none(mean(&metric(|m| m.max_cost))),
        mechanical_work: nan_if_none(mean(&metric(|m| m.mechanical_work))),
        integral_cost: nan_if_none(mean(&metric(|m| m.integral_cost))),
        time_s: nan_if_none(mean(&|r| r.time_s)),
        median_time_s,
        nodes: nan_if_none(mean(&|r| r.nodes as f64)),
        expansions: nan_if_none(mean(&|r| r.expansions as f64)),
    }
}

/// Table I as Markdown, one row per scene and planner (records index `scene_names`).
pub fn table_markdown(scene_names: &[&str], entries: &[Entry], records: &[Record]) -> String {
    let mut out = String::from(
        "| scene | planner | solved | avgC | maxC | MW | IC | t (s) | median t (s) | N | X |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (s, scene) in scene_names.iter().enumerate() {
        for (e, entry) in entries.iter().enumerate() {
            let r = row(records, s, e);
            let _ = writeln!(
                out,
                "| {} | {} | {}/{} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3} | {:.3} | {:.0} | {:.0} |",
                scene,
                entry.name,
                r.solved,
                r.runs,
                r.avg_cost,
                r.max_cost,
                r.mechanical_work,
                r.integral_cost,
                r.time_s,
                r.median_time_s,
                r.nodes,
                r.expansions
            );
        }
    }
    out
}

/// One CSV row per run (records index `scene_names`).
pub fn runs_csv(scene_names: &[&str], entries: &[Entry], records: &[Record]) -> String {
    let mut out = String::from(
        "scene,planner,seed,solved,time_s,nodes,expansions,avg_cost,max_cost,mechanical_work,integral_cost,length",
    );
    let times = anytime::checkpoints_of(records);
    out.push_str(&anytime::csv_header(&times));
    for p in PARAMETERS {
        let _ = write!(out, ",{}", p.csv_column());
    }
    out.push('\n');
    for r in records {
        let m = r.metrics.unwrap_or_default();
        let v = |x: f64| {
            if r.metrics.is_some() {
                format!("{x:e}")
            } else {
                String::new()
            }
        };
        let _ = write!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            csv_field(scene_names[r.scene]),
            csv_field(&entries[r.entry].name),
            r.seed,
            r.solved,
            r.time_s,
            r.nodes,
            r.expansions,
            v(m.avg_cost),
            v(m.max_cost),
            v(m.mechanical_work),
            v(m.integral_cost),
            v(m.length)
        );
        out.push_str(&anytime::csv_fields(r, &times));
        for p in PARAMETERS {
            let _ = write!(out, ",{}", p.format((p.get)(&r.settings)));
        }
        out.push('\n');
    }
    out
}

/// The Fig. 6 envelope of one scene and entry: per step, min and max over the solved runs of
/// each of the four series, in [`Ranges`] order (low/high tension, low/high force).
pub fn envelope(records: &[Record], scene: usize, entry: usize) -> Vec<[(f64, f64); 4]> {
    let paths: Vec<&Vec<Ranges>> = records
        .iter()
        .filter(|r| r.scene == scene && r.entry == entry && r.profile.len() == PROFILE_STEPS)
        .map(|r| &r.profile)
        .collect();
    if paths.is_empty() {
        return Vec::new();
    }
    (0..PROFILE_STEPS)
        .map(|k| {
            let series = |f: fn(&Ranges) -> f64| {
                paths
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                        let x = f(&p[k]);
                        (lo.min(x), hi.max(x))
                    })
            };
            [
                series(|r| r.tension_low),
                series(|r| r.tension_high),
                series(|r| r.force_low),
                series(|r| r.force_high),
            ]
        })
        .collect()
}

/// Fig. 6 as CSV: for each scene, planner and step, the envelope over the runs (no rows for
/// a scene whose records have no profiles).
pub fn fig6_csv(scene_names: &[&str], entries: &[Entry], records: &[Record]) -> String {
    let mut out = String::from(
        "scene,planner,step,tension_low_min,tension_low_max,tension_high_min,tension_high_max,force_low_min,force_low_max,force_high_min,force_high_max\n",
    );
    for (s, scene) in scene_names.iter().enumerate() {
        for (e, entry) in entries.iter().enumerate() {
            for (k, env) in envelope(records, s, e).iter().enumerate() {
                let _ = write!(out, "{},{},{k}", csv_field(scene), csv_field(&entry.name));
                for (lo, hi) in env {
                    let _ = write!(out, ",{lo},{hi}");
                }
                out.push('\n');
            }
        }
    }
    out
}

/// A CSV field, quoted when it needs to be.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}
