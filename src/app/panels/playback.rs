//! The playback panel: a slider and a play button move the shown configurations along the
//! paths; at each, its cost and what the kind of scene shows of it.

use crate::app::ProblemUi;
use crate::app::state::{ViewerState, algorithm_title};
use egui::RichText;

/// The playback panel.
pub struct PlaybackPanel;

impl PlaybackPanel {
    /// The paths' playback: a slider and a play button move the shown configurations along the
    /// paths; at each, its cost and what the domain shows of it (the FlyCrane's six tension
    /// ranges against [f_min, f_max] and three thrusts against their maxima).
    pub fn ui<D: ProblemUi>(&self, ui: &mut egui::Ui, state: &mut ViewerState<D>) {
        let Some(playback) = state.playback() else {
            return;
        };
        let (mut fraction, playing) = (playback.fraction, playback.playing);
        ui.label(RichText::new("Path playback").strong());
        ui.horizontal(|ui| {
            if ui.button(if playing { "Stop" } else { "Play" }).clicked() {
                state.toggle_playback();
            }
            if ui
                .add(egui::Slider::new(&mut fraction, 0.0..=1.0).text("along the path"))
                .changed()
            {
                state.set_playback(fraction);
            }
        });
        let mut smoothed = state.shows_smoothed();
        if ui
            .checkbox(&mut smoothed, "smoothed (shortcuts by length)")
            .changed()
        {
            state.set_show_smoothed(smoothed);
        }
        for k in 0..state.runs().len() {
            if state.runs()[k].playback().is_none() {
                continue;
            }
            if state.runs().len() > 1 {
                ui.label(RichText::new(algorithm_title(state.runs()[k].algorithm())).strong());
            }
            let q = state.shown_of(k);
            let cost = state
                .domain()
                .cost(&q)
                .map_or("invalid".into(), |c| format!("{c:.4e}"));
            ui.label(format!("cost {cost}"));
            D::shown_details(ui, state, k);
        }
    }
}
