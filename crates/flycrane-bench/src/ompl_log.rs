//! OMPL's benchmark log format (`ompl::tools::Benchmark`'s `.log`), which OMPL's
//! `ompl_benchmark_statistics.py` turns into the SQLite database Planner Arena opens: one
//! experiment per scene; per entry its parameters as common properties; per run its time,
//! solved, status, N (`graph states`), X, seed, the path's length, avgC, maxC, MW and IC,
//! and the best path cost; for an anytime planner, the best cost over time as progress
//! properties. The statistics script reads one experiment per file, so a benchmark of
//! several scenes writes one file per scene ([`log_paths`]).

use super::{Bench, Record};
use flycrane_core::planner::parameters::{Kind, all};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// OMPL's planner statuses, in its enum's order (`ompl::base::PlannerStatus`).
const STATUSES: [&str; 9] = [
    "Unknown status",
    "Invalid start",
    "Invalid goal",
    "Unrecognized goal type",
    "Timeout",
    "Approximate solution",
    "Exact solution",
    "Crashed",
    "Aborted",
];
/// `Timeout`: a run that ended at its limit without a path.
const TIMEOUT: usize = 4;
/// `Exact solution`.
const EXACT: usize = 6;

/// Where each scene's experiment goes: `file` itself for one scene; for several, the file
/// name with `_<scene>` before its extension (`bench.log` → `bench_slot.log`).
pub fn log_paths(file: &Path, stems: &[String]) -> Vec<PathBuf> {
    if stems.len() == 1 {
        return vec![file.to_path_buf()];
    }
    let stem = file
        .file_stem()
        .map_or_else(|| "bench".into(), |s| s.to_string_lossy().into_owned());
    let ext = file
        .extension()
        .map_or_else(String::new, |e| format!(".{}", e.to_string_lossy()));
    stems
        .iter()
        .map(|s| file.with_file_name(format!("{stem}_{s}{ext}")))
        .collect()
}

/// What the log says of the machine and the moment.
#[derive(Clone, Debug)]
pub struct Host {
    /// The machine's name.
    pub name: String,
    /// When the log was written (RFC 3339).
    pub date: String,
    /// What the CPU is (`/proc/cpuinfo`'s model name), if known.
    pub cpu: Option<String>,
}

/// The experiment of scene `scene`: its runs of `records`, in OMPL's log format.
pub fn experiment(bench: &Bench, scene: usize, records: &[Record], host: &Host) -> String {
    let sc = &bench.scenes[scene];
    let mine: Vec<&Record> = records.iter().filter(|r| r.scene == scene).collect();
    let limit = sc
        .entries
        .iter()
        .map(|e| e.job.settings.max_time_s)
        .fold(0.0, f64::max);
    let total: f64 = mine.iter().map(|r| r.time_s).sum();
    let mut out = String::new();
    let _ = writeln!(out, "flycrane version {}", env!("CARGO_PKG_VERSION"));
    let _ = writeln!(out, "Experiment {}", sc.name);
    let _ = writeln!(out, "Running on {}", host.name);
    let _ = writeln!(out, "Starting at {}", host.date);
    let _ = writeln!(
        out,
        "<<<|\nflycrane bench: scene {} ({}), {} runs per planner, seeds 1..={}\n|>>>",
        sc.name, sc.source, bench.runs, bench.runs
    );
    if let Some(cpu) = &host.cpu {
        let _ = writeln!(out, "<<<|\n{cpu}\n|>>>");
    }
    let _ = writeln!(out, "1 is the random seed");
    let _ = writeln!(out, "{} seconds per run", number(limit));
    let _ = writeln!(out, "0 MB per run");
    let _ = writeln!(out, "{} runs per planner", bench.runs);
    let _ = writeln!(out, "{} seconds spent to collect the data", number(total));
    let _ = writeln!(out, "1 enum type\nstatus|{}", STATUSES.join("|"));
    let _ = writeln!(out, "{} planners", sc.entries.len());
    for (e, entry) in sc.entries.iter().enumerate() {
        let runs: Vec<&Record> = mine.iter().copied().filter(|r| r.entry == e).collect();
        planner(&mut out, entry, &runs);
    }
    out
}

/// One planner's block: name, common properties, runs, progress, `.`.
fn planner(out: &mut String, entry: &super::Entry, runs: &[&Record]) {
    let _ = writeln!(out, "flycrane_{}", entry.label());
    let _ = writeln!(out, "{} common properties", all().len() + 1);
    let mut common: Vec<String> = all()
        .iter()
        .map(|p| {
            let v = p.get(&entry.job.settings);
            let (ty, shown) = match p.kind {
                Kind::Switch => ("BOOLEAN", u8::from(v != 0.0).to_string()),
                Kind::Count if v.is_finite() => ("INTEGER", format!("{v}")),
                _ => ("REAL", number(v)),
            };
            format!("{} {ty} = {shown}", p.name)
        })
        .collect();
    common.push(format!("smoothing ENUM = {}", entry.job.smoothing.name()));
    common.sort();
    for c in common {
        let _ = writeln!(out, "{c}");
    }
    let properties = [
        "avg cost REAL",
        "best cost REAL",
        "expansions INTEGER",
        "graph states INTEGER",
        "integral cost REAL",
        "max cost REAL",
        "mechanical work REAL",
        "seed INTEGER",
        "solution length REAL",
        "solved BOOLEAN",
        "status ENUM",
        "time REAL",
    ];
    let _ = writeln!(out, "{} properties for each run", properties.len());
    for p in properties {
        let _ = writeln!(out, "{p}");
    }
    let _ = writeln!(out, "{} runs", runs.len());
    for r in runs {
        let m = r.metrics;
        let metric = |f: fn(&flycrane_core::planner::metrics::PathMetrics) -> f64| {
            m.as_ref().map_or_else(String::new, |m| number(f(m)))
        };
        let values = [
            metric(|m| m.avg_cost),
            r.best_cost.map_or_else(String::new, number),
            r.expansions.to_string(),
            r.nodes.to_string(),
            metric(|m| m.integral_cost),
            metric(|m| m.max_cost),
            metric(|m| m.mechanical_work),
            r.seed.to_string(),
            metric(|m| m.length),
            u8::from(r.solved).to_string(),
            (if r.solved { EXACT } else { TIMEOUT }).to_string(),
            number(r.time_s),
        ];
        for v in values {
            let _ = write!(out, "{v}; ");
        }
        out.push('\n');
    }
    if entry.job.planner.is_anytime() {
        let _ = writeln!(
            out,
            "2 progress properties for each run\ntime REAL\nbest cost REAL"
        );
        let _ = writeln!(out, "{} runs", runs.len());
        for r in runs {
            // The database keys progress by (run, time): one sample per time, the last.
            let mut samples: Vec<(f64, f64)> = Vec::new();
            for i in &r.progress {
                match samples.last_mut() {
                    Some(last) if last.0 == i.time_s => last.1 = i.cost,
                    _ => samples.push((i.time_s, i.cost)),
                }
            }
            for (t, c) in samples {
                let _ = write!(out, "{},{},;", number(t), number(c));
            }
            out.push('\n');
        }
    }
    out.push_str(".\n");
}

/// A number as the log holds it (`inf` for ∞, which the script stores as NULL).
fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        "inf".to_string()
    }
}
