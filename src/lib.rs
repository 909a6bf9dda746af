//! # flycrane
//!
//! Planning and exploring 6-D quasi-static manipulation with an aerial towed-cable system (the
//! FlyCrane: a platform hung from three flying robots by six fixed-length cables), after
//! Manubens, Devaurs, Ros and Cortés, *Motion planning for 6-D manipulation with aerial
//! towed-cable systems*, RSS 2013. `DESIGN.md` pins every convention; equation numbers in
//! the docs are the paper's.
//!
//! ## Module map (data flows downwards)
//!
//! | module | owns |
//! |---|---|
//! | [`model`] | the FlyCrane's mathematics: configuration, Eq. 1–8, feasibility report. No I/O. |
//! | [`scene`] | scene files (TOML) → a validated [`scene::Scene`] or, for `kind = "costmap"`, a [`scene::CostMapScene`] ([`scene::load_any_file`]), errors with file:line:column and key; OBJ meshes; built-in scenes |
//! | [`collision`] | the static obstacle world (a BVH, built once) and allocation-free per-configuration queries (parry3d) |
//! | [`planner`] | the `Space` trait, the tree, RRT and T-RRT (Algorithms 1–3), stepwise and seeded, with an optional trace of each step naming the algorithms' lines (teaching); knows nothing of FlyCranes |
//! | [`spaces`] | planning spaces: the FlyCrane (model + collision + bounds) and the 2-D cost map (tests and teaching) |
//! | [`cost_slice`] | c(q) over a grid of two of the nine coordinates, the other seven fixed: cost or why infeasible per cell, in parallel (the viewer's slice panel) |
//! | [`validity`] | the full verdict on one configuration: statics + bounds + collision, every violation named; what `inspect` prints |
//! | [`planning`] | one planning job on a FlyCrane or cost-map scene (settings → planner → smoothing → metrics, generic over the space) and the path JSON; what `plan` runs |
//! | [`bench`](mod@bench) | runs × planners × scenes in parallel, Table I, the Fig. 6 tension and force ranges; what `bench` runs |
//! | [`render`] | wgpu: draws a frame description (meshes, lines, the tree, an egui overlay) offscreen or into a surface; camera, colormaps; knows nothing of planning |
//! | [`app`] | scene + configuration + trees + path → the renderer's frame description (cables by tension margin, tree by cost, ghosts, legends); the desktop viewer: its state (planner on a worker thread, the growing tree, camera, stats), the egui panel and the winit window |
//! | [`app::costmap_frame`] | a 2-D cost map → a frame: the landscape as a coloured height field (z and colour by cost, obstacles as walls), the tree and path on it, step markers, legends |
//! | [`app::domain`] | what the viewer needs of a kind of scene: the FlyCrane's and the cost map's space, ends, frames and profiles |
//! | [`app::state`] | the viewer without a window, generic over the domain: the planner run (two in compare mode) on worker threads, the trees drawn as they grow, editable start and goal, step traces, camera, settings, live stats |
//! | [`app::viewer`] | the viewer for whichever kind of scene is open; opening a scene file of either kind |
//! | [`app::slice_panel`] | the cost-slice panel: two coordinates, c(q) computed off the UI thread, a heat map |
//! | [`app::ui`] | the viewer's egui side panel (controls, compare mode, sliders from the parameter table, start and goal fields, stats side by side, step captions, playback, plots), the views' mouse controls, the shortcuts |
//! | [`app::window`] | the winit 0.30 window, its wgpu surface, egui-winit input and egui-wgpu painting; the 3-D view offscreen, shown as a texture; screenshots |
//!
//! The model never calls the
//! scene or collision modules; the planner will never know what a FlyCrane is; the renderer
//! never sees a scene or a planner.

pub mod app;
pub mod bench;
pub mod collision;
pub mod cost_slice;
pub mod kinds;
pub mod model;
pub mod output;
pub mod planner;
pub mod planning;
pub mod problem;
pub mod render;
pub mod scene;
pub mod spaces;
pub mod validity;
