//! Running a planner to its limits while something watches: the [`Observer`] sees every
//! iteration (the nodes it added, rejections, temperatures and counters through the planner) and
//! may stop the run; [`Limits`] bound it by expansions, nodes and wall-clock time. A run can be
//! resumed: a paused viewer simply stops calling `run` or [`Planner::step`].

use super::space::Space;
use super::stepwise::Planner;
use super::trrt::Expansion;
use std::time::Duration;

/// What an observer asks for after each iteration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// Go on.
    Continue,
    /// Stop now (the planner can be resumed later).
    Stop,
}

/// Watches a planner, one iteration at a time.
pub trait Observer<S: Space> {
    /// Called after each iteration (a [`Growth`](super::growth::Growth) kept beside it lists
    /// the nodes each added).
    fn observe(&mut self, planner: &dyn Planner<S>, expansion: &Expansion) -> Control;
}

impl<S: Space, F: FnMut(&dyn Planner<S>, &Expansion) -> Control> Observer<S> for F {
    fn observe(&mut self, planner: &dyn Planner<S>, expansion: &Expansion) -> Control {
        self(planner, expansion)
    }
}

/// An observer that watches nothing.
pub struct Unobserved;

impl<S: Space> Observer<S> for Unobserved {
    fn observe(&mut self, _: &dyn Planner<S>, _: &Expansion) -> Control {
        Control::Continue
    }
}

/// When a run gives up; `None` is no limit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Limits {
    /// Expansion attempts (X), counted over the planner's life.
    pub max_expansions: Option<u64>,
    /// Nodes (N) over all trees.
    pub max_nodes: Option<usize>,
    /// Wall-clock time of this run.
    pub max_time: Option<Duration>,
    /// An anytime planner's goal: stop once the best path costs at most this.
    pub target_cost: Option<f64>,
}

impl Limits {
    /// A time limit in seconds (ignored unless finite and positive).
    pub fn with_time_s(mut self, seconds: f64) -> Self {
        self.max_time =
            (seconds.is_finite() && seconds > 0.0).then(|| Duration::from_secs_f64(seconds));
        self
    }
}

/// Why a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The path is complete (an anytime planner's: its best path reached the target cost).
    Solved,
    /// `max_expansions` was reached.
    ExpansionLimit,
    /// `max_nodes` was reached.
    NodeLimit,
    /// `max_time` ran out.
    TimeLimit,
    /// The observer stopped it.
    Stopped,
}

impl Outcome {
    /// A few words for messages ("the 60 s time limit", …) given the limits that applied.
    pub fn describe(self, limits: &Limits) -> String {
        match self {
            Outcome::Solved => "solved".into(),
            Outcome::ExpansionLimit => format!(
                "the limit of {} expansions",
                limits.max_expansions.unwrap_or_default()
            ),
            Outcome::NodeLimit => {
                format!(
                    "the limit of {} nodes",
                    limits.max_nodes.unwrap_or_default()
                )
            }
            Outcome::TimeLimit => format!(
                "the {} s time limit",
                limits.max_time.map_or(0.0, |t| t.as_secs_f64())
            ),
            Outcome::Stopped => "a stop request".into(),
        }
    }
}
