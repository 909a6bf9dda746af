//! The plots panel: the temperature against the expansions, the best path cost against time
//! (the anytime planners improving it) and, once a path is found, the
//! cost and the tension and force ranges along it (the paper's Fig. 6 for one path), with
//! the playback's place marked; one line per run in compare mode.

use crate::app::state::{ProfilePoint, ViewerState, algorithm_title};
use crate::planner::Improvement;
use crate::views::View;
use egui::{Color32, RichText};

/// The plots panel.
pub struct PlotsPanel;

/// The best cost as a step line in (log10 time, log10 cost): each fall at its time, held
/// until the next and up to `now_s` (the run's expanding time so far).
pub fn best_cost_steps(progress: &[Improvement], now_s: f64) -> Vec<[f64; 2]> {
    let log = |x: f64| x.max(1e-6).log10();
    let mut points = Vec::with_capacity(2 * progress.len() + 1);
    for (k, i) in progress.iter().enumerate() {
        if k > 0 {
            points.push([log(i.time_s), log(progress[k - 1].cost)]);
        }
        points.push([log(i.time_s), log(i.cost)]);
    }
    if let Some(last) = progress.last() {
        points.push([log(now_s.max(last.time_s)), log(last.cost)]);
    }
    points
}

impl PlotsPanel {
    /// The temperature against the iterations; after a solution, the cost along the path and
    /// the tension and force ranges along it (the paper's Fig. 6 for this one path, where the
    /// domain has ranges), with the playback's place marked. In compare mode, one line per run.
    pub fn ui<D: View>(&self, ui: &mut egui::Ui, state: &ViewerState<D>) {
        let runs = state.runs();
        let label = |k: usize, what: &str| {
            if runs.len() > 1 {
                format!("{what} {}", algorithm_title(runs[k].algorithm()))
            } else {
                what.to_string()
            }
        };
        ui.label(RichText::new("temperature against expansions X").small());
        small_plot("temperature", "log10 T").show(ui, |plot| {
            for (k, run) in runs.iter().enumerate() {
                let points: Vec<[f64; 2]> = run
                    .temperature_history()
                    .iter()
                    .filter(|p| p[1] > 0.0)
                    .map(|p| [p[0], p[1].log10()])
                    .collect();
                plot.line(egui_plot::Line::new(label(k, "T (start tree)"), points));
            }
        });
        if runs.iter().any(|r| !r.progress().is_empty()) {
            ui.label(
                RichText::new("best path cost (MW + w x length) against time (s, log10)").small(),
            );
            small_plot("best cost", "log10 cost").show(ui, |plot| {
                for (k, run) in runs.iter().enumerate() {
                    plot.line(egui_plot::Line::new(
                        label(k, "best cost"),
                        best_cost_steps(run.progress(), run.elapsed_s()),
                    ));
                }
            });
        }
        let Some(here) = state.playback().map(|p| p.fraction) else {
            return;
        };
        let series = |k: usize, f: &dyn Fn(&ProfilePoint) -> Option<f64>| -> Vec<[f64; 2]> {
            runs[k]
                .playback()
                .map(|p| {
                    p.profile
                        .iter()
                        .filter_map(|p| f(p).map(|v| [p.fraction, v]))
                        .collect()
                })
                .unwrap_or_default()
        };
        ui.label(RichText::new("cost along the path (fraction of its length)").small());
        small_plot("path cost", "log10 c").show(ui, |plot| {
            for k in 0..runs.len() {
                let cost = series(k, &|p| p.cost.filter(|c| *c > 0.0).map(f64::log10));
                plot.line(egui_plot::Line::new(label(k, "cost"), cost));
            }
            plot.vline(egui_plot::VLine::new("shown", here));
        });
        let has_ranges = runs
            .iter()
            .filter_map(|r| r.playback())
            .any(|p| p.profile.iter().any(|p| p.ranges.is_some()));
        if !has_ranges {
            return;
        }
        ui.label(RichText::new("tension and force ranges along the path (N)").small());
        small_plot("path ranges", "N").show(ui, |plot| {
            let blue = Color32::from_rgb(90, 150, 240);
            let orange = Color32::from_rgb(240, 150, 60);
            for k in 0..runs.len() {
                let (blue, orange) = if k == 0 {
                    (blue, orange)
                } else {
                    (blue.gamma_multiply(0.55), orange.gamma_multiply(0.55))
                };
                let lines = [
                    (
                        "tension min",
                        blue,
                        series(k, &|p| p.ranges.map(|r| r.tension_low)),
                    ),
                    (
                        "tension max",
                        blue,
                        series(k, &|p| p.ranges.map(|r| r.tension_high)),
                    ),
                    (
                        "force min",
                        orange,
                        series(k, &|p| p.ranges.map(|r| r.force_low)),
                    ),
                    (
                        "force max",
                        orange,
                        series(k, &|p| p.ranges.map(|r| r.force_high)),
                    ),
                ];
                for (name, color, points) in lines {
                    plot.line(egui_plot::Line::new(label(k, name), points).color(color));
                }
            }
            plot.vline(egui_plot::VLine::new("shown", here));
        });
    }
}

/// A small plot in the side panel: no dragging or zooming (the panel scrolls).
pub(crate) fn small_plot(id: &str, y_label: &str) -> egui_plot::Plot<'static> {
    egui_plot::Plot::new(id.to_string())
        .height(110.0)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .y_axis_label(y_label.to_string())
        .legend(egui_plot::Legend::default())
}
