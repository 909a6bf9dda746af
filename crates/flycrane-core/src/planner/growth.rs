//! What a planner's steps added, read from its trees ([`Growth`]): the framework's
//! bookkeeping, so that no planner keeps a list of the nodes it added. Trees only grow (the
//! optimal planners re-parent nodes, they never remove one), so the nodes beyond the lengths
//! last seen are the new ones; the viewer's worker and any observer read them this way.

use super::space::Space;
use super::stepwise::Planner;
use super::trrt::TreeIndex;

/// A node a planner added, as the tools draw it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Added {
    /// Which tree: 0 grows from the start, 1 from the goal.
    pub tree: TreeIndex,
    /// The new node's index in its tree.
    pub node: u32,
    /// Its parent (itself for a node without one, a roadmap's: no edge is drawn).
    pub parent: u32,
    /// Its cost.
    pub cost: f64,
}

/// The lengths of a planner's trees when last looked at.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Growth {
    seen: Vec<usize>,
}

impl Growth {
    /// The planner's trees as they are now: only the nodes added after count.
    pub fn of<S: Space, P: Planner<S> + ?Sized>(planner: &P) -> Self {
        Self {
            seen: planner.trees().iter().map(|t| t.len()).collect(),
        }
    }

    /// The nodes added since the last look, tree by tree in the order they joined it, each
    /// with its parent now; the trees as they are now become the last look.
    pub fn added<S: Space, P: Planner<S> + ?Sized>(&mut self, planner: &P) -> Vec<Added> {
        let trees = planner.trees();
        let mut out = Vec::new();
        for (t, tree) in trees.iter().enumerate() {
            let from = self.seen.get(t).copied().unwrap_or(0).min(tree.len());
            out.extend((from..tree.len()).map(|i| {
                let node = tree.node(i as u32);
                Added {
                    tree: t,
                    node: i as u32,
                    parent: node.parent.unwrap_or(i as u32),
                    cost: node.cost,
                }
            }));
        }
        self.seen = trees.iter().map(|t| t.len()).collect();
        out
    }
}
