//! Flights under gusts and errors (`fly --simulate --trials N`, docs/design.md §Flight):
//! random disturbance wrenches on the platform inside the budget the schedule leaves,
//! `(1 − κ) (W − ŵ0)` (or a multiple of it, to show what the margin buys), and robot
//! position errors of a given σ; over N trials, the share with a slack cable, with a tension
//! outside `[tension_min, tension_max]` and with a saturated thrust, and the tracking error's
//! spread.
//!
//! A disturbance is `s (1 − κ) L u` with `L Lᵀ = E⁻¹` (the ellipsoid's factor) and `|u| ≤ 1`:
//! - **constant**: one `u` drawn uniformly in the unit ball, held the whole flight;
//! - **gusty**: a new `u` every [`GUST_PERIOD`] s, the wrench ramping linearly between them
//!   (still inside the ball, which is convex);
//! - **worst**: at each control step, on the surface, the direction that lowers the tightest
//!   cable's tension most: `u = −Lᵀ J⁻ᵀ e_c / ‖·‖` for the cable `c` whose scheduled tension
//!   is closest to `tension_min` (Eq. 4's tensions move by `J⁻¹ d`).

use super::{Flight, Perturbation, fly_perturbed};
use flycrane_core::flight::{Sample as Reference, Schedule};
use flycrane_core::model::statics::{invert_jacobian, screw_jacobian};
use flycrane_core::model::{CraneState, Vec3, Vec6};
use flycrane_core::scene::Scene;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// How long a gust lasts, s.
pub const GUST_PERIOD: f64 = 0.5;

/// How the disturbance wrench varies over a flight.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gusts {
    /// One wrench, held.
    Constant,
    /// A new wrench every [`GUST_PERIOD`] s, ramped between.
    Gusty,
    /// The wrench that lowers the tightest cable's tension most, all the time.
    Worst,
}

impl Gusts {
    /// Every kind, in the order reported.
    pub const ALL: [Gusts; 3] = [Gusts::Constant, Gusts::Gusty, Gusts::Worst];

    /// Its name on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Gusts::Constant => "constant",
            Gusts::Gusty => "gusty",
            Gusts::Worst => "worst",
        }
    }

    /// The kind named `name`.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|g| g.name() == name)
    }
}

/// One batch of trials.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trials {
    /// How the wrench varies.
    pub gusts: Gusts,
    /// The disturbance's size as a multiple of the budget `(1 − κ) E`: 1 inside it.
    pub scale: f64,
    /// κ, the share of the ellipsoid the schedule's inertial wrench may use.
    pub kappa: f64,
    /// The standard deviation of each robot's position error, per axis, m.
    pub sigma: f64,
    /// How many.
    pub count: usize,
    /// The first trial's seed; trial `i` has `seed + i`.
    pub seed: u64,
}

/// What one trial's flight did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// Some cable went slack.
    pub slack: bool,
    /// Some tension left `[tension_min, tension_max]`.
    pub tension_out: bool,
    /// Some robot's thrust saturated.
    pub thrust_out: bool,
    /// The platform's tracking error at P: RMS and max, m.
    pub tracking: (f64, f64),
    /// The lowest tension, N.
    pub lowest_tension: f64,
}

impl From<&Flight> for Outcome {
    fn from(f: &Flight) -> Self {
        Self {
            slack: f.slack_s > 0.0,
            tension_out: f.out_of_range_s > 0.0,
            thrust_out: f.highest_thrust.1 > 0.0,
            tracking: f.tracking,
            lowest_tension: f.lowest_tension,
        }
    }
}

/// A batch's figures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// Trials run.
    pub count: usize,
    /// The shares of trials with a slack cable, a tension out of range, a saturated thrust.
    pub slack: f64,
    /// See `slack`.
    pub tension_out: f64,
    /// See `slack`.
    pub thrust_out: f64,
    /// The tracking RMS over the trials: median, 95th percentile, max, m.
    pub tracking_rms: (f64, f64, f64),
    /// The lowest tension in any trial, N.
    pub lowest_tension: f64,
}

/// Flies trial `i` of `trials` (its own seed), sampling the flight at `rate`.
pub fn trial(scene: &Scene, schedule: &Schedule, trials: &Trials, i: usize) -> Outcome {
    let mut rng = ChaCha8Rng::seed_from_u64(trials.seed.wrapping_add(i as u64));
    let robot_errors: [Vec3; 3] = std::array::from_fn(|_| {
        Vec3::new(normal(&mut rng), normal(&mut rng), normal(&mut rng)) * trials.sigma
    });
    let l = *scene.crane.params().wrench.inverse_factor();
    let size = trials.scale * (1.0 - trials.kappa);
    let gusts: Vec<Vec6> = match trials.gusts {
        Gusts::Constant => vec![in_ball(&mut rng)],
        Gusts::Gusty => {
            let n = (schedule.duration() / GUST_PERIOD).ceil() as usize + 2;
            (0..n).map(|_| in_ball(&mut rng)).collect()
        }
        Gusts::Worst => Vec::new(),
    };
    let crane = scene.crane.clone();
    let (t_min, kind) = (crane.params().tension_min, trials.gusts);
    let mut disturbance = move |t: f64, r: &Reference| -> Vec6 {
        let u = match kind {
            Gusts::Constant => gusts[0],
            Gusts::Gusty => {
                let x = t / GUST_PERIOD;
                let k = (x.floor() as usize).min(gusts.len() - 2);
                let f = x - k as f64;
                gusts[k] * (1.0 - f) + gusts[k + 1] * f
            }
            Gusts::Worst => worst(&crane, r, &l, &t_min),
        };
        l * u * size
    };
    let mut perturbation = Perturbation {
        disturbance: &mut disturbance,
        robot_errors,
    };
    Outcome::from(&fly_perturbed(scene, schedule, 10.0, &mut perturbation))
}

/// The batch's figures over `outcomes`.
pub fn summarize(outcomes: &[Outcome]) -> Summary {
    let n = outcomes.len().max(1) as f64;
    let share = |f: fn(&Outcome) -> bool| outcomes.iter().filter(|o| f(o)).count() as f64 / n;
    let mut rms: Vec<f64> = outcomes.iter().map(|o| o.tracking.0).collect();
    rms.sort_by(f64::total_cmp);
    let at = |q: f64| {
        rms.get(((rms.len() as f64 - 1.0) * q).round() as usize)
            .copied()
            .unwrap_or(f64::NAN)
    };
    Summary {
        count: outcomes.len(),
        slack: share(|o| o.slack),
        tension_out: share(|o| o.tension_out),
        thrust_out: share(|o| o.thrust_out),
        tracking_rms: (at(0.5), at(0.95), at(1.0)),
        lowest_tension: outcomes
            .iter()
            .map(|o| o.lowest_tension)
            .fold(f64::INFINITY, f64::min),
    }
}

/// A direction on the unit sphere of R⁶ whose wrench `L u` lowers the tension of the cable
/// nearest `tension_min` at `r` most (zero where the statics are singular).
fn worst(
    crane: &flycrane_core::model::Crane,
    r: &Reference,
    l: &flycrane_core::model::Mat6,
    t_min: &[f64; 6],
) -> Vec6 {
    let state = CraneState::new(crane, &r.q);
    let Ok(j_inv) = invert_jacobian(&screw_jacobian(&state)) else {
        return Vec6::zeros();
    };
    let c = (0..6)
        .min_by(|&a, &b| (r.tensions[a] - t_min[a]).total_cmp(&(r.tensions[b] - t_min[b])))
        .unwrap_or(0);
    // The tension of c moves by g · u with g = (J⁻¹ L)ᵀ e_c: the most downward unit u is −g/|g|.
    let g: Vec6 = (j_inv * l).row(c).transpose();
    let norm = g.norm();
    if norm > 0.0 { -g / norm } else { Vec6::zeros() }
}

/// A point drawn uniformly in the unit ball of R⁶.
fn in_ball(rng: &mut ChaCha8Rng) -> Vec6 {
    let v = Vec6::from_fn(|_, _| normal(rng));
    let radius = rng.random_range(0.0..1.0f64).powf(1.0 / 6.0);
    let norm = v.norm();
    if norm > 0.0 { v * (radius / norm) } else { v }
}

/// A standard normal draw.
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    flycrane_core::planner::gaussian(rng)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_stay_in_the_ball_and_fill_it() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let norms: Vec<f64> = (0..2000).map(|_| in_ball(&mut rng).norm()).collect();
        assert!(norms.iter().all(|&n| n <= 1.0 + 1e-12));
        // Uniform in a 6-ball: P(|u| < 0.5) = 0.5⁶, under 2%.
        let inner = norms.iter().filter(|&&n| n < 0.5).count() as f64 / 2000.0;
        assert!(inner < 0.05, "{inner}");
    }

    #[test]
    fn the_summary_counts_shares_and_orders_the_tracking() {
        let o = |slack: bool, rms: f64| Outcome {
            slack,
            tension_out: false,
            thrust_out: slack,
            tracking: (rms, 2.0 * rms),
            lowest_tension: 1.0 + rms,
        };
        let s = summarize(&[o(true, 3.0), o(false, 1.0), o(false, 2.0), o(false, 4.0)]);
        assert_eq!(
            (s.count, s.slack, s.tension_out, s.thrust_out),
            (4, 0.25, 0.0, 0.25)
        );
        assert_eq!(s.tracking_rms.2, 4.0);
        assert_eq!(s.lowest_tension, 2.0);
    }

    #[test]
    fn names_round_trip() {
        for g in Gusts::ALL {
            assert_eq!(Gusts::from_name(g.name()), Some(g));
        }
        assert_eq!(Gusts::from_name("breeze"), None);
    }
}
