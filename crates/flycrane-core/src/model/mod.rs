//! The FlyCrane model: pure mathematics, no I/O, no allocation per evaluation.
//!
//! It owns the configuration `q = (p, τ, α)` (`config`), the tilt-and-torsion
//! parametrisation of the platform's orientation (Eq. 1, [`tilt_torsion`]), the crane's
//! parameters and derived constants (`crane`), the robot positions (Eq. 2, `kinematics`),
//! the wrench ellipsoid (`wrench_ellipsoid`), the screw Jacobian and nominal tensions (Eq. 3,
//! [`statics`]), the tension ranges (Eq. 4–6, `tension_range`), the thrust maxima (Eq. 7,
//! [`thrust`]), the cost (Eq. 8 with its sign corrected, `cost`) and a report naming every
//! violated constraint ([`feasibility`]), and what flying a path adds: inertia, robot limits,
//! κ and the inertial wrench ([`dynamics`]).
//!
//! It must not know about files, collisions or planning: those live in `scene`, `collision`
//! and the planner, which call into this module.

pub(crate) mod config;
pub(crate) mod cost;
pub(crate) mod crane;
pub mod dynamics;
pub mod feasibility;
pub(crate) mod kinematics;
pub mod statics;
pub(crate) mod tension_range;
pub mod thrust;
pub mod tilt_torsion;
pub(crate) mod wrench_ellipsoid;

pub use config::Configuration;
pub use cost::CostKind;
pub use crane::{Crane, CraneError, CraneParams, ROBOT_CABLES, ROBOT_OF_CABLE};
pub use dynamics::Dynamics;
pub use feasibility::Violation;
pub use kinematics::CraneState;
pub use statics::{Evaluation, Statics};
pub use tilt_torsion::TiltTorsion;
pub use wrench_ellipsoid::WrenchEllipsoid;

/// 3-vector in metres or newtons (the frame is named where it is used).
pub type Vec3 = nalgebra::Vector3<f64>;
/// 3×3 matrix (rotations).
pub type Mat3 = nalgebra::Matrix3<f64>;
/// 6-vector: a wrench `[force; torque]` or six cable tensions.
pub type Vec6 = nalgebra::Vector6<f64>;
/// 6×6 matrix: the screw Jacobian, the ellipsoid `E`, `K = JᵀEJ`.
pub type Mat6 = nalgebra::Matrix6<f64>;
