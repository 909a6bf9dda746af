//! A schedule sampled in time (its ramps included, [`super::ramps`]): the platform's pose, each robot's position, velocity and
//! acceleration, the nominal cable tensions and thrusts, and how much of each limit is in
//! use; and the flight's report: its duration against the constant-speed schedule's, which
//! constraint binds over which stretch, and the margins left (docs/design.md §Flight).

use super::constraints::{Bound, PointModel};
use super::ramps::Ramp;
use super::schedule::Schedule;
use crate::model::{Configuration, Vec3, Vec6};
use crate::scene::Scene;

/// The schedule at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// `s`, `ṡ`, `s̈`.
    pub s: f64,
    /// `ṡ`.
    pub sdot: f64,
    /// `s̈`.
    pub sddot: f64,
    /// The configuration.
    pub q: Configuration,
    /// Robot positions (world, m), velocities (m/s) and accelerations (m/s²).
    pub robots: [[Vec3; 3]; 3],
    /// Nominal tensions (no disturbance), N.
    pub tensions: Vec6,
    /// How far a disturbance in the rest of the ellipsoid may move each tension, N.
    pub tension_spread: Vec6,
    /// Nominal thrusts, N.
    pub thrusts: [f64; 3],
    /// The most-used limit and its share (1: at the limit).
    pub binding: (Bound, f64),
    /// ‖L⁻¹ w_in‖ / κ: the share of `κ E` the inertial wrench uses.
    pub wrench_share: f64,
}

/// A stretch of the flight over which one constraint binds.
#[derive(Clone, Debug, PartialEq)]
pub struct Stretch {
    /// The constraint.
    pub bound: Bound,
    /// From and to, s.
    pub t: (f64, f64),
    /// From and to, in `s`.
    pub s: (f64, f64),
}

/// The share of a limit at which it counts as binding.
pub const BINDING: f64 = 0.97;

/// The sample of `model` (the crane at one point of a path) at time `t`, moving with
/// `(s, ṡ, s̈)` along that path, with `kappa`.
pub(super) fn sample_of(
    scene: &Scene,
    kappa: f64,
    model: &PointModel,
    t: f64,
    (s, sdot, sddot): (f64, f64, f64),
) -> Sample {
    let x = sdot * sdot;
    let limits = model.limits(&scene.crane, &scene.dynamics, kappa, 0.0);
    let shares = limits.utilisation(sddot, x);
    let binding = shares
        .iter()
        .copied()
        .fold((Bound::Wrench, f64::NEG_INFINITY), |a, b| {
            if b.1 > a.1 { b } else { a }
        });
    let wrench_share = shares
        .iter()
        .find(|(b, _)| *b == Bound::Wrench)
        .map_or(0.0, |w| w.1);
    let robots = [0, 1, 2].map(|k| {
        let (v, a) = model.robot_motion(k, sdot, sddot);
        [model.state.robots[k], v, a]
    });
    Sample {
        t,
        s,
        sdot,
        sddot,
        q: model.q,
        robots,
        tensions: model.tensions(sddot, x),
        tension_spread: model.tension_spread(kappa),
        thrusts: model.thrusts(&scene.crane, sddot, x),
        binding,
        wrench_share,
    }
}

/// Where an instant of the flight falls: on the take-off ramp, the path or the landing ramp,
/// and how far into it, s.
enum Phase<'a> {
    Ramp(&'a Ramp, f64, f64),
    Path(f64),
}

impl Schedule {
    /// Where `t` falls.
    fn phase(&self, t: f64) -> Phase<'_> {
        let up = self.takeoff.as_ref().map_or(0.0, |r| r.duration);
        let path = self.path_duration();
        if let Some(r) = self.takeoff.as_ref().filter(|_| t < up) {
            return Phase::Ramp(r, t, 0.0);
        }
        if let Some(r) = self.landing.as_ref().filter(|_| t > up + path) {
            return Phase::Ramp(r, t - up - path, self.spline.length());
        }
        Phase::Path(t - up)
    }

    /// The schedule at time `t` in `scene` (the ramps included, where there are any).
    pub fn sample(&self, scene: &Scene, t: f64) -> Sample {
        let tau = match self.phase(t) {
            Phase::Ramp(ramp, tau, path_s) => return ramp.sample(scene, tau, t, path_s),
            Phase::Path(tau) => tau,
        };
        let (s, sdot, sddot) = self.profile.at(tau);
        let model = PointModel::at(&scene.crane, &scene.dynamics, &self.spline, s)
            .unwrap_or_else(|_| self.nearest_point(s).clone());
        sample_of(scene, self.kappa, &model, t, (s, sdot, sddot))
    }

    /// The configuration at time `t` alone (no statics: cheaper than [`Self::sample`]).
    pub fn configuration_at(&self, t: f64) -> Configuration {
        match self.phase(t) {
            Phase::Ramp(ramp, tau, _) => ramp.configuration_at(tau),
            Phase::Path(tau) => {
                let (s, _, _) = self.profile.at(tau);
                super::path_spline::configuration_of(&self.spline.eval(s)[0])
            }
        }
    }

    /// The grid point nearest `s` (where the spline's Jacobian is singular between them).
    fn nearest_point(&self, s: f64) -> &PointModel {
        let k = self.profile.s.partition_point(|&g| g < s);
        &self.points[k.min(self.points.len() - 1)]
    }

    /// The schedule sampled every `1 / rate` s from 0 to its end (the end included).
    pub fn samples(&self, scene: &Scene, rate: f64) -> Vec<Sample> {
        let duration = self.duration();
        let n = (duration * rate).ceil().max(1.0) as usize;
        (0..=n)
            .map(|k| self.sample(scene, (k as f64 / rate).min(duration)))
            .collect()
    }

    /// The stretches over which a constraint binds (at [`BINDING`] of its limit or more),
    /// from `samples` in time order; a stretch goes on over gaps shorter than `gap` s, and a
    /// stretch shorter than that (a flicker where two constraints meet) joins the one before.
    pub fn binding(samples: &[Sample], gap: f64) -> Vec<Stretch> {
        let mut out: Vec<Stretch> = Vec::new();
        for w in samples.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            if a.binding.1 < BINDING {
                continue;
            }
            match out.last_mut() {
                Some(last) if last.bound == a.binding.0 && last.t.1 >= a.t - gap - 1e-9 => {
                    last.t.1 = b.t;
                    last.s.1 = b.s;
                }
                _ => out.push(Stretch {
                    bound: a.binding.0,
                    t: (a.t, b.t),
                    s: (a.s, b.s),
                }),
            }
        }
        let mut joined: Vec<Stretch> = Vec::with_capacity(out.len());
        for stretch in out {
            match joined.last_mut() {
                Some(last)
                    if last.bound == stretch.bound
                        || (stretch.t.1 - stretch.t.0 < gap && stretch.t.0 - last.t.1 < gap) =>
                {
                    last.t.1 = stretch.t.1;
                    last.s.1 = stretch.s.1;
                }
                _ => joined.push(stretch),
            }
        }
        joined
    }
}
