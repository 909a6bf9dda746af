//! `flycrane bench`: scenes × planners × runs in parallel with a progress bar; prints Table I
//! and writes it, one CSV row per run and the Fig. 6 data (CSV and a PNG per scene) to
//! `--out DIR`.

use super::plan::{algorithm, settings, smoothing};
use crate::{BenchArgs, load_scene};
use anyhow::{Context, Result, bail};
use flycrane::bench::{self, Entry};
use flycrane::planning::Job;
use indicatif::{ProgressBar, ProgressStyle};
use std::process::ExitCode;

/// `flycrane bench`.
pub fn bench(args: &BenchArgs) -> Result<ExitCode> {
    let scenes = if args.scenes.is_empty() {
        vec![load_scene(None)?]
    } else {
        args.scenes
            .iter()
            .map(|p| load_scene(Some(p)))
            .collect::<Result<Vec<_>>>()?
    };
    let mut planners = args.planners.clone();
    planners.dedup();
    if planners.is_empty() {
        bail!("argument --planners: name at least one of rrt, trrt");
    }
    // Check every scene's start and goal before spending minutes.
    for scene in &scenes {
        let v = flycrane::validity::Validator::new(scene);
        for (label, q) in [("start", &scene.start), ("goal", &scene.goal)] {
            let r = v.inspect(q);
            if !r.valid {
                bail!(
                    "{}: the {label} configuration is invalid: {}",
                    scene.source,
                    r.violations.join("; ")
                );
            }
        }
    }
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("argument --out: cannot create {}", dir.display()))?;
    }
    // One entry per planner; the settings are the first scene's with the flags on top (each
    // scene's own [planner] table applies to its runs).
    let mut per_scene_entries = Vec::new();
    for scene in &scenes {
        let mut entries = Vec::new();
        for &p in &planners {
            let mut job = Job::for_scene(scene, algorithm(p), 1);
            job.settings = settings(&args.tuning, job.settings)?;
            job.smoothing = smoothing(args.smooth);
            entries.push(Entry {
                name: job.planner_name(),
                job,
            });
        }
        per_scene_entries.push(entries);
    }
    let total = scenes.len() as u64 * planners.len() as u64 * args.runs;
    let bar = if args.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        ProgressBar::hidden()
    } else {
        let b = ProgressBar::new(total);
        if let Ok(style) =
            ProgressStyle::with_template("[{elapsed_precise}] {bar:40} {pos}/{len} runs, eta {eta}")
        {
            b.set_style(style);
        }
        b
    };
    let threads = args.threads.map(|t| t as usize);
    let mut records = Vec::new();
    for (s, scene) in scenes.iter().enumerate() {
        let entries = &per_scene_entries[s];
        let mut r = bench::run(
            std::slice::from_ref(scene),
            entries,
            args.runs,
            threads,
            &|| bar.inc(1),
        )
        .map_err(|m| anyhow::anyhow!(m))?;
        for rec in &mut r {
            rec.scene = s;
        }
        records.extend(r);
    }
    bar.finish_and_clear();
    let entries = &per_scene_entries[0];
    let table = bench::table_markdown(&scenes, entries, &records);
    let p = &entries[0].job.settings.params;
    println!(
        "Table I: {} runs per planner and scene, seeds 1..={}, {} smoothing, goal bias {}, δ {} m, T_rate {} (T-RRT), time limit {} s\n",
        args.runs,
        args.runs,
        entries[0].job.smoothing.name(),
        p.goal_bias,
        p.step,
        p.temperature_rate,
        entries[0].job.settings.max_time_s
    );
    println!("{table}");
    if let Some(dir) = &args.out {
        let write = |name: &str, text: &str| {
            let path = dir.join(name);
            std::fs::write(&path, text)
                .with_context(|| format!("argument --out: cannot write {}", path.display()))
        };
        write("table.md", &table)?;
        write("runs.csv", &bench::runs_csv(&scenes, entries, &records))?;
        write("fig6.csv", &bench::fig6_csv(&scenes, entries, &records))?;
        let mut pictures = Vec::new();
        for (s, scene) in scenes.iter().enumerate() {
            let name = format!("fig6_{}.png", file_stem(&scene.name));
            let png = bench::plot::fig6_png(scene, s, entries, &records, (900, 700))
                .map_err(|m| anyhow::anyhow!("drawing {name}: {m}"))?;
            let path = dir.join(&name);
            std::fs::write(&path, png)
                .with_context(|| format!("argument --out: cannot write {}", path.display()))?;
            pictures.push(name);
        }
        eprintln!(
            "wrote table.md, runs.csv, fig6.csv and {} to {}",
            pictures.join(", "),
            dir.display()
        );
    }
    Ok(ExitCode::SUCCESS)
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
