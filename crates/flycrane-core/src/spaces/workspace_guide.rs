//! The FlyCrane's workspace guide to its narrow passages (docs/design.md §Narrow passages,
//! docs/decisions/0011-narrow-passages.md): where the platform can be for a crane in a
//! *canonical posture* (level, every α at the drawn-in end of its range or at its
//! leaning-out end, one of [`TORSIONS`] torsions), and a bridge test on those positions that
//! finds the places where such a crane fits between two places where none does: a window,
//! a slot, a low room.
//!
//! - **Probes**: a position's verdict is whether some canonical posture there is
//!   collision-free (statics aside), kept per cell of a [`CELL`]-metre grid over the bounds
//!   the first time it is asked (a lock-free memo, so that the space stays `Sync` and the
//!   verdicts stay a pure function of the scene: planning is deterministic).
//! - **Bridge** (Hsu et al. 2003, in the workspace): `p1` uniform and blocked, `p2` about
//!   `N(0, σ²)` per axis from it and blocked, their midpoint free; up to [`TRIES`] pairs.
//! - **Near a passage**: a position about `N(0, (σ/2)²)` per axis from one found before where
//!   a canonical posture fits ([`WorkspaceGuide::sample_near`]).
//! - **Sample**: the crane at that position with the torsion within half a torsion step of
//!   the probe's that fitted, the tilt up to [`COMPACT_TILT`] · θ_max, and each α *retracted*:
//!   drawn over its range, then moved toward the probe's α just far enough that the crane is
//!   collision-free. It need not be valid: the planner extends toward it.
//!
//! Nothing here is tuned to a scene: the probes are the crane's own extremes, the grid is the
//! bounds' and σ is the crane's reach.

use super::flycrane::uniform;
use crate::model::{Configuration, TiltTorsion, Vec3};
use crate::planner::gaussian;
use crate::validity::Validator;
use rand_chacha::ChaCha8Rng;
use std::sync::atomic::{AtomicU8, Ordering};

/// The grid's cell, m.
pub const CELL: f64 = 0.1;
/// Torsions probed per posture, spread over the torsion range.
pub const TORSIONS: usize = 6;
/// Pairs a guided draw tries before it gives up (the planner then samples uniformly).
pub const TRIES: usize = 16;
/// Bisection steps of a retraction.
pub const RETRACTION_STEPS: usize = 4;
/// Positions a draw near a passage tries.
pub const NEAR_TRIES: usize = 4;
/// A guided sample's tilt cap, as a share of θ_max.
pub const COMPACT_TILT: f64 = 1.0 / 3.0;
/// Grids larger than this many cells are not kept (the guide then probes every time).
const MAX_CELLS: usize = 1 << 24;

/// Not yet probed.
const UNKNOWN: u8 = 0;
/// No canonical posture fits.
const BLOCKED: u8 = 1;
/// `FITS + k` : posture `k` fits (k = level · TORSIONS + torsion index).
const FITS: u8 = 2;

/// The guide of one scene.
#[derive(Debug)]
pub struct WorkspaceGuide {
    min: Vec3,
    max: Vec3,
    cells: [usize; 3],
    memo: Vec<AtomicU8>,
    /// The bridge's σ per axis, m (the crane's reach).
    sigma: f64,
}

/// One canonical posture: where in the α range (an index of [`LEVELS`]), and which torsion.
#[derive(Clone, Copy, Debug)]
struct Posture {
    level: usize,
    torsion: usize,
}

/// The probed α, as a share of the α range from its low end: drawn in (the high end; how a
/// crane threads a window or a slot) and leaning out (how it passes under a
/// ceiling). Probed in this order.
const LEVELS: [f64; 2] = [1.0, 0.0];

impl WorkspaceGuide {
    /// The guide over `validator`'s bounds; σ is `reach`, the crane's size in metres.
    pub fn new(validator: &Validator, reach: f64) -> Self {
        let b = &validator.bounds;
        let cells = [0, 1, 2].map(|k| {
            let span = (b.position_max[k] - b.position_min[k]).max(0.0);
            ((span / CELL).ceil() as usize).max(1)
        });
        let n = cells.iter().try_fold(1usize, |acc, &c| acc.checked_mul(c));
        let n = n.filter(|&n| n <= MAX_CELLS).unwrap_or(0);
        Self {
            min: b.position_min,
            max: b.position_max,
            cells,
            memo: (0..n).map(|_| AtomicU8::new(UNKNOWN)).collect(),
            sigma: reach,
        }
    }

    /// A guided configuration, or `None` after [`TRIES`] pairs found no passage.
    pub fn sample(&self, validator: &Validator, rng: &mut ChaCha8Rng) -> Option<Configuration> {
        for _ in 0..TRIES {
            let p1 = self.uniform_position(rng);
            if self.fits(validator, p1).is_some() {
                continue;
            }
            let p2 = p1 + Vec3::from_fn(|_, _| self.sigma * gaussian(rng));
            if !self.inside(p2) || self.fits(validator, p2).is_some() {
                continue;
            }
            let mid = (p1 + p2) * 0.5;
            if let Some(posture) = self.fits(validator, mid) {
                return Some(self.around(validator, mid, posture, rng));
            }
        }
        None
    }

    /// A guided configuration at a position about `N(0, (σ/2)²)` per axis from `p` where a
    /// canonical posture fits (up to [`NEAR_TRIES`] positions), or `None`.
    pub fn sample_near(
        &self,
        validator: &Validator,
        p: Vec3,
        rng: &mut ChaCha8Rng,
    ) -> Option<Configuration> {
        for _ in 0..NEAR_TRIES {
            let q = p + Vec3::from_fn(|_, _| 0.5 * self.sigma * gaussian(rng));
            if !self.inside(q) {
                continue;
            }
            if let Some(posture) = self.fits(validator, q) {
                return Some(self.around(validator, q, posture, rng));
            }
        }
        None
    }

    fn uniform_position(&self, rng: &mut ChaCha8Rng) -> Vec3 {
        Vec3::from_fn(|k, _| uniform(rng, [self.min[k], self.max[k]]))
    }

    fn inside(&self, p: Vec3) -> bool {
        (0..3).all(|k| p[k] >= self.min[k] && p[k] <= self.max[k])
    }

    /// The first canonical posture that fits at `p`'s cell (probed at the cell's centre).
    fn fits(&self, validator: &Validator, p: Vec3) -> Option<Posture> {
        let Some(index) = self.cell(p) else {
            return self.probe(validator, p);
        };
        let code = match self.memo[index].load(Ordering::Relaxed) {
            UNKNOWN => {
                let code = match self.probe(validator, self.centre(index)) {
                    Some(posture) => FITS + posture_code(posture),
                    None => BLOCKED,
                };
                self.memo[index].store(code, Ordering::Relaxed);
                code
            }
            code => code,
        };
        (code >= FITS).then(|| {
            let k = (code - FITS) as usize;
            Posture {
                level: k / TORSIONS,
                torsion: k % TORSIONS,
            }
        })
    }

    /// The memo's index of `p`'s cell, `None` where nothing is kept.
    fn cell(&self, p: Vec3) -> Option<usize> {
        if self.memo.is_empty() || !self.inside(p) {
            return None;
        }
        let [i, j, k] = [0, 1, 2].map(|a| {
            let f = ((p[a] - self.min[a]) / CELL).floor() as usize;
            f.min(self.cells[a] - 1)
        });
        Some((i * self.cells[1] + j) * self.cells[2] + k)
    }

    fn centre(&self, index: usize) -> Vec3 {
        let k = index % self.cells[2];
        let j = (index / self.cells[2]) % self.cells[1];
        let i = index / (self.cells[2] * self.cells[1]);
        let c = [i, j, k];
        Vec3::from_fn(|a, _| (self.min[a] + (c[a] as f64 + 0.5) * CELL).min(self.max[a]))
    }

    /// The first posture ([`LEVELS`] in order, torsions in order) that is collision-free at
    /// `p`.
    fn probe(&self, validator: &Validator, p: Vec3) -> Option<Posture> {
        (0..LEVELS.len()).find_map(|level| {
            (0..TORSIONS).find_map(|torsion| {
                let posture = Posture { level, torsion };
                let q = canonical(validator, p, posture);
                validator.collision_free(&q).then_some(posture)
            })
        })
    }

    /// A configuration at `p` about `posture`: the torsion within half a step of the probe's,
    /// the tilt up to [`COMPACT_TILT`] θ_max, the azimuth uniform, and each α retracted
    /// ([`Self::retracted`]).
    fn around(
        &self,
        validator: &Validator,
        p: Vec3,
        posture: Posture,
        rng: &mut ChaCha8Rng,
    ) -> Configuration {
        let b = &validator.bounds;
        let step = torsion_step(b.torsion);
        let centre = torsion_at(b.torsion, posture.torsion);
        let torsion =
            (centre + uniform(rng, [-step / 2.0, step / 2.0])).clamp(b.torsion[0], b.torsion[1]);
        let cos_theta = uniform(rng, [(b.tilt_max * COMPACT_TILT).cos(), 1.0]);
        let tilt_torsion = TiltTorsion::new(
            uniform(rng, b.azimuth),
            cos_theta.clamp(-1.0, 1.0).acos(),
            torsion,
        );
        self.retracted(validator, p, tilt_torsion, posture, rng)
    }

    /// Retraction toward the probed posture: each α drawn uniformly over its range, then
    /// moved toward the probe's α by bisection ([`RETRACTION_STEPS`] halvings) to about the
    /// least change at which the crane is collision-free. The least extreme α that fits is
    /// usually the cheaper one: without it the guide's paths cost more
    /// (docs/decisions/0011-narrow-passages.md).
    fn retracted(
        &self,
        validator: &Validator,
        position: Vec3,
        tilt_torsion: TiltTorsion,
        posture: Posture,
        rng: &mut ChaCha8Rng,
    ) -> Configuration {
        let b = &validator.bounds;
        let drawn: [f64; 3] = [0, 1, 2].map(|_| uniform(rng, b.alpha));
        let probe = alpha_at(b.alpha, posture.level);
        let at = |t: f64| Configuration {
            position,
            tilt_torsion,
            alpha: drawn.map(|a| a + (probe - a) * t),
        };
        if validator.collision_free(&at(0.0)) {
            return at(0.0);
        }
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..RETRACTION_STEPS {
            let mid = 0.5 * (lo + hi);
            if validator.collision_free(&at(mid)) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        at(hi)
    }
}

fn posture_code(p: Posture) -> u8 {
    (p.level * TORSIONS + p.torsion) as u8
}

/// The α of level `level` in `[lo, hi]`.
fn alpha_at([lo, hi]: [f64; 2], level: usize) -> f64 {
    lo + (hi - lo) * LEVELS[level]
}

/// The level crane at `p` in `posture`.
fn canonical(validator: &Validator, p: Vec3, posture: Posture) -> Configuration {
    let b = &validator.bounds;
    let alpha = alpha_at(b.alpha, posture.level);
    Configuration {
        position: p,
        tilt_torsion: TiltTorsion::new(0.0, 0.0, torsion_at(b.torsion, posture.torsion)),
        alpha: [alpha; 3],
    }
}

/// The spacing of the probed torsions over `[lo, hi]`.
fn torsion_step([lo, hi]: [f64; 2]) -> f64 {
    (hi - lo).max(0.0) / TORSIONS as f64
}

/// The `k`-th probed torsion: the centres of [`TORSIONS`] equal parts of `[lo, hi]`.
fn torsion_at(range: [f64; 2], k: usize) -> f64 {
    range[0] + (k as f64 + 0.5) * torsion_step(range)
}
