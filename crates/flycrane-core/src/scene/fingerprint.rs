//! A scene's fingerprint, the path JSON's `scene_hash` (docs/design.md §Interface): what a
//! planned path's validity depends on, hashed, so that a path is not flown or played back on
//! a scene it was not planned on.
//!
//! It is FNV-1a (64 bits) over a canonical byte stream of the loaded, validated scene, not
//! of its file's text: comments, whitespace, key order, defaults written out or left out, and
//! degrees against the radians they become do not change it. In order, after a format tag
//! (`flycrane-scene-1`, `flycrane-costmap-1`):
//!
//! - FlyCrane: the crane's parameters (attachments `b'_i`, cable lengths, tension limits, load
//!   mass and centre of mass, robot masses, thrust limits, gravity, the wrench ellipsoid's
//!   matrix E, the cost's kind), `robot_radius`, `cable_radius`, the bounds (as radians),
//!   the load and the obstacles in file order (each body's shape and its sizes, a mesh's
//!   scaled vertices and triangles, its translation and its rotation matrix).
//! - Cost map: its bounds, `base`, `floor`, the hills, the discs, the polygons and the
//!   height field (size, levels, scale).
//!
//! Left out: the name, description, start and goal, `[planner]` and `[dynamics]` (the path
//! stays valid when they change; `fly` schedules it with the scene's own dynamics). Numbers
//! go in as their IEEE-754 bits, little-endian (−0 as +0), lists after their lengths and
//! names after theirs, so no two different scenes share a stream.

use super::{Body, Scene, Shape};
use crate::map2d::CostMap;

/// What every fingerprint starts with: the hash's name.
pub const PREFIX: &str = "fnv1a64:";

/// FNV-1a, 64 bits, fed field by field.
#[derive(Clone, Copy, Debug)]
struct Fnv(u64);

impl Fnv {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;

    fn new(tag: &str) -> Self {
        let mut h = Self(Self::OFFSET);
        h.name(tag);
        h
    }

    fn bytes(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(Self::PRIME);
        }
    }

    fn count(&mut self, n: usize) {
        self.bytes(&(n as u64).to_le_bytes());
    }

    fn name(&mut self, s: &str) {
        self.count(s.len());
        self.bytes(s.as_bytes());
    }

    fn number(&mut self, v: f64) {
        let v = if v == 0.0 { 0.0 } else { v };
        self.bytes(&v.to_bits().to_le_bytes());
    }

    fn numbers(&mut self, vs: &[f64]) {
        self.count(vs.len());
        for &v in vs {
            self.number(v);
        }
    }

    fn finish(self) -> String {
        format!("{PREFIX}{:016x}", self.0)
    }
}

/// A FlyCrane scene's fingerprint (`fnv1a64:` and 16 hex digits).
pub fn scene(s: &Scene) -> String {
    let mut h = Fnv::new("flycrane-scene-1");
    let p = s.crane.params();
    h.name("crane");
    for a in &p.attachments {
        h.numbers(a.as_slice());
    }
    h.numbers(&p.cable_lengths);
    h.numbers(&p.tension_min);
    h.numbers(&p.tension_max);
    h.number(p.load_mass);
    h.numbers(p.load_com.as_slice());
    h.numbers(&p.robot_mass);
    h.numbers(&p.max_thrust);
    h.number(p.gravity);
    // Row by row.
    let e = p.wrench.matrix();
    for r in e.row_iter() {
        h.numbers(&r.iter().copied().collect::<Vec<_>>());
    }
    h.name(p.cost_kind.name());
    h.number(s.robot_radius);
    h.number(s.cable_radius);
    let b = &s.bounds;
    h.name("bounds");
    h.numbers(b.position_min.as_slice());
    h.numbers(b.position_max.as_slice());
    h.number(b.tilt_max);
    h.numbers(&b.azimuth);
    h.numbers(&b.torsion);
    h.numbers(&b.alpha);
    match &s.load {
        Some(load) => {
            h.name("load");
            body(&mut h, load);
        }
        None => h.name("no load"),
    }
    h.name("obstacles");
    h.count(s.obstacles.len());
    for o in &s.obstacles {
        body(&mut h, o);
    }
    h.finish()
}

fn body(h: &mut Fnv, b: &Body) {
    match &b.shape {
        Shape::Box { half_extents } => {
            h.name("box");
            h.numbers(half_extents.as_slice());
        }
        Shape::Sphere { radius } => {
            h.name("sphere");
            h.number(*radius);
        }
        Shape::Cylinder {
            radius,
            half_height,
        } => {
            h.name("cylinder");
            h.numbers(&[*radius, *half_height]);
        }
        Shape::Capsule {
            radius,
            half_height,
        } => {
            h.name("capsule");
            h.numbers(&[*radius, *half_height]);
        }
        Shape::Mesh(m) => {
            h.name("mesh");
            h.count(m.vertices.len());
            for v in &m.vertices {
                h.numbers(&v.map(f64::from));
            }
            h.count(m.triangles.len());
            for t in &m.triangles {
                for i in t {
                    h.bytes(&i.to_le_bytes());
                }
            }
        }
    }
    h.numbers(b.translation.as_slice());
    for r in b.rotation.row_iter() {
        h.numbers(&[r[0], r[1], r[2]]);
    }
}

/// A cost map's fingerprint (`fnv1a64:` and 16 hex digits).
pub fn cost_map(m: &CostMap) -> String {
    let mut h = Fnv::new("flycrane-costmap-1");
    h.numbers(&m.min);
    h.numbers(&m.max);
    h.number(m.base);
    h.number(m.floor);
    h.name("hills");
    h.count(m.hills.len());
    for hill in &m.hills {
        h.numbers(&[hill.centre[0], hill.centre[1], hill.height, hill.sigma]);
    }
    h.name("discs");
    h.count(m.discs.len());
    for (c, r) in &m.discs {
        h.numbers(&[c[0], c[1], *r]);
    }
    h.name("polygons");
    h.count(m.polygons.len());
    for p in &m.polygons {
        h.count(p.points.len());
        for q in &p.points {
            h.numbers(q);
        }
    }
    match &m.heightfield {
        Some(f) => {
            h.name("heightfield");
            h.count(f.width);
            h.count(f.height);
            h.numbers(&f.levels);
            h.number(f.scale);
        }
        None => h.name("no heightfield"),
    }
    h.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_64_matches_its_reference_values() {
        // The FNV reference: "" and "a".
        let mut h = Fnv(Fnv::OFFSET);
        assert_eq!(h.0, 0xcbf2_9ce4_8422_2325);
        h.bytes(b"a");
        assert_eq!(h.0, 0xaf63_dc4c_8601_ec8c);
    }

    #[test]
    fn the_built_in_scene_has_one_fingerprint() {
        let a = crate::scene::builtin::rescue().expect("the built-in scene");
        let b = crate::scene::builtin::rescue().expect("the built-in scene");
        let (fa, fb) = (scene(&a), scene(&b));
        assert_eq!(fa, fb);
        assert!(
            fa.starts_with(PREFIX) && fa.len() == PREFIX.len() + 16,
            "{fa}"
        );
        let mut moved = a.clone();
        moved.cable_radius += 1e-9;
        assert_ne!(scene(&moved), fa);
        let mut renamed = a;
        renamed.name = "Elsewhere".into();
        renamed.start.position.x += 0.1;
        assert_eq!(scene(&renamed), fa, "name and start are not the model");
    }
}
