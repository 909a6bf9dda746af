//! RRT and T-RRT (Algorithm 1), one expansion at a time, with one tree (the paper's) or two,
//! and the optimal planners RRT*, T-RRT* and AT-RRT (`optimal`), which improve one tree once
//! they have a path.
//!
//! Each [`TreePlanner::step`] is one iteration of the main loop (one expansion attempt, X).
//!
//! **One tree** (`bidirectional = false`, Algorithm 1 as printed): sample (the goal with
//! probability `goal_bias`), find the nearest node, for T-RRT apply refinement control
//! (Algorithm 3), extend by at most δ, check the new configuration and the edge at
//! `edge_resolution`, for T-RRT apply the transition test (Algorithm 2), add the node; after each
//! new node within δ of the goal, try the edge to the goal (for T-RRT through the transition
//! test).
//!
//! **Two trees** (`bidirectional = true`, the bidirectional T-RRT of Devaurs, Siméon and Cortés,
//! 2013): one tree grows from the start and one from the goal, each with its own temperature and
//! cost range. Each iteration extends one tree toward a sample exactly as above, then greedily
//! extends the other tree toward the new node, step by step, until it reaches it (the trees are
//! joined and the search ends) or a step fails. A transition test judges each move in the
//! direction its tree grows (as OMPL's BiTRRT does), so both trees follow the valleys of the
//! cost; judging the goal tree's moves in the path's direction instead sends that tree up every
//! ridge, and its paths measured 10–1000× more mechanical work on `scenes/open.toml`. The first
//! iteration, and a `goal_bias` share of the others, extend toward the other tree's root
//! instead of a sample, so a straight, level connection is found at once where there is one.
//! RRT with two trees is RRT-Connect's extend–connect scheme.
//!
//! Defaults: two trees and T_rate = 1.0; [`Params::paper`] is the paper's planner (one tree,
//! T_rate = 0.1), and the command line's `--paper` selects it.
//!
//! The planner is deterministic for a seed (ChaCha8) and `Send`, so it can run on a worker
//! thread; T_rate, ρ, δ, c_max and the goal bias may be changed between steps.
//!
//! This module owns the [`TreePlanner`]'s state, its making, what it reports and the step that
//! dispatches one iteration; `one_tree` and `two_trees` run an iteration, `extend` extends a
//! tree by one step, `recording` traces an iteration, `params` holds the parameters and
//! `outcome` the types a step reports.

mod as_planner;
mod dynamic_domain;
mod extend;
mod one_tree;
mod optimal;
mod outcome;
mod params;
mod recording;
mod two_trees;

pub use crate::planner::counters::Counters;
pub use crate::planner::growth::Added;
pub use crate::planner::progress::Improvement;
pub use optimal::FirstSolution;
pub use outcome::{COUNTER_NAMES, Expansion, Rewired, StartError, TreeIndex};
pub use params::{Algorithm, PAPER_TEMPERATURE_RATE, Params};

use super::space::Space;
use super::trace::{StepTrace, Target, TransitionTrace};
use super::transition_test::Temperature;
use super::tree::Tree;
use crate::planner::progress::Progress;
use optimal::{CostToCome, Interleaved};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use recording::Recording;

/// How a completed search ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Solution {
    /// One tree: the goal's node in it.
    Goal(u32),
    /// Two trees: a start-tree node and a goal-tree node joined by a valid edge.
    Joined { start: u32, goal: u32 },
}

/// A running RRT, T-RRT, RRT*, T-RRT* or AT-RRT: the built-in planners are this one type, which
/// the tools run as a [`Planner`](crate::planner::Planner).
pub struct TreePlanner<S: Space> {
    space: S,
    /// Which built-in planner it runs (fixed when made).
    algorithm: Algorithm,
    params: Params,
    trees: Vec<Tree<S::State>>,
    /// Per tree, the nodes whose distance to their parent is below δ (refinement control's
    /// count, Algorithm 3).
    refinement_nodes: Vec<usize>,
    temperatures: Vec<Temperature>,
    goal: S::State,
    goal_cost: f64,
    rng: ChaCha8Rng,
    counters: Counters,
    solution: Option<Solution>,
    scratch: Vec<f64>,
    tracing: bool,
    recording: Recording<S::State>,
    last_transition: Option<TransitionTrace>,
    trace: Option<StepTrace<S::State>>,
    /// Cost-to-come of the start tree's nodes, for the optimal planners (and cost to go of
    /// the goal tree's, for T-RRT* with two trees), by tree; empty for RRT and T-RRT.
    costs: Vec<CostToCome>,
    rewired: Vec<Rewired>,
    neighbours: Vec<(f64, u32)>,
    best: Option<f64>,
    progress: Progress,
    first: Option<FirstSolution<S::State>>,
    /// The anytime planners' path optimisation, once they have a path.
    interleaved: Interleaved<S::State>,
    /// The passages the space's guide found ([`crate::planner::narrow_passage`]).
    passages: Vec<S::State>,
    /// Per tree, the domain radius of each boundary node (∞ beyond the end: dynamic domain).
    domains: Vec<Vec<f64>>,
}

impl<S: Space> TreePlanner<S> {
    /// `algorithm` from `start` to `goal` with `params`, seeded.
    pub fn new(
        space: S,
        start: S::State,
        goal: S::State,
        (algorithm, params): (Algorithm, Params),
        seed: u64,
    ) -> Result<Self, StartError> {
        let params = algorithm.effective(params);
        let start_cost = space.cost(&start).ok_or(StartError::InvalidStart)?;
        let goal_cost = space.cost(&goal).ok_or(StartError::InvalidGoal)?;
        let mut scratch = vec![0.0; space.embedding_dim()];
        space.embed(&start, &mut scratch);
        let mut trees = vec![Tree::with_strategy(
            start,
            start_cost,
            &scratch,
            params.nearest,
        )];
        if params.bidirectional {
            space.embed(&goal, &mut scratch);
            trees.push(Tree::with_strategy(
                goal.clone(),
                goal_cost,
                &scratch,
                params.nearest,
            ));
        }
        let temperature = Temperature {
            value: params.initial_temperature,
            rate: params.temperature_rate,
        };
        Ok(Self {
            space,
            algorithm,
            params,
            temperatures: vec![temperature; trees.len()],
            refinement_nodes: vec![0; trees.len()],
            trees,
            goal,
            goal_cost,
            rng: ChaCha8Rng::seed_from_u64(seed),
            counters: Counters::named(COUNTER_NAMES),
            solution: None,
            scratch,
            tracing: false,
            recording: Recording::default(),
            last_transition: None,
            trace: None,
            costs: Self::cost_trees(algorithm, &params),
            rewired: Vec::new(),
            neighbours: Vec::new(),
            best: None,
            progress: Progress::new(),
            first: None,
            interleaved: Interleaved::new(seed),
            passages: Vec::new(),
            domains: vec![Vec::new(); 2],
        })
    }

    /// The trees that keep costs from their roots: the start tree for the anytime planners,
    /// and the goal tree too where T-RRT* grows one (the planners that rewire from the
    /// first iteration).
    fn cost_trees(algorithm: Algorithm, params: &Params) -> Vec<CostToCome> {
        let trees = match (algorithm.is_anytime(), params.bidirectional) {
            (false, _) => 0,
            (true, true) if algorithm.rewires(false) => 2,
            (true, _) => 1,
        };
        vec![CostToCome::new(); trees]
    }

    /// The space.
    pub fn space(&self) -> &S {
        &self.space
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Changes parameters between steps (T_rate, ρ, δ, c_max, goal bias, resolution, the
    /// transition mode); the temperatures keep their values. The algorithm, the number of
    /// trees, T_init and the nearest-neighbour strategy are fixed when the planner is made.
    pub fn set_params(&mut self, params: Params) {
        let fixed = self.params;
        self.params = Params {
            bidirectional: fixed.bidirectional,
            initial_temperature: fixed.initial_temperature,
            nearest: fixed.nearest,
            length_weight: fixed.length_weight,
            ..params
        };
        for t in &mut self.temperatures {
            t.rate = params.temperature_rate;
        }
    }

    /// The start tree.
    pub fn tree(&self) -> &Tree<S::State> {
        &self.trees[0]
    }

    /// The trees: the start tree, then (bidirectional) the goal tree.
    pub fn trees(&self) -> &[Tree<S::State>] {
        &self.trees
    }

    /// Nodes in all trees (N).
    pub fn nodes(&self) -> usize {
        self.trees.iter().map(Tree::len).sum()
    }

    /// The start tree's temperature T.
    pub fn temperature(&self) -> f64 {
        self.temperatures[0].value
    }

    /// Each tree's temperature.
    pub fn temperatures(&self) -> Vec<f64> {
        self.temperatures.iter().map(|t| t.value).collect()
    }

    /// Lowest and highest node cost over all trees.
    pub fn cost_bounds(&self) -> (f64, f64) {
        self.trees.iter().fold((f64::INFINITY, 0.0), |(lo, hi), t| {
            let (a, b) = t.cost_bounds();
            (lo.min(a), hi.max(b))
        })
    }

    /// Expansion attempts so far (X).
    pub fn expansions(&self) -> u64 {
        self.counters.expansions
    }

    /// Everything counted so far.
    pub fn counters(&self) -> &Counters {
        &self.counters
    }

    /// Switches step tracing on or off (off when made). While on, each [`TreePlanner::step`]
    /// records a [`StepTrace`] of what it did; while off nothing is recorded or cloned.
    pub fn set_tracing(&mut self, on: bool) {
        self.tracing = on;
        if !on {
            self.trace = None;
        }
    }

    /// True while step tracing is on.
    pub fn is_tracing(&self) -> bool {
        self.tracing
    }

    /// The trace of the last step that expanded (not one refused as already solved), while
    /// tracing is on.
    pub fn last_trace(&self) -> Option<&StepTrace<S::State>> {
        self.trace.as_ref()
    }

    /// True once the path is complete.
    pub fn is_solved(&self) -> bool {
        self.solution.is_some()
    }

    /// True when stepping on can change nothing: a planner that is not anytime has its
    /// path.
    pub fn is_finished(&self) -> bool {
        self.is_solved() && !self.algorithm.is_anytime()
    }

    /// The path from start to goal, once solved.
    pub fn path(&self) -> Option<Vec<S::State>> {
        Some(match self.solution? {
            Solution::Goal(g) => self.trees[0].path_to(g).into_iter().cloned().collect(),
            Solution::Joined { start, goal } => {
                let mut path: Vec<S::State> =
                    self.trees[0].path_to(start).into_iter().cloned().collect();
                path.extend(self.trees[1].path_to(goal).into_iter().rev().cloned());
                path
            }
        })
    }

    /// A random target (Algorithm 1, line 3): from the narrow-passage mixture until the first
    /// path, uniform after it (improving a path is no search for a passage).
    pub(super) fn random_target(&mut self) -> (Target, S::State) {
        if self.solution.is_none() {
            let sampling = self.params.sampling.on(&self.space);
            sampling.draw(&self.space, &mut self.passages, &mut self.rng)
        } else {
            (Target::Sample, self.space.sample(&mut self.rng))
        }
    }

    /// Tree `t`'s nodes whose distance to their parent is below δ (Algorithm 3's count).
    pub fn refinement_nodes(&self, t: TreeIndex) -> usize {
        self.refinement_nodes[t]
    }

    /// Adds `state` to tree `t` under `parent`, at distance `d` from it, counting it as a
    /// refinement node when `d` is below δ; its embedding is written to the scratch space.
    pub(super) fn push_node(
        &mut self,
        t: TreeIndex,
        state: S::State,
        (parent, d): (u32, f64),
        cost: f64,
    ) -> u32 {
        self.space.embed(&state, &mut self.scratch);
        self.refinement_nodes[t] += usize::from(d < self.params.step);
        self.trees[t].push(state, parent, cost, &self.scratch)
    }

    /// One iteration of the main loop.
    pub fn step(&mut self) -> Expansion {
        self.rewired.clear();
        if self.is_finished() {
            // The tools never step a finished planner; one stepped all the same does nothing.
            return Expansion::Refused("finished");
        }
        self.counters.expansions += 1;
        let temperatures_before = self.tracing.then(|| self.temperatures());
        let expansion = if self.params.bidirectional && self.solution.is_none() {
            self.step_bidirectional()
        } else if self.rewiring() {
            self.step_optimal()
        } else {
            self.step_single()
        };
        if let Some(before) = temperatures_before {
            self.trace = self.finish_trace(before, &expansion);
        }
        if self.solution.is_some() {
            if !self.costs.is_empty() {
                self.adopt_joined_path();
            }
            self.optimise_path();
            self.note_best();
        }
        expansion
    }
}
