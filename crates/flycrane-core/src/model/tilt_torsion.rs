//! Tilt-and-torsion angles `τ = (φ, θ, σ)` and their rotation (Eq. 1):
//! `R = Rz(φ) · Ry(θ) · Rz(σ − φ)`.
//!
//! θ ∈ [0, π) is the tilt of the platform normal from vertical, φ the azimuth of that tilt and
//! σ the torsion. At θ = 0 the azimuth is free (`R = Rz(σ)`), so angles must never be
//! compared component-wise: compare rotations, or canonicalise with
//! [`TiltTorsion::from_rotation`].

use super::{Mat3, Vec3};

/// Tilt-and-torsion angles, in radians.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct TiltTorsion {
    /// φ: azimuth of the tilt direction.
    pub phi: f64,
    /// θ: tilt of the normal from vertical.
    pub theta: f64,
    /// σ: torsion.
    pub sigma: f64,
}

/// Rotation about Z by `a` radians.
pub fn rot_z(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Rotation about Y by `a` radians.
pub fn rot_y(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    Mat3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// Wraps an angle to (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut w = a.rem_euclid(two_pi);
    if w > std::f64::consts::PI {
        w -= two_pi;
    }
    w
}

impl TiltTorsion {
    /// Angles in radians.
    pub fn new(phi: f64, theta: f64, sigma: f64) -> Self {
        Self { phi, theta, sigma }
    }

    /// Angles given in degrees, as in scene files and on the command line.
    pub fn from_degrees(phi_deg: f64, theta_deg: f64, sigma_deg: f64) -> Self {
        Self::new(
            phi_deg.to_radians(),
            theta_deg.to_radians(),
            sigma_deg.to_radians(),
        )
    }

    /// `[φ, θ, σ]` in degrees.
    pub fn to_degrees(&self) -> [f64; 3] {
        [
            self.phi.to_degrees(),
            self.theta.to_degrees(),
            self.sigma.to_degrees(),
        ]
    }

    /// The platform's orientation, Eq. 1: `R = Rz(φ) Ry(θ) Rz(σ − φ)`.
    pub fn rotation(&self) -> Mat3 {
        rot_z(self.phi) * rot_y(self.theta) * rot_z(self.sigma - self.phi)
    }

    /// Canonical angles of a rotation: θ ∈ [0, π], φ and σ in (−π, π]; φ = 0 where θ = 0
    /// (the azimuth is free there) and where θ = π.
    pub fn from_rotation(r: &Mat3) -> Self {
        let cos_theta = r[(2, 2)].clamp(-1.0, 1.0);
        let sin_theta = (r[(0, 2)].powi(2) + r[(1, 2)].powi(2)).sqrt();
        let theta = sin_theta.atan2(cos_theta);
        if sin_theta < 1e-12 {
            // R = Rz(σ) at θ = 0; at θ = π, R = Rz(φ) Ry(π) Rz(σ − φ) = Ry(π) Rz(σ − 2φ).
            let sigma = if cos_theta > 0.0 {
                r[(1, 0)].atan2(r[(0, 0)])
            } else {
                // Ry(π) Rz(γ) has entries (0,0) = -cos γ, (0,1) = sin γ.
                r[(0, 1)].atan2(-r[(0, 0)])
            };
            return Self::new(0.0, theta, wrap_angle(sigma));
        }
        let phi = r[(1, 2)].atan2(r[(0, 2)]);
        // Third ZYZ angle γ = σ − φ: row 2 of R is (−sinθ cosγ, sinθ sinγ, cosθ).
        let gamma = r[(2, 1)].atan2(-r[(2, 0)]);
        Self::new(phi, theta, wrap_angle(phi + gamma))
    }

    /// The platform normal `n = R e_z` in the world: `(sinθ cosφ, sinθ sinφ, cosθ)`.
    pub fn normal(&self) -> Vec3 {
        let (st, ct) = self.theta.sin_cos();
        let (sp, cp) = self.phi.sin_cos();
        Vec3::new(st * cp, st * sp, ct)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn level_platform_is_a_torsion_about_z() {
        let r = TiltTorsion::from_degrees(37.0, 0.0, 25.0).rotation();
        assert!((r - rot_z(25f64.to_radians())).norm() < 1e-12);
    }

    #[test]
    fn normal_matches_rotated_z() {
        let t = TiltTorsion::from_degrees(-120.0, 33.0, 80.0);
        let n = t.rotation() * Vec3::z();
        assert!((n - t.normal()).norm() < 1e-12);
    }

    #[test]
    fn from_rotation_round_trips_through_the_rotation() {
        for &(p, t, s) in &[
            (10.0, 20.0, 30.0),
            (-170.0, 89.0, 175.0),
            (0.0, 0.0, -90.0),
            (45.0, 179.9999, 10.0),
            (45.0, 180.0, 10.0),
            (120.0, 1e-9, 10.0),
        ] {
            let r = TiltTorsion::from_degrees(p, t, s).rotation();
            let back = TiltTorsion::from_rotation(&r);
            assert!(
                (back.rotation() - r).norm() < 1e-9,
                "{p} {t} {s} -> {back:?}"
            );
            assert!(back.theta >= 0.0);
        }
    }

    #[test]
    fn negative_tilt_is_the_opposite_azimuth() {
        let a = TiltTorsion::from_degrees(30.0, -20.0, 50.0).rotation();
        let b = TiltTorsion::from_degrees(210.0, 20.0, 50.0).rotation();
        assert!((a - b).norm() < 1e-12);
    }
}
