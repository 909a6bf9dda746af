//! One FlyCrane's bodies and their integrator: the platform as a rigid body (the load's mass
//! at its centre of mass `c'` from P, the scene's inertia about it), three robots as point
//! masses, and six cables between each robot and its two attachment points.
//!
//! A cable is a stiff unilateral spring-damper: tension `max(0, k (d − l) + c ḋ)` while
//! stretched past its length `l`, none while shorter (slack), applied to both ends. Each step
//! is semi-implicit (symplectic) Euler: velocities from the forces at the step's start, then
//! positions from the new velocities; the platform's angular velocity from Euler's equations
//! `I ω̇ = τ − ω × I ω` in the world frame, its orientation turned by `exp(ω dt)`.
//!
//! Why not rapier3d: its version 0.36 fits the lock file (the same parry3d, nalgebra and
//! glam), but as tried for this crate, its rope joints report one solver substep's impulse of
//! a closed loop of six ropes, not each cable's tension, and with the cables applied as
//! forces its bodies gained energy at every step tried (1 ms to 0.1 ms), a platform hanging
//! still from fixed robots bouncing apart within 50 ms; this integrator holds it.

use flycrane_core::model::statics::Statics;
use flycrane_core::model::{Configuration, CraneState, Mat3, ROBOT_CABLES, ROBOT_OF_CABLE, Vec3};
use flycrane_core::scene::Scene;
use nalgebra::UnitQuaternion;

/// A cable's stiffness, N/m: 5 N stretch it a millimetre.
pub const STIFFNESS: f64 = 5e3;
/// A cable's damping ratio against its robot's mass.
pub const DAMPING_RATIO: f64 = 0.5;

/// The bodies and the cables.
pub struct World {
    gravity: Vec3,
    mass: f64,
    inertia: Mat3,
    com_offset: Vec3,
    com: Vec3,
    velocity: Vec3,
    rotation: UnitQuaternion<f64>,
    omega: Vec3,
    robot_mass: [f64; 3],
    robots: [Vec3; 3],
    robot_velocity: [Vec3; 3],
    lengths: [f64; 6],
    attachments: [Vec3; 6],
    damping: [f64; 6],
    tensions: [f64; 6],
    /// An external wrench on the platform at P (world axes): force, then torque about P.
    disturbance: (Vec3, Vec3),
}

impl World {
    /// The crane of `scene` at rest at `q`, each cable stretched to carry its static tension
    /// (Eq. 4's `f0`; unstretched where the statics are singular), so that the first step
    /// already holds the load.
    pub fn new(scene: &Scene, q: &Configuration) -> Self {
        let p = scene.crane.params();
        let state = CraneState::new(&scene.crane, q);
        let tensions = Statics::at(&scene.crane, &state)
            .map_or([0.0; 6], |s| std::array::from_fn(|c| s.f0[c].max(0.0)));
        let bottoms: [Vec3; 6] =
            std::array::from_fn(|c| state.position + state.rotation * p.attachments[c]);
        let robots = std::array::from_fn(|k| {
            let (i, j) = ROBOT_CABLES[k];
            let stretched = |c: usize| p.cable_lengths[c] + tensions[c] / STIFFNESS;
            pre_stretched(
                state.robots[k],
                [bottoms[i], bottoms[j]],
                [stretched(i), stretched(j)],
            )
        });
        let damping = std::array::from_fn(|c| {
            2.0 * DAMPING_RATIO * (STIFFNESS * p.robot_mass[ROBOT_OF_CABLE[c]]).sqrt()
        });
        Self {
            gravity: Vec3::new(0.0, 0.0, -p.gravity),
            mass: p.load_mass,
            inertia: scene.dynamics.inertia,
            com_offset: p.load_com,
            com: state.position + state.rotation * p.load_com,
            velocity: Vec3::zeros(),
            rotation: UnitQuaternion::from_matrix(&state.rotation),
            omega: Vec3::zeros(),
            robot_mass: p.robot_mass,
            robots,
            robot_velocity: [Vec3::zeros(); 3],
            lengths: p.cable_lengths,
            attachments: p.attachments,
            damping,
            tensions,
            disturbance: (Vec3::zeros(), Vec3::zeros()),
        }
    }

    /// The external wrench on the platform from now on: a force and a torque about P (world
    /// axes), as the wrench ellipsoid's disturbances are written (frame PXYZ).
    pub fn set_disturbance(&mut self, force: Vec3, torque: Vec3) {
        self.disturbance = (force, torque);
    }

    /// The platform point P, m.
    pub fn platform_point(&self) -> Vec3 {
        self.com - self.rotation * self.com_offset
    }

    /// Each cable's tension, the force it pulls its robot's end towards the platform with
    /// reversed (the pull on the platform, N) and its platform end (world).
    fn cables(&self) -> [(f64, Vec3, Vec3); 6] {
        let p = self.platform_point();
        std::array::from_fn(|c| {
            let bottom = p + self.rotation * self.attachments[c];
            let k = ROBOT_OF_CABLE[c];
            let along = self.robots[k] - bottom;
            let d = along.norm();
            if d <= self.lengths[c] {
                return (0.0, Vec3::zeros(), bottom);
            }
            let dir = along / d;
            let v_bottom = self.velocity + self.omega.cross(&(bottom - self.com));
            let rate = (self.robot_velocity[k] - v_bottom).dot(&dir);
            let tension = (STIFFNESS * (d - self.lengths[c]) + self.damping[c] * rate).max(0.0);
            (tension, dir * tension, bottom)
        })
    }

    /// One step of `dt` s with each robot's thrust (N, world frame).
    pub fn step(&mut self, thrusts: &[Vec3; 3], dt: f64) {
        let cables = self.cables();
        self.tensions = cables.map(|c| c.0);
        let (push, twist) = self.disturbance;
        let mut force = self.gravity * self.mass + push;
        let mut torque = twist + (self.platform_point() - self.com).cross(&push);
        let mut robot_force: [Vec3; 3] =
            std::array::from_fn(|k| thrusts[k] + self.gravity * self.robot_mass[k]);
        for (c, (_, pull, at)) in cables.iter().enumerate() {
            force += pull;
            torque += (at - self.com).cross(pull);
            robot_force[ROBOT_OF_CABLE[c]] -= pull;
        }
        let r = self.rotation.to_rotation_matrix().into_inner();
        let inertia = r * self.inertia * r.transpose();
        let gyro = self.omega.cross(&(inertia * self.omega));
        let alpha = inertia
            .try_inverse()
            .map_or(Vec3::zeros(), |inv| inv * (torque - gyro));
        self.velocity += force / self.mass * dt;
        self.com += self.velocity * dt;
        self.omega += alpha * dt;
        self.rotation = UnitQuaternion::from_scaled_axis(self.omega * dt) * self.rotation;
        for (k, force) in robot_force.iter().enumerate() {
            self.robot_velocity[k] += force / self.robot_mass[k] * dt;
            self.robots[k] += self.robot_velocity[k] * dt;
        }
    }

    /// Each cable's tension at the last step's start, N (0 where slack; before the first
    /// step, the ones it starts with).
    pub fn tensions(&self) -> [f64; 6] {
        self.tensions
    }

    /// Each robot's position, m.
    pub fn robots(&self) -> [Vec3; 3] {
        self.robots
    }

    /// Robot `k`'s position and velocity.
    pub fn robot_state(&self, k: usize) -> (Vec3, Vec3) {
        (self.robots[k], self.robot_velocity[k])
    }
}

/// `robot` moved the least distance that puts it `lengths` from its two cables' platform
/// ends `bottoms` (Newton's method on the two distances, from the unstretched position a
/// millimetre or so away).
fn pre_stretched(robot: Vec3, bottoms: [Vec3; 2], lengths: [f64; 2]) -> Vec3 {
    let mut r = robot;
    for _ in 0..4 {
        let d = bottoms.map(|b| r - b);
        let n = d.map(|v| v.norm());
        if n.iter().any(|&x| x <= 0.0) {
            return robot;
        }
        let u = [d[0] / n[0], d[1] / n[1]];
        let residual = [lengths[0] - n[0], lengths[1] - n[1]];
        // The least-norm step δ with u_i · δ = residual_i: δ = Σ w_i u_i, (U Uᵀ) w = residual.
        let (a, b, c) = (1.0, u[0].dot(&u[1]), 1.0);
        let det = a * c - b * b;
        if det.abs() < 1e-12 {
            return robot;
        }
        let w0 = (c * residual[0] - b * residual[1]) / det;
        let w1 = (a * residual[1] - b * residual[0]) / det;
        r += u[0] * w0 + u[1] * w1;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The crane hanging still: each robot's thrust its weight and its cables' static pull.
    #[test]
    fn a_crane_at_rest_stays_at_rest_with_the_static_tensions() {
        let scene = flycrane_core::scene::builtin::rescue().expect("the built-in scene");
        let q = scene.start;
        let eval = scene.crane.evaluate(&q);
        let f0 = eval.statics.expect("regular").f0;
        let p = scene.crane.params();
        let thrusts: [Vec3; 3] = std::array::from_fn(|k| {
            let (i, j) = ROBOT_CABLES[k];
            let pull = eval.state.cable_dirs[i] * f0[i] + eval.state.cable_dirs[j] * f0[j];
            Vec3::new(0.0, 0.0, p.robot_mass[k] * p.gravity) - pull
        });
        let mut world = World::new(&scene, &q);
        let start = world.platform_point();
        // Stretched from the start: the first step's tensions are the static ones.
        world.step(&thrusts, 2e-4);
        for (i, t) in world.tensions().iter().enumerate() {
            assert!(
                (t - f0[i]).abs() < 1e-6 * f0[i].max(1.0),
                "cable {}: {t} N first",
                i + 1
            );
        }
        for _ in 0..5000 {
            world.step(&thrusts, 2e-4);
        }
        // Nothing drifts or bounces.
        let moved = (world.platform_point() - start).norm();
        assert!(moved < 1e-4, "the platform moved {moved} m");
        for (i, t) in world.tensions().iter().enumerate() {
            assert!(
                (t - f0[i]).abs() < 0.05 * f0[i],
                "cable {}: {t} N against {} N",
                i + 1,
                f0[i]
            );
        }
    }
}
