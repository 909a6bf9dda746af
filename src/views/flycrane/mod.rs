//! The FlyCrane's look: [`draw`] builds its frames (the crane, the obstacles, the tree and the
//! path), `ui` its side panel; here its [`View`].

pub mod draw;

pub use draw::{FrameBuilder, FrameContent};

use super::{Moment, View};
use crate::kinds::KindError;
use crate::kinds::flycrane::FlyCraneProblem;
use crate::model::Configuration;
use crate::render::{Camera, FrameDesc};
use glam::Vec3;

impl View for FlyCraneProblem {
    type Drawing = FrameBuilder;

    fn drawing(&self) -> Result<FrameBuilder, KindError> {
        Ok(FrameBuilder::new(self.scene()))
    }

    fn node_point(_: &FrameBuilder, q: &Configuration) -> [f32; 3] {
        [
            q.position.x as f32,
            q.position.y as f32,
            q.position.z as f32,
        ]
    }

    fn view_box(builder: &FrameBuilder) -> (Vec3, Vec3) {
        builder.view_box()
    }

    fn camera(builder: &FrameBuilder, aspect: f32) -> Camera {
        builder.camera(aspect)
    }

    fn focus_box(builder: &FrameBuilder, focus: &[[f32; 3]]) -> (Vec3, Vec3) {
        builder.focus_box(focus)
    }

    fn reveal(builder: &FrameBuilder, frame: &mut FrameDesc<'_>, focus: &[[f32; 3]]) {
        builder.reveal(frame, focus);
    }

    fn frame<'a>(
        &'a self,
        builder: &'a FrameBuilder,
        m: &Moment<'a, Configuration>,
    ) -> FrameDesc<'a> {
        builder.frame(&FrameContent {
            camera: m.camera,
            crane_at: m.shown,
            ends: Some([(*m.ends[0].0, m.ends[0].1), (*m.ends[1].0, m.ends[1].1)]),
            tree: m.tree,
            path: m.path,
            status: m.status.clone(),
            height_px: m.height_px,
            gauges: m.gauges,
        })
    }
}
