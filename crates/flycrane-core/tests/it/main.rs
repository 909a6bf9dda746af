//! The planning core's integration tests, in one binary (one link instead of one per file):
//! each module tests one thing, named for it. They use the core's public API alone.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test or a benchmark: a failure should stop it, naming what failed"
)]

mod common;

mod collision;
mod cost_slice;
mod flycrane_space;
mod model_properties;
mod model_reference;
mod narrow_passages;
mod optimal;
mod path_optimisation;
mod planner;
mod scene_fuzz;
mod scenes;
mod step_mode;
mod uploads;
