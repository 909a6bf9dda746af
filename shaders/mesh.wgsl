// The per-frame values every pipeline reads (src/render/renderer.rs, `Globals`).
struct Globals {
    clip_from_world: mat4x4<f32>,
    // xyz: the eye (world); w unused.
    eye: vec4<f32>,
    // xyz: unit vector towards the light; w unused.
    light_towards: vec4<f32>,
    // x, y: the target's size in pixels; z, w: the tree's value range (low, high).
    viewport_and_tree_range: vec4<f32>,
    // x: the tree's width in pixels; y: a depth bias for lines (clip-space z, times w);
    // z: the width of the band under the tree in pixels (0: none).
    tree_width_and_bias: vec4<f32>,
    // The colour of the band under the tree (linear).
    tree_outline_color: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

// Lit meshes: a directional light, a sky/ground hemisphere fill, two-sided. The colour is the
// instance's times the vertex's (white for geometries without per-vertex colours).

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(10) color: vec4<f32>,
};

struct InstanceIn {
    @location(2) model_0: vec4<f32>,
    @location(3) model_1: vec4<f32>,
    @location(4) model_2: vec4<f32>,
    @location(5) model_3: vec4<f32>,
    @location(6) normal_0: vec4<f32>,
    @location(7) normal_1: vec4<f32>,
    @location(8) normal_2: vec4<f32>,
    @location(9) color: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) color: vec4<f32>,
};

@vertex
fn vs_mesh(v: VertexIn, i: InstanceIn) -> VertexOut {
    let world_from_model = mat4x4<f32>(i.model_0, i.model_1, i.model_2, i.model_3);
    let normal_from_model = mat3x3<f32>(i.normal_0.xyz, i.normal_1.xyz, i.normal_2.xyz);
    var out: VertexOut;
    out.clip = globals.clip_from_world * world_from_model * vec4<f32>(v.position, 1.0);
    out.normal = normal_from_model * v.normal;
    out.color = i.color * v.color;
    return out;
}

@fragment
fn fs_mesh(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var n = normalize(in.normal);
    if !front {
        n = -n;
    }
    let sun = max(dot(n, globals.light_towards.xyz), 0.0);
    let sky = 0.5 + 0.5 * n.z;
    let light = 0.22 + 0.18 * sky + 0.7 * sun;
    return vec4<f32>(in.color.rgb * light, in.color.a);
}
