//! The parameters panel: one slider per row of the parameter table that has a slider span
//! and that the running planner reads (its range, scale, unit and help from the row; in
//! compare mode, each side's own, under its planner's name and labelled with it), the seed,
//! and the state's notice (a value that applies at the next reset, a refused value).

use super::AMBER;
use crate::app::state::ViewerState;
use crate::planner::parameters::{Kind, Parameter, all};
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
        let comparing = planners.len() > 1;
        for (k, planner) in planners.into_iter().enumerate() {
            // In compare mode each side has its own controls, under its planner's name.
            let side = comparing.then(|| {
                let place = if k == 0 { "left" } else { "right" };
                ui.label(RichText::new(format!("{} ({place})", planner.label())).small());
                (k, planner)
            });
            for p in all()
                .iter()
                .filter(|p| p.slider.is_some() && planner.reads(p))
            {
                parameter_ui(ui, state, p, side);
            }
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
/// `side`: in compare mode, which run's (and planner's) it is; the label names the planner.
fn parameter_ui<D: View>(
    ui: &mut egui::Ui,
    state: &mut ViewerState<D>,
    p: &Parameter,
    side: Option<(usize, PlannerId)>,
) {
    let Some(mut value) = state.side_settings(side.map_or(1, |s| s.0)).get(p.name) else {
        return;
    };
    let only = side.map_or(String::new(), |(_, a)| format!(" ({})", a.label()));
    let Some((low, high)) = p.slider else {
        return;
    };
    // The symbol and its name in words on a line of their own, above the slider, so that
    // neither is cut off at the panel's width.
    let name = format!(
        "{} {}{only}{}",
        p.symbol,
        p.name.replace('_', " "),
        if p.live { "" } else { " (at reset)" }
    );
    let set = |state: &mut ViewerState<D>, v: f64| match side {
        Some((k, _)) => state.set_side_parameter(k, p.name, v),
        None => state.set_parameter(p.name, v),
    };
    let help = format!("{}: {}; allowed {}", p.name, p.help, p.range_text());
    let label = ui.label(RichText::new(&name).small()).on_hover_text(&help);
    ui.horizontal(|ui| {
        let mut unlimited = value.is_infinite();
        if p.infinite {
            if ui
                .checkbox(&mut unlimited, "∞")
                .on_hover_text("no limit")
                .changed()
            {
                let v = if unlimited { f64::INFINITY } else { high };
                if let Err(e) = set(state, v) {
                    state.notice = Some(format!("{}: {e}", p.symbol));
                }
                return;
            }
            if unlimited {
                ui.label("no limit").on_hover_text(&help);
                return;
            }
        }
        let mut slider = egui::Slider::new(&mut value, low..=high).logarithmic(p.log_scale);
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
        if ui
            .add(slider)
            .labelled_by(label.id)
            .on_hover_text(&help)
            .changed()
            && let Err(e) = set(state, value)
        {
            state.notice = Some(format!("{}: {e}", p.symbol));
        }
    });
}
