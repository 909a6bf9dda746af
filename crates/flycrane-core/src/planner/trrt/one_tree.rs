//! One iteration with one tree (Algorithm 1 as printed): sample (the goal with probability
//! `goal_bias`), extend toward it, and after each new node within δ of the goal try the edge
//! to the goal (for T-RRT through the transition test).

use super::extend::Extend;
use super::{Expansion, Solution, TreePlanner};
use crate::planner::space::Space;
use crate::planner::trace::{GoalTrace, Target};
use rand::RngExt;

impl<S: Space> TreePlanner<S> {
    pub(super) fn step_single(&mut self) -> Expansion {
        let (target, q_rand, near) = if self.rng.random_range(0.0..1.0) < self.params.goal_bias {
            let goal = self.goal.clone();
            let near = self.nearest(0, &goal);
            (Target::Goal, goal, near)
        } else {
            self.target_in_domain(0)
        };
        self.record_target(target, &q_rand);
        let node = match self.extend(0, near, &q_rand, None, true) {
            Extend::Added { node, .. } => node,
            Extend::Failed { why, .. } => return self.failed(0, near, why),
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
            solved,
        }
    }

    /// Tries the edge from `node` to the goal (one tree); on success the goal joins the tree.
    pub(super) fn try_goal(&mut self, node: u32, c_node: f64) -> bool {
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
        let goal = self.goal.clone();
        let Some(edge_cost) = self.edge(from, c_node, &goal) else {
            trace.edge_valid = false;
            return false;
        };
        if self.algorithm.tests_transitions(self.solution.is_some()) {
            let tested = self.transition(0, c_node, self.goal_cost);
            trace.transition = Some(tested);
            if !tested.verdict.accepted() {
                return false;
            }
        }
        let g = self.push_node(0, goal, (node, goal_distance), self.goal_cost);
        self.track(0, g, node, edge_cost);
        self.solution = Some(Solution::Goal(g));
        true
    }
}
