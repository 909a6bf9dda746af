//! A 2-D cost map → a [`FrameDesc`](crate::render::FrameDesc): the landscape drawn as a
//! coloured height field (z the cost, colour the tree's colormap on a log scale of the map's
//! cost range, obstacles dark grey walls), with the planner's tree and path lying on it, start
//! and goal markers, the step markers of one expansion (`q_rand`, `q_near`, `q_new`) and the
//! overlay's legends. The landscape is sampled once, through
//! [`CostMap::height`](crate::spaces::CostMap::height) and
//! [`Space::cost`](crate::planner::Space::cost) only, so any kind of obstacle shows; each frame
//! only adds what the planner drew.
//!
//! Contour lines at evenly spaced log costs help read the relief.
//!
//! The tree's colours use the landscape's scale ([`CostMapFrameBuilder::cost_scale`]), so
//! one colour means one cost on the ground and on the tree.
//!
//! This module owns the look (sizes, lifts and colours) and the types; `landscape` samples the
//! map into the height field and its contour lines, `placement` lays points and lines on the
//! surface, `frame` assembles a frame, and `overlay` writes its legends.

mod frame;
mod landscape;
mod overlay;
mod placement;
#[cfg(test)]
mod tests;

use crate::render::colormap::LogScale;
use crate::render::height_field::{HeightField, HeightFieldError};
use crate::render::{Camera, Geometry, LineSegment};
use crate::views::TreeSegments;
use glam::Vec3;
use std::sync::Arc;

/// Grid cells along the map's longer side by default.
pub const DEFAULT_CELLS: usize = 192;
/// The landscape's relief (lowest to highest cost) as a fraction of the map's longer side.
pub const RELIEF_FRACTION: f32 = 0.22;
/// Obstacle walls' height above the landscape, a fraction of the longer side.
const WALL_FRACTION: f32 = 0.045;
/// The skirt's base below the lowest cost, a fraction of the longer side.
const BASE_FRACTION: f32 = 0.035;
/// Lifts above the surface, fractions of the longer side: tree, path, markers.
const TREE_LIFT: f32 = 0.004;
const PATH_LIFT: f32 = 0.007;
const MARKER_LIFT: f32 = 0.03;
/// Contour lines: how many levels between the lowest and highest cost (log-spaced), and
/// their lift above the surface (a fraction of the longer side).
const CONTOUR_LEVELS: usize = 9;
const CONTOUR_LIFT: f32 = 0.002;
/// Start and goal spheres' radius, a fraction of the longer side.
const ENDPOINT_RADIUS: f32 = 0.016;

/// Obstacles (cells where the map has no cost).
pub const OBSTACLE: [u8; 3] = [68, 68, 72];
/// The random sample of an expansion step.
pub const Q_RAND: [u8; 3] = [235, 45, 45];
/// The tree's node nearest to it.
pub const Q_NEAR: [u8; 3] = [250, 250, 250];
/// The node the step added.
pub const Q_NEW: [u8; 3] = [0, 215, 255];
const SKIRT: [u8; 3] = [128, 118, 104];
const OUTLINE: [u8; 3] = [20, 20, 20];
const CONTOUR: [u8; 3] = [10, 10, 10];
const CONTOUR_ALPHA: f32 = 0.3;
const CONTOUR_WIDTH_PX: f32 = 1.0;
const TREE_OUTLINE: [u8; 3] = [16, 16, 20];

/// Widths in pixels at a 720-pixel-tall picture; [`CostMapFrameBuilder::frame`] scales them.
const TREE_WIDTH_PX: f32 = 2.0;
/// The dark band on each side of the tree's lines (their colours are the ground's).
const TREE_OUTLINE_PX: f32 = 0.75;
const PATH_WIDTH_PX: f32 = 5.0;
const PATH_OUTLINE_WIDTH_PX: f32 = 8.5;
const MARKER_PX: f32 = 13.0;
const MARKER_OUTLINE_PX: f32 = 4.0;
const STEP_LINE_WIDTH_PX: f32 = 1.5;
const PIN_WIDTH_PX: f32 = 2.0;

/// Why a cost map cannot be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CostMapFrameError {
    /// The map's rectangle is empty or not finite.
    #[error("the cost map's bounds {min:?}..{max:?} are empty or not finite")]
    Bounds {
        /// Lowest corner.
        min: [f64; 2],
        /// Highest corner.
        max: [f64; 2],
    },
    /// The grid is too coarse or too fine.
    #[error("{0} cells along the longer side: it must be between 2 and 1024")]
    Cells(usize),
    /// No sample of the grid has a cost.
    #[error("every sample of the cost map is an obstacle or has no positive cost")]
    NoCost,
    /// The height field was refused.
    #[error(transparent)]
    HeightField(#[from] HeightFieldError),
}

/// One expansion step of the planner, for the step-by-step teaching mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepMarkers {
    /// The random sample.
    pub q_rand: [f64; 2],
    /// The tree's nearest node to it.
    pub q_near: [f64; 2],
    /// The node added towards it, if the step added one.
    pub q_new: Option<[f64; 2]>,
}

/// What one cost-map frame shows beyond the landscape.
#[derive(Clone, Debug)]
pub struct CostMapContent<'a> {
    /// The camera.
    pub camera: Camera,
    /// The tree (placed with [`CostMapFrameBuilder::extend_tree`] or
    /// [`CostMapFrameBuilder::tree_point`]).
    pub tree: Option<&'a TreeSegments>,
    /// The solution path, drawn thick along the surface.
    pub path: Option<&'a [[f64; 2]]>,
    /// The start point's marker.
    pub start: Option<[f64; 2]>,
    /// The goal point's marker.
    pub goal: Option<[f64; 2]>,
    /// Whether the start and the goal are valid (an invalid one is drawn red: being edited).
    pub ends_valid: [bool; 2],
    /// One expansion step's points.
    pub step: Option<StepMarkers>,
    /// The overlay's text under the title (planner, N, X, …); `None`: no overlay.
    pub status: Option<Vec<String>>,
    /// The picture's height in pixels (line widths scale with it).
    pub height_px: u32,
}

/// Builds frames of one cost map.
pub struct CostMapFrameBuilder {
    title: String,
    field: HeightField,
    scale: LogScale,
    surface: Arc<Geometry>,
    walls: Arc<Geometry>,
    skirt: Arc<Geometry>,
    endpoint: Arc<Geometry>,
    contours: Vec<LineSegment>,
    has_obstacles: bool,
    side: f32,
    step: f32,
    view_box: (Vec3, Vec3),
}
impl CostMapFrameBuilder {
    /// The log scale of the map's costs that colours the landscape and the tree.
    pub fn cost_scale(&self) -> LogScale {
        self.scale
    }

    /// Whether some cell is an obstacle.
    pub fn has_obstacles(&self) -> bool {
        self.has_obstacles
    }

    /// The box the default camera fits (world).
    pub fn view_box(&self) -> (Vec3, Vec3) {
        self.view_box
    }

    /// The default camera for a picture of `aspect` (width / height): the map from above,
    /// obliquely, from beyond its low-y edge (low y nearest the eye, high y at the top of the
    /// picture).
    pub fn camera(&self, aspect: f32) -> Camera {
        let mut camera = Camera {
            yaw: (-72.0f32).to_radians(),
            pitch: 44.0f32.to_radians(),
            ..Camera::default()
        };
        camera.fit_box(self.view_box.0, self.view_box.1, aspect);
        camera
    }
}
