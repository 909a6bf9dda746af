//! The planner's trees as the renderer's segments, for every kind of scene: [`TreeSegments`]
//! grows node by node from the planner's trees (or the viewer's node events), each end
//! carrying ln of its node's cost, and [`share_scale`] colours trees side by side on one
//! scale. A problem's [`super::Moment`] carries one to its frame; [`TreeStyle`] says how a
//! picture or the window draws it once a path lies over it.

use crate::model::Configuration;
use crate::planner::Tree;
use crate::render::colormap::LogScale;
use crate::render::{FrameDesc, TreeLines, TreeSegment};

/// How the tree is drawn: in full, or faint and thin so that a path drawn over it stays
/// whole on top (`view --tree`, the window's "tree" row).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TreeStyle {
    /// Full before a path exists, faint and thin beneath it after.
    #[default]
    Auto,
    /// Always full.
    Full,
    /// Always faint and thin.
    Faint,
    /// Not drawn.
    Hidden,
}

impl TreeStyle {
    /// Every style, in the order the window lists them.
    pub const ALL: [Self; 4] = [Self::Auto, Self::Full, Self::Faint, Self::Hidden];
    /// A faint tree's opacity and the share of its width it keeps.
    const FAINT: (f32, f32) = (0.3, 0.6);

    /// The style's name as `--tree` takes it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::Full => "full",
            Self::Faint => "faint",
            Self::Hidden => "hidden",
        }
    }

    /// `frame`'s tree as this style draws it, `has_path` saying whether a path lies over it
    /// (the dark outline the cost maps draw under it turns thin and half opaque with it, so
    /// that a tree over a landscape of its own colours still shows).
    pub fn apply(self, frame: &mut FrameDesc<'_>, has_path: bool) {
        match (self, has_path) {
            (Self::Faint, _) | (Self::Auto, true) => {
                frame.tree.alpha = Self::FAINT.0;
                frame.tree.width_px *= Self::FAINT.1;
                if let Some(outline) = &mut frame.tree_outline {
                    outline.color[3] *= 2.0 * Self::FAINT.0;
                    outline.width_px *= Self::FAINT.1;
                }
            }
            (Self::Hidden, _) => {
                frame.tree.segments = &[];
                frame.tree_outline = None;
            }
            _ => {}
        }
    }
}

/// The tree's segments, appended as the planner's trees grow (parent → child between the
/// platform positions of nodes, each end carrying ln of its node's cost).
#[derive(Clone, Debug, Default)]
pub struct TreeSegments {
    id: u64,
    segments: Vec<TreeSegment>,
    rewritten: Vec<u32>,
    seen: Vec<usize>,
    links_seen: usize,
    scale: Option<LogScale>,
    /// The scale drawn with, where it is not this tree's own (compare mode: both trees').
    shown_scale: Option<LogScale>,
}

impl TreeSegments {
    /// No segments yet; `id` names this tree for the renderer's buffer.
    pub fn new(id: u64) -> Self {
        Self {
            id,
            ..Self::default()
        }
    }

    /// Appends the nodes of `trees` not seen before (a tree only grows).
    pub fn extend_from(&mut self, trees: &[Tree<Configuration>]) {
        self.extend_from_placed(trees, |q| {
            [
                q.position.x as f32,
                q.position.y as f32,
                q.position.z as f32,
            ]
        });
    }

    /// Appends the nodes of `trees` not seen before, each drawn at `place(state)` (world):
    /// [`Self::extend_from`] for trees of any state (a cost map's points on its landscape).
    pub fn extend_from_placed<S>(&mut self, trees: &[Tree<S>], place: impl Fn(&S) -> [f32; 3]) {
        self.seen.resize(trees.len(), 0);
        for (t, tree) in trees.iter().enumerate() {
            let nodes = tree.nodes();
            for node in &nodes[self.seen[t].min(nodes.len())..] {
                self.note_cost(node.cost);
                let Some(parent) = node.parent else { continue };
                let parent = tree.node(parent);
                self.segments.push(TreeSegment {
                    a: place(&parent.state),
                    a_value: ln_cost(parent.cost),
                    b: place(&node.state),
                    b_value: ln_cost(node.cost),
                });
            }
            self.seen[t] = nodes.len();
        }
    }

    /// Appends the links of a planner's graph (a roadmap's edges, [`crate::planner::Link`])
    /// not seen before, between nodes of `trees` drawn at `place(state)`; after
    /// [`Self::extend_from_placed`], so that both ends are known.
    pub fn extend_links_placed<S>(
        &mut self,
        trees: &[Tree<S>],
        links: &[crate::planner::Link],
        place: impl Fn(&S) -> [f32; 3],
    ) {
        for link in links.get(self.links_seen..).unwrap_or_default() {
            let Some(tree) = trees.get(link.tree) else {
                continue;
            };
            if link.a as usize >= tree.len() || link.b as usize >= tree.len() {
                continue;
            }
            let (a, b) = (tree.node(link.a), tree.node(link.b));
            self.push_edge((place(&a.state), a.cost), (place(&b.state), b.cost));
        }
        self.links_seen = self.links_seen.max(links.len());
    }

    /// Appends one edge, parent → child (platform positions, world, m), with the nodes'
    /// costs: how the viewer grows the tree from the worker's node events.
    pub fn push_edge(&mut self, parent: ([f32; 3], f64), child: ([f32; 3], f64)) {
        self.note_cost(parent.1);
        self.note_cost(child.1);
        self.segments.push(TreeSegment {
            a: parent.0,
            a_value: ln_cost(parent.1),
            b: child.0,
            b_value: ln_cost(child.1),
        });
    }

    /// Redraws segment `index` as the edge parent → child (a rewired node's new edge): in
    /// place, noted for the renderer to rewrite that segment alone.
    pub fn set_edge(&mut self, index: u32, parent: ([f32; 3], f64), child: ([f32; 3], f64)) {
        let Some(segment) = self.segments.get_mut(index as usize) else {
            return;
        };
        *segment = TreeSegment {
            a: parent.0,
            a_value: ln_cost(parent.1),
            b: child.0,
            b_value: ln_cost(child.1),
        };
        self.rewritten.push(index);
    }

    /// The segments rewritten so far, in order (a segment rewritten twice, twice).
    pub fn rewritten(&self) -> &[u32] {
        &self.rewritten
    }

    fn note_cost(&mut self, cost: f64) {
        if let Some(s) = LogScale::spanning([cost]) {
            self.scale = Some(self.scale.map_or(s, |old| old.union(s)));
        }
    }

    /// The segments so far.
    pub fn segments(&self) -> &[TreeSegment] {
        &self.segments
    }

    /// The log scale of the node costs seen (`None` before any finite positive cost).
    pub fn own_scale(&self) -> Option<LogScale> {
        self.scale
    }

    /// The log scale spanning the `(low, high)` quantiles (0..=1) of the node costs drawn
    /// (`None` before any finite cost): one outlier, a node costing 1e16 among nodes of
    /// 1e8, then no longer squeezes every other colour to one end.
    pub fn quantile_scale(&self, (low, high): (f64, f64)) -> Option<LogScale> {
        let roots = self.segments.first().map(|s| s.a_value);
        let mut v: Vec<f32> = self
            .segments
            .iter()
            .map(|s| s.b_value)
            .chain(roots)
            .filter(|x| x.is_finite() && *x < f32::MAX)
            .collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f32::total_cmp);
        let at = |q: f64| f64::from(v[((v.len() - 1) as f64 * q.clamp(0.0, 1.0)).round() as usize]);
        Some(LogScale {
            ln_low: at(low),
            ln_high: at(high),
        })
    }

    /// The log scale the tree is coloured with: its own, or the one [`Self::show_with_scale`]
    /// set.
    pub fn scale(&self) -> Option<LogScale> {
        self.shown_scale.or(self.scale)
    }

    /// Colours the tree with `scale` instead of its own (`None`: its own again), so that two
    /// trees side by side mean the same cost by the same colour.
    pub fn show_with_scale(&mut self, scale: Option<LogScale>) {
        self.shown_scale = scale;
    }

    /// The renderer's view of them, opaque.
    pub fn lines(&self, width_px: f32) -> TreeLines<'_> {
        self.lines_with(width_px, 1.0)
    }

    /// The renderer's view of them at opacity `alpha` (below 1: faint, beneath the path).
    pub fn lines_with(&self, width_px: f32, alpha: f32) -> TreeLines<'_> {
        let (low, high) = self
            .scale()
            .map_or((0.0, 1.0), |s| (s.ln_low as f32, s.ln_high as f32));
        TreeLines {
            id: self.id,
            segments: &self.segments,
            rewritten: &self.rewritten,
            value_range: (low, high),
            width_px,
            alpha,
        }
    }
}

/// Colours every tree of `trees` on one scale, the union of their own: trees side by side
/// (compare mode) then mean the same cost by the same colour.
pub fn share_scale(trees: &mut [&mut TreeSegments]) {
    let shared = trees
        .iter()
        .filter_map(|t| t.own_scale())
        .reduce(LogScale::union);
    for t in trees {
        t.show_with_scale(shared);
    }
}

/// ln of a cost for the GPU (infinite or non-positive costs become the largest finite f32).
fn ln_cost(cost: f64) -> f32 {
    if cost.is_finite() && cost > 0.0 {
        cost.ln() as f32
    } else {
        f32::MAX
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_quantile_scale_leaves_an_outlier_out() {
        let mut t = TreeSegments::new(1);
        for k in 1..=100 {
            t.push_edge(
                ([0.0; 3], 1e8),
                ([k as f32, 0.0, 0.0], 1e8 * (1.0 + k as f64 / 100.0)),
            );
        }
        t.push_edge(([0.0; 3], 1e8), ([0.0, 1.0, 0.0], 1e16));
        let own = t.own_scale().expect("a scale");
        let robust = t.quantile_scale((0.02, 0.98)).expect("a scale");
        assert!(own.ln_high > 1e15f64.ln(), "its own reaches the outlier");
        assert!(
            robust.ln_high < 3e8f64.ln(),
            "the robust one does not: {robust:?}"
        );
        assert!(robust.ln_low >= 1e8f64.ln() * 0.999);
    }
}
