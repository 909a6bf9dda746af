//! The tree's persistent layer. The opaque meshes and the tree are drawn into colour and
//! depth targets (MSAA) that are kept between frames; while what they show stays the same
//! (the size, the camera, the background and light, the opaque meshes, the tree's id,
//! colour scale, width and outline, and no segment rewritten or forgotten), a frame draws
//! only the segments added since the last one onto the layer: the tree only grows. The rest
//! of a frame (the other lines, the translucent meshes) is drawn over a copy of the layer,
//! in the order a single pass draws them, so the picture equals a full redraw. Anything else
//! redraws the layer whole. (With an outline, the outline of new segments would cover old
//! segments, so new segments under an outline redraw it whole too.)
//!
//! The level of detail ([`crate::Renderer::set_level_of_detail`], the window's on a
//! software renderer): while the camera moves, a whole redraw draws only the newest
//! segments up to a budget, so that orbiting a tree of a million stays interactive; the
//! first frame with the camera still draws it whole, as a full redraw would.

use super::frame::FrameDesc;
use std::hash::{Hash, Hasher};

/// What the layer shows, in one number: a hash of every input it is drawn from, bar the
/// segments themselves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LayerKey(u64);

impl LayerKey {
    /// The key of `frame` drawn at `size`.
    pub fn of(frame: &FrameDesc<'_>, size: [u32; 2]) -> Self {
        let mut h = std::collections::hash_map::DefaultHasher::new();
        size.hash(&mut h);
        let c = &frame.camera;
        let floats = |h: &mut std::collections::hash_map::DefaultHasher, v: &[f32]| {
            for x in v {
                x.to_bits().hash(h);
            }
        };
        floats(&mut h, &c.target.to_array());
        floats(&mut h, &[c.distance, c.yaw, c.pitch, c.fov_y]);
        floats(&mut h, &frame.background);
        floats(&mut h, &frame.light_towards.to_array());
        let t = &frame.tree;
        t.id.hash(&mut h);
        floats(
            &mut h,
            &[t.value_range.0, t.value_range.1, t.width_px, t.alpha],
        );
        match frame.tree_outline {
            Some(o) => {
                1u8.hash(&mut h);
                floats(&mut h, &o.color);
                floats(&mut h, &[o.width_px]);
            }
            None => 0u8.hash(&mut h),
        }
        for m in frame.meshes.iter().filter(|m| m.color[3] >= 1.0) {
            (std::sync::Arc::as_ptr(&m.geometry) as usize).hash(&mut h);
            floats(&mut h, &m.world_from_model.to_cols_array());
            floats(&mut h, &m.color);
        }
        Self(h.finish())
    }
}

/// What a frame must draw into the layer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LayerWork {
    /// Everything: cleared, the opaque meshes, the whole tree.
    Whole,
    /// The tree's segments from this one on, over what it holds.
    Append(u64),
    /// Nothing: it is up to date.
    None,
}

/// How often the layer was drawn whole and appended to (tests and the window's report).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LayerStats {
    /// Frames that drew it whole.
    pub whole: u64,
    /// Frames that drew only new segments onto it.
    pub appended: u64,
    /// Frames that drew nothing into it.
    pub reused: u64,
    /// Frames with the camera moving that drew only the newest segments (the level of
    /// detail); the next frame with a still camera draws the layer whole.
    pub reduced: u64,
}

/// The kept targets and what they hold.
pub struct TreeLayer {
    /// Its colour target (MSAA).
    pub color: wgpu::TextureView,
    color_texture: wgpu::Texture,
    /// Its depth target (MSAA).
    pub depth: wgpu::TextureView,
    depth_texture: wgpu::Texture,
    held: Option<(LayerKey, u64, u64)>,
    stats: LayerStats,
}

impl TreeLayer {
    /// A layer made of `color` and `depth` (textures that can be copied from).
    pub fn new(color_texture: wgpu::Texture, depth_texture: wgpu::Texture) -> Self {
        Self {
            color: color_texture.create_view(&Default::default()),
            color_texture,
            depth: depth_texture.create_view(&Default::default()),
            depth_texture,
            held: None,
            stats: LayerStats::default(),
        }
    }

    /// What to draw for a frame of `key` whose tree buffer is at `generation` with `len`
    /// segments (`outline`: the tree has one).
    pub fn work(&self, key: LayerKey, generation: u64, len: u64, outline: bool) -> LayerWork {
        match self.held {
            Some((k, g, drawn)) if k == key && g == generation && drawn <= len => {
                if drawn == len {
                    LayerWork::None
                } else if outline {
                    LayerWork::Whole
                } else {
                    LayerWork::Append(drawn)
                }
            }
            _ => LayerWork::Whole,
        }
    }

    /// Notes that the layer holds a reduced tree (the level of detail while the camera
    /// moves): the next frame draws it whole.
    pub fn drawn_reduced(&mut self) {
        self.stats.reduced += 1;
        self.held = None;
    }

    /// Notes that the layer now holds `key`'s frame with `len` segments of `generation`.
    pub fn drawn(&mut self, work: LayerWork, key: LayerKey, generation: u64, len: u64) {
        match work {
            LayerWork::Whole => self.stats.whole += 1,
            LayerWork::Append(_) => self.stats.appended += 1,
            LayerWork::None => self.stats.reused += 1,
        }
        self.held = Some((key, generation, len));
    }

    /// Copies the layer into a frame's `color` and `depth` targets (the same size and
    /// samples).
    pub fn copy_into(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        color: &wgpu::Texture,
        depth: &wgpu::Texture,
    ) {
        for (from, to) in [(&self.color_texture, color), (&self.depth_texture, depth)] {
            encoder.copy_texture_to_texture(from.as_image_copy(), to.as_image_copy(), from.size());
        }
    }

    /// Its counts so far.
    pub fn stats(&self) -> LayerStats {
        self.stats
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_key_follows_the_camera_and_the_scale_not_the_segments() {
        let frame = FrameDesc {
            camera: crate::Camera::fit(glam::Vec3::ZERO, glam::Vec3::ONE, 1.5),
            background: [1.0; 4],
            light_towards: glam::Vec3::Z,
            meshes: Vec::new(),
            tree: crate::TreeLines::EMPTY,
            tree_outline: None,
            lines: Vec::new(),
            overlay: None,
        };
        let k = LayerKey::of(&frame, [64, 48]);
        assert_eq!(k, LayerKey::of(&frame.clone(), [64, 48]));
        assert_ne!(k, LayerKey::of(&frame, [64, 49]));
        let mut moved = frame.clone();
        moved.camera.orbit(0.01, 0.0);
        assert_ne!(k, LayerKey::of(&moved, [64, 48]));
        let mut rescaled = frame.clone();
        rescaled.tree.value_range = (0.0, 2.0);
        assert_ne!(k, LayerKey::of(&rescaled, [64, 48]));
    }
}
