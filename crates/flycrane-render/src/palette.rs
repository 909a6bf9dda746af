//! The colours every kind of scene draws with the same meaning: the sky, the start and goal
//! ghosts (red where invalid) and the solution path. Each kind's frame builder adds its own.

/// The sky.
pub const BACKGROUND: [u8; 3] = [206, 219, 235];
/// The start configuration's ghost.
pub const START_GHOST: [u8; 3] = [60, 140, 255];
/// The goal configuration's ghost.
pub const GOAL_GHOST: [u8; 3] = [235, 40, 200];
/// A start or goal ghost whose configuration is invalid (being edited).
pub const INVALID_GHOST: [u8; 3] = [235, 30, 30];
/// The ghosts' opacity.
pub const GHOST_ALPHA: f32 = 0.45;
/// The solution path's core.
pub const PATH: [u8; 3] = [255, 130, 0];
