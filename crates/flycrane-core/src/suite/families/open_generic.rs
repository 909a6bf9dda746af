//! `open_generic`: open space and a generic crane drawn anew for each problem: six distinct
//! attachment points near an equilateral platform's corners, unequal cables, tension limits
//! per cable, an offset centre of mass, robots of their own masses and thrusts, and a full
//! wrench-ellipsoid matrix (rotated semi-axes, force and torque slightly coupled). One end
//! cruises, the other is stressed (robots' angles far from cruising, tilted); in a share of
//! the problems the start is the costlier end, where paths of almost no mechanical work exist.

use super::Family;
use super::open_octahedral::{OpenParams, move_words, open_ends};
use crate::suite::draw::{at_size, chance, deg, round, sign, uniform};
use crate::suite::spec::{
    BoundsSpec, CraneSpec, EndOrder, EndSpec, FlyCraneSpec, GeneratedScene, Platform, SceneBody,
    Wrench,
};
use nalgebra::{Matrix3, Matrix6, UnitQuaternion, Vector3};
use rand_chacha::ChaCha8Rng;

/// The family's numbers; `[lo, hi]` pairs are drawn from, `[loosest, tightest]` follow the size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GenericParams {
    /// Where the ends go: the open family's table.
    pub open: OpenParams,
    /// The equilateral platform the attachments scatter round, side m.
    pub side: f64,
    /// Each corner's distance from P, as a share of the equilateral one.
    pub corner_scale: [f64; 2],
    /// The gap between a corner's two points, m.
    pub split: [f64; 2],
    /// Each point's height off the platform plane, m (±).
    pub lift: f64,
    /// Cable lengths, m.
    pub cable: [f64; 2],
    /// `tension_min`, N.
    pub tension_min: [f64; 2],
    /// `tension_max`, N.
    pub tension_max: [f64; 2],
    /// `load_mass`, kg.
    pub load_mass: [f64; 2],
    /// The centre of mass's horizontal offset, m (±).
    pub com_offset: f64,
    /// Its height, m.
    pub com_z: [f64; 2],
    /// Robot masses, kg.
    pub robot_mass: [f64; 2],
    /// Robot thrusts, N.
    pub thrust: [f64; 2],
    /// Force semi-axes, N.
    pub force_axis: [f64; 2],
    /// Torque semi-axes, N·m.
    pub torque_axis: [f64; 2],
    /// Largest angle coupling a force axis with a torque axis, deg.
    pub coupling_deg: f64,
    /// The stressed end's α: how far from cruising, deg.
    pub stress_alpha: [f64; 2],
    /// The stressed end's tilt, deg.
    pub stress_tilt: [f64; 2],
    /// The share of problems whose start costs more than their goal.
    pub start_costlier: f64,
}

/// The table `flycrane suite` uses.
pub const DEFAULT: GenericParams = GenericParams {
    open: super::open_octahedral::DEFAULT,
    side: 1.4,
    corner_scale: [0.85, 1.0],
    split: [0.08, 0.25],
    lift: 0.03,
    cable: [1.85, 2.2],
    tension_min: [0.4, 0.6],
    tension_max: [9.0, 12.0],
    load_mass: [1.1, 1.35],
    com_offset: 0.08,
    com_z: [-0.3, -0.1],
    robot_mass: [1.0, 1.25],
    thrust: [19.5, 22.5],
    force_axis: [0.8, 1.2],
    torque_axis: [0.08, 0.12],
    coupling_deg: 3.0,
    stress_alpha: [8.0, 18.0],
    stress_tilt: [6.0, 15.0],
    start_costlier: 0.7,
};

/// The family, with its table.
pub struct OpenGeneric(pub GenericParams);

impl Family for OpenGeneric {
    fn name(&self) -> &'static str {
        "open_generic"
    }

    fn summary(&self) -> &'static str {
        "open space, a generic crane (distinct attachments, unequal cables, full wrench ellipsoid); the start often costlier"
    }

    fn size_meaning(&self) -> &'static str {
        "as open_octahedral, and the stressed end's alpha 8 to 18 deg from cruising, tilt 6 to 15 deg"
    }

    fn generate(&self, size: f64, rng: &mut ChaCha8Rng) -> GeneratedScene {
        let p = &self.0;
        let bounds = BoundsSpec {
            position_min: p.open.position_min,
            position_max: p.open.position_max,
            tilt_max_deg: 30.0,
            alpha_deg: [30.0, 80.0],
        };
        let crane = generic_crane(rng, p);
        let (mut start, goal) = open_ends(rng, &p.open, &bounds, size);
        stress(rng, p, size, &mut start);
        let order = if chance(rng, p.start_costlier) {
            EndOrder::StartCostlier
        } else {
            EndOrder::GoalCostlier
        };
        GeneratedScene {
            what: format!("a generic crane, {}", move_words(&start, &goal)),
            body: SceneBody::FlyCrane(FlyCraneSpec {
                crane,
                bounds,
                start,
                goal,
                load: None,
                obstacles: Vec::new(),
            }),
            order,
        }
    }
}

/// Moves `end`'s robots far from cruising (all in or all out) and tilts it.
fn stress(rng: &mut ChaCha8Rng, p: &GenericParams, size: f64, end: &mut EndSpec) {
    let off = at_size(p.stress_alpha, size);
    let way = sign(rng);
    let cruise = p.open.cruise_alpha;
    end.alpha_deg = [0; 3].map(|_| deg(cruise + way * uniform(rng, [off * 0.7, off])));
    end.tilt_torsion_deg[1] = deg(uniform(rng, [0.5, 1.0]) * at_size(p.stress_tilt, size));
    if end.tilt_torsion_deg[1] > 0.0 && end.tilt_torsion_deg[0] == 0.0 {
        end.tilt_torsion_deg[0] = deg(uniform(rng, [-180.0, 180.0]));
    }
}

/// A generic crane drawn from `p`.
pub fn generic_crane(rng: &mut ChaCha8Rng, p: &GenericParams) -> CraneSpec {
    let each = |rng: &mut ChaCha8Rng, r: [f64; 2], d: i32| round(uniform(rng, r), d);
    let com = [
        each(rng, [-p.com_offset, p.com_offset], 3),
        each(rng, [-p.com_offset, p.com_offset], 3),
        each(rng, p.com_z, 3),
    ];
    CraneSpec {
        platform: Platform::Attachments(attachments(rng, p)),
        cable_lengths: [0; 6].map(|_| each(rng, p.cable, 3)),
        tension_min: [0; 6].map(|_| each(rng, p.tension_min, 2)),
        tension_max: [0; 6].map(|_| each(rng, p.tension_max, 2)),
        load_mass: each(rng, p.load_mass, 3),
        load_com: com,
        robot_mass: [0; 3].map(|_| each(rng, p.robot_mass, 3)),
        max_thrust: [0; 3].map(|_| each(rng, p.thrust, 2)),
        wrench: Wrench::Matrix(ellipsoid(rng, p)),
        robot_radius: 0.25,
    }
}

/// Six points, two near each corner of the equilateral platform: corner k holds cables 2k-1
/// and 2k, the first pulled towards the previous corner, the second towards the next, so
/// each robot's pair (1-6, 2-3, 4-5) spans about a side.
fn attachments(rng: &mut ChaCha8Rng, p: &GenericParams) -> [[f64; 3]; 6] {
    let r = p.side / 3f64.sqrt();
    let corner = |k: usize| {
        let t = (120.0 * k as f64).to_radians();
        Vector3::new(t.cos(), t.sin(), 0.0) * r
    };
    let mut out = [[0.0; 3]; 6];
    for k in 0..3 {
        let c = corner(k) * uniform(rng, p.corner_scale);
        let split = uniform(rng, p.split) / 2.0;
        let towards = |j: usize| (corner(j) - corner(k)).normalize();
        let points = [
            c + towards((k + 2) % 3) * split,
            c + towards((k + 1) % 3) * split,
        ];
        for (i, q) in points.iter().enumerate() {
            let z = uniform(rng, [-p.lift, p.lift]);
            out[2 * k + i] = [round(q.x, 4), round(q.y, 4), round(z, 4)];
        }
    }
    out
}

/// A full symmetric positive-definite `E`: semi-axes drawn, their directions turned within
/// the force and the torque block, then each force axis coupled with a torque axis by a
/// small angle. Rounded symmetrically; the least eigenvalue (about 1/1.2² = 0.7) dwarfs the
/// rounding.
fn ellipsoid(rng: &mut ChaCha8Rng, p: &GenericParams) -> [[f64; 6]; 6] {
    let mut axes = [0.0; 6];
    for (k, a) in axes.iter_mut().enumerate() {
        *a = uniform(rng, if k < 3 { p.force_axis } else { p.torque_axis });
    }
    let d = Matrix6::from_diagonal(&nalgebra::Vector6::from(axes.map(|a| 1.0 / (a * a))));
    let mut q = Matrix6::zeros();
    q.fixed_view_mut::<3, 3>(0, 0).copy_from(&rotation(rng));
    q.fixed_view_mut::<3, 3>(3, 3).copy_from(&rotation(rng));
    for k in 0..3 {
        let a = uniform(rng, [-p.coupling_deg, p.coupling_deg]).to_radians();
        let mut g = Matrix6::identity();
        g[(k, k)] = a.cos();
        g[(k + 3, k + 3)] = a.cos();
        g[(k, k + 3)] = -a.sin();
        g[(k + 3, k)] = a.sin();
        q = g * q;
    }
    let e = q * d * q.transpose();
    let mut out = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in i..6 {
            let v = round(e[(i, j)], 4);
            out[i][j] = v;
            out[j][i] = v;
        }
    }
    out
}

/// A uniformly random rotation (Shoemake's quaternion).
fn rotation(rng: &mut ChaCha8Rng) -> Matrix3<f64> {
    let [u1, u2, u3] = [0; 3].map(|_| uniform(rng, [0.0, 1.0]));
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let q = nalgebra::Quaternion::new(
        b * (tau * u3).cos(),
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
    );
    *UnitQuaternion::from_quaternion(q)
        .to_rotation_matrix()
        .matrix()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn the_ellipsoid_is_symmetric_and_positive_definite() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for _ in 0..20 {
            let e = ellipsoid(&mut rng, &DEFAULT);
            let m = Matrix6::from_fn(|i, j| e[i][j]);
            assert_eq!(m, m.transpose());
            let least = m.symmetric_eigenvalues().min();
            assert!(least > 0.5, "{least}");
        }
    }

    #[test]
    fn attachments_are_six_distinct_points() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let a = attachments(&mut rng, &DEFAULT);
        for i in 0..6 {
            for j in i + 1..6 {
                let d: f64 = (0..3)
                    .map(|k| (a[i][k] - a[j][k]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                assert!(d > 0.05, "{i} {j}: {d}");
            }
        }
    }
}
