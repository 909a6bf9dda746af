//! Local optimisation of one path for the path cost ([`super::path_cost`]: mechanical work
//! plus w × length), the anytime planners' interleaved improvement of their best path
//! (docs/design.md §Path optimisation, docs/decisions/0009-path-optimisation.md).
//!
//! A [`PathOptimiser`] holds a valid path with each waypoint's cost c(q) and each edge's
//! cost, and tries random local moves, each kept only where it lowers the path's cost:
//! - **shortcut**: two waypoints joined by the straight edge, those between them dropped
//!   (cost-aware shortcutting; spans log-uniform, mostly local);
//! - **perturb**: a waypoint moved a short way (log-uniform in [δ/8, δ/2]) toward a random
//!   sample, the cheapest of four such candidates: a stochastic step down the cost's slope;
//! - **split**: an edge's midpoint, moved the same way, inserted as a waypoint, so that the
//!   path can bend where a straight edge climbs.
//!
//! Each move re-costs only the edges it changes ([`edge_cost_within`], given up once over
//! the edges it would replace), so the cost stays exactly what [`super::path_cost::path_cost`]
//! gives the path (the edges summed in order), and a move never raises it. Every edge is
//! checked for validity at the edge resolution as the planners check theirs.

use super::path_cost::edge_cost_within;
use super::space::{Space, edge_steps};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// A move must lower the cost by this much, relative, to be kept: rounding never cycles.
const MARGIN: f64 = 1e-12;

/// The most waypoints a split may make (beyond, only shortcuts and perturbations).
const MAX_WAYPOINTS: usize = 400;

/// The perturbations' typical reach, as a fraction of δ: each is log-uniform in [δ/8, δ/2].
const REACH: f64 = 0.25;

/// Candidates a perturbation draws; the one of lowest c(q) is tried (a crude step down the
/// cost's gradient, for a few evaluations of c where trying one costs its two edges').
const CANDIDATES: usize = 4;

/// What the moves measure by: the edge resolution, w and δ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Moves {
    /// Spacing of the configurations checked along an edge.
    pub resolution: f64,
    /// w, the path cost's weight on length.
    pub weight: f64,
    /// δ: the largest perturbation.
    pub step: f64,
}

/// A path being optimised, with its waypoints' and edges' costs.
#[derive(Clone, Debug)]
pub struct PathOptimiser<St> {
    path: Vec<St>,
    costs: Vec<f64>,
    edges: Vec<f64>,
}

/// What one attempt did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Attempt {
    /// Configurations it checked (at most; an edge given up early counts whole).
    pub checked: usize,
    /// Whether the path changed (its cost fell).
    pub improved: bool,
}

impl<St: Clone> PathOptimiser<St> {
    /// The optimiser of `path` (at least two states), `None` where the path is not valid.
    pub fn new<S: Space<State = St>>(space: &S, path: &[St], moves: &Moves) -> Option<Self> {
        if path.len() < 2 {
            return None;
        }
        let costs = path
            .iter()
            .map(|q| space.cost(q))
            .collect::<Option<Vec<f64>>>()?;
        let mut edges = Vec::with_capacity(path.len() - 1);
        for (k, w) in path.windows(2).enumerate() {
            let e = edge_cost_within(
                space,
                &w[0],
                costs[k],
                &w[1],
                moves.resolution,
                moves.weight,
                f64::INFINITY,
            )?;
            edges.push(e);
        }
        Some(Self {
            path: path.to_vec(),
            costs,
            edges,
        })
    }

    /// The path's cost: its edges' costs summed in order, as [`super::path_cost::path_cost`]
    /// and a tree's cost-to-come sum them.
    pub fn cost(&self) -> f64 {
        self.edges.iter().fold(0.0, |t, e| t + e)
    }

    /// The path, start to goal.
    pub fn path(&self) -> &[St] {
        &self.path
    }

    /// Each waypoint's cost c(q).
    pub fn waypoint_costs(&self) -> &[f64] {
        &self.costs
    }

    /// Each edge's cost, in order.
    pub fn edge_costs(&self) -> &[f64] {
        &self.edges
    }

    /// One random move (a shortcut, a perturbation or a split, one, two and one times in
    /// four), kept where it lowers the cost.
    pub fn attempt<S: Space<State = St>>(
        &mut self,
        space: &S,
        rng: &mut ChaCha8Rng,
        moves: &Moves,
    ) -> Attempt {
        let n = self.path.len();
        let choice = rng.random_range(0..4u8);
        match choice {
            0 if n >= 3 => self.shortcut(space, rng, moves),
            1 | 2 if n >= 3 => self.perturb(space, rng, moves),
            _ if n < MAX_WAYPOINTS => self.split(space, rng, moves),
            _ => self.shortcut(space, rng, moves),
        }
    }

    /// Joins two waypoints at least two apart by the straight edge.
    fn shortcut<S: Space<State = St>>(
        &mut self,
        space: &S,
        rng: &mut ChaCha8Rng,
        moves: &Moves,
    ) -> Attempt {
        let n = self.path.len();
        let i = rng.random_range(0..n - 2);
        // Spans log-uniform in [2, n - 1 - i]: mostly local, now and then long.
        let longest = (n - 1 - i) as f64;
        let span = (2.0 * (0.5 * longest).powf(rng.random_range(0.0..1.0))).round();
        let j = i + (span as usize).clamp(2, n - 1 - i);
        let old: f64 = self.edges[i..j].iter().sum();
        let checked = edge_steps(
            space.distance(&self.path[i], &self.path[j]),
            moves.resolution,
        );
        let limit = old * (1.0 - MARGIN);
        let e = self.edge(space, i, &self.path[j], limit, moves);
        let Some(e) = e.filter(|&e| e < limit) else {
            return Attempt {
                checked,
                improved: false,
            };
        };
        self.path.drain(i + 1..j);
        self.costs.drain(i + 1..j);
        self.edges.drain(i + 1..j);
        self.edges[i] = e;
        Attempt {
            checked,
            improved: true,
        }
    }

    /// Moves an inner waypoint a short way toward a random sample.
    fn perturb<S: Space<State = St>>(
        &mut self,
        space: &S,
        rng: &mut ChaCha8Rng,
        moves: &Moves,
    ) -> Attempt {
        let i = rng.random_range(1..self.path.len() - 1);
        let (c, moved) = best_of(space, rng, &self.path[i], REACH * moves.step);
        let old = self.edges[i - 1] + self.edges[i];
        let (checked, found) = self.through(space, (i - 1, i + 1), (&moved, c), old, moves);
        if let Some((e1, e2)) = found {
            self.path[i] = moved;
            self.costs[i] = c;
            self.edges[i - 1] = e1;
            self.edges[i] = e2;
        }
        Attempt {
            checked,
            improved: found.is_some(),
        }
    }

    /// Inserts an edge's midpoint, moved a short way toward a random sample.
    fn split<S: Space<State = St>>(
        &mut self,
        space: &S,
        rng: &mut ChaCha8Rng,
        moves: &Moves,
    ) -> Attempt {
        let i = rng.random_range(0..self.path.len() - 1);
        let (a, b) = (&self.path[i], &self.path[i + 1]);
        let d = space.distance(a, b);
        let middle = space.interpolate(a, b, 0.5);
        let (c, moved) = best_of(space, rng, &middle, (REACH * moves.step).min(0.5 * d));
        let (checked, found) = self.through(space, (i, i + 1), (&moved, c), self.edges[i], moves);
        if let Some((e1, e2)) = found {
            self.path.insert(i + 1, moved);
            self.costs.insert(i + 1, c);
            self.edges[i] = e1;
            self.edges.insert(i + 1, e2);
        }
        Attempt {
            checked,
            improved: found.is_some(),
        }
    }

    /// The costs of the edges from waypoint `i` to `q` (whose cost is `c`, +∞ where invalid)
    /// and from `q` to waypoint `j`, where together they cost less than `old`; with the
    /// configurations checked.
    fn through<S: Space<State = St>>(
        &self,
        space: &S,
        (i, j): (usize, usize),
        (q, c): (&St, f64),
        old: f64,
        moves: &Moves,
    ) -> (usize, Option<(f64, f64)>) {
        let r = moves.resolution;
        let checked = edge_steps(space.distance(&self.path[i], q), r)
            + edge_steps(space.distance(q, &self.path[j]), r);
        let limit = old * (1.0 - MARGIN);
        let found = (|| {
            if !c.is_finite() {
                return None;
            }
            let e1 = self.edge(space, i, q, limit, moves)?;
            let e2 = edge_cost_within(space, q, c, &self.path[j], r, moves.weight, limit - e1)?;
            (e1 + e2 < limit).then_some((e1, e2))
        })();
        (checked, found)
    }

    /// The edge from waypoint `i` to `q`, where it costs at most `budget`.
    fn edge<S: Space<State = St>>(
        &self,
        space: &S,
        i: usize,
        q: &St,
        budget: f64,
        moves: &Moves,
    ) -> Option<f64> {
        let (a, c_a) = (&self.path[i], self.costs[i]);
        edge_cost_within(space, a, c_a, q, moves.resolution, moves.weight, budget)
    }
}

/// Of [`CANDIDATES`] states near `q` ([`nudge`]), the one of lowest cost, with its cost (the
/// first, at +∞, where none is valid).
fn best_of<S: Space>(space: &S, rng: &mut ChaCha8Rng, q: &S::State, reach: f64) -> (f64, S::State) {
    let first = nudge(space, rng, q, reach);
    let mut best = (space.cost(&first).unwrap_or(f64::INFINITY), first);
    for _ in 1..CANDIDATES {
        let other = nudge(space, rng, q, reach);
        let c = space.cost(&other).unwrap_or(f64::INFINITY);
        if c < best.0 {
            best = (c, other);
        }
    }
    best
}

/// `q` moved toward a random sample by a distance log-uniform in [reach/2, 2 reach], or all
/// the way where the sample is nearer.
fn nudge<S: Space>(space: &S, rng: &mut ChaCha8Rng, q: &S::State, reach: f64) -> S::State {
    let toward = space.sample(rng);
    let r = reach * 2f64.powf(rng.random_range(-1.0..1.0));
    let d = space.distance(q, &toward);
    if d <= r {
        toward
    } else {
        space.interpolate(q, &toward, r / d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::path_cost::path_cost;
    use rand::SeedableRng;

    /// The plane with a hill at (1, 0), open everywhere.
    struct Hill;

    impl Space for Hill {
        type State = [f64; 2];
        fn sample(&self, rng: &mut ChaCha8Rng) -> [f64; 2] {
            [rng.random_range(-1.0..3.0), rng.random_range(-2.0..2.0)]
        }
        fn distance(&self, a: &[f64; 2], b: &[f64; 2]) -> f64 {
            (a[0] - b[0]).hypot(a[1] - b[1])
        }
        fn interpolate(&self, a: &[f64; 2], b: &[f64; 2], t: f64) -> [f64; 2] {
            [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
        }
        fn cost(&self, p: &[f64; 2]) -> Option<f64> {
            Some(1.0 + 5.0 * (-((p[0] - 1.0).powi(2) + p[1] * p[1]) / 0.1).exp())
        }
        fn embedding_dim(&self) -> usize {
            2
        }
        fn embed(&self, p: &[f64; 2], out: &mut [f64]) {
            out.copy_from_slice(p);
        }
    }

    const MOVES: Moves = Moves {
        resolution: 0.01,
        weight: 1e-3,
        step: 0.3,
    };

    #[test]
    fn moves_never_raise_the_cost_which_stays_the_paths_cost_recomputed() {
        let straight = [[0.0, 0.0], [0.7, 0.05], [1.3, 0.0], [2.0, 0.0]];
        let mut o = PathOptimiser::new(&Hill, &straight, &MOVES).expect("valid");
        let over_the_hill = o.cost();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut last = o.cost();
        for _ in 0..3000 {
            o.attempt(&Hill, &mut rng, &MOVES);
            assert!(o.cost() <= last);
            last = o.cost();
        }
        let recomputed = path_cost(&Hill, o.path(), MOVES.resolution, MOVES.weight);
        assert_eq!(recomputed.map(f64::to_bits), Some(o.cost().to_bits()));
        // Round the hill: nearly no work, where over it the climb was about 5.
        assert!(
            over_the_hill > 4.0 && o.cost() < 0.1 * over_the_hill,
            "{}",
            o.cost()
        );
        assert_eq!(
            (o.path()[0], *o.path().last().unwrap()),
            ([0.0, 0.0], [2.0, 0.0])
        );
    }

    #[test]
    fn an_invalid_path_has_no_optimiser() {
        struct Walled;
        impl Space for Walled {
            type State = [f64; 2];
            fn sample(&self, rng: &mut ChaCha8Rng) -> [f64; 2] {
                Hill.sample(rng)
            }
            fn distance(&self, a: &[f64; 2], b: &[f64; 2]) -> f64 {
                Hill.distance(a, b)
            }
            fn interpolate(&self, a: &[f64; 2], b: &[f64; 2], t: f64) -> [f64; 2] {
                Hill.interpolate(a, b, t)
            }
            fn cost(&self, p: &[f64; 2]) -> Option<f64> {
                (p[0] < 1.0).then_some(1.0)
            }
            fn embedding_dim(&self) -> usize {
                2
            }
            fn embed(&self, p: &[f64; 2], out: &mut [f64]) {
                out.copy_from_slice(p);
            }
        }
        assert!(PathOptimiser::new(&Walled, &[[0.0, 0.0], [2.0, 0.0]], &MOVES).is_none());
        assert!(PathOptimiser::new(&Walled, &[[0.0, 0.0], [0.5, 0.0]], &MOVES).is_some());
    }
}
