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

    /// What its numbers mean, in one line (why a normalized cost runs from about 1e7 to 1e10).
    pub fn meaning(self) -> &'static str {
        match self {
            CostKind::Paper => {
                "c(q) = 1 / the product of the 15 margins of Eq. 8 (6 cables' low and high\n          \
                 tension margins, 3 robots' thrust margins), in N^-15"
            }
            CostKind::Normalized => {
                "c(q) = 1 / the product of the 15 margins of Eq. 8, each a fraction of its \
                 range\n          (all at a third makes 3^15 = 1.4e7; tighter ones 1e8 to 1e10)"
            }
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

/// c(q) from the statics; ∞ unless every factor is positive. Always finite and positive on a
/// feasible configuration (clamped to the f64 range for extreme parameters).
pub fn cost(crane: &Crane, statics: &Statics) -> f64 {
    let mut product = 1.0;
    let mut feasible = true;
    for m in margins(crane, statics) {
        feasible &= m > 0.0;
        product *= m;
    }
    if !feasible {
        return f64::INFINITY;
    }
    if product.is_normal() {
        return (1.0 / product).clamp(f64::MIN_POSITIVE, f64::MAX);
    }
    // The plain product under- or overflowed (extreme parameters): redo it with logarithms and
    // clamp, so that a feasible configuration always has a finite, positive cost.
    let log_product: f64 = margins(crane, statics).map(f64::ln).sum();
    (-log_product).exp().clamp(f64::MIN_POSITIVE, f64::MAX)
}

/// The fifteen factors of Eq. 8 (normalized where the kind says so).
fn margins<'a>(crane: &'a Crane, statics: &'a Statics) -> impl Iterator<Item = f64> + 'a {
    let p = crane.params();
    let normalized = p.cost_kind == CostKind::Normalized;
    let thrust = (0..3).map(move |k| {
        let m = p.max_thrust[k] - statics.thrust_max[k];
        if normalized { m / p.max_thrust[k] } else { m }
    });
    let tension = (0..6).flat_map(move |k| {
        let range = if normalized {
            p.tension_max[k] - p.tension_min[k]
        } else {
            1.0
        };
        [
            (statics.tension_min[k] - p.tension_min[k]) / range,
            (p.tension_max[k] - statics.tension_max[k]) / range,
        ]
    });
    thrust.chain(tension)
}
