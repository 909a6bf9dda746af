//! `flycrane plan`: settings from the scene and the command line, a progress bar on a
//! terminal, a one-screen summary with a legend, the path JSON (docs/design.md §Interface)
//! written whole, exit 1 when no path is found. Written once over [`Kind`].

use super::{PlanArgs, SmoothArg};
use anyhow::{Context, Result, bail};
use flycrane_core::kinds::{Kind, Visit};
use flycrane_core::output::Output;
use flycrane_core::planner::{Control, Counters, Expansion, Outcome, Planner, Smoothing, Space};
use flycrane_core::planners::PlannerId;
use flycrane_core::planning::{self, Job, PathReport, Run};
use flycrane_core::problem::Problem;
use indicatif::{ProgressBar, ProgressStyle};
use signal_hook::consts::{SIGINT, SIGTERM};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// The smoothing a `--smooth` value names for `algorithm`.
pub fn smoothing(s: SmoothArg, algorithm: PlannerId) -> Smoothing {
    match s {
        SmoothArg::Auto => Smoothing::default_for(algorithm.is_anytime()),
        SmoothArg::Length => Smoothing::Length,
        SmoothArg::Cost => Smoothing::Cost,
        SmoothArg::None => Smoothing::None,
    }
}

/// A progress bar against the time limit, updated a few times a second (with the best
/// path's cost once there is one: an anytime planner's falls as it runs).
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

    fn update<S: Space>(&mut self, started: Instant, planner: &dyn Planner<S>) {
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
        let trees = if t.len() > 1 {
            " (start/goal tree)"
        } else {
            ""
        };
        let best = planner
            .best_cost()
            .map_or(String::new(), |c| format!(", best cost {c:.4e}"));
        bar.set_message(format!(
            "{} expansions, {} nodes, temperature{trees} {}{best}",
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

/// The exit code of a run stopped by Ctrl-C or SIGTERM (128 + SIGINT, as shells report it).
const INTERRUPTED: u8 = 130;

/// A flag the first Ctrl-C (or SIGTERM) sets: the planner stops at its next iteration and
/// the best path so far is smoothed, reported and written. A second one ends the program at
/// once (exit 130), as `bench` does.
fn interrupt() -> Result<Arc<AtomicBool>> {
    let flag = Arc::new(AtomicBool::new(false));
    for signal in [SIGINT, SIGTERM] {
        signal_hook::flag::register_conditional_shutdown(
            signal,
            i32::from(INTERRUPTED),
            Arc::clone(&flag),
        )
        .and_then(|_| signal_hook::flag::register(signal, Arc::clone(&flag)))
        .context("cannot watch for Ctrl-C and SIGTERM")?;
    }
    Ok(flag)
}

/// `flycrane plan`.
pub fn plan(args: &PlanArgs) -> Result<ExitCode> {
    if args.list_parameters {
        super::tuning::list_parameters(args.planner);
        return Ok(ExitCode::SUCCESS);
    }
    super::with_scene(args.scene.as_deref(), Plan { args })?
}

/// `plan` on one problem.
struct Plan<'a> {
    args: &'a PlanArgs,
}

impl Visit for Plan<'_> {
    type Output = Result<ExitCode>;

    fn visit<K: Kind>(self, problem: K) -> Result<ExitCode> {
        let args = self.args;
        let planner = args.planner.unwrap_or_default();
        let mut job = Job::for_problem(&problem, planner, args.seed);
        job.settings = args.tuning.apply(job.settings)?;
        args.tuning.note_unread(&[planner]);
        job.smoothing = smoothing(args.smooth, planner);
        job.threads = args.threads as usize;
        // Checked before planning: a bad path fails now, not after a minute.
        let out = args
            .out
            .as_deref()
            .map(|p| Output::check(p, "--out"))
            .transpose()?;
        super::ends_valid(&problem)?;
        let show = !args.quiet && std::io::IsTerminal::is_terminal(&std::io::stderr());
        let mut progress = Progress::new(show, job.settings.limits().max_time);
        let interrupted = interrupt()?;
        let started = Instant::now();
        let mut observer = |p: &dyn Planner<_>, _: &Expansion| {
            progress.update(started, p);
            if interrupted.load(Ordering::Relaxed) {
                Control::Stop
            } else {
                Control::Continue
            }
        };
        let run = planning::run(&problem, &job, &mut observer);
        progress.finish();
        let Ok(run) = run else {
            bail!("{}: the planner cannot start", problem.source());
        };
        let report = PathReport::new(&problem, &job, &run);
        if let Some(out) = &out {
            let mut json = serde_json::to_string_pretty(&report)?;
            json.push('\n');
            out.write(json.as_bytes())?;
        }
        if !args.quiet {
            print_summary(&problem, &report, &job, &run);
        }
        if let Some(out) = &out {
            let _ = std::io::Write::flush(&mut std::io::stdout());
            eprintln!("wrote {}", out.path().display());
        }
        if interrupted.load(Ordering::Relaxed) {
            eprintln!(
                "interrupted after {:.1} s ({} expansions): {}",
                run.time_s,
                run.expansions,
                match (&run.path, &out) {
                    (Some(_), Some(out)) =>
                        format!("the best path so far is in {}", out.path().display()),
                    (Some(_), None) => "the best path so far is above (--out keeps it)".to_string(),
                    (None, _) => "no path yet".to_string(),
                }
            );
            return Ok(ExitCode::from(INTERRUPTED));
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
}

/// The planner's counters by name, those it counted at all (X is on the line above): the
/// shared ones and its own, in its order.
fn counters_line(c: &Counters) -> String {
    let counted: Vec<String> = c
        .all()
        .filter(|&(name, n)| n > 0 && name != "expansions")
        .map(|(name, n)| format!("{name} {n}"))
        .collect();
    match counted.is_empty() {
        true => "counters: none".to_string(),
        false => format!("counters: {}", counted.join(", ")),
    }
}

/// The summary, each figure named once in a legend line.
fn print_summary<P: Problem, W, T>(problem: &P, r: &PathReport<W>, job: &Job, run: &Run<T>) {
    let unit = match problem.length_unit() {
        "" => String::new(),
        u => format!(" {u}"),
    };
    println!(
        "{} on {}: {} (seed {}, {}; {} cost)",
        r.planner,
        r.scene,
        match (run.path.is_some(), run.outcome) {
            (true, Outcome::Solved) => "solved".to_string(),
            (true, o) => format!("best path at {}", o.describe(&job.settings.limits())),
            (false, _) => "no path".to_string(),
        },
        r.seed,
        job.settings
            .summary(problem.length_unit(), |p| job.planner.reads(p)),
        problem.cost_kind()
    );
    let s = &r.stats;
    println!("  t {:.3} s   N {}   X {}", s.time_s, s.nodes, s.expansions);
    if let Some(race) = &r.race {
        println!(
            "  raced {} planners (X {} in all): thread {}'s path won, seed {} (--threads 1 --seed {} repeats it)",
            race.threads, race.expansions, race.winner, race.winner_seed, race.winner_seed
        );
    }
    let anytime = job.planner.is_anytime();
    if let (true, Some(first), Some(best)) = (anytime, &r.first_solution, s.best_cost) {
        let smoothed = first
            .smoothed_mechanical_work
            .filter(|_| s.smoothing != "none")
            .map_or(String::new(), |w| {
                format!(", {w:.4e} after {} smoothing", s.smoothing)
            });
        println!(
            "  first path at t {:.3} s (X {}): MW {:.4e} as found{smoothed}",
            first.time_s, first.expansions, first.mechanical_work,
        );
        println!(
            "  best cost {best:.4e} after {} improvement(s)",
            r.progress.len().saturating_sub(1)
        );
    }
    println!("  {}", counters_line(&s.counters));
    if let (Some(avg), Some(max), Some(mw), Some(ic), Some(len)) = (
        s.avg_cost,
        s.max_cost,
        s.mechanical_work,
        s.integral_cost,
        s.length,
    ) {
        let before = match (s.smoothing, s.raw_mechanical_work) {
            ("cost", Some(raw)) => format!(", MW {raw:.4e} before: cost smoothing never raises it"),
            ("length", Some(raw)) => format!(", MW {raw:.4e} before"),
            _ => String::new(),
        };
        // A shortcut puts its two cut points on the path in place of the waypoints between
        // them: cutting one corner (a single waypoint) adds one.
        let why = if r.waypoints.len() > s.raw_waypoints {
            "; a shortcut's two ends become waypoints, so cutting a corner adds one"
        } else {
            ""
        };
        println!(
            "  path ({} smoothing, {:.3} s{before}): {} waypoints ({} before{why}), length {:.2}{unit}",
            s.smoothing,
            s.smoothing_time_s,
            r.waypoints.len(),
            s.raw_waypoints,
            len
        );
        println!("  avgC {avg:.4e}   maxC {max:.4e}   MW {mw:.4e}   IC {ic:.4e}");
    }
    println!(
        "  legend: t planning time (s), N nodes in the trees, X expansion attempts; avgC and maxC\n          \
the mean and highest cost c(q) along the path, MW its mechanical work (the sum of c's\n          \
rises), IC the integral of c over the path's length{}; cost: MW + w x length, unsmoothed",
        if unit.is_empty() {
            String::new()
        } else {
            format!(" ({})", unit.trim())
        }
    );
    let meaning = problem.cost_meaning();
    if !meaning.is_empty() {
        println!("  {} cost: {meaning}", problem.cost_kind());
    }
}
