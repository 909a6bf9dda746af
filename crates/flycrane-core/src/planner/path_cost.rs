//! The path cost the optimal planners (RRT*, T-RRT*, AT-RRT) minimise, docs/design.md §Path
//! cost: the mechanical work of the path (the paper's MW, Section IV-A: the sum of the
//! positive cost increases between successive configurations), as OMPL's
//! `MechanicalWorkOptimizationObjective` defines it, plus `w` × length so that among paths
//! of equal work (across a plateau) the shorter is cheaper.
//!
//! Unlike OMPL, which compares only an edge's two ends, an edge's work is summed over the
//! configurations at most `edge_resolution` apart that the validity check visits (the same
//! ones [`super::metrics::sample_path`] measures): so a tree node's cost-to-come is exactly
//! the MW (+ w·length) the metrics give its path, however often it was rewired, and an edge
//! over a ridge costs the ridge.

use super::Space;
use super::space::edge_steps;

/// OMPL's default `w` (`MechanicalWorkOptimizationObjective`'s path-length weight, 1e-5):
/// costs then compare with OMPL's directly, and on the FlyCrane (costs of order 0.1–1 over
/// paths of a few metres) length only breaks ties between paths of equal work.
pub const DEFAULT_LENGTH_WEIGHT: f64 = 1e-5;

/// The cost of moving from `a` (whose cost is `c_a`) to `b`: Σ max(0, c_k − c_{k−1}) over
/// the configurations at most `resolution` apart from `a` to `b` (`c_0 = c_a`), plus
/// `weight` · d(a, b); `None` where one of them is invalid (so it also checks the edge, as
/// [`Space::edge_valid`] does, with the same configurations).
pub fn edge_cost<S: Space>(
    space: &S,
    a: &S::State,
    c_a: f64,
    b: &S::State,
    resolution: f64,
    weight: f64,
) -> Option<f64> {
    let d = space.distance(a, b);
    let n = edge_steps(d, resolution);
    let mut work = 0.0;
    let mut previous = c_a;
    for k in 1..=n {
        let c = space.cost(&space.interpolate(a, b, k as f64 / n as f64))?;
        work += (c - previous).max(0.0);
        previous = c;
    }
    Some(work + weight * d)
}

/// [`edge_cost`], but given up (`None`) once it is proved to exceed `budget`, and with the
/// space's deferred checks ([`Space::passes_deferred`]) run last, only on an edge that was
/// not: what choose-parent and rewiring ask of an edge that wins only below a budget.
///
/// The end's cost comes first, so that the work so far plus the rise still to come to the
/// end bounds the edge's work from below at every configuration; a `budget` a little above
/// the exact limit keeps rounding from giving up an edge that [`edge_cost`] would let win.
/// Where it returns `Some`, the cost is [`edge_cost`]'s to the bit.
pub fn edge_cost_within<S: Space>(
    space: &S,
    a: &S::State,
    c_a: f64,
    b: &S::State,
    resolution: f64,
    weight: f64,
    budget: f64,
) -> Option<f64> {
    let d = space.distance(a, b);
    let n = edge_steps(d, resolution);
    let at = |k: usize| space.interpolate(a, b, k as f64 / n as f64);
    let c_end = space.cost_deferring(&at(n))?;
    let length = weight * d;
    let mut work = 0.0;
    let mut previous = c_a;
    for k in 1..=n {
        let c = if k == n {
            c_end
        } else {
            space.cost_deferring(&at(k))?
        };
        work += (c - previous).max(0.0);
        previous = c;
        if work + (c_end - c).max(0.0) + length > budget {
            return None;
        }
    }
    (1..=n)
        .all(|k| space.passes_deferred(&at(k)))
        .then_some(work + length)
}

/// The cost of `path` (the sum of its edges' [`edge_cost`]); `None` where it passes an
/// invalid configuration.
pub fn path_cost<S: Space>(
    space: &S,
    path: &[S::State],
    resolution: f64,
    weight: f64,
) -> Option<f64> {
    let mut total = 0.0;
    let mut c_from = space.cost(path.first()?)?;
    for w in path.windows(2) {
        total += edge_cost(space, &w[0], c_from, &w[1], resolution, weight)?;
        c_from = space.cost(&w[1])?;
    }
    Some(total)
}

/// A lower bound of [`edge_cost`] from the two ends alone: the work is at least the rise
/// from `c_a` to `c_b`. It lets choose-parent and rewiring skip edges that cannot win.
pub fn edge_cost_bound(c_a: f64, c_b: f64, distance: f64, weight: f64) -> f64 {
    (c_b - c_a).max(0.0) + weight * distance
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::metrics::path_metrics;
    use rand_chacha::ChaCha8Rng;

    /// A line with cost sin(3x), valid where x < 4; `lazy`, that wall is its deferred check.
    struct Wave {
        lazy: bool,
    }

    const WAVE: Wave = Wave { lazy: false };
    const LAZY_WAVE: Wave = Wave { lazy: true };

    impl Space for Wave {
        type State = f64;
        fn sample(&self, _: &mut ChaCha8Rng) -> f64 {
            0.0
        }
        fn distance(&self, a: &f64, b: &f64) -> f64 {
            (a - b).abs()
        }
        fn interpolate(&self, a: &f64, b: &f64, t: f64) -> f64 {
            a + (b - a) * t
        }
        fn cost(&self, x: &f64) -> Option<f64> {
            (*x < 4.0).then(|| (3.0 * x).sin())
        }
        fn cost_deferring(&self, x: &f64) -> Option<f64> {
            if self.lazy {
                Some((3.0 * x).sin())
            } else {
                self.cost(x)
            }
        }
        fn passes_deferred(&self, x: &f64) -> bool {
            !self.lazy || *x < 4.0
        }
        fn embedding_dim(&self) -> usize {
            1
        }
        fn embed(&self, x: &f64, out: &mut [f64]) {
            out[0] = *x;
        }
    }

    #[test]
    fn a_path_costs_its_metrics_mechanical_work_plus_weighted_length() {
        let path = [0.0, 0.7, 2.9, 1.3, 3.5];
        let m = path_metrics(&WAVE, &path, 0.01);
        let cost = path_cost(&WAVE, &path, 0.01, 0.5).expect("valid");
        assert!((cost - (m.mechanical_work + 0.5 * m.length)).abs() < 1e-12);
        // Over a ridge, the ends alone see no rise; the samples see the climb.
        let over = edge_cost(&WAVE, &0.0, 0.0, &2.0, 0.01, 0.0).expect("valid");
        assert!(over > 0.99 && edge_cost_bound(0.0, (6.0f64).sin(), 2.0, 0.0) == 0.0);
        assert_eq!(edge_cost(&WAVE, &3.0, 0.4, &4.5, 0.01, 0.0), None);
    }

    #[test]
    fn an_edge_within_its_budget_costs_what_edge_cost_says_and_one_beyond_it_nothing() {
        let ends: [(f64, f64); 5] = [(0.0, 2.0), (0.7, 2.9), (2.9, 1.3), (3.5, 4.5), (1.0, 3.9)];
        for (a, b) in ends {
            let c_a = (3.0 * a).sin();
            let exact = edge_cost(&WAVE, &a, c_a, &b, 0.01, 0.5);
            for budget in [f64::INFINITY, 10.0, 1.0, 0.5, 0.0] {
                let want = exact.filter(|&e| e <= budget).map(f64::to_bits);
                for got in [
                    edge_cost_within(&LAZY_WAVE, &a, c_a, &b, 0.01, 0.5, budget),
                    edge_cost_within(&WAVE, &a, c_a, &b, 0.01, 0.5, budget),
                ] {
                    assert_eq!(got.map(f64::to_bits), want, "{a} → {b} within {budget}");
                }
            }
        }
    }
}
