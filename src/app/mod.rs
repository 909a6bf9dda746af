//! The glue between planning and drawing: what the headless `view --render` and (next) the
//! desktop viewer show. It turns a scene, a configuration, the planner's trees and a path into
//! the renderer's frame description ([`frame_builder`]); the renderer never sees a scene or a
//! planner type, and the planner never knows what draws it.

pub mod frame_builder;

pub use frame_builder::{FrameBuilder, FrameContent, TreeSegments};
