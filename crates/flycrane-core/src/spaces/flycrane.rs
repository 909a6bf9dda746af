//! The FlyCrane planning space (docs/design.md §Space): configurations `q = (p, τ, α)`, valid when
//! statically feasible, inside the bounds and collision-free, with the cost c(q).
//!
//! - Distance: the RMS displacement of the platform's distinct attachment points (three for an
//!   octahedral platform, six for a generic one) and the three robots, in metres; Euclidean on
//!   the embedding that stacks those points scaled by `1/sqrt(K)` (R^18 or R^27), expressed in
//!   the space's principal axes (an orthonormal basis, so distances are unchanged), largest
//!   spread first, for the nearest-neighbour index's sake: its k-d tree on the first few
//!   numbers then splits where the space's configurations actually differ (the yaw of a
//!   puzzle piece, not only the crane's position).
//! - Interpolation: `p` and `α` linear, `R` by slerp.
//! - Sampling: `p` uniform in the bounds box, the tilt direction uniform on the spherical cap
//!   `θ ≤ θ_max` (cos θ uniform), φ, σ and α uniform in their ranges.

use super::workspace_guide::WorkspaceGuide;
use crate::model::{Configuration, CraneState, TiltTorsion, Vec3};
use crate::planner::Space;
use crate::scene::Scene;
use crate::validity::Validator;
use nalgebra::{DMatrix, Rotation3, SymmetricEigen, UnitQuaternion};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Samples of the space behind its principal axes.
const AXES_SAMPLES: usize = 4096;
/// Their seed (fixed: the same scene always gets the same axes).
const AXES_SEED: u64 = 0x5eed_a7e5;

/// The planning space of one scene.
#[derive(Debug)]
pub struct FlyCraneSpace {
    validator: Validator,
    /// Indices of the distinct attachment points.
    distinct: Vec<usize>,
    /// The principal axes of the stacked points over the space's samples, one per row,
    /// largest variance first (`dim × dim`, orthonormal).
    axes: DMatrix<f64>,
    /// Where a crane in a canonical posture fits ([`Space::sample_guided`]).
    guide: WorkspaceGuide,
}

impl FlyCraneSpace {
    /// The space of `scene` (builds its collision world once).
    pub fn new(scene: &Scene) -> Self {
        let validator = Validator::new(scene);
        let guide = WorkspaceGuide::new(&validator, reach(&validator));
        let mut space = Self {
            validator,
            distinct: scene.crane.distinct_attachments(),
            axes: DMatrix::zeros(0, 0),
            guide,
        };
        space.axes = space.principal_axes();
        space
    }

    /// The eigenvectors of the covariance of [`Self::stacked`] over [`AXES_SAMPLES`] seeded
    /// samples, as rows sorted by decreasing eigenvalue (the identity if that fails).
    fn principal_axes(&self) -> DMatrix<f64> {
        let dim = 3 * self.points();
        let mut rng = ChaCha8Rng::seed_from_u64(AXES_SEED);
        let mut samples = DMatrix::zeros(dim, AXES_SAMPLES);
        let mut x = [0.0; 27];
        for c in 0..AXES_SAMPLES {
            let q = self.sample(&mut rng);
            self.stacked(&q, &mut x[..dim]);
            samples.column_mut(c).copy_from_slice(&x[..dim]);
        }
        let mean = samples.column_mean();
        for mut c in samples.column_iter_mut() {
            c -= &mean;
        }
        let covariance = &samples * samples.transpose() / AXES_SAMPLES as f64;
        let eigen = SymmetricEigen::new(covariance);
        if !eigen.eigenvalues.iter().all(|v| v.is_finite()) {
            return DMatrix::identity(dim, dim);
        }
        let mut order: Vec<usize> = (0..dim).collect();
        order.sort_by(|&a, &b| eigen.eigenvalues[b].total_cmp(&eigen.eigenvalues[a]));
        DMatrix::from_fn(dim, dim, |r, c| eigen.eigenvectors[(c, order[r])])
    }

    /// The distinct attachment points and the robots of `q`, each scaled by `1/sqrt(K)`,
    /// stacked: Euclidean distances between these are [`Space::distance`].
    fn stacked(&self, q: &Configuration, out: &mut [f64]) {
        let state = CraneState::new(&self.validator.crane, q);
        let scale = 1.0 / (self.points() as f64).sqrt();
        let points = self
            .distinct
            .iter()
            .map(|&i| state.attachments[i])
            .chain(state.robots);
        for (slot, p) in out.chunks_exact_mut(3).zip(points) {
            slot.copy_from_slice(&[p.x * scale, p.y * scale, p.z * scale]);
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

/// How far the robots reach from P, m: the farthest robot of the level crane at the middle
/// of its α range (the workspace guide's σ).
fn reach(validator: &Validator) -> f64 {
    let b = &validator.bounds;
    let mid = 0.5 * (b.alpha[0] + b.alpha[1]);
    let q = Configuration {
        position: Vec3::zeros(),
        tilt_torsion: TiltTorsion::new(0.0, 0.0, 0.0),
        alpha: [mid; 3],
    };
    let state = CraneState::new(&validator.crane, &q);
    let far = state.robots.iter().map(|r| r.norm()).fold(0.0, f64::max);
    if far.is_finite() && far > 0.0 {
        far
    } else {
        1.0
    }
}

/// A uniform draw in `[lo, hi]` (`lo` where the range is empty).
pub(super) fn uniform(rng: &mut ChaCha8Rng, [lo, hi]: [f64; 2]) -> f64 {
    if hi > lo {
        rng.random_range(lo..=hi)
    } else {
        lo
    }
}

/// The straight segment's point at `t ∈ [0, 1]` from `a` to `b`, as the planner checks its
/// edges: the position and `α` linearly, the orientation along the shortest rotation (slerp).
pub fn interpolate(a: &Configuration, b: &Configuration, t: f64) -> Configuration {
    let qa = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(a.rotation()));
    let qb = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(b.rotation()));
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
        interpolate(a, b, t)
    }

    fn cost(&self, q: &Configuration) -> Option<f64> {
        self.validator.cost_if_valid(q)
    }

    /// The statics and the bounds; the collision test is the deferred check.
    fn cost_deferring(&self, q: &Configuration) -> Option<f64> {
        self.validator.cost_ignoring_contacts(q)
    }

    fn passes_deferred(&self, q: &Configuration) -> bool {
        self.validator.collision_free(q)
    }

    /// Touching an obstacle, itself or its load (statics and bounds aside).
    fn obstructed(&self, q: &Configuration) -> bool {
        !self.validator.collision_free(q)
    }

    fn guides(&self) -> bool {
        true
    }

    /// The workspace guide's bridge test ([`WorkspaceGuide`]): a crane drawn in (or leaning
    /// out) where it fits between two places where it does not.
    fn sample_guided(&self, rng: &mut ChaCha8Rng) -> Option<Configuration> {
        self.guide.sample(&self.validator, rng)
    }

    /// A guided sample within about the crane's reach of `q`'s position where a canonical
    /// posture fits.
    fn sample_guided_near(&self, q: &Configuration, rng: &mut ChaCha8Rng) -> Option<Configuration> {
        self.guide.sample_near(&self.validator, q.position, rng)
    }

    fn embedding_dim(&self) -> usize {
        3 * self.points()
    }

    /// Nine: the platform's position, tilt, torsion and the three α (docs/design.md
    /// §Configuration).
    fn dimension(&self) -> usize {
        9
    }

    fn embed(&self, q: &Configuration, out: &mut [f64]) {
        let dim = self.axes.nrows();
        let mut x = [0.0; 27];
        self.stacked(q, &mut x[..dim]);
        for (r, o) in out.iter_mut().enumerate().take(dim) {
            *o = (0..dim).map(|c| self.axes[(r, c)] * x[c]).sum();
        }
    }
}
