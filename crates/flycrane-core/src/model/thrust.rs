//! Thrust maxima (Eq. 7): the largest force each robot must counteract.
//!
//! For the robot holding cables `(i, j)`, with weight `g_ij = (0, 0, −m_robot g)`:
//! `m_ij = max ‖g_ij + (f0_i + λ_i) u_i + (f0_j + λ_j) u_j‖` over
//! `(λ_i, λ_j) ∈ [−v_{i,i}, v_{i,i}] × [−v_{j,j}, v_{j,j}]`. The norm is convex in λ, so the
//! maximum is at one of the box's four corners. Thrust-feasible ⇔ `m_ij < h_ij`.

use super::crane::ROBOT_CABLES;
use super::kinematics::CraneState;
use super::{Crane, Statics, Vec3, Vec6};

/// `‖g_ij + (f0_i + λ_i) u_i + (f0_j + λ_j) u_j‖` for robot `k` (0-based).
pub fn robot_force(
    crane: &Crane,
    state: &CraneState,
    f0: &Vec6,
    k: usize,
    lambda_i: f64,
    lambda_j: f64,
) -> f64 {
    let p = crane.params();
    let (i, j) = ROBOT_CABLES[k];
    let weight = Vec3::new(0.0, 0.0, -p.robot_mass[k] * p.gravity);
    (weight + state.cable_dirs[i] * (f0[i] + lambda_i) + state.cable_dirs[j] * (f0[j] + lambda_j))
        .norm()
}

/// `m_ij` for the three robots: the maximum of [`robot_force`] over the four corners.
pub fn thrust_maxima(crane: &Crane, state: &CraneState, f0: &Vec6, half_width: &Vec6) -> [f64; 3] {
    [0, 1, 2].map(|k| {
        let (i, j) = ROBOT_CABLES[k];
        let (vi, vj) = (half_width[i], half_width[j]);
        [(-vi, -vj), (-vi, vj), (vi, -vj), (vi, vj)]
            .iter()
            .map(|&(li, lj)| robot_force(crane, state, f0, k, li, lj))
            .fold(0.0, f64::max)
    })
}

/// Eq. 7 for the three robots: `m_ij < h_ij`.
pub fn is_thrust_feasible(statics: &Statics, crane: &Crane) -> bool {
    let h = &crane.params().max_thrust;
    (0..3).all(|k| statics.thrust_max[k] < h[k])
}
