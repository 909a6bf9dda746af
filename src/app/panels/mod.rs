//! The viewer's side panel, one struct per panel, each with its own `ui()` in its own file:
//! the scene picker, the planner controls, the parameters, the start and goal, the stats,
//! the playback, the plots, the cost slices and the view options. [`super::ui::ViewerUi`]
//! lays them out; what differs by kind of scene is [`super::ProblemUi`].

pub mod ends;
pub mod parameters;
pub mod planner_controls;
pub mod playback;
pub mod plots;
pub mod scene_picker;
mod slice_job;
pub mod slices;
pub mod stats;
pub mod view_options;
pub mod widgets;

use super::state::ViewerState;
use crate::views::View;
use egui::Color32;

/// Invalid, violated, out of range.
pub const RED: Color32 = Color32::from_rgb(230, 70, 60);
/// Valid, within range.
pub const GREEN: Color32 = Color32::from_rgb(90, 190, 110);
/// A notice.
pub const AMBER: Color32 = Color32::from_rgb(240, 190, 80);

/// New planners from the start and goal; why not, as the state's notice.
pub fn reset<D: View>(state: &mut ViewerState<D>) {
    if let Err(e) = state.reset() {
        state.notice = Some(e.to_string());
    }
}
