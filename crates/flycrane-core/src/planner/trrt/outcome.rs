//! What the planner reports: the nodes a step added ([`Added`]) and rewired ([`Rewired`]),
//! the best cost's fall ([`Improvement`]), what the iteration's main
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

/// A node the optimal planners moved to a cheaper parent during a step (RRT*'s rewiring).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rewired {
    /// Its tree.
    pub tree: TreeIndex,
    /// The node.
    pub node: u32,
    /// Its parent before.
    pub old_parent: u32,
    /// Its parent now.
    pub new_parent: u32,
}

/// The best path's cost at a moment it fell (docs/design.md §Path cost).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Improvement {
    /// Seconds since the planner was made.
    pub time_s: f64,
    /// Expansion attempts so far (X).
    pub expansions: u64,
    /// Nodes so far (N).
    pub nodes: usize,
    /// The best path's cost: its mechanical work plus w × length.
    pub cost: f64,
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
    /// New nodes that chose a cheaper parent than their nearest node (RRT*).
    pub parents_chosen: u64,
    /// Nodes moved under a new node, their path then cheaper (RRT*'s rewiring).
    pub rewired: u64,
    /// Local moves tried on the best path (the anytime planners' path optimisation).
    pub path_moves: u64,
    /// Of those, the ones that lowered its cost.
    pub path_moves_kept: u64,
    /// Times the optimised path joined the tree as the best path.
    pub grafts: u64,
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
