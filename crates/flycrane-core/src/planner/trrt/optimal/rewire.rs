//! RRT*'s two steps around a new node (Karaman and Frazzoli, 2011, Algorithm 6):
//! choose-parent, the cheapest of its k nearest nodes to reach it through, and rewire, the
//! neighbours cheaper to reach through it moved under it. Candidates are tried cheapest bound
//! first ([`edge_cost_bound`]), and an edge is checked only while its bound can still win,
//! so most neighbours cost a subtraction, not an edge's configurations.

use super::super::outcome::{PARENTS_CHOSEN, REWIRED};
use super::super::{Rewired, Solution, TreeIndex, TreePlanner};
use crate::planner::path_cost::edge_cost_bound;
use crate::planner::space::Space;
use crate::planner::trace::RewireTrace;

/// Relative margin a rewire must win by: rounding never moves a node (nor makes a cycle).
const MARGIN: f64 = 1e-12;

impl<S: Space> TreePlanner<S> {
    /// How many neighbours a node of a tree of `n` nodes considers:
    /// ⌈rewire_factor · e · (1 + 1/d) · ln n⌉ (OMPL's k-nearest RRT*).
    fn neighbour_count(&self, n: usize) -> usize {
        let d = self.space.dimension().max(1) as f64;
        let k_rrt = self.params.rewire_factor * std::f64::consts::E * (1.0 + 1.0 / d);
        (k_rrt * (n.max(2) as f64).ln()).ceil() as usize
    }

    /// Fills `self.neighbours` with node `n`'s k nearest other nodes of tree `t` (and, in the
    /// start tree, where `n` lies within δ of the goal's node, the goal's).
    fn find_neighbours(&mut self, t: TreeIndex, n: u32) {
        let tree = &self.trees[t];
        let k = self.neighbour_count(tree.len());
        self.scratch.copy_from_slice(tree.embedding(n));
        tree.k_nearest(&self.scratch, k + 1, &mut self.neighbours);
        self.neighbours.retain(|&(_, m)| m != n);
        self.neighbours.truncate(k);
        if t == 0
            && let Some(Solution::Goal(g)) = self.solution
            && g != n
            && !self.neighbours.iter().any(|&(_, m)| m == g)
        {
            let d = self.space.distance(&tree.node(n).state, &self.goal);
            if d <= self.params.step {
                self.neighbours.push((d * d, g));
            }
        }
    }

    /// A lower bound of the cost of tree `t`'s edge from `parent` to `child`, `d` long: in
    /// the start tree the path runs from parent to child, in the goal tree from child to
    /// parent (toward the goal, whose tree keeps each node's cost to go).
    fn tree_edge_bound(&self, t: TreeIndex, parent: u32, child: u32, d: f64) -> f64 {
        let (c_p, c_c) = (
            self.trees[t].node(parent).cost,
            self.trees[t].node(child).cost,
        );
        let w = self.params.length_weight;
        if t == 0 {
            edge_cost_bound(c_p, c_c, d, w)
        } else {
            edge_cost_bound(c_c, c_p, d, w)
        }
    }

    /// The cost of tree `t`'s edge from `parent` to `child`, in the path's direction (see
    /// [`Self::tree_edge_bound`]), where the child reached by it may cost less than `limit`
    /// (`g` the parent's cost from its root).
    fn tree_edge(&self, t: TreeIndex, parent: u32, child: u32, g: f64, limit: f64) -> Option<f64> {
        let (p, c) = (self.trees[t].node(parent), self.trees[t].node(child));
        if t == 0 {
            self.edge_within(&p.state, p.cost, &c.state, (g, limit))
        } else {
            self.edge_within(&c.state, c.cost, &p.state, (g, limit))
        }
    }

    /// Gives node `n` of tree `t` (just added, a leaf) the neighbour through which it is
    /// cheapest to reach as its parent; returns its parent. Leaves `self.neighbours` for
    /// [`Self::rewire`].
    pub(super) fn choose_parent(&mut self, t: TreeIndex, n: u32) -> u32 {
        self.find_neighbours(t, n);
        let Some(costs) = self.costs.get(t) else {
            return 0;
        };
        let Some(parent) = self.trees[t].node(n).parent else {
            return 0;
        };
        let mut best = costs.g(n);
        let mut candidates: Vec<(f64, u32)> = self
            .neighbours
            .iter()
            .filter(|&&(_, m)| m != parent)
            .map(|&(d2, m)| (costs.g(m) + self.tree_edge_bound(t, m, n, d2.sqrt()), m))
            .collect();
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut choice = None;
        for (bound, m) in candidates {
            let limit = best * (1.0 - MARGIN);
            if bound >= limit {
                break;
            }
            if let Some(e) = self.tree_edge(t, m, n, costs.g(m), limit)
                && costs.g(m) + e < limit
            {
                best = costs.g(m) + e;
                choice = Some((m, e));
            }
        }
        let Some((m, e)) = choice else { return parent };
        self.trees[t].set_parent(n, m);
        if let Some(costs) = self.costs.get_mut(t) {
            costs.reparent(n, parent, m, e);
        }
        self.counters[PARENTS_CHOSEN] += 1;
        m
    }

    /// Moves under node `n` of tree `t` each of its neighbours (from [`Self::choose_parent`])
    /// that is cheaper to reach through it; with `traced` while tracing, the step's trace
    /// records each move.
    pub(super) fn rewire(&mut self, t: TreeIndex, n: u32, traced: bool) {
        let neighbours = std::mem::take(&mut self.neighbours);
        let own_parent = self.trees[t].node(n).parent;
        for &(d2, m) in &neighbours {
            let Some(costs) = self.costs.get(t) else {
                break;
            };
            let Some(old) = self.trees[t].node(m).parent else {
                continue;
            };
            if Some(m) == own_parent || old == n {
                continue;
            }
            let (g_n, g_m) = (costs.g(n), costs.g(m));
            let limit = g_m * (1.0 - MARGIN);
            if g_n + self.tree_edge_bound(t, n, m, d2.sqrt()) >= limit {
                continue;
            }
            let Some(e) = self.tree_edge(t, n, m, g_n, limit) else {
                continue;
            };
            if g_n + e >= limit {
                continue;
            }
            self.trees[t].set_parent(m, n);
            if let Some(costs) = self.costs.get_mut(t) {
                costs.reparent(m, old, n, e);
            }
            self.counters[REWIRED] += 1;
            if let Some(trace) = self
                .recording
                .optimal
                .as_mut()
                .filter(|_| self.tracing && traced)
            {
                trace.rewired.push(RewireTrace {
                    node: m,
                    old_parent: old,
                    g: (g_m, g_n + e),
                });
            }
            self.rewired.push(Rewired {
                tree: t,
                node: m,
                old_parent: old,
                new_parent: n,
            });
        }
        self.neighbours = neighbours;
    }
}
