//! The glue between planning and drawing, and the desktop viewer. It turns a scene, a
//! configuration, the planner's trees and a path into the renderer's frame description
//! ([`frame_builder`]), which the headless `view --render` draws; the viewer keeps the planner
//! on a worker thread and its tree as it grows ([`state`]), shows it with egui ([`ui`]) in a
//! winit window ([`window`]). The renderer never sees a scene or a planner type, and the
//! planner never knows what draws it.
//!
//! | module | owns |
//! |---|---|
//! | [`crate::problem`] | (moved out of the app) what every subcommand and the viewer need of a kind of scene |
//! | [`frame_builder`] | scene + configuration + tree + path → a `FrameDesc` |
//! | [`costmap_frame`] | a 2-D cost map as a coloured landscape + tree + path + step markers → a `FrameDesc` |
//! | [`state`] | the viewer's state without a window: scene, start and goal, the runs, camera, settings |
//! | [`run`] | one planner run: its worker, the tree mirrored from it, status, trace, path, playback, stats |
//! | [`playback`] | where along the path the crane is shown, and the path's cost and range profile |
//! | [`panels`] | the side panel's panels, one struct and file each: scene picker, planner controls, parameters, start and goal, stats, playback, plots, cost slices ([`panels::slices`]), view options |
//! | [`problem_ui`] | what the side panel shows differently per kind of scene |
//! | [`shortcuts`] | the one table of keyboard shortcuts: the key handler and the help text |
//! | [`ui`] | the side panel's layout of the panels, the 3-D viewport's mouse controls |
//! | [`viewer`] | the state for whichever kind of scene is open; opening a scene file of any kind |
//! | [`window`] | winit + wgpu surface + egui-winit/egui-wgpu; the 3-D view offscreen, shown as a texture; screenshots |

pub mod costmap_frame;

pub mod frame_builder;
pub mod panels;
pub mod playback;
pub mod problem_ui;
pub mod run;
pub mod shortcuts;
pub mod state;
pub mod ui;
pub mod viewer;
pub mod window;

pub use crate::problem::{CostMapProblem, FlyCraneProblem, Problem};
pub use costmap_frame::{CostMapContent, CostMapFrameBuilder, CostMapFrameError, StepMarkers};
pub use frame_builder::{FrameBuilder, FrameContent};
pub use panels::slices::SlicePanel;
pub use problem_ui::ProblemUi;
pub use state::{End, ViewerError, ViewerState};
pub use ui::ViewerUi;
pub use viewer::Viewer;
pub use window::{WindowError, WindowOptions, WindowReport};
