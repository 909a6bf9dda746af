//! What the planner reports: the nodes a step rewired ([`Rewired`]), what the iteration's main
//! extension did ([`Expansion`]), T-RRT's own counters ([`COUNTER_NAMES`]), and why a planner cannot start
//! ([`StartError`]).

use crate::planner::counters::Counter;

/// The start tree (index 0) or the goal tree (index 1).
pub type TreeIndex = usize;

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

/// What the main extension of one iteration did: the outcomes every planner shares, and a
/// refusal the planner names itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expansion {
    /// A node was added (and, when `solved`, the path was completed in this iteration).
    Added {
        /// The tree it joined.
        tree: TreeIndex,
        /// The new node.
        node: u32,
        /// Its parent.
        parent: u32,
        /// True when this iteration completed the path.
        solved: bool,
    },
    /// The new configuration or its edge is invalid (or coincides with its nearest node).
    Invalid,
    /// The planner refused the expansion, for the reason named: the name of the counter it
    /// counted it under (T-RRT's `refinement_rejected`, `uphill_rejected`, `above_max_cost`),
    /// or `finished` where a finished planner was stepped all the same (the tools never do).
    Refused(&'static str),
}

/// The counters T-RRT and its successors keep beside the shared ones
/// ([`Counters`](crate::planner::counters::Counters)), in the order the tools show them:
/// the transition test's verdicts (Algorithm 2), refinement control's refusals
/// (Algorithm 3), RRT*'s choices of parent and rewirings, and the anytime planners' path
/// moves and grafts.
pub const COUNTER_NAMES: &[&str] = &[
    "downhill",
    "uphill_accepted",
    "uphill_rejected",
    "above_max_cost",
    "refinement_rejected",
    "parents_chosen",
    "rewired",
    "path_moves",
    "path_moves_kept",
    "grafts",
];

/// Transition tests passed downhill (or level).
pub(crate) const DOWNHILL: Counter = Counter::at(0);
/// Uphill moves accepted.
pub(crate) const UPHILL_ACCEPTED: Counter = Counter::at(1);
/// Uphill moves rejected.
pub(crate) const UPHILL_REJECTED: Counter = Counter::at(2);
/// Moves rejected for `c > c_max`.
pub(crate) const ABOVE_MAX_COST: Counter = Counter::at(3);
/// Expansions refused by refinement control.
pub(crate) const REFINEMENT_REJECTED: Counter = Counter::at(4);
/// New nodes that chose a cheaper parent than their nearest node (RRT*).
pub(crate) const PARENTS_CHOSEN: Counter = Counter::at(5);
/// Nodes moved under a new node, their path then cheaper (RRT*'s rewiring).
pub(crate) const REWIRED: Counter = Counter::at(6);
/// Local moves tried on the best path (the anytime planners' path optimisation).
pub(crate) const PATH_MOVES: Counter = Counter::at(7);
/// Of those, the ones that lowered its cost.
pub(crate) const PATH_MOVES_KEPT: Counter = Counter::at(8);
/// Times the optimised path joined the tree as the best path.
pub(crate) const GRAFTS: Counter = Counter::at(9);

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
