//! Which planner (RRT or T-RRT) and its parameters: δ, the edge resolution, the goal bias,
//! T_rate, T_init, ρ and c_max of Algorithms 1–3, the transition mode and the
//! nearest-neighbour strategy (the table of names, ranges and units is
//! [`crate::planner::parameters`]).

use crate::planner::nearest::NearestStrategy;
use crate::planner::transition_test::TransitionMode;

/// Which planner.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Algorithm {
    /// RRT over valid configurations only.
    Rrt,
    /// Transition-based RRT.
    #[default]
    Trrt,
}

impl Algorithm {
    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Rrt => "rrt",
            Algorithm::Trrt => "trrt",
        }
    }
}

/// The paper's T_rate. The default is 1.0: with two trees on FlyCrane costs it solved the
/// narrow-passage scene `scenes/slot.toml` 10 times in 10 (median 2.7 s) where 0.1 solved it
/// in none of 4 runs of 20 s, at the same mechanical work elsewhere (README, "Planner").
pub const PAPER_TEMPERATURE_RATE: f64 = 0.1;

/// Planner parameters, with the paper's defaults except T_rate and the second tree (see [`crate::planner::parameters`] for the
/// table of names, ranges and units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// RRT or T-RRT.
    pub algorithm: Algorithm,
    /// Grow a second tree from the goal (fixed when the planner is made).
    pub bidirectional: bool,
    /// δ: the largest extension, in the space's distance.
    pub step: f64,
    /// Spacing of the configurations checked along an edge.
    pub edge_resolution: f64,
    /// Probability of sampling the goal (two trees: of aiming at the other tree's root).
    pub goal_bias: f64,
    /// T_rate.
    pub temperature_rate: f64,
    /// T_init.
    pub initial_temperature: f64,
    /// ρ.
    pub refinement_ratio: f64,
    /// c_max.
    pub max_cost: f64,
    /// How uphill moves are judged.
    pub transition: TransitionMode,
    /// How the nearest node is found (fixed when the planner is made).
    pub nearest: NearestStrategy,
}

impl Default for Params {
    /// The parameter table's defaults ([`crate::planner::parameters::PARAMETERS`]).
    fn default() -> Self {
        crate::planner::parameters::Settings::default().params
    }
}

impl Params {
    /// T-RRT with deterministic transitions and the default nearest-neighbour search, every
    /// field of the parameter table zero (the table's defaults fill them in).
    pub(in crate::planner) fn untabled() -> Self {
        Self {
            algorithm: Algorithm::Trrt,
            bidirectional: false,
            step: 0.0,
            edge_resolution: 0.0,
            goal_bias: 0.0,
            temperature_rate: 0.0,
            initial_temperature: 0.0,
            refinement_ratio: 0.0,
            max_cost: 0.0,
            transition: TransitionMode::Deterministic,
            nearest: NearestStrategy::default(),
        }
    }

    /// The paper's planner: one tree, Algorithms 1–3 as printed, with the paper's T_rate = 0.1.
    pub fn paper(algorithm: Algorithm) -> Self {
        let mut s = crate::planner::parameters::Settings::default();
        s.apply_paper();
        Self {
            algorithm,
            ..s.params
        }
    }
}
