//! RRT and T-RRT (Algorithm 1), one expansion at a time.
//!
//! Each [`Planner::step`] is one iteration of the main loop (one expansion attempt, X):
//! sample (the goal with probability `goal_bias`), find the nearest node, for T-RRT apply
//! refinement control, extend by at most δ, check the new configuration and the edge at
//! `edge_resolution`, for T-RRT apply the transition test, add the node; after each new node
//! within δ of the goal, try the edge to the goal (for T-RRT through the transition test).
//! RRT accepts every valid configuration. The planner is deterministic for a seed
//! (ChaCha8) and `Send`, so it can run on a worker thread; its parameters may be changed
//! between steps.

use super::refinement_control::refinement_control;
use super::space::Space;
use super::transition_test::{Temperature, Transition, TransitionMode};
use super::tree::Tree;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Which planner.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Algorithm {
    /// RRT over valid configurations only.
    Rrt,
    /// Transition-based RRT.
    #[default]
    Trrt,
}

/// Planner parameters, with the paper's defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// RRT or T-RRT.
    pub algorithm: Algorithm,
    /// δ: the largest extension, in the space's distance.
    pub step: f64,
    /// Spacing of the configurations checked along an edge.
    pub edge_resolution: f64,
    /// Probability of sampling the goal.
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
}

impl Default for Params {
    fn default() -> Self {
        Self {
            algorithm: Algorithm::Trrt,
            step: 0.3,
            edge_resolution: 0.05,
            goal_bias: 0.05,
            temperature_rate: 0.1,
            initial_temperature: 1e-6,
            refinement_ratio: 0.1,
            max_cost: f64::INFINITY,
            transition: TransitionMode::Deterministic,
        }
    }
}

/// What one expansion attempt did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Expansion {
    /// A node was added (and, when `solved`, the goal was reached through it).
    Added {
        /// The new node.
        node: u32,
        /// Its parent.
        parent: u32,
        /// The transition test's verdict (T-RRT), `None` for RRT.
        transition: Option<Transition>,
        /// True when this expansion connected the goal.
        solved: bool,
    },
    /// Refinement control refused the expansion.
    RefinementRejected,
    /// The new configuration or its edge is invalid (or coincides with its nearest node).
    Invalid,
    /// The transition test refused the new configuration.
    TransitionRejected(Transition),
    /// The goal is already reached; nothing was done.
    AlreadySolved,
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

/// A running RRT or T-RRT.
pub struct Planner<S: Space> {
    space: S,
    params: Params,
    tree: Tree<S::State>,
    goal: S::State,
    goal_cost: f64,
    rng: ChaCha8Rng,
    temperature: Temperature,
    expansions: u64,
    goal_node: Option<u32>,
    scratch: Vec<f64>,
}

impl<S: Space> Planner<S> {
    /// A planner from `start` to `goal`, seeded.
    pub fn new(
        space: S,
        start: S::State,
        goal: S::State,
        params: Params,
        seed: u64,
    ) -> Result<Self, StartError> {
        let start_cost = space.cost(&start).ok_or(StartError::InvalidStart)?;
        let goal_cost = space.cost(&goal).ok_or(StartError::InvalidGoal)?;
        let mut scratch = vec![0.0; space.embedding_dim()];
        space.embed(&start, &mut scratch);
        let tree = Tree::new(start, start_cost, &scratch);
        Ok(Self {
            space,
            params,
            tree,
            goal,
            goal_cost,
            rng: ChaCha8Rng::seed_from_u64(seed),
            temperature: Temperature {
                value: params.initial_temperature,
                rate: params.temperature_rate,
            },
            expansions: 0,
            goal_node: None,
            scratch,
        })
    }

    /// The space.
    pub fn space(&self) -> &S {
        &self.space
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Changes parameters between steps (T_rate, ρ, δ, …); the temperature keeps its value.
    pub fn set_params(&mut self, params: Params) {
        self.params = params;
        self.temperature.rate = params.temperature_rate;
    }

    /// The tree.
    pub fn tree(&self) -> &Tree<S::State> {
        &self.tree
    }

    /// The current temperature T.
    pub fn temperature(&self) -> f64 {
        self.temperature.value
    }

    /// Expansion attempts so far (X).
    pub fn expansions(&self) -> u64 {
        self.expansions
    }

    /// True once the goal is in the tree.
    pub fn is_solved(&self) -> bool {
        self.goal_node.is_some()
    }

    /// The path from start to goal, once solved.
    pub fn path(&self) -> Option<Vec<S::State>> {
        self.goal_node
            .map(|g| self.tree.path_to(g).into_iter().cloned().collect())
    }

    fn transition(&mut self, c_i: f64, c_j: f64) -> Transition {
        let range = self.tree.cost_range();
        self.temperature.test(
            c_i,
            c_j,
            self.params.max_cost,
            range,
            self.params.transition,
            &mut self.rng,
        )
    }

    /// One iteration of Algorithm 1.
    pub fn step(&mut self) -> Expansion {
        if self.goal_node.is_some() {
            return Expansion::AlreadySolved;
        }
        self.expansions += 1;
        let p = self.params;
        let q_rand = if self.rng.random_range(0.0..1.0) < p.goal_bias {
            self.goal.clone()
        } else {
            self.space.sample(&mut self.rng)
        };
        self.space.embed(&q_rand, &mut self.scratch);
        let (near, _) = self.tree.nearest(&self.scratch);
        let near_state = self.tree.node(near).state.clone();
        let near_cost = self.tree.node(near).cost;
        let d = self.space.distance(&near_state, &q_rand);
        let trrt = p.algorithm == Algorithm::Trrt;
        if trrt
            && !refinement_control(
                d,
                p.step,
                self.tree.refinement_nodes(),
                self.tree.len(),
                p.refinement_ratio,
            )
        {
            return Expansion::RefinementRejected;
        }
        if d <= 1e-12 {
            return Expansion::Invalid;
        }
        let q_new = if d <= p.step {
            q_rand
        } else {
            self.space.interpolate(&near_state, &q_rand, p.step / d)
        };
        let Some(c_new) = self.space.cost(&q_new) else {
            return Expansion::Invalid;
        };
        if !self
            .space
            .edge_valid(&near_state, &q_new, p.edge_resolution)
        {
            return Expansion::Invalid;
        }
        let transition = if trrt {
            let t = self.transition(near_cost, c_new);
            if !t.accepted() {
                return Expansion::TransitionRejected(t);
            }
            Some(t)
        } else {
            None
        };
        let d_new = self.space.distance(&near_state, &q_new);
        self.space.embed(&q_new, &mut self.scratch);
        let goal_distance = self.space.distance(&q_new, &self.goal);
        let node = self
            .tree
            .push(q_new, near, c_new, &self.scratch, d_new < p.step);
        let solved = goal_distance <= p.step && self.try_goal(node, c_new);
        Expansion::Added {
            node,
            parent: near,
            transition,
            solved,
        }
    }

    /// Tries the edge from `node` to the goal; on success the goal joins the tree.
    fn try_goal(&mut self, node: u32, c_node: f64) -> bool {
        let from = self.tree.node(node).state.clone();
        let goal_distance = self.space.distance(&from, &self.goal);
        if goal_distance > 1e-12
            && !self
                .space
                .edge_valid(&from, &self.goal, self.params.edge_resolution)
        {
            return false;
        }
        if self.params.algorithm == Algorithm::Trrt
            && !self.transition(c_node, self.goal_cost).accepted()
        {
            return false;
        }
        self.space.embed(&self.goal, &mut self.scratch);
        let goal = self.goal.clone();
        let refinement = goal_distance < self.params.step;
        self.goal_node =
            Some(
                self.tree
                    .push(goal, node, self.goal_cost, &self.scratch, refinement),
            );
        true
    }
}
