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
    // z: the width of the band under the tree in pixels (0: none); w: the tree's opacity.
    tree_width_and_bias: vec4<f32>,
    // The colour of the band under the tree (linear).
    tree_outline_color: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

// Screen-space thick lines: each segment is one instance, a quad of six vertices widened in
// pixels after projection (clipped at the near plane first). `vs_lines` takes a colour per
// end; `vs_tree` takes a value per end and colours it through viridis here, so that the tree's
// buffer only grows and never needs recolouring when its cost range moves.

// Viridis at 0, 0.1, ..., 1 (sRGB); the same table as src/render/colormap.rs.
const VIRIDIS = array<vec3<f32>, 11>(
    vec3<f32>(0.2667, 0.0039, 0.3294),
    vec3<f32>(0.2824, 0.1412, 0.4588),
    vec3<f32>(0.2549, 0.2667, 0.5294),
    vec3<f32>(0.2078, 0.3725, 0.5529),
    vec3<f32>(0.1647, 0.4706, 0.5569),
    vec3<f32>(0.1294, 0.5686, 0.5490),
    vec3<f32>(0.1333, 0.6588, 0.5176),
    vec3<f32>(0.2667, 0.7490, 0.4392),
    vec3<f32>(0.4784, 0.8196, 0.3176),
    vec3<f32>(0.7412, 0.8745, 0.1490),
    vec3<f32>(0.9922, 0.9059, 0.1451)
);

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let low = c / 12.92;
    let high = pow((c + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4));
    return select(high, low, c <= vec3<f32>(0.04045));
}

fn viridis(t_in: f32) -> vec3<f32> {
    let t = clamp(t_in, 0.0, 1.0);
    let x = t * 10.0;
    let k = min(u32(floor(x)), 9u);
    let f = x - f32(k);
    var table = VIRIDIS;
    return srgb_to_linear(mix(table[k], table[k + 1u], f));
}

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

struct Corner {
    clip: vec4<f32>,
    // 0 at end a, 1 at end b.
    end: f32,
};

// Corner `vid` (0..6) of the quad around a-b, `wa` and `wb` pixels wide.
fn corner(pa: vec3<f32>, pb: vec3<f32>, wa: f32, wb: f32, vid: u32) -> Corner {
    var ca = globals.clip_from_world * vec4<f32>(pa, 1.0);
    var cb = globals.clip_from_world * vec4<f32>(pb, 1.0);
    var out: Corner;
    if ca.z < 0.0 && cb.z < 0.0 {
        // Wholly in front of the near plane: a point outside the clip volume.
        out.clip = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        out.end = 0.0;
        return out;
    }
    if ca.z < 0.0 {
        ca = mix(ca, cb, ca.z / (ca.z - cb.z));
    }
    if cb.z < 0.0 {
        cb = mix(cb, ca, cb.z / (cb.z - ca.z));
    }
    let half_px = globals.viewport_and_tree_range.xy * 0.5;
    let sa = ca.xy / ca.w * half_px;
    let sb = cb.xy / cb.w * half_px;
    var dir = sb - sa;
    let len = length(dir);
    if len < 1e-6 {
        dir = vec2<f32>(1.0, 0.0);
    } else {
        dir = dir / len;
    }
    let across = vec2<f32>(-dir.y, dir.x);
    // (end, side) of the six corners of two triangles: ends (0, 1, 1, 0, 1, 0) and sides
    // (-1, -1, 1, -1, 1, 1), as bit masks (an indexed local array is slow on software
    // renderers, which copy it for every vertex).
    let end = f32((0x16u >> vid) & 1u);
    let side = select(-1.0, 1.0, ((0x34u >> vid) & 1u) == 1u);
    let width = mix(wa, wb, end);
    let along = select(-1.0, 1.0, end > 0.5);
    let offset_px = (across * side + dir * along) * (0.5 * width);
    var c = select(ca, cb, end > 0.5);
    c = vec4<f32>(c.xy + offset_px / half_px * c.w, c.z - globals.tree_width_and_bias.y * c.w, c.w);
    out.clip = c;
    out.end = end;
    return out;
}

struct LineIn {
    @location(0) a_position: vec3<f32>,
    @location(1) a_width: f32,
    @location(2) a_color: vec4<f32>,
    @location(3) b_position: vec3<f32>,
    @location(4) b_width: f32,
    @location(5) b_color: vec4<f32>,
};

@vertex
fn vs_lines(@builtin(vertex_index) vid: u32, s: LineIn) -> VertexOut {
    let k = corner(s.a_position, s.b_position, s.a_width, s.b_width, vid);
    var out: VertexOut;
    out.clip = k.clip;
    out.color = mix(s.a_color, s.b_color, k.end);
    return out;
}

struct TreeIn {
    @location(0) a_position: vec3<f32>,
    @location(1) a_value: f32,
    @location(2) b_position: vec3<f32>,
    @location(3) b_value: f32,
};

@vertex
fn vs_tree(@builtin(vertex_index) vid: u32, s: TreeIn) -> VertexOut {
    let w = globals.tree_width_and_bias.x;
    let k = corner(s.a_position, s.b_position, w, w, vid % 6u);
    let low = globals.viewport_and_tree_range.z;
    let high = globals.viewport_and_tree_range.w;
    let value = mix(s.a_value, s.b_value, k.end);
    var t = 0.5;
    if high > low {
        t = (value - low) / (high - low);
    }
    var out: VertexOut;
    out.clip = k.clip;
    out.color = vec4<f32>(viridis(t), globals.tree_width_and_bias.w);
    return out;
}

// The band under the tree: the same segments, wider, in one colour.
@vertex
fn vs_tree_outline(@builtin(vertex_index) vid: u32, s: TreeIn) -> VertexOut {
    let w = globals.tree_width_and_bias.z;
    let k = corner(s.a_position, s.b_position, w, w, vid % 6u);
    var out: VertexOut;
    out.clip = k.clip;
    out.color = globals.tree_outline_color;
    return out;
}

@fragment
fn fs_lines(in: VertexOut) -> @location(0) vec4<f32> {
    return in.color;
}
