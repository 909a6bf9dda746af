//! The scene-picker panel: one of the `.toml` files under `scenes/`, or any file named in a
//! field; the error of the last attempt is shown (the open scene is kept).

use super::RED;
use egui::RichText;

/// The scene picker's own state.
#[derive(Clone, Debug)]
pub struct ScenePicker {
    /// The scene file typed or picked, to open.
    pub path: String,
    /// The scene files offered (`scenes/*.toml` under the working folder).
    pub files: Vec<String>,
    /// Why the last scene could not be opened.
    pub error: Option<String>,
}

impl Default for ScenePicker {
    fn default() -> Self {
        Self {
            path: String::new(),
            files: scene_files(std::path::Path::new("scenes")),
            error: None,
        }
    }
}

/// The `.toml` files in `folder`, sorted (none where it cannot be read).
pub fn scene_files(folder: &std::path::Path) -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(folder)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    files.sort();
    files
}

impl ScenePicker {
    /// The scene's name and source, the picker and the last error; a file asked for lands
    /// in `open`.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        (name, source): (&str, &str),
        open: &mut Option<String>,
    ) {
        ui.heading(name);
        ui.label(RichText::new(source).small());
        if !self.files.is_empty() {
            egui::ComboBox::from_label("scenes/")
                .selected_text("open a scene")
                .show_ui(ui, |ui| {
                    for f in &self.files {
                        if ui.selectable_label(false, f.as_str()).clicked() {
                            *open = Some(f.clone());
                        }
                    }
                });
        }
        ui.horizontal(|ui| {
            let label = ui.label("file");
            let field = ui
                .add(
                    egui::TextEdit::singleline(&mut self.path)
                        .hint_text("scene file (TOML)")
                        .desired_width(180.0),
                )
                .labelled_by(label.id);
            let enter = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
            if ui.button("Open").clicked() || enter {
                *open = Some(self.path.clone());
            }
        });
        if let Some(e) = &self.error {
            ui.label(RichText::new(e).color(RED).small());
        }
    }
}
