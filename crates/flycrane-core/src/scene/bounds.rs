//! The configuration bounds of `[bounds]`: a box for P, a spherical cap for the tilt, ranges for
//! azimuth, torsion and the three α. Angles are checked on the canonical tilt-and-torsion of the
//! rotation (so θ < 0 or θ = 0 with any φ mean what the rotation means), modulo 2π.

use crate::model::{Configuration, TiltTorsion, Vec3};
use std::f64::consts::TAU;

/// Validated bounds, angles in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Lowest corner of the box for P, m.
    pub position_min: Vec3,
    /// Highest corner, m.
    pub position_max: Vec3,
    /// θ_max.
    pub tilt_max: f64,
    /// `[lo, hi]` of φ.
    pub azimuth: [f64; 2],
    /// `[lo, hi]` of σ.
    pub torsion: [f64; 2],
    /// `[lo, hi]` of each α.
    pub alpha: [f64; 2],
}

/// True when `a` lies in `[lo, hi]` modulo 2π (with 1e-9 rad of slack for round-off).
pub fn angle_in_range(a: f64, [lo, hi]: [f64; 2]) -> bool {
    if hi - lo >= TAU - 1e-12 {
        return a.is_finite();
    }
    let k = (a - lo).rem_euclid(TAU);
    k <= hi - lo + 1e-9 || k >= TAU - 1e-9
}

const AXES: [&str; 3] = ["x", "y", "z"];
const ALPHAS: [&str; 3] = ["alpha_16", "alpha_23", "alpha_45"];

impl Bounds {
    /// True when `q` is inside every bound. No allocation.
    pub fn contains(&self, q: &Configuration) -> bool {
        let mut inside = true;
        self.visit(q, |_| inside = false);
        inside
    }

    /// Every bound `q` violates, as sentences ("position z = 6.500 m above position_max 6.000 m").
    pub fn violations(&self, q: &Configuration) -> Vec<String> {
        let mut out = Vec::new();
        self.visit(q, |v| out.push(v()));
        out
    }

    // The negated comparisons are deliberate: a NaN value must count as a violation.
    #[allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)]
    fn visit(&self, q: &Configuration, mut report: impl FnMut(&dyn Fn() -> String)) {
        for k in 0..3 {
            let v = q.position[k];
            if !(v >= self.position_min[k]) {
                report(&|| {
                    format!(
                        "position {} = {v:.3} m below position_min {:.3} m",
                        AXES[k], self.position_min[k]
                    )
                });
            }
            if !(v <= self.position_max[k]) {
                report(&|| {
                    format!(
                        "position {} = {v:.3} m above position_max {:.3} m",
                        AXES[k], self.position_max[k]
                    )
                });
            }
        }
        let tau = TiltTorsion::from_rotation(&q.rotation());
        if !(tau.theta <= self.tilt_max + 1e-12) {
            report(&|| {
                format!(
                    "tilt {:.3}° above tilt_max {:.3}°",
                    tau.theta.to_degrees(),
                    self.tilt_max.to_degrees()
                )
            });
        }
        if tau.theta > 1e-9 && !angle_in_range(tau.phi, self.azimuth) {
            report(&|| range_message("azimuth", tau.phi, self.azimuth));
        }
        if !angle_in_range(tau.sigma, self.torsion) {
            report(&|| range_message("torsion", tau.sigma, self.torsion));
        }
        for k in 0..3 {
            if !angle_in_range(q.alpha[k], self.alpha) {
                report(&|| range_message(ALPHAS[k], q.alpha[k], self.alpha));
            }
        }
    }
}

fn range_message(what: &str, a: f64, [lo, hi]: [f64; 2]) -> String {
    format!(
        "{what} {:.3}° outside [{:.3}°, {:.3}°]",
        a.to_degrees(),
        lo.to_degrees(),
        hi.to_degrees()
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bounds() -> Bounds {
        Bounds {
            position_min: Vec3::new(-1.0, -1.0, 0.0),
            position_max: Vec3::new(1.0, 1.0, 2.0),
            tilt_max: 30f64.to_radians(),
            azimuth: [-90f64.to_radians(), 90f64.to_radians()],
            torsion: [0.0, 45f64.to_radians()],
            alpha: [20f64.to_radians(), 110f64.to_radians()],
        }
    }

    #[test]
    fn angle_ranges_wrap() {
        let r = [170f64.to_radians(), 190f64.to_radians()];
        assert!(angle_in_range(-175f64.to_radians(), r));
        assert!(!angle_in_range(0.0, r));
        assert!(angle_in_range(
            400f64.to_radians(),
            [0.0, 45f64.to_radians()]
        ));
    }

    #[test]
    fn names_each_violation() {
        let b = bounds();
        let ok = Configuration::from_degrees([0.0, 0.0, 1.0], [0.0, 10.0, 20.0], [60.0; 3]);
        assert!(b.contains(&ok) && b.violations(&ok).is_empty());
        let bad =
            Configuration::from_degrees([2.0, 0.0, 1.0], [0.0, 40.0, 90.0], [60.0, 10.0, 60.0]);
        let v = b.violations(&bad);
        assert_eq!(v.len(), 4, "{v:?}");
        assert!(v[0].contains("position x"));
        assert!(v[1].contains("tilt"));
        assert!(v[2].contains("torsion"));
        assert!(v[3].contains("alpha_23"));
        assert!(!b.contains(&bad));
    }

    #[test]
    fn azimuth_is_free_on_a_level_platform_and_negative_tilt_flips_it() {
        let b = bounds();
        let level = Configuration::from_degrees([0.0, 0.0, 1.0], [180.0, 0.0, 20.0], [60.0; 3]);
        assert!(b.contains(&level));
        // θ = −10° at φ = 180° is θ = 10° at φ = 0°: inside the azimuth range.
        let flipped = Configuration::from_degrees([0.0, 0.0, 1.0], [180.0, -10.0, 20.0], [60.0; 3]);
        assert!(b.contains(&flipped));
        let outside = Configuration::from_degrees([0.0, 0.0, 1.0], [180.0, 10.0, 20.0], [60.0; 3]);
        assert!(!b.contains(&outside));
    }
}
