//! Robot positions (Eq. 2, as pinned in docs/design.md §Kinematics) and the world positions of every point
//! of the crane at one configuration.
//!
//! For the robot holding cables `(i, j)`: `d = |b'_j − b'_i|`, `e = (b'_j − b'_i)/d`,
//! `n1 = normalize(z' − (z'·e) e)`, `w = e × n1` flipped to point away from the platform
//! centre, `x = (l_i² − l_j² + d²)/(2d)`, `h = sqrt(l_i² − x²)`, and
//! `a'_ij = b'_i + x e + h (cos α_ij · w + sin α_ij · n1)`, `a_ij = p + R a'_ij`.

use super::crane::{CraneParams, ROBOT_CABLES, ROBOT_OF_CABLE};
use super::{Configuration, Crane, Mat3, Vec3};

/// The constant part of Eq. 2 for one robot, in the platform frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RobotFrame {
    /// `b'_i + x e`: the centre of the circle the robot moves on as α turns.
    pub centre: Vec3,
    /// `h w`: the circle's radius vector at α = 0 (in the platform plane, outward).
    pub radial: Vec3,
    /// `h n1`: the circle's radius vector at α = 90° (along the platform normal).
    pub normal: Vec3,
}

/// Why two cables cannot hold a robot (Eq. 2 has no circle to move on).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// The two attachment points are one point.
    #[error("attachment points {first} and {second} coincide, so the cable plane is undefined")]
    Coincident {
        /// 1-based.
        first: usize,
        /// 1-based.
        second: usize,
    },
    /// The triangle inequality fails.
    #[error(
        "attachment points {apart:.6} m apart cannot be closed by cables of {} m and {} m \
         (needs |l_i - l_j| < d < l_i + l_j)",
        lengths[0],
        lengths[1]
    )]
    CannotClose {
        /// d, m.
        apart: f64,
        /// l_i and l_j, m.
        lengths: [f64; 2],
    },
    /// The side is along the platform's normal.
    #[error("the side between its attachment points is parallel to the platform normal")]
    ParallelToNormal,
}

impl RobotFrame {
    /// The frame of the robot holding cables `i` and `j` (0-based), or why their geometry
    /// cannot close.
    pub fn new(params: &CraneParams, i: usize, j: usize) -> Result<Self, GeometryError> {
        let (bi, bj) = (params.attachments[i], params.attachments[j]);
        let (li, lj) = (params.cable_lengths[i], params.cable_lengths[j]);
        let d = (bj - bi).norm();
        if d < 1e-9 {
            return Err(GeometryError::Coincident {
                first: i + 1,
                second: j + 1,
            });
        }
        if d >= li + lj || (li - lj).abs() >= d {
            return Err(GeometryError::CannotClose {
                apart: d,
                lengths: [li, lj],
            });
        }
        let e = (bj - bi) / d;
        let z = Vec3::z();
        let n1_raw = z - e * z.dot(&e);
        if n1_raw.norm() < 1e-9 {
            return Err(GeometryError::ParallelToNormal);
        }
        let n1 = n1_raw.normalize();
        let mut w = e.cross(&n1);
        if w.dot(&((bi + bj) * 0.5)) < 0.0 {
            w = -w;
        }
        let x = (li * li - lj * lj + d * d) / (2.0 * d);
        let h = (li * li - x * x).max(0.0).sqrt();
        Ok(Self {
            centre: bi + e * x,
            radial: w * h,
            normal: n1 * h,
        })
    }

    /// `a'_ij(α)`: the robot's position in the platform frame.
    #[inline]
    pub fn robot_in_platform(&self, alpha: f64) -> Vec3 {
        let (s, c) = alpha.sin_cos();
        self.centre + self.radial * c + self.normal * s
    }
}

/// World positions of the crane at one configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CraneState {
    /// `p`, the platform point P.
    pub position: Vec3,
    /// `R`, the platform's rotation (Eq. 1).
    pub rotation: Mat3,
    /// `b_i = p + R b'_i`, cable attachment points on the platform.
    pub attachments: [Vec3; 6],
    /// `a_ij = p + R a'_ij`, robot positions (Eq. 2), robot order.
    pub robots: [Vec3; 3],
    /// `u_i = (b_i − a_i)/|b_i − a_i|`, cable unit vectors from robot to platform.
    pub cable_dirs: [Vec3; 6],
}

impl CraneState {
    /// Positions of every point of `crane` at `q`.
    pub fn new(crane: &Crane, q: &Configuration) -> Self {
        let rotation = q.rotation();
        let position = q.position;
        let params = crane.params();
        let attachments = params.attachments.map(|b| position + rotation * b);
        let frames = crane.robot_frames();
        let robots =
            [0, 1, 2].map(|k| position + rotation * frames[k].robot_in_platform(q.alpha[k]));
        let mut cable_dirs = [Vec3::zeros(); 6];
        for (i, dir) in cable_dirs.iter_mut().enumerate() {
            *dir = (attachments[i] - robots[ROBOT_OF_CABLE[i]]).normalize();
        }
        Self {
            position,
            rotation,
            attachments,
            robots,
            cable_dirs,
        }
    }

    /// The robot position `a_i` at the top of cable `i` (0-based).
    pub fn cable_top(&self, cable: usize) -> Vec3 {
        self.robots[ROBOT_OF_CABLE[cable]]
    }

    /// The two cables `(i, j)` of robot `k` (0-based).
    pub fn robot_cables(k: usize) -> (usize, usize) {
        ROBOT_CABLES[k]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::crane::test_params;

    fn params(lengths: [f64; 6]) -> CraneParams {
        CraneParams {
            cable_lengths: lengths,
            ..test_params()
        }
    }

    #[test]
    fn cables_keep_their_lengths_for_any_configuration() {
        let lengths = [2.0, 1.8, 2.2, 1.9, 2.1, 2.05];
        let crane = Crane::new(params(lengths)).unwrap();
        let q =
            Configuration::from_degrees([0.3, -1.0, 2.0], [40.0, 25.0, -70.0], [35.0, 95.0, 60.0]);
        let s = CraneState::new(&crane, &q);
        for (i, &l) in lengths.iter().enumerate() {
            assert!(((s.attachments[i] - s.cable_top(i)).norm() - l).abs() < 1e-12);
            assert!((s.cable_dirs[i].norm() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn alpha_ninety_puts_the_robot_above_its_side_and_smaller_alpha_leans_out() {
        let crane = Crane::new(params([2.0; 6])).unwrap();
        let side_mid = |s: &CraneState, k: usize| {
            let (i, j) = ROBOT_CABLES[k];
            (s.attachments[i] + s.attachments[j]) * 0.5
        };
        let up = CraneState::new(
            &crane,
            &Configuration::from_degrees([0.0; 3], [0.0; 3], [90.0; 3]),
        );
        for k in 0..3 {
            let off = up.robots[k] - side_mid(&up, k);
            assert!(off.x.abs() < 1e-12 && off.y.abs() < 1e-12 && off.z > 1.8);
        }
        let out = CraneState::new(
            &crane,
            &Configuration::from_degrees([0.0; 3], [0.0; 3], [60.0; 3]),
        );
        for k in 0..3 {
            let mid = side_mid(&out, k);
            let horizontal = |v: Vec3| Vec3::new(v.x, v.y, 0.0).norm();
            assert!(horizontal(out.robots[k]) > horizontal(mid) + 0.5);
        }
    }
}
