//! The FlyCrane planning space (DESIGN.md §5): configurations `q = (p, τ, α)`, valid when
//! statically feasible, inside the bounds and collision-free, with the cost c(q).
//!
//! - Distance: the RMS displacement of the platform's distinct attachment points (three for an
//!   octahedral platform, six for a generic one) and the three robots, in metres; Euclidean on
//!   the embedding that stacks those points scaled by `1/sqrt(K)` (R^18 or R^27), expressed in
//!   the orthonormal Helmert basis (centroid first, then contrasts) for the k-d tree's sake.
//! - Interpolation: `p` and `α` linear, `R` by slerp.
//! - Sampling: `p` uniform in the bounds box, the tilt direction uniform on the spherical cap
//!   `θ ≤ θ_max` (cos θ uniform), φ, σ and α uniform in their ranges.

use crate::model::{Configuration, CraneState, TiltTorsion, Vec3};
use crate::planner::Space;
use crate::scene::Scene;
use crate::validity::Validator;
use nalgebra::{Rotation3, UnitQuaternion};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// The planning space of one scene.
#[derive(Debug)]
pub struct FlyCraneSpace {
    validator: Validator,
    /// Indices of the distinct attachment points.
    distinct: Vec<usize>,
}

impl FlyCraneSpace {
    /// The space of `scene` (builds its collision world once).
    pub fn new(scene: &Scene) -> Self {
        Self {
            validator: Validator::new(scene),
            distinct: scene.crane.distinct_attachments(),
        }
    }

    /// The validator behind [`Space::cost`] (the same code path as `flycrane inspect`).
    pub fn validator(&self) -> &Validator {
        &self.validator
    }

    /// Number of points the distance averages over.
    fn points(&self) -> usize {
        self.distinct.len() + 3
    }
}

fn uniform(rng: &mut ChaCha8Rng, [lo, hi]: [f64; 2]) -> f64 {
    if hi > lo {
        rng.random_range(lo..=hi)
    } else {
        lo
    }
}

impl Space for FlyCraneSpace {
    type State = Configuration;

    fn sample(&self, rng: &mut ChaCha8Rng) -> Configuration {
        let b = &self.validator.bounds;
        let position = Vec3::from_fn(|k, _| uniform(rng, [b.position_min[k], b.position_max[k]]));
        let cos_theta = uniform(rng, [b.tilt_max.cos(), 1.0]);
        let tilt_torsion = TiltTorsion::new(
            uniform(rng, b.azimuth),
            cos_theta.clamp(-1.0, 1.0).acos(),
            uniform(rng, b.torsion),
        );
        let alpha = [0, 1, 2].map(|_| uniform(rng, b.alpha));
        Configuration {
            position,
            tilt_torsion,
            alpha,
        }
    }

    fn distance(&self, a: &Configuration, b: &Configuration) -> f64 {
        let crane = &self.validator.crane;
        let (sa, sb) = (CraneState::new(crane, a), CraneState::new(crane, b));
        let mut sum = 0.0;
        for &i in &self.distinct {
            sum += (sa.attachments[i] - sb.attachments[i]).norm_squared();
        }
        for k in 0..3 {
            sum += (sa.robots[k] - sb.robots[k]).norm_squared();
        }
        (sum / self.points() as f64).sqrt()
    }

    fn interpolate(&self, a: &Configuration, b: &Configuration, t: f64) -> Configuration {
        let qa =
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(a.rotation()));
        let qb =
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(b.rotation()));
        // Rotations at 180° have no unique slerp; nlerp's choice is as good as any there.
        let q = qa
            .try_slerp(&qb, t, 1e-12)
            .unwrap_or_else(|| qa.nlerp(&qb, t));
        let r = q.to_rotation_matrix().into_inner();
        Configuration {
            position: a.position + (b.position - a.position) * t,
            tilt_torsion: TiltTorsion::from_rotation(&r),
            alpha: [0, 1, 2].map(|k| a.alpha[k] + (b.alpha[k] - a.alpha[k]) * t),
        }
    }

    fn cost(&self, q: &Configuration) -> Option<f64> {
        self.validator.cost_if_valid(q)
    }

    fn embedding_dim(&self) -> usize {
        3 * self.points()
    }

    fn embed(&self, q: &Configuration, out: &mut [f64]) {
        // The K points, each scaled by 1/sqrt(K), then mixed by the orthonormal Helmert
        // matrix across points: distances are unchanged, but the first three numbers are the
        // centroid and the rest are contrasts between points, so a k-d tree splits on
        // uncorrelated coordinates instead of on six copies of the crane's position.
        let state = CraneState::new(&self.validator.crane, q);
        let k = self.points();
        let scale = 1.0 / (k as f64).sqrt();
        let mut points = [Vec3::zeros(); 9];
        for (slot, p) in points.iter_mut().zip(
            self.distinct
                .iter()
                .map(|&i| state.attachments[i])
                .chain(state.robots),
        ) {
            *slot = p * scale;
        }
        let points = &points[..k];
        let mut prefix = Vec3::zeros();
        for (j, p) in points.iter().enumerate() {
            let row = if j == 0 {
                points.iter().sum::<Vec3>() * scale
            } else {
                // Row j: the first j points against point j.
                let n = j as f64;
                (prefix - p * n) / (n * (n + 1.0)).sqrt()
            };
            prefix += p;
            out[3 * j..3 * j + 3].copy_from_slice(&[row.x, row.y, row.z]);
        }
    }
}
