//! What `--render` and `--record` share about a picture: its camera (`--view`,
//! `--look-from`, `--look-at`, else framed on the start, the goal and the paths), the tree's
//! look once a path exists (`--tree`), obstacles made see-through where they would hide what
//! matters, the tree's colours over the 2nd to 98th percentile of its costs, and a progress
//! line on a terminal while a planner runs longer than a second.

use crate::planner::Planner;
use crate::render::FrameDesc;
use crate::views::{Drawn, Framing, NamedView, TreeSegments, View};
use flycrane_cli::{OverlayArg, ViewArg, ViewArgs};
use glam::Vec3;
use indicatif::{ProgressBar, ProgressStyle};
use std::time::{Duration, Instant};

/// The percentiles of the node costs the tree's colours span.
pub const COST_QUANTILES: (f64, f64) = (0.02, 0.98);

/// Whether the command line limits the planners (`--iterations`, or `max_time_s`,
/// `max_expansions` or `target_cost` by flag or `--set`): else a picture's anytime planner
/// stops by itself once its picture has something to show.
pub fn limits_given(args: &ViewArgs) -> bool {
    const LIMITS: [&str; 3] = ["max_time_s", "max_expansions", "target_cost"];
    args.iterations.is_some()
        || args
            .tuning
            .flags
            .iter()
            .any(|(name, _)| LIMITS.contains(name))
        || args
            .tuning
            .set
            .iter()
            .any(|s| LIMITS.contains(&s.split('=').next().unwrap_or_default().trim()))
}

/// The camera choice `args` make.
pub fn framing(args: &ViewArgs) -> Framing {
    match (args.look_from, args.look_at, args.view) {
        (Some(from), Some(at), _) => Framing::Look {
            from: Vec3::from(from),
            at: Vec3::from(at),
        },
        (_, _, Some(v)) => Framing::Named(match v {
            ViewArg::Iso => NamedView::Iso,
            ViewArg::Front => NamedView::Front,
            ViewArg::Side => NamedView::Side,
            ViewArg::Top => NamedView::Top,
        }),
        _ => Framing::Auto,
    }
}

/// The overlay panel's width, egui points (its 280 and the margins).
const OVERLAY_POINTS: f32 = 300.0;

/// The camera of a picture (one view) of `size` pixels whose focus points are `focus`:
/// [`framing`]'s, framed in the part of the picture the overlay panel leaves free (its left
/// side is the panel's), with `--look-from` or `--look-at` alone moving only the eye or the
/// target of the framed view.
pub fn camera<D: View>(
    args: &ViewArgs,
    domain: &Drawn<D>,
    (width, height): (u32, u32),
    focus: &[[f32; 3]],
) -> crate::render::Camera {
    let aspect = width as f32 / height.max(1) as f32;
    let framing = framing(args);
    let mut framed = framing.camera(domain, aspect, focus);
    if !matches!(framing, Framing::Look { .. }) {
        // The share of the width under the panel: frame in the rest, then shift the view so
        // that the framed box sits there.
        let ppp = crate::render::overlay::pixels_per_point([width, height]);
        let covered = (OVERLAY_POINTS * ppp / width.max(1) as f32).clamp(0.0, 0.5);
        let (lo, hi) = D::focus_box(domain.drawing(), focus);
        framed.fit_box(lo, hi, aspect * (1.0 - covered));
        framed.pan(-0.5 * covered * aspect, 0.0);
    }
    match (args.look_from, args.look_at) {
        (Some(from), None) => {
            crate::render::Camera::looking(Vec3::from(from), framed.target, framed.fov_y)
        }
        (None, Some(at)) => {
            crate::render::Camera::looking(framed.eye(), Vec3::from(at), framed.fov_y)
        }
        _ => framed,
    }
}

/// Where the start, the goal and every waypoint of `paths` are drawn.
pub fn focus<'p, D: View>(
    domain: &Drawn<D>,
    paths: impl IntoIterator<Item = &'p [crate::problem::StateOf<D>]>,
) -> Vec<[f32; 3]> {
    let [start, goal] = domain.ends();
    let mut points = vec![domain.node_point(&start), domain.node_point(&goal)];
    for p in paths {
        points.extend(p.iter().map(|s| domain.node_point(s)));
    }
    points
}

/// Colours each of `trees` over the same robust range: from the lowest 2nd to the highest
/// 98th percentile of their node costs.
pub fn robust_colours(trees: &mut [&mut TreeSegments]) {
    let scale = trees
        .iter()
        .filter_map(|t| t.quantile_scale(COST_QUANTILES))
        .reduce(crate::render::colormap::LogScale::union);
    for t in trees {
        t.show_with_scale(scale);
    }
}

/// `frame` as a picture shows it: the tree faint and thin beneath a path (as `--tree` says),
/// what would hide `focus` see-through, the overlay as `--overlay` says, and the colour bar
/// saying its range is robust.
pub fn finish<D: View>(
    args: &ViewArgs,
    domain: &Drawn<D>,
    frame: &mut FrameDesc<'_>,
    has_path: bool,
    focus: &[[f32; 3]],
) {
    super::tree_style(args.tree).apply(frame, has_path);
    domain.reveal(frame, focus);
    match args.overlay {
        OverlayArg::Full => {}
        OverlayArg::Minimal => {
            if let Some(overlay) = &mut frame.overlay {
                overlay.title.clear();
                overlay.lines.clear();
            }
        }
        OverlayArg::None => frame.overlay = None,
    }
    if let Some(overlay) = &mut frame.overlay {
        for bar in overlay
            .color_bars
            .iter_mut()
            .filter(|b| b.title.starts_with("tree"))
        {
            bar.title.push_str(", 2nd-98th percentile");
        }
    }
}

/// A progress line on a terminal for a planner that runs longer than a second: its
/// expansions, nodes and best cost, a few times a second.
pub struct Progress {
    bar: Option<ProgressBar>,
    started: Instant,
    last: Instant,
    what: String,
}

impl Progress {
    /// A line for planning `what` (shown once a second has passed, on a terminal only).
    pub fn new(what: impl Into<String>) -> Self {
        Self {
            bar: None,
            started: Instant::now(),
            last: Instant::now(),
            what: what.into(),
        }
    }

    /// Updates the line from `planner`.
    pub fn update<S: crate::planner::Space>(&mut self, planner: &dyn Planner<S>) {
        if self.last.elapsed() < Duration::from_millis(150) {
            return;
        }
        self.last = Instant::now();
        if self.bar.is_none() && self.started.elapsed() >= Duration::from_secs(1) {
            self.bar = std::io::IsTerminal::is_terminal(&std::io::stderr()).then(|| {
                let bar = ProgressBar::new_spinner();
                if let Ok(style) = ProgressStyle::with_template("{spinner} [{elapsed}] {msg}") {
                    bar.set_style(style);
                }
                bar
            });
        }
        if let Some(bar) = &self.bar {
            let best = planner
                .best_cost()
                .map_or("no path yet".to_string(), |c| format!("best cost {c:.3e}"));
            bar.set_message(format!(
                "planning {}: X {}, N {}, {best}",
                self.what,
                planner.expansions(),
                planner.nodes()
            ));
            bar.tick();
        }
    }

    /// Clears the line.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
