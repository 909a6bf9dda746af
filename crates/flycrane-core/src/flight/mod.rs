//! From a path to a flight (docs/design.md §Flight): how fast a FlyCrane may fly a planned
//! path so that the cables stay taut and within their tension ranges and the robots within
//! their thrust, speed and acceleration, with a disturbance budget left.
//!
//! It owns the smooth geometric path through the waypoints ([`path_spline`]), the
//! constraints at one point of it as forms in `(s̈, ṡ²)` ([`constraints`]), the
//! time-optimal parameterisation by reachability analysis, which knows nothing of FlyCranes
//! ([`topp`]), the schedule that puts them together ([`schedule`]), its samples in time
//! and report ([`trajectory`]), the take-off and landing ramps around the path ([`ramps`]),
//! the motion-capture frame the robots' files are written in ([`frame`]), each robot's yaw
//! ([`yaw`]), each robot's trajectory as piecewise polynomials
//! ([`polynomial`]), and those pieces in uploads that fit a Crazyflie's trajectory memory
//! ([`upload`]), in cflib's `Poly4D` or compressed format ([`compressed`]). No I/O: the
//! command line writes the files.

pub mod compressed;
pub mod constraints;
pub mod frame;
pub mod path_spline;
pub mod polynomial;
pub mod ramps;
pub mod schedule;
pub mod topp;
pub mod trajectory;
pub mod upload;
pub mod yaw;

pub use constraints::Bound;
pub use frame::MocapFrame;
pub use ramps::{Ramp, RampError};
pub use schedule::{FlightError, Schedule};
pub use trajectory::{Sample, Stretch};
pub use yaw::YawMode;
