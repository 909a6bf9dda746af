//! The glue between planning and drawing, and the desktop viewer. It turns a scene, a
//! configuration, the planner's trees and a path into the renderer's frame description
//! ([`frame_builder`]), which the headless `view --render` draws; the viewer keeps the planner
//! on a worker thread and its tree as it grows ([`state`]), shows it with egui ([`ui`]) in a
//! winit window ([`window`]). The renderer never sees a scene or a planner type, and the
//! planner never knows what draws it.
//!
//! | module | owns |
//! |---|---|
//! | [`frame_builder`] | scene + configuration + tree + path → a `FrameDesc` |
//! | [`state`] | the viewer's state without a window: scene, worker, drawn tree, camera, settings, stats |
//! | [`slice_panel`] | the cost-slice panel: two coordinates picked, c(q) over them computed in the background and shown as a heat map with a marker, hover read-out and legend |
//! | [`ui`] | the egui side panel, the 3-D viewport's mouse controls, the keyboard shortcuts |
//! | [`window`] | winit + wgpu surface + egui-winit/egui-wgpu; the 3-D view offscreen, shown as a texture; screenshots |

pub mod frame_builder;
pub mod slice_panel;
pub mod state;
pub mod ui;
pub mod window;

pub use frame_builder::{FrameBuilder, FrameContent, TreeSegments};
pub use slice_panel::SlicePanel;
pub use state::{ViewerError, ViewerState};
pub use ui::ViewerUi;
pub use window::{WindowError, WindowOptions, WindowReport};
