//! # flycrane
//!
//! The `flycrane` program's library: the viewer, the command line's glue, the views of each
//! kind of scene and the films, on three crates below it (docs/architecture.md):
//!
//! | crate | owns | re-exported here as |
//! |---|---|---|
//! | `flycrane-core` | the model, scenes, collision, spaces, problems and kinds, the planners, planning jobs, validity, cost slices, the problem suite; no GPU, window, GUI, plotting or image dependency | [`model`], [`scene`], [`collision`], [`planner`], [`spaces`], [`cost_slice`], [`validity`], [`ranges`], [`problem`], [`kinds`], [`planning`], [`output`], [`suite`](mod@suite) |
//! | `flycrane-render` | wgpu: draws a frame description offscreen or into a surface; knows nothing of planning | [`render`] |
//! | `flycrane-bench` | the benchmark runner: runs in parallel, Table I, the folder, OMPL's log, the plots | [`bench`](mod@bench) |
//!
//! This crate's own modules:
//!
//! | module | owns |
//! |---|---|
//! | [`cli`] | the command line: `cli::main` is the program (`src/main.rs` calls it; so can a program that registers planners of its own first) |
//! | [`views`] | what each kind of scene looks like: its frame builder, camera and frames (`View`), a problem with its drawing (`Drawn`), the tree as the renderer's segments, and the dispatch of a scene to a `ViewVisit` |
//! | [`recording`] | films of the planner (`view --record`): the schedule of frames, GIF and MP4 encoders |
//! | [`web`] | the viewer in the browser: the demo named in the page's address, the page's glue (wasm32) |
//! | [`app`] | the viewer (on the desktop, and in a browser built for wasm32): its state, runs and playback, the side panel's panels (`ProblemUi`: what differs per kind), the shortcuts, the winit window |
//!
//! The model never calls the scene or collision modules; the planner will never know what a
//! FlyCrane is; the renderer never sees a scene or a planner (Cargo enforces the crates'
//! order).

pub use flycrane_core::{
    collision, cost_slice, flight, kinds, model, output, planner, planners, planning, problem,
    ranges, scene, spaces, validity,
};
pub use flycrane_render as render;

#[cfg(not(target_arch = "wasm32"))]
pub use flycrane_bench as bench;
#[cfg(not(target_arch = "wasm32"))]
pub use flycrane_core::suite;

pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
#[cfg(not(target_arch = "wasm32"))]
pub mod recording;
pub mod views;
pub mod web;
