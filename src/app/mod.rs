//! The desktop viewer, written once over [`crate::problem::Problem`] and [`ProblemUi`]: it
//! keeps the planner on a worker thread and its tree as it grows ([`state`]), asks the
//! problem for each frame (each kind of scene draws its own, in its module under
//! [`crate::kinds`]), shows it with egui ([`ui`]) in a winit window ([`window`]). The
//! renderer never sees a scene or a planner type, and the planner never knows what draws it.
//!
//! | module | owns |
//! |---|---|
//! | [`state`] | the viewer's state without a window: scene, start and goal, the runs, camera, settings |
//! | [`run`] | one planner run: its worker, the tree mirrored from it, status, trace, path, playback, stats |
//! | [`playback`] | where along the path the crane is shown, and the path's cost and range profile |
//! | [`deliver`] | where saved paths and screenshots go: a file on the desktop, a download in the browser |
//! | [`panels`] | the side panel's panels, one struct and file each: scene picker, planner controls, parameters, start and goal, stats, playback, plots, cost slices ([`panels::slices`]), view options |
//! | [`problem_ui`] | the [`ProblemUi`] trait: what the side panel shows differently per kind of scene, and each kind's implementation (`problem_ui::flycrane` with its flight section `problem_ui::flight`, `problem_ui::costmap`) |
//! | [`shortcuts`] | the one table of keyboard shortcuts: the key handler and the help text |
//! | [`ui`] | the side panel's layout of the panels, the 3-D viewport's mouse controls |
//! | [`viewer`] | the state for whichever kind of scene is open; opening a scene file of any kind |
//! | [`window`] | winit + wgpu surface + egui-winit/egui-wgpu; the 3-D view offscreen, shown as a texture; screenshots |

pub mod deliver;
pub mod panels;
pub mod playback;
pub mod problem_ui;
pub mod run;
pub mod shortcuts;
pub mod state;
pub mod ui;
pub mod viewer;
pub mod window;

pub use panels::slices::SlicePanel;
pub use problem_ui::{FlightPanel, FlyCranePanels, ProblemUi};
pub use state::{End, ViewerError, ViewerState};
pub use ui::ViewerUi;
pub use viewer::Viewer;
pub use window::{WindowError, WindowOptions, WindowReport};
