//! `flycrane view [SCENE] --render OUT.png`: plan (seeded, to completion or its limits, or
//! `--iterations` expansions), draw the final frame offscreen and write the PNG; no window.
//! The output path and the adapter are checked before planning, so a bad path or a machine
//! with no adapter fails at once with exit 2. Without `--render`, the desktop window
//! ([`window`]): refused with exit 2 where there is no display.

use crate::cli::plan::algorithm;
use crate::{ViewArgs, load_scene};
use anyhow::{Context, Result, bail};
use flycrane::app::{FrameBuilder, FrameContent, TreeSegments, Viewer, ViewerState, WindowOptions};
use flycrane::planner::metrics::{arc_lengths, point_at};
use flycrane::planner::{Control, Expansion, Outcome, Planner};
use flycrane::planning::{self, Job};
use flycrane::render::Headless;
use flycrane::spaces::FlyCraneSpace;
use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

/// The usage line the window's refusal prints.
const RENDER_USAGE: &str = "Usage: flycrane view [SCENE] --render OUT.png [--width W] [--height H] \
[--planner trrt|rrt] [--seed N] [--iterations N]";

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
        // Fail before opening the window, and leave no empty file behind on success's way.
        drop(OutputFile::create(path, "--screenshot")?);
    }
    let scene = load_scene(args.scene.as_deref())?;
    let mut state = ViewerState::new(scene, algorithm(args.planner), args.seed)?;
    state.set_compare(args.compare)?;
    let options = WindowOptions {
        size: [args.width, args.height],
        run: true,
        frames: args.frames,
        screenshot: args.screenshot.clone(),
    };
    let report = flycrane::app::window::run(Viewer::FlyCrane(state), options)?;
    eprintln!(
        "window closed after {} frames ({:.1} frames/s; adapter {}, surface {}); N {} nodes, \
tree buffer {} segments in {} writes, grown {} times",
        report.frames,
        report.frames_per_s,
        report.adapter,
        report.surface_format,
        report.nodes,
        report.tree_segments,
        report.tree_writes,
        report.tree_grows
    );
    if let Some(path) = &args.screenshot {
        eprintln!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// Creates `path` (so that an unwritable path fails before planning) and returns a guard
/// that removes it unless [`OutputFile::keep`] is called.
struct OutputFile<'a> {
    path: &'a Path,
    keep: bool,
}

impl<'a> OutputFile<'a> {
    fn create(path: &'a Path, flag: &str) -> Result<Self> {
        if path.is_dir() {
            bail!("argument {flag}: {} is a directory", path.display());
        }
        std::fs::File::create(path)
            .with_context(|| format!("argument {flag}: cannot write {}", path.display()))?;
        Ok(Self { path, keep: false })
    }

    fn keep(&mut self) {
        self.keep = true;
    }
}

impl Drop for OutputFile<'_> {
    fn drop(&mut self) {
        if !self.keep {
            let _ = std::fs::remove_file(self.path);
        }
    }
}

/// `flycrane view`.
pub fn view(args: &ViewArgs) -> Result<ExitCode> {
    let Some(out_path) = &args.render else {
        return window(args);
    };
    let mut out = OutputFile::create(out_path, "--render")?;
    let scene = load_scene(args.scene.as_deref())?;
    let mut job = Job::for_scene(&scene, algorithm(args.planner), args.seed);
    if let Some(n) = args.iterations {
        job.settings
            .set("max_expansions", n as f64)
            .map_err(|m| anyhow::anyhow!("argument --iterations: {m}"))?;
    }
    let mut headless = Headless::new()?;
    eprintln!("adapter: {}", headless.gpu.describe());

    let mut planner = planning::planner(&scene, &job).map_err(|e| {
        anyhow::anyhow!(
            "{}: {e}; run `flycrane check` on it for the reasons",
            scene.source
        )
    })?;
    let started = Instant::now();
    let mut observer = |_: &Planner<FlyCraneSpace>, _: &Expansion| Control::Continue;
    let outcome = planner.run(&job.settings.limits(), &mut observer);
    let time_s = started.elapsed().as_secs_f64();
    let mut tree = TreeSegments::new(1);
    tree.extend_from(planner.trees());
    let path = planner.path().map(|p| job.smooth(planner.space(), &p));
    // The crane drawn solid: half way along the path, else at the start.
    let crane_at = match &path {
        Some(p) if p.len() >= 2 => {
            let arc = arc_lengths(planner.space(), p);
            let half = arc.last().copied().unwrap_or(0.0) * 0.5;
            point_at(planner.space(), p, &arc, half).1
        }
        _ => scene.start,
    };
    let limits = job.settings.limits();
    let result = match outcome {
        Outcome::Solved => format!(
            "solved in {time_s:.2} s, path of {} waypoints",
            path.as_ref().map_or(0, Vec::len)
        ),
        other => format!("no path yet: stopped by {}", other.describe(&limits)),
    };
    let status = vec![
        format!("planner {}, seed {}", job.planner_name(), job.seed),
        format!(
            "N {} nodes, X {} expansions",
            planner.nodes(),
            planner.expansions()
        ),
        result.clone(),
    ];
    let builder = FrameBuilder::new(&scene);
    let (width, height) = (args.width, args.height);
    let content = FrameContent {
        ends: None,
        camera: builder.camera(width as f32 / height as f32),
        crane_at: Some(crane_at),
        tree: Some(&tree),
        path: path.as_deref(),
        status: Some(status),
        height_px: height,
    };
    let frame = builder.frame(&content);
    let image = headless.render(&frame, width, height)?;
    image
        .save_with_format(out_path, image::ImageFormat::Png)
        .with_context(|| format!("argument --render: cannot write {}", out_path.display()))?;
    out.keep();
    eprintln!(
        "wrote {} ({width}x{height}): {}, N {}, X {}",
        out_path.display(),
        result,
        planner.nodes(),
        planner.expansions()
    );
    Ok(ExitCode::SUCCESS)
}
