//! The keyboard shortcuts: one table drives both the key handler and the help text (and the
//! buttons' hover hints), so that what the panel says is what the keys do.

/// What a shortcut does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Run or pause the planners.
    RunPause,
    /// One expansion.
    Step,
    /// New planners from the start and goal.
    Reset,
    /// Fit the camera to the scene.
    Fit,
    /// Write a screenshot of the window.
    Screenshot,
    /// Close the window.
    Quit,
}

/// One shortcut: its key, how the help names the key, and what it does.
#[derive(Clone, Copy, Debug)]
pub struct Shortcut {
    /// The key.
    pub key: egui::Key,
    /// The key as the help writes it.
    pub name: &'static str,
    /// What it does, in a word or two.
    pub does: &'static str,
    /// The action.
    pub action: Action,
}

/// Every shortcut, in the help's order.
pub const SHORTCUTS: &[Shortcut] = &[
    Shortcut {
        key: egui::Key::Space,
        name: "space",
        does: "run/pause",
        action: Action::RunPause,
    },
    Shortcut {
        key: egui::Key::S,
        name: "S",
        does: "step",
        action: Action::Step,
    },
    Shortcut {
        key: egui::Key::R,
        name: "R",
        does: "reset",
        action: Action::Reset,
    },
    Shortcut {
        key: egui::Key::F,
        name: "F",
        does: "fit",
        action: Action::Fit,
    },
    Shortcut {
        key: egui::Key::F12,
        name: "F12",
        does: "screenshot",
        action: Action::Screenshot,
    },
    Shortcut {
        key: egui::Key::Escape,
        name: "Esc",
        does: "quit",
        action: Action::Quit,
    },
];

/// The actions whose keys were pressed this frame (none while a text field has the
/// keyboard).
pub fn pressed(ctx: &egui::Context) -> Vec<Action> {
    if ctx.egui_wants_keyboard_input() {
        return Vec::new();
    }
    SHORTCUTS
        .iter()
        .filter(|s| ctx.input(|i| i.key_pressed(s.key)))
        .map(|s| s.action)
        .collect()
}

/// The key of `action`, for a button's hover text ("" where it has none).
pub fn hint(action: Action) -> &'static str {
    SHORTCUTS
        .iter()
        .find(|s| s.action == action)
        .map_or("", |s| s.name)
}

/// The help line: every shortcut, `key does` joined by ` · `.
pub fn help_text() -> String {
    SHORTCUTS
        .iter()
        .map(|s| format!("{} {}", s.name, s.does))
        .collect::<Vec<_>>()
        .join(" · ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_action_has_one_key_and_the_help_names_it() {
        let help = help_text();
        for s in SHORTCUTS {
            assert_eq!(SHORTCUTS.iter().filter(|o| o.action == s.action).count(), 1);
            assert!(help.contains(&format!("{} {}", s.name, s.does)), "{help}");
        }
    }
}
