//! The model against first principles: the symmetric case solved by hand, `J f0 = ŵ0`, Eq. 4
//! solved literally (null space of Kⁱ), Eq. 2 by the paper's rotation form, and the cost
//! recomputed from its definition.

use crate::common;

use common::*;
use flycrane_core::model::statics::screw_jacobian;
use flycrane_core::model::{
    Configuration, CostKind, Crane, CraneState, Mat6, ROBOT_CABLES, Vec3, Vec6,
};
use nalgebra::{Matrix5x6, Rotation3, Unit};

fn random_configs(n: usize, seed: u64) -> Vec<Configuration> {
    // A small deterministic generator (SplitMix64): the test must not depend on a crate's
    // stream.
    let mut state = seed;
    let mut next = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| config_from_unit(std::array::from_fn(|_| next()), 35.0, (35.0, 85.0)))
        .collect()
}

#[test]
fn symmetric_octahedral_configuration_has_equal_tensions_carrying_the_weight() {
    for kind in [CostKind::Paper, CostKind::Normalized] {
        let crane = Crane::new(octahedral_params(kind)).unwrap();
        for alpha in [40.0, 55.0, 70.0, 85.0] {
            for sigma in [0.0, 33.0, -120.0] {
                let q =
                    Configuration::from_degrees([1.0, -2.0, 3.0], [0.0, 0.0, sigma], [alpha; 3]);
                let eval = crane.evaluate(&q);
                let s = eval.statics.expect("regular Jacobian");
                for i in 1..6 {
                    assert!(close(s.f0[i], s.f0[0], 1e-9), "alpha {alpha}: {:?}", s.f0);
                }
                let vertical: f64 = (0..6).map(|i| -s.f0[i] * eval.state.cable_dirs[i].z).sum();
                let weight = crane.params().load_mass * crane.params().gravity;
                assert!(close(vertical, weight, 1e-9), "{vertical} vs {weight}");
                // Symmetry also equalises the ranges and the three robots' thrusts.
                for i in 1..6 {
                    assert!(close(s.half_width[i], s.half_width[0], 1e-9));
                }
                assert!(close(s.thrust_max[1], s.thrust_max[0], 1e-9));
                assert!(close(s.thrust_max[2], s.thrust_max[0], 1e-9));
            }
        }
    }
}

#[test]
fn nominal_tensions_balance_the_applied_wrench() {
    for (name, crane) in cranes() {
        let mut checked = 0;
        for q in random_configs(400, 11) {
            let eval = crane.evaluate(&q);
            let Ok(s) = eval.statics else { continue };
            if !s.is_feasible(&crane) {
                continue;
            }
            let j = screw_jacobian(&eval.state);
            let com = eval.state.rotation * crane.params().load_com;
            let force = Vec3::new(0.0, 0.0, -crane.params().load_mass * crane.params().gravity);
            let torque = com.cross(&force);
            let w0 = Vec6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z);
            assert!(
                (j * s.f0 - w0).norm() < 1e-9,
                "{name}: residual {}",
                (j * s.f0 - w0).norm()
            );
            checked += 1;
        }
        assert!(
            checked > 20,
            "{name}: only {checked} feasible configurations drawn"
        );
    }
}

/// Eq. 4 solved as printed: `v_i` spans the null space of `Kⁱ` (K without row i), scaled so
/// that `v_iᵀ K v_i = 1` and `v_{i,i} > 0`.
fn half_widths_by_null_space(k: &Mat6) -> Vec6 {
    Vec6::from_fn(|i, _| {
        let mut ki = Matrix5x6::<f64>::zeros();
        let mut r = 0;
        for row in 0..6 {
            if row != i {
                ki.row_mut(r).copy_from(&k.row(row));
                r += 1;
            }
        }
        // The null vector: the right singular vector of the smallest singular value, found as
        // the eigenvector of KⁱᵀKⁱ with the smallest eigenvalue.
        let gram = ki.transpose() * ki;
        let eig = gram.symmetric_eigen();
        let (idx, _) = eig
            .eigenvalues
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .unwrap();
        let v = eig.eigenvectors.column(idx).into_owned();
        let scale = 1.0 / (v.transpose() * k * v)[(0, 0)].sqrt();
        (v * scale)[i].abs()
    })
}

#[test]
fn closed_form_tension_ranges_match_equation_4_solved_literally() {
    for (name, crane) in cranes() {
        let e = crane.params().wrench.matrix();
        let mut checked = 0;
        for q in random_configs(150, 23) {
            let eval = crane.evaluate(&q);
            let Ok(s) = eval.statics else { continue };
            let j = screw_jacobian(&eval.state);
            let k = j.transpose() * e * j;
            let literal = half_widths_by_null_space(&k);
            for i in 0..6 {
                assert!(
                    close(s.half_width[i], literal[i], 1e-6),
                    "{name} cable {}: closed form {} vs Eq. 4 {}",
                    i + 1,
                    s.half_width[i],
                    literal[i]
                );
            }
            checked += 1;
        }
        assert!(checked > 100, "{name}");
    }
}

/// Eq. 2 in the paper's form for equal cable lengths `l`: the cable direction is `b'_ij/|b'_ij|`
/// turned by β about the normal (cos β = d / 2l) and then by α about the side.
fn robot_by_rotations(b_i: Vec3, b_j: Vec3, l: f64, alpha: f64) -> Vec3 {
    let d = (b_j - b_i).norm();
    let e = (b_j - b_i) / d;
    let beta = (d / (2.0 * l)).acos();
    let z = Vec3::z();
    // Turn e about z' by ±β so that it points away from the centre, then lift it by α about e.
    let mut dir = Rotation3::from_axis_angle(&Unit::new_normalize(z), beta) * e;
    if (dir - e * dir.dot(&e)).dot(&((b_i + b_j) * 0.5)) < 0.0 {
        dir = Rotation3::from_axis_angle(&Unit::new_normalize(z), -beta) * e;
    }
    let outward = (dir - e * dir.dot(&e)).normalize();
    let axis = Unit::new_normalize(outward.cross(&z));
    b_i + l * (Rotation3::from_axis_angle(&axis, alpha) * dir)
}

#[test]
fn robot_positions_match_the_papers_rotation_form() {
    let crane = Crane::new(octahedral_params(CostKind::Paper)).unwrap();
    let b = crane.params().attachments;
    for q in random_configs(50, 5) {
        let state = CraneState::new(&crane, &q);
        for (k, &(i, j)) in ROBOT_CABLES.iter().enumerate() {
            let local = robot_by_rotations(b[i], b[j], 2.0, q.alpha[k]);
            let world = q.position + q.rotation() * local;
            assert!(
                (world - state.robots[k]).norm() < 1e-9,
                "robot {}: {world} vs {}",
                k + 1,
                state.robots[k]
            );
        }
    }
}

#[test]
fn cost_is_the_product_of_margins_as_defined() {
    for (name, crane) in cranes() {
        let p = crane.params();
        let mut checked = 0;
        for q in random_configs(300, 41) {
            let eval = crane.evaluate(&q);
            let Ok(s) = eval.statics else { continue };
            if !s.is_feasible(&crane) {
                continue;
            }
            let mut product = 1.0;
            let normalized = p.cost_kind == CostKind::Normalized;
            for k in 0..3 {
                let h = p.max_thrust[k];
                product *= (h - s.thrust_max[k]) / if normalized { h } else { 1.0 };
            }
            for k in 0..6 {
                let range = if normalized {
                    p.tension_max[k] - p.tension_min[k]
                } else {
                    1.0
                };
                product *= (s.tension_min[k] - p.tension_min[k]) / range;
                product *= (p.tension_max[k] - s.tension_max[k]) / range;
            }
            let c = eval.cost(&crane);
            assert!(
                close(c, 1.0 / product, 1e-12),
                "{name}: {c} vs {}",
                1.0 / product
            );
            if normalized {
                assert!(c >= 1.0);
            }
            checked += 1;
        }
        assert!(checked > 20, "{name}");
    }
}
