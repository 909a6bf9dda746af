//! What a benchmark reports, from its definition and its records alone (so a merge reports
//! exactly what one machine would): Table I and the anytime table printed and written to
//! `table.md`; `runs.csv` (by the folder); Fig. 6's CSV and pictures for the scenes with
//! ranges; a convergence figure per scene; a sweep figure per swept parameter; for a suite,
//! the per-family report (printed, `families.md`, `families.csv`) and its two pictures; and
//! OMPL's benchmark log with `--ompl-log`. Every file is written whole.

use crate::figures;
use anyhow::{Result, anyhow};
use flycrane_bench::{self as bench, Bench, Record, families, ompl_log};
use flycrane_core::kinds::{self, Kind, Visit};
use flycrane_core::output::write_whole;
use flycrane_core::planner::Space;
use flycrane_core::planner::parameters::Parameter;
use flycrane_core::scene::assets::DiskAssets;
use std::path::{Path, PathBuf};

/// Table I and the anytime table, as printed and as `table.md` holds them.
pub fn tables(bench: &Bench, records: &[Record]) -> String {
    let names = bench.names();
    let entries = bench.entries();
    format!(
        "{}\n{}",
        bench::table_markdown(&names, entries, records),
        bench::anytime::table_markdown(&names, entries, records, &bench.checkpoints())
    )
}

/// What [`print`] showed: the tables as `table.md` holds them and, for a suite, the
/// per-family report (computed once, for the screen and the files alike).
pub struct Printed {
    /// Table I and the anytime table.
    pub table: String,
    /// The per-family report, where the benchmark has families.
    pub families: Option<families::Report>,
}

/// Prints Table I's header line, the tables and, for a suite, the per-family report.
pub fn print(bench: &Bench, records: &[Record]) -> Printed {
    let table = tables(bench, records);
    println!("{}\n", header(bench));
    println!("{table}");
    let suite = bench.scenes.iter().any(|s| s.family.is_some());
    let families = suite
        .then(|| families::report_with_bounds(bench, records, &bounds(bench)))
        .flatten();
    if let Some(report) = &families {
        println!("{}", families::markdown(report));
    }
    Printed { table, families }
}

/// Each scene's lower bound of mechanical work, `max(0, c(goal) − c(start))`, from its text
/// (`None` where it no longer loads or has no cost at an end).
fn bounds(bench: &Bench) -> Vec<Option<f64>> {
    struct Bound;
    impl Visit for Bound {
        type Output = Option<f64>;
        fn visit<K: Kind>(self, problem: K) -> Option<f64> {
            let [start, goal] = problem.ends();
            let space = problem.space();
            Some((space.cost(&goal)? - space.cost(&start)?).max(0.0))
        }
    }
    let bound = |scene: &bench::BenchScene| {
        let dir = Path::new(&scene.source).parent().unwrap_or(Path::new("."));
        let assets = DiskAssets {
            dir: dir.to_path_buf(),
        };
        let file = kinds::load_any_str(&scene.contents, &scene.source, None, &assets).ok()?;
        kinds::dispatch(file, Bound).ok().flatten()
    };
    bench.scenes.iter().map(bound).collect()
}

/// Table I's header line: runs, seeds, smoothing, the time limit, the tuned parameters
/// (once when every scene has the same, else scene by scene) and the swept ones.
pub fn header(bench: &Bench) -> String {
    let summaries: Vec<String> = bench
        .scenes
        .iter()
        .map(|s| {
            // The rows any of the scene's planners reads, but the swept ones (each entry has
            // its own value of those: the table's columns say them).
            let reads = |p: &Parameter| {
                !bench.swept.iter().any(|n| n == p.name)
                    && s.entries.iter().any(|e| e.job.planner.reads(p))
            };
            s.entries.first().map_or_else(String::new, |e| {
                e.job.settings.summary(&s.length_unit, reads)
            })
        })
        .collect();
    let settings = if summaries.iter().all(|s| *s == summaries[0]) {
        summaries[0].clone()
    } else {
        settings_by_group(bench, &summaries)
    };
    let entries = bench.entries();
    let first = &entries[0].job;
    let smoothing = if entries.iter().all(|e| e.job.smoothing == first.smoothing) {
        format!("{} smoothing", first.smoothing.name())
    } else {
        let mut each: Vec<String> = entries
            .iter()
            .map(|e| format!("{} {}", e.name, e.job.smoothing.name()))
            .collect();
        each.dedup();
        format!("smoothing {}", each.join(", "))
    };
    let swept = if bench.swept.is_empty() {
        String::new()
    } else {
        format!("; swept: {}", bench.swept.join(", "))
    };
    format!(
        "Table I: {} runs per planner and scene, seeds 1..={}, {smoothing}, time limit {} s, {settings}{swept}",
        bench.runs, bench.runs, first.settings.max_time_s
    )
}

/// The scenes' settings where they differ, each once with the scenes that share it: named
/// where they are at most three, counted where more (a suite's families share theirs).
fn settings_by_group(bench: &Bench, summaries: &[String]) -> String {
    let mut groups: Vec<(&str, Vec<&str>)> = Vec::new();
    for (scene, summary) in bench.scenes.iter().zip(summaries) {
        match groups.iter_mut().find(|(s, _)| s == summary) {
            Some((_, names)) => names.push(&scene.name),
            None => groups.push((summary, vec![&scene.name])),
        }
    }
    let shown: Vec<String> = groups
        .iter()
        .map(|(summary, names)| match names.len() {
            1..=3 => format!("{}: {summary}", names.join(", ")),
            n => format!("{n} scenes ({} …): {summary}", names[0]),
        })
        .collect();
    shown.join("; ")
}

/// Where a benchmark's per-scene figures go: `problems/` for a suite, whose many problems
/// would bury the report's own files, else beside them.
const SUITE_FIGURES: &str = "problems";

/// Writes `table.md` (the tables as printed), Fig. 6's CSV and pictures, the convergence and
/// sweep figures and, for a suite, the per-family files into `dir`; returns the names
/// written.
pub fn write_figures(
    dir: &Path,
    bench: &Bench,
    records: &[Record],
    printed: &Printed,
) -> Result<Vec<String>> {
    let names = bench.names();
    let entries = bench.entries();
    let write = |name: &str, bytes: &[u8]| write_whole(&dir.join(name), "--out", bytes);
    write("table.md", printed.table.as_bytes())?;
    let suite = bench.scenes.iter().any(|s| s.family.is_some());
    let sub = if suite {
        let folder = dir.join(SUITE_FIGURES);
        std::fs::create_dir_all(&folder).map_err(|e| anyhow!("--out {}: {e}", folder.display()))?;
        format!("{SUITE_FIGURES}/")
    } else {
        String::new()
    };
    let mut written = vec!["table.md".to_string(), "runs.csv".to_string()];
    let mut left_out = false;
    let mut picture = |name: String, png: figures::Png| -> Result<()> {
        match png.map_err(|m| anyhow!("drawing {name}: {m}"))? {
            Some(png) => {
                write(&name, &png)?;
                written.push(name);
            }
            None => left_out = true,
        }
        Ok(())
    };
    for (s, scene) in bench.scenes.iter().enumerate() {
        picture(
            format!("{sub}convergence_{}.png", file_stem(&scene.name)),
            figures::convergence(&scene.name, s, entries, records),
        )?;
    }
    for (k, name) in bench.swept.iter().enumerate() {
        picture(
            format!("sweep_{}.png", file_stem(name)),
            figures::sweep(bench, k, records),
        )?;
    }
    let ranged: Vec<_> = bench
        .scenes
        .iter()
        .enumerate()
        .filter_map(|(s, scene)| scene.limits.map(|l| (s, scene, l)))
        .collect();
    for (s, scene, limits) in &ranged {
        picture(
            format!("{sub}fig6_{}.png", file_stem(&scene.name)),
            figures::fig6((&scene.name, *limits), *s, entries, records),
        )?;
    }
    if !ranged.is_empty() {
        write(
            "fig6.csv",
            bench::fig6_csv(&names, entries, records).as_bytes(),
        )?;
        written.push("fig6.csv".to_string());
    }
    if let Some(report) = &printed.families {
        let (files, left) = write_families(dir, bench, records, report)?;
        written.extend(files);
        left_out |= left;
    }
    if suite {
        let inside = written.iter().filter(|w| w.starts_with(&sub)).count();
        written.retain(|w| !w.starts_with(&sub));
        written.push(format!("{inside} per-problem figures in {sub}"));
    }
    if left_out {
        written.push(figures::NOT_DRAWN.to_string());
    }
    Ok(written)
}

/// For a suite, writes `families.md` (Table I's header line, then the report),
/// `families.csv` and the two pictures into `dir`; returns the names written and whether a
/// picture was left out (a program built without them).
fn write_families(
    dir: &Path,
    bench: &Bench,
    records: &[Record],
    report: &families::Report,
) -> Result<(Vec<String>, bool)> {
    let md = format!("{}\n\n{}", header(bench), families::markdown(report));
    let files = [
        ("families.md", Ok(Some(md.into_bytes()))),
        ("families.csv", Ok(Some(families::csv(report).into_bytes()))),
        ("suite_success.png", figures::suite_success(bench, records)),
        ("suite_mw.png", figures::suite_mw(bench, records)),
    ];
    let (mut written, mut left_out) = (Vec::new(), false);
    for (name, bytes) in files {
        match bytes.map_err(|m| anyhow!("drawing {name}: {m}"))? {
            Some(bytes) => {
                write_whole(&dir.join(name), "--out", &bytes)?;
                written.push(name.to_string());
            }
            None => left_out = true,
        }
    }
    Ok((written, left_out))
}

/// Where `--ompl-log FILE` puts each scene's experiment.
pub fn ompl_log_paths(file: &Path, bench: &Bench) -> Vec<PathBuf> {
    let stems: Vec<String> = bench.scenes.iter().map(|s| file_stem(&s.name)).collect();
    ompl_log::log_paths(file, &stems)
}

/// Writes OMPL's benchmark log: one experiment per scene, at [`ompl_log_paths`].
pub fn write_ompl_log(file: &Path, bench: &Bench, records: &[Record]) -> Result<Vec<PathBuf>> {
    let host = ompl_log::Host {
        name: gethostname::gethostname().to_string_lossy().into_owned(),
        date: humantime::format_rfc3339_seconds(std::time::SystemTime::now()).to_string(),
        cpu: cpu_model(),
    };
    let paths = ompl_log_paths(file, bench);
    for (s, path) in paths.iter().enumerate() {
        let text = ompl_log::experiment(bench, s, records, &host);
        write_whole(path, "--ompl-log", text.as_bytes())?;
    }
    Ok(paths)
}

/// The CPU's model name from `/proc/cpuinfo`, where there is one.
fn cpu_model() -> Option<String> {
    let text = std::fs::read_to_string("/proc/cpuinfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("model name"))?;
    Some(line.split_once(':')?.1.trim().to_string())
}

/// A scene or parameter name as a file name: lower case, letters and digits, `_` for the
/// rest.
pub fn file_stem(name: &str) -> String {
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
