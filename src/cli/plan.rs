//! `flycrane plan`: settings from the scene and the command line, a progress bar on a
//! terminal, a one-screen summary, the path JSON (DESIGN.md §7), exit 1 when no path is found.
//! FlyCrane and cost-map scenes alike; only the path's waypoints differ.

use crate::{PlanArgs, PlannerArg, SmoothArg, load_any_scene};
use anyhow::{Context, Result};
use flycrane::planner::{
    Algorithm, Control, Expansion, Outcome, Planner, Smoothing, Space, StartError,
};
use flycrane::planning::{self, Job, PathReport, Run};
use flycrane::scene::SceneFile;
use flycrane::spaces::{CostMap, FlyCraneSpace};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::fs::File;
use std::io::Write;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// The algorithm a `--planner` value names.
pub fn algorithm(p: PlannerArg) -> Algorithm {
    match p {
        PlannerArg::Trrt => Algorithm::Trrt,
        PlannerArg::Rrt => Algorithm::Rrt,
    }
}

/// The smoothing a `--smooth` value names.
pub fn smoothing(s: SmoothArg) -> Smoothing {
    match s {
        SmoothArg::Length => Smoothing::Length,
        SmoothArg::Cost => Smoothing::Cost,
        SmoothArg::None => Smoothing::None,
    }
}

/// A progress bar against the time limit, updated a few times a second.
struct Progress {
    bar: Option<ProgressBar>,
    last: Instant,
}

impl Progress {
    fn new(enabled: bool, limit: Option<Duration>) -> Self {
        let bar = enabled.then(|| {
            let bar = match limit {
                Some(t) => {
                    let b = ProgressBar::new(t.as_millis().max(1) as u64);
                    if let Ok(style) =
                        ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:30} {msg}")
                    {
                        b.set_style(style);
                    }
                    b
                }
                None => ProgressBar::new_spinner(),
            };
            bar.enable_steady_tick(Duration::from_millis(120));
            bar
        });
        Self {
            bar,
            last: Instant::now(),
        }
    }

    fn update<S: Space>(&mut self, started: Instant, planner: &Planner<S>) {
        let Some(bar) = &self.bar else { return };
        if self.last.elapsed() < Duration::from_millis(100) {
            return;
        }
        self.last = Instant::now();
        bar.set_position(started.elapsed().as_millis() as u64);
        let t: Vec<String> = planner
            .temperatures()
            .iter()
            .map(|t| format!("{t:.2e}"))
            .collect();
        bar.set_message(format!(
            "X {}  N {}  T {}",
            planner.expansions(),
            planner.nodes(),
            t.join("/")
        ));
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// `flycrane plan`.
pub fn plan(args: &PlanArgs) -> Result<ExitCode> {
    if args.list_parameters {
        super::tuning::list_parameters();
        return Ok(ExitCode::SUCCESS);
    }
    match load_any_scene(args.scene.as_deref())? {
        SceneFile::FlyCrane(scene) => {
            let job = job(
                args,
                Job::for_scene(&scene, algorithm(args.planner), args.seed),
            )?;
            let out = open_out(args)?;
            let mut progress = progress(args, &job);
            let started = Instant::now();
            let mut observer = |p: &Planner<FlyCraneSpace>, _: &Expansion| {
                progress.update(started, p);
                Control::Continue
            };
            let run = planning::run(&scene, &job, &mut observer);
            progress.finish();
            let run = started_or_why(run, &scene.source)?;
            let report = PathReport::new(&scene, &job, &run);
            finish(args, out, &report, &job, &run, " m")
        }
        SceneFile::CostMap(scene) => {
            let job = job(
                args,
                Job::for_costmap(&scene, algorithm(args.planner), args.seed),
            )?;
            let out = open_out(args)?;
            let mut progress = progress(args, &job);
            let started = Instant::now();
            let mut observer = |p: &Planner<CostMap>, _: &Expansion| {
                progress.update(started, p);
                Control::Continue
            };
            let run = planning::run_costmap(&scene, &job, &mut observer);
            progress.finish();
            let run = started_or_why(run, &scene.source)?;
            let report = PathReport::for_costmap(&scene, &job, &run);
            finish(args, out, &report, &job, &run, "")
        }
    }
}

/// The scene's job with the command line's settings and smoothing on top.
fn job(args: &PlanArgs, mut job: Job) -> Result<Job> {
    job.settings = args.tuning.apply(job.settings)?;
    job.smoothing = smoothing(args.smooth);
    Ok(job)
}

/// Opens `--out` first: a bad path fails now, not after a minute of planning.
fn open_out(args: &PlanArgs) -> Result<Option<File>> {
    args.out
        .as_ref()
        .map(|p| {
            File::create(p).with_context(|| format!("argument --out: cannot write {}", p.display()))
        })
        .transpose()
}

/// The progress bar, on a terminal unless `--quiet`.
fn progress(args: &PlanArgs, job: &Job) -> Progress {
    let show = !args.quiet && std::io::IsTerminal::is_terminal(&std::io::stderr());
    Progress::new(show, job.settings.limits().max_time)
}

/// A planner that could not start (an invalid start or goal) as bad input (exit 2).
fn started_or_why<T>(run: Result<Run<T>, StartError>, source: &str) -> Result<Run<T>> {
    run.map_err(|e| anyhow::anyhow!("{source}: {e}; run `flycrane check` on it for the reasons"))
}

/// Writes the path JSON and the summary; exit 1 when no path was found.
fn finish<W: Serialize, T>(
    args: &PlanArgs,
    mut out: Option<File>,
    report: &PathReport<W>,
    job: &Job,
    run: &Run<T>,
    unit: &str,
) -> Result<ExitCode> {
    if let (Some(file), Some(path)) = (&mut out, &args.out) {
        let json = serde_json::to_string_pretty(report)?;
        file.write_all(json.as_bytes())
            .and_then(|()| file.write_all(b"\n"))
            .with_context(|| format!("argument --out: cannot write {}", path.display()))?;
    }
    if !args.quiet {
        print_summary(report, job, run.outcome, unit);
    }
    if run.path.is_none() {
        eprintln!(
            "no path found in {:.1} s ({} nodes, {} expansions): stopped by {}",
            run.time_s,
            run.nodes,
            run.expansions,
            run.outcome.describe(&job.settings.limits())
        );
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}

/// The summary; `unit` is the space's unit of distance (` m`, or nothing for a cost map).
fn print_summary<W>(r: &PathReport<W>, job: &Job, outcome: Outcome, unit: &str) {
    let p = &job.settings.params;
    println!(
        "{} on {}: {} (seed {}, δ {}{unit}, goal bias {}, T_rate {}, ρ {}, T_init {:e})",
        r.planner,
        r.scene,
        if outcome == Outcome::Solved {
            "solved"
        } else {
            "no path"
        },
        r.seed,
        p.step,
        p.goal_bias,
        p.temperature_rate,
        p.refinement_ratio,
        p.initial_temperature
    );
    let s = &r.stats;
    println!("  t {:.3} s   N {}   X {}", s.time_s, s.nodes, s.expansions);
    if let (Some(avg), Some(max), Some(mw), Some(ic), Some(len)) = (
        s.avg_cost,
        s.max_cost,
        s.mechanical_work,
        s.integral_cost,
        s.length,
    ) {
        println!(
            "  path ({} smoothing, {:.3} s): {} waypoints ({} before), length {:.2}{unit}",
            s.smoothing,
            s.smoothing_time_s,
            r.waypoints.len(),
            s.raw_waypoints,
            len
        );
        println!("  avgC {avg:.4e}   maxC {max:.4e}   MW {mw:.4e}   IC {ic:.4e}");
    }
}
