//! The cost-slice panel: pick two of the nine coordinates and see c(q) (Eq. 8) over their
//! ranges with the other seven fixed at the shown configuration ([`crate::cost_slice`]) — how
//! close it is to losing a cable (Eq. 5–6) or a robot's thrust (Eq. 7).
//!
//! The slice is computed whenever the configuration, the axes or the collision switch change,
//! on a background thread, or in the browser (no threads) a few rows each frame
//! ([`super::slice_job`]); the UI never waits. One computation runs at a time: a change
//! while a thread computes waits for it, a computation in rows is given up at once, and a
//! result for anything but the latest request is dropped (the previous picture stays up,
//! marked as updating, until the new one arrives). Cells are
//! coloured with the tree's viridis on a log scale of the slice's costs, infeasible cells in
//! the renderer's grey, colliding ones (opt-in: collision checks are far dearer than the
//! statics) darker; a marker shows the configuration, hovering shows a cell's coordinates and
//! cost or why it has none, and a legend explains the colours.

use super::slice_job::{Progress, SliceJob};
use crate::cost_slice::{Cell, Coordinate, CostSlice, SliceRequest};
use crate::model::Configuration;
use crate::render::colormap::{INFEASIBLE_GREY, LogScale, viridis};
use crate::spaces::FlyCraneSpace;
use egui::{Color32, Pos2, Rect, Sense, Stroke, TextureHandle, TextureOptions, Vec2};
use std::sync::Arc;
use std::time::Duration;
use web_time::Instant;

/// Colliding cells (darker than the statics' grey).
pub const COLLISION_GREY: [u8; 3] = [80, 80, 80];

/// What a slice was computed for.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key {
    /// The space, by address (a new scene is a new space).
    space: usize,
    q: Configuration,
    request: SliceRequest,
}

/// The time a frame gives a slice computed in rows.
const FRAME_BUDGET: Duration = Duration::from_millis(8);

/// A computation in flight.
struct Job {
    key: Key,
    started: Instant,
    work: SliceJob,
}

/// The slice on screen.
struct Shown {
    key: Key,
    slice: CostSlice,
    texture: TextureHandle,
    scale: Option<LogScale>,
    took: Duration,
}

/// The panel's state: its axes, the job in flight and the slice shown.
pub struct SlicePanel {
    axes: [Coordinate; 2],
    resolution: usize,
    collisions: bool,
    in_rows: bool,
    job: Option<Job>,
    shown: Option<Shown>,
    error: Option<(Key, String)>,
    dropped: usize,
}

impl Default for SlicePanel {
    fn default() -> Self {
        Self::new([Coordinate::Alpha16, Coordinate::Theta])
    }
}

/// The sRGB bytes of a cell.
fn cell_color(cell: Cell, scale: Option<&LogScale>) -> [u8; 3] {
    match (cell, scale) {
        (Cell::Cost(c), Some(s)) => viridis(s.position(c)).map(|v| (v * 255.0).round() as u8),
        (Cell::Cost(_), None) => viridis(0.5).map(|v| (v * 255.0).round() as u8),
        (Cell::Infeasible(_), _) => INFEASIBLE_GREY,
        (Cell::Collision, _) => COLLISION_GREY,
    }
}

fn color32([r, g, b]: [u8; 3]) -> Color32 {
    Color32::from_rgb(r, g, b)
}

/// The slice as an image, its top row the highest value of the vertical axis.
fn image(slice: &CostSlice, scale: Option<&LogScale>) -> egui::ColorImage {
    let [nx, ny] = slice.resolution();
    let mut rgba = Vec::with_capacity(nx * ny * 4);
    for row in (0..ny).rev() {
        for cell in &slice.cells[row * nx..(row + 1) * nx] {
            let [r, g, b] = cell_color(*cell, scale);
            rgba.extend_from_slice(&[r, g, b, 255]);
        }
    }
    egui::ColorImage::from_rgba_unmultiplied([nx, ny], &rgba)
}

/// `v` of `coordinate` as shown (m or °).
fn shown_value(coordinate: Coordinate, v: f64) -> String {
    format!(
        "{} = {:.3} {}",
        coordinate.label(),
        coordinate.to_display(v),
        coordinate.unit()
    )
}

/// A cell in words.
fn describe(cell: Cell) -> String {
    match cell {
        Cell::Cost(c) => format!("c = {c:.3e}"),
        Cell::Infeasible(why) => format!("infeasible: {why}"),
        Cell::Collision => "in collision".to_string(),
    }
}

/// Where `v` falls in `[lo, hi]`, 0..=1, `None` outside.
fn fraction(v: f64, [lo, hi]: [f64; 2]) -> Option<f32> {
    (v >= lo && v <= hi).then(|| {
        if hi > lo {
            ((v - lo) / (hi - lo)) as f32
        } else {
            0.5
        }
    })
}

impl SlicePanel {
    /// A panel over `axes` (the vertical one is moved off the horizontal one if equal), at
    /// the default resolution, statics only.
    pub fn new(axes: [Coordinate; 2]) -> Self {
        let mut panel = Self {
            axes,
            resolution: crate::cost_slice::DEFAULT_RESOLUTION,
            collisions: false,
            in_rows: false,
            job: None,
            shown: None,
            error: None,
            dropped: 0,
        };
        panel.set_axes(axes);
        panel
    }

    /// The horizontal and vertical coordinates.
    pub fn axes(&self) -> [Coordinate; 2] {
        self.axes
    }

    /// Sets the axes; choosing the other axis's coordinate swaps them.
    pub fn set_axes(&mut self, axes: [Coordinate; 2]) {
        self.axes = axes;
        if axes[0] == axes[1] {
            self.axes[1] = Coordinate::ALL
                .into_iter()
                .find(|&c| c != axes[0])
                .unwrap_or(Coordinate::Theta);
        }
    }

    /// Cells along each axis (1 to [`crate::cost_slice::MAX_RESOLUTION`]).
    pub fn set_resolution(&mut self, cells: usize) {
        self.resolution = cells.clamp(1, crate::cost_slice::MAX_RESOLUTION);
    }

    /// Computes slices a few rows each frame on the UI's thread, as in the browser (where it
    /// is so without asking: no thread can be spawned there).
    pub fn set_in_rows(&mut self, on: bool) {
        self.in_rows = on;
    }

    /// Also check collisions (slower).
    pub fn set_collisions(&mut self, on: bool) {
        self.collisions = on;
    }

    /// The slice on screen, if one has arrived.
    pub fn slice(&self) -> Option<&CostSlice> {
        self.shown.as_ref().map(|s| &s.slice)
    }

    /// True while a slice is being computed.
    pub fn is_computing(&self) -> bool {
        self.job.is_some()
    }

    /// Results dropped because a newer request had been made meanwhile.
    pub fn dropped_results(&self) -> usize {
        self.dropped
    }

    fn request(&self) -> SliceRequest {
        SliceRequest {
            axes: self.axes,
            resolution: [self.resolution; 2],
            collisions: self.collisions,
        }
    }

    /// Takes a finished result (keeping it only if it answers `latest`), then starts the
    /// computation of `latest` if nothing runs and it is not shown yet.
    fn poll(&mut self, ctx: &egui::Context, space: &Arc<FlyCraneSpace>, latest: Key) {
        if let Some(mut job) = self.job.take() {
            if job.key != latest && job.work.stops_when_dropped() {
                self.dropped += 1;
            } else {
                match job.work.poll(FRAME_BUDGET) {
                    Progress::Running => self.job = Some(job),
                    Progress::Done(_) if job.key != latest => self.dropped += 1,
                    Progress::Done(Ok(slice)) => self.show(ctx, job.key, slice, job.started),
                    Progress::Done(Err(e)) => self.error = Some((job.key, e.to_string())),
                }
            }
        }
        let shown = self.shown.as_ref().is_some_and(|s| s.key == latest)
            || self.error.as_ref().is_some_and(|(k, _)| *k == latest);
        if self.job.is_none() && !shown {
            let work = if self.in_rows {
                SliceJob::in_rows(space, latest.q, latest.request)
            } else {
                SliceJob::start(space, latest.q, latest.request)
            };
            self.job = Some(Job {
                key: latest,
                started: Instant::now(),
                work,
            });
        }
    }

    /// Puts `slice`, computed for `key` since `started`, on screen.
    fn show(&mut self, ctx: &egui::Context, key: Key, slice: CostSlice, started: Instant) {
        let scale = LogScale::spanning(slice.cells.iter().filter_map(|c| c.cost()));
        let texture = ctx.load_texture(
            "cost slice",
            image(&slice, scale.as_ref()),
            TextureOptions::NEAREST,
        );
        self.shown = Some(Shown {
            key,
            slice,
            texture,
            scale,
            took: started.elapsed(),
        });
        self.error = None;
    }

    /// The axis pickers and the collision switch.
    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        let mut axes = self.axes;
        for (k, name) in [(0, "horizontal"), (1, "vertical")] {
            egui::ComboBox::from_label(name)
                .selected_text(axes[k].label())
                .show_ui(ui, |ui| {
                    for c in Coordinate::ALL {
                        ui.selectable_value(&mut axes[k], c, c.label());
                    }
                });
        }
        if axes != self.axes {
            // Picking the other axis's coordinate swaps the two.
            if axes[0] == axes[1] {
                let changed = usize::from(axes[0] == self.axes[0]);
                axes[1 - changed] = self.axes[changed];
            }
            self.set_axes(axes);
        }
        ui.checkbox(&mut self.collisions, "collisions (slower)");
    }

    /// The panel: axis pickers, the slice (computed in the background for `q` in `space`),
    /// its marker and hover read-out, and the legend.
    pub fn ui(&mut self, ui: &mut egui::Ui, space: &Arc<FlyCraneSpace>, q: &Configuration) {
        ui.heading("cost slice");
        self.controls_ui(ui);
        let latest = Key {
            space: Arc::as_ptr(space) as usize,
            q: *q,
            request: self.request(),
        };
        self.poll(ui.ctx(), space, latest);
        if self.job.is_some() {
            ui.ctx().request_repaint_after(Duration::from_millis(15));
        }
        if let Some((key, message)) = &self.error
            && *key == latest
        {
            ui.colored_label(Color32::from_rgb(220, 80, 60), message);
        }
        let Some(shown) = &self.shown else {
            ui.label("computing the slice…");
            return;
        };
        let side = ui.available_width().clamp(64.0, 512.0);
        let (rect, response) = ui.allocate_exact_size(Vec2::splat(side), Sense::hover());
        let painter = ui.painter_at(rect);
        painter.image(
            shown.texture.id(),
            rect,
            Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0)),
            Color32::WHITE,
        );
        let slice = &shown.slice;
        let [ax, ay] = slice.request.axes;
        let at = |fx: f32, fy: f32| {
            Pos2::new(
                rect.left() + fx * rect.width(),
                rect.bottom() - fy * rect.height(),
            )
        };
        if let (Some(fx), Some(fy)) = (
            fraction(ax.get(q), slice.ranges[0]),
            fraction(ay.get(q), slice.ranges[1]),
        ) {
            let p = at(fx, fy);
            painter.circle(
                p,
                5.0,
                Color32::TRANSPARENT,
                Stroke::new(3.0, Color32::BLACK),
            );
            painter.circle(
                p,
                5.0,
                Color32::TRANSPARENT,
                Stroke::new(1.5, Color32::WHITE),
            );
        }
        let [nx, ny] = slice.resolution();
        let hovered = response.hover_pos().and_then(|pos| {
            let fx = (pos.x - rect.left()) / rect.width();
            let fy = (rect.bottom() - pos.y) / rect.height();
            let column = (fx * nx as f32).floor();
            let row = (fy * ny as f32).floor();
            (column >= 0.0 && row >= 0.0)
                .then_some((column as usize, row as usize))
                .and_then(|(c, r)| Some((c, r, slice.cell(c, r)?)))
        });
        let read_out = match hovered {
            Some((c, r, cell)) => format!(
                "{}, {}: {}",
                shown_value(ax, slice.value(0, c)),
                shown_value(ay, slice.value(1, r)),
                describe(cell)
            ),
            None => match slice.centre_cell().and_then(|(c, r)| slice.cell(c, r)) {
                Some(cell) => format!("current point: {}", describe(cell)),
                None => "current point outside the bounds".to_string(),
            },
        };
        ui.label(read_out);
        let stale = shown.key != latest;
        ui.label(format!(
            "{nx} × {ny} cells, {:.0}% feasible, {:.0} ms{}",
            100.0 * slice.feasible_fraction(),
            shown.took.as_secs_f64() * 1000.0,
            if stale { " (updating…)" } else { "" }
        ));
        legend_ui(ui, shown.scale.as_ref(), slice.request.collisions);
    }
}

/// The colour bar (log scale, lowest to highest cost of the slice) and the grey swatches.
fn legend_ui(ui: &mut egui::Ui, scale: Option<&LogScale>, collisions: bool) {
    let width = ui.available_width().clamp(64.0, 512.0);
    let (rect, _) = ui.allocate_exact_size(Vec2::new(width, 12.0), Sense::hover());
    let painter = ui.painter_at(rect);
    let steps = 32;
    for k in 0..steps {
        let t0 = k as f32 / steps as f32;
        let t1 = (k + 1) as f32 / steps as f32;
        let c = viridis((t0 + t1) / 2.0).map(|v| (v * 255.0).round() as u8);
        painter.rect_filled(
            Rect::from_min_max(
                Pos2::new(rect.left() + t0 * width, rect.top()),
                Pos2::new(rect.left() + t1 * width, rect.bottom()),
            ),
            0.0,
            color32(c),
        );
    }
    match scale.map(LogScale::bounds) {
        Some((lo, hi)) => ui.label(format!("cost (log scale): {lo:.2e} … {hi:.2e}")),
        None => ui.label("no feasible cell"),
    };
    ui.horizontal(|ui| {
        swatch_ui(ui, INFEASIBLE_GREY);
        ui.label("infeasible (slack, overload, thrust)");
    });
    if collisions {
        ui.horizontal(|ui| {
            swatch_ui(ui, COLLISION_GREY);
            ui.label("in collision");
        });
    }
}

fn swatch_ui(ui: &mut egui::Ui, color: [u8; 3]) {
    let (rect, _) = ui.allocate_exact_size(Vec2::splat(12.0), Sense::hover());
    ui.painter().rect_filled(rect, 2.0, color32(color));
}
