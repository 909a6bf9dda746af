//! The configuration `q = (p, τ, α) ∈ SE(3) × T³` (Section III-A): nine numbers.

use super::{Mat3, TiltTorsion, Vec3};

/// One configuration of the FlyCrane, angles in radians.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Configuration {
    /// `p`: position of the platform point P in the world, m.
    pub position: Vec3,
    /// `τ`: tilt-and-torsion angles of the platform (Eq. 1).
    pub tilt_torsion: TiltTorsion,
    /// `α = (α_16, α_23, α_45)`: dihedral angle between the platform plane and each robot's
    /// cable plane, in robot order (robot 1 holds cables 1 and 6, robot 2 cables 2 and 3,
    /// robot 3 cables 4 and 5).
    pub alpha: [f64; 3],
}

impl Configuration {
    /// Builds a configuration from the command line's / scene file's units:
    /// `[x, y, z]` in m, `[φ, θ, σ]` and `α` in degrees.
    pub fn from_degrees(
        position: [f64; 3],
        tilt_torsion_deg: [f64; 3],
        alpha_deg: [f64; 3],
    ) -> Self {
        let [phi, theta, sigma] = tilt_torsion_deg;
        Self {
            position: Vec3::from(position),
            tilt_torsion: TiltTorsion::from_degrees(phi, theta, sigma),
            alpha: alpha_deg.map(f64::to_radians),
        }
    }

    /// The nine numbers `x, y, z, φ, θ, σ, α_16, α_23, α_45` with angles in degrees.
    pub fn from_degrees_slice(v: &[f64; 9]) -> Self {
        Self::from_degrees([v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]])
    }

    /// `α` in degrees.
    pub fn alpha_deg(&self) -> [f64; 3] {
        self.alpha.map(f64::to_degrees)
    }

    /// The platform's rotation `R` (Eq. 1).
    pub fn rotation(&self) -> Mat3 {
        self.tilt_torsion.rotation()
    }

    /// True when every number is finite.
    pub fn is_finite(&self) -> bool {
        self.position.iter().all(|v| v.is_finite())
            && [
                self.tilt_torsion.phi,
                self.tilt_torsion.theta,
                self.tilt_torsion.sigma,
            ]
            .iter()
            .chain(self.alpha.iter())
            .all(|v| v.is_finite())
    }
}
