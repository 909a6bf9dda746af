//! RRT and T-RRT (Algorithm 1), one expansion at a time, with one tree (the paper's) or two.
//!
//! Each [`Planner::step`] is one iteration of the main loop (one expansion attempt, X).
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

use super::nearest::NearestStrategy;
use super::refinement_control::refinement_control;
use super::space::Space;
use super::trace::{
    ConnectTrace, ExtendOutcome, ExtendTrace, GoalTrace, RefinementTrace, StepTrace, Target,
    TransitionTrace,
};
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
    /// The parameter table's defaults ([`super::parameters::PARAMETERS`]).
    fn default() -> Self {
        super::parameters::Settings::default().params
    }
}

impl Params {
    /// T-RRT with deterministic transitions and the default nearest-neighbour search, every
    /// field of the parameter table zero (the table's defaults fill them in).
    pub(super) fn untabled() -> Self {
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
        let mut s = super::parameters::Settings::default();
        s.apply_paper();
        Self {
            algorithm,
            ..s.params
        }
    }
}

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

/// How a completed search ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Solution {
    /// One tree: the goal's node in it.
    Goal(u32),
    /// Two trees: a start-tree node and a goal-tree node joined by a valid edge.
    Joined { start: u32, goal: u32 },
}

/// Why an extension added nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Failure {
    /// Refinement control refused it.
    Refinement(RefinementTrace),
    /// The target is the nearest node.
    NoProgress,
    /// q_new is invalid.
    InvalidState,
    /// q_new is valid, its edge is not.
    InvalidEdge,
    /// The transition test refused q_new.
    Transition(TransitionTrace),
}

impl Failure {
    fn expansion(self) -> Expansion {
        match self {
            Failure::Refinement(_) => Expansion::RefinementRejected,
            Failure::NoProgress | Failure::InvalidState | Failure::InvalidEdge => {
                Expansion::Invalid
            }
            Failure::Transition(t) => Expansion::TransitionRejected(t.verdict),
        }
    }
}

/// The outcome of one extension toward a target.
enum Extend<St> {
    /// A node was added.
    Added { node: u32 },
    /// The target is within δ of the nearest node and the edge to it passes: nothing added.
    Reaches,
    /// Nothing added; q_new and its cost where extend made one.
    Failed {
        why: Failure,
        q_new: Option<St>,
        c_new: Option<f64>,
    },
}

/// What a traced iteration has recorded so far (see [`super::trace`]).
struct Recording<St> {
    target: Target,
    q_rand: Option<St>,
    extends: Vec<ExtendTrace<St>>,
    goal: Option<GoalTrace>,
}

impl<St> Default for Recording<St> {
    fn default() -> Self {
        Self {
            target: Target::Sample,
            q_rand: None,
            extends: Vec::new(),
            goal: None,
        }
    }
}

/// A running RRT or T-RRT.
pub struct Planner<S: Space> {
    space: S,
    params: Params,
    trees: Vec<Tree<S::State>>,
    temperatures: Vec<Temperature>,
    goal: S::State,
    goal_cost: f64,
    rng: ChaCha8Rng,
    counters: Counters,
    solution: Option<Solution>,
    added: Vec<Added>,
    scratch: Vec<f64>,
    tracing: bool,
    recording: Recording<S::State>,
    last_transition: Option<TransitionTrace>,
    trace: Option<StepTrace<S::State>>,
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
            params,
            temperatures: vec![temperature; trees.len()],
            trees,
            goal,
            goal_cost,
            rng: ChaCha8Rng::seed_from_u64(seed),
            counters: Counters::default(),
            solution: None,
            added: Vec::new(),
            scratch,
            tracing: false,
            recording: Recording::default(),
            last_transition: None,
            trace: None,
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

    /// Changes parameters between steps (T_rate, ρ, δ, c_max, goal bias, resolution, the
    /// transition mode); the temperatures keep their values. The algorithm, the number of
    /// trees, T_init and the nearest-neighbour strategy are fixed when the planner is made.
    pub fn set_params(&mut self, params: Params) {
        let fixed = self.params;
        self.params = Params {
            algorithm: fixed.algorithm,
            bidirectional: fixed.bidirectional,
            initial_temperature: fixed.initial_temperature,
            nearest: fixed.nearest,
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

    /// The nodes added by the last step, in order (with one tree, the goal's node too).
    pub fn last_added(&self) -> &[Added] {
        &self.added
    }

    /// Switches step tracing on or off (off when made). While on, each [`Planner::step`]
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

    /// The transition test for tree `t`, moving from cost `c_i` to `c_j` along the path; also
    /// kept as the last transition (for tracing).
    fn transition(&mut self, t: TreeIndex, c_i: f64, c_j: f64) -> TransitionTrace {
        let range = self.trees[t].cost_range();
        let temperature_before = self.temperatures[t].value;
        let (verdict, threshold) = self.temperatures[t].test_with_threshold(
            c_i,
            c_j,
            self.params.max_cost,
            range,
            self.params.transition,
            &mut self.rng,
        );
        let tested = TransitionTrace {
            verdict,
            c_i,
            c_j,
            c_max: self.params.max_cost,
            cost_range: range,
            mode: self.params.transition,
            threshold,
            temperature_before,
            temperature_after: self.temperatures[t].value,
        };
        self.last_transition = Some(tested);
        let c = &mut self.counters;
        match verdict {
            Transition::AboveMaxCost => c.above_max_cost += 1,
            Transition::Downhill => c.downhill += 1,
            Transition::UphillAccepted { .. } => c.uphill_accepted += 1,
            Transition::UphillRejected { .. } => c.uphill_rejected += 1,
        }
        tested
    }

    /// Extends tree `t` from node `near` toward `target` by at most δ (Algorithm 1, lines 4–9).
    /// With `refine`, T-RRT's refinement control applies. When `target_cost` is given, the target
    /// is a node of the other tree: within δ it is not added but reported as reached once its
    /// edge and transition test pass. While tracing, the extension is recorded.
    fn extend(
        &mut self,
        t: TreeIndex,
        near: u32,
        target: &S::State,
        target_cost: Option<f64>,
        refine: bool,
    ) -> Extend<S::State> {
        let near_state = self.trees[t].node(near).state.clone();
        let near_cost = self.trees[t].node(near).cost;
        let d = self.space.distance(&near_state, target);
        self.last_transition = None;
        let result = self.extend_from(
            t,
            near,
            &near_state,
            near_cost,
            d,
            target,
            target_cost,
            refine,
        );
        if self.tracing {
            let (q_new, c_new, outcome) = match &result {
                Extend::Added { node } => (
                    Some(self.trees[t].node(*node).state.clone()),
                    Some(self.trees[t].node(*node).cost),
                    ExtendOutcome::Added {
                        node: *node,
                        transition: self.last_transition,
                    },
                ),
                Extend::Reaches => (
                    Some(target.clone()),
                    target_cost,
                    ExtendOutcome::Reached {
                        transition: self.last_transition,
                    },
                ),
                Extend::Failed { why, q_new, c_new } => (
                    q_new.clone(),
                    *c_new,
                    match why {
                        Failure::Refinement(r) => ExtendOutcome::RefinementRejected(*r),
                        Failure::NoProgress => ExtendOutcome::NoProgress,
                        Failure::InvalidState => ExtendOutcome::InvalidConfiguration,
                        Failure::InvalidEdge => ExtendOutcome::InvalidEdge,
                        Failure::Transition(tr) => ExtendOutcome::TransitionRejected(*tr),
                    },
                ),
            };
            self.recording.extends.push(ExtendTrace {
                tree: t,
                near,
                q_near: near_state,
                c_near: near_cost,
                distance: d,
                q_new,
                c_new,
                outcome,
            });
        }
        result
    }

    #[allow(clippy::too_many_arguments)]
    fn extend_from(
        &mut self,
        t: TreeIndex,
        near: u32,
        near_state: &S::State,
        near_cost: f64,
        d: f64,
        target: &S::State,
        target_cost: Option<f64>,
        refine: bool,
    ) -> Extend<S::State> {
        let p = self.params;
        let trrt = p.algorithm == Algorithm::Trrt;
        let tree = &self.trees[t];
        let fail = |why| Extend::Failed {
            why,
            q_new: None,
            c_new: None,
        };
        if refine
            && trrt
            && !refinement_control(
                d,
                p.step,
                tree.refinement_nodes(),
                tree.len(),
                p.refinement_ratio,
            )
        {
            self.counters.refinement_rejected += 1;
            return fail(Failure::Refinement(RefinementTrace {
                distance: d,
                step: p.step,
                refinement_nodes: tree.refinement_nodes(),
                nodes: tree.len(),
                ratio: p.refinement_ratio,
            }));
        }
        if d <= 1e-12 {
            return if target_cost.is_some() {
                Extend::Reaches
            } else {
                fail(Failure::NoProgress)
            };
        }
        let reaches = d <= p.step;
        let (q_new, c_new) = match (reaches, target_cost) {
            (true, Some(c)) => (target.clone(), Some(c)),
            (true, None) => (target.clone(), self.space.cost(target)),
            (false, _) => {
                let q = self.space.interpolate(near_state, target, p.step / d);
                let c = self.space.cost(&q);
                (q, c)
            }
        };
        let Some(c_new) = c_new else {
            self.counters.invalid += 1;
            return Extend::Failed {
                why: Failure::InvalidState,
                q_new: Some(q_new),
                c_new: None,
            };
        };
        if !self.space.edge_valid(near_state, &q_new, p.edge_resolution) {
            self.counters.invalid += 1;
            return Extend::Failed {
                why: Failure::InvalidEdge,
                q_new: Some(q_new),
                c_new: Some(c_new),
            };
        }
        let transition = if trrt {
            let tested = self.transition(t, near_cost, c_new);
            let verdict = tested.verdict;
            if !verdict.accepted() {
                return Extend::Failed {
                    why: Failure::Transition(tested),
                    q_new: Some(q_new),
                    c_new: Some(c_new),
                };
            }
            Some(verdict)
        } else {
            None
        };
        if reaches && target_cost.is_some() {
            return Extend::Reaches;
        }
        let d_new = self.space.distance(near_state, &q_new);
        self.space.embed(&q_new, &mut self.scratch);
        let node = self.trees[t].push(q_new, near, c_new, &self.scratch, d_new < p.step);
        self.counters.added += 1;
        self.added.push(Added {
            tree: t,
            node,
            parent: near,
            cost: c_new,
            transition,
        });
        Extend::Added { node }
    }

    fn nearest(&mut self, t: TreeIndex, q: &S::State) -> u32 {
        self.space.embed(q, &mut self.scratch);
        self.trees[t].nearest(&self.scratch).0
    }

    /// One iteration of the main loop.
    pub fn step(&mut self) -> Expansion {
        self.added.clear();
        if self.solution.is_some() {
            return Expansion::AlreadySolved;
        }
        self.counters.expansions += 1;
        let temperatures_before = self.tracing.then(|| self.temperatures());
        let expansion = if self.params.bidirectional {
            self.step_bidirectional()
        } else {
            self.step_single()
        };
        if let Some(before) = temperatures_before {
            self.trace = self.finish_trace(before, &expansion);
        }
        expansion
    }

    /// Starts recording an iteration toward `q_rand` (while tracing).
    fn record_target(&mut self, target: Target, q_rand: &S::State) {
        if self.tracing {
            self.recording = Recording {
                target,
                q_rand: Some(q_rand.clone()),
                ..Recording::default()
            };
        }
    }

    /// The recorded iteration as a [`StepTrace`].
    fn finish_trace(
        &mut self,
        temperatures_before: Vec<f64>,
        expansion: &Expansion,
    ) -> Option<StepTrace<S::State>> {
        let recording = std::mem::take(&mut self.recording);
        let mut extends = recording.extends.into_iter();
        let extension = extends.next()?;
        let solved = matches!(expansion, Expansion::Added { solved: true, .. });
        let connection = match (self.params.bidirectional, extension.outcome) {
            (true, ExtendOutcome::Added { node, .. }) => Some(ConnectTrace {
                tree: 1 - extension.tree,
                target: node,
                steps: extends.collect(),
                joined: solved,
            }),
            _ => None,
        };
        Some(StepTrace {
            iteration: self.counters.expansions,
            algorithm: self.params.algorithm,
            target: recording.target,
            q_rand: recording.q_rand?,
            extension,
            goal: recording.goal,
            connection,
            temperatures_before,
            temperatures_after: self.temperatures(),
            solved,
        })
    }

    fn step_single(&mut self) -> Expansion {
        let (target, q_rand) = if self.rng.random_range(0.0..1.0) < self.params.goal_bias {
            (Target::Goal, self.goal.clone())
        } else {
            (Target::Sample, self.space.sample(&mut self.rng))
        };
        self.record_target(target, &q_rand);
        let near = self.nearest(0, &q_rand);
        let (node, transition) = match self.extend(0, near, &q_rand, None, true) {
            Extend::Added { node, .. } => (node, self.added.last().and_then(|a| a.transition)),
            Extend::Failed { why, .. } => return why.expansion(),
            Extend::Reaches => return Expansion::Invalid,
        };
        let q_new = self.trees[0].node(node).state.clone();
        let c_new = self.trees[0].node(node).cost;
        let solved = self.space.distance(&q_new, &self.goal) <= self.params.step
            && self.try_goal(node, c_new);
        Expansion::Added {
            tree: 0,
            node,
            parent: near,
            transition,
            solved,
        }
    }

    /// Tries the edge from `node` to the goal (one tree); on success the goal joins the tree.
    fn try_goal(&mut self, node: u32, c_node: f64) -> bool {
        let from = self.trees[0].node(node).state.clone();
        let goal_distance = self.space.distance(&from, &self.goal);
        let mut goal = GoalTrace {
            distance: goal_distance,
            at_goal: goal_distance <= 1e-12,
            edge_valid: true,
            transition: None,
            reached: false,
        };
        let reached = self.goal_edge(node, c_node, &from, goal_distance, &mut goal);
        if self.tracing {
            goal.reached = reached;
            self.recording.goal = Some(goal);
        }
        reached
    }

    fn goal_edge(
        &mut self,
        node: u32,
        c_node: f64,
        from: &S::State,
        goal_distance: f64,
        trace: &mut GoalTrace,
    ) -> bool {
        if trace.at_goal {
            // The new node is the goal itself (a goal-biased sample within δ).
            self.solution = Some(Solution::Goal(node));
            return true;
        }
        if !self
            .space
            .edge_valid(from, &self.goal, self.params.edge_resolution)
        {
            trace.edge_valid = false;
            return false;
        }
        if self.params.algorithm == Algorithm::Trrt {
            let tested = self.transition(0, c_node, self.goal_cost);
            trace.transition = Some(tested);
            if !tested.verdict.accepted() {
                return false;
            }
        }
        self.space.embed(&self.goal, &mut self.scratch);
        let goal = self.goal.clone();
        let refinement = goal_distance < self.params.step;
        let g = self.trees[0].push(goal, node, self.goal_cost, &self.scratch, refinement);
        self.added.push(Added {
            tree: 0,
            node: g,
            parent: node,
            cost: self.goal_cost,
            transition: None,
        });
        self.solution = Some(Solution::Goal(g));
        true
    }

    fn step_bidirectional(&mut self) -> Expansion {
        // Odd iterations grow the start tree, even ones the goal tree.
        let a = ((self.counters.expansions + 1) % 2) as TreeIndex;
        let b = 1 - a;
        // The first iteration, and then a `goal_bias` share, aim at the other tree's root.
        let aim_at_root = self.counters.expansions == 1
            || self.rng.random_range(0.0..1.0) < self.params.goal_bias;
        let (target, q_rand) = if aim_at_root {
            (Target::OtherRoot, self.trees[b].node(0).state.clone())
        } else {
            (Target::Sample, self.space.sample(&mut self.rng))
        };
        self.record_target(target, &q_rand);
        let near = self.nearest(a, &q_rand);
        let node = match self.extend(a, near, &q_rand, None, true) {
            Extend::Added { node, .. } => node,
            Extend::Failed { why, .. } => return why.expansion(),
            Extend::Reaches => return Expansion::Invalid,
        };
        let transition = self.added.last().and_then(|x| x.transition);
        let solved = self.connect(b, a, node);
        Expansion::Added {
            tree: a,
            node,
            parent: near,
            transition,
            solved,
        }
    }

    /// Greedily extends tree `b` toward node `target` of tree `a` until it is reached (the
    /// trees are joined) or an extension fails.
    fn connect(&mut self, b: TreeIndex, a: TreeIndex, target: u32) -> bool {
        let q = self.trees[a].node(target).state.clone();
        let c = self.trees[a].node(target).cost;
        let mut near = self.nearest(b, &q);
        loop {
            match self.extend(b, near, &q, Some(c), false) {
                Extend::Added { node, .. } => near = node,
                Extend::Reaches => {
                    let (start, goal) = if b == 0 {
                        (near, target)
                    } else {
                        (target, near)
                    };
                    self.solution = Some(Solution::Joined { start, goal });
                    return true;
                }
                Extend::Failed { .. } => return false,
            }
        }
    }
}
