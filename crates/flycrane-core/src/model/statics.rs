//! The screw Jacobian and the nominal tensions (Eq. 3): `J f0 = ŵ0`, evaluated at one
//! configuration together with the tension ranges (Eq. 4–6) and thrust maxima (Eq. 7).
//!
//! `J` is 6×6 in frame PXYZ; column `i` is `[u_i ; (b_i − p) × u_i]`. A configuration whose
//! `J` is singular, or whose 2-norm condition number exceeds [`MAX_CONDITION`], has no
//! statics: it is infeasible.

use super::kinematics::CraneState;
use super::{Configuration, Crane, Mat6, Vec6, tension_range, thrust};

/// Largest accepted condition number of `J` (2-norm).
pub const MAX_CONDITION: f64 = 1e8;

/// The screw Jacobian at one state: column `i` is `[u_i ; (b_i − p) × u_i]`.
pub fn screw_jacobian(state: &CraneState) -> Mat6 {
    let mut j = Mat6::zeros();
    for i in 0..6 {
        let u = state.cable_dirs[i];
        let m = (state.attachments[i] - state.position).cross(&u);
        j.fixed_view_mut::<3, 1>(0, i).copy_from(&u);
        j.fixed_view_mut::<3, 1>(3, i).copy_from(&m);
    }
    j
}

/// The statics of a configuration whose Jacobian is invertible.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Statics {
    /// `f0 = J⁻¹ ŵ0`, nominal tensions, N (Eq. 3).
    pub f0: Vec6,
    /// `v_{i,i} = sqrt((K⁻¹)_ii)`: half-width of each cable's tension range, N (Eq. 4).
    pub half_width: Vec6,
    /// `t_min_i = f0_i − v_{i,i}`, N.
    pub tension_min: Vec6,
    /// `t_max_i = f0_i + v_{i,i}`, N.
    pub tension_max: Vec6,
    /// `m_ij`: the largest force each robot must counteract, N (Eq. 7).
    pub thrust_max: [f64; 3],
}

/// Why a configuration has no statics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Singular {
    /// The 2-norm condition number of `J` (∞ where `J` is exactly singular).
    pub condition: f64,
}

/// One configuration evaluated: where everything is, and its statics if `J` is invertible.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// World positions of robots, attachments and cable directions.
    pub state: CraneState,
    /// Tensions, ranges and thrusts, or the reason there are none.
    pub statics: Result<Statics, Singular>,
}

/// 1-norm of a 6×6 matrix (largest absolute column sum).
fn norm_1(m: &Mat6) -> f64 {
    (0..6)
        .map(|c| m.column(c).iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// Inverts `J` when its 2-norm condition number is at most [`MAX_CONDITION`].
///
/// The exact 2-norm condition is only computed (by SVD) where the cheap 1-norm one cannot
/// decide: `cond_1 / n ≤ cond_2 ≤ n · cond_1` for an `n × n` matrix.
pub fn invert_jacobian(j: &Mat6) -> Result<Mat6, Singular> {
    let inverse = j.try_inverse().ok_or(Singular {
        condition: f64::INFINITY,
    })?;
    let cond_1 = norm_1(j) * norm_1(&inverse);
    if !cond_1.is_finite() {
        return Err(Singular {
            condition: f64::INFINITY,
        });
    }
    if cond_1 * 6.0 <= MAX_CONDITION {
        return Ok(inverse);
    }
    let sv = j.singular_values();
    let condition = sv.max() / sv.min();
    if condition <= MAX_CONDITION {
        Ok(inverse)
    } else {
        Err(Singular { condition })
    }
}

impl Statics {
    /// Statics at `state` for `crane` (Eq. 3–7).
    pub fn at(crane: &Crane, state: &CraneState) -> Result<Self, Singular> {
        let j = screw_jacobian(state);
        let j_inv = invert_jacobian(&j)?;
        let wrench = crane.applied_wrench(&(state.rotation * crane.params().load_com));
        let f0 = j_inv * wrench;
        let half_width = tension_range::half_widths(&j_inv, crane.params().wrench.inverse_factor());
        let thrust_max = thrust::thrust_maxima(crane, state, &f0, &half_width);
        Ok(Self {
            f0,
            half_width,
            tension_min: f0 - half_width,
            tension_max: f0 + half_width,
            thrust_max,
        })
    }

    /// Wrench-feasible (Eq. 5, 6) and thrust-feasible (Eq. 7): every inequality strict.
    pub fn is_feasible(&self, crane: &Crane) -> bool {
        tension_range::is_wrench_feasible(self, crane) && thrust::is_thrust_feasible(self, crane)
    }
}

impl Evaluation {
    /// True when the configuration is statically feasible.
    pub fn is_feasible(&self, crane: &Crane) -> bool {
        self.statics.as_ref().is_ok_and(|s| s.is_feasible(crane))
    }

    /// The cost c(q) (Eq. 8): finite exactly where statically feasible, ∞ elsewhere.
    pub fn cost(&self, crane: &Crane) -> f64 {
        match &self.statics {
            Ok(s) => super::cost::cost(crane, s),
            Err(_) => f64::INFINITY,
        }
    }
}

impl Crane {
    /// Evaluates positions and statics at `q`. No allocation.
    pub fn evaluate(&self, q: &Configuration) -> Evaluation {
        let state = CraneState::new(self, q);
        let statics = Statics::at(self, &state);
        Evaluation { state, statics }
    }
}
