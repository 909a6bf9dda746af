//! Every integration test in one binary (one link instead of one per file): each module
//! tests one thing, named for it.

mod common;

mod bad_scenes;
mod bench_store;
mod bench_suite;
mod cli;
mod collision;
mod cost_slice;
mod costmap;
mod doc_outputs;
mod doc_paths;
mod example_planner;
mod first_hour;
mod flight;
mod fly_scene;
mod flycrane_space;
mod layers;
mod model_properties;
mod model_reference;
mod narrow_passages;
mod ompl_log;
mod optimal;
mod panel_fit;
mod parameters;
mod path_optimisation;
mod picture;
mod pinned_paths;
mod planner;
mod recording;
mod render;
mod render_costmap;
mod scene_fuzz;
mod scenes;
mod slice_panel;
mod slurm;
mod step_mode;
mod suite;
mod tree_layer;
mod viewer;
mod web;
