//! Where the planner's random targets come from: uniform samples (Algorithm 1, line 3) mixed
//! with samplers that find narrow passages, each with its own share, so that a uniform share of
//! at least [`UNIFORM_SHARE_MIN`] keeps the planner probabilistically complete.
//!
//! - **Bridge test** (Hsu, Jiang, Reif and Sun, ICRA 2003): a uniform `q1` that touches an
//!   obstacle ([`Space::obstructed`]), a `q2` near it ([`Space::sample_near`], σ) that touches
//!   one too, and their midpoint where it is valid: a point between two obstacles, which is
//!   what a passage is. Up to [`BRIDGE_TRIES`] pairs per draw, else a uniform sample.
//! - **Guided** ([`Space::sample_guided`]): the space's own proposal of where its passages
//!   are (the FlyCrane's workspace guide); a uniform sample where the space has none. Each
//!   passage found is kept (per planner, so runs stay deterministic); [`REVISIT`] of later
//!   guided draws sample near a kept one ([`Space::sample_guided_near`]), which spreads the
//!   samples along the passage and into its approaches at a fraction of a search's price.
//!
//! The planner knows nothing of FlyCranes: each sampler asks the space only what the trait
//! says. `--paper` sets every share to 0 (the published algorithms sample uniformly).

use super::space::Space;
use super::trace::Target;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// The least share of uniform samples the mixture keeps (the parameters' ranges keep their
/// sum at most `1 − UNIFORM_SHARE_MIN`).
pub const UNIFORM_SHARE_MIN: f64 = 0.1;

/// Pairs the bridge test tries before it gives a uniform sample instead.
pub const BRIDGE_TRIES: usize = 8;

/// The share of guided draws that sample near a passage already found (where one is).
pub const REVISIT: f64 = 0.75;

/// Passages kept per planner; a new one then replaces a random one.
pub const FOUND_MAX: usize = 1024;

/// The mixture: the share of each sampler and the bridge's σ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mixture {
    /// Probability that a target comes from the bridge test.
    pub bridge: f64,
    /// Probability that it comes from the space's guide.
    pub guided: f64,
    /// The bridge's σ, in the space's distance.
    pub sigma: f64,
}

impl Mixture {
    /// The uniform share this mixture leaves.
    pub fn uniform_share(&self) -> f64 {
        (1.0 - self.bridge - self.guided).max(0.0)
    }

    /// This mixture on `space`: no guided share where the space has no guide.
    pub fn on<S: Space>(&self, space: &S) -> Self {
        Self {
            guided: if space.guides() { self.guided } else { 0.0 },
            ..*self
        }
    }

    /// One random target and which sampler made it. Draws one number to choose the sampler
    /// where a share is positive, none otherwise (so that shares of 0 reproduce uniform
    /// sampling draw for draw; the planner passes [`Mixture::on`] its space, so a space
    /// without a guide samples as if the guided share were 0).
    /// `found` holds the passages the guide found so far (the planner's; it grows here).
    pub fn draw<S: Space>(
        &self,
        space: &S,
        found: &mut Vec<S::State>,
        rng: &mut ChaCha8Rng,
    ) -> (Target, S::State) {
        if self.bridge <= 0.0 && self.guided <= 0.0 {
            return (Target::Sample, space.sample(rng));
        }
        let u: f64 = rng.random_range(0.0..1.0);
        if u < self.bridge {
            if let Some(q) = bridge(space, self.sigma, rng) {
                return (Target::Bridge, q);
            }
        } else if u < self.bridge + self.guided
            && let Some(q) = guided(space, found, rng)
        {
            return (Target::Guided, q);
        }
        (Target::Sample, space.sample(rng))
    }
}

/// A guided sample: near a passage found before ([`REVISIT`] of the time, where one is),
/// else a new search, whose find is kept.
fn guided<S: Space>(
    space: &S,
    found: &mut Vec<S::State>,
    rng: &mut ChaCha8Rng,
) -> Option<S::State> {
    if !found.is_empty() && rng.random_range(0.0..1.0) < REVISIT {
        let near = &found[rng.random_range(0..found.len())];
        if let Some(q) = space.sample_guided_near(near, rng) {
            return Some(q);
        }
    }
    let q = space.sample_guided(rng)?;
    if found.len() < FOUND_MAX {
        found.push(q.clone());
    } else {
        let k = rng.random_range(0..found.len());
        found[k] = q.clone();
    }
    Some(q)
}

/// The bridge test: the valid midpoint of two obstructed configurations about σ apart.
fn bridge<S: Space>(space: &S, sigma: f64, rng: &mut ChaCha8Rng) -> Option<S::State> {
    for _ in 0..BRIDGE_TRIES {
        let q1 = space.sample(rng);
        if !space.obstructed(&q1) {
            continue;
        }
        let q2 = space.sample_near(&q1, sigma, rng);
        if !space.obstructed(&q2) {
            continue;
        }
        let mid = space.interpolate(&q1, &q2, 0.5);
        if space.cost(&mid).is_some() {
            return Some(mid);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// A 10 m square with two discs of radius 1 and a gap of 0.2 between them.
    struct Gap;

    const DISCS: [[f64; 2]; 2] = [[3.9, 5.0], [6.1, 5.0]];

    impl Space for Gap {
        type State = [f64; 2];

        fn sample(&self, rng: &mut ChaCha8Rng) -> [f64; 2] {
            [0, 1].map(|_| rng.random_range(0.0..10.0))
        }

        fn distance(&self, a: &[f64; 2], b: &[f64; 2]) -> f64 {
            (a[0] - b[0]).hypot(a[1] - b[1])
        }

        fn interpolate(&self, a: &[f64; 2], b: &[f64; 2], t: f64) -> [f64; 2] {
            [0, 1].map(|k| a[k] + (b[k] - a[k]) * t)
        }

        fn cost(&self, s: &[f64; 2]) -> Option<f64> {
            let inside = s.iter().all(|x| (0.0..=10.0).contains(x));
            (inside && !self.obstructed(s)).then_some(1.0)
        }

        fn obstructed(&self, s: &[f64; 2]) -> bool {
            DISCS.iter().any(|c| self.distance(c, s) < 1.0)
        }

        fn embedding_dim(&self) -> usize {
            2
        }

        fn embed(&self, s: &[f64; 2], out: &mut [f64]) {
            out.copy_from_slice(s);
        }
    }

    #[test]
    fn shares_of_zero_sample_uniformly_draw_for_draw() {
        let map = Gap;
        let none = Mixture {
            bridge: 0.0,
            guided: 0.0,
            sigma: 0.5,
        };
        let (mut a, mut b) = (ChaCha8Rng::seed_from_u64(3), ChaCha8Rng::seed_from_u64(3));
        for _ in 0..100 {
            assert_eq!(
                none.draw(&map, &mut Vec::new(), &mut a),
                (Target::Sample, map.sample(&mut b))
            );
        }
    }

    #[test]
    fn the_bridge_finds_the_gap_and_keeps_its_uniform_share() {
        let map = Gap;
        let mix = Mixture {
            bridge: 0.5,
            guided: 0.0,
            sigma: 1.0,
        };
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let (mut bridges, mut in_gap, mut uniform) = (0, 0, 0);
        let n = 20_000;
        for _ in 0..n {
            match mix.draw(&map, &mut Vec::new(), &mut rng) {
                (Target::Bridge, q) => {
                    bridges += 1;
                    assert!(map.cost(&q).is_some(), "a bridge sample is valid");
                    if (q[0] - 5.0).abs() < 0.2 && (q[1] - 5.0).abs() < 0.5 {
                        in_gap += 1;
                    }
                }
                (Target::Sample, _) => uniform += 1,
                (t, _) => panic!("unexpected {t:?}"),
            }
        }
        // At least the uniform share comes from uniform sampling.
        assert!(
            uniform as f64 >= 0.45 * n as f64,
            "{uniform} uniform of {n}"
        );
        assert!(bridges > 0);
        // The gap is 0.4 % of the square; bridges land in it far more often.
        assert!(
            in_gap as f64 > 0.05 * bridges as f64,
            "{in_gap} of {bridges} bridges in the gap"
        );
    }

    #[test]
    fn a_uniform_draw_near_a_state_stays_within_its_radius_and_fills_the_disc() {
        // Space::sample_uniform_near's default, on a plane: in the disc, and spread as a
        // uniform draw in a disc is (mean distance 2/3 of the radius; a quarter within half).
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let centre = [5.0, 5.0];
        let d: Vec<f64> = (0..4000)
            .map(|_| Gap.distance(&centre, &Gap.sample_uniform_near(&centre, 2.0, &mut rng)))
            .collect();
        assert!(d.iter().all(|&x| x <= 2.0 + 1e-12));
        let mean = d.iter().sum::<f64>() / d.len() as f64;
        assert!((mean - 4.0 / 3.0).abs() < 0.05, "mean distance {mean}");
        let inner = d.iter().filter(|&&x| x < 1.0).count() as f64 / d.len() as f64;
        assert!(
            (inner - 0.25).abs() < 0.03,
            "share within half the radius {inner}"
        );
    }
}
