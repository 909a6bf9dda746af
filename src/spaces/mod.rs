//! Planning spaces: implementations of [`crate::planner::Space`]. The 2-D cost map
//! ([`costmap`]) serves the planner's own tests and, later, the teaching demos; the FlyCrane
//! space (model + collision + bounds) comes with `flycrane plan`.

pub mod costmap;

pub use costmap::{CostMap, Hill};
