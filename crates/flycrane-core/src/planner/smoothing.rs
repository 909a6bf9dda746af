//! Path smoothing by random shortcut (docs/design.md §Smoothing): pick two points on the path, uniformly by
//! arc length, and replace the stretch between them by the straight edge when that edge is
//! valid at the edge resolution and the mode accepts it. `length` accepts a shorter stretch;
//! `cost` accepts one whose mechanical work does not rise (so the path's MW never rises).

use super::metrics::{arc_lengths, path_metrics, point_at};
use super::space::Space;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// What a shortcut must improve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Smoothing {
    /// No smoothing.
    None,
    /// Accept a shortcut when it is shorter.
    #[default]
    Length,
    /// Accept a shortcut when the mechanical work does not rise.
    Cost,
}

impl Smoothing {
    /// What follows `algorithm` unless told otherwise (`--smooth auto`): by length after RRT
    /// and T-RRT, as the paper smooths; by cost after an anytime planner, whose path is
    /// optimised for its cost, which a shortcut by length could undo and one by cost never
    /// raises.
    pub fn default_for(anytime: bool) -> Self {
        if anytime {
            Smoothing::Cost
        } else {
            Smoothing::Length
        }
    }

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Smoothing::None => "none",
            Smoothing::Length => "length",
            Smoothing::Cost => "cost",
        }
    }

    /// Parses `none`, `length` or `cost`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "none" => Some(Smoothing::None),
            "length" => Some(Smoothing::Length),
            "cost" => Some(Smoothing::Cost),
            _ => None,
        }
    }
}

/// Shortcut attempts made by default.
pub const DEFAULT_ATTEMPTS: usize = 200;

/// Mechanical work of `path` as the reported metrics measure it.
fn mechanical_work<S: Space>(space: &S, path: &[S::State], resolution: f64) -> f64 {
    path_metrics(space, path, resolution).mechanical_work
}

/// Smooths `path` by `attempts` random shortcuts in `mode`, seeded. The ends never move, and
/// every edge of the result is valid at `resolution` when the input's were.
pub fn shortcut<S: Space>(
    space: &S,
    path: &[S::State],
    resolution: f64,
    mode: Smoothing,
    attempts: usize,
    seed: u64,
) -> Vec<S::State> {
    let mut path = path.to_vec();
    if mode == Smoothing::None || path.len() < 3 {
        return path;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5348_4f52_5443_5554);
    let mut work = mechanical_work(space, &path, resolution);
    for _ in 0..attempts {
        let arc = arc_lengths(space, &path);
        let total = arc.last().copied().unwrap_or(0.0);
        if total <= 0.0 || path.len() < 3 {
            break;
        }
        let (mut s1, mut s2) = (rng.random_range(0.0..total), rng.random_range(0.0..total));
        if s1 > s2 {
            std::mem::swap(&mut s1, &mut s2);
        }
        let (k1, q1) = point_at(space, &path, &arc, s1);
        let (k2, q2) = point_at(space, &path, &arc, s2);
        if k1 == k2 {
            continue; // Both on one edge: nothing to cut.
        }
        if mode == Smoothing::Length && space.distance(&q1, &q2) >= (s2 - s1) * (1.0 - 1e-9) {
            continue;
        }
        // The two cut points split valid edges; their pieces are checked at their own sampling.
        let valid = space.cost(&q1).is_some()
            && space.cost(&q2).is_some()
            && space.edge_valid(&path[k1], &q1, resolution)
            && space.edge_valid(&q1, &q2, resolution)
            && space.edge_valid(&q2, &path[k2 + 1], resolution);
        if !valid {
            continue;
        }
        let mut next = Vec::with_capacity(path.len());
        next.extend_from_slice(&path[..=k1]);
        next.push(q1);
        next.push(q2);
        next.extend_from_slice(&path[k2 + 1..]);
        next.dedup_by(|a, b| space.distance(a, b) <= 1e-12);
        if mode == Smoothing::Cost {
            let w = mechanical_work(space, &next, resolution);
            if w > work {
                continue;
            }
            work = w;
        }
        path = next;
    }
    path
}
