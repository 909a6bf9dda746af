//! Path optimisation interleaved with sampling (docs/design.md §Path optimisation,
//! docs/decisions/0009-path-optimisation.md): once an anytime planner has a path, each
//! iteration also spends a share of work (`path_optimisation`, β) on local moves of the best
//! path ([`PathOptimiser`]: cost-aware shortcuts, perturbations, splits), and the optimised
//! path joins the tree as a chain of new nodes from the root, the goal's node moved under
//! its end: the best path is always the tree's, its cost the goal's cost-to-come, exact.
//!
//! The share is counted in configurations checked, not seconds, so a seed gives the same run
//! on any machine: each iteration earns β × the configurations an extension of δ checks,
//! and each move spends those its edges check.

use super::super::outcome::{GRAFTS, PATH_MOVES, PATH_MOVES_KEPT};
use super::super::{Rewired, Solution, TreePlanner};
use crate::planner::path_optimisation::{Moves, PathOptimiser};
use crate::planner::space::{Space, edge_steps};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Iterations at least between two grafts: a graft adds the path's waypoints as nodes.
const GRAFT_PERIOD: u64 = 64;

/// How much cheaper than the tree's best the optimised path must be to join the tree.
const GRAFT_MARGIN: f64 = 1e-9;

/// The optimiser's state in a planner.
#[derive(Clone, Debug)]
pub(crate) struct Interleaved<St> {
    optimiser: Option<PathOptimiser<St>>,
    credit: f64,
    last_graft: u64,
    /// The moves' own random numbers, so that the tree's are drawn as without them.
    rng: ChaCha8Rng,
}

impl<St> Interleaved<St> {
    /// Nothing to optimise yet; the moves seeded from the planner's `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        Self {
            optimiser: None,
            credit: 0.0,
            last_graft: 0,
            rng: ChaCha8Rng::seed_from_u64(seed ^ 0x4f50_5449_4d49_5345),
        }
    }
}

impl<S: Space> TreePlanner<S> {
    fn moves(&self) -> Moves {
        let p = &self.params;
        Moves {
            resolution: p.edge_resolution,
            weight: p.length_weight,
            step: p.step,
        }
    }

    /// This iteration's share of path optimisation, where the planner is anytime, has had
    /// its path in the start tree since an earlier iteration (the first path is noted as
    /// found) and β > 0; then the optimised path joins the tree where it is cheaper and the
    /// last graft is [`GRAFT_PERIOD`] iterations old.
    pub(in crate::planner::trrt) fn optimise_path(&mut self) {
        let beta = self.params.path_optimisation;
        if beta <= 0.0 || !self.algorithm.is_anytime() || self.best.is_none() {
            return;
        }
        let Some(Solution::Goal(goal)) = self.solution else {
            return;
        };
        let Some(best) = self.costs.first().map(|c| c.g(goal)) else {
            return;
        };
        let moves = self.moves();
        let behind = self.interleaved.optimiser.as_ref();
        if behind.is_none_or(|o| best < o.cost()) {
            // The tree found a better path itself (or this is the first): start from it.
            let path = self.path().unwrap_or_default();
            self.interleaved.optimiser = PathOptimiser::new(&self.space, &path, &moves);
        }
        let Interleaved {
            optimiser,
            credit,
            last_graft,
            rng,
        } = &mut self.interleaved;
        let Some(optimiser) = optimiser.as_mut() else {
            return;
        };
        *credit += beta * edge_steps(moves.step, moves.resolution) as f64;
        while *credit > 0.0 {
            let attempt = optimiser.attempt(&self.space, rng, &moves);
            *credit -= attempt.checked.max(1) as f64;
            self.counters[PATH_MOVES] += 1;
            self.counters[PATH_MOVES_KEPT] += u64::from(attempt.improved);
        }
        let due = self.counters.expansions >= *last_graft + GRAFT_PERIOD;
        if due && optimiser.cost() < best * (1.0 - GRAFT_MARGIN) {
            self.graft(goal);
        }
    }

    /// The optimised path joins the start tree: its inner waypoints a chain from the root,
    /// the goal's node (`goal`) moved under the chain's end, its subtree's costs updated.
    fn graft(&mut self, goal: u32) {
        let Some(optimiser) = self.interleaved.optimiser.take() else {
            return;
        };
        let (path, edges) = (optimiser.path(), optimiser.edge_costs());
        let mut parent = 0;
        for k in 1..path.len() - 1 {
            let cost = optimiser.waypoint_costs()[k];
            let d = self.space.distance(&path[k - 1], &path[k]);
            parent = self.push_chain(path[k].clone(), (parent, d), cost, edges[k - 1]);
        }
        if let Some(old) = self.trees[0].node(goal).parent {
            self.trees[0].set_parent(goal, parent);
            if let Some(costs) = self.costs.first_mut() {
                costs.reparent(goal, old, parent, edges[edges.len() - 1]);
            }
            self.rewired.push(Rewired {
                tree: 0,
                node: goal,
                old_parent: old,
                new_parent: parent,
            });
        }
        self.counters[GRAFTS] += 1;
        self.interleaved.last_graft = self.counters.expansions;
        self.interleaved.optimiser = Some(optimiser);
    }
}
