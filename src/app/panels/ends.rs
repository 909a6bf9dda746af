//! The start-and-goal panel: each end's numeric fields, whether it is valid (or what it
//! violates), and buttons to move it to the shown configuration or back to the scene's.

use super::{GREEN, RED};
use crate::app::ProblemUi;
use crate::app::state::{End, ViewerState};
use egui::RichText;

/// The start-and-goal panel.
pub struct EndsPanel;

impl EndsPanel {
    /// The start and the goal: numeric fields, whether each is valid (or what it violates, in
    /// red; its ghost turns red too), and buttons to put it at the shown configuration or back
    /// where the scene has it. Edits apply at the next reset.
    pub fn ui<D: ProblemUi>(&self, ui: &mut egui::Ui, state: &mut ViewerState<D>) {
        for end in [End::Start, End::Goal] {
            ui.label(RichText::new(end.name()).strong());
            let mut s = state.end(end).clone();
            if D::state_fields(ui, end.name(), &mut s) {
                state.set_end(end, s);
            }
            let violations = state.end_violations(end);
            if violations.is_empty() {
                ui.label(RichText::new("valid").color(GREEN).small());
            } else {
                for v in violations {
                    ui.label(RichText::new(v).color(RED).small());
                }
            }
            ui.horizontal(|ui| {
                let shown = state.playback().is_some();
                if ui
                    .add_enabled(shown, egui::Button::new("use playback configuration"))
                    .on_hover_text("the configuration the path's playback shows now")
                    .clicked()
                {
                    let q = state.shown_configuration();
                    state.set_end(end, q);
                }
                if ui.button("scene's").clicked() {
                    state.restore_end(end);
                }
            });
        }
        ui.label(
            RichText::new("edits apply at the next reset (R)")
                .small()
                .weak(),
        );
    }
}
