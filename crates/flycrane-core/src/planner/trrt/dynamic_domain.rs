//! Dynamic-domain sampling (Yershova, Jaillet, Siméon and LaValle, ICRA 2005): a node whose
//! extension hit an obstacle becomes a *boundary* node with a domain of radius R
//! (`domain_radius`); a random target farther than R from its nearest node, where that node
//! is a boundary node, is drawn again (up to [`DOMAIN_TRIES`] times) before any collision
//! check is spent on it. Samples that would only push a tree into the wall it stands at are
//! refused for the price of a nearest-neighbour query; the others keep the tree's Voronoi
//! bias. Until the first path only (then the space is known to be connected), only for
//! uniform and bridge targets (a guided target is meant to pull a boundary node into its
//! passage), and off where R is 0 (the published algorithms).

use super::{TreeIndex, TreePlanner};
use crate::planner::space::Space;
use crate::planner::trace::Target;

/// Draws of a random target before the last one is taken whatever its domain.
pub const DOMAIN_TRIES: usize = 16;

impl<S: Space> TreePlanner<S> {
    /// A random target for tree `t` and its nearest node, drawn again while it falls outside
    /// that node's domain.
    pub(super) fn target_in_domain(&mut self, t: TreeIndex) -> (Target, S::State, u32) {
        if self.params.domain_radius <= 0.0 || self.solution.is_some() {
            let (target, q) = self.random_target();
            let near = self.nearest(t, &q);
            return (target, q, near);
        }
        let mut tries = 0;
        loop {
            let (target, q) = self.random_target();
            let (near, d2) = self.nearest_with_distance(t, &q);
            tries += 1;
            let domain = self.domain(t, near);
            let outside = matches!(target, Target::Sample | Target::Bridge) && d2 > domain * domain;
            if !outside || tries >= DOMAIN_TRIES {
                return (target, q, near);
            }
        }
    }

    /// The domain radius of node `i` of tree `t` (∞ unless it is a boundary node).
    fn domain(&self, t: TreeIndex, i: u32) -> f64 {
        self.domains[t]
            .get(i as usize)
            .copied()
            .unwrap_or(f64::INFINITY)
    }

    /// Marks node `i` of tree `t` a boundary node, its extension having hit an obstacle.
    pub(super) fn mark_boundary(&mut self, t: TreeIndex, i: u32) {
        let r = self.params.domain_radius;
        if r <= 0.0 || self.solution.is_some() {
            return;
        }
        let d = &mut self.domains[t];
        if d.len() <= i as usize {
            d.resize(i as usize + 1, f64::INFINITY);
        }
        d[i as usize] = r;
    }
}
