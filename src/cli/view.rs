//! `flycrane view [SCENE] --render OUT.png`: plan (seeded, to completion or its limits, or
//! `--iterations` expansions), draw the final frame offscreen and write the PNG; no window.
//! The output path and the adapter are checked before planning, so a bad path or a machine
//! with no adapter fails at once with exit 2. Without `--render`, the desktop window
//! ([`window`]): refused with exit 2 where there is no display.

use super::picture;
use crate::app::window::RunReport;
use crate::app::{Viewer, WindowOptions, WindowReport};
use crate::output::Output;
use crate::planner::metrics::{arc_lengths, path_metrics, point_at};
use crate::planner::parameters::Settings;
use crate::planner::{Control, Expansion, Outcome, Planner, Smoothing};
use crate::planners::PlannerId;
use crate::planning::{Job, SceneName, check_scene, read_path};
use crate::problem::{Problem, StateOf};
use crate::render::compare::render_side_by_side;
use crate::render::{FrameDesc, Headless};
use crate::views::{self, Drawn, Moment, TreeSegments, View, ViewVisit};
use anyhow::{Result, anyhow, bail};
use flycrane_cli::{ViewArgs, view_scene};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

/// The usage line the window's refusal prints.
const RENDER_USAGE: &str = "Usage: flycrane view [SCENE] --render OUT.png [--width W] [--height H] \
[--planner P] [--seed N] [--iterations N] [--view iso|front|side|top]";

/// Whether the environment names a display winit can open a window on.
fn has_display() -> bool {
    ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|s| !s.is_empty()))
}

/// `flycrane view` without `--render`: the desktop window.
fn window(args: &ViewArgs) -> Result<ExitCode> {
    if !has_display() {
        bail!(
            "no display to open the viewer's window on (neither DISPLAY nor WAYLAND_DISPLAY is \
set); render a picture instead with --render OUT.png, or run under a virtual display \
(xvfb-run)\n{RENDER_USAGE}"
        );
    }
    if let Some(path) = &args.screenshot {
        // Fail before opening the window; nothing is created.
        Output::check(path, "--screenshot")?;
    }
    let scene = view_scene(args.scene.as_deref(), args.path.as_deref())?;
    // The flags fail here, on any settings, so that the viewer's own can take them as given.
    tune(args, Settings::default())?;
    let mut viewer = Viewer::for_scene_with(scene, args.planner, args.seed, |s| {
        tune(args, s).unwrap_or(s)
    })?;
    viewer.set_versus(args.versus)?;
    viewer.set_compare(args.compare)?;
    viewer
        .open_mut()
        .set_tree_style(super::tree_style(args.tree));
    if let Some(path) = &args.path {
        let text = std::fs::read_to_string(path)
            .map_err(|e| anyhow!("argument --path: cannot read {}: {e}", path.display()))?;
        let open = viewer.open_mut();
        flycrane_cli::path_scene_checked(
            open.check_path_scene(&text, args.force),
            &open.scene_name(),
            path,
            "argument --path: ",
        )?;
        let invalid = viewer
            .open_mut()
            .load_path_json(&text)
            .map_err(|e| anyhow!("argument --path: {}: {e}", path.display()))?;
        viewer.open_mut().set_path_file(path.display().to_string());
        if let Some(why) = invalid {
            eprintln!("note: argument --path: {}: {why}", path.display());
        }
    }
    let options = WindowOptions {
        size: {
            let (w, h) = args.size();
            [w, h]
        },
        // A path to play back: the planner waits for Run, so the path stays.
        run: args.path.is_none(),
        frames: args.frames,
        screenshot: args.screenshot.clone(),
        orbit: args.camera == flycrane_cli::CameraArg::Orbit,
    };
    let report = crate::app::window::run(viewer, options)?;
    eprintln!("{}", exit_line(&report));
    if let Some(path) = &args.screenshot {
        eprintln!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// The line the window prints when it closes: frames, adapter, each run's N, X and expanding
/// time (both runs' in compare mode), the first view's tree buffer and the median frame times.
fn exit_line(report: &WindowReport) -> String {
    let runs: Vec<String> = report.runs.iter().map(run_numbers).collect();
    let buffer = match report.runs.as_slice() {
        [first, _, ..] => format!("{}'s tree buffer", first.name),
        _ => "tree buffer".to_owned(),
    };
    format!(
        "window closed after {} frames ({:.1} frames/s; adapter {}, surface {}); {}; {buffer} \
{} segments in {} writes, grown {} times; median frame {} while planning, {} with the planner \
stopped; tree layer drawn whole {} times, appended to {}, reused {}, reduced {}",
        report.frames,
        report.frames_per_s,
        report.adapter,
        report.surface_format,
        runs.join("; "),
        report.tree_segments,
        report.tree_writes,
        report.tree_grows,
        milliseconds(report.frame_ms.planning),
        milliseconds(report.frame_ms.stopped),
        report.tree_layer.whole,
        report.tree_layer.appended,
        report.tree_layer.reused,
        report.tree_layer.reduced,
    )
}

/// `RRT: N … nodes, X … expansions in … s of expanding time`.
fn run_numbers(run: &RunReport) -> String {
    format!(
        "{}: N {} nodes, X {} expansions in {:.2} s of expanding time",
        run.name, run.nodes, run.expansions, run.expanding_s
    )
}

/// `settings` with `view`'s tuning flags and `--iterations` (a limit on X) on top.
fn tune(args: &ViewArgs, settings: Settings) -> Result<Settings> {
    let mut s = args.tuning.apply(settings)?;
    if let Some(n) = args.iterations {
        s.set("max_expansions", n as f64)
            .map_err(|m| anyhow!("argument --iterations: {m}"))?;
    }
    Ok(s)
}

/// `flycrane view`.
pub fn view(args: &ViewArgs) -> Result<ExitCode> {
    let planners: &[PlannerId] = if args.compare {
        &[args.versus, args.planner]
    } else {
        &[args.planner]
    };
    args.tuning.note_unread(planners);
    if args.record.is_some() {
        return super::record::record(args);
    }
    let Some(out_path) = &args.render else {
        return window(args);
    };
    let out = Output::check(out_path, "--render")?;
    let scene = view_scene(args.scene.as_deref(), args.path.as_deref())?;
    views::dispatch(scene, Render { args, out })?
}

/// `--render` writes PNG: another extension is refused (after the scene's own checks, before
/// planning), naming it.
fn png_only(path: &std::path::Path) -> Result<()> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_lowercase())
        .unwrap_or_default();
    if ext == "png" {
        return Ok(());
    }
    let named = if ext.is_empty() {
        "no extension".to_string()
    } else {
        format!("the extension .{ext}")
    };
    anyhow::bail!(
        "argument --render: {} has {named}; --render writes PNG pictures (OUT.png); \
         --record writes GIF or MP4 films",
        path.display()
    )
}

/// `view --render` on one problem: plan, draw the final frame, write the PNG whole.
struct Render<'a> {
    args: &'a ViewArgs,
    out: Output,
}

impl ViewVisit for Render<'_> {
    type Output = Result<ExitCode>;

    fn visit<K: View>(self, problem: Drawn<K>) -> Result<ExitCode> {
        let args = self.args;
        let given = args
            .path
            .as_deref()
            .map(|file| given_path(problem.problem(), file, args.force))
            .transpose()?;
        let (job, mut headless) = headless_job(problem.problem(), args)?;
        png_only(self.out.path())?;
        let (image, summary) = match given {
            Some((file, path)) => {
                let run = pictured_path(&problem, &job, file, path);
                render_runs(&problem, args, &mut headless, vec![run])?
            }
            None => render(&problem, &job, args, &mut headless)?,
        };
        let mut png = Vec::new();
        image
            .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
            .map_err(|e| anyhow!("argument --render: cannot encode the picture: {e}"))?;
        self.out.write(&png)?;
        eprintln!(
            "wrote {} ({}x{}): {summary}",
            self.out.path().display(),
            image.width(),
            image.height()
        );
        Ok(ExitCode::SUCCESS)
    }
}

/// The job `view`'s flags describe on `problem` (its ends checked) and the headless
/// renderer, its adapter named on stderr: what `--render` and `--record` start with.
pub(super) fn headless_job<P: Problem>(problem: &P, args: &ViewArgs) -> Result<(Job, Headless)> {
    let mut job = Job::for_problem(problem, args.planner, args.seed);
    job.settings = tune(args, job.settings)?;
    flycrane_cli::ends_valid(problem)?;
    let headless = Headless::new()?;
    eprintln!("adapter: {}", headless.gpu.describe());
    Ok((job, headless))
}

/// The planners a picture or film shows: `--versus` then `--planner` with `--compare`,
/// else the job's.
pub(super) fn shown_algorithms(args: &ViewArgs, job: &Job) -> Vec<PlannerId> {
    if args.compare {
        vec![args.versus, job.planner]
    } else {
        vec![job.planner]
    }
}

/// One planner's run for a picture: its tree, its smoothed path and the summary line.
struct Pictured<St> {
    algorithm: PlannerId,
    tree: TreeSegments,
    path: Option<Vec<St>>,
    shown: St,
    status: Vec<String>,
    summary: String,
}

/// When a picture's anytime planner stops by default, `t_first` seconds having passed for
/// its first path: at twice that, and at least a second after it.
pub(super) fn first_stop(t_first: f64) -> f64 {
    (2.0 * t_first).max(t_first + 1.0)
}

/// Plans with `algorithm` as `job` says on `domain` and keeps what the picture shows (with
/// `--compare`, the path's MW and maxC among the status lines).
fn plan_for_picture<D: View>(
    domain: &Drawn<D>,
    (job, args): (&Job, &ViewArgs),
    algorithm: PlannerId,
    id: u64,
) -> Result<Pictured<StateOf<D>>> {
    let with_costs = args.compare;
    let [start, goal] = domain.ends();
    let mut planner = algorithm
        .make::<D>(
            Arc::clone(domain.space()),
            start.clone(),
            goal,
            job.settings.params,
            job.seed,
        )
        .map_err(|e| anyhow!("{}: {e}", domain.source()))?;
    let started = Instant::now();
    let mut progress = picture::Progress::new(algorithm.name());
    let stop_early = algorithm.is_anytime() && !picture::limits_given(args);
    let mut observer = |p: &dyn Planner<Arc<D::Space>>, _: &Expansion| {
        progress.update(p);
        match p.progress().first() {
            Some(first)
                if stop_early && started.elapsed().as_secs_f64() >= first_stop(first.time_s) =>
            {
                Control::Stop
            }
            _ => Control::Continue,
        }
    };
    let outcome = planner.run(&job.settings.limits(), &mut observer);
    progress.finish();
    let time_s = started.elapsed().as_secs_f64();
    let mut tree = TreeSegments::new(id);
    tree.extend_from_placed(planner.trees(), |s| domain.node_point(s));
    tree.extend_links_placed(planner.trees(), planner.links(), |s| domain.node_point(s));
    let own = Job {
        planner: algorithm,
        smoothing: Smoothing::default_for(algorithm.is_anytime()),
        ..*job
    };
    let path = planner.path().map(|p| own.smooth(planner.space(), &p));
    // The configuration drawn solid: half way along the path, else the start.
    let shown = match &path {
        Some(p) if p.len() >= 2 => {
            let arc = arc_lengths(planner.space(), p);
            let half = arc.last().copied().unwrap_or(0.0) * 0.5;
            point_at(planner.space(), p, &arc, half).1
        }
        _ => start,
    };
    let result = match (outcome, &path, planner.best_cost()) {
        (Outcome::Solved, _, _) => format!(
            "solved in {time_s:.2} s, path of {} waypoints",
            path.as_ref().map_or(0, Vec::len)
        ),
        (Outcome::Stopped, Some(p), Some(cost)) if stop_early => format!(
            "best path ({} waypoints, cost {cost:.3e}) after {time_s:.1} s, stopped soon after \
             its first path (--max-time to go on)",
            p.len()
        ),
        (other, Some(p), Some(cost)) => format!(
            "best path ({} waypoints, cost {cost:.3e}) at {}",
            p.len(),
            other.describe(&job.settings.limits())
        ),
        (other, _, _) => format!(
            "no path yet: stopped by {}",
            other.describe(&job.settings.limits())
        ),
    };
    let mut named = *job;
    named.planner = algorithm;
    let mut status = vec![
        format!("planner {}, seed {}", named.planner_name(), job.seed),
        format!(
            "N {} nodes, X {} expansions",
            planner.nodes(),
            planner.expansions()
        ),
        result.clone(),
    ];
    if let (Some(p), true) = (&path, with_costs) {
        let m = path_metrics(planner.space(), p, job.settings.params.edge_resolution);
        status.push(format!(
            "MW {:.3e}, maxC {:.3e}",
            m.mechanical_work, m.max_cost
        ));
    }
    let summary = format!(
        "{}: {result}, N {}, X {}",
        algorithm.name(),
        planner.nodes(),
        planner.expansions()
    );
    Ok(Pictured {
        algorithm,
        tree,
        path,
        shown,
        status,
        summary,
    })
}

/// `--path FILE` read for a picture, checked against the scene (`--force` to draw another
/// scene's): its name as given and its waypoints.
fn given_path<P: Problem>(
    problem: &P,
    file: &std::path::Path,
    force: bool,
) -> Result<(String, Vec<StateOf<P>>)> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| anyhow!("argument --path: cannot read {}: {e}", file.display()))?;
    flycrane_cli::path_scene_checked(
        check_scene(problem, &text, force),
        &SceneName::of(problem),
        file,
        "argument --path: ",
    )?;
    let path = read_path(problem, &text)
        .map_err(|e| anyhow!("argument --path: {}: {e}", file.display()))?;
    Ok((file.display().to_string(), path))
}

/// A given path as a picture shows it: the path as it is, no tree, the configuration half
/// way along drawn solid, its metrics in the status lines.
fn pictured_path<D: View>(
    domain: &Drawn<D>,
    job: &Job,
    file: String,
    path: Vec<StateOf<D>>,
) -> Pictured<StateOf<D>> {
    let space = domain.space();
    let arc = arc_lengths(space, &path);
    let half = arc.last().copied().unwrap_or(0.0) * 0.5;
    let shown = point_at(space, &path, &arc, half).1;
    let m = path_metrics(space, &path, job.settings.params.edge_resolution);
    let result = format!("path of {} waypoints from {file}", path.len());
    Pictured {
        algorithm: job.planner,
        tree: TreeSegments::new(1),
        status: vec![
            result.clone(),
            format!("MW {:.3e}, maxC {:.3e}", m.mechanical_work, m.max_cost),
        ],
        summary: result,
        shown,
        path: Some(path),
    }
}

/// Plans on `domain` and draws the final frame (with `--compare`, `--versus`'s beside the planner's, the
/// two trees on one cost scale); returns the picture and a summary line.
fn render<D: View>(
    domain: &Drawn<D>,
    job: &Job,
    args: &ViewArgs,
    headless: &mut Headless,
) -> Result<(image::RgbaImage, String)> {
    let algorithms = shown_algorithms(args, job);
    let mut runs = Vec::new();
    for (k, a) in algorithms.into_iter().enumerate() {
        runs.push(plan_for_picture(domain, (job, args), a, k as u64 + 1)?);
    }
    render_runs(domain, args, headless, runs)
}

/// Draws the final frame of `runs` (one, or two side by side, their trees on one cost
/// scale); returns the picture and a summary line.
fn render_runs<D: View>(
    domain: &Drawn<D>,
    args: &ViewArgs,
    headless: &mut Headless,
    mut runs: Vec<Pictured<StateOf<D>>>,
) -> Result<(image::RgbaImage, String)> {
    {
        let mut trees: Vec<_> = runs.iter_mut().map(|r| &mut r.tree).collect();
        picture::robust_colours(&mut trees);
    }
    let (width, height) = args.size();
    // With --compare each view is `width` wide: the picture is twice as wide.
    let focus = picture::focus(domain, runs.iter().filter_map(|r| r.path.as_deref()));
    let camera = picture::camera(args, domain, (width, height), &focus);
    let [start, goal] = domain.ends();
    let frames: Vec<FrameDesc<'_>> = runs
        .iter()
        .map(|r| {
            let mut frame = domain.frame(&Moment {
                camera,
                shown: Some(r.shown.clone()),
                ends: [(&start, true), (&goal, true)],
                tree: Some(&r.tree),
                path: r.path.as_deref(),
                status: Some(r.status.clone()),
                height_px: height,
                step: None,
                gauges: false,
            });
            picture::finish(args, domain, &mut frame, r.path.is_some(), &focus);
            frame
        })
        .collect();
    let image = match frames.as_slice() {
        [one] => headless.render(one, width, height)?,
        [left, right] => render_side_by_side(headless, left, right, width, height)?,
        _ => bail!("nothing to draw"),
    };
    let summary: Vec<String> = runs
        .iter()
        .map(|r| {
            if runs.len() > 1 {
                r.summary.clone()
            } else {
                r.summary
                    .trim_start_matches(&format!("{}: ", r.algorithm.name()))
                    .to_string()
            }
        })
        .collect();
    Ok((image, summary.join("; ")))
}

/// A median frame time: `12.3 ms`, or `not measured` where no frame was drawn.
fn milliseconds(ms: Option<f64>) -> String {
    ms.map_or_else(|| "not measured".to_owned(), |ms| format!("{ms:.1} ms"))
}
