//! The search tree: nodes with their parent and cost, the cost range (costRange of
//! Algorithm 2), and nearest and k-nearest
//! search on the nodes' embeddings ([`NearestIndex`]). The optimal planners re-parent nodes
//! ([`Tree::set_parent`]); RRT and T-RRT only add them. A roadmap (a PRM's) keeps its nodes
//! in a tree without parents ([`Tree::push_unlinked`]) and its edges as [`Link`]s.

use super::nearest::{NearestIndex, NearestStrategy};

/// One node of the tree.
#[derive(Clone, Debug)]
pub struct Node<S> {
    /// The configuration.
    pub state: S,
    /// The parent's index (`None` for the root).
    pub parent: Option<u32>,
    /// The configuration's cost.
    pub cost: f64,
}

/// An edge of a planner's graph beyond its trees' parent links (a roadmap's), between two
/// nodes of one tree ([`Planner::links`](super::Planner::links)): drawn as the parent links
/// are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Link {
    /// The tree both nodes are in.
    pub tree: usize,
    /// One end's index.
    pub a: u32,
    /// The other end's index.
    pub b: u32,
}

/// A tree rooted at the start configuration.
#[derive(Clone, Debug)]
pub struct Tree<S> {
    nodes: Vec<Node<S>>,
    index: NearestIndex,
    min_cost: f64,
    max_cost: f64,
}

impl<S> Tree<S> {
    /// A tree holding only its root, searched with the default strategy.
    pub fn new(root: S, cost: f64, embedding: &[f64]) -> Self {
        Self::with_strategy(root, cost, embedding, NearestStrategy::default())
    }

    /// A tree holding only its root, searched with `strategy`.
    pub fn with_strategy(root: S, cost: f64, embedding: &[f64], strategy: NearestStrategy) -> Self {
        let mut index = NearestIndex::new(embedding.len(), strategy);
        index.push(embedding);
        Self {
            nodes: vec![Node {
                state: root,
                parent: None,
                cost,
            }],
            index,
            min_cost: cost,
            max_cost: cost,
        }
    }

    /// Adds a node, child of `parent`.
    pub fn push(&mut self, state: S, parent: u32, cost: f64, embedding: &[f64]) -> u32 {
        self.nodes.push(Node {
            state,
            parent: Some(parent),
            cost,
        });
        self.index.push(embedding);
        self.min_cost = self.min_cost.min(cost);
        self.max_cost = self.max_cost.max(cost);
        (self.nodes.len() - 1) as u32
    }

    /// Adds a node without a parent (a roadmap's node, whose edges are [`Link`]s).
    pub fn push_unlinked(&mut self, state: S, cost: f64, embedding: &[f64]) -> u32 {
        self.nodes.push(Node {
            state,
            parent: None,
            cost,
        });
        self.index.push(embedding);
        self.min_cost = self.min_cost.min(cost);
        self.max_cost = self.max_cost.max(cost);
        (self.nodes.len() - 1) as u32
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Never true: a tree has its root.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node at `i`.
    pub fn node(&self, i: u32) -> &Node<S> {
        &self.nodes[i as usize]
    }

    /// All nodes, in insertion order.
    pub fn nodes(&self) -> &[Node<S>] {
        &self.nodes
    }

    /// max − min cost over the tree (costRange of Algorithm 2).
    pub fn cost_range(&self) -> f64 {
        self.max_cost - self.min_cost
    }

    /// Lowest and highest node cost.
    pub fn cost_bounds(&self) -> (f64, f64) {
        (self.min_cost, self.max_cost)
    }

    /// The node nearest to `query` (an embedding) and its squared distance.
    pub fn nearest(&self, query: &[f64]) -> (u32, f64) {
        self.index.nearest(query)
    }

    /// The `k` nodes nearest to `query` (an embedding), nearest first, as `(squared
    /// distance, node)` in `found`.
    pub fn k_nearest(&self, query: &[f64], k: usize, found: &mut Vec<(f64, u32)>) {
        self.index.k_nearest(query, k, found);
    }

    /// Makes `parent` node `i`'s parent (RRT*'s choose-parent and rewiring). The caller keeps
    /// the tree a tree: `parent` must not descend from `i`.
    pub fn set_parent(&mut self, i: u32, parent: u32) {
        debug_assert_ne!(i, 0, "the root has no parent");
        self.nodes[i as usize].parent = Some(parent);
    }

    /// The embedding of node `i`.
    pub fn embedding(&self, i: u32) -> &[f64] {
        self.index.embedding(i)
    }

    /// The states from the root to node `i`.
    pub fn path_to(&self, i: u32) -> Vec<&S> {
        let mut out = Vec::new();
        let mut at = Some(i);
        while let Some(k) = at {
            let n = &self.nodes[k as usize];
            out.push(&n.state);
            at = n.parent;
        }
        out.reverse();
        out
    }
}
