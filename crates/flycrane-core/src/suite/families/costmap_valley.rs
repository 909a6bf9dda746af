//! `costmap_valley`: 2-D cost maps for the teaching planners (docs/teaching.md). A landscape
//! of random hills over a 10 x 10 map, and a known low valley from the start (west) to the
//! goal (east): a chain of dips, each `valley_sigma` wide and closer than that to the next,
//! along a random cubic curve that wanders north and south of the straight line. Hills and
//! disc obstacles keep clear of the valley, so its floor is the cheapest way from end to
//! end. The size narrows the valley (σ 0.9 to 0.3) and adds hills and obstacles.

use super::Family;
use crate::suite::draw::{at_size, distance, round, uniform};
use crate::suite::spec::{CostMapSpec, EndOrder, GeneratedScene, HillSpec, SceneBody};
use rand_chacha::ChaCha8Rng;

/// The family's numbers; `[loosest, tightest]` pairs follow the size, others are drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValleyParams {
    /// The map's side, on both axes from 0.
    pub side: f64,
    /// `cost.base`.
    pub base: f64,
    /// The valley's dips' width σ.
    pub valley_sigma: [f64; 2],
    /// Each dip's depth (drawn). The dips overlap, about 0.8 σ apart, so the valley's floor
    /// lies some 3 depths below the base.
    pub valley_depth: [f64; 2],
    /// How far north or south of the straight line the valley's curve may pull, map units.
    pub wander: f64,
    /// How many hills.
    pub hills: [f64; 2],
    /// A hill's height (drawn).
    pub hill_height: [f64; 2],
    /// A hill's σ (drawn).
    pub hill_sigma: [f64; 2],
    /// How many disc obstacles.
    pub discs: [f64; 2],
    /// A disc's radius (drawn).
    pub disc_radius: [f64; 2],
    /// A hill's centre keeps this many of its σ, plus one of the valley's, from the valley's
    /// line (so that a hill adds at most 6 e^-2.4, about 0.5, to the valley's floor).
    pub clearance_sigmas: f64,
    /// Uniform draws of hill and disc places.
    pub tries: usize,
    /// `planner.temperature_rate`, as the shipped cost maps set it (the paper's value).
    pub temperature_rate: f64,
}

/// The table `flycrane suite` uses.
pub const DEFAULT: ValleyParams = ValleyParams {
    side: 10.0,
    base: 1.0,
    valley_sigma: [0.9, 0.3],
    valley_depth: [0.22, 0.27],
    wander: 3.5,
    hills: [6.0, 14.0],
    hill_height: [2.0, 6.0],
    hill_sigma: [0.4, 0.9],
    discs: [0.0, 4.0],
    disc_radius: [0.3, 0.8],
    clearance_sigmas: 2.2,
    tries: 400,
    temperature_rate: 0.1,
};

/// The family, with its table.
pub struct CostMapValley(pub ValleyParams);

impl Family for CostMapValley {
    fn name(&self) -> &'static str {
        "costmap_valley"
    }

    fn summary(&self) -> &'static str {
        "2-D cost maps: random hills and a known low valley from start to goal (teaching planners)"
    }

    fn size_meaning(&self) -> &'static str {
        "the valley's width sigma from 0.9 (0) to 0.3 (1); 6 to 14 hills, 0 to 4 disc obstacles"
    }

    fn generate(&self, size: f64, rng: &mut ChaCha8Rng) -> GeneratedScene {
        let p = &self.0;
        let s = p.side;
        let start = [
            round(uniform(rng, [0.5, 1.5]), 3),
            round(uniform(rng, [2.0, s - 2.0]), 3),
        ];
        let goal = [
            round(uniform(rng, [s - 1.5, s - 0.5]), 3),
            round(uniform(rng, [2.0, s - 2.0]), 3),
        ];
        let sigma = round(at_size(p.valley_sigma, size), 3);
        let curve = valley_curve(rng, p, start, goal, sigma);
        let mut hills: Vec<HillSpec> = curve
            .iter()
            .map(|&c| HillSpec {
                centre: c.map(|v| round(v, 3)),
                height: round(-uniform(rng, p.valley_depth), 3),
                sigma,
            })
            .collect();
        let dips = hills.len();
        let n_hills = at_size(p.hills, size).round() as usize;
        let mut placed = 0;
        for _ in 0..p.tries {
            if placed == n_hills {
                break;
            }
            let h_sigma = uniform(rng, p.hill_sigma);
            let c = [uniform(rng, [0.0, s]), uniform(rng, [0.0, s])];
            let keep = p.clearance_sigmas * h_sigma + sigma;
            if clear_of(&curve, c, keep) {
                hills.push(HillSpec {
                    centre: c.map(|v| round(v, 3)),
                    height: round(uniform(rng, p.hill_height), 3),
                    sigma: round(h_sigma, 3),
                });
                placed += 1;
            }
        }
        let discs = draw_discs(rng, p, &curve, sigma, size);
        GeneratedScene {
            what: format!(
                "a valley of {dips} dips (sigma {sigma:.2}), {placed} hills, {} disc obstacles",
                discs.len()
            ),
            body: SceneBody::CostMap(CostMapSpec {
                bounds: [[0.0, s], [0.0, s]],
                base: p.base,
                floor: 0.05,
                hills,
                discs,
                start,
                goal,
                temperature_rate: Some(p.temperature_rate),
            }),
            order: EndOrder::AsDrawn,
        }
    }
}

/// Points along a cubic Bézier from `a` to `b` whose inner control points pull north or
/// south by up to `wander`, each closer than `sigma` to the next (and the first and last on
/// the ends, so both ends lie on the valley's floor).
fn valley_curve(
    rng: &mut ChaCha8Rng,
    p: &ValleyParams,
    a: [f64; 2],
    b: [f64; 2],
    sigma: f64,
) -> Vec<[f64; 2]> {
    let s = p.side;
    let pull = |rng: &mut ChaCha8Rng, t: f64| {
        let y = a[1] + (b[1] - a[1]) * t + uniform(rng, [-p.wander, p.wander]);
        [a[0] + (b[0] - a[0]) * t, y.clamp(0.5, s - 0.5)]
    };
    let (c1, c2) = (pull(rng, 1.0 / 3.0), pull(rng, 2.0 / 3.0));
    let at = |t: f64| {
        let u = 1.0 - t;
        let w = [u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t];
        [0, 1].map(|k| w[0] * a[k] + w[1] * c1[k] + w[2] * c2[k] + w[3] * b[k])
    };
    // The curve's length, roughly, sets how many dips keep them under σ apart.
    let fine: Vec<[f64; 2]> = (0..=200).map(|i| at(i as f64 / 200.0)).collect();
    let length: f64 = fine.windows(2).map(|w| distance(w[0], w[1])).sum();
    let n = (length / (0.8 * sigma)).ceil().max(2.0) as usize;
    (0..=n).map(|i| at(i as f64 / n as f64)).collect()
}

/// True when `c` lies at least `keep` from every point of `curve`.
fn clear_of(curve: &[[f64; 2]], c: [f64; 2], keep: f64) -> bool {
    curve.iter().all(|&q| distance(q, c) >= keep)
}

/// Disc obstacles clear of the valley (their rims two of its σ and 0.3 away) and of each
/// other.
fn draw_discs(
    rng: &mut ChaCha8Rng,
    p: &ValleyParams,
    curve: &[[f64; 2]],
    sigma: f64,
    size: f64,
) -> Vec<([f64; 2], f64)> {
    let n = at_size(p.discs, size).round() as usize;
    let mut discs: Vec<([f64; 2], f64)> = Vec::new();
    for _ in 0..p.tries {
        if discs.len() == n {
            break;
        }
        let r = uniform(rng, p.disc_radius);
        let c = [uniform(rng, [0.0, p.side]), uniform(rng, [0.0, p.side])];
        let apart = discs.iter().all(|(d, dr)| distance(*d, c) > r + dr + 0.5);
        if apart && clear_of(curve, c, r + 2.0 * sigma + 0.3) {
            discs.push((c.map(|v| round(v, 3)), round(r, 3)));
        }
    }
    discs
}
