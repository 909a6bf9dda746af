//! Tension ranges (Eq. 4–6) by their closed form.
//!
//! The tensions that balance every wrench of the ellipsoid form the ellipsoid
//! `(f − f0)ᵀ K (f − f0) ≤ 1`, `K = Jᵀ E J`. The extreme tensions of cable `i` are
//! `f0_i ∓ v_{i,i}` where `v_i` solves `Kⁱ v_i = 0`, `v_iᵀ K v_i = 1`, `v_{i,i} > 0` (Eq. 4, lost
//! from the paper's text); its closed form is `v_{i,i} = sqrt((K⁻¹)_ii)` with
//! `K⁻¹ = J⁻¹ E⁻¹ J⁻ᵀ`. Writing `E⁻¹ = L Lᵀ`, `(K⁻¹)_ii` is the squared norm of row `i` of
//! `J⁻¹ L`. Wrench-feasible ⇔ `t_min_i > f_min_i` (Eq. 5) and `t_max_i < f_max_i` (Eq. 6).

use super::{Crane, Mat6, Statics, Vec6};

/// `v_{i,i} = sqrt((J⁻¹ E⁻¹ J⁻ᵀ)_ii)` for every cable, from `J⁻¹` and `L` (`L Lᵀ = E⁻¹`).
pub fn half_widths(j_inv: &Mat6, inverse_factor: &Mat6) -> Vec6 {
    let m = j_inv * inverse_factor;
    Vec6::from_fn(|i, _| m.row(i).norm())
}

/// Eq. 5 and 6 for every cable: `f_min_i < t_min_i` and `t_max_i < f_max_i`.
pub fn is_wrench_feasible(statics: &Statics, crane: &Crane) -> bool {
    let p = crane.params();
    (0..6).all(|i| {
        statics.tension_min[i] > p.tension_min[i] && statics.tension_max[i] < p.tension_max[i]
    })
}
