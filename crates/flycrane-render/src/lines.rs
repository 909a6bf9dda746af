//! Screen-space thick lines (`shaders/lines.wgsl`): each segment one instance of a six-vertex
//! quad, so widths are in pixels and the path can be drawn thicker than the tree. It owns the
//! two line pipelines (coloured segments; tree segments coloured by value through viridis on
//! the GPU), the per-frame buffer of coloured segments, and the tree's append-only buffer
//! ([`TreeBuffer`]): the tree is one draw call and grows by one `write_buffer` per batch of
//! new segments, its capacity doubling when full (the old contents copied on the GPU, never
//! uploaded again).

use super::frame::{LineSegment, TreeLines, TreeSegment};

/// Segments the tree's buffer holds at first.
pub const TREE_INITIAL_CAPACITY: u64 = 1024;

/// The tree's GPU buffer: holds `len` segments in room for `capacity`, and counts the
/// uploads it made, so tests can check that appending is one write.
pub struct TreeBuffer {
    buffer: wgpu::Buffer,
    capacity: u64,
    len: u64,
    id: Option<u64>,
    writes: u64,
    /// Entries of [`TreeLines::rewritten`] applied.
    rewrites_seen: usize,
    grows: u64,
    /// Counts the changes other than appending (a clear, a rewrite): what the tree's layer
    /// drew from is stale when it moved.
    generation: u64,
}

impl TreeBuffer {
    const STRIDE: u64 = std::mem::size_of::<TreeSegment>() as u64;
    /// Copies of each segment held: one (an instance of the quad) or, in the browser, six
    /// (one per corner: drawn without instancing, since a software WebGL renderer such as
    /// SwiftShader sets up every instance as a draw of its own, which made a 30,000-node
    /// tree take over a second a frame).
    const REPEAT: u64 = if cfg!(target_arch = "wasm32") { 6 } else { 1 };
    /// Bytes per segment held.
    const SPAN: u64 = Self::STRIDE * Self::REPEAT;

    /// `segments` as the buffer holds them ([`Self::REPEAT`] copies of each).
    fn held(segments: &[TreeSegment]) -> std::borrow::Cow<'_, [TreeSegment]> {
        if Self::REPEAT == 1 {
            return segments.into();
        }
        let copies = segments
            .iter()
            .flat_map(|s| std::iter::repeat_n(*s, Self::REPEAT as usize));
        copies.collect::<Vec<_>>().into()
    }

    /// An empty buffer with room for `capacity` segments (at least 1).
    pub fn new(device: &wgpu::Device, capacity: u64) -> Self {
        let capacity = capacity.max(1);
        Self {
            buffer: Self::allocate(device, capacity),
            capacity,
            len: 0,
            id: None,
            writes: 0,
            rewrites_seen: 0,
            grows: 0,
            generation: 0,
        }
    }

    fn allocate(device: &wgpu::Device, capacity: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("tree segments"),
            size: capacity * Self::SPAN,
            usage: wgpu::BufferUsages::VERTEX
                | wgpu::BufferUsages::COPY_DST
                | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        })
    }

    /// Segments held.
    pub fn len(&self) -> u64 {
        self.len
    }

    /// True when it holds nothing.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Segments it has room for.
    pub fn capacity(&self) -> u64 {
        self.capacity
    }

    /// `queue.write_buffer` calls made so far.
    pub fn writes(&self) -> u64 {
        self.writes
    }

    /// Times the capacity grew.
    pub fn grows(&self) -> u64 {
        self.grows
    }

    /// The buffer, for drawing its first [`Self::len`] segments.
    pub fn buffer(&self) -> &wgpu::Buffer {
        &self.buffer
    }

    /// Forgets what it holds (the capacity stays).
    pub fn clear(&mut self) {
        self.len = 0;
        self.id = None;
        self.rewrites_seen = 0;
        self.generation += 1;
    }

    /// Changes other than appending so far: the segments below [`Self::len`] are the same
    /// as at an earlier call while this is.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Brings the buffer up to `tree`: rewrites the held segments rewritten since the last
    /// sync, then appends the segments past those it holds; starts over for another tree
    /// (another `id`) or a shorter list.
    pub fn sync(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, tree: &TreeLines<'_>) {
        if self.id != Some(tree.id)
            || (tree.segments.len() as u64) < self.len
            || tree.rewritten.len() < self.rewrites_seen
        {
            self.clear();
            self.id = Some(tree.id);
            self.rewrites_seen = tree.rewritten.len();
        }
        let held = self.len as usize;
        self.rewrite(queue, tree, held);
        self.append(device, queue, &tree.segments[held..]);
    }

    /// Writes again the held segments (below `held`) that `tree` rewrote since the last
    /// sync: one `write_buffer` per run of consecutive indices.
    fn rewrite(&mut self, queue: &wgpu::Queue, tree: &TreeLines<'_>, held: usize) {
        let mut dirty: Vec<u32> = tree.rewritten[self.rewrites_seen..]
            .iter()
            .copied()
            .filter(|&i| (i as usize) < held)
            .collect();
        self.rewrites_seen = tree.rewritten.len();
        dirty.sort_unstable();
        dirty.dedup();
        let mut k = 0;
        while k < dirty.len() {
            let start = dirty[k] as usize;
            let mut end = start + 1;
            while k + 1 < dirty.len() && dirty[k + 1] as usize == end {
                k += 1;
                end += 1;
            }
            k += 1;
            queue.write_buffer(
                &self.buffer,
                start as u64 * Self::SPAN,
                bytemuck::cast_slice(&Self::held(&tree.segments[start..end])),
            );
            self.writes += 1;
            self.generation += 1;
        }
    }

    /// The capacity that holds `needed` segments, doubling from `capacity`.
    pub fn grown_capacity(capacity: u64, needed: u64) -> u64 {
        let mut c = capacity.max(1);
        while c < needed {
            c *= 2;
        }
        c
    }

    /// Appends `segments`: one `write_buffer` at the end of what it holds (none for an empty
    /// slice). When they do not fit, the capacity doubles (as often as needed) first, into a
    /// new buffer that the old contents are copied into on the GPU.
    pub fn append(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, segments: &[TreeSegment]) {
        if segments.is_empty() {
            return;
        }
        let needed = self.len + segments.len() as u64;
        if needed > self.capacity {
            let capacity = Self::grown_capacity(self.capacity, needed);
            let buffer = Self::allocate(device, capacity);
            if self.len > 0 {
                let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("tree buffer growth"),
                });
                encoder.copy_buffer_to_buffer(&self.buffer, 0, &buffer, 0, self.len * Self::SPAN);
                queue.submit([encoder.finish()]);
            }
            self.buffer = buffer;
            self.capacity = capacity;
            self.grows += 1;
        }
        queue.write_buffer(
            &self.buffer,
            self.len * Self::SPAN,
            bytemuck::cast_slice(&Self::held(segments)),
        );
        self.writes += 1;
        self.len = needed;
    }
}

/// The line pipelines and the per-frame segment buffer.
pub struct Lines {
    colored: wgpu::RenderPipeline,
    colored_no_depth_write: wgpu::RenderPipeline,
    tree_pipeline: wgpu::RenderPipeline,
    /// The tree drawn faint (alpha below 1): it writes no depth.
    faint_tree_pipeline: wgpu::RenderPipeline,
    tree_outline_pipeline: wgpu::RenderPipeline,
    frame_buffer: Option<(wgpu::Buffer, u64)>,
    /// The tree's buffer.
    pub tree: TreeBuffer,
    /// Ranges of the frame buffer to draw, in order, and whether each writes depth.
    ranges: Vec<(std::ops::Range<u32>, bool)>,
    /// This frame's tree is faint (drawn with `faint_tree_pipeline`).
    tree_faint: bool,
}

fn instance_layout(
    stride: u64,
    attributes: &[wgpu::VertexAttribute],
) -> wgpu::VertexBufferLayout<'_> {
    wgpu::VertexBufferLayout {
        array_stride: stride,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes,
    }
}

/// The tree buffer's layout: per instance, or per vertex where it holds six copies of each
/// segment ([`TreeBuffer::REPEAT`]).
fn tree_layout(attributes: &[wgpu::VertexAttribute]) -> wgpu::VertexBufferLayout<'_> {
    wgpu::VertexBufferLayout {
        step_mode: if TreeBuffer::REPEAT == 1 {
            wgpu::VertexStepMode::Instance
        } else {
            wgpu::VertexStepMode::Vertex
        },
        ..instance_layout(TreeBuffer::STRIDE, attributes)
    }
}

impl Lines {
    /// Pipelines for `format` with `samples` MSAA samples and a depth buffer.
    pub fn new(
        device: &wgpu::Device,
        layout: &wgpu::PipelineLayout,
        format: wgpu::TextureFormat,
        samples: u32,
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("lines.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../../shaders/lines.wgsl").into()),
        });
        let line_attributes = wgpu::vertex_attr_array![
            0 => Float32x3, 1 => Float32, 2 => Float32x4,
            3 => Float32x3, 4 => Float32, 5 => Float32x4
        ];
        let tree_attributes = wgpu::vertex_attr_array![
            0 => Float32x3, 1 => Float32, 2 => Float32x3, 3 => Float32
        ];
        let make =
            |label: &str, entry: &str, buffer: wgpu::VertexBufferLayout<'_>, writes_depth: bool| {
                device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                    label: Some(label),
                    layout: Some(layout),
                    vertex: wgpu::VertexState {
                        module: &module,
                        entry_point: Some(entry),
                        compilation_options: Default::default(),
                        buffers: &[Some(buffer)],
                    },
                    primitive: wgpu::PrimitiveState {
                        topology: wgpu::PrimitiveTopology::TriangleList,
                        cull_mode: None,
                        ..Default::default()
                    },
                    depth_stencil: Some(wgpu::DepthStencilState {
                        format: super::gpu::DEPTH_FORMAT,
                        depth_write_enabled: Some(writes_depth),
                        depth_compare: Some(wgpu::CompareFunction::LessEqual),
                        stencil: Default::default(),
                        bias: Default::default(),
                    }),
                    multisample: wgpu::MultisampleState {
                        count: samples,
                        ..Default::default()
                    },
                    fragment: Some(wgpu::FragmentState {
                        module: &module,
                        entry_point: Some("fs_lines"),
                        compilation_options: Default::default(),
                        targets: &[Some(wgpu::ColorTargetState {
                            format,
                            blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                            write_mask: wgpu::ColorWrites::ALL,
                        })],
                    }),
                    multiview_mask: None,
                    cache: None,
                })
            };
        let line_layout =
            || instance_layout(std::mem::size_of::<LineSegment>() as u64, &line_attributes);
        let colored = make("lines", "vs_lines", line_layout(), true);
        let colored_no_depth_write =
            make("lines (no depth write)", "vs_lines", line_layout(), false);
        let tree_pipeline = make("tree", "vs_tree", tree_layout(&tree_attributes), true);
        let faint_tree_pipeline = make(
            "faint tree",
            "vs_tree",
            tree_layout(&tree_attributes),
            false,
        );
        let tree_outline_pipeline = make(
            "tree outline",
            "vs_tree_outline",
            tree_layout(&tree_attributes),
            false,
        );
        Self {
            colored,
            colored_no_depth_write,
            tree_pipeline,
            faint_tree_pipeline,
            tree_outline_pipeline,
            frame_buffer: None,
            tree: TreeBuffer::new(device, TREE_INITIAL_CAPACITY),
            ranges: Vec::new(),
            tree_faint: false,
        }
    }

    /// Uploads this frame's coloured segments (batches in order, each with whether it writes
    /// depth) and brings the tree's
    /// buffer up to `tree`.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        batches: &[(&[LineSegment], bool)],
        tree: &TreeLines<'_>,
    ) {
        self.tree.sync(device, queue, tree);
        self.tree_faint = tree.alpha < 1.0;
        self.ranges.clear();
        let total: usize = batches.iter().map(|(b, _)| b.len()).sum();
        if total == 0 {
            return;
        }
        let stride = std::mem::size_of::<LineSegment>() as u64;
        let size = total as u64 * stride;
        let fits = self.frame_buffer.as_ref().is_some_and(|(_, s)| *s >= size);
        if !fits {
            let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("frame lines"),
                size: size.next_power_of_two(),
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            self.frame_buffer = Some((buffer, size.next_power_of_two()));
        }
        let mut all = Vec::with_capacity(total);
        for (b, writes_depth) in batches {
            let start = all.len() as u32;
            all.extend_from_slice(b);
            self.ranges.push((start..all.len() as u32, *writes_depth));
        }
        if let Some((buffer, _)) = &self.frame_buffer {
            queue.write_buffer(buffer, 0, bytemuck::cast_slice(&all));
        }
    }

    /// Draws the tree (one call), after its outline (a second call from the same buffer,
    /// writing no depth) when `outline`.
    pub fn draw_tree(&self, pass: &mut wgpu::RenderPass<'_>, outline: bool) {
        self.draw_tree_from(pass, outline, 0);
    }

    /// Draws the tree's segments from `first` on (with `outline`, their outline first).
    pub fn draw_tree_from(&self, pass: &mut wgpu::RenderPass<'_>, outline: bool, first: u64) {
        let len = self.tree.len();
        if first >= len {
            return;
        }
        pass.set_vertex_buffer(0, self.tree.buffer().slice(..len * TreeBuffer::SPAN));
        let (vertices, instances) = if TreeBuffer::REPEAT == 1 {
            (0..6, first as u32..len as u32)
        } else {
            ((first * 6) as u32..(len * 6) as u32, 0..1)
        };
        if outline {
            pass.set_pipeline(&self.tree_outline_pipeline);
            pass.draw(vertices.clone(), instances.clone());
        }
        pass.set_pipeline(if self.tree_faint {
            &self.faint_tree_pipeline
        } else {
            &self.tree_pipeline
        });
        pass.draw(vertices, instances);
    }

    /// Draws the coloured batches, in order.
    pub fn draw_batches(&self, pass: &mut wgpu::RenderPass<'_>) {
        let Some((buffer, _)) = &self.frame_buffer else {
            return;
        };
        if self.ranges.is_empty() {
            return;
        }
        pass.set_vertex_buffer(0, buffer.slice(..));
        for (r, writes_depth) in &self.ranges {
            if !r.is_empty() {
                pass.set_pipeline(if *writes_depth {
                    &self.colored
                } else {
                    &self.colored_no_depth_write
                });
                pass.draw(0..6, r.clone());
            }
        }
    }
}
