//! The playback panel: a slider and a play button move the shown configurations along the
//! paths; at each, its cost and what the kind of scene shows of it. Each run's path is saved
//! here as `plan`'s path JSON (which `flycrane view SCENE --path FILE` plays back).

use crate::app::ProblemUi;
use crate::app::state::{ViewerState, algorithm_title};
use crate::views::View;
use egui::RichText;
use std::path::{Path, PathBuf};

/// The playback panel's own state: the file a path is saved to, and what the last save did.
#[derive(Clone, Debug)]
pub struct PlaybackPanel {
    /// The file typed (in compare mode each run's name goes before the extension).
    pub file: String,
    /// The last save, or why it failed.
    pub note: Option<String>,
}

impl Default for PlaybackPanel {
    fn default() -> Self {
        Self {
            file: "path.json".into(),
            note: None,
        }
    }
}

/// `file` with `-name` before its extension (`path.json` → `path-rrt.json`).
fn with_suffix(file: &str, name: &str) -> PathBuf {
    let path = Path::new(file);
    let stem = path
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let ext = path
        .extension()
        .map_or_else(String::new, |e| format!(".{}", e.to_string_lossy()));
    path.with_file_name(format!("{stem}-{name}{ext}"))
}

impl PlaybackPanel {
    /// The file field and one save button per run with a path.
    fn save_ui<D: View>(&mut self, ui: &mut egui::Ui, state: &ViewerState<D>) {
        let runs = state.runs();
        // Wrapped: in compare mode two save buttons do not fit beside the field.
        ui.horizontal_wrapped(|ui| {
            let label = ui.label("save as");
            ui.add(egui::TextEdit::singleline(&mut self.file).desired_width(120.0))
                .labelled_by(label.id);
            for (k, run) in runs.iter().enumerate() {
                let (text, file) = if runs.len() > 1 {
                    let name = run.algorithm().name();
                    (
                        format!("save {}", algorithm_title(run.algorithm())),
                        with_suffix(&self.file, name),
                    )
                } else {
                    ("save path".to_string(), PathBuf::from(&self.file))
                };
                if ui
                    .add_enabled(run.raw_path().is_some(), egui::Button::new(text))
                    .on_hover_text("the path shown, as plan's path JSON")
                    .clicked()
                {
                    self.note = Some(save(state, k, &file));
                }
            }
        });
        if let Some(note) = &self.note {
            ui.label(RichText::new(note).small());
        }
    }

    /// The paths' playback: a slider and a play button move the shown configurations along the
    /// paths; at each, its cost and what the domain shows of it (the FlyCrane's six tension
    /// ranges against [f_min, f_max] and three thrusts against their maxima).
    pub fn ui<D: ProblemUi>(&mut self, ui: &mut egui::Ui, state: &mut ViewerState<D>) {
        let Some(playback) = state.playback() else {
            return;
        };
        let (mut fraction, playing) = (playback.fraction, playback.playing);
        ui.label(RichText::new("Path playback").strong());
        if let Some(file) = state.path_file() {
            ui.label(RichText::new(format!("from {file}")).small());
        }
        // The slider's name on its own line, so that it fits the panel's width.
        let label = ui.label(RichText::new("along the path").small());
        ui.horizontal(|ui| {
            if ui.button(if playing { "Stop" } else { "Play" }).clicked() {
                state.toggle_playback();
            }
            if ui
                .add(egui::Slider::new(&mut fraction, 0.0..=1.0))
                .labelled_by(label.id)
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
        self.save_ui(ui, state);
    }
}

/// Writes run `k`'s path JSON to `file` whole (in the browser, a download); what happened,
/// in words.
fn save<D: View>(state: &ViewerState<D>, k: usize, file: &Path) -> String {
    let Some(report) = state.path_report(k) else {
        return "no path to save yet".into();
    };
    serde_json::to_string_pretty(&report)
        .map_err(|e| e.to_string())
        .and_then(|json| {
            let bytes = format!("{json}\n").into_bytes();
            crate::app::deliver::deliver(file, &bytes, "application/json")
                .map_err(|e| e.to_string())
        })
        .unwrap_or_else(|e| e)
}
