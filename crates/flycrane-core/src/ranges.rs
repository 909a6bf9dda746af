//! The data of Fig. 6 for one path: at evenly spaced steps along it, the tension range
//! (lowest `t_min` and highest `t_max` over the six cables, Eq. 4–6) and the force range
//! (lowest and highest required thrust `m_ij` over the three robots, Eq. 7), and the limits
//! the figure draws them against. `bench` keeps them per run; the viewer plots them.

use crate::planner::Space;
use crate::planner::metrics::{arc_lengths, point_at};
use crate::validity::Inspection;

/// The tension and force ranges at one step of a path (stored as four numbers in
/// [`Ranges`]' field order).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(into = "[f64; 4]", from = "[f64; 4]")]
pub struct Ranges {
    /// Lowest `t_min` over the cables, N.
    pub tension_low: f64,
    /// Highest `t_max` over the cables, N.
    pub tension_high: f64,
    /// Lowest `m_ij` over the robots, N.
    pub force_low: f64,
    /// Highest `m_ij` over the robots, N.
    pub force_high: f64,
}

impl From<Ranges> for [f64; 4] {
    fn from(r: Ranges) -> Self {
        [r.tension_low, r.tension_high, r.force_low, r.force_high]
    }
}

impl From<[f64; 4]> for Ranges {
    fn from([tension_low, tension_high, force_low, force_high]: [f64; 4]) -> Self {
        Self {
            tension_low,
            tension_high,
            force_low,
            force_high,
        }
    }
}

/// The limits Fig. 6 draws the ranges against (dashed): the lowest `f_min` and highest
/// `f_max` over the cables, the highest `h` over the robots, N.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RangeLimits {
    /// Lowest `tension_min`.
    pub tension_min: f64,
    /// Highest `tension_max`.
    pub tension_max: f64,
    /// Highest `max_thrust`.
    pub thrust_max: f64,
}

/// The ranges at `steps` states evenly spaced (by distance in `space`) along `path`, as
/// `ranges_at` gives them (none where it gives none: a problem without ranges); a problem's
/// `Problem::ranges` is the usual `ranges_at`.
pub fn profile<S: Space>(
    space: &S,
    path: &[S::State],
    steps: usize,
    ranges_at: impl Fn(&S::State) -> Option<Ranges>,
) -> Vec<Ranges> {
    let arc = arc_lengths(space, path);
    let total = arc.last().copied().unwrap_or(0.0);
    (0..steps)
        .filter_map(|k| {
            let s = total * k as f64 / (steps.max(2) - 1) as f64;
            let q = match path {
                [] => return None,
                [only] => only.clone(),
                _ => point_at(space, path, &arc, s).1,
            };
            ranges_at(&q)
        })
        .collect()
}

/// The tension and force ranges of one inspected configuration (`None` where infeasible).
pub fn ranges(r: &Inspection) -> Option<Ranges> {
    let (lo, hi, m) = (r.tension_min?, r.tension_max?, r.thrust_max?);
    Some(Ranges {
        tension_low: lo.iter().copied().fold(f64::INFINITY, f64::min),
        tension_high: hi.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        force_low: m.iter().copied().fold(f64::INFINITY, f64::min),
        force_high: m.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    })
}
