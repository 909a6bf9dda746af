//! Placing on the landscape: the surface point over a map point, lifted for the tree, the
//! path and the step markers, and straight lines of the plane laid on the surface.

use super::{CostMapFrameBuilder, MARKER_LIFT, TREE_LIFT};
use crate::planner::Tree;
use crate::views::TreeSegments;
use glam::Vec3;

impl CostMapFrameBuilder {
    /// The point of the landscape's surface over `p` (world).
    pub fn surface_point(&self, p: &[f64; 2]) -> Vec3 {
        let (x, y) = (p[0] as f32, p[1] as f32);
        Vec3::new(x, y, self.field.height_at(x, y))
    }

    pub(super) fn lifted(&self, p: &[f64; 2], lift: f32) -> Vec3 {
        self.surface_point(p) + Vec3::Z * (lift * self.side)
    }

    /// Where a tree node at `p` is drawn: just above the surface. What the viewer passes to
    /// [`TreeSegments::push_edge`].
    pub fn tree_point(&self, p: &[f64; 2]) -> [f32; 3] {
        self.lifted(p, TREE_LIFT).to_array()
    }

    /// Where a step marker over `p` is drawn (its centre, world): on a pin a little above
    /// the surface, so that it stands above the tree.
    pub fn marker_point(&self, p: &[f64; 2]) -> Vec3 {
        self.lifted(p, MARKER_LIFT)
    }

    /// Appends the nodes of `trees` not seen before, placed on the surface.
    pub fn extend_tree(&self, segments: &mut TreeSegments, trees: &[Tree<[f64; 2]>]) {
        segments.extend_from_placed(trees, |p| self.tree_point(p));
    }

    /// The straight line `a → b` of the plane, laid on the surface `lift` above it in pieces
    /// no longer than a grid cell.
    pub(super) fn on_surface(&self, a: &[f64; 2], b: &[f64; 2], lift: f32) -> Vec<Vec3> {
        let length = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt() as f32;
        let pieces = ((length / self.step).ceil() as usize).clamp(1, 4096);
        (0..=pieces)
            .map(|k| {
                let t = k as f64 / pieces as f64;
                let p = [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
                self.lifted(&p, lift)
            })
            .collect()
    }
}
