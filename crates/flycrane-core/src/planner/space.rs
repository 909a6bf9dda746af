//! The planning space a planner runs in: states, how to sample them, how far apart and how to
//! move between them, and what each costs (`None` where a state is invalid).

use rand_chacha::ChaCha8Rng;

/// How many equal steps an edge of length `distance` is cut into so that its configurations
/// lie at most `resolution` apart (at least one): what the validity check, the metrics and
/// the path cost all visit.
pub fn edge_steps(distance: f64, resolution: f64) -> usize {
    (distance / resolution).ceil().max(1.0) as usize
}

/// A standard normal draw (Box–Muller).
pub fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    use rand::RngExt;
    let u: f64 = rng.random_range(f64::EPSILON..1.0);
    let v: f64 = rng.random_range(0.0..1.0);
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// A configuration space with a cost.
///
/// **The distance contract.** [`Space::distance`] must be a metric, and [`Space::embed`] an
/// isometry into Euclidean space for it: `distance(a, b) = |embed(a) − embed(b)|` (up to
/// rounding). The trees search nearest neighbours in the embedding: [`super::Tree::nearest`]
/// returns the *squared* Euclidean distance between embeddings, which by this contract is
/// `distance(q, node)²`, and the optimal planners' radii and `k` compare with `distance`.
/// A space whose natural metric has no such embedding (a geodesic on a sphere, say) must
/// either embed a metric equivalent to it (the FlyCrane embeds its cable points,
/// `spaces/flycrane.rs`) or accept that "nearest" means nearest in the embedding.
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

    /// A configuration near `s`, its distance from `s` about `|N(0, sigma²)|` (Gaussian
    /// sampling, Boor et al. 1999; the bridge test's second end, Hsu et al. 2003). Need not be
    /// valid nor in bounds. By default: `s` moved toward a uniform sample by that distance.
    fn sample_near(&self, s: &Self::State, sigma: f64, rng: &mut ChaCha8Rng) -> Self::State {
        let toward = self.sample(rng);
        let d = self.distance(s, &toward);
        let r = (gaussian(rng) * sigma).abs();
        if d <= r || d <= 0.0 {
            toward
        } else {
            self.interpolate(s, &toward, r / d)
        }
    }

    /// A configuration within `radius` of `s` (OMPL's `sampleUniformNear`; an EST's or a
    /// PRM's step): by default `s` moved toward a uniform sample until its distance from `s`
    /// is `radius · u^(1/d)`, `u` uniform in [0, 1) and `d` the space's [`Space::dimension`]
    /// (the radial law of a uniform draw in a d-ball), or the sample itself where it is
    /// nearer. The direction is the uniform sample's, so the draw is uniform in the ball only
    /// where the space is Euclidean (the cost map); where the edge is no straight line of
    /// the metric (the FlyCrane's), the move is shortened until it is within the distance.
    /// Never farther than `radius`; need not be valid nor in bounds.
    fn sample_uniform_near(
        &self,
        s: &Self::State,
        radius: f64,
        rng: &mut ChaCha8Rng,
    ) -> Self::State {
        use rand::RngExt;
        let toward = self.sample(rng);
        let d = self.distance(s, &toward);
        let u: f64 = rng.random_range(0.0..1.0);
        let r = radius.max(0.0) * u.powf(1.0 / self.dimension().max(1) as f64);
        if d <= r {
            return toward;
        }
        let mut t = r / d;
        for _ in 0..8 {
            let q = self.interpolate(s, &toward, t);
            let e = self.distance(s, &q);
            if e <= r {
                return q;
            }
            t *= 0.999 * r / e;
        }
        s.clone()
    }

    /// True where `s` touches an obstacle: the part of invalidity that narrow passages are
    /// made of (the bridge test's ends). By default every invalid configuration.
    fn obstructed(&self, s: &Self::State) -> bool {
        self.cost(s).is_none()
    }

    /// Whether the space has a guide to its narrow passages ([`Space::sample_guided`]); where
    /// it has none, the planner spends no random number on choosing it. False by default.
    fn guides(&self) -> bool {
        false
    }

    /// A sample from the space's own proposal of where its narrow passages are (the
    /// FlyCrane's workspace guide: [`crate::spaces::workspace_guide`]), or `None` where the space has
    /// none. Need not be valid. The planner mixes it with uniform samples.
    fn sample_guided(&self, _rng: &mut ChaCha8Rng) -> Option<Self::State> {
        None
    }

    /// A guided sample near `s`, a sample [`Space::sample_guided`] returned before: the same
    /// passage, a little further along it or into its approach. `None` by default.
    fn sample_guided_near(&self, _s: &Self::State, _rng: &mut ChaCha8Rng) -> Option<Self::State> {
        None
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
    /// (`a` itself is assumed checked). Checked in [`bisection_order`], so that an edge
    /// through an obstacle fails at its first checks (the same verdict as in order).
    fn edge_valid(&self, a: &Self::State, b: &Self::State, resolution: f64) -> bool {
        let d = self.distance(a, b);
        let n = edge_steps(d, resolution);
        bisection_order(n).all(|k| {
            self.cost(&self.interpolate(a, b, k as f64 / n as f64))
                .is_some()
        })
    }
}

/// The steps `1..=n` of an edge cut into `n`, spread out first (as VAMP checks an edge, Thomason
/// et al. 2024): the interior's steps `1..n` by the largest power of two dividing them, from
/// the largest down (for `n` = 6: 4, 2, 1, 3, 5), then the end `n`, usually known valid.
/// Each step comes once.
pub fn bisection_order(n: usize) -> impl Iterator<Item = usize> {
    let interior = n.saturating_sub(1);
    let top = match interior {
        0 => 0,
        m => usize::BITS - 1 - m.leading_zeros(),
    };
    (0..=top)
        .rev()
        .flat_map(move |level| {
            let stride = 1usize << level;
            (stride..=interior).step_by(2 * stride)
        })
        .chain((n >= 1).then_some(n))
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

    fn sample_near(&self, s: &Self::State, sigma: f64, rng: &mut ChaCha8Rng) -> Self::State {
        (**self).sample_near(s, sigma, rng)
    }

    fn sample_uniform_near(
        &self,
        s: &Self::State,
        radius: f64,
        rng: &mut ChaCha8Rng,
    ) -> Self::State {
        (**self).sample_uniform_near(s, radius, rng)
    }

    fn obstructed(&self, s: &Self::State) -> bool {
        (**self).obstructed(s)
    }

    fn guides(&self) -> bool {
        (**self).guides()
    }

    fn sample_guided(&self, rng: &mut ChaCha8Rng) -> Option<Self::State> {
        (**self).sample_guided(rng)
    }

    fn sample_guided_near(&self, s: &Self::State, rng: &mut ChaCha8Rng) -> Option<Self::State> {
        (**self).sample_guided_near(s, rng)
    }
}

#[cfg(test)]
mod tests {
    use super::bisection_order;

    #[test]
    fn bisection_order_visits_every_step_once_spread_out_and_the_end_last() {
        assert_eq!(bisection_order(6).collect::<Vec<_>>(), [4, 2, 1, 3, 5, 6]);
        assert_eq!(bisection_order(1).collect::<Vec<_>>(), [1]);
        assert_eq!(bisection_order(0).count(), 0);
        for n in 1..300 {
            let mut seen: Vec<usize> = bisection_order(n).collect();
            assert_eq!(seen.last(), Some(&n));
            seen.sort_unstable();
            assert_eq!(seen, (1..=n).collect::<Vec<_>>(), "n = {n}");
        }
    }
}
