//! Path metrics (Table I, docs/design.md §Metrics) over configurations sampled every `edge_resolution`
//! along the path: avgC (mean cost), maxC, MW (mechanical work, Σ max(0, c_{k+1} − c_k)),
//! IC (integral of cost, Σ ½ (c_k + c_{k+1}) · d(q_k, q_{k+1})) and the path length.

use super::Space;
use super::space::edge_steps;

/// The quality of one path.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PathMetrics {
    /// Mean cost of the sampled configurations.
    pub avg_cost: f64,
    /// Highest cost.
    pub max_cost: f64,
    /// Mechanical work.
    pub mechanical_work: f64,
    /// Integral of the cost along the path.
    pub integral_cost: f64,
    /// Length in the space's distance.
    pub length: f64,
}

/// The distance along `path` to each waypoint: `[0, d01, d01 + d12, …]`.
pub fn arc_lengths<S: Space>(space: &S, path: &[S::State]) -> Vec<f64> {
    let mut arc = Vec::with_capacity(path.len());
    let mut total = 0.0;
    arc.push(total);
    for w in path.windows(2) {
        total += space.distance(&w[0], &w[1]);
        arc.push(total);
    }
    arc
}

/// The configuration at distance `s` along `path` (with `arc` from [`arc_lengths`]) and the
/// index of the edge it lies on. `path` must hold at least two waypoints.
pub fn point_at<S: Space>(space: &S, path: &[S::State], arc: &[f64], s: f64) -> (usize, S::State) {
    let k = arc.partition_point(|&a| a <= s).clamp(1, path.len() - 1) - 1;
    let len = arc[k + 1] - arc[k];
    let t = if len > 0.0 {
        ((s - arc[k]) / len).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (k, space.interpolate(&path[k], &path[k + 1], t))
}

/// Configurations along `path`, at most `resolution` apart, including every waypoint.
pub fn sample_path<S: Space>(space: &S, path: &[S::State], resolution: f64) -> Vec<S::State> {
    let mut out: Vec<S::State> = path.first().cloned().into_iter().collect();
    for w in path.windows(2) {
        let d = space.distance(&w[0], &w[1]);
        let n = edge_steps(d, resolution);
        out.extend((1..=n).map(|k| space.interpolate(&w[0], &w[1], k as f64 / n as f64)));
    }
    out
}

/// The metrics of `path`; an invalid sampled configuration counts as infinite cost.
pub fn path_metrics<S: Space>(space: &S, path: &[S::State], resolution: f64) -> PathMetrics {
    let samples = sample_path(space, path, resolution);
    let costs: Vec<f64> = samples
        .iter()
        .map(|s| space.cost(s).unwrap_or(f64::INFINITY))
        .collect();
    let mut m = PathMetrics {
        avg_cost: costs.iter().sum::<f64>() / costs.len().max(1) as f64,
        max_cost: costs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        ..Default::default()
    };
    for k in 1..samples.len() {
        let d = space.distance(&samples[k - 1], &samples[k]);
        m.mechanical_work += (costs[k] - costs[k - 1]).max(0.0);
        m.integral_cost += 0.5 * (costs[k] + costs[k - 1]) * d;
        m.length += d;
    }
    m
}
