//! The planning space a planner runs in: states, how to sample them, how far apart and how to
//! move between them, and what each costs (`None` where a state is invalid).

use rand_chacha::ChaCha8Rng;

/// How many equal steps an edge of length `distance` is cut into so that its configurations
/// lie at most `resolution` apart (at least one): what the validity check, the metrics and
/// the path cost all visit.
pub fn edge_steps(distance: f64, resolution: f64) -> usize {
    (distance / resolution).ceil().max(1.0) as usize
}

/// A configuration space with a cost. Distances must be a metric; the embedding must be
/// Euclidean for that metric (`distance(a, b) = |embed(a) − embed(b)|`), so that nearest
/// neighbours can be searched on it.
pub trait Space: Send + Sync {
    /// One configuration.
    type State: Clone + Send + Sync + std::fmt::Debug;

    /// A random configuration, uniform in the space's bounds (need not be valid).
    fn sample(&self, rng: &mut ChaCha8Rng) -> Self::State;

    /// The distance between two configurations.
    fn distance(&self, a: &Self::State, b: &Self::State) -> f64;

    /// The configuration a fraction `t ∈ [0, 1]` of the way from `a` to `b`.
    fn interpolate(&self, a: &Self::State, b: &Self::State, t: f64) -> Self::State;

    /// The cost of a valid configuration, or `None` where it is invalid.
    fn cost(&self, s: &Self::State) -> Option<f64>;

    /// The cost of `s` where it passes the checks that come with the cost, leaving out those
    /// the space defers to [`Space::passes_deferred`] (the FlyCrane's collision test): `cost`
    /// is `Some(c)` exactly where this is `Some(c)` and `passes_deferred` holds. Edge costs
    /// that may lose anyway ([`super::path_cost::edge_cost_within`]) run the deferred checks
    /// last, only on an edge that wins.
    fn cost_deferring(&self, s: &Self::State) -> Option<f64> {
        self.cost(s)
    }

    /// The checks [`Space::cost_deferring`] leaves out (none unless the space says so).
    fn passes_deferred(&self, _s: &Self::State) -> bool {
        true
    }

    /// Length of [`Space::embed`]'s output.
    fn embedding_dim(&self) -> usize;

    /// The space's dimension d (the optimal planners' neighbourhood size grows with it):
    /// the embedding's unless the space says otherwise.
    fn dimension(&self) -> usize {
        self.embedding_dim()
    }

    /// Writes the Euclidean embedding of `s` into `out` (`embedding_dim` numbers).
    fn embed(&self, s: &Self::State, out: &mut [f64]);

    /// True when every configuration from `a` to `b`, at most `resolution` apart, is valid
    /// (`a` itself is assumed checked).
    fn edge_valid(&self, a: &Self::State, b: &Self::State, resolution: f64) -> bool {
        let d = self.distance(a, b);
        let n = edge_steps(d, resolution);
        (1..=n).all(|k| {
            self.cost(&self.interpolate(a, b, k as f64 / n as f64))
                .is_some()
        })
    }
}

/// A shared space is a space: planners (two in compare mode, or one rebuilt on reset) can
/// share one collision world.
impl<S: Space> Space for std::sync::Arc<S> {
    type State = S::State;

    fn sample(&self, rng: &mut ChaCha8Rng) -> Self::State {
        (**self).sample(rng)
    }

    fn distance(&self, a: &Self::State, b: &Self::State) -> f64 {
        (**self).distance(a, b)
    }

    fn interpolate(&self, a: &Self::State, b: &Self::State, t: f64) -> Self::State {
        (**self).interpolate(a, b, t)
    }

    fn cost(&self, s: &Self::State) -> Option<f64> {
        (**self).cost(s)
    }

    fn cost_deferring(&self, s: &Self::State) -> Option<f64> {
        (**self).cost_deferring(s)
    }

    fn passes_deferred(&self, s: &Self::State) -> bool {
        (**self).passes_deferred(s)
    }

    fn embedding_dim(&self) -> usize {
        (**self).embedding_dim()
    }

    fn embed(&self, s: &Self::State, out: &mut [f64]) {
        (**self).embed(s, out)
    }

    fn dimension(&self) -> usize {
        (**self).dimension()
    }

    fn edge_valid(&self, a: &Self::State, b: &Self::State, resolution: f64) -> bool {
        (**self).edge_valid(a, b, resolution)
    }
}
