//! The transition test of T-RRT (Algorithm 2) and its adaptive temperature.
//!
//! Reject if `c_j > c_max`; accept if `c_j ≤ c_i`; uphill, accept if `exp(−(c_j − c_i)/T) > 0.5`
//! (the paper's deterministic test) or `> U(0, 1)` (the classical random draw), and then cool:
//! `T ← T / 2^((c_j − c_i)/(0.1 · costRange))` (not lowered when costRange is 0); on an uphill
//! rejection heat: `T ← T · 2^T_rate`.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// How an uphill move is judged.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TransitionMode {
    /// `exp(−Δc/T) > 0.5`, as printed in the paper.
    #[default]
    Deterministic,
    /// `exp(−Δc/T) > U(0, 1)`, the classical Metropolis draw.
    Random,
}

/// The outcome of one transition test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Transition {
    /// `c_j > c_max`.
    AboveMaxCost,
    /// `c_j ≤ c_i` (to `LEVEL_TOLERANCE`): always accepted.
    Downhill,
    /// Uphill and accepted with probability `exp(−Δc/T)`; the temperature was lowered.
    UphillAccepted {
        /// `exp(−(c_j − c_i)/T)` before the update.
        probability: f64,
    },
    /// Uphill and rejected; the temperature was raised.
    UphillRejected {
        /// `exp(−(c_j − c_i)/T)` before the update.
        probability: f64,
    },
}

impl Transition {
    /// True when the move is accepted.
    pub fn accepted(&self) -> bool {
        matches!(
            self,
            Transition::Downhill | Transition::UphillAccepted { .. }
        )
    }
}

/// Relative cost differences below this are level (accepted as downhill): rounding in the
/// model's arithmetic is ~1e-13 relative, which on a normalized FlyCrane cost of ~1e8 is ~1e-5,
/// far above T_init = 1e-6, so without it a level move (a pure translation or yaw) would be
/// judged by its rounding noise.
pub const LEVEL_TOLERANCE: f64 = 1e-9;

/// The adaptive temperature `T` and its parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Temperature {
    /// The current `T`.
    pub value: f64,
    /// `T_rate`: on a rejection, `T ← T · 2^T_rate`.
    pub rate: f64,
}

impl Temperature {
    /// Algorithm 2 for a move from cost `c_i` to `c_j`, given `c_max` and the tree's cost range
    /// (the planner asks [`Self::test_with_threshold`], which also says the threshold).
    #[cfg(test)]
    pub fn test(
        &mut self,
        c_i: f64,
        c_j: f64,
        c_max: f64,
        cost_range: f64,
        mode: TransitionMode,
        rng: &mut ChaCha8Rng,
    ) -> Transition {
        self.test_with_threshold(c_i, c_j, c_max, cost_range, mode, rng)
            .0
    }

    /// [`Temperature::test`], also returning what `exp(−Δc/T)` was compared with (0.5 or the
    /// draw u; `None` when the move was not uphill).
    pub fn test_with_threshold(
        &mut self,
        c_i: f64,
        c_j: f64,
        c_max: f64,
        cost_range: f64,
        mode: TransitionMode,
        rng: &mut ChaCha8Rng,
    ) -> (Transition, Option<f64>) {
        if c_j > c_max {
            return (Transition::AboveMaxCost, None);
        }
        if c_j <= c_i + LEVEL_TOLERANCE * c_i.abs().max(c_j.abs()) {
            return (Transition::Downhill, None);
        }
        let delta = c_j - c_i;
        let probability = (-delta / self.value).exp();
        let threshold = match mode {
            TransitionMode::Deterministic => 0.5,
            TransitionMode::Random => rng.random_range(0.0..1.0),
        };
        let verdict = if probability > threshold {
            if cost_range > 0.0 {
                self.value /= 2f64.powf(delta / (0.1 * cost_range));
            }
            Transition::UphillAccepted { probability }
        } else {
            self.value *= 2f64.powf(self.rate);
            Transition::UphillRejected { probability }
        };
        (verdict, Some(threshold))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn rng() -> ChaCha8Rng {
        ChaCha8Rng::seed_from_u64(1)
    }

    #[test]
    fn above_max_cost_is_rejected_without_touching_t() {
        let mut t = Temperature {
            value: 1.0,
            rate: 0.1,
        };
        assert_eq!(
            t.test(
                1.0,
                5.0,
                4.0,
                10.0,
                TransitionMode::Deterministic,
                &mut rng()
            ),
            Transition::AboveMaxCost
        );
        assert_eq!(t.value, 1.0);
    }

    #[test]
    fn downhill_and_level_moves_are_accepted_without_touching_t() {
        let mut t = Temperature {
            value: 1.0,
            rate: 0.1,
        };
        assert_eq!(
            t.test(
                2.0,
                1.0,
                f64::INFINITY,
                10.0,
                TransitionMode::Deterministic,
                &mut rng()
            ),
            Transition::Downhill
        );
        assert_eq!(
            t.test(
                2.0,
                2.0,
                f64::INFINITY,
                10.0,
                TransitionMode::Deterministic,
                &mut rng()
            ),
            Transition::Downhill
        );
        assert_eq!(t.value, 1.0);
    }

    #[test]
    fn accepted_uphill_cools_by_the_exact_factor() {
        // Δc = 0.5, T = 1: exp(−0.5) = 0.607 > 0.5 → accept, T ← 1 / 2^(0.5 / (0.1·10)) = 2^−0.5.
        let mut t = Temperature {
            value: 1.0,
            rate: 0.1,
        };
        let r = t.test(
            1.0,
            1.5,
            f64::INFINITY,
            10.0,
            TransitionMode::Deterministic,
            &mut rng(),
        );
        assert_eq!(
            r,
            Transition::UphillAccepted {
                probability: (-0.5f64).exp()
            }
        );
        assert!((t.value - 2f64.powf(-0.5)).abs() < 1e-15);
    }

    #[test]
    fn rejected_uphill_heats_by_two_to_the_rate() {
        // Δc = 1, T = 1: exp(−1) = 0.368 ≤ 0.5 → reject, T ← 2^0.1.
        let mut t = Temperature {
            value: 1.0,
            rate: 0.1,
        };
        let r = t.test(
            1.0,
            2.0,
            f64::INFINITY,
            10.0,
            TransitionMode::Deterministic,
            &mut rng(),
        );
        assert_eq!(
            r,
            Transition::UphillRejected {
                probability: (-1f64).exp()
            }
        );
        assert!((t.value - 2f64.powf(0.1)).abs() < 1e-15);
    }

    #[test]
    fn zero_cost_range_does_not_lower_t() {
        let mut t = Temperature {
            value: 1.0,
            rate: 0.1,
        };
        assert!(
            t.test(
                1.0,
                1.1,
                f64::INFINITY,
                0.0,
                TransitionMode::Deterministic,
                &mut rng()
            )
            .accepted()
        );
        assert_eq!(t.value, 1.0);
    }

    #[test]
    fn random_mode_accepts_about_as_often_as_the_probability() {
        let mut r = rng();
        let mut accepted = 0;
        for _ in 0..10_000 {
            let mut t = Temperature {
                value: 1.0,
                rate: 0.1,
            };
            accepted += t
                .test(
                    1.0,
                    2.0,
                    f64::INFINITY,
                    10.0,
                    TransitionMode::Random,
                    &mut r,
                )
                .accepted() as u32;
        }
        let rate = accepted as f64 / 10_000.0;
        assert!((rate - (-1f64).exp()).abs() < 0.02, "{rate}");
    }

    #[test]
    fn a_move_level_to_rounding_is_downhill_whatever_the_temperature() {
        let mut t = Temperature {
            value: 1e-6,
            rate: 0.1,
        };
        let c = 7.5e7;
        let noisy = c * (1.0 + 1e-13);
        assert_eq!(
            t.test(
                c,
                noisy,
                f64::INFINITY,
                1.0,
                TransitionMode::Deterministic,
                &mut rng()
            ),
            Transition::Downhill
        );
        assert_eq!(t.value, 1e-6);
        // A real climb of one part in a million is uphill.
        let up = c * (1.0 + 1e-6);
        assert!(matches!(
            t.test(
                c,
                up,
                f64::INFINITY,
                1.0,
                TransitionMode::Deterministic,
                &mut rng()
            ),
            Transition::UphillRejected { .. }
        ));
    }
}
