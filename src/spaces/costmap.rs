//! A 2-D cost map: a rectangle of the plane whose cost is a smooth landscape, a base level plus
//! Gaussian hills (positive heights) and valleys (negative ones), with disc obstacles. Cost is
//! kept ≥ `floor` so that it stays positive, as T-RRT expects.

use crate::planner::Space;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// A Gaussian bump `height · exp(−|x − centre|² / (2 σ²))`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hill {
    /// Centre.
    pub centre: [f64; 2],
    /// Height (negative for a valley).
    pub height: f64,
    /// Width σ.
    pub sigma: f64,
}

/// The cost-map space.
#[derive(Clone, Debug, PartialEq)]
pub struct CostMap {
    /// Lowest corner.
    pub min: [f64; 2],
    /// Highest corner.
    pub max: [f64; 2],
    /// Cost where there are no hills.
    pub base: f64,
    /// The landscape.
    pub hills: Vec<Hill>,
    /// Disc obstacles: centre and radius.
    pub discs: Vec<([f64; 2], f64)>,
    /// Lowest cost anywhere.
    pub floor: f64,
}

impl CostMap {
    /// The landscape's cost at `p`, ignoring bounds and obstacles.
    pub fn height(&self, p: &[f64; 2]) -> f64 {
        let mut c = self.base;
        for h in &self.hills {
            let d2 = (p[0] - h.centre[0]).powi(2) + (p[1] - h.centre[1]).powi(2);
            c += h.height * (-d2 / (2.0 * h.sigma * h.sigma)).exp();
        }
        c.max(self.floor)
    }
}

impl Space for CostMap {
    type State = [f64; 2];

    fn sample(&self, rng: &mut ChaCha8Rng) -> [f64; 2] {
        [
            rng.random_range(self.min[0]..=self.max[0]),
            rng.random_range(self.min[1]..=self.max[1]),
        ]
    }

    fn distance(&self, a: &[f64; 2], b: &[f64; 2]) -> f64 {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
    }

    fn interpolate(&self, a: &[f64; 2], b: &[f64; 2], t: f64) -> [f64; 2] {
        [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
    }

    fn cost(&self, p: &[f64; 2]) -> Option<f64> {
        let inside = (0..2).all(|k| p[k] >= self.min[k] && p[k] <= self.max[k]);
        let blocked = self
            .discs
            .iter()
            .any(|(c, r)| (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) < r * r);
        (inside && !blocked).then(|| self.height(p))
    }

    fn embedding_dim(&self) -> usize {
        2
    }

    fn embed(&self, s: &[f64; 2], out: &mut [f64]) {
        out.copy_from_slice(s);
    }
}
