//! # flycrane-core
//!
//! The planning core of flycrane (the workspace's `README.md`): planning 6-D quasi-static
//! manipulation with an aerial towed-cable system (the FlyCrane: a platform hung from three
//! flying robots by six fixed-length cables), after Manubens, Devaurs, Ros and Cortés, *Motion
//! planning for 6-D manipulation with aerial towed-cable systems*, RSS 2013. Equation numbers
//! in the docs are the paper's; `docs/design.md` pins every convention.
//!
//! This crate has no GPU, window, GUI, plotting or image dependency: it is what a program of
//! one's own links to load a scene, evaluate configurations and plan. The `flycrane` program
//! (its viewer, renderer and benchmark runner) is built on it.
//!
//! ## Start here
//!
//! ```
//! use flycrane_core::kinds::{self, Kind, Visit};
//! use flycrane_core::planner::{Algorithm, Unobserved};
//! use flycrane_core::planning::{self, Job};
//!
//! /// Plans with T-RRT on a scene of any kind, with the scene's own settings, for at most
//! /// 5,000 expansions: the smoothed path's mechanical work, where a path was found.
//! struct Plan;
//!
//! impl Visit for Plan {
//!     type Output = Option<f64>;
//!
//!     fn visit<K: Kind>(self, problem: K) -> Option<f64> {
//!         let mut job = Job::for_problem(&problem, Algorithm::Trrt, 1);
//!         job.settings.max_expansions = 5000.0;
//!         let run = planning::run(&problem, &job, &mut Unobserved).ok()?;
//!         run.metrics.map(|m| m.mechanical_work)
//!     }
//! }
//!
//! let scene = kinds::builtin_scene("ridges").expect("a built-in scene");
//! let work = kinds::dispatch(scene, Plan).expect("a problem");
//! assert!(work.is_some_and(|mw| mw >= 0.0));
//! ```
//!
//! ## Module map (data flows downwards)
//!
//! | module | owns |
//! |---|---|
//! | [`model`] | the FlyCrane's mathematics: configuration, Eq. 1–8, feasibility report. No I/O. |
//! | [`scene`] | scene files (TOML) → a validated [`scene::Scene`] or, for `kind = "costmap"`, a [`scene::CostMapScene`], errors with file:line:column and key; OBJ meshes; built-in scenes |
//! | [`collision`] | the static obstacle world (a BVH, built once) and allocation-free per-configuration queries (parry3d) |
//! | [`planner`] | the `Space` trait, the tree, RRT and T-RRT (Algorithms 1–3) and the anytime planners, stepwise and seeded, with an optional trace of each step naming the algorithms' lines; knows nothing of FlyCranes |
//! | [`map2d`] | the 2-D cost map, a planning space of its own (the planner's tests, the teaching scenes) |
//! | [`spaces`] | planning spaces: the FlyCrane (model + collision + bounds), and the 2-D cost map re-exported |
//! | [`cost_slice`] | c(q) over a grid of two of the nine coordinates, the other seven fixed, in parallel |
//! | [`validity`] | the full verdict on one configuration: statics + bounds + collision, every violation named; what `inspect` prints |
//! | [`ranges`] | the Fig. 6 tension and force ranges along a path, and their limits |
//! | [`problem`] | one trait for every kind of scene: space, ends, settings, the state from text, `inspect`'s report, waypoints, verdicts |
//! | [`kinds`] | each kind of scene in its own module, one `Kind` impl each, and the registry listing them: [`kinds::SceneFile`], [`kinds::load_any_file`], [`kinds::dispatch`] |
//! | [`planners`] | the planners by name, built-in and registered ([`planners::register`]): what the tools name a planner by |
//! | [`planning`] | one planning job on a problem (settings → planner → smoothing → metrics) and the path JSON, written and read back |
//! | [`suite`](mod@suite) | the problem suite: seeded generators of problem families written out as scene files, and the manifest |
//! | [`output`] | output files checked first and written whole (a temporary file renamed into place) |
//!
//! The model never calls the scene or collision modules; the planner never knows what a
//! FlyCrane is.

#![warn(missing_docs)]

pub mod collision;
pub mod cost_slice;
pub mod flight;
pub mod kinds;
pub mod map2d;
pub mod model;
pub mod output;
pub mod planner;
pub mod planners;
pub mod planning;
pub mod problem;
pub mod ranges;
pub mod scene;
pub mod spaces;
#[cfg(not(target_arch = "wasm32"))]
pub mod suite;
pub mod validity;
