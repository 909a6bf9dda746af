//! Every integration test in one binary (one link instead of one per file): each module
//! tests one thing, named for it.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test or a benchmark: a failure should stop it, naming what failed"
)]

mod common;

mod bad_scenes;
mod bench_store;
mod bench_suite;
mod cli;
mod costmap;
mod doc_outputs;
mod doc_paths;
mod example_planner;
mod first_hour;
mod flight;
mod fly_robots;
mod fly_scene;
mod layers;
mod ompl_log;
mod panel_fit;
mod parameters;
mod picture;
mod pinned_paths;
mod recording;
mod render;
mod render_costmap;
mod slice_panel;
mod slurm;
mod suite;
mod tree_layer;
mod viewer;
mod web;
