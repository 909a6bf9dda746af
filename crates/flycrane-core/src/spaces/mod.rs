//! Planning spaces: implementations of [`crate::planner::Space`]. The FlyCrane space
//! (`flycrane`) joins the model, the collision world and the bounds of a scene; the 2-D
//! cost map, which serves the planner's own tests and the teaching demos, is its own module
//! ([`crate::map2d`], below the scene files that describe one), re-exported here as
//! [`costmap`].

pub(crate) mod flycrane;
pub mod workspace_guide;

pub use crate::map2d as costmap;
pub use crate::map2d::{CostMap, CostMapInspection, HeightField, Hill, Polygon};
pub use flycrane::FlyCraneSpace;
