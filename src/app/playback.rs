//! Where along a solution path the viewer shows the crane: the path's arc lengths, the
//! fraction travelled and whether it moves on its own ([`Playback`]), and the path's profile
//! at [`PROFILE_STEPS`] evenly spaced steps (cost, tension and force ranges: the paper's
//! Fig. 6 for this path), which the side panel plots under the playback slider.

use crate::planner::metrics::{arc_lengths, point_at};
use crate::problem::{Problem, StateOf};
use crate::ranges::Ranges;

/// Steps along the path of its profile (cost, tension and force ranges).
pub const PROFILE_STEPS: usize = 100;

/// Seconds a playback takes from the start of the path to its end.
pub const PLAYBACK_S: f64 = 8.0;

/// One step of the path's profile (the paper's Fig. 6 for this path, and the cost).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfilePoint {
    /// The fraction of the path's length, 0..=1.
    pub fraction: f64,
    /// c(q), `None` where infeasible.
    pub cost: Option<f64>,
    /// Tension and force ranges, `None` where infeasible (or where the domain has none).
    pub ranges: Option<Ranges>,
}

/// Where along the solution path the crane is shown.
#[derive(Clone, Debug, PartialEq)]
pub struct Playback {
    /// Arc length at each waypoint (the space's distance), from 0.
    arc: Vec<f64>,
    /// The fraction of the path's length travelled, 0..=1.
    pub fraction: f64,
    /// Moving on its own.
    pub playing: bool,
    /// Cost and ranges at [`PROFILE_STEPS`] evenly spaced steps.
    pub profile: Vec<ProfilePoint>,
}

impl Playback {
    /// The playback of `path` on `domain`, half way along and paused, with its profile.
    pub(super) fn along<D: Problem>(domain: &D, path: &[StateOf<D>]) -> Self {
        let space = domain.space();
        let arc = arc_lengths(space, path);
        let total = arc.last().copied().unwrap_or(0.0);
        let profile = (0..PROFILE_STEPS)
            .map(|k| {
                let fraction = k as f64 / (PROFILE_STEPS - 1) as f64;
                let q = point_at(space, path, &arc, fraction * total).1;
                ProfilePoint {
                    fraction,
                    cost: domain.cost(&q),
                    ranges: domain.ranges(&q),
                }
            })
            .collect();
        Self {
            arc,
            fraction: 0.5,
            playing: false,
            profile,
        }
    }

    /// The configuration at the fraction travelled along `path` (the path it was made for).
    pub(super) fn configuration<D: Problem>(&self, domain: &D, path: &[StateOf<D>]) -> StateOf<D> {
        let total = self.arc.last().copied().unwrap_or(0.0);
        point_at(domain.space(), path, &self.arc, self.fraction * total).1
    }

    /// Moves to `fraction` (clamped to 0..=1) of the path's length.
    pub(super) fn seek(&mut self, fraction: f64) {
        self.fraction = fraction.clamp(0.0, 1.0);
    }

    /// Plays (from the start when at the end) or pauses.
    pub(super) fn toggle(&mut self) {
        self.playing = !self.playing;
        if self.playing && self.fraction >= 1.0 {
            self.fraction = 0.0;
        }
    }

    /// Advances by `dt_s` seconds when playing, stopping at the path's end.
    pub(super) fn advance(&mut self, dt_s: f64) {
        if self.playing {
            self.fraction = (self.fraction + dt_s / PLAYBACK_S).min(1.0);
            self.playing = self.fraction < 1.0;
        }
    }
}
