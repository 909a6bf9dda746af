//! The view-options panel: the screenshot button, the legend, planner-first pacing, fitting
//! the camera, how the trees are drawn, the frame rate and the help line of the mouse and the
//! shortcuts.

use crate::app::shortcuts::{Action, help_text, hint};
use crate::views::TreeStyle;
use egui::RichText;

/// What the window shows and how it paces itself: the panel's own state.
#[derive(Clone, Debug)]
pub struct ViewOptions {
    /// Draw the colour legends over the 3-D view.
    pub legend: bool,
    /// Frames per second of the window (the window measures it).
    pub frames_per_s: f64,
    /// The last screenshot written, or why it failed.
    pub screenshot_note: Option<String>,
    /// While a planner runs, draw fewer frames so that drawing takes at most a sixth of the
    /// time (the window paces itself; on a GPU it changes nothing visible).
    pub planner_first: bool,
}

impl Default for ViewOptions {
    fn default() -> Self {
        Self {
            legend: true,
            frames_per_s: 0.0,
            screenshot_note: None,
            planner_first: true,
        }
    }
}

/// What the panel's buttons asked for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Asked {
    /// A screenshot.
    pub screenshot: bool,
    /// The camera fitted to the scene.
    pub fit: bool,
}

impl ViewOptions {
    /// The buttons, checkboxes, the trees' style (`tree`), frame rate and help.
    pub fn ui(&mut self, ui: &mut egui::Ui, tree: &mut TreeStyle) -> Asked {
        let mut asked = Asked::default();
        ui.horizontal(|ui| {
            if ui
                .button("Screenshot")
                .on_hover_text(hint(Action::Screenshot))
                .clicked()
            {
                asked.screenshot = true;
            }
            ui.checkbox(&mut self.legend, "legend");
            ui.checkbox(&mut self.planner_first, "planner first")
                .on_hover_text(
                    "while planning, fewer frames: drawing takes at most a sixth of the time \
                     (matters on software rendering)",
                );
            asked.fit = ui.button("Fit").on_hover_text(hint(Action::Fit)).clicked();
        });
        ui.horizontal(|ui| {
            ui.label("tree")
                .on_hover_text("auto: faint and thin beneath the path once there is one");
            for style in TreeStyle::ALL {
                ui.selectable_value(tree, style, style.name());
            }
        });
        if let Some(note) = &self.screenshot_note {
            ui.label(RichText::new(note).small());
        }
        ui.label(RichText::new(format!("{:.1} frames/s", self.frames_per_s)).small());
        ui.label(
            RichText::new(format!(
                "left drag orbit · right/middle drag pan · wheel zoom\n{}",
                help_text()
            ))
            .small()
            .weak(),
        );
        asked
    }
}
