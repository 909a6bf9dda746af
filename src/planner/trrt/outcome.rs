//! What the planner reports: the nodes a step added ([`Added`]), what the iteration's main
//! extension did ([`Expansion`]), the running [`Counters`], and why a planner cannot start
//! ([`StartError`]).

use crate::planner::transition_test::Transition;

/// The start tree (index 0) or the goal tree (index 1).
pub type TreeIndex = usize;

/// A node added to a tree during a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Added {
    /// Which tree: 0 grows from the start, 1 from the goal.
    pub tree: TreeIndex,
    /// The new node's index in its tree.
    pub node: u32,
    /// Its parent.
    pub parent: u32,
    /// Its cost.
    pub cost: f64,
    /// The transition test's verdict (T-RRT), `None` for RRT.
    pub transition: Option<Transition>,
}

/// What the main extension of one iteration did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Expansion {
    /// A node was added (and, when `solved`, the path was completed in this iteration).
    Added {
        /// The tree it joined.
        tree: TreeIndex,
        /// The new node.
        node: u32,
        /// Its parent.
        parent: u32,
        /// The transition test's verdict (T-RRT), `None` for RRT.
        transition: Option<Transition>,
        /// True when this iteration completed the path.
        solved: bool,
    },
    /// Refinement control refused the expansion.
    RefinementRejected,
    /// The new configuration or its edge is invalid (or coincides with its nearest node).
    Invalid,
    /// The transition test refused the new configuration.
    TransitionRejected(Transition),
    /// The path is already complete; nothing was done.
    AlreadySolved,
}

/// Counters of what the planner has done so far.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Counters {
    /// Iterations of the main loop (X).
    pub expansions: u64,
    /// Nodes added by extensions (the roots and, with one tree, the goal's node excluded).
    pub added: u64,
    /// Transition tests passed downhill (or level).
    pub downhill: u64,
    /// Uphill moves accepted.
    pub uphill_accepted: u64,
    /// Uphill moves rejected.
    pub uphill_rejected: u64,
    /// Moves rejected for `c > c_max`.
    pub above_max_cost: u64,
    /// Expansions refused by refinement control.
    pub refinement_rejected: u64,
    /// Extensions that hit an invalid configuration or edge.
    pub invalid: u64,
}

/// Why a planner cannot start.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StartError {
    /// The start configuration is invalid.
    #[error("the start configuration is invalid")]
    InvalidStart,
    /// The goal configuration is invalid.
    #[error("the goal configuration is invalid")]
    InvalidGoal,
}
