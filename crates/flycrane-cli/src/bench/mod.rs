//! `flycrane bench`: scenes × planners × (swept combinations) × runs in parallel, with a
//! progress bar over the whole benchmark; prints Table I; with `--out DIR`, keeps every
//! finished run at once ([`flycrane_bench::store`]), resumes (`--resume`), runs a shard
//! (`--shard K/N`) and writes the tables and figures ([`report`]); `bench merge` joins
//! shards ([`merge`]). Ctrl-C stops after the runs in flight ([`signals`]). Written once
//! over [`Kind`].

mod merge;
pub mod report;
mod signals;
mod suite;

use super::plan::smoothing;
use crate::{BenchArgs, BenchCommand, load_any_scene};
use anyhow::{Context, Result, anyhow, bail};
use flycrane_bench::store::Folder;
use flycrane_bench::sweep::{self, Sweep};
use flycrane_bench::{self as bench, Bench, BenchScene, Control, Entry, Record, RunId};
use flycrane_core::kinds::{self, Kind, SceneFile, Visit};
use flycrane_core::output::Output;
use flycrane_core::planners::PlannerId;
use flycrane_core::planning::Job;
use indicatif::{ProgressBar, ProgressStyle};
use std::collections::HashSet;
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// Checks a problem's start and goal and makes its entries: each planner × each
/// combination of swept values.
struct Prepare<'a> {
    args: &'a BenchArgs,
    planners: &'a [PlannerId],
    combinations: &'a [sweep::Combination],
    source: String,
    contents: String,
    /// The suite problem's family and name, for `--suite`.
    family: Option<String>,
    name: Option<String>,
}

impl Visit for Prepare<'_> {
    type Output = Result<BenchScene>;

    fn visit<K: Kind>(self, problem: K) -> Result<BenchScene> {
        super::ends_valid(&problem)?;
        let mut entries = Vec::new();
        for &p in self.planners {
            for combination in &sweep::read_by(self.combinations, |row| p.reads(row)) {
                let mut job = Job::for_problem(&problem, p, 1);
                job.settings = sweep::apply(self.args.tuning.apply(job.settings)?, combination);
                job.smoothing = smoothing(self.args.smooth, p);
                job.threads = self.args.race as usize;
                let race = match job.threads {
                    1 => String::new(),
                    n => format!("-race{n}"),
                };
                entries.push(Entry {
                    name: format!("{}{race}", job.planner_name()),
                    job,
                    swept: combination
                        .iter()
                        .map(|(n, v)| (n.to_string(), *v))
                        .collect(),
                });
            }
        }
        Ok(BenchScene {
            name: self.name.unwrap_or_else(|| problem.name().to_string()),
            source: self.source,
            contents: self.contents,
            length_unit: problem.length_unit().to_string(),
            limits: problem.range_limits(),
            entries,
            family: self.family,
        })
    }
}

/// Runs some of a problem's runs.
struct RunScene<'a> {
    entries: &'a [Entry],
    ids: &'a [RunId],
    control: &'a Control<'a>,
}

impl Visit for RunScene<'_> {
    type Output = Result<Vec<Record>, bench::BenchError>;

    fn visit<K: Kind>(self, problem: K) -> Result<Vec<Record>, bench::BenchError> {
        bench::run(&problem, self.entries, self.ids, self.control)
    }
}

/// The benchmark the arguments describe, every scene's start and goal checked, and its
/// scenes as loaded.
fn define(args: &BenchArgs) -> Result<(Bench, Vec<SceneFile>)> {
    let sweeps = Sweep::parse_all(&args.sweep).map_err(|e| anyhow!("argument --sweep: {e}"))?;
    let combinations = sweep::combinations(&sweeps);
    let mut planners = args.planners.clone();
    planners.dedup();
    if planners.is_empty() {
        bail!("argument --planners: name at least one planner");
    }
    args.tuning.note_unread(&planners);
    for s in &sweeps {
        let unread: Vec<&str> = planners
            .iter()
            .filter(|&&a| !a.reads(s.parameter))
            .map(|a| a.name())
            .collect();
        if !unread.is_empty() {
            eprintln!(
                "note: --sweep {}: {} {} not read it, so {} once per combination of the other \
                 swept values",
                s.parameter.name,
                unread.join(", "),
                if unread.len() == 1 { "does" } else { "do" },
                if unread.len() == 1 {
                    "it runs"
                } else {
                    "they run"
                },
            );
        }
    }
    let (mut scenes, mut files) = (Vec::new(), Vec::new());
    for from in suite::sources(args)? {
        let path = from.path.as_deref();
        let file = load_any_scene(path)?;
        let (source, contents) = match path {
            Some(p) => (
                p.display().to_string(),
                std::fs::read_to_string(p).with_context(|| format!("{}", p.display()))?,
            ),
            None => (
                "built-in".to_string(),
                flycrane_core::scene::builtin::RESCUE_TOML.to_string(),
            ),
        };
        let prepare = Prepare {
            args,
            planners: &planners,
            combinations: &combinations,
            source,
            contents,
            family: from.family,
            name: from.name,
        };
        scenes.push(kinds::dispatch(file.clone(), prepare)??);
        files.push(file);
    }
    let bench = Bench {
        format: bench::definition::FORMAT,
        runs: args.runs,
        scenes,
        swept: sweeps
            .iter()
            .map(|s| s.parameter.name.to_string())
            .collect(),
        shard: args.shard,
    };
    Ok((bench, files))
}

/// `flycrane bench` (and `bench merge`).
pub fn bench(args: &BenchArgs) -> Result<ExitCode> {
    if let Some(BenchCommand::Merge(m)) = &args.command {
        return merge::merge(m);
    }
    if args.resume && args.out.is_none() {
        bail!("argument --resume: needs --out DIR, the folder of the benchmark to finish");
    }
    let (bench, files) = define(args)?;
    let (folder, held) = match &args.out {
        Some(dir) => {
            let (f, held) = Folder::open(dir, &bench, args.resume)?;
            (Some(Arc::new(f)), held)
        }
        None => (None, Vec::new()),
    };
    if let Some(file) = &args.ompl_log {
        for p in report::ompl_log_paths(file, &bench) {
            Output::check(&p, "--ompl-log")?;
        }
    }
    let mine = bench.my_runs();
    let done: HashSet<RunId> = held.iter().map(Record::id).collect();
    let todo: Vec<RunId> = mine
        .iter()
        .copied()
        .filter(|id| !done.contains(id))
        .collect();
    if args.resume && !held.is_empty() {
        eprintln!(
            "resuming: {} of {} runs done already, {} to go",
            held.len(),
            mine.len(),
            todo.len()
        );
    }
    let (new, stopped, failure) =
        run_all(args, (&bench, files), folder.clone(), &todo, held.len())?;
    let mut records = held;
    records.extend(new);
    records.sort_by_key(Record::id);
    if let Some(f) = &folder {
        f.finish(&records)?;
    }
    let printed = report::print(&bench, &records);
    if let Some(dir) = &args.out {
        let written = report::write_figures(dir, &bench, &records, &printed)?;
        eprintln!("wrote {} to {}", written.join(", "), dir.display());
    }
    if let Some(file) = &args.ompl_log {
        let paths = report::write_ompl_log(file, &bench, &records)?;
        let shown: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
        eprintln!("wrote {}", shown.join(", "));
    }
    if let Some(e) = failure {
        return Err(e.context("the benchmark stopped: a finished run could not be stored"));
    }
    if stopped {
        let missing = mine.len() - records.len();
        eprintln!(
            "interrupted: {missing} of {} runs missing{}",
            mine.len(),
            if args.out.is_some() {
                "; the same command with --resume finishes them"
            } else {
                ""
            }
        );
        return Ok(ExitCode::from(signals::INTERRUPTED));
    }
    Ok(ExitCode::SUCCESS)
}

/// Runs `todo`, scene by scene, storing each as it finishes; returns the finished runs,
/// whether a signal stopped the benchmark, and the error that stopped it, if one did.
fn run_all(
    args: &BenchArgs,
    (bench, files): (&Bench, Vec<SceneFile>),
    folder: Option<Arc<Folder>>,
    todo: &[RunId],
    held: usize,
) -> Result<(Vec<Record>, bool, Option<anyhow::Error>)> {
    let bar = progress_bar(args, (held + todo.len()) as u64, held as u64);
    let threads = args.threads.map(|t| t as usize);
    let workers = threads.unwrap_or_else(rayon::current_num_threads);
    let finished = Arc::new(AtomicUsize::new(0));
    let left = {
        let (finished, total) = (Arc::clone(&finished), todo.len());
        move || workers.min(total - finished.load(Ordering::SeqCst))
    };
    let interrupt = signals::Interrupt::install(folder.clone(), bar.clone(), left)?;
    let failure: Mutex<Option<anyhow::Error>> = Mutex::new(None);
    let failures = AtomicUsize::new(0);
    let stop = &interrupt.stop;
    let sink = |r: &Record| {
        if let Some(f) = &folder
            && let Err(e) = f.append(r)
        {
            stop.store(true, Ordering::SeqCst);
            let mut slot = failure.lock().unwrap_or_else(|p| p.into_inner());
            slot.get_or_insert(e.into());
        }
        if !r.solved {
            let n = failures.fetch_add(1, Ordering::SeqCst) + 1;
            bar.set_message(format!(", {n} without a path"));
        }
        finished.fetch_add(1, Ordering::SeqCst);
        bar.inc(1);
    };
    let control = Control {
        threads,
        stop,
        finished: &sink,
        abort: None,
    };
    let mut records = Vec::new();
    for (s, (scene, file)) in bench.scenes.iter().zip(files).enumerate() {
        let ids: Vec<RunId> = todo.iter().copied().filter(|id| id.scene == s).collect();
        if ids.is_empty() || stop.load(Ordering::SeqCst) {
            continue;
        }
        let run = RunScene {
            entries: &scene.entries,
            ids: &ids,
            control: &control,
        };
        records.extend(kinds::dispatch(file, run)??);
    }
    bar.finish_and_clear();
    let failure = failure.into_inner().unwrap_or_else(|p| p.into_inner());
    // A failed store also stops the runs; only a signal is an interruption.
    let stopped = interrupt.fired() && failure.is_none();
    Ok((records, stopped, failure))
}

/// A progress bar over `total` runs (`done` of them before it starts), on a terminal
/// unless `--quiet`.
fn progress_bar(args: &BenchArgs, total: u64, done: u64) -> ProgressBar {
    if args.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        return ProgressBar::hidden();
    }
    let b = ProgressBar::new(total);
    if let Ok(style) = ProgressStyle::with_template(
        "[{elapsed_precise}] {bar:40} {pos}/{len} runs{msg}, eta {eta}",
    ) {
        b.set_style(style);
    }
    b.set_position(done);
    b.reset_eta();
    b
}
