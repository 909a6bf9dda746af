//! What flying a path needs beyond statics (docs/design.md §Flight): the platform and load's
//! inertia about their centre of mass, the robots' speed and acceleration limits, the share
//! κ of the wrench ellipsoid that motion may use, and the Newton–Euler inertial wrench.
//!
//! The planner guarantees that every configuration on its path tolerates any external wrench
//! of the ellipsoid `W` (Eq. 3–6). Moving the platform and load adds their inertial wrench:
//! with cable tensions `f`, `J f = ŵ0 + d − w_in`, where `d` is the disturbance and
//! `w_in = [m a_c ; r_c × m a_c + I ω̇ + ω × I ω]` at P (`a_c` the centre of mass's
//! acceleration, `r_c = R c'` its offset from P, `I` the inertia about it in the world
//! frame). Where `w_in` lies in `κ (W − ŵ0)` and `d` in `(1 − κ)(W − ŵ0)`, their sum lies in
//! `W − ŵ0` (the set is convex and symmetric), so every tension stays within its range.

use super::{CraneParams, Mat3, Vec3, Vec6};

/// A scene's dynamics: inertia, robot limits and κ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dynamics {
    /// The platform and load's inertia about their centre of mass, in the platform frame,
    /// kg·m².
    pub inertia: Mat3,
    /// Each robot's top speed, m/s.
    pub robot_max_speed: f64,
    /// Each robot's top acceleration (its own, on top of gravity), m/s².
    pub robot_max_acceleration: f64,
    /// κ ∈ (0, 1): the share of the wrench ellipsoid the inertial wrench may use.
    pub kappa: f64,
}

/// The robots' top speed unless a scene says otherwise, m/s: a walking pace, well inside a
/// quadrotor's, so that the cables' own swing stays small.
pub const DEFAULT_ROBOT_MAX_SPEED: f64 = 1.0;
/// The robots' top acceleration unless a scene says otherwise, m/s².
pub const DEFAULT_ROBOT_MAX_ACCELERATION: f64 = 2.0;
/// κ unless a scene or the command line says otherwise.
pub const DEFAULT_KAPPA: f64 = 0.5;
/// The platform's thickness in the default inertia box, m.
pub const DEFAULT_PLATFORM_THICKNESS: f64 = 0.05;

impl Dynamics {
    /// The inertia about its centre of a uniform box of `mass` kg and full sides `size` m:
    /// `diag(m (b² + c²)/12, m (a² + c²)/12, m (a² + b²)/12)`.
    pub fn box_inertia(mass: f64, size: [f64; 3]) -> Mat3 {
        let [a, b, c] = size.map(|s| s * s);
        Mat3::from_diagonal(&Vec3::new(b + c, a + c, a + b)) * (mass / 12.0)
    }

    /// The default: the load's mass as a uniform box over `extent` (the attachments' and the
    /// load's bounding box in the platform frame, m), the default limits and κ.
    pub fn default_for(params: &CraneParams, extent: [f64; 3]) -> Self {
        Self {
            inertia: Self::box_inertia(params.load_mass, extent),
            robot_max_speed: DEFAULT_ROBOT_MAX_SPEED,
            robot_max_acceleration: DEFAULT_ROBOT_MAX_ACCELERATION,
            kappa: DEFAULT_KAPPA,
        }
    }
}

/// The platform and load's inertial wrench at P, `[m a_c ; r_c × m a_c + I ω̇ + ω × I ω]`:
/// `mass` kg, `inertia` about the centre of mass in the world frame, `com_offset = r_c`,
/// `com_acceleration = a_c`, angular velocity `omega` and acceleration `omega_dot` (world).
pub fn inertial_wrench(
    mass: f64,
    inertia: &Mat3,
    com_offset: &Vec3,
    com_acceleration: &Vec3,
    omega: &Vec3,
    omega_dot: &Vec3,
) -> Vec6 {
    let force = com_acceleration * mass;
    let torque = com_offset.cross(&force) + inertia * omega_dot + omega.cross(&(inertia * omega));
    Vec6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cube_has_equal_moments() {
        let i = Dynamics::box_inertia(6.0, [1.0, 1.0, 1.0]);
        assert!((i - Mat3::identity()).norm() < 1e-12);
        let flat = Dynamics::box_inertia(12.0, [2.0, 1.0, 0.0]);
        assert!((flat[(2, 2)] - 5.0).abs() < 1e-12 && (flat[(0, 0)] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_spinning_body_with_no_acceleration_has_a_gyroscopic_torque_only() {
        let inertia = Mat3::from_diagonal(&Vec3::new(1.0, 2.0, 3.0));
        let omega = Vec3::new(1.0, 1.0, 0.0);
        let w = inertial_wrench(
            2.0,
            &inertia,
            &Vec3::zeros(),
            &Vec3::zeros(),
            &omega,
            &Vec3::zeros(),
        );
        let expected = omega.cross(&(inertia * omega));
        assert!(w.fixed_rows::<3>(0).norm() == 0.0);
        assert!((w.fixed_rows::<3>(3) - expected).norm() < 1e-12 && expected.norm() > 0.5);
    }

    #[test]
    fn an_offset_mass_adds_its_moment() {
        let a = Vec3::new(1.0, 0.0, 0.0);
        let r = Vec3::new(0.0, 0.0, -0.5);
        let w = inertial_wrench(2.0, &Mat3::zeros(), &r, &a, &Vec3::zeros(), &Vec3::zeros());
        assert!((w.fixed_rows::<3>(3) - r.cross(&(a * 2.0))).norm() < 1e-12);
    }
}
