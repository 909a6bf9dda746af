//! # flycrane
//!
//! Planning and exploring 6-D quasi-static manipulation with an aerial towed-cable system (the
//! FlyCrane: a platform hung from three flying robots by six fixed-length cables), after
//! Manubens, Devaurs, Ros and Cortés, *Motion planning for 6-D manipulation with aerial
//! towed-cable systems*, RSS 2013. `docs/design.md` pins every convention; equation numbers in
//! the docs are the paper's.
//!
//! ## Module map (data flows downwards)
//!
//! | module | owns |
//! |---|---|
//! | [`model`] | the FlyCrane's mathematics: configuration, Eq. 1–8, feasibility report. No I/O. |
//! | [`scene`] | scene files (TOML) → a validated [`scene::Scene`] or, for `kind = "costmap"`, a [`scene::CostMapScene`], errors with file:line:column and key; OBJ meshes; built-in scenes |
//! | [`collision`] | the static obstacle world (a BVH, built once) and allocation-free per-configuration queries (parry3d) |
//! | [`planner`] | the `Space` trait, the tree, RRT and T-RRT (Algorithms 1–3), stepwise and seeded, with an optional trace of each step naming the algorithms' lines (teaching); knows nothing of FlyCranes |
//! | [`spaces`] | planning spaces: the FlyCrane (model + collision + bounds) and the 2-D cost map (tests and teaching) |
//! | [`cost_slice`] | c(q) over a grid of two of the nine coordinates, the other seven fixed: cost or why infeasible per cell, in parallel (the viewer's slice panel) |
//! | [`validity`] | the full verdict on one configuration: statics + bounds + collision, every violation named; what `inspect` prints |
//! | [`ranges`] | the Fig. 6 tension and force ranges along a path, and their limits |
//! | [`problem`] | one trait for every kind of scene: space, ends, settings, the state from text, `inspect`'s report, waypoints, verdicts, frames; the types they share (the tree's segments) |
//! | [`kinds`] | each kind of scene in its own module (the FlyCrane, the cost map), one `Kind` impl each, and the registry listing them: [`kinds::SceneFile`], [`kinds::load_any_file`] (the `kind` key picks the loader), [`kinds::dispatch`]; every subcommand is a `Visit` |
//! | [`planning`] | one planning job on a problem (settings → planner → smoothing → metrics) and the path JSON, written and read back; what `plan` runs |
//! | [`bench`](mod@bench) | runs × planners × scenes in parallel, Table I, the Fig. 6 tension and force ranges; the benchmark's folder (kept as runs finish, resumed, sharded, merged) and OMPL's log; what `bench` runs |
//! | [`suite`](mod@suite) | the problem suite: seeded generators of problem families written out as scene files, and the suite's manifest that `bench --suite` reads |
//! | [`output`] | output files checked first and written whole (a temporary file renamed into place) |
//! | [`recording`] | films of the planner (`view --record`): the schedule of frames, GIF and MP4 encoders |
//! | [`render`] | wgpu: draws a frame description (meshes, lines, the tree, an egui overlay) offscreen or into a surface; camera, colormaps; knows nothing of planning |
//! | [`web`] | the viewer in the browser: the demo named in the page's address, the page's glue (wasm32) |
//! | [`app`] | the viewer (on the desktop, and in a browser built for wasm32): its state, runs and playback, the side panel's panels (`ProblemUi`: what differs per kind), the shortcuts, the winit window |
//!
//! docs/architecture.md walks the data flow and says how to add a parameter, a kind of
//! scene, a planner and a panel.
//!
//! The model never calls the
//! scene or collision modules; the planner will never know what a FlyCrane is; the renderer
//! never sees a scene or a planner.

pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod bench;
pub mod collision;
pub mod cost_slice;
pub mod kinds;
pub mod model;
pub mod output;
pub mod planner;
pub mod planning;
pub mod problem;
pub mod ranges;
#[cfg(not(target_arch = "wasm32"))]
pub mod recording;
pub mod render;
pub mod scene;
pub mod spaces;
#[cfg(not(target_arch = "wasm32"))]
pub mod suite;
pub mod validity;
pub mod web;
