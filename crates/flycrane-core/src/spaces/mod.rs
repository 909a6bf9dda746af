//! Planning spaces: implementations of [`crate::planner::Space`]. The 2-D cost map
//! ([`costmap`]) serves the planner's own tests and the teaching demos; the FlyCrane
//! space ([`flycrane`]) joins the model, the collision world and the bounds.

pub mod costmap;
pub mod flycrane;

pub use costmap::{CostMap, CostMapInspection, HeightField, Hill, Polygon};
pub use flycrane::FlyCraneSpace;
