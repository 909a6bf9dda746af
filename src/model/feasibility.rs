//! The feasibility report: every violated static constraint, named with its values
//! ("cable 3: lowest tension 0.21 N below tension_min 0.50 N"). Indices are 1-based, as users
//! count cables and robots.

use super::statics::MAX_CONDITION;
use super::{Crane, Evaluation};
use std::fmt;

/// One violated static constraint.
#[derive(Clone, Debug, PartialEq)]
pub enum Violation {
    /// `J` singular or too badly conditioned: no statics at all.
    SingularJacobian {
        /// 2-norm condition number (∞ if exactly singular).
        condition: f64,
    },
    /// Eq. 5: `t_min ≤ f_min`.
    TensionLow {
        /// 1-based cable.
        cable: usize,
        /// `t_min`, N.
        lowest: f64,
        /// `f_min`, N.
        limit: f64,
    },
    /// Eq. 6: `t_max ≥ f_max`.
    TensionHigh {
        /// 1-based cable.
        cable: usize,
        /// `t_max`, N.
        highest: f64,
        /// `f_max`, N.
        limit: f64,
    },
    /// Eq. 7: `m ≥ h`.
    Thrust {
        /// 1-based robot.
        robot: usize,
        /// `m_ij`, N.
        required: f64,
        /// `h_ij`, N.
        limit: f64,
    },
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Violation::SingularJacobian { condition } => write!(
                f,
                "screw Jacobian singular (condition number {condition:.3e} above {MAX_CONDITION:.0e})"
            ),
            Violation::TensionLow {
                cable,
                lowest,
                limit,
            } => write!(
                f,
                "cable {cable}: lowest tension {lowest:.3} N not above tension_min {limit:.3} N"
            ),
            Violation::TensionHigh {
                cable,
                highest,
                limit,
            } => write!(
                f,
                "cable {cable}: highest tension {highest:.3} N not below tension_max {limit:.3} N"
            ),
            Violation::Thrust {
                robot,
                required,
                limit,
            } => write!(
                f,
                "robot {robot}: required thrust {required:.3} N not below max_thrust {limit:.3} N"
            ),
        }
    }
}

/// Every static constraint `eval` violates, in a fixed order: Jacobian, then cables 1–6 (low,
/// high), then robots 1–3. Empty exactly when the configuration is statically feasible.
pub fn violations(crane: &Crane, eval: &Evaluation) -> Vec<Violation> {
    let s = match &eval.statics {
        Ok(s) => s,
        Err(singular) => {
            return vec![Violation::SingularJacobian {
                condition: singular.condition,
            }];
        }
    };
    let p = crane.params();
    let mut out = Vec::new();
    for k in 0..6 {
        if !(s.tension_min[k] > p.tension_min[k]) {
            out.push(Violation::TensionLow {
                cable: k + 1,
                lowest: s.tension_min[k],
                limit: p.tension_min[k],
            });
        }
        if !(s.tension_max[k] < p.tension_max[k]) {
            out.push(Violation::TensionHigh {
                cable: k + 1,
                highest: s.tension_max[k],
                limit: p.tension_max[k],
            });
        }
    }
    for k in 0..3 {
        if !(s.thrust_max[k] < p.max_thrust[k]) {
            out.push(Violation::Thrust {
                robot: k + 1,
                required: s.thrust_max[k],
                limit: p.max_thrust[k],
            });
        }
    }
    out
}
