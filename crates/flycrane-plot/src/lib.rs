//! # flycrane-plot
//!
//! The pictures of the benchmark and of a flight, drawn by `plotters` into memory with a font
//! embedded in the binary (text renders on a machine with no system fonts) and encoded as PNG;
//! no file I/O here. Its own crate, so that what only counts and tables (the Python module,
//! a planner project's tests) does not build plotters and image.
//!
//! | module | owns |
//! |---|---|
//! | [`runs`] | Fig. 6 (the tension and force ranges along the paths) and the anytime planners' convergence figure; the plots' colours, font and PNG encoding |
//! | [`sweep`] | a swept parameter's figure: median time and MW against its values |
//! | [`suite`] | a suite benchmark's figures: success against time per family, the final MW per family |
//! | [`flight`] | `flight.png`: the tensions and thrusts of a flight against time, with their limits |
//! | [`axes`] | what the plots share: fitted ranges, decade ticks, short labels, the legend beside the data |

pub mod axes;
pub mod flight;
pub mod runs;
pub mod suite;
pub mod sweep;

pub use runs::PlotError;
