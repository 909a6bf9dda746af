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
                "cable {cable}: lowest tension {lowest:.2} N below tension_min {limit:.2} N"
            ),
            Violation::TensionHigh {
                cable,
                highest,
                limit,
            } => write!(
                f,
                "cable {cable}: highest tension {highest:.2} N above tension_max {limit:.2} N"
            ),
            Violation::Thrust {
                robot,
                required,
                limit,
            } => write!(
                f,
                "robot {robot}: required thrust {required:.2} N above max_thrust {limit:.2} N"
            ),
        }
    }
}

/// Every static constraint `eval` violates, in a fixed order: Jacobian, then cables 1–6 (low,
/// high), then robots 1–3. Empty exactly when the configuration is statically feasible.
// The negated comparisons are deliberate: a NaN value must count as a violation.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::crane::test_params;
    use crate::model::{Configuration, CraneParams};

    fn crane(max_thrust: f64, tension_max: f64) -> Crane {
        Crane::new(CraneParams {
            max_thrust: [max_thrust; 3],
            tension_max: [tension_max; 6],
            ..test_params()
        })
        .unwrap()
    }

    #[test]
    fn names_each_violated_constraint_with_its_values() {
        let q = Configuration::from_degrees([0.0; 3], [0.0; 3], [55.0; 3]);
        let c = crane(20.06, 10.0);
        assert!(violations(&c, &c.evaluate(&q)).is_empty());
        let c = crane(5.0, 3.0);
        let v: Vec<String> = violations(&c, &c.evaluate(&q))
            .iter()
            .map(ToString::to_string)
            .collect();
        assert_eq!(v.len(), 6 + 3, "{v:?}");
        assert!(
            v[0].starts_with("cable 1: highest tension ")
                && v[0].ends_with(" N above tension_max 3.00 N")
        );
        assert!(
            v[6].starts_with("robot 1: required thrust ")
                && v[6].ends_with(" N above max_thrust 5.00 N")
        );
    }

    #[test]
    fn a_singular_jacobian_is_one_violation() {
        let c = crane(20.06, 10.0);
        // α = 0 lays every cable in the platform plane: no vertical support at all.
        let q = Configuration::from_degrees([0.0; 3], [0.0; 3], [0.0; 3]);
        let v = violations(&c, &c.evaluate(&q));
        assert!(
            matches!(v.as_slice(), [Violation::SingularJacobian { .. }]),
            "{v:?}"
        );
    }
}
