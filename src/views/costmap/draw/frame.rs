//! A frame of the landscape: its meshes (surface, skirt, walls, start and goal spheres), the
//! contour lines, the path, one expansion step's markers and pins, and the tree on top.

use super::{
    CostMapContent, CostMapFrameBuilder, ENDPOINT_RADIUS, MARKER_OUTLINE_PX, MARKER_PX, OBSTACLE,
    OUTLINE, PATH_LIFT, PATH_OUTLINE_WIDTH_PX, PATH_WIDTH_PX, PIN_WIDTH_PX, Q_NEAR, Q_NEW, Q_RAND,
    SKIRT, STEP_LINE_WIDTH_PX, TREE_LIFT, TREE_OUTLINE, TREE_OUTLINE_PX, TREE_WIDTH_PX,
};
use crate::render::colormap::srgb8;
use crate::render::palette::{BACKGROUND, GOAL_GHOST, INVALID_GHOST, PATH, START_GHOST};
use crate::render::{FrameDesc, LineBatch, LineSegment, MeshInstance, TreeLines, TreeOutline};
use glam::Vec3;
use std::sync::Arc;

impl CostMapFrameBuilder {
    fn polyline(points: &[Vec3], color: [u8; 3], width_px: f32) -> Vec<LineSegment> {
        points
            .windows(2)
            .map(|w| LineSegment::new(w[0], w[1], srgb8(color, 1.0), width_px))
            .collect()
    }

    /// The frame.
    pub fn frame<'a>(&self, content: &CostMapContent<'a>) -> FrameDesc<'a> {
        let px = (content.height_px as f32 / 720.0).clamp(0.6, 12.0);
        let mut meshes = vec![
            MeshInstance {
                geometry: Arc::clone(&self.surface),
                world_from_model: glam::Mat4::IDENTITY,
                color: [1.0; 4],
            },
            MeshInstance {
                geometry: Arc::clone(&self.skirt),
                world_from_model: glam::Mat4::IDENTITY,
                color: srgb8(SKIRT, 1.0),
            },
        ];
        if self.has_obstacles {
            meshes.push(MeshInstance {
                geometry: Arc::clone(&self.walls),
                world_from_model: glam::Mat4::IDENTITY,
                color: srgb8(OBSTACLE, 1.0),
            });
        }
        let ends = [(content.start, START_GHOST), (content.goal, GOAL_GHOST)];
        for ((p, color), valid) in ends.into_iter().zip(content.ends_valid) {
            let color = if valid { color } else { INVALID_GHOST };
            if let Some(p) = p {
                let centre = self.lifted(&p, ENDPOINT_RADIUS);
                meshes.push(MeshInstance {
                    geometry: Arc::clone(&self.endpoint),
                    world_from_model: glam::Mat4::from_translation(centre),
                    color: srgb8(color, 1.0),
                });
            }
        }
        let mut lines = vec![LineBatch {
            label: "contours",
            segments: self
                .contours
                .iter()
                .map(|s| {
                    let mut s = *s;
                    s.a.width_px *= px;
                    s.b.width_px *= px;
                    s
                })
                .collect(),
            writes_depth: false,
        }];
        if let Some(path) = content.path {
            let points: Vec<Vec3> = path
                .windows(2)
                .flat_map(|w| {
                    let mut piece = self.on_surface(&w[0], &w[1], PATH_LIFT);
                    piece.pop();
                    piece
                })
                .chain(path.last().map(|p| self.lifted(p, PATH_LIFT)))
                .collect();
            lines.push(LineBatch {
                label: "path outline",
                segments: Self::polyline(&points, OUTLINE, PATH_OUTLINE_WIDTH_PX * px),
                writes_depth: false,
            });
            lines.push(LineBatch {
                label: "path",
                segments: Self::polyline(&points, PATH, PATH_WIDTH_PX * px),
                writes_depth: true,
            });
        }
        if let Some(step) = &content.step {
            let towards = self.on_surface(&step.q_near, &step.q_rand, PATH_LIFT);
            lines.push(LineBatch {
                label: "q_near to q_rand",
                segments: Self::polyline(&towards, Q_RAND, STEP_LINE_WIDTH_PX * px),
                writes_depth: false,
            });
            let marked = [
                Some((step.q_rand, Q_RAND)),
                Some((step.q_near, Q_NEAR)),
                step.q_new.map(|q| (q, Q_NEW)),
            ];
            let size = MARKER_PX * px;
            let dot = |p: &[f64; 2], color: [u8; 3], width: f32| {
                let at = self.marker_point(p);
                LineSegment::new(at, at, srgb8(color, 1.0), width)
            };
            lines.push(LineBatch {
                label: "step marker pins",
                segments: marked
                    .iter()
                    .flatten()
                    .map(|(p, c)| {
                        let foot = self.lifted(p, TREE_LIFT);
                        LineSegment::new(
                            foot,
                            self.marker_point(p),
                            srgb8(*c, 1.0),
                            PIN_WIDTH_PX * px,
                        )
                    })
                    .collect(),
                writes_depth: true,
            });
            lines.push(LineBatch {
                label: "step marker outlines",
                segments: marked
                    .iter()
                    .flatten()
                    .map(|(p, _)| dot(p, OUTLINE, size + MARKER_OUTLINE_PX * px))
                    .collect(),
                writes_depth: false,
            });
            lines.push(LineBatch {
                label: "step markers",
                segments: marked
                    .iter()
                    .flatten()
                    .map(|(p, c)| dot(p, *c, size))
                    .collect(),
                writes_depth: true,
            });
        }
        let tree = content.tree.map_or(TreeLines::EMPTY, |t| {
            let mut lines = t.lines(TREE_WIDTH_PX * px);
            lines.value_range = (self.scale.ln_low as f32, self.scale.ln_high as f32);
            lines
        });
        let overlay = content
            .status
            .as_ref()
            .map(|status| self.overlay(status, content));
        FrameDesc {
            camera: content.camera,
            background: srgb8(BACKGROUND, 1.0),
            // From the right and a little behind the eye: the flanks facing left darken.
            light_towards: Vec3::new(0.75, -0.3, 0.6),
            meshes,
            tree,
            tree_outline: content.tree.map(|_| TreeOutline {
                color: srgb8(TREE_OUTLINE, 1.0),
                width_px: (TREE_WIDTH_PX + 2.0 * TREE_OUTLINE_PX) * px,
            }),
            lines,
            overlay,
        }
    }
}
