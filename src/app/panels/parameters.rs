//! The parameters panel: one slider per row of the parameter table that has a slider span
//! and that a running planner reads (its range, scale, unit and help from the row; in compare
//! mode, a row only one side reads names that side's planner), the seed, and the state's
//! notice (a value that applies at the next reset, a refused value).

use super::AMBER;
use crate::app::state::ViewerState;
use crate::planner::parameters::{Kind, PARAMETERS, Parameter};
use crate::planners::PlannerId;
use crate::views::View;
use egui::RichText;

/// The parameters panel.
pub struct ParametersPanel;

impl ParametersPanel {
    /// The sliders, the seed and the notice.
    pub fn ui<D: View>(&self, ui: &mut egui::Ui, state: &mut ViewerState<D>) {
        ui.label(RichText::new("Parameters").strong());
        let planners: Vec<PlannerId> = state.runs().iter().map(|r| r.algorithm()).collect();
        for p in PARAMETERS.iter().filter(|p| p.slider.is_some()) {
            let readers: Vec<PlannerId> =
                planners.iter().copied().filter(|&a| a.reads(p)).collect();
            let only = match readers[..] {
                [] => continue,
                [a] if planners.len() > 1 => format!(" ({} only)", a.label()),
                _ => String::new(),
            };
            parameter_ui(ui, state, p, &only);
        }
        ui.horizontal(|ui| {
            let mut seed = state.seed();
            let label = ui.label("seed");
            if ui
                .add(egui::DragValue::new(&mut seed).speed(1.0))
                .labelled_by(label.id)
                .on_hover_text("the planner's random numbers: applies at the next reset")
                .changed()
            {
                state.set_seed(seed);
            }
        });
        if let Some(notice) = &state.notice {
            ui.label(RichText::new(notice).color(AMBER));
        }
    }
}

/// One parameter's slider, its range and scale from the parameter table; a change goes to
/// the state (live on the running planners, or at the next reset).
/// `only` follows the label: which planner alone reads it, in compare mode.
fn parameter_ui<D: View>(ui: &mut egui::Ui, state: &mut ViewerState<D>, p: &Parameter, only: &str) {
    let Some(mut value) = state.settings().get(p.name) else {
        return;
    };
    let Some((low, high)) = p.slider else {
        return;
    };
    let when = format!("{}{only}", if p.live { "" } else { " (at reset)" });
    let help = format!("{}: {}; allowed {}", p.name, p.help, p.range_text());
    ui.horizontal(|ui| {
        let mut unlimited = value.is_infinite();
        if p.infinite {
            if ui
                .checkbox(&mut unlimited, "∞")
                .on_hover_text("no limit")
                .changed()
            {
                let v = if unlimited { f64::INFINITY } else { high };
                if let Err(e) = state.set_parameter(p.name, v) {
                    state.notice = Some(format!("{}: {e}", p.symbol));
                }
                return;
            }
            if unlimited {
                ui.label(format!("{}{when}", p.symbol)).on_hover_text(&help);
                return;
            }
        }
        let mut slider = egui::Slider::new(&mut value, low..=high)
            .logarithmic(p.log_scale)
            .text(format!("{}{when}", p.symbol));
        let unit = if p.unit == "m" {
            state.domain().length_unit()
        } else {
            p.unit
        };
        if !unit.is_empty() && unit != "cost" {
            slider = slider.suffix(format!(" {unit}"));
        }
        if p.kind == Kind::Count {
            slider = slider.integer();
        }
        if p.log_scale {
            slider = slider.custom_formatter(|v, _| format!("{v:.2e}"));
        }
        if ui.add(slider).on_hover_text(&help).changed()
            && let Err(e) = state.set_parameter(p.name, value)
        {
            state.notice = Some(format!("{}: {e}", p.symbol));
        }
    });
}
