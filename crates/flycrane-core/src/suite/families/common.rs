//! What the FlyCrane families share: the shipped scenes' quadrotor-sized octahedral crane
//! (known solvable: `scenes/slot.toml`), the crate it carries, boxes from their extents, and
//! the draw of one end (position given, orientation and robots' angles drawn in ranges).

use crate::suite::draw::{deg, mm, mm3, uniform};
use crate::suite::spec::{BodySpec, CraneSpec, EndSpec, Platform, ShapeSpec, Wrench};
use rand_chacha::ChaCha8Rng;

/// The crane of every shipped FlyCrane scene: a 1.4 m platform, 2 m cables, tensions in
/// (0.5, 10) N, a 1.2 kg load, robots of 1.145 kg with 20.06 N of thrust.
pub fn quadrotor_crane(load_com_z: f64) -> CraneSpec {
    CraneSpec {
        platform: Platform::Side(1.4),
        cable_lengths: [2.0; 6],
        tension_min: [0.5; 6],
        tension_max: [10.0; 6],
        load_mass: 1.2,
        load_com: [0.0, 0.0, load_com_z],
        robot_mass: [1.145; 3],
        max_thrust: [20.06; 3],
        wrench: Wrench::SemiAxes([1.0, 1.0, 1.0, 0.1, 0.1, 0.1]),
        robot_radius: 0.25,
    }
}

/// The crate `scenes/slot.toml` carries: 0.6 m x 0.4 m x 0.3 m, hung under the platform (its
/// bottom 0.5 m below P).
pub fn crate_load() -> BodySpec {
    BodySpec {
        comment: "a crate hung under the platform".into(),
        shape: ShapeSpec::Box([0.3, 0.2, 0.15]),
        translation: [0.0, 0.0, -0.35],
        rotation_deg: [0.0; 3],
    }
}

/// A box spanning `[lo, hi]` on each axis, commented `comment`.
pub fn box_between(comment: &str, lo: [f64; 3], hi: [f64; 3]) -> BodySpec {
    let half = [0, 1, 2].map(|k| (hi[k] - lo[k]) / 2.0);
    let centre = [0, 1, 2].map(|k| (hi[k] + lo[k]) / 2.0);
    box_at(comment, half, centre, 0.0)
}

/// A box of `half` extents centred at `centre`, turned `yaw_deg` about the vertical.
pub fn box_at(comment: &str, half: [f64; 3], centre: [f64; 3], yaw_deg: f64) -> BodySpec {
    BodySpec {
        comment: comment.into(),
        shape: ShapeSpec::Box(mm3(half)),
        translation: mm3(centre),
        rotation_deg: [0.0, 0.0, deg(yaw_deg)],
    }
}

/// A vertical cylinder from the ground up to `top`.
pub fn column(comment: &str, [x, y]: [f64; 2], radius: f64, top: f64) -> BodySpec {
    BodySpec {
        comment: comment.into(),
        shape: ShapeSpec::Cylinder {
            radius: mm(radius),
            half_height: mm(top / 2.0),
        },
        translation: [mm(x), mm(y), mm(top / 2.0)],
        rotation_deg: [0.0; 3],
    }
}

/// The ranges one end's orientation and robots' angles are drawn from, deg.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndRanges {
    /// θ is drawn in `[0, tilt_max]` (its azimuth φ anywhere).
    pub tilt_max: f64,
    /// σ, `[lo, hi]`.
    pub torsion: [f64; 2],
    /// Each α, `[lo, hi]`.
    pub alpha: [f64; 2],
}

impl EndRanges {
    /// A level-ish cruising end: tilt up to `tilt_max`, any torsion, α in `alpha`.
    pub const fn cruising(tilt_max: f64, alpha: [f64; 2]) -> Self {
        Self {
            tilt_max,
            torsion: [-180.0, 180.0],
            alpha,
        }
    }
}

/// An end at `position`, its orientation and α drawn in `r`.
pub fn draw_end(rng: &mut ChaCha8Rng, position: [f64; 3], r: &EndRanges) -> EndSpec {
    let theta = deg(uniform(rng, [0.0, r.tilt_max]));
    let phi = deg(uniform(rng, [-180.0, 180.0]));
    let sigma = deg(uniform(rng, r.torsion));
    let alpha = [0; 3].map(|_| deg(uniform(rng, r.alpha)));
    EndSpec {
        position: mm3(position),
        tilt_torsion_deg: [if theta == 0.0 { 0.0 } else { phi }, theta, sigma],
        alpha_deg: alpha,
    }
}

/// A point drawn in the box `[x, y, z]`.
pub fn point_in(rng: &mut ChaCha8Rng, b: [[f64; 2]; 3]) -> [f64; 3] {
    b.map(|range| uniform(rng, range))
}
