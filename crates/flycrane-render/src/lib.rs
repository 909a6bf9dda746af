//! The wgpu renderer: draws a [`FrameDesc`] (meshes with transforms and colours, line
//! batches, the tree, an overlay) offscreen or, in the viewer, into a window's surface. It
//! knows nothing of planning, scenes or FlyCranes: `app` turns those into a frame description.
//!
//! Pipeline, per frame: the CPU-side [`FrameDesc`] → [`Renderer::render`] uploads what changed
//! (new geometries, this frame's instances and lines, the tree's new segments — one
//! `write_buffer`) → one 3-D pass with depth and MSAA 4× resolved into the target's sRGB view
//! → the egui overlay over it. [`offscreen`] adds the texture and the read-back to an image.
//!
//! | module | owns |
//! |---|---|
//! | [`frame`] | the frame description: plain data, linear colours |
//! | [`camera`] | orbit, pan, zoom, fit to a box; view, projection, world → pixel |
//! | [`colormap`] | viridis on a log scale, the tension-margin ramp, sRGB ↔ linear |
//! | [`palette`] | the colours every kind of scene shares: sky, start and goal ghosts, path |
//! | [`primitives`] | box, sphere, cylinder, capsule, disc, prism, quadrotor, grid geometry |
//! | [`height_field`] | a grid of heights and colours → a coloured surface, raised walls, a skirt |
//! | [`gpu`] | instance, adapter, device; the renderer's errors |
//! | [`meshes`] | lit meshes (per-vertex colours optional): pipelines, geometry cache, instances, translucency |
//! | [`lines`] | screen-space thick lines; the tree's append-only buffer |
//! | [`overlay`] | the egui panel drawn into the same image |
//! | [`renderer`] | the frame's passes, the MSAA and depth targets |
//! | [`offscreen`] | render to a texture; headless rendering |
//! | [`readback`] | a texture copied back to an image, waited for or polled (the browser's WebGPU) |
//! | [`compare`] | two frames rendered headless and joined side by side |
//!
//! Shaders are WGSL in `shaders/`, embedded with `include_str!`.

pub mod camera;
pub mod colormap;
pub mod compare;
pub mod frame;
pub mod gpu;
pub mod height_field;
pub mod lines;
pub mod meshes;
pub mod offscreen;
pub mod overlay;
pub mod palette;
pub mod primitives;
pub mod readback;
pub mod renderer;
pub mod tree_layer;

pub use camera::Camera;
pub use frame::{
    FrameDesc, Geometry, LineBatch, LineSegment, MeshInstance, Overlay, TreeLines, TreeOutline,
    TreeSegment,
};
pub use gpu::{Gpu, RenderError};
pub use height_field::{HeightField, HeightFieldError, HeightFieldMeshes};
pub use offscreen::Headless;
pub use renderer::{RenderTarget, Renderer};
