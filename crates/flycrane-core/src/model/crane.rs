//! The crane's parameters (Section III-A, docs/design.md §System) and the constants derived from them
//! once: each robot's cable-pair frame used by Eq. 2.
//!
//! It owns the validation of physical parameters (positive lengths and masses, a positive
//! tension range, cable pairs that can close); it knows nothing of scene files, which map
//! these errors back to the keys that caused them.

use super::kinematics::RobotFrame;
use super::{CostKind, Vec3, WrenchEllipsoid};

/// For each robot, its two cables `(i, j)` (0-based): robot 1 holds cables 1 and 6, robot 2
/// cables 2 and 3, robot 3 cables 4 and 5 (`A_1 = A_6`, `A_2 = A_3`, `A_4 = A_5`).
pub const ROBOT_CABLES: [(usize, usize); 3] = [(0, 5), (1, 2), (3, 4)];

/// The robot (0-based) that holds each cable (0-based).
pub const ROBOT_OF_CABLE: [usize; 6] = [0, 1, 1, 2, 2, 0];

/// Everything that defines a FlyCrane, in SI units, as given by a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct CraneParams {
    /// `b'_i`: cable attachment points on the platform, in the platform frame, m.
    pub attachments: [Vec3; 6],
    /// `l_i`: cable lengths, m.
    pub cable_lengths: [f64; 6],
    /// `f_min_i`: lowest acceptable tension of each cable, N (> 0).
    pub tension_min: [f64; 6],
    /// `f_max_i`: highest acceptable tension of each cable, N.
    pub tension_max: [f64; 6],
    /// Mass of the platform and its load together, kg.
    pub load_mass: f64,
    /// `c'`: the load's centre of mass in the platform frame, m.
    pub load_com: Vec3,
    /// Mass of each robot, kg.
    pub robot_mass: [f64; 3],
    /// `h_ij`: maximum thrust of each robot, N.
    pub max_thrust: [f64; 3],
    /// g, m/s².
    pub gravity: f64,
    /// The wrench uncertainty `W`.
    pub wrench: WrenchEllipsoid,
    /// Which form of Eq. 8 to use.
    pub cost_kind: CostKind,
}

impl CraneParams {
    /// The octahedral attachment points for an equilateral platform of side `s`:
    /// `r = s/√3`, `V_k = r (cos t_k, sin t_k, 0)` with `t_k = 0°, 120°, 240°`, and
    /// `B_1 = B_2 = V_1`, `B_3 = B_4 = V_2`, `B_5 = B_6 = V_3`.
    pub fn octahedral_attachments(side: f64) -> [Vec3; 6] {
        let r = side / 3f64.sqrt();
        let v = |deg: f64| {
            let (s, c) = deg.to_radians().sin_cos();
            Vec3::new(r * c, r * s, 0.0)
        };
        let (v1, v2, v3) = (v(0.0), v(120.0), v(240.0));
        [v1, v1, v2, v2, v3, v3]
    }
}

/// Which parameter is wrong and why. `field` names the parameter as scene files spell it
/// (singular form), `index` the 1-based cable or robot where that applies.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct CraneError {
    /// The parameter: `cable_length`, `tension_min`, `tension_max`, `load_mass`, `load_com`,
    /// `robot_mass`, `max_thrust`, `gravity`, `attachments`, or `cable_geometry` (a robot's
    /// cable pair cannot close; `index` is then the robot).
    pub field: &'static str,
    /// 1-based cable or robot index, where the error concerns one.
    pub index: Option<usize>,
    /// What is wrong, with the values.
    pub message: String,
}

fn err(field: &'static str, index: Option<usize>, message: String) -> CraneError {
    CraneError {
        field,
        index,
        message,
    }
}

/// A validated FlyCrane: its parameters and the constants Eq. 2 needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Crane {
    params: CraneParams,
    robot_frames: [RobotFrame; 3],
}

impl Crane {
    /// Validates the parameters and precomputes each robot's frame.
    pub fn new(params: CraneParams) -> Result<Self, CraneError> {
        let positive = |field: &'static str, values: &[f64]| -> Result<(), CraneError> {
            for (k, &v) in values.iter().enumerate() {
                if !(v.is_finite() && v > 0.0) {
                    let index = (values.len() > 1).then_some(k + 1);
                    return Err(err(
                        field,
                        index,
                        format!("{field} must be positive and finite, got {v}"),
                    ));
                }
            }
            Ok(())
        };
        positive("cable_length", &params.cable_lengths)?;
        positive("tension_min", &params.tension_min)?;
        positive("tension_max", &params.tension_max)?;
        positive("load_mass", &[params.load_mass])?;
        positive("robot_mass", &params.robot_mass)?;
        positive("max_thrust", &params.max_thrust)?;
        positive("gravity", &[params.gravity])?;
        for k in 0..6 {
            if params.tension_max[k] <= params.tension_min[k] {
                return Err(err(
                    "tension_max",
                    Some(k + 1),
                    format!(
                        "cable {}: tension_max {} N must exceed tension_min {} N",
                        k + 1,
                        params.tension_max[k],
                        params.tension_min[k]
                    ),
                ));
            }
        }
        if params.load_com.iter().any(|v| !v.is_finite()) {
            return Err(err("load_com", None, "load_com must be finite".into()));
        }
        for (k, b) in params.attachments.iter().enumerate() {
            if b.iter().any(|v| !v.is_finite()) {
                return Err(err(
                    "attachments",
                    Some(k + 1),
                    format!("attachment point {} is not finite", k + 1),
                ));
            }
        }
        let mut frames = [RobotFrame::default(); 3];
        for (robot, &(i, j)) in ROBOT_CABLES.iter().enumerate() {
            frames[robot] = RobotFrame::new(&params, i, j).map_err(|why| {
                err(
                    "cable_geometry",
                    Some(robot + 1),
                    format!(
                        "robot {} (cables {} and {}): {why}",
                        robot + 1,
                        i + 1,
                        j + 1
                    ),
                )
            })?;
        }
        Ok(Self {
            params,
            robot_frames: frames,
        })
    }

    /// The parameters this crane was built from.
    pub fn params(&self) -> &CraneParams {
        &self.params
    }

    /// Each robot's precomputed cable-pair frame (Eq. 2).
    pub fn robot_frames(&self) -> &[RobotFrame; 3] {
        &self.robot_frames
    }

    /// The wrench applied on the platform at P, `ŵ0 = [F; (R c') × F]`, `F = (0, 0, −m g)`,
    /// given the rotated centre of mass `R c'`.
    pub fn applied_wrench(&self, com_world_offset: &Vec3) -> super::Vec6 {
        let force = Vec3::new(0.0, 0.0, -self.params.load_mass * self.params.gravity);
        let torque = com_world_offset.cross(&force);
        super::Vec6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
    }

    /// The distinct attachment points (coincident ones counted once), in cable order of first
    /// appearance: three for an octahedral platform, six for a generic one.
    pub fn distinct_attachments(&self) -> Vec<usize> {
        let b = &self.params.attachments;
        let mut out: Vec<usize> = Vec::with_capacity(6);
        for k in 0..6 {
            if out.iter().all(|&m| (b[m] - b[k]).norm() > 1e-12) {
                out.push(k);
            }
        }
        out
    }
}

/// The paper's octahedral crane with quadrotor-sized parameters, for the model's unit tests.
#[cfg(test)]
pub(crate) fn test_params() -> CraneParams {
    CraneParams {
        attachments: CraneParams::octahedral_attachments(1.4),
        cable_lengths: [2.0; 6],
        tension_min: [0.5; 6],
        tension_max: [10.0; 6],
        load_mass: 1.2,
        load_com: Vec3::zeros(),
        robot_mass: [1.145; 3],
        max_thrust: [20.06; 3],
        gravity: 9.81,
        wrench: WrenchEllipsoid::from_semi_axes([1.0, 1.0, 1.0, 0.1, 0.1, 0.1]).unwrap(),
        cost_kind: CostKind::Paper,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> CraneParams {
        test_params()
    }

    #[test]
    fn octahedral_platform_has_side_s_and_three_distinct_points() {
        let b = CraneParams::octahedral_attachments(1.4);
        assert!(((b[0] - b[2]).norm() - 1.4).abs() < 1e-12);
        assert!(((b[2] - b[4]).norm() - 1.4).abs() < 1e-12);
        let centroid = (b[0] + b[2] + b[4]) / 3.0;
        assert!(centroid.norm() < 1e-12);
        let crane = Crane::new(params()).unwrap();
        assert_eq!(crane.distinct_attachments(), vec![0, 2, 4]);
    }

    #[test]
    fn rejects_cables_that_cannot_close() {
        let mut p = params();
        p.cable_lengths = [0.5, 2.0, 2.0, 2.0, 2.0, 0.6];
        let e = Crane::new(p).unwrap_err();
        assert_eq!(e.field, "cable_geometry");
        assert_eq!(e.index, Some(1));
        let mut p = params();
        p.cable_lengths[2] = 4.0;
        assert_eq!(Crane::new(p).unwrap_err().index, Some(2));
    }

    #[test]
    fn rejects_non_positive_values() {
        let mut p = params();
        p.tension_min[3] = 0.0;
        let e = Crane::new(p).unwrap_err();
        assert_eq!((e.field, e.index), ("tension_min", Some(4)));
        let mut p = params();
        p.load_mass = -1.0;
        assert_eq!(Crane::new(p).unwrap_err().field, "load_mass");
        let mut p = params();
        p.tension_max[0] = 0.4;
        assert_eq!(Crane::new(p).unwrap_err().field, "tension_max");
    }
}
