//! The search tree: nodes with their parent, cost and embedding, the cost range, the count of
//! refinement nodes, and nearest-neighbour search on the embedding (a linear scan over a
//! contiguous array; the k-d tree alternative will be chosen by benchmark).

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

/// A tree rooted at the start configuration.
#[derive(Clone, Debug)]
pub struct Tree<S> {
    nodes: Vec<Node<S>>,
    embeddings: Vec<f64>,
    dim: usize,
    min_cost: f64,
    max_cost: f64,
    refinement_nodes: usize,
}

impl<S> Tree<S> {
    /// A tree holding only its root.
    pub fn new(root: S, cost: f64, embedding: &[f64]) -> Self {
        Self {
            nodes: vec![Node {
                state: root,
                parent: None,
                cost,
            }],
            embeddings: embedding.to_vec(),
            dim: embedding.len(),
            min_cost: cost,
            max_cost: cost,
            refinement_nodes: 0,
        }
    }

    /// Adds a node; `refinement` when its distance to the parent is below δ.
    pub fn push(
        &mut self,
        state: S,
        parent: u32,
        cost: f64,
        embedding: &[f64],
        refinement: bool,
    ) -> u32 {
        debug_assert_eq!(embedding.len(), self.dim);
        self.nodes.push(Node {
            state,
            parent: Some(parent),
            cost,
        });
        self.embeddings.extend_from_slice(embedding);
        self.min_cost = self.min_cost.min(cost);
        self.max_cost = self.max_cost.max(cost);
        self.refinement_nodes += refinement as usize;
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

    /// Nodes whose distance to their parent is below δ.
    pub fn refinement_nodes(&self) -> usize {
        self.refinement_nodes
    }

    /// The node nearest to `query` (an embedding) and its squared distance.
    pub fn nearest(&self, query: &[f64]) -> (u32, f64) {
        let mut best = (0u32, f64::INFINITY);
        for (i, e) in self.embeddings.chunks_exact(self.dim).enumerate() {
            let mut d2 = 0.0;
            for (a, b) in e.iter().zip(query) {
                let t = a - b;
                d2 += t * t;
            }
            if d2 < best.1 {
                best = (i as u32, d2);
            }
        }
        best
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
