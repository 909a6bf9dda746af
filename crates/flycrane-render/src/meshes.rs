//! Lit triangle meshes (`shaders/mesh.wgsl`): the opaque and the translucent pipeline, the
//! cache of uploaded geometries (each [`Geometry`] uploaded once, kept while a frame still
//! names it, its vertices interleaved as position, normal and colour — white where the
//! geometry has no per-vertex colours) and the per-frame instance buffer. Opaque instances are drawn grouped by
//! geometry, one instanced call each; translucent ones after everything else, back to front,
//! without writing depth.

use super::frame::{Geometry, MeshInstance};
use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Vec3};
use std::collections::HashMap;
use std::sync::{Arc, Weak};

/// One instance as the shader reads it (128 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct GpuInstance {
    world_from_model: [[f32; 4]; 4],
    normal_from_model: [[f32; 4]; 3],
    color: [f32; 4],
}

impl GpuInstance {
    fn new(m: &MeshInstance) -> Self {
        let normal = Mat3::from_mat4(m.world_from_model).inverse().transpose();
        let col = |v: Vec3| v.extend(0.0).to_array();
        Self {
            world_from_model: m.world_from_model.to_cols_array_2d(),
            normal_from_model: [col(normal.x_axis), col(normal.y_axis), col(normal.z_axis)],
            color: m.color,
        }
    }
}

/// One vertex as the shader reads it (40 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct GpuVertex {
    position: [f32; 3],
    normal: [f32; 3],
    color: [f32; 4],
}

/// The colour of a vertex that has none: the instance's colour shows unchanged.
const WHITE: [f32; 4] = [1.0; 4];

struct Uploaded {
    geometry: Weak<Geometry>,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
}

/// A draw call: a geometry's instances.
struct Draw {
    key: usize,
    instances: std::ops::Range<u32>,
    translucent: bool,
}

/// The mesh pipelines and their buffers.
pub struct Meshes {
    opaque: wgpu::RenderPipeline,
    translucent: wgpu::RenderPipeline,
    cache: HashMap<usize, Uploaded>,
    instances: Option<(wgpu::Buffer, u64)>,
    draws: Vec<Draw>,
}

fn key(g: &Arc<Geometry>) -> usize {
    Arc::as_ptr(g) as usize
}

impl Meshes {
    /// Pipelines for `format` with `samples` MSAA samples and a depth buffer.
    pub fn new(
        device: &wgpu::Device,
        layout: &wgpu::PipelineLayout,
        format: wgpu::TextureFormat,
        samples: u32,
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mesh.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../../shaders/mesh.wgsl").into()),
        });
        let vertex_attributes =
            wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 10 => Float32x4];
        let instance_attributes = wgpu::vertex_attr_array![
            2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
            6 => Float32x4, 7 => Float32x4, 8 => Float32x4, 9 => Float32x4
        ];
        let make = |label: &str, translucent: bool| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_mesh"),
                    compilation_options: Default::default(),
                    buffers: &[
                        Some(wgpu::VertexBufferLayout {
                            array_stride: std::mem::size_of::<GpuVertex>() as u64,
                            step_mode: wgpu::VertexStepMode::Vertex,
                            attributes: &vertex_attributes,
                        }),
                        Some(wgpu::VertexBufferLayout {
                            array_stride: std::mem::size_of::<GpuInstance>() as u64,
                            step_mode: wgpu::VertexStepMode::Instance,
                            attributes: &instance_attributes,
                        }),
                    ],
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    front_face: wgpu::FrontFace::Ccw,
                    // Meshes from files may be wound either way: opaque ones are two-sided.
                    cull_mode: translucent.then_some(wgpu::Face::Back),
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: super::gpu::DEPTH_FORMAT,
                    depth_write_enabled: Some(!translucent),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: samples,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fs_mesh"),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: Some(if translucent {
                            wgpu::BlendState::ALPHA_BLENDING
                        } else {
                            wgpu::BlendState::REPLACE
                        }),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        Self {
            opaque: make("opaque meshes", false),
            translucent: make("translucent meshes", true),
            cache: HashMap::new(),
            instances: None,
            draws: Vec::new(),
        }
    }

    /// Geometries held on the GPU.
    pub fn cached_geometries(&self) -> usize {
        self.cache.len()
    }

    fn upload(device: &wgpu::Device, queue: &wgpu::Queue, g: &Arc<Geometry>) -> Uploaded {
        let vertices: Vec<GpuVertex> = g
            .positions
            .iter()
            .zip(&g.normals)
            .enumerate()
            .map(|(k, (&position, &normal))| GpuVertex {
                position,
                normal,
                color: g.colors.get(k).copied().unwrap_or(WHITE),
            })
            .collect();
        let make = |label, bytes: &[u8], usage| {
            let size = (bytes.len() as u64).max(4).next_multiple_of(4);
            let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage: usage | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            if !bytes.is_empty() {
                queue.write_buffer(&buffer, 0, bytes);
            }
            buffer
        };
        Uploaded {
            geometry: Arc::downgrade(g),
            vertices: make(
                "mesh vertices",
                bytemuck::cast_slice(&vertices),
                wgpu::BufferUsages::VERTEX,
            ),
            indices: make(
                "mesh indices",
                bytemuck::cast_slice(&g.indices),
                wgpu::BufferUsages::INDEX,
            ),
            index_count: g.indices.len() as u32,
        }
    }

    /// Uploads new geometries and this frame's instances; `eye` orders the translucent ones.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        meshes: &[MeshInstance],
        eye: Vec3,
    ) {
        self.draws.clear();
        for m in meshes {
            let k = key(&m.geometry);
            let fresh = self.cache.get(&k).is_some_and(|u| {
                u.geometry
                    .upgrade()
                    .is_some_and(|g| Arc::ptr_eq(&g, &m.geometry))
            });
            if !fresh {
                self.cache
                    .insert(k, Self::upload(device, queue, &m.geometry));
            }
        }
        self.cache.retain(|_, u| u.geometry.strong_count() > 0);

        let mut opaque: Vec<&MeshInstance> = meshes.iter().filter(|m| m.color[3] >= 1.0).collect();
        opaque.sort_by_key(|m| key(&m.geometry));
        let mut translucent: Vec<(f32, &MeshInstance)> = meshes
            .iter()
            .filter(|m| m.color[3] < 1.0)
            .map(|m| (m.world_from_model.w_axis.truncate().distance(eye), m))
            .collect();
        translucent.sort_by(|a, b| b.0.total_cmp(&a.0));

        let mut gpu = Vec::with_capacity(meshes.len());
        for m in &opaque {
            let k = key(&m.geometry);
            let at = gpu.len() as u32;
            gpu.push(GpuInstance::new(m));
            match self.draws.last_mut() {
                Some(d) if d.key == k && !d.translucent => d.instances.end = at + 1,
                _ => self.draws.push(Draw {
                    key: k,
                    instances: at..at + 1,
                    translucent: false,
                }),
            }
        }
        for (_, m) in &translucent {
            let at = gpu.len() as u32;
            gpu.push(GpuInstance::new(m));
            self.draws.push(Draw {
                key: key(&m.geometry),
                instances: at..at + 1,
                translucent: true,
            });
        }
        if gpu.is_empty() {
            return;
        }
        let size = (gpu.len() * std::mem::size_of::<GpuInstance>()) as u64;
        if self.instances.as_ref().is_none_or(|(_, s)| *s < size) {
            let capacity = size.next_power_of_two();
            let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("mesh instances"),
                size: capacity,
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            self.instances = Some((buffer, capacity));
        }
        if let Some((buffer, _)) = &self.instances {
            queue.write_buffer(buffer, 0, bytemuck::cast_slice(&gpu));
        }
    }

    fn draw(&self, pass: &mut wgpu::RenderPass<'_>, translucent: bool) {
        let Some((instances, _)) = &self.instances else {
            return;
        };
        pass.set_pipeline(if translucent {
            &self.translucent
        } else {
            &self.opaque
        });
        pass.set_vertex_buffer(1, instances.slice(..));
        for d in self.draws.iter().filter(|d| d.translucent == translucent) {
            let Some(u) = self.cache.get(&d.key) else {
                continue;
            };
            if u.index_count == 0 {
                continue;
            }
            pass.set_vertex_buffer(0, u.vertices.slice(..));
            pass.set_index_buffer(u.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..u.index_count, 0, d.instances.clone());
        }
    }

    /// Draws the opaque instances.
    pub fn draw_opaque(&self, pass: &mut wgpu::RenderPass<'_>) {
        self.draw(pass, false);
    }

    /// Draws the translucent instances, back to front.
    pub fn draw_translucent(&self, pass: &mut wgpu::RenderPass<'_>) {
        self.draw(pass, true);
    }
}
