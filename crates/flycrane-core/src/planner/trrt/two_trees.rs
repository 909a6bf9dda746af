//! One iteration with two trees (the bidirectional T-RRT of Devaurs, Siméon and Cortés, 2013;
//! RRT-Connect's extend–connect scheme for RRT): extend one tree toward a sample or the other
//! tree's root, then greedily connect the other tree to the new node. T-RRT* chooses each
//! new node's parent and rewires around it in its own tree (the goal tree by cost to go).

use super::extend::Extend;
use super::{Expansion, Solution, TreeIndex, TreePlanner};
use crate::planner::space::Space;
use crate::planner::trace::Target;
use rand::RngExt;

impl<S: Space> TreePlanner<S> {
    pub(super) fn step_bidirectional(&mut self) -> Expansion {
        // Odd iterations grow the start tree, even ones the goal tree.
        let a = ((self.counters.expansions + 1) % 2) as TreeIndex;
        let b = 1 - a;
        // The first iteration, and then a `goal_bias` share, aim at the other tree's root.
        let aim_at_root = self.counters.expansions == 1
            || self.rng.random_range(0.0..1.0) < self.params.goal_bias;
        let (target, q_rand, near) = if aim_at_root {
            let root = self.trees[b].node(0).state.clone();
            let near = self.nearest(a, &root);
            (Target::OtherRoot, root, near)
        } else {
            self.target_in_domain(a)
        };
        self.record_target(target, &q_rand);
        let node = match self.extend(a, near, &q_rand, None, true) {
            Extend::Added { node, .. } => node,
            Extend::Failed { why, .. } => return self.failed(a, near, why),
            Extend::Reaches => return Expansion::Invalid,
        };
        let parent = if self.rewiring() {
            self.improve(a, node, near, true)
        } else {
            near
        };
        let solved = self.connect(b, a, node);
        Expansion::Added {
            tree: a,
            node,
            parent,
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
                Extend::Added { node, .. } => {
                    if self.rewiring() {
                        self.improve(b, node, near, false);
                    }
                    near = node;
                }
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
