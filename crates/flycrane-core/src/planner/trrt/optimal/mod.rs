//! The optimal planners (docs/design.md §Optimal planners): RRT* (Karaman and
//! Frazzoli, 2011), T-RRT* and AT-RRT (Devaurs, Siméon and Cortés, 2016), minimising the path
//! cost of [`crate::planner::path_cost`].
//!
//! An iteration samples (the goal with probability `goal_bias` until the goal is in the
//! tree), extends the nearest node by at most δ exactly as RRT does (T-RRT*: with the
//! transition test as a filter on the new node, without refinement control), then
//! - **choose-parent**: of the new node's k nearest nodes, the one through which it is
//!   cheapest to reach becomes its parent (edges checked at the edge resolution);
//! - **rewire**: each of those neighbours that is cheaper to reach through the new node is
//!   moved under it, its subtree's costs updated at once;
//! - the goal: once within δ of a new node it is connected as in one-tree RRT (through the
//!   transition test for T-RRT*) and becomes a node like any other, rewired in its turn;
//!   while a new node lies within δ of it the goal is one of its rewiring neighbours.
//!
//! k = ⌈rewire_factor · e · (1 + 1/d) · ln N⌉ (OMPL's k-nearest RRT*, d the space's
//! dimension, N the tree's size). AT-RRT runs T-RRT (`super::one_tree` or `super::two_trees`)
//! until its first path, then these iterations without the transition test. T-RRT* with two
//! trees (its default) grows them as the bidirectional T-RRT does until they meet, every new
//! node choosing its parent and rewiring in its own tree (`TreePlanner::improve`; the goal
//! tree by cost to go), then these iterations. Every planner here keeps each start-tree
//! node's cost-to-come ([`CostToCome`]), so the best path's cost is the goal node's, exact
//! after every rewire.

mod costs;
mod interleaved;
mod rewire;

pub(crate) use costs::CostToCome;
pub(crate) use interleaved::Interleaved;

use super::extend::Extend;
use super::{Expansion, Improvement, Rewired, Solution, TreePlanner};
use crate::planner::path_cost::{edge_cost, edge_cost_bound, edge_cost_within, path_cost};
use crate::planner::space::Space;
use crate::planner::trace::{OptimalTrace, Target};
use rand::RngExt;

/// How far past an edge's exact budget [`TreePlanner::edge_within`] still costs it, relative to
/// the costs compared: far above the rounding of a sum of a few hundred rises.
const BUDGET_SLACK: f64 = 1e-9;

/// The first path a planner found, as it was then.
#[derive(Clone, Debug, PartialEq)]
pub struct FirstSolution<St> {
    /// When, how far along and at what cost.
    pub at: Improvement,
    /// The path, start to goal.
    pub path: Vec<St>,
}

impl<S: Space> TreePlanner<S> {
    /// Whether this iteration chooses parents and rewires.
    pub(super) fn rewiring(&self) -> bool {
        self.algorithm.rewires(self.solution.is_some())
    }

    /// Checks the edge from `a` (cost `c_a`) to `b`: its cost where cost-to-come is kept,
    /// otherwise 0 (RRT and T-RRT check validity only, as before); `None` where invalid.
    pub(super) fn edge(&self, a: &S::State, c_a: f64, b: &S::State) -> Option<f64> {
        let p = &self.params;
        if !self.costs.is_empty() {
            edge_cost(&self.space, a, c_a, b, p.edge_resolution, p.length_weight)
        } else {
            self.space
                .edge_valid(a, b, p.edge_resolution)
                .then_some(0.0)
        }
    }

    /// The cost of the edge from `a` (cost `c_a`, cost-to-come `g`) to `b` where reaching
    /// `b` by it may cost less than `limit`; `None` where it is invalid or proved not to
    /// ([`edge_cost_within`], with a budget wider than rounding, so that the caller's own
    /// `g + e < limit` decides as if every edge were costed in full).
    pub(super) fn edge_within(
        &self,
        a: &S::State,
        c_a: f64,
        b: &S::State,
        (g, limit): (f64, f64),
    ) -> Option<f64> {
        let p = &self.params;
        let budget = limit - g + BUDGET_SLACK * limit.abs().max(g.abs());
        edge_cost_within(
            &self.space,
            a,
            c_a,
            b,
            p.edge_resolution,
            p.length_weight,
            budget,
        )
    }

    /// Keeps cost-to-come for a node just added to tree `t` under `parent` by an edge of
    /// cost `edge`, where the tree keeps it (the start tree of every optimal planner; the
    /// goal tree of T-RRT* with two trees, as cost to go; AT-RRT's goal tree's part of a
    /// path joins the start tree when it switches).
    pub(super) fn track(&mut self, t: usize, node: u32, parent: u32, edge: f64) {
        if let Some(costs) = self.costs.get_mut(t) {
            costs.push(node, parent, edge);
        }
    }

    /// Whether tree `t` keeps its nodes' costs from its root.
    pub(super) fn keeps_costs(&self, t: usize) -> bool {
        t < self.costs.len()
    }

    /// Choose-parent and rewiring around node `n` of tree `t`, just added by extending
    /// `near` (T-RRT* with two trees, before they meet); returns its parent. With `traced`
    /// the step's trace records them.
    pub(super) fn improve(&mut self, t: usize, n: u32, near: u32, traced: bool) -> u32 {
        let parent = self.choose_parent_traced(t, n, near, traced);
        self.rewire(t, n, traced);
        parent
    }

    /// [`Self::choose_parent`] for node `n` of tree `t`, extended from `near`: the node's
    /// record takes the parent chosen and, with `traced` while tracing, the step's trace
    /// what choose-parent did.
    fn choose_parent_traced(&mut self, t: usize, n: u32, near: u32, traced: bool) -> u32 {
        let g = |planner: &Self| planner.tree_cost(t, n).unwrap_or(f64::NAN);
        let g_via_near = g(self);
        let parent = self.choose_parent(t, n);
        if self.tracing && traced {
            self.recording.optimal = Some(OptimalTrace {
                neighbours: self.neighbours.len(),
                chosen: (parent != near).then_some(parent),
                g: (g_via_near, g(self)),
                rewired: Vec::new(),
            });
        }
        parent
    }

    /// One optimal iteration (RRT*'s, T-RRT*'s, AT-RRT's once it has a path).
    pub(super) fn step_optimal(&mut self) -> Expansion {
        let aim_at_goal = self.rng.random_range(0.0..1.0) < self.params.goal_bias;
        let (target, q_rand, near) = if aim_at_goal && self.solution.is_none() {
            let goal = self.goal.clone();
            let near = self.nearest(0, &goal);
            (Target::Goal, goal, near)
        } else {
            self.target_in_domain(0)
        };
        self.record_target(target, &q_rand);
        let node = match self.extend(0, near, &q_rand, None, true) {
            Extend::Added { node } => node,
            Extend::Failed { why, .. } => return self.failed(0, near, why),
            Extend::Reaches => return Expansion::Invalid,
        };
        let parent = self.choose_parent_traced(0, node, near, true);
        let neighbours = std::mem::take(&mut self.neighbours);
        let solved = self.connect_goal(node);
        self.neighbours = neighbours;
        self.rewire(0, node, true);
        Expansion::Added {
            tree: 0,
            node,
            parent,
            solved,
        }
    }

    /// Connects the goal to `node` where it is within δ and not yet in the tree; true when
    /// this completed the first path.
    fn connect_goal(&mut self, node: u32) -> bool {
        if self.solution.is_some() {
            return false;
        }
        if self
            .space
            .distance(&self.trees[0].node(node).state, &self.goal)
            > self.params.step
        {
            return false;
        }
        let c = self.trees[0].node(node).cost;
        if !self.try_goal(node, c) {
            return false;
        }
        if let Some(Solution::Goal(g)) = self.solution
            && g != node
        {
            self.choose_parent(0, g);
        }
        true
    }

    /// AT-RRT's switch after two-tree T-RRT: the goal tree's part of the first path (from
    /// the node the trees joined at to the goal) joins the start tree as a chain, so that the
    /// path is the start tree's path to the goal's node, with exact costs-to-come; the rest
    /// of the goal tree stays as it is, no longer grown.
    pub(super) fn adopt_joined_path(&mut self) {
        let Some(Solution::Joined { start, goal }) = self.solution else {
            return;
        };
        // From the join node to the goal (the goal tree's root), with each node's cost.
        let tree = &self.trees[1];
        let mut chain = Vec::new();
        let mut at = Some(goal);
        while let Some(k) = at {
            chain.push((tree.node(k).state.clone(), tree.node(k).cost));
            at = tree.node(k).parent;
        }
        let mut parent = start;
        for (state, cost) in chain {
            let from = self.trees[0].node(parent);
            let (p, w) = (&self.params, self.params.length_weight);
            let d = self.space.distance(&from.state, &state);
            // The edge was checked from the goal's side; a rounding that fails it this way
            // round is charged its lower bound.
            let edge = edge_cost(
                &self.space,
                &from.state,
                from.cost,
                &state,
                p.edge_resolution,
                w,
            )
            .unwrap_or_else(|| edge_cost_bound(from.cost, cost, d, w));
            parent = self.push_chain(state, (parent, d), cost, edge);
        }
        self.solution = Some(Solution::Goal(parent));
    }

    /// Adds `state` (cost `cost`) to the start tree under `parent`, `d` away, by an edge of
    /// cost `edge` (a chain joining the tree: AT-RRT's switch, a graft); returns its node.
    pub(super) fn push_chain(
        &mut self,
        state: S::State,
        (parent, d): (u32, f64),
        cost: f64,
        edge: f64,
    ) -> u32 {
        let node = self.push_node(0, state, (parent, d), cost);
        self.track(0, node, parent, edge);
        node
    }

    /// Records the best path's cost where it fell (and the first path).
    pub(super) fn note_best(&mut self) {
        let cost = match (self.costs.first(), self.solution) {
            (Some(costs), Some(Solution::Goal(g))) => Some(costs.g(g)),
            _ if self.best.is_none() => self.path().and_then(|path| {
                let p = &self.params;
                path_cost(&self.space, &path, p.edge_resolution, p.length_weight)
            }),
            _ => None,
        };
        let Some(cost) = cost else { return };
        if self.best.is_some_and(|b| cost >= b) {
            return;
        }
        self.best = Some(cost);
        let at = self
            .progress
            .record(self.counters.expansions, self.nodes(), cost);
        if self.first.is_none() {
            let path = self.path().unwrap_or_default();
            self.first = Some(FirstSolution { at, path });
        }
    }

    /// The best path's cost so far (docs/design.md §Path cost); `None` before a path.
    pub fn best_cost(&self) -> Option<f64> {
        self.best
    }

    /// Each fall of the best path's cost, the first path's included.
    pub fn progress(&self) -> &[Improvement] {
        self.progress.falls()
    }

    /// The first path, as found.
    pub fn first_solution(&self) -> Option<&FirstSolution<S::State>> {
        self.first.as_ref()
    }

    /// The nodes the last step moved to a new parent (the optimal planners' rewiring).
    pub fn last_rewired(&self) -> &[Rewired] {
        &self.rewired
    }

    /// Node `i`'s cost-to-come from the start, where the planner keeps it (the optimal
    /// planners).
    pub fn cost_to_come(&self, i: u32) -> Option<f64> {
        self.costs.first().map(|c| c.g(i))
    }

    /// The path cost between node `i` of tree `t` and its tree's root along the tree, in the
    /// path's direction, where the planner keeps it: the cost-to-come in the start tree, the
    /// cost to go to the goal in T-RRT*'s goal tree.
    pub fn tree_cost(&self, t: usize, i: u32) -> Option<f64> {
        self.costs.get(t).map(|c| c.g(i))
    }
}
