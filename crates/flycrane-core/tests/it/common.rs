//! Cranes and configurations shared by the core's model tests, and the repository's folder.
#![allow(dead_code)]

use std::path::Path;

/// The repository's root folder (the shipped scenes and the fixtures are there).
pub fn manifest_dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

use flycrane_core::model::{
    Configuration, CostKind, Crane, CraneParams, Mat6, Vec3, WrenchEllipsoid,
};

/// The paper's octahedral crane with quadrotor-sized parameters.
pub fn octahedral_params(kind: CostKind) -> CraneParams {
    CraneParams {
        attachments: CraneParams::octahedral_attachments(1.4),
        cable_lengths: [2.0; 6],
        tension_min: [0.5; 6],
        tension_max: [10.0; 6],
        load_mass: 1.2,
        load_com: Vec3::zeros(),
        robot_mass: [1.145; 3],
        max_thrust: [20.06; 3],
        gravity: 9.81,
        wrench: WrenchEllipsoid::from_semi_axes([1.0, 1.0, 1.0, 0.1, 0.1, 0.1]).unwrap(),
        cost_kind: kind,
    }
}

/// A full symmetric positive-definite ellipsoid matrix with off-diagonal couplings.
pub fn full_ellipsoid() -> Mat6 {
    let mut a = Mat6::zeros();
    for r in 0..6 {
        for c in 0..6 {
            a[(r, c)] = ((r * 7 + c * 3) % 5) as f64 * 0.1 - 0.2;
        }
    }
    let d = Mat6::from_diagonal(&flycrane_core::model::Vec6::new(
        1.0, 1.2, 0.8, 60.0, 80.0, 100.0,
    ));
    a * a.transpose() * 0.5 + d
}

/// A generic (hexagonal) platform with unequal cables, unequal robots, an offset centre of
/// mass and a full ellipsoid.
pub fn generic_params(kind: CostKind) -> CraneParams {
    let v = CraneParams::octahedral_attachments(1.4);
    let (v1, v2, v3) = (v[0], v[2], v[4]);
    let toward =
        |a: Vec3, b: Vec3, dz: f64| a + (b - a).normalize() * 0.12 + Vec3::new(0.0, 0.0, dz);
    CraneParams {
        attachments: [
            toward(v1, v3, 0.01),
            toward(v1, v2, -0.01),
            toward(v2, v1, 0.02),
            toward(v2, v3, 0.0),
            toward(v3, v2, -0.02),
            toward(v3, v1, 0.01),
        ],
        cable_lengths: [2.0, 1.9, 2.1, 2.05, 1.95, 2.2],
        tension_min: [0.5, 0.4, 0.6, 0.5, 0.45, 0.55],
        tension_max: [10.0, 11.0, 9.5, 10.5, 12.0, 10.0],
        load_mass: 1.3,
        load_com: Vec3::new(0.05, -0.03, -0.2),
        robot_mass: [1.145, 1.0, 1.2],
        max_thrust: [20.06, 21.0, 22.0],
        gravity: 9.81,
        wrench: WrenchEllipsoid::from_matrix(full_ellipsoid()).unwrap(),
        cost_kind: kind,
    }
}

/// Every crane the property tests run on.
pub fn cranes() -> Vec<(&'static str, Crane)> {
    vec![
        (
            "octahedral/paper",
            Crane::new(octahedral_params(CostKind::Paper)).unwrap(),
        ),
        (
            "octahedral/normalized",
            Crane::new(octahedral_params(CostKind::Normalized)).unwrap(),
        ),
        (
            "generic/paper",
            Crane::new(generic_params(CostKind::Paper)).unwrap(),
        ),
        (
            "generic/normalized",
            Crane::new(generic_params(CostKind::Normalized)).unwrap(),
        ),
    ]
}

/// A configuration from nine numbers in [0, 1): position anywhere within ±20 m, tilt up to
/// `tilt_max_deg`, any azimuth and torsion, α within [alpha_lo, alpha_hi] degrees.
pub fn config_from_unit(u: [f64; 9], tilt_max_deg: f64, alpha: (f64, f64)) -> Configuration {
    let lerp = |t: f64, a: f64, b: f64| a + (b - a) * t;
    Configuration::from_degrees(
        [
            lerp(u[0], -20.0, 20.0),
            lerp(u[1], -20.0, 20.0),
            lerp(u[2], 0.0, 20.0),
        ],
        [
            lerp(u[3], -180.0, 180.0),
            lerp(u[4], 0.0, tilt_max_deg),
            lerp(u[5], -180.0, 180.0),
        ],
        [
            lerp(u[6], alpha.0, alpha.1),
            lerp(u[7], alpha.0, alpha.1),
            lerp(u[8], alpha.0, alpha.1),
        ],
    )
}

/// Relative closeness with an absolute floor.
pub fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1.0)
}
