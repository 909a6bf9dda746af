//! A cost map's look: [`draw`] builds its landscape and frames, `ui` its side panel; here
//! its [`View`].

pub mod draw;

pub use draw::{CostMapContent, CostMapFrameBuilder, CostMapFrameError, StepMarkers};

use super::{Moment, View};
use crate::kinds::KindError;
use crate::kinds::costmap::CostMapProblem;
use crate::problem::Problem;
use crate::render::{Camera, FrameDesc};
use glam::Vec3;

impl View for CostMapProblem {
    type Drawing = CostMapFrameBuilder;

    fn drawing(&self) -> Result<CostMapFrameBuilder, KindError> {
        let scene = self.scene();
        CostMapFrameBuilder::new(&scene.map, scene.name.clone())
            .map_err(|error| KindError::new(self.source(), "the cost map cannot be drawn", error))
    }

    fn node_point(builder: &CostMapFrameBuilder, p: &[f64; 2]) -> [f32; 3] {
        builder.tree_point(p)
    }

    fn view_box(builder: &CostMapFrameBuilder) -> (Vec3, Vec3) {
        builder.view_box()
    }

    fn camera(builder: &CostMapFrameBuilder, aspect: f32) -> Camera {
        builder.camera(aspect)
    }

    fn frame<'a>(
        &'a self,
        builder: &'a CostMapFrameBuilder,
        m: &Moment<'a, [f64; 2]>,
    ) -> FrameDesc<'a> {
        builder.frame(&CostMapContent {
            camera: m.camera,
            tree: m.tree,
            path: m.path,
            start: Some(*m.ends[0].0),
            goal: Some(*m.ends[1].0),
            ends_valid: [m.ends[0].1, m.ends[1].1],
            step: m.step.map(|s| StepMarkers {
                q_rand: s.q_rand,
                q_near: s.q_near,
                q_new: s.q_new,
            }),
            status: m.status.clone(),
            height_px: m.height_px,
        })
    }
}
