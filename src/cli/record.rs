//! `flycrane view [SCENE] --record OUT.gif|OUT.mp4`: a film of the planner at work, made
//! headless. Each planner is run once to learn when its first path comes; then again, from
//! the same seed, a steady number of expansions per frame ([`Schedule`]), so that the
//! first path arrives before the end; the rest of the film plays the path back, the
//! FlyCrane moving along it with its cables' tension ranges in the overlay. `--compare`
//! films two planners side by side at the same pace; `--camera orbit` circles the scene
//! once. The path, the format and (for MP4) ffmpeg are checked before any planning.

use super::picture;
use super::view::{headless_job, shown_algorithms};
use crate::output::Output;
use crate::planner::metrics::{arc_lengths, point_at};
use crate::planner::{Planner, Smoothing};
use crate::planners::PlannerId;
use crate::planning::Job;
use crate::problem::StateOf;
use crate::recording::{self, Format, Schedule, ffmpeg};
use crate::render::compare::render_side_by_side;
use crate::render::{FrameDesc, Headless};
use crate::views::{self, Drawn, Moment, TreeSegments, View, ViewVisit};
use anyhow::{Result, anyhow, bail};
use flycrane_cli::{CameraArg, ViewArgs, load_any_scene};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// `view --record`.
pub fn record(args: &ViewArgs) -> Result<ExitCode> {
    let Some(path) = args.record.clone() else {
        bail!("argument --record: missing");
    };
    let format = Format::of(&path)?;
    Output::check(&path, "--record")?;
    if format == Format::Mp4 {
        ffmpeg::available()?;
    }
    let scene = load_any_scene(args.scene.as_deref())?;
    views::dispatch(scene, Film { args, path, format })?
}

/// A film of one problem.
struct Film<'a> {
    args: &'a ViewArgs,
    path: PathBuf,
    format: Format,
}

/// One planner being filmed.
struct Filmed<D: View> {
    algorithm: PlannerId,
    planner: Box<dyn Planner<Arc<D::Space>>>,
    tree: TreeSegments,
    id: u64,
    /// Its expansion limit and time limit (a run without a path stops there).
    limit: (u64, Option<Duration>),
    started: Instant,
    /// The smoothed path, once found.
    path: Option<Vec<StateOf<D>>>,
}

impl<D: View> Filmed<D> {
    fn new(domain: &Drawn<D>, job: &Job, algorithm: PlannerId, id: u64) -> Result<Self> {
        let [start, goal] = domain.ends();
        let planner = algorithm
            .make::<D>(
                Arc::clone(domain.space()),
                start,
                goal,
                job.settings.params,
                job.seed,
            )
            .map_err(|e| anyhow!("{}: {e}", domain.source()))?;
        let limits = job.settings.limits();
        Ok(Self {
            algorithm,
            planner,
            tree: TreeSegments::new(id),
            id,
            limit: (limits.max_expansions.unwrap_or(u64::MAX), limits.max_time),
            started: Instant::now(),
            path: None,
        })
    }

    /// Steps until the first path, `target` expansions, or the run's limits.
    fn step_until(&mut self, target: u64) {
        let (max_x, max_t) = self.limit;
        while !self.planner.is_solved()
            && self.planner.expansions() < target.min(max_x)
            && max_t.is_none_or(|t| self.started.elapsed() < t)
        {
            self.planner.step();
        }
    }

    /// Steps as [`Self::step_until`] does, then brings the drawn tree and path up to date.
    fn advance(&mut self, target: u64, job: &Job, domain: &Drawn<D>) {
        self.step_until(target);
        if self.planner.rewires() {
            // Rewired edges moved: draw the tree afresh.
            self.tree = TreeSegments::new(self.id);
        }
        self.tree
            .extend_from_placed(self.planner.trees(), |s| domain.node_point(s));
        self.tree
            .extend_links_placed(self.planner.trees(), self.planner.links(), |s| {
                domain.node_point(s)
            });
        if self.path.is_none()
            && let Some(p) = self.planner.path()
        {
            let own = Job {
                smoothing: Smoothing::default_for(self.algorithm.is_anytime()),
                ..*job
            };
            self.path = Some(own.smooth(self.planner.space(), &p));
        }
    }

    /// When its first path comes (expansions), or where it ends without one; on a terminal,
    /// a progress line once it takes longer than a second.
    fn first_path(mut self) -> (Option<u64>, u64) {
        let mut progress =
            picture::Progress::new(format!("{} (to time the film)", self.algorithm.name()));
        // In slices, so that the line moves while the planner searches.
        let mut target = 0u64;
        loop {
            target = target.saturating_add(2048);
            self.step_until(target);
            progress.update(self.planner.as_ref());
            if self.planner.expansions() < target {
                break;
            }
        }
        progress.finish();
        let x = self.planner.expansions();
        (self.planner.is_solved().then_some(x), x)
    }

    /// The overlay's lines: planner, N and X, and the path or the playback.
    fn status(&self, job: &Job, playback: Option<f64>) -> Vec<String> {
        let mut named = *job;
        named.planner = self.algorithm;
        let mut lines = vec![
            format!("planner {}, seed {}", named.planner_name(), job.seed),
            format!(
                "N {} nodes, X {} expansions",
                self.planner.nodes(),
                self.planner.expansions()
            ),
        ];
        lines.push(match (&self.path, playback) {
            (Some(_), Some(f)) => format!("playing the path back: {:.0}%", f * 100.0),
            (Some(p), None) => format!("first path: {} waypoints", p.len()),
            (None, _) => "growing the tree".to_string(),
        });
        lines
    }
}

impl ViewVisit for Film<'_> {
    type Output = Result<ExitCode>;

    fn visit<K: View>(self, problem: Drawn<K>) -> Result<ExitCode> {
        let args = self.args;
        let (job, mut headless) = headless_job(problem.problem(), args)?;
        let algorithms = shown_algorithms(args, &job);
        let frames = ((f64::from(args.fps) * args.duration).round() as u32).max(1);
        let mut solved_at = None;
        let mut ended_at = 0;
        for &a in &algorithms {
            let (solved, ended) = Filmed::new(&problem, &job, a, 0)?.first_path();
            solved_at = solved_at.max(solved);
            ended_at = ended_at.max(ended);
        }
        let schedule = Schedule::new(frames, solved_at, ended_at);
        let mut runs = algorithms
            .iter()
            .enumerate()
            .map(|(k, &a)| Filmed::new(&problem, &job, a, k as u64 + 1))
            .collect::<Result<Vec<_>>>()?;
        let size = match args.size() {
            (w, h) if args.compare => (w / 2 * 2, h),
            wh => wh,
        };
        let mut film = recording::open(self.format, &self.path, size, args.fps)?;
        let bar = progress(frames);
        let started = Instant::now();
        for k in 0..frames {
            let playback = schedule.playback_at(k);
            for r in &mut runs {
                r.advance(schedule.expansions_at(k), &job, &problem);
            }
            {
                let mut trees: Vec<_> = runs.iter_mut().map(|r| &mut r.tree).collect();
                picture::robust_colours(&mut trees);
            }
            let orbit = (args.camera == CameraArg::Orbit)
                .then(|| std::f32::consts::TAU * k as f32 / frames as f32);
            let image = draw(
                (&problem, args),
                &runs,
                (&job, playback, orbit),
                size,
                &mut headless,
            )?;
            film.push(&image)?;
            bar.inc(1);
        }
        bar.finish_and_clear();
        let bytes = film.finish()?;
        let solved: Vec<String> = runs
            .iter()
            .map(|r| {
                format!(
                    "{} {} at X {}",
                    r.algorithm.name(),
                    if r.path.is_some() {
                        "solved"
                    } else {
                        "no path"
                    },
                    r.planner.expansions()
                )
            })
            .collect();
        eprintln!(
            "wrote {} ({frames} frames, {}x{}, {} s at {} fps, {} KB, made in {:.1} s): {}",
            self.path.display(),
            size.0,
            size.1,
            args.duration,
            args.fps,
            bytes.div_ceil(1024),
            started.elapsed().as_secs_f64(),
            solved.join("; ")
        );
        Ok(ExitCode::SUCCESS)
    }
}

/// One frame: each run's tree and path, the FlyCrane at the start while growing and along
/// the path in the playback (with its gauges); `orbit`, the camera's turn so far.
fn draw<D: View>(
    (domain, args): (&Drawn<D>, &ViewArgs),
    runs: &[Filmed<D>],
    (job, playback, orbit): (&Job, Option<f64>, Option<f32>),
    (width, height): (u32, u32),
    headless: &mut Headless,
) -> Result<image::RgbaImage> {
    let per_view = if runs.len() > 1 { width / 2 } else { width };
    // Framed on the start and the goal: the camera holds still while the paths appear.
    let focus = picture::focus(domain, std::iter::empty());
    let mut camera = picture::camera(args, domain, (per_view, height), &focus);
    if let Some(turn) = orbit {
        camera.orbit(turn, 0.0);
    }
    let [start, goal] = domain.ends();
    let frames: Vec<FrameDesc<'_>> = runs
        .iter()
        .map(|r| {
            let shown = match (&r.path, playback) {
                (Some(p), Some(f)) if p.len() >= 2 => {
                    let space = r.planner.space();
                    let arc = arc_lengths(space, p);
                    point_at(space, p, &arc, arc.last().copied().unwrap_or(0.0) * f).1
                }
                _ => start.clone(),
            };
            let mut frame = domain.frame(&Moment {
                camera,
                shown: Some(shown),
                ends: [(&start, true), (&goal, true)],
                tree: Some(&r.tree),
                path: r.path.as_deref(),
                status: Some(r.status(job, playback)),
                height_px: height,
                step: None,
                gauges: playback.is_some(),
            });
            let seen = picture::focus(domain, r.path.as_deref());
            picture::finish(args, domain, &mut frame, r.path.is_some(), &seen);
            frame
        })
        .collect();
    Ok(match frames.as_slice() {
        [one] => {
            if runs[0].planner.rewires() {
                headless.renderer.forget_tree();
            }
            headless.render(one, width, height)?
        }
        [left, right] => render_side_by_side(headless, left, right, per_view, height)?,
        _ => bail!("nothing to film"),
    })
}

/// A bar over the frames, on a terminal.
fn progress(frames: u32) -> ProgressBar {
    if !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        return ProgressBar::hidden();
    }
    let b = ProgressBar::new(u64::from(frames));
    if let Ok(style) =
        ProgressStyle::with_template("[{elapsed_precise}] {bar:40} {pos}/{len} frames, eta {eta}")
    {
        b.set_style(style);
    }
    b
}
