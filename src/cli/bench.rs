//! `flycrane bench`: scenes × planners × runs in parallel with a progress bar; prints Table I
//! and writes it, one CSV row per run and the Fig. 6 data (CSV and a PNG per scene) to
//! `--out DIR`. Written once over [`Kind`]: a problem without tension and force ranges (a
//! cost map) gets Table I's rows and runs.csv rows, but no Fig. 6.

use super::plan::smoothing;
use crate::{BenchArgs, load_any_scene};
use anyhow::{Context, Result, anyhow, bail};
use flycrane::bench::{self, Entry, RangeLimits, Record};
use flycrane::kinds::{self, Kind, Visit};
use flycrane::output::write_whole;
use flycrane::planner::Algorithm;
use flycrane::planning::Job;
use indicatif::{ProgressBar, ProgressStyle};
use std::process::ExitCode;

/// One scene, ready to run: its name, its entries (its own `[planner]` table with the
/// flags on top), its tuned parameters as the header prints them, and Fig. 6's limits
/// where it has ranges.
struct Prepared {
    name: String,
    entries: Vec<Entry>,
    settings: String,
    limits: Option<RangeLimits>,
}

/// Checks a problem's start and goal and makes its entries.
struct Prepare<'a> {
    args: &'a BenchArgs,
    planners: &'a [Algorithm],
}

impl Visit for Prepare<'_> {
    type Output = Result<Prepared>;

    fn visit<K: Kind>(self, problem: K) -> Result<Prepared> {
        super::ends_valid(&problem)?;
        let mut entries = Vec::new();
        for &p in self.planners {
            let mut job = Job::for_problem(&problem, p, 1);
            job.settings = self.args.tuning.apply(job.settings)?;
            job.smoothing = smoothing(self.args.smooth, p);
            entries.push(Entry {
                name: job.planner_name(),
                job,
            });
        }
        Ok(Prepared {
            name: problem.name().to_string(),
            settings: entries[0].job.settings.summary(problem.length_unit()),
            entries,
            limits: problem.range_limits(),
        })
    }
}

/// Runs a problem's entries.
struct RunScene<'a> {
    entries: &'a [Entry],
    runs: u64,
    threads: Option<usize>,
    tick: &'a (dyn Fn() + Sync),
}

impl Visit for RunScene<'_> {
    type Output = Result<Vec<Record>, bench::BenchError>;

    fn visit<K: Kind>(self, problem: K) -> Result<Vec<Record>, bench::BenchError> {
        bench::run(&problem, self.entries, self.runs, self.threads, self.tick)
    }
}

/// `flycrane bench`.
pub fn bench(args: &BenchArgs) -> Result<ExitCode> {
    let scenes = if args.scenes.is_empty() {
        vec![load_any_scene(None)?]
    } else {
        args.scenes
            .iter()
            .map(|p| load_any_scene(Some(p)))
            .collect::<Result<Vec<_>>>()?
    };
    let mut planners = args.planners.clone();
    planners.dedup();
    if planners.is_empty() {
        bail!("argument --planners: name at least one planner");
    }
    // Every scene's start and goal checked, and its entries made, before spending minutes.
    let prepared = scenes
        .iter()
        .map(|s| {
            let prepare = Prepare {
                args,
                planners: &planners,
            };
            kinds::dispatch(s.clone(), prepare)?
        })
        .collect::<Result<Vec<_>>>()?;
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("argument --out: cannot create {}", dir.display()))?;
    }
    let bar = progress_bar(
        args,
        scenes.len() as u64 * planners.len() as u64 * args.runs,
    );
    let tick = || bar.inc(1);
    let mut records = Vec::new();
    for (s, scene) in scenes.into_iter().enumerate() {
        let run = RunScene {
            entries: &prepared[s].entries,
            runs: args.runs,
            threads: args.threads.map(|t| t as usize),
            tick: &tick,
        };
        let r = kinds::dispatch(scene, run)??;
        records.extend(r.into_iter().map(|rec| Record { scene: s, ..rec }));
    }
    bar.finish_and_clear();
    let names: Vec<&str> = prepared.iter().map(|p| p.name.as_str()).collect();
    let entries = &prepared[0].entries;
    let table = format!(
        "{}\n{}",
        bench::table_markdown(&names, entries, &records),
        bench::anytime::table_markdown(&names, entries, &records)
    );
    println!("{}\n", header(args, &prepared));
    println!("{table}");
    if let Some(dir) = &args.out {
        write_out(dir, &prepared, &names, &records, &table)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// A progress bar over `total` runs, on a terminal unless `--quiet`.
fn progress_bar(args: &BenchArgs, total: u64) -> ProgressBar {
    if args.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        return ProgressBar::hidden();
    }
    let b = ProgressBar::new(total);
    if let Ok(style) =
        ProgressStyle::with_template("[{elapsed_precise}] {bar:40} {pos}/{len} runs, eta {eta}")
    {
        b.set_style(style);
    }
    b
}

/// Table I's header line: runs, seeds, smoothing, the time limit and the tuned parameters
/// (once when every scene has the same, else scene by scene).
fn header(args: &BenchArgs, prepared: &[Prepared]) -> String {
    let first = &prepared[0].entries[0].job;
    let settings = if prepared.iter().all(|s| s.settings == prepared[0].settings) {
        prepared[0].settings.clone()
    } else {
        let named: Vec<String> = prepared
            .iter()
            .map(|s| format!("{}: {}", s.name, s.settings))
            .collect();
        named.join("; ")
    };
    let entries = &prepared[0].entries;
    let smoothing = if entries.iter().all(|e| e.job.smoothing == first.smoothing) {
        format!("{} smoothing", first.smoothing.name())
    } else {
        let each: Vec<String> = entries
            .iter()
            .map(|e| format!("{} {}", e.name, e.job.smoothing.name()))
            .collect();
        format!("smoothing {}", each.join(", "))
    };
    format!(
        "Table I: {} runs per planner and scene, seeds 1..={}, {smoothing}, time limit {} s, {settings}",
        args.runs, args.runs, first.settings.max_time_s
    )
}

/// Writes table.md and runs.csv for every scene, and fig6.csv and a Fig. 6 picture for the
/// scenes with tension and force ranges; each file whole.
fn write_out(
    dir: &std::path::Path,
    prepared: &[Prepared],
    names: &[&str],
    records: &[Record],
    table: &str,
) -> Result<()> {
    let entries = &prepared[0].entries;
    let write = |name: &str, bytes: &[u8]| write_whole(&dir.join(name), "--out", bytes);
    write("table.md", table.as_bytes())?;
    write(
        "runs.csv",
        bench::runs_csv(names, entries, records).as_bytes(),
    )?;
    let mut written = vec!["table.md".to_string(), "runs.csv".to_string()];
    for (s, scene) in prepared.iter().enumerate() {
        let name = format!("convergence_{}.png", file_stem(&scene.name));
        let png = bench::plot::convergence_png(&scene.name, s, entries, records, (900, 560))
            .map_err(|m| anyhow!("drawing {name}: {m}"))?;
        write(&name, &png)?;
        written.push(name);
    }
    let ranged: Vec<(usize, &Prepared, RangeLimits)> = prepared
        .iter()
        .enumerate()
        .filter_map(|(s, p)| p.limits.map(|l| (s, p, l)))
        .collect();
    if !ranged.is_empty() {
        write(
            "fig6.csv",
            bench::fig6_csv(names, entries, records).as_bytes(),
        )?;
        written.push("fig6.csv".to_string());
        for (s, scene, limits) in &ranged {
            let name = format!("fig6_{}.png", file_stem(&scene.name));
            let png =
                bench::plot::fig6_png((&scene.name, *limits), *s, entries, records, (900, 700))
                    .map_err(|m| anyhow!("drawing {name}: {m}"))?;
            write(&name, &png)?;
            written.push(name);
        }
    }
    let note = if ranged.len() < prepared.len() {
        " (no Fig. 6 for cost-map scenes: they have no tensions or forces)"
    } else {
        ""
    };
    eprintln!("wrote {} to {}{note}", written.join(", "), dir.display());
    Ok(())
}

/// A scene name as a file name: lower case, letters and digits, `_` for the rest.
fn file_stem(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect()
}
