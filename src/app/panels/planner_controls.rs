//! The planner-controls panel: the planner (RRT, T-RRT, RRT*, T-RRT*, AT-RRT), compare mode
//! with the planner beside it, run / pause / step / reset, and
//! step-by-step mode with each run's last expansion in words.

use super::reset;
use crate::app::shortcuts::{Action, hint};
use crate::app::state::{ViewerState, algorithm_title};
use crate::views::View;
use egui::RichText;

/// The planner-controls panel.
pub struct PlannerControls;

impl PlannerControls {
    /// The planner choice, the run buttons and step-by-step mode.
    pub fn ui<D: View>(&self, ui: &mut egui::Ui, state: &mut ViewerState<D>) {
        // Left before right, as the views stand; a planner's name is never broken inside
        // its button: a button that does not fit goes to the next line whole.
        if state.is_comparing() {
            // One id scope for the whole row (not one per button, which would keep each
            // button in a scope of its own and stop the row from wrapping).
            ui.push_id("versus", |ui| {
                ui.horizontal_wrapped(|ui| {
                    ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
                    ui.label("left");
                    let mut versus = state.versus();
                    for a in crate::planners::all() {
                        ui.selectable_value(&mut versus, a, a.label());
                    }
                    if let Err(e) = state.set_versus(versus) {
                        state.notice = Some(e.to_string());
                    }
                });
            });
        }
        ui.horizontal_wrapped(|ui| {
            ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
            ui.label(if state.is_comparing() {
                "right"
            } else {
                "planner"
            });
            let mut algorithm = state.algorithm();
            for a in crate::planners::all() {
                ui.selectable_value(&mut algorithm, a, a.label());
            }
            if algorithm != state.algorithm() {
                state.set_algorithm(algorithm);
                reset(state);
                state.notice = None;
            }
        });
        let mut compare = state.is_comparing();
        if ui
            .checkbox(&mut compare, "compare")
            .on_hover_text("two planners side by side (RRT and T-RRT unless chosen): same scene, start, goal and seed")
            .changed()
            && let Err(e) = state.set_compare(compare)
        {
            state.notice = Some(e.to_string());
        }
        ui.horizontal(|ui| {
            let running = state.is_running();
            if ui
                .button(if running { "Pause" } else { "Run" })
                .on_hover_text(hint(Action::RunPause))
                .clicked()
            {
                state.toggle_run();
            }
            if ui
                .button("Step")
                .on_hover_text(hint(Action::Step))
                .clicked()
            {
                state.step(1);
            }
            if ui.button("Step ×100").clicked() {
                state.step(100);
            }
            if ui
                .button("Reset")
                .on_hover_text(hint(Action::Reset))
                .clicked()
            {
                reset(state);
            }
        });
        let mut tracing = state.is_tracing();
        if ui
            .checkbox(&mut tracing, "step by step: explain each expansion")
            .on_hover_text(
                "Step shows q_rand, q_near and q_new and the transition test's verdict with \
                 the temperature before and after (Algorithms 1-3, line by line)",
            )
            .changed()
        {
            state.set_tracing(tracing);
        }
        if state.is_tracing() {
            step_captions_ui(ui, state);
        }
    }
}

/// The last expansion of each run in words (step-by-step mode), and where its points are
/// drawn.
fn step_captions_ui<D: View>(ui: &mut egui::Ui, state: &ViewerState<D>) {
    let runs = state.runs();
    for run in runs {
        if runs.len() > 1 {
            ui.label(
                RichText::new(algorithm_title(run.algorithm()))
                    .strong()
                    .small(),
            );
        }
        match run.trace() {
            Some(trace) => {
                ui.label(RichText::new(trace.caption()).monospace().small());
            }
            None => {
                ui.label(
                    RichText::new("press Step (S): one expansion at a time")
                        .small()
                        .weak(),
                );
            }
        }
    }
}
