//! What differs in the side panel between kinds of scene: a state's numeric fields, what the
//! playback shows about the configuration drawn, and sections only one kind has. The
//! FlyCrane shows its six tension ranges and three thrusts and has cost slices; a cost map
//! shows its point. Each kind of scene implements [`ProblemUi`] in its own module here
//! (`flycrane`, `costmap`), over its [`View`] (in [`crate::views`], which knows nothing of
//! the viewer).

mod costmap;
mod flight;
mod flycrane;

pub use flight::FlightPanel;
pub use flycrane::FlyCranePanels;

use super::state::ViewerState;
use crate::problem::StateOf;
use crate::views::View;

/// What differs in the side panel between kinds of scene.
pub trait ProblemUi: View {
    /// Numeric fields for a configuration (`id` keeps their widgets apart); true when one
    /// changed.
    fn state_fields(ui: &mut egui::Ui, id: &str, s: &mut StateOf<Self>) -> bool;

    /// What the playback shows about the configuration run `k` is drawn at (the FlyCrane's
    /// tension and thrust bars), after its cost.
    fn shown_details(ui: &mut egui::Ui, state: &ViewerState<Self>, k: usize);

    /// The state of the sections only this kind has, kept between frames while a scene of
    /// this kind is open (the FlyCrane's cost-slice panel; `()` for none).
    type Extra: Default + 'static;

    /// Sections only this kind of scene has (the FlyCrane's cost slices and flight), after
    /// the playback.
    fn extra_ui(_ui: &mut egui::Ui, _extra: &mut Self::Extra, _state: &mut ViewerState<Self>) {}
}
