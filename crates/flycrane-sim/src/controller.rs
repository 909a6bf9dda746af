//! Each robot's position controller: its thrust is its mass times the scheduled acceleration
//! corrected by a PD term on the position and velocity errors, plus its weight, minus the
//! pull its two cables exert by the schedule's nominal tensions (a feedforward, since a robot
//! measures no tension); the thrust saturates at `max_thrust` (its direction kept).

use super::World;
use flycrane_core::flight::Sample as Reference;
use flycrane_core::model::{CraneState, ROBOT_CABLES, Vec3};
use flycrane_core::scene::Scene;

/// The PD gains: position (1/s²) and velocity (1/s), critically damped at 4 rad/s.
pub const GAINS: (f64, f64) = (16.0, 8.0);

/// One robot's command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    /// The thrust, N (world frame).
    pub force: Vec3,
    /// Whether `max_thrust` cut it.
    pub saturated: bool,
}

/// The three robots' controllers.
pub struct Controller {
    crane: flycrane_core::model::Crane,
    mass: [f64; 3],
    max_thrust: [f64; 3],
    gravity: f64,
}

impl Controller {
    /// The controllers of `scene`'s robots.
    pub fn new(scene: &Scene) -> Self {
        let p = scene.crane.params();
        Self {
            crane: scene.crane.clone(),
            mass: p.robot_mass,
            max_thrust: p.max_thrust,
            gravity: p.gravity,
        }
    }

    /// Each robot's thrust in `world` to follow `reference`.
    pub fn thrusts(&self, world: &World, reference: &Reference) -> [Command; 3] {
        let dirs = CraneState::new(&self.crane, &reference.q).cable_dirs;
        [0, 1, 2].map(|k| {
            let (position, velocity) = world.robot_state(k);
            let [p_ref, v_ref, a_ref] = reference.robots[k];
            let (kp, kd) = GAINS;
            let wanted = a_ref + (p_ref - position) * kp + (v_ref - velocity) * kd;
            let (i, j) = ROBOT_CABLES[k];
            let pull = dirs[i] * reference.tensions[i] + dirs[j] * reference.tensions[j];
            let force = (wanted + Vec3::new(0.0, 0.0, self.gravity)) * self.mass[k] - pull;
            let norm = force.norm();
            if norm > self.max_thrust[k] {
                Command {
                    force: force * (self.max_thrust[k] / norm),
                    saturated: true,
                }
            } else {
                Command {
                    force,
                    saturated: false,
                }
            }
        })
    }
}
