//! A FlyCrane flying its schedule (`flycrane fly --simulate`, docs/design.md §Flight): a
//! rigid platform with the load's mass, centre of mass and inertia and three robots as point
//! masses; six cables as stiff unilateral springs (slack when short); a symplectic
//! integrator of its own (`world`, which says why not rapier3d); each robot pushed by a
//! position controller ([`controller`]) whose thrust saturates at `max_thrust`, tracking the
//! schedule's robot trajectories. Gravity acts on
//! every body; obstacles are not simulated (the path was checked against them).
//!
//! It reports the platform's tracking error (RMS and max, at P), the lowest cable tension and
//! how long any cable was slack, and the highest thrust, over the flight ([`Flight`]).

pub mod controller;
pub mod trials;
mod world;

use controller::Controller;
use flycrane_core::flight::{Sample as Reference, Schedule};
use flycrane_core::model::{Vec3, Vec6};
use flycrane_core::scene::Scene;
use std::time::Instant;
use world::World;

/// The simulation's step, s: the stiffest mode (the platform bouncing on its six cables,
/// about 150 rad/s) gets some 200 steps a period.
pub const STEP: f64 = 2e-4;

/// Physics steps per control step: the robots' controllers run at 1 kHz (their thrust held
/// between updates), the reference sampled as often.
pub const CONTROL_EVERY: usize = 5;

/// A cable counts as slack below this tension, N.
pub const SLACK_TENSION: f64 = 1e-3;

/// The simulated flight at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// The platform point P, simulated and scheduled, m.
    pub platform: [Vec3; 2],
    /// Each robot, simulated, m.
    pub robots: [Vec3; 3],
    /// Each cable's tension, N (0 where slack).
    pub tensions: [f64; 6],
    /// Each robot's commanded thrust after saturation, N.
    pub thrusts: [f64; 3],
}

/// What a simulated flight did.
#[derive(Clone, Debug, PartialEq)]
pub struct Flight {
    /// The samples, every `1 / rate` s.
    pub samples: Vec<Sample>,
    /// The platform's tracking error at P: RMS and max over every step, m.
    pub tracking: (f64, f64),
    /// The lowest tension of any cable at any step, N (the cables start stretched to their
    /// static tensions, so from the first).
    pub lowest_tension: f64,
    /// How long some cable's tension was outside `[tension_min, tension_max]`, s.
    pub out_of_range_s: f64,
    /// How long some cable was slack, s.
    pub slack_s: f64,
    /// The highest thrust commanded, N, and how long a robot's thrust was saturated, s.
    pub highest_thrust: (f64, f64),
    /// The flight's duration over the wall time it took to simulate.
    pub real_time_factor: f64,
}

/// What a trial adds to a flight ([`trials`]): a wrench on the platform and an error in each
/// robot's position estimate.
pub struct Perturbation<'a> {
    /// The disturbance at P (world axes: force, then torque about P) given the time and the
    /// scheduled state, asked once a control step and held between.
    pub disturbance: &'a mut dyn FnMut(f64, &Reference) -> Vec6,
    /// Each robot's position estimate off by this (its controller steers the estimate onto
    /// the schedule, the robot itself this much beside it), m.
    pub robot_errors: [Vec3; 3],
}

/// Flies `schedule` in `scene`, sampling every `1 / rate` s.
pub fn fly(scene: &Scene, schedule: &Schedule, rate: f64) -> Flight {
    let mut none = |_: f64, _: &Reference| Vec6::zeros();
    let mut calm = Perturbation {
        disturbance: &mut none,
        robot_errors: [Vec3::zeros(); 3],
    };
    fly_perturbed(scene, schedule, rate, &mut calm)
}

/// Flies `schedule` in `scene` with `perturbation`, sampling every `1 / rate` s.
pub fn fly_perturbed(
    scene: &Scene,
    schedule: &Schedule,
    rate: f64,
    perturbation: &mut Perturbation,
) -> Flight {
    let started = Instant::now();
    let start = schedule.sample(scene, 0.0);
    let (t_min, t_max) = {
        let p = scene.crane.params();
        (p.tension_min, p.tension_max)
    };
    let mut out_of_range = 0.0;
    let mut world = World::new(scene, &start.q);
    let controller = Controller::new(scene);
    let duration = schedule.duration();
    let steps = (duration / STEP).ceil() as usize;
    let every = ((1.0 / rate / STEP).round() as usize).max(1);
    let (mut sum_sq, mut max_err, mut lowest, mut slack, mut highest, mut saturated) =
        (0.0, 0.0f64, f64::INFINITY, 0.0, 0.0f64, 0.0);
    let mut samples = Vec::with_capacity(steps / every + 2);
    let mut reference = start;
    let mut thrusts = controller.thrusts(&world, &reference);
    for k in 0..=steps {
        let t = (k as f64 * STEP).min(duration);
        if k % CONTROL_EVERY == 0 {
            reference = schedule.sample(scene, t);
            let d = (perturbation.disturbance)(t, &reference);
            world.set_disturbance(d.fixed_rows::<3>(0).into(), d.fixed_rows::<3>(3).into());
            thrusts = controller.thrusts(&world, &estimated(&reference, perturbation));
        }
        world.step(&thrusts.map(|c| c.force), STEP);
        let tensions = world.tensions();
        let platform = world.platform_point();
        let scheduled = if k % CONTROL_EVERY == 0 {
            reference.q.position
        } else {
            schedule.configuration_at(t).position
        };
        let err = (platform - scheduled).norm();
        sum_sq += err * err;
        max_err = max_err.max(err);
        let low = tensions.iter().copied().fold(f64::INFINITY, f64::min);
        lowest = lowest.min(low);
        if low < SLACK_TENSION {
            slack += STEP;
        }
        if (0..6).any(|c| tensions[c] < t_min[c] || tensions[c] > t_max[c]) {
            out_of_range += STEP;
        }
        for c in &thrusts {
            highest = highest.max(c.force.norm());
            if c.saturated {
                saturated += STEP;
            }
        }
        if k % every == 0 || k == steps {
            samples.push(Sample {
                t,
                platform: [platform, scheduled],
                robots: world.robots(),
                tensions,
                thrusts: thrusts.map(|c| c.force.norm()),
            });
        }
    }
    let wall = started.elapsed().as_secs_f64().max(1e-9);
    Flight {
        samples,
        tracking: ((sum_sq / (steps + 1) as f64).sqrt(), max_err),
        lowest_tension: lowest,
        out_of_range_s: out_of_range,
        slack_s: slack,
        highest_thrust: (highest, saturated),
        real_time_factor: duration / wall,
    }
}

/// `reference` as a robot whose position estimate is off by its error steers by: the
/// schedule's positions less the errors (so that the estimate, not the robot, follows them).
fn estimated(reference: &Reference, perturbation: &Perturbation) -> Reference {
    let mut r = reference.clone();
    for (k, e) in perturbation.robot_errors.iter().enumerate() {
        r.robots[k][0] -= e;
    }
    r
}
