//! Each node's cost-to-come g (the path cost from the root, docs/design.md §Path cost), the
//! cost of the edge from its parent, and its children, so that a rewired node passes its
//! new cost down its subtree at once.

/// g, edge costs and children of a tree's nodes, by node index.
#[derive(Clone, Debug, Default)]
pub(crate) struct CostToCome {
    g: Vec<f64>,
    edge: Vec<f64>,
    children: Vec<Vec<u32>>,
}

impl CostToCome {
    /// The root alone, at cost 0.
    pub(crate) fn new() -> Self {
        Self {
            g: vec![0.0],
            edge: vec![0.0],
            children: vec![Vec::new()],
        }
    }

    /// Node `node` (the next index) joins under `parent` by an edge of cost `edge`.
    pub(crate) fn push(&mut self, node: u32, parent: u32, edge: f64) {
        debug_assert_eq!(node as usize, self.g.len());
        self.g.push(self.g[parent as usize] + edge);
        self.edge.push(edge);
        self.children.push(Vec::new());
        self.children[parent as usize].push(node);
    }

    /// g of node `i`.
    pub(crate) fn g(&self, i: u32) -> f64 {
        self.g[i as usize]
    }

    /// Moves `node` from under `old` to under `new` by an edge of cost `edge`, and passes
    /// its new g down its subtree (each g recomputed as its parent's plus its edge, so that
    /// a child never costs less than its parent).
    pub(crate) fn reparent(&mut self, node: u32, old: u32, new: u32, edge: f64) {
        let siblings = &mut self.children[old as usize];
        if let Some(k) = siblings.iter().position(|&c| c == node) {
            siblings.swap_remove(k);
        }
        self.children[new as usize].push(node);
        self.edge[node as usize] = edge;
        self.g[node as usize] = self.g[new as usize] + edge;
        let mut stack = vec![node];
        while let Some(p) = stack.pop() {
            let gp = self.g[p as usize];
            for k in 0..self.children[p as usize].len() {
                let c = self.children[p as usize][k];
                self.g[c as usize] = gp + self.edge[c as usize];
                stack.push(c);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rewired_subtree_takes_its_new_cost() {
        let mut c = CostToCome::new();
        c.push(1, 0, 5.0);
        c.push(2, 1, 1.0);
        c.push(3, 2, 0.5);
        c.push(4, 0, 1.0);
        assert_eq!(c.g(3), 6.5);
        c.reparent(2, 1, 4, 2.0);
        assert_eq!((c.g(2), c.g(3), c.g(1)), (3.0, 3.5, 5.0));
        assert!(c.children[1].is_empty() && c.children[4] == [2]);
    }
}
