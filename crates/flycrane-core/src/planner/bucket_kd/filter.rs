//! The `f32` rounding bound ([`Filter`]): when an `f32` squared distance proves a point, or a
//! leaf's box, strictly farther than the best point so far.

use super::{U32, f32_distance_limit, max_abs};

/// When an `f32` squared distance proves a point (or a box) strictly farther than the best.
///
/// With u = 2⁻²⁴ and M the largest |coordinate| of the query and the points, each rounded
/// coordinate is within uM of its `f64` value and each rounded difference t̃ₖ within 4.01uM
/// of the exact one, so |t̃ − t| ≤ κ = √dim · 6uM; summing dim squares in `f32` is within a
/// relative γ = 2(dim + 2)u of Σt̃ₖ². Hence |t| ≥ √(s̃ / (1 + γ)) − κ, and s̃ > (1 + γ)(√best +
/// κ)² proves |t| > √best. The same holds for the distance to the box of a leaf's rounded
/// points: the exact points lie within uM of it in each coordinate, and the rounded gaps are
/// within 3.01uM of the exact ones, 4.01uM in all, inside the same κ.
pub(super) struct Filter {
    /// False when the coordinates are too large for `f32`.
    pub(super) usable: bool,
    kappa: f64,
    gamma: f64,
    /// 1 / (1 − γ), rounded up.
    shrunk: f64,
    /// Squared `f32` distances above this prove a point farther than the best.
    threshold: f64,
    /// The least `f32` above the threshold (NaN while it is +∞, which no `f32` exceeds): an
    /// `f32` squared distance `r` proves a point farther exactly when `r >= cut`.
    pub(super) cut: f32,
}

impl Filter {
    // Called once a query, from `BucketKd::nearest`, which is compiled with `BucketKd`'s
    // module: inlined there while both were in one file, and with this attribute again (without
    // it, 15 instructions a query more under callgrind).
    #[inline]
    pub(super) fn new(dim: usize, q: &[f64], max_abs: f64) -> Self {
        let m = self::max_abs(max_abs, q);
        let gamma = 2.0 * (dim as f64 + 2.0) * U32;
        Self {
            // Far below `F32_SAFE`, the bound for rounding coordinates alone.
            usable: m.is_finite() && m < f32_distance_limit(dim),
            kappa: (dim as f64).sqrt() * 6.0 * U32 * m,
            gamma,
            shrunk: (1.0 + 1e-12) / (1.0 - gamma),
            threshold: f64::INFINITY,
            cut: f32::NAN,
        }
    }

    /// Sets the threshold, and the `cut` that goes with it.
    fn set_threshold(&mut self, threshold: f64) {
        self.threshold = threshold;
        self.cut = if threshold == f64::INFINITY {
            f32::NAN
        } else {
            // Rounded to nearest, so the least f32 above is this or the next.
            let t = threshold as f32;
            if f64::from(t) > threshold {
                t
            } else {
                t.next_up()
            }
        };
    }

    /// The threshold for a best at distance at most `r − κ`: (1 + γ) r², where the last
    /// factor and term absorb this line's own rounding and f32 underflow.
    fn threshold_within(&self, r: f64) -> f64 {
        (1.0 + self.gamma) * r * r * (1.0 + 1e-12) + 1e-30
    }

    /// The best is now at squared distance `d2`.
    pub(super) fn set_best(&mut self, d2: f64) {
        self.set_threshold(self.threshold_within(d2.sqrt() + self.kappa));
    }

    /// Some point has `f32` squared distance `s`, so the best is at most (√(s / (1 − γ)) +
    /// κ)² away: tightens the threshold to that (never loosens it), and returns that bound on
    /// the best's squared distance (∞ when it is no tighter than the threshold).
    pub(super) fn bound_best(&mut self, s: f32) -> f64 {
        // NaN or no tighter than the threshold: nothing to gain.
        if f64::from(s).partial_cmp(&self.threshold) != Some(std::cmp::Ordering::Less) {
            return f64::INFINITY;
        }
        let r = (f64::from(s) * self.shrunk).sqrt() * (1.0 + 1e-12) + self.kappa;
        let upper = r * r * (1.0 + 1e-12);
        // As `set_best(upper)`, whose √upper + κ is at most r(1 + 1e-12) + κ, without its
        // square root.
        let threshold = self.threshold_within(r * (1.0 + 1e-12) + self.kappa);
        if threshold < self.threshold {
            self.set_threshold(threshold);
        }
        upper
    }

    /// True when `s` (an `f32` squared distance) proves the point strictly farther than the
    /// best; a NaN proves nothing.
    pub(super) fn proves_farther(&self, s: f32) -> bool {
        f64::from(s) > self.threshold
    }
}
