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
    /// In the browser: the user asked to pick a scene file from disk (the page opens its
    /// file dialog and hands the file to the viewer).
    pub pick_file: bool,
}

impl Default for ScenePicker {
    /// The files under `scenes/`; in the browser, the built-in scenes by name.
    fn default() -> Self {
        let files = if cfg!(target_arch = "wasm32") {
            let builtin = crate::scene::builtin::SCENES.iter();
            builtin.map(|(name, _)| name.to_string()).collect()
        } else {
            scene_files(std::path::Path::new("scenes"))
        };
        Self {
            path: String::new(),
            files,
            error: None,
            pick_file: false,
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
            egui::ComboBox::from_label(if cfg!(target_arch = "wasm32") {
                "built in"
            } else {
                "scenes/"
            })
            .selected_text("open a scene")
            .show_ui(ui, |ui| {
                for f in &self.files {
                    if ui.selectable_label(false, f.as_str()).clicked() {
                        *open = Some(f.clone());
                    }
                }
            });
        }
        if cfg!(target_arch = "wasm32") {
            if ui
                .button("Open a scene file…")
                .on_hover_text("a scene file (TOML) from your disk; or drop one on the page")
                .clicked()
            {
                self.pick_file = true;
            }
        } else {
            self.path_ui(ui, open);
        }
        if let Some(e) = &self.error {
            ui.label(RichText::new(e).color(RED).small());
        }
    }

    /// The field for a scene file's path, and its Open button.
    fn path_ui(&mut self, ui: &mut egui::Ui, open: &mut Option<String>) {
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
    }
}
