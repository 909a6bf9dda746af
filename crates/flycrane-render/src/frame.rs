//! The frame description: everything one picture shows, as plain data. The renderer draws a
//! [`FrameDesc`] and nothing else; whoever builds it (the CLI's headless mode, the viewer) owns
//! the meaning. No planner, scene or model types appear here.
//!
//! Colours are **linear** RGB with straight (not premultiplied) alpha, `[r, g, b, a]` in
//! `0..=1`; [`crate::colormap::srgb`] converts the sRGB values people write down. The
//! overlay's colours ([`Overlay`]) are sRGB bytes, as egui wants them.

use super::camera::Camera;
use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};
use std::sync::Arc;

/// Linear RGBA, straight alpha.
pub type Rgba = [f32; 4];

/// A triangle mesh in its own frame: positions, per-vertex normals, optional per-vertex
/// colours and triangles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Geometry {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Unit normals, one per vertex.
    pub normals: Vec<[f32; 3]>,
    /// Colours, one per vertex (linear, straight alpha), multiplied by the instance's colour
    /// and interpolated across each triangle (a height field coloured by its value). Empty:
    /// every vertex white, so the instance's colour alone shows; vertices past the end of a
    /// shorter list are white too. Whether an instance is drawn translucent depends on the
    /// instance's alpha only.
    pub colors: Vec<Rgba>,
    /// Triangles, counter-clockwise seen from outside, as indices into `positions`.
    pub indices: Vec<u32>,
}

impl Geometry {
    /// Number of triangles.
    pub fn triangles(&self) -> usize {
        self.indices.len() / 3
    }
}

/// One placed, coloured copy of a geometry. Geometries are shared ([`Arc`]): the renderer
/// uploads each one once and keeps it while some frame still names it.
#[derive(Clone, Debug)]
pub struct MeshInstance {
    /// The shape.
    pub geometry: Arc<Geometry>,
    /// Model → world (may scale).
    pub world_from_model: Mat4,
    /// Its colour; alpha below 1 draws it translucent (after everything opaque, back to
    /// front, without writing depth).
    pub color: Rgba,
}

/// One end of a line segment. The layout is the GPU's (`#[repr(C)]`, 32 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct LineVertex {
    /// World position.
    pub position: [f32; 3],
    /// Width on screen, pixels.
    pub width_px: f32,
    /// Colour at this end.
    pub color: Rgba,
}

/// A segment between two vertices (64 bytes on the GPU).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct LineSegment {
    /// One end.
    pub a: LineVertex,
    /// The other end.
    pub b: LineVertex,
}

impl LineSegment {
    /// A segment of one colour and width.
    pub fn new(a: Vec3, b: Vec3, color: Rgba, width_px: f32) -> Self {
        Self {
            a: LineVertex {
                position: a.to_array(),
                width_px,
                color,
            },
            b: LineVertex {
                position: b.to_array(),
                width_px,
                color,
            },
        }
    }
}

/// A batch of screen-space thick lines, drawn with depth testing in one call.
#[derive(Clone, Debug, Default)]
pub struct LineBatch {
    /// What it is (for debugging).
    pub label: &'static str,
    /// The segments.
    pub segments: Vec<LineSegment>,
    /// Whether it writes depth (lines under other lines, like an outline, or translucent
    /// ones should not: what is drawn over them at the same depth must still show).
    pub writes_depth: bool,
}

/// One edge of the drawn tree: two world positions, each with a scalar that the colormap
/// maps (the renderer takes the logarithm's range from [`TreeLines::value_range`]). The layout
/// is the GPU's (32 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct TreeSegment {
    /// The parent's position.
    pub a: [f32; 3],
    /// The value at the parent (e.g. ln of its cost).
    pub a_value: f32,
    /// The child's position.
    pub b: [f32; 3],
    /// The value at the child.
    pub b_value: f32,
}

/// The tree, drawn in one call from a GPU buffer that grows: each frame the renderer uploads
/// the segments past those it already holds (one `write_buffer`), and rewrites in place the
/// held ones `rewritten` names since its last frame (an optimal planner's rewired edges: one
/// `write_buffer` per run of neighbouring segments, never the whole tree). A new `id`
/// (another tree) or a shorter list starts the buffer over.
#[derive(Clone, Copy, Debug)]
pub struct TreeLines<'a> {
    /// Which tree this is; keep it while the tree only grows.
    pub id: u64,
    /// Every segment so far, in the order they were added.
    pub segments: &'a [TreeSegment],
    /// The indices of segments rewritten since they were added, in order, ever growing
    /// (the renderer reads the entries past those it has applied).
    pub rewritten: &'a [u32],
    /// The values mapped to the colormap's ends (values outside are clamped).
    pub value_range: (f32, f32),
    /// Line width, pixels.
    pub width_px: f32,
    /// Opacity, 0..=1: below 1 the tree is drawn faint and writes no depth, so that what is
    /// drawn after it (the path) stays whole on top.
    pub alpha: f32,
}

impl TreeLines<'_> {
    /// No tree.
    pub const EMPTY: TreeLines<'static> = TreeLines {
        id: 0,
        segments: &[],
        rewritten: &[],
        value_range: (0.0, 1.0),
        width_px: 1.0,
        alpha: 1.0,
    };
}

/// A band of one colour drawn under the tree's lines, wider than they are, so that the tree
/// stands out where its colours match what lies under it (a landscape coloured by the same
/// colormap). Drawn from the tree's own buffer: no segment is uploaded twice.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TreeOutline {
    /// Its colour (linear, opaque).
    pub color: Rgba,
    /// Its width, pixels (the tree's own width plus the band on both sides).
    pub width_px: f32,
}

/// An sRGB colour for the overlay, `[r, g, b, a]` bytes.
pub type Srgba8 = [u8; 4];

/// A colour bar in the overlay: a gradient with a title and labels at its ends.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ColorBar {
    /// E.g. "node cost (log scale)".
    pub title: String,
    /// Colours from the left end to the right end, evenly spaced.
    pub gradient: Vec<Srgba8>,
    /// The label under the left end.
    pub low_label: String,
    /// The label under the right end.
    pub high_label: String,
}

/// Text and legends drawn over the 3-D picture (egui, into the same image).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Overlay {
    /// The heading (the scene's name).
    pub title: String,
    /// Lines of text under it ("planner trrt, seed 1", "N 1234  X 5678", …).
    pub lines: Vec<String>,
    /// Colour bars (the tree's cost, the cables' tension margin).
    pub color_bars: Vec<ColorBar>,
    /// Named swatches (the path, the start and goal ghosts).
    pub swatches: Vec<(String, Srgba8)>,
    /// Range bars under a title (a recording's playback: the cables' tension ranges).
    pub gauges: Option<Gauges>,
}

/// Bars that each show a range within an axis, under one title.
#[derive(Clone, Debug, PartialEq)]
pub struct Gauges {
    /// What they show, with the axis ("cables: tension range within [0.5, 10] N").
    pub title: String,
    /// One bar each.
    pub bars: Vec<Gauge>,
}

/// One range bar: its label, the range's ends as fractions of the axis, its colour and the
/// range in words.
#[derive(Clone, Debug, PartialEq)]
pub struct Gauge {
    /// "cable 1".
    pub label: String,
    /// Where the range starts, 0..=1 of the axis.
    pub low: f32,
    /// Where it ends, 0..=1 of the axis.
    pub high: f32,
    /// The fill.
    pub color: Srgba8,
    /// The range in words ("2.10-6.33 N").
    pub value: String,
}

/// Everything one frame shows.
#[derive(Clone, Debug)]
pub struct FrameDesc<'a> {
    /// Where the eye is; the aspect ratio comes from the target.
    pub camera: Camera,
    /// The clear colour.
    pub background: Rgba,
    /// Direction towards the light (world, need not be unit).
    pub light_towards: Vec3,
    /// Meshes (opaque ones first in any order; translucent ones are sorted by the renderer).
    pub meshes: Vec<MeshInstance>,
    /// The tree.
    pub tree: TreeLines<'a>,
    /// A band under the tree's lines, if any.
    pub tree_outline: Option<TreeOutline>,
    /// Other lines (grid, cables, the path), drawn after the tree in this order.
    pub lines: Vec<LineBatch>,
    /// The 2-D overlay, if any.
    pub overlay: Option<Overlay>,
}
