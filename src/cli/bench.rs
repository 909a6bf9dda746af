//! `flycrane bench`: scenes × planners × runs in parallel with a progress bar; prints Table I
//! and writes it, one CSV row per run and the Fig. 6 data (CSV and a PNG per scene) to
//! `--out DIR`. Cost-map scenes may be mixed with FlyCrane ones: they get Table I's rows
//! (avgC, maxC, MW, IC, t, N, X) and runs.csv rows, but no Fig. 6, which plots tensions and
//! forces a cost map does not have.

use super::plan::{algorithm, smoothing};
use crate::{BenchArgs, load_any_scene};
use anyhow::{Context, Result, bail};
use flycrane::bench::{self, Entry, Record};
use flycrane::planning::Job;
use flycrane::scene::{Scene, SceneFile};
use indicatif::{ProgressBar, ProgressStyle};
use std::process::ExitCode;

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
        bail!("argument --planners: name at least one of rrt, trrt");
    }
    // Check every scene's start and goal before spending minutes.
    for scene in &scenes {
        for (label, violations) in start_goal_violations(scene) {
            if !violations.is_empty() {
                bail!(
                    "{}: the {label} configuration is invalid: {}",
                    scene.source(),
                    violations.join("; ")
                );
            }
        }
    }
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("argument --out: cannot create {}", dir.display()))?;
    }
    // One entry per planner and scene: each scene's own [planner] table (for a cost map, δ
    // and the resolution scaled to it) with the flags on top.
    let mut per_scene_entries = Vec::new();
    for scene in &scenes {
        let mut entries = Vec::new();
        for &p in &planners {
            let mut job = match scene {
                SceneFile::FlyCrane(s) => Job::for_scene(s, algorithm(p), 1),
                SceneFile::CostMap(s) => Job::for_costmap(s, algorithm(p), 1),
            };
            job.settings = args.tuning.apply(job.settings)?;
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
        let tick = || bar.inc(1);
        let mut r = match scene {
            SceneFile::FlyCrane(scene) => bench::run(
                std::slice::from_ref(scene),
                entries,
                args.runs,
                threads,
                &tick,
            ),
            SceneFile::CostMap(scene) => bench::run_costmap(
                std::slice::from_ref(scene),
                entries,
                args.runs,
                threads,
                &tick,
            ),
        }
        .map_err(|m| anyhow::anyhow!(m))?;
        for rec in &mut r {
            rec.scene = s;
        }
        records.extend(r);
    }
    bar.finish_and_clear();
    let names: Vec<&str> = scenes.iter().map(SceneFile::name).collect();
    let entries = &per_scene_entries[0];
    let table = bench::table_markdown_named(&names, entries, &records);
    let p = &entries[0].job.settings.params;
    // δ, once when every scene has the same, else scene by scene.
    let step_of = |s: usize| {
        let unit = match scenes[s] {
            SceneFile::FlyCrane(_) => " m",
            SceneFile::CostMap(_) => "",
        };
        format!("{}{unit}", per_scene_entries[s][0].job.settings.params.step)
    };
    let steps: Vec<String> = (0..scenes.len()).map(step_of).collect();
    let step = if steps.iter().all(|s| *s == steps[0]) {
        steps[0].clone()
    } else {
        let named: Vec<String> = names
            .iter()
            .zip(&steps)
            .map(|(n, s)| format!("{n} {s}"))
            .collect();
        named.join(", ")
    };
    println!(
        "Table I: {} runs per planner and scene, seeds 1..={}, {} smoothing, goal bias {}, δ {step}, T_rate {} (T-RRT), time limit {} s\n",
        args.runs,
        args.runs,
        entries[0].job.smoothing.name(),
        p.goal_bias,
        p.temperature_rate,
        entries[0].job.settings.max_time_s
    );
    println!("{table}");
    if let Some(dir) = &args.out {
        write_out(dir, &scenes, &names, entries, &records, &table)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The violations of each scene's start and goal (empty lists when valid).
fn start_goal_violations(scene: &SceneFile) -> [(&'static str, Vec<String>); 2] {
    match scene {
        SceneFile::FlyCrane(s) => {
            let v = flycrane::validity::Validator::new(s);
            [
                ("start", v.inspect(&s.start).violations),
                ("goal", v.inspect(&s.goal).violations),
            ]
        }
        SceneFile::CostMap(s) => [
            ("start", s.map.violations(&s.start)),
            ("goal", s.map.violations(&s.goal)),
        ],
    }
}

/// Writes table.md and runs.csv for every scene, and fig6.csv and a Fig. 6 picture for the
/// FlyCrane scenes among them.
fn write_out(
    dir: &std::path::Path,
    scenes: &[SceneFile],
    names: &[&str],
    entries: &[Entry],
    records: &[Record],
    table: &str,
) -> Result<()> {
    let write = |name: &str, bytes: &[u8]| {
        let path = dir.join(name);
        std::fs::write(&path, bytes)
            .with_context(|| format!("argument --out: cannot write {}", path.display()))
    };
    write("table.md", table.as_bytes())?;
    write(
        "runs.csv",
        bench::runs_csv_named(names, entries, records).as_bytes(),
    )?;
    // Fig. 6 over the FlyCrane scenes only, their records renumbered to match.
    let mut fly: Vec<Scene> = Vec::new();
    let mut fly_records = Vec::new();
    for (s, scene) in scenes.iter().enumerate() {
        if let SceneFile::FlyCrane(scene) = scene {
            let k = fly.len();
            fly.push(scene.clone());
            fly_records.extend(records.iter().filter(|r| r.scene == s).map(|r| Record {
                scene: k,
                ..r.clone()
            }));
        }
    }
    let mut written = vec!["table.md".to_string(), "runs.csv".to_string()];
    if !fly.is_empty() {
        write(
            "fig6.csv",
            bench::fig6_csv(&fly, entries, &fly_records).as_bytes(),
        )?;
        written.push("fig6.csv".to_string());
        for (s, scene) in fly.iter().enumerate() {
            let name = format!("fig6_{}.png", file_stem(&scene.name));
            let png = bench::plot::fig6_png(scene, s, entries, &fly_records, (900, 700))
                .map_err(|m| anyhow::anyhow!("drawing {name}: {m}"))?;
            write(&name, &png)?;
            written.push(name);
        }
    }
    let note = if fly.len() < scenes.len() {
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
