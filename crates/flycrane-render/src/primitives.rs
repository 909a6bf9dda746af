//! Geometry for the shapes scenes and FlyCranes are made of: box, sphere, cylinder, capsule
//! (axis Z, as scene files define them), disc, a prism over a polygon (the platform), a flat
//! rectangle (the ground), a triangle soup with flat normals (OBJ meshes), and the ground grid
//! as line segments. Every closed shape is wound counter-clockwise seen from outside.

use super::frame::{Geometry, LineSegment, Rgba};
use glam::Vec3;
use std::f32::consts::{PI, TAU};

/// Segments around a round shape.
const ROUND: usize = 32;
/// Rings from pole to pole of a sphere.
const RINGS: usize = 16;

/// Adds a flat triangle (its own three vertices, its face normal).
fn flat_triangle(g: &mut Geometry, a: Vec3, b: Vec3, c: Vec3) {
    let n = (b - a).cross(c - a).normalize_or_zero();
    let base = g.positions.len() as u32;
    for p in [a, b, c] {
        g.positions.push(p.to_array());
        g.normals.push(n.to_array());
    }
    g.indices.extend([base, base + 1, base + 2]);
}

/// Adds a flat quad `a b c d` (counter-clockwise seen from the side its normal faces).
pub(crate) fn flat_quad(g: &mut Geometry, a: Vec3, b: Vec3, c: Vec3, d: Vec3) {
    let n = (b - a).cross(c - a).normalize_or_zero();
    let base = g.positions.len() as u32;
    for p in [a, b, c, d] {
        g.positions.push(p.to_array());
        g.normals.push(n.to_array());
    }
    g.indices
        .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
}

/// A box centred at the origin.
pub fn cuboid(half: Vec3) -> Geometry {
    let mut g = Geometry::default();
    let p = |x: f32, y: f32, z: f32| Vec3::new(x * half.x, y * half.y, z * half.z);
    // Each face: its four corners counter-clockwise seen from outside.
    flat_quad(
        &mut g,
        p(1., -1., -1.),
        p(1., 1., -1.),
        p(1., 1., 1.),
        p(1., -1., 1.),
    );
    flat_quad(
        &mut g,
        p(-1., 1., -1.),
        p(-1., -1., -1.),
        p(-1., -1., 1.),
        p(-1., 1., 1.),
    );
    flat_quad(
        &mut g,
        p(1., 1., -1.),
        p(-1., 1., -1.),
        p(-1., 1., 1.),
        p(1., 1., 1.),
    );
    flat_quad(
        &mut g,
        p(-1., -1., -1.),
        p(1., -1., -1.),
        p(1., -1., 1.),
        p(-1., -1., 1.),
    );
    flat_quad(
        &mut g,
        p(-1., -1., 1.),
        p(1., -1., 1.),
        p(1., 1., 1.),
        p(-1., 1., 1.),
    );
    flat_quad(
        &mut g,
        p(-1., 1., -1.),
        p(1., 1., -1.),
        p(1., -1., -1.),
        p(-1., -1., -1.),
    );
    g
}

/// A surface of revolution about Z from a profile of (radius, z, normal in the r-z plane),
/// ordered from bottom to top, with smooth normals.
fn revolve(profile: &[(f32, f32, [f32; 2])]) -> Geometry {
    let mut g = Geometry::default();
    for &(r, z, [nr, nz]) in profile {
        for k in 0..=ROUND {
            let a = TAU * k as f32 / ROUND as f32;
            let (s, c) = a.sin_cos();
            g.positions.push([r * c, r * s, z]);
            g.normals
                .push(Vec3::new(nr * c, nr * s, nz).normalize_or_zero().to_array());
        }
    }
    let row = (ROUND + 1) as u32;
    for i in 0..profile.len().saturating_sub(1) as u32 {
        for k in 0..ROUND as u32 {
            let (a, b) = (i * row + k, i * row + k + 1);
            let (c, d) = (a + row, b + row);
            g.indices.extend([a, b, d, a, d, c]);
        }
    }
    g
}

/// Adds a flat disc at height `z` facing +Z (`up`) or −Z.
fn cap(g: &mut Geometry, radius: f32, z: f32, up: bool) {
    let n = if up {
        [0.0, 0.0, 1.0]
    } else {
        [0.0, 0.0, -1.0]
    };
    let centre = g.positions.len() as u32;
    g.positions.push([0.0, 0.0, z]);
    g.normals.push(n);
    for k in 0..ROUND {
        let a = TAU * k as f32 / ROUND as f32;
        g.positions.push([radius * a.cos(), radius * a.sin(), z]);
        g.normals.push(n);
    }
    for k in 0..ROUND as u32 {
        let (a, b) = (centre + 1 + k, centre + 1 + (k + 1) % ROUND as u32);
        if up {
            g.indices.extend([centre, a, b]);
        } else {
            g.indices.extend([centre, b, a]);
        }
    }
}

/// Appends `other` to `g`.
fn append(g: &mut Geometry, other: Geometry) {
    let base = g.positions.len() as u32;
    g.positions.extend(other.positions);
    g.normals.extend(other.normals);
    g.indices
        .extend(other.indices.into_iter().map(|i| i + base));
}

/// A sphere centred at the origin.
pub fn sphere(radius: f32) -> Geometry {
    let profile: Vec<_> = (0..=RINGS)
        .map(|i| {
            let polar = PI * (1.0 - i as f32 / RINGS as f32);
            let (mut s, c) = polar.sin_cos();
            if i == 0 || i == RINGS {
                s = 0.0;
            }
            (radius * s, radius * c, [s, c])
        })
        .collect();
    revolve(&profile)
}

/// A closed cylinder, axis Z, from `-half_height` to `half_height`.
pub fn cylinder(radius: f32, half_height: f32) -> Geometry {
    let mut g = revolve(&[
        (radius, -half_height, [1.0, 0.0]),
        (radius, half_height, [1.0, 0.0]),
    ]);
    cap(&mut g, radius, half_height, true);
    cap(&mut g, radius, -half_height, false);
    g
}

/// A capsule, axis Z: the segment `±half_height` swept by a ball of `radius`.
pub fn capsule(radius: f32, half_height: f32) -> Geometry {
    let half = RINGS / 2;
    let mut profile = Vec::with_capacity(2 * half + 2);
    for i in 0..=half {
        // The bottom hemisphere, from the pole to the equator.
        let polar = PI - (PI / 2.0) * i as f32 / half as f32;
        let (s, c) = if i == 0 { (0.0, -1.0) } else { polar.sin_cos() };
        profile.push((radius * s, radius * c - half_height, [s, c]));
    }
    for i in 0..=half {
        let polar = (PI / 2.0) * (1.0 - i as f32 / half as f32);
        let (s, c) = polar.sin_cos();
        profile.push((radius * s, radius * c + half_height, [s, c]));
    }
    revolve(&profile)
}

/// A thin disc (a rotor): a cylinder of `thickness`.
pub fn disc(radius: f32, thickness: f32) -> Geometry {
    cylinder(radius, thickness * 0.5)
}

/// A prism over a convex polygon in the XY plane (given in any order around it), from
/// `z = -thickness / 2` to `+thickness / 2`.
pub fn prism(polygon: &[[f32; 2]], thickness: f32) -> Geometry {
    let mut g = Geometry::default();
    if polygon.len() < 3 {
        return g;
    }
    let n = polygon.len() as f32;
    let centre = polygon
        .iter()
        .fold([0.0, 0.0], |s, p| [s[0] + p[0] / n, s[1] + p[1] / n]);
    let mut pts: Vec<[f32; 2]> = polygon.to_vec();
    pts.sort_by(|a, b| {
        let angle = |p: &[f32; 2]| (p[1] - centre[1]).atan2(p[0] - centre[0]);
        angle(a).total_cmp(&angle(b))
    });
    pts.dedup_by(|a, b| (a[0] - b[0]).hypot(a[1] - b[1]) < 1e-6);
    let h = thickness * 0.5;
    let top = |p: [f32; 2]| Vec3::new(p[0], p[1], h);
    let bottom = |p: [f32; 2]| Vec3::new(p[0], p[1], -h);
    let c = Vec3::new(centre[0], centre[1], 0.0);
    for k in 0..pts.len() {
        let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
        flat_triangle(&mut g, c + Vec3::Z * h, top(a), top(b));
        flat_triangle(&mut g, c - Vec3::Z * h, bottom(b), bottom(a));
        flat_quad(&mut g, bottom(a), bottom(b), top(b), top(a));
    }
    g
}

/// A rectangle in the plane z = 0 facing +Z.
pub fn rectangle(min: [f32; 2], max: [f32; 2]) -> Geometry {
    let mut g = Geometry::default();
    flat_quad(
        &mut g,
        Vec3::new(min[0], min[1], 0.0),
        Vec3::new(max[0], min[1], 0.0),
        Vec3::new(max[0], max[1], 0.0),
        Vec3::new(min[0], max[1], 0.0),
    );
    g
}

/// A triangle mesh with flat normals (each triangle its own vertices); triangles naming a
/// vertex that does not exist are skipped.
pub fn triangle_soup(vertices: &[[f32; 3]], triangles: &[[u32; 3]]) -> Geometry {
    let mut g = Geometry::default();
    for t in triangles {
        let Some([a, b, c]) = t
            .iter()
            .map(|&i| vertices.get(i as usize).map(|&v| Vec3::from(v)))
            .collect::<Option<Vec<_>>>()
            .and_then(|v| <[Vec3; 3]>::try_from(v).ok())
        else {
            continue;
        };
        flat_triangle(&mut g, a, b, c);
    }
    g
}

/// A quadrotor: a box body and four rotor discs on its diagonals, sized from the robot's
/// collision radius `r` (the rotors reach its sphere), centred at the origin, Z up.
pub fn quadrotor(r: f32) -> (Geometry, Geometry) {
    let body = cuboid(Vec3::new(0.28 * r, 0.28 * r, 0.12 * r));
    let mut rotors = Geometry::default();
    let rotor_radius = 0.38 * r;
    let reach = (r - rotor_radius) / std::f32::consts::SQRT_2;
    for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
        let mut d = disc(rotor_radius, 0.04 * r);
        for p in &mut d.positions {
            p[0] += sx * reach;
            p[1] += sy * reach;
            p[2] += 0.14 * r;
        }
        append(&mut rotors, d);
        // The arm from the body to the rotor, along the diagonal.
        let mut arm = cuboid(Vec3::new(
            0.5 * reach * std::f32::consts::SQRT_2,
            0.04 * r,
            0.03 * r,
        ));
        let (s, c) = sy.atan2(sx).sin_cos();
        let rot = |v: [f32; 3]| [v[0] * c - v[1] * s, v[0] * s + v[1] * c, v[2]];
        for (p, n) in arm.positions.iter_mut().zip(arm.normals.iter_mut()) {
            let q = rot(*p);
            *p = [
                q[0] + sx * reach * 0.5,
                q[1] + sy * reach * 0.5,
                q[2] + 0.1 * r,
            ];
            *n = rot(*n);
        }
        append(&mut rotors, arm);
    }
    (body, rotors)
}

/// The ground grid: lines every `spacing` m over `[min, max]` in the plane z = `z`.
pub fn grid(
    min: [f32; 2],
    max: [f32; 2],
    spacing: f32,
    z: f32,
    color: Rgba,
    width_px: f32,
) -> Vec<LineSegment> {
    let mut out = Vec::new();
    if spacing.is_nan() || spacing <= 0.0 {
        return out;
    }
    let first = |lo: f32| (lo / spacing).ceil() as i64;
    let last = |hi: f32| (hi / spacing).floor() as i64;
    for i in first(min[0])..=last(max[0]) {
        let x = i as f32 * spacing;
        out.push(LineSegment::new(
            Vec3::new(x, min[1], z),
            Vec3::new(x, max[1], z),
            color,
            width_px,
        ));
    }
    for j in first(min[1])..=last(max[1]) {
        let y = j as f32 * spacing;
        out.push(LineSegment::new(
            Vec3::new(min[0], y, z),
            Vec3::new(max[0], y, z),
            color,
            width_px,
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every triangle faces away from `centre` and agrees with its vertices' normals.
    fn assert_outward(name: &str, g: &Geometry, centre: Vec3) {
        assert!(!g.indices.is_empty(), "{name}: empty");
        assert_eq!(g.positions.len(), g.normals.len(), "{name}");
        for t in g.indices.chunks(3) {
            let [a, b, c] = [0, 1, 2].map(|k| Vec3::from(g.positions[t[k] as usize]));
            let face = (b - a).cross(c - a);
            if face.length() < 1e-6 {
                continue;
            }
            let mid = (a + b + c) / 3.0;
            assert!(
                face.dot(mid - centre) > 0.0,
                "{name}: a triangle faces inwards at {mid}"
            );
            for &k in t {
                let n = Vec3::from(g.normals[k as usize]);
                assert!((n.length() - 1.0).abs() < 1e-4, "{name}: normal {n}");
                assert!(
                    n.dot(face) > -1e-6,
                    "{name}: normal against the face at {mid}"
                );
            }
        }
    }

    #[test]
    fn closed_shapes_are_wound_outwards() {
        assert_outward("box", &cuboid(Vec3::new(1.0, 2.0, 0.5)), Vec3::ZERO);
        assert_outward("sphere", &sphere(0.7), Vec3::ZERO);
        assert_outward("cylinder", &cylinder(0.3, 1.0), Vec3::ZERO);
        assert_outward("capsule", &capsule(0.3, 1.0), Vec3::ZERO);
        assert_outward("disc", &disc(0.5, 0.02), Vec3::ZERO);
        let triangle = [[1.0, 0.0], [-0.5, 0.8], [-0.5, -0.8]];
        assert_outward("prism", &prism(&triangle, 0.1), Vec3::ZERO);
    }

    #[test]
    fn shapes_have_the_sizes_asked_for() {
        let extent = |g: &Geometry| {
            g.positions
                .iter()
                .fold(Vec3::ZERO, |m, p| m.max(Vec3::from(*p).abs()))
        };
        assert!(
            (extent(&cuboid(Vec3::new(1.0, 2.0, 3.0))) - Vec3::new(1.0, 2.0, 3.0)).length() < 1e-6
        );
        assert!((extent(&sphere(2.0)).z - 2.0).abs() < 1e-6);
        assert!((extent(&capsule(0.5, 1.0)).z - 1.5).abs() < 1e-6);
        assert!((extent(&cylinder(0.5, 1.0)).x - 0.5).abs() < 1e-6);
        let (body, rotors) = quadrotor(0.25);
        let reach = rotors
            .positions
            .iter()
            .map(|p| p[0].hypot(p[1]))
            .fold(0.0, f32::max);
        assert!(reach <= 0.25 * 1.01 && reach > 0.2, "rotors reach {reach}");
        assert!(extent(&body).x < 0.1);
    }

    #[test]
    fn a_soup_skips_bad_indices_and_the_grid_covers_its_area() {
        let g = triangle_soup(
            &[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            &[[0, 1, 2], [0, 1, 9]],
        );
        assert_eq!(g.triangles(), 1);
        assert_eq!(g.normals[0], [0.0, 0.0, 1.0]);
        let lines = grid([-2.0, -1.0], [2.0, 1.0], 1.0, 0.0, [1.0; 4], 1.0);
        assert_eq!(lines.len(), 5 + 3);
    }
}
