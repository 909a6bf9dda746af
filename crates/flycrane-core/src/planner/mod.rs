//! Sampling-based planning over any [`Space`]: RRT and T-RRT (Section IV-B, Algorithms 1–3).
//!
//! It owns the tree (`tree`), the transition test and its temperature (`transition_test`),
//! refinement control (`refinement_control`) and the stepwise planner (`trrt`), which runs
//! RRT or T-RRT one expansion at a time so that a caller can watch, pause and steer it. It knows
//! nothing of FlyCranes: a space supplies sampling, distance, interpolation, cost and validity.

pub(crate) mod bucket_kd;
pub mod counters;
pub mod growth;
pub mod metrics;
pub mod narrow_passage;
pub mod nearest;
pub(crate) mod observer;
pub mod parameters;
pub mod path_cost;
pub mod path_optimisation;
pub mod progress;
pub(crate) mod refinement_control;
pub mod registration;
pub mod smoothing;
pub(crate) mod space;
pub(crate) mod stepwise;
pub mod trace;
pub(crate) mod transition_test;
pub(crate) mod tree;
pub(crate) mod trrt;
pub mod worker;

pub use counters::{Counter, Counters};
pub use growth::Growth;
pub use observer::{Control, Limits, Observer, Outcome, Unobserved};
pub use progress::Progress;
pub use smoothing::Smoothing;
pub use space::{Space, bisection_order, gaussian};
pub use stepwise::Planner;
pub use trace::StepTrace;
pub use transition_test::{Transition, TransitionMode};
pub use tree::{Link, Tree};
pub use trrt::{
    Added, Algorithm, COUNTER_NAMES, Expansion, FirstSolution, Improvement, Params, Rewired,
    StartError, TreePlanner,
};
