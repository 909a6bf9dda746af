//! The paper's evaluation (Section V): runs × planners × scenes in parallel (rayon, each run
//! single-threaded and seeded), Table I (averages over the solved runs), one record per run,
//! and the data of Fig. 6: along each path, at 100 evenly spaced steps, the tension range
//! (lowest `t_min` and highest `t_max` over the six cables, Eq. 4–6) and the force range
//! (lowest and highest required thrust `m_ij` over the three robots, Eq. 7), then the envelope
//! of each over the runs. Written once over [`Problem`]: a problem without ranges (a 2-D
//! cost map) has Table I's cost, time and tree columns, and its records carry no Fig. 6
//! profile.

use flycrane_core::kinds::Kind;
use flycrane_core::planner::metrics::PathMetrics;
use flycrane_core::planner::parameters::{Settings, all};
use flycrane_core::planner::{Control as PlannerControl, Expansion, Planner};
use flycrane_core::planning::{self, Job};
use rayon::prelude::*;

pub mod anytime;
pub mod definition;
pub mod families;
pub mod merge;
pub mod ompl_log;
pub mod runs;
pub mod store;
pub mod sweep;

pub use anytime::First;
pub use definition::{Bench, BenchScene, Entry};
pub use flycrane_core::ranges::{RangeLimits, Ranges, profile, ranges};
pub use runs::{RunId, Shard};
use std::fmt::Write as _;
use std::sync::atomic::{AtomicBool, Ordering};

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
        error: flycrane_core::planner::StartError,
    },
    /// The worker threads cannot be started.
    #[error("cannot start the worker threads: {0}")]
    Threads(String),
}

/// What one run produced (a line of the folder's `records.jsonl`, [`store`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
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
    /// The parameters it ran with (runs.csv's last columns; the folder keeps them once, in
    /// the entry's definition).
    #[serde(skip)]
    pub settings: Settings,
    /// The first path: when, and its mechanical work (unsmoothed).
    pub first: Option<First>,
    /// The mechanical work of the path at the end, unsmoothed.
    pub raw_mechanical_work: Option<f64>,
    /// The best path cost at the end (docs/design.md §Path cost).
    pub best_cost: Option<f64>,
    /// Each fall of the best path cost.
    pub progress: Vec<flycrane_core::planner::Improvement>,
    /// What the planner counted, by name, the shared counters first (runs.csv's `counters`;
    /// empty in a record kept before it was recorded).
    #[serde(default)]
    pub counters: Vec<(String, u64)>,
}

impl Record {
    /// Which run it is.
    pub fn id(&self) -> RunId {
        RunId {
            scene: self.scene,
            entry: self.entry,
            seed: self.seed,
        }
    }
}

/// How a benchmark's runs go: on how many threads, when to stop starting runs, and what is
/// done with each run as it finishes.
pub struct Control<'a> {
    /// Worker threads (`None`: one per core); each run is single-threaded.
    pub threads: Option<usize>,
    /// Once set, no further run starts; those in flight finish.
    pub stop: &'a AtomicBool,
    /// Called with each finished run, from the thread that ran it (to store it at once).
    pub finished: &'a (dyn Fn(&Record) + Sync),
    /// Once set, the runs in flight stop at their next iteration and are dropped (neither
    /// passed to `finished` nor returned: a later `--resume` runs them again); `None`: runs
    /// in flight always finish.
    pub abort: Option<&'a AtomicBool>,
}

/// Runs `ids` (all of one scene, `problem`, whose entries are `entries`) in parallel, each
/// single-threaded and seeded by its id. Runs not started when `control.stop` is set are
/// skipped. The finished runs come back in `ids` order, whatever the threads did.
pub fn run<P: Kind>(
    problem: &P,
    entries: &[Entry],
    ids: &[RunId],
    control: &Control,
) -> Result<Vec<Record>, BenchError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(control.threads.unwrap_or(0))
        .build()
        .map_err(|e| BenchError::Threads(e.to_string()))?;
    let one = |id: &RunId| -> Result<Option<Record>, BenchError> {
        if control.stop.load(Ordering::SeqCst) {
            return Ok(None);
        }
        let job = Job {
            seed: id.seed,
            ..entries[id.entry].job
        };
        let start_error = |error| BenchError::Start {
            scene: problem.source().to_string(),
            error,
        };
        let r = match control.abort {
            None => planning::run(problem, &job, &mut flycrane_core::planner::Unobserved),
            Some(abort) => {
                let mut watch = |_: &dyn Planner<_>, _: &Expansion| {
                    if abort.load(Ordering::Relaxed) {
                        PlannerControl::Stop
                    } else {
                        PlannerControl::Continue
                    }
                };
                planning::run(problem, &job, &mut watch)
            }
        }
        .map_err(start_error)?;
        if control.abort.is_some_and(|a| a.load(Ordering::SeqCst)) {
            return Ok(None);
        }
        let profile = r
            .path
            .as_ref()
            .map(|p| {
                profile(problem.space().as_ref(), p, PROFILE_STEPS, |q| {
                    problem.ranges(q)
                })
            })
            .unwrap_or_default();
        let record = record(*id, &job, &r, profile);
        (control.finished)(&record);
        Ok(Some(record))
    };
    let done: Vec<Option<Record>> = pool.install(|| {
        ids.par_iter()
            .map(one)
            .collect::<Result<Vec<_>, BenchError>>()
    })?;
    Ok(done.into_iter().flatten().collect())
}

/// The record of run `id`, `r`, made by `job`.
fn record<T>(id: RunId, job: &Job, r: &planning::Run<T>, profile: Vec<Ranges>) -> Record {
    Record {
        scene: id.scene,
        entry: id.entry,
        seed: id.seed,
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
            smoothed_mechanical_work: r.first_smoothed.map(|m| m.mechanical_work),
        }),
        raw_mechanical_work: r.raw_metrics.map(|m| m.mechanical_work),
        best_cost: r.best_cost,
        progress: r.progress.clone(),
        counters: r.counters.all().map(|(n, v)| (n.to_string(), v)).collect(),
    }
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

/// Table I as Markdown, one row per scene and entry, a column per swept parameter (records
/// index `scene_names`).
pub fn table_markdown(scene_names: &[&str], entries: &[Entry], records: &[Record]) -> String {
    // Every swept name, in sweep order: an entry lacks those its planner does not read.
    let mut swept: Vec<&str> = Vec::new();
    for (n, _) in entries.iter().flat_map(|e| &e.swept) {
        if !swept.contains(&n.as_str()) {
            swept.push(n);
        }
    }
    let mut out = String::from("| scene | planner |");
    for name in &swept {
        let _ = write!(out, " {name} |");
    }
    out.push_str(" solved | avgC | maxC | MW | IC | t (s) | median t (s) | N | X |\n");
    out.push_str(&"|---".repeat(11 + swept.len()));
    out.push_str("|\n");
    for (s, scene) in scene_names.iter().enumerate() {
        for (e, entry) in entries.iter().enumerate() {
            let r = row(records, s, e);
            let _ = write!(out, "| {scene} | {} |", entry.name);
            for name in &swept {
                let value = entry.swept_value(name);
                let _ = write!(
                    out,
                    " {} |",
                    value.map_or("—".into(), |v| sweep::shown(name, v))
                );
            }
            // Over no solved run there is no mean: a dash, not NaN.
            let cell = |v: f64, digits: usize, sci: bool| match (v.is_nan(), sci) {
                (true, _) => "—".to_string(),
                (false, true) => format!("{v:.digits$e}"),
                (false, false) => format!("{v:.digits$}"),
            };
            let _ = writeln!(
                out,
                " {}/{} | {} | {} | {} | {} | {} | {} | {} | {} |",
                r.solved,
                r.runs,
                cell(r.avg_cost, 3, true),
                cell(r.max_cost, 3, true),
                cell(r.mechanical_work, 3, true),
                cell(r.integral_cost, 3, true),
                cell(r.time_s, 3, false),
                cell(r.median_time_s, 3, false),
                cell(r.nodes, 0, false),
                cell(r.expansions, 0, false)
            );
        }
    }
    out
}

/// runs.csv's header line: the run, its metrics, the best cost at each of `checkpoints`,
/// every parameter, and last what the planner counted (`counters`: `name=value` pairs, each
/// planner's own, so one column whatever the planners).
pub fn csv_header(checkpoints: &[f64]) -> String {
    let mut out = String::from(
        "scene,planner,seed,solved,time_s,nodes,expansions,avg_cost,max_cost,mechanical_work,integral_cost,length",
    );
    out.push_str(&anytime::csv_header(checkpoints));
    for p in all() {
        let _ = write!(out, ",{}", p.csv_column());
    }
    out.push_str(",counters\n");
    out
}

/// One whole runs.csv line for `r`, a run of `bench`.
pub fn csv_row(bench: &Bench, r: &Record, checkpoints: &[f64]) -> String {
    let m = r.metrics.unwrap_or_default();
    let v = |x: f64| {
        if r.metrics.is_some() {
            format!("{x:e}")
        } else {
            String::new()
        }
    };
    let scene = bench.scenes.get(r.scene);
    let entry = scene.and_then(|s| s.entries.get(r.entry));
    let mut out = format!(
        "{},{},{},{},{},{},{},{},{},{},{},{}",
        csv_field(scene.map_or("", |s| s.name.as_str())),
        csv_field(entry.map_or("", |e| e.name.as_str())),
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
    out.push_str(&anytime::csv_fields(r, checkpoints));
    for p in all() {
        let _ = write!(out, ",{}", p.format(p.get(&r.settings)));
    }
    let counted: Vec<String> = r.counters.iter().map(|(n, v)| format!("{n}={v}")).collect();
    let _ = writeln!(out, ",{}", counted.join(" "));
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
                let _ = write!(
                    out,
                    "{},{},{k}",
                    csv_field(scene),
                    csv_field(&entry.label())
                );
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
