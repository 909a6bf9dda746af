//! The stats panel: each run's live statistics side by side (N, X, temperature, cost range,
//! the planner's counters by name, time) and, once found, its path's costs; why a stopped run
//! stopped.

use crate::app::state::{ViewerState, algorithm_title};
use crate::planner::parameters::lookup;
use crate::views::View;
use egui::RichText;

/// The stats panel.
pub struct StatsPanel;

impl StatsPanel {
    /// The live statistics of each run (side by side in compare mode) and, once found, its
    /// path's costs.
    pub fn ui<D: View>(&self, ui: &mut egui::Ui, state: &ViewerState<D>) {
        // In compare mode one table per run, one under the other: two columns of numbers
        // side by side do not fit the panel's width.
        let count = state.runs().len();
        for k in 0..count {
            table(ui, state, if count > 1 { Some(k) } else { None });
        }
    }
}

/// The names of the counters any of `stats` has counted, in the first planner's order.
fn counted(stats: &[crate::app::state::Stats]) -> Vec<&'static str> {
    let mut names: Vec<&'static str> = Vec::new();
    for (name, n) in stats.iter().flat_map(|s| s.counters.iter().copied()) {
        if n > 0 && !names.contains(&name) {
            names.push(name);
        }
    }
    names
}

/// The statistics table of run `only` (headed by its planner), or of the one run.
fn table<D: View>(ui: &mut egui::Ui, state: &ViewerState<D>, only: Option<usize>) {
    {
        let runs: Vec<_> = state
            .runs()
            .iter()
            .enumerate()
            .filter(|(k, _)| only.is_none_or(|o| o == *k))
            .map(|(_, r)| r)
            .collect();
        let stats: Vec<_> = runs.iter().map(|r| r.stats()).collect();
        let status: Vec<String> = runs
            .iter()
            .zip(&stats)
            .map(|(r, s)| match (r.finished(), r.outcome_text()) {
                (Some(crate::planner::Outcome::Solved), _) => "solved".into(),
                // Why it stopped is written out under the table, where it can wrap.
                (Some(_), _) => "stopped".into(),
                (None, _) if s.running => "running".into(),
                (None, _) => "paused".into(),
            })
            .collect();
        // Unsolved runs that stopped: the limit that stopped each, in full.
        let stopped: Vec<String> = runs
            .iter()
            .filter(|r| !matches!(r.finished(), None | Some(crate::planner::Outcome::Solved)))
            .filter_map(|r| {
                let why = r.outcome_text()?;
                Some(if only.is_some() {
                    format!("{}: {why}", algorithm_title(r.algorithm()))
                } else {
                    why
                })
            })
            .collect();
        // Full-size text in compare mode too: where two columns are wider than the panel,
        // the table scrolls sideways instead of shrinking.
        egui::ScrollArea::horizontal()
            .id_salt(("stats", only))
            .show(ui, |ui| {
                egui::Grid::new(("stats", only))
                    .num_columns(runs.len() + 1)
                    .show(ui, |ui| {
                        let mut row = |name: &str, values: Vec<String>, strong: bool| {
                            ui.label(name);
                            for v in values {
                                let text = RichText::new(v).monospace();
                                ui.label(if strong { text.strong() } else { text });
                            }
                            ui.end_row();
                        };
                        if only.is_some() {
                            row(
                                "",
                                runs.iter()
                                    .map(|r| algorithm_title(r.algorithm()).to_string())
                                    .collect(),
                                true,
                            );
                        }
                        row("", status, true);
                        let each =
                            |f: &dyn Fn(&crate::app::state::Stats) -> String| -> Vec<String> {
                                stats.iter().map(f).collect()
                            };
                        row("N nodes", each(&|s| s.nodes.to_string()), false);
                        row("X expansions", each(&|s| s.expansions.to_string()), false);
                        // A temperature and uphill moves only for the planners with a
                        // transition test; "—" for a side without one.
                        let tests: Vec<bool> = runs
                            .iter()
                            .map(|r| {
                                lookup("temperature_rate").is_ok_and(|row| r.algorithm().reads(row))
                            })
                            .collect();
                        let tested = |f: &dyn Fn(&crate::app::state::Stats) -> String| {
                            stats
                                .iter()
                                .zip(&tests)
                                .map(|(s, &t)| if t { f(s) } else { "—".into() })
                                .collect::<Vec<String>>()
                        };
                        let any_test = tests.contains(&true);
                        if any_test {
                            row(
                                "temperature",
                                tested(&|s| {
                                    let t: Vec<String> =
                                        s.temperatures.iter().map(|t| format!("{t:.2e}")).collect();
                                    t.join(" / ")
                                }),
                                false,
                            );
                        }
                        row(
                            "cost range",
                            each(&|s| {
                                s.cost_bounds
                                    .map_or("-".into(), |(lo, hi)| format!("{lo:.1e}..{hi:.1e}"))
                            }),
                            false,
                        );
                        row("elapsed", each(&|s| format!("{:.2} s", s.elapsed_s)), false);
                        row(
                            "expansions/s",
                            each(&|s| format!("{:.0}", s.expansions_per_s)),
                            false,
                        );
                        if runs.iter().any(|r| r.raw_path().is_some()) {
                            row(
                                "path",
                                runs.iter()
                                    .map(|r| match (r.raw_path(), r.smoothed_path()) {
                                        (None, _) => "-".into(),
                                        (Some(raw), None) => {
                                            format!("{} raw, smoothing…", raw.len())
                                        }
                                        (Some(raw), Some(s)) => {
                                            format!("{} raw, {} smoothed", raw.len(), s.len())
                                        }
                                    })
                                    .collect(),
                                false,
                            );
                            let metric =
                                |f: &dyn Fn(&crate::planner::metrics::PathMetrics) -> f64| {
                                    runs.iter()
                                        .map(|r| {
                                            r.metrics()
                                                .map_or("-".into(), |m| format!("{:.3e}", f(m)))
                                        })
                                        .collect::<Vec<_>>()
                                };
                            row("avgC", metric(&|m| m.avg_cost), false);
                            row("maxC", metric(&|m| m.max_cost), false);
                            row("MW", metric(&|m| m.mechanical_work), false);
                            row("IC", metric(&|m| m.integral_cost), false);
                            let unit = state.domain().length_unit();
                            row(
                                "length",
                                runs.iter()
                                    .map(|r| {
                                        r.metrics().map_or("-".into(), |m| {
                                            format!("{:.2} {unit}", m.length).trim().to_string()
                                        })
                                    })
                                    .collect(),
                                false,
                            );
                        }
                        // Last, each counter the planner names, once it has counted something
                        // (below the path's figures, which matter more).
                        for name in counted(&stats) {
                            let value = |s: &crate::app::state::Stats| {
                                s.counters
                                    .iter()
                                    .find(|(n, _)| *n == name)
                                    .map_or("—".into(), |(_, v)| v.to_string())
                            };
                            row(&name.replace('_', " "), each(&value), false);
                        }
                    });
            });
        for why in stopped {
            ui.label(RichText::new(why).small());
        }
    }
}
