//! RRT*'s two steps around a new node (Karaman and Frazzoli, 2011, Algorithm 6):
//! choose-parent, the cheapest of its k nearest nodes to reach it through, and rewire, the
//! neighbours cheaper to reach through it moved under it. Candidates are tried cheapest bound
//! first ([`edge_cost_bound`]), and an edge is checked only while its bound can still win,
//! so most neighbours cost a subtraction, not an edge's configurations.

use super::super::{Planner, Rewired, Solution};
use crate::planner::path_cost::edge_cost_bound;
use crate::planner::space::Space;
use crate::planner::trace::RewireTrace;

/// Relative margin a rewire must win by: rounding never moves a node (nor makes a cycle).
const MARGIN: f64 = 1e-12;

impl<S: Space> Planner<S> {
    /// How many neighbours a node of a tree of `n` nodes considers:
    /// ⌈rewire_factor · e · (1 + 1/d) · ln n⌉ (OMPL's k-nearest RRT*).
    fn neighbour_count(&self, n: usize) -> usize {
        let d = self.space.dimension().max(1) as f64;
        let k_rrt = self.params.rewire_factor * std::f64::consts::E * (1.0 + 1.0 / d);
        (k_rrt * (n.max(2) as f64).ln()).ceil() as usize
    }

    /// Fills `self.neighbours` with node `n`'s k nearest other nodes (and, where `n` lies
    /// within δ of the goal's node, the goal's).
    fn find_neighbours(&mut self, n: u32) {
        let tree = &self.trees[0];
        let k = self.neighbour_count(tree.len());
        self.scratch.copy_from_slice(tree.embedding(n));
        tree.k_nearest(&self.scratch, k + 1, &mut self.neighbours);
        self.neighbours.retain(|&(_, m)| m != n);
        self.neighbours.truncate(k);
        if let Some(Solution::Goal(g)) = self.solution
            && g != n
            && !self.neighbours.iter().any(|&(_, m)| m == g)
        {
            let d = self.space.distance(&tree.node(n).state, &self.goal);
            if d <= self.params.step {
                self.neighbours.push((d * d, g));
            }
        }
    }

    /// Gives node `n` (just added, a leaf) the neighbour through which it is cheapest to
    /// reach as its parent; returns its parent. Leaves `self.neighbours` for [`Self::rewire`].
    pub(super) fn choose_parent(&mut self, n: u32) -> u32 {
        self.find_neighbours(n);
        let Some(costs) = &self.costs else { return 0 };
        let tree = &self.trees[0];
        let node = tree.node(n);
        let Some(parent) = node.parent else { return 0 };
        let w = self.params.length_weight;
        let mut best = costs.g(n);
        let mut candidates: Vec<(f64, u32)> = self
            .neighbours
            .iter()
            .filter(|&&(_, m)| m != parent)
            .map(|&(d2, m)| {
                let bound = edge_cost_bound(tree.node(m).cost, node.cost, d2.sqrt(), w);
                (costs.g(m) + bound, m)
            })
            .collect();
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut choice = None;
        for (bound, m) in candidates {
            if bound >= best * (1.0 - MARGIN) {
                break;
            }
            let from = tree.node(m);
            if let Some(e) = self.edge(&from.state, from.cost, &node.state)
                && costs.g(m) + e < best * (1.0 - MARGIN)
            {
                best = costs.g(m) + e;
                choice = Some((m, e));
            }
        }
        let Some((m, e)) = choice else { return parent };
        self.trees[0].set_parent(n, m);
        if let Some(costs) = &mut self.costs {
            costs.reparent(n, parent, m, e);
        }
        self.counters.parents_chosen += 1;
        m
    }

    /// Moves under node `n` each of its neighbours (from [`Self::choose_parent`]) that is
    /// cheaper to reach through it.
    pub(super) fn rewire(&mut self, n: u32) {
        let w = self.params.length_weight;
        let neighbours = std::mem::take(&mut self.neighbours);
        let own_parent = self.trees[0].node(n).parent;
        for &(d2, m) in &neighbours {
            let Some(costs) = &self.costs else { break };
            let tree = &self.trees[0];
            let (from, to) = (tree.node(n), tree.node(m));
            let Some(old) = to.parent else { continue };
            if Some(m) == own_parent || old == n {
                continue;
            }
            let (g_n, g_m) = (costs.g(n), costs.g(m));
            let limit = g_m * (1.0 - MARGIN);
            if g_n + edge_cost_bound(from.cost, to.cost, d2.sqrt(), w) >= limit {
                continue;
            }
            let Some(e) = self.edge(&from.state, from.cost, &to.state) else {
                continue;
            };
            if g_n + e >= limit {
                continue;
            }
            self.trees[0].set_parent(m, n);
            if let Some(costs) = &mut self.costs {
                costs.reparent(m, old, n, e);
            }
            self.counters.rewired += 1;
            if let Some(trace) = self.recording.optimal.as_mut().filter(|_| self.tracing) {
                trace.rewired.push(RewireTrace {
                    node: m,
                    old_parent: old,
                    g: (g_m, g_n + e),
                });
            }
            self.rewired.push(Rewired {
                tree: 0,
                node: m,
                old_parent: old,
                new_parent: n,
            });
        }
        self.neighbours = neighbours;
    }
}
