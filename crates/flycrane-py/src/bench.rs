//! `flycrane._bench`: scenes × planners × runs as `flycrane bench` runs them (in parallel,
//! each run single-threaded and seeded 1..runs), the GIL released; with `out`, every finished
//! run kept in the folder at once as the CLI keeps it (`--resume` goes on from it). Ctrl-C
//! stops the runs in flight within 0.2 s, keeps what finished, and raises KeyboardInterrupt.
//! Gives back runs.csv's text and Table I; the Python wrapper makes rows of it.

use crate::errors::value_error;
use crate::interrupt::{EVERY, Watch};
use crate::plan::{apply, planner, smoothing};
use crate::scene::Scene;
use flycrane_bench::store::Folder;
use flycrane_bench::{self as runner, Bench, Control, Entry, Record, RunId};
use flycrane_core::planning::Job;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::collections::HashSet;
use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

/// The entries of `scene`: one per planner, the scene's settings with the arguments over
/// them.
fn entries(
    scene: &Scene,
    planners: &[String],
    max_time: Option<f64>,
    smooth: &str,
    params: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<Entry>> {
    let held = scene.held.as_ref();
    let report = held.check();
    for (end, v) in ["start", "goal"].iter().zip(&report.ends) {
        if !v.valid {
            return Err(value_error(format!(
                "{}: the {end} is invalid: {} (scene.check() says more)",
                held.source(),
                v.violations.join("; ")
            )));
        }
    }
    planners
        .iter()
        .map(|name| {
            let id = planner(name)?;
            let mut job = Job::new(held.settings(), id, 1);
            job.settings = apply(job.settings, max_time, params)?;
            job.smoothing = smoothing(smooth, id)?;
            Ok(Entry {
                name: job.planner_name(),
                job,
                swept: Vec::new(),
            })
        })
        .collect()
}

/// Runs the benchmark; returns (runs.csv's text, Table I in Markdown).
#[pyfunction]
#[pyo3(name = "_bench", signature = (scenes, planners, runs, max_time, out, resume, smooth, threads, params))]
#[allow(clippy::too_many_arguments)]
pub fn bench(
    py: Python<'_>,
    scenes: Vec<PyRef<'_, Scene>>,
    planners: Vec<String>,
    runs: u64,
    max_time: Option<f64>,
    out: Option<PathBuf>,
    resume: bool,
    smooth: &str,
    threads: Option<usize>,
    params: Option<&Bound<'_, PyDict>>,
) -> PyResult<(String, String)> {
    if planners.is_empty() || runs == 0 || scenes.is_empty() {
        return Err(value_error(
            "bench needs at least one scene, one planner and one run",
        ));
    }
    let mut defined = Vec::new();
    for s in &scenes {
        let e = entries(s, &planners, max_time, smooth, params)?;
        defined.push(s.held.bench_scene(e, s.origin.clone(), s.contents.clone()));
    }
    let definition = Bench {
        format: runner::definition::FORMAT,
        runs,
        scenes: defined,
        swept: Vec::new(),
        shard: None,
    };
    let (folder, held) = match &out {
        Some(dir) => {
            let (f, held) = Folder::open(dir, &definition, resume)
                .map_err(|e| value_error(format!("out: {e}")))?;
            (Some(f), held)
        }
        None => (None, Vec::new()),
    };
    let done: HashSet<RunId> = held.iter().map(Record::id).collect();
    let todo: Vec<RunId> = definition
        .my_runs()
        .into_iter()
        .filter(|id| !done.contains(id))
        .collect();
    let stop = AtomicBool::new(false);
    let failure: Mutex<Option<String>> = Mutex::new(None);
    let sink = |r: &Record| {
        if let Some(f) = &folder
            && let Err(e) = f.append(r)
        {
            stop.store(true, Ordering::SeqCst);
            let mut slot = failure.lock().unwrap_or_else(|p| p.into_inner());
            slot.get_or_insert(e.to_string());
        }
    };
    let control = Control {
        threads,
        stop: &stop,
        finished: &sink,
        abort: Some(&stop),
    };
    let mut watch = Watch::default();
    let held_scenes: Vec<_> = scenes.iter().map(|s| s.held.clone()).collect();
    let result = py.detach(|| {
        std::thread::scope(|scope| {
            let work = scope.spawn(|| {
                let mut records = Vec::new();
                for (s, held) in held_scenes.iter().enumerate() {
                    let ids: Vec<RunId> = todo.iter().copied().filter(|i| i.scene == s).collect();
                    if ids.is_empty() || stop.load(Ordering::SeqCst) {
                        continue;
                    }
                    let entries = &definition.scenes[s].entries;
                    records.extend(held.bench(entries, &ids, &control)?);
                }
                Ok::<_, runner::BenchError>(records)
            });
            while !work.is_finished() {
                std::thread::sleep(EVERY / 2);
                if watch.look() {
                    stop.store(true, Ordering::SeqCst);
                }
            }
            work.join()
        })
    });
    let records = match result {
        Ok(r) => r.map_err(|e| value_error(e.to_string()))?,
        Err(_) => return Err(value_error("a benchmark run panicked")),
    };
    let mut all = held;
    all.extend(records);
    all.sort_by_key(Record::id);
    if let Some(f) = &folder {
        f.finish(&all)
            .map_err(|e| pyo3::exceptions::PyOSError::new_err(e.to_string()))?;
    }
    if let Some(e) = failure.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(pyo3::exceptions::PyOSError::new_err(format!(
            "the benchmark stopped: a finished run could not be stored: {e}"
        )));
    }
    watch.result()?;
    let checkpoints = definition.checkpoints();
    let mut csv = runner::csv_header(&checkpoints);
    for r in &all {
        csv.push_str(&runner::csv_row(&definition, r, &checkpoints));
    }
    let names: Vec<&str> = definition.scenes.iter().map(|s| s.name.as_str()).collect();
    let entries: Vec<Entry> = definition
        .scenes
        .first()
        .map_or_else(Vec::new, |s| s.entries.clone());
    let table = runner::table_markdown(&names, &entries, &all);
    Ok((csv, table))
}
