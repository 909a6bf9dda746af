//! The cost c(q) (Eq. 8, sign corrected):
//! `c(q) = 1 / ( Π_robots (h_ij − m_ij) · Π_k (t_min_k − f_min_k) · (f_max_k − t_max_k) )`.
//!
//! The paper prints `(m_ij − h_ij)`, which makes c negative on feasible configurations; the
//! factor is `(h_ij − m_ij)`. c > 0 exactly on statically feasible q, c → ∞ at the boundary,
//! c = ∞ where infeasible. The `normalized` kind divides each factor by its range
//! (`f_max_k − f_min_k` for tensions, `h_ij` for thrust), so c is dimensionless and ≥ 1.

use super::{Crane, Statics};

/// Which form of Eq. 8.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CostKind {
    /// The paper's product, in N⁻¹⁵.
    #[default]
    Paper,
    /// Every factor divided by its range: dimensionless, ≥ 1.
    Normalized,
}

impl CostKind {
    /// The scene-file spelling.
    pub fn name(self) -> &'static str {
        match self {
            CostKind::Paper => "paper",
            CostKind::Normalized => "normalized",
        }
    }

    /// Parses the scene-file spelling.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "paper" => Some(CostKind::Paper),
            "normalized" => Some(CostKind::Normalized),
            _ => None,
        }
    }
}

/// c(q) from the statics; ∞ unless every factor is positive.
pub fn cost(crane: &Crane, statics: &Statics) -> f64 {
    let p = crane.params();
    let normalized = p.cost_kind == CostKind::Normalized;
    let mut product = 1.0;
    let mut feasible = true;
    for k in 0..3 {
        let mut margin = p.max_thrust[k] - statics.thrust_max[k];
        feasible &= margin > 0.0;
        if normalized {
            margin /= p.max_thrust[k];
        }
        product *= margin;
    }
    for k in 0..6 {
        let mut low = statics.tension_min[k] - p.tension_min[k];
        let mut high = p.tension_max[k] - statics.tension_max[k];
        feasible &= low > 0.0 && high > 0.0;
        if normalized {
            let range = p.tension_max[k] - p.tension_min[k];
            low /= range;
            high /= range;
        }
        product *= low * high;
    }
    if feasible && product > 0.0 {
        1.0 / product
    } else {
        f64::INFINITY
    }
}
