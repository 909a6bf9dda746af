//! The motion-capture frame the robots fly in (`fly --frame X,Y,Z,YAW_DEG`, docs/usage.md
//! §fly): its origin `o` and yaw `ψ` (about z, both z up) given in the scene's world frame.
//! A scene point `p` is `Rz(−ψ) (p − o)` in it, a velocity `Rz(−ψ) v`, a heading `h − ψ`.
//!
//! It owns that transform and its inverse, for points, vectors, headings, configurations and
//! the schedule's [`Sample`]s, so that every file written for the robots is in one frame.
//! The identity (the default) leaves everything as it is. No I/O.

use super::trajectory::Sample;
use crate::model::tilt_torsion::{rot_z, wrap_angle};
use crate::model::{Configuration, Mat3, TiltTorsion, Vec3};

/// The motion-capture frame, placed in the scene's world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MocapFrame {
    /// Its origin in the scene's world frame, m.
    pub origin: Vec3,
    /// Its yaw about z from the scene's x axis, rad.
    pub yaw: f64,
}

/// A frame that is not one: a number not finite.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("the frame's origin and yaw must be finite numbers, got {x}, {y}, {z}, {yaw_deg}°")]
pub struct FrameError {
    /// The origin's x, m.
    pub x: f64,
    /// Its y, m.
    pub y: f64,
    /// Its z, m.
    pub z: f64,
    /// The yaw, degrees.
    pub yaw_deg: f64,
}

impl Default for MocapFrame {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl MocapFrame {
    /// The scene's own frame.
    pub const IDENTITY: Self = Self {
        origin: Vec3::new(0.0, 0.0, 0.0),
        yaw: 0.0,
    };

    /// The frame with its origin at `(x, y, z)` m and its yaw `yaw_deg` degrees in the
    /// scene's world frame.
    pub fn new(x: f64, y: f64, z: f64, yaw_deg: f64) -> Result<Self, FrameError> {
        if ![x, y, z, yaw_deg].iter().all(|v| v.is_finite()) {
            return Err(FrameError { x, y, z, yaw_deg });
        }
        Ok(Self {
            origin: Vec3::new(x, y, z),
            yaw: yaw_deg.to_radians(),
        })
    }

    /// Whether it is the scene's own frame.
    pub fn is_identity(&self) -> bool {
        self.origin == Vec3::zeros() && self.yaw == 0.0
    }

    /// `Rz(−ψ)`: scene axes to the frame's.
    fn rotation(&self) -> Mat3 {
        rot_z(-self.yaw)
    }

    /// A scene point in the frame.
    pub fn point(&self, p: &Vec3) -> Vec3 {
        self.rotation() * (p - self.origin)
    }

    /// A scene vector (velocity, acceleration) in the frame.
    pub fn vector(&self, v: &Vec3) -> Vec3 {
        self.rotation() * v
    }

    /// A point of the frame in the scene (the inverse of [`Self::point`]).
    pub fn scene_point(&self, m: &Vec3) -> Vec3 {
        self.rotation().transpose() * m + self.origin
    }

    /// A heading (yaw about z) in the scene, rad, in the frame (wrapped to (−π, π]).
    pub fn heading(&self, h: f64) -> f64 {
        wrap_angle(h - self.yaw)
    }

    /// A configuration in the frame: P moved, the platform turned by `−ψ` (canonical
    /// tilt-and-torsion angles), α unchanged.
    pub fn configuration(&self, q: &Configuration) -> Configuration {
        Configuration {
            position: self.point(&q.position),
            tilt_torsion: TiltTorsion::from_rotation(&(self.rotation() * q.rotation())),
            alpha: q.alpha,
        }
    }

    /// A sample of the schedule in the frame: the platform's pose and every robot's
    /// position, velocity and acceleration (tensions, thrusts and shares do not change).
    pub fn sample(&self, s: &Sample) -> Sample {
        if self.is_identity() {
            return s.clone();
        }
        let mut out = s.clone();
        out.q = self.configuration(&s.q);
        for r in &mut out.robots {
            *r = [self.point(&r[0]), self.vector(&r[1]), self.vector(&r[2])];
        }
        out
    }

    /// Its description in the files: origin and yaw, and the transform.
    pub fn describe(&self) -> String {
        if self.is_identity() {
            return "the scene's world frame: x, y, z in m, z up; angles in degrees".into();
        }
        let o = self.origin;
        format!(
            "the motion-capture frame (--frame {},{},{},{}): its origin at ({}, {}, {}) m and \
             its x axis turned {}° about z in the scene's world frame; a scene point p is \
             Rz(-yaw) (p - origin) here; x, y, z in m, z up; angles in degrees",
            o.x,
            o.y,
            o.z,
            self.yaw.to_degrees(),
            o.x,
            o.y,
            o.z,
            self.yaw.to_degrees()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_goes_there_and_back() {
        let f = MocapFrame::new(1.0, 2.0, -0.5, 90.0).unwrap();
        let p = Vec3::new(1.0, 3.0, 0.0);
        // One metre along the scene's y is one along the frame's x (its x axis is the scene's y).
        let m = f.point(&p);
        assert!((m - Vec3::new(1.0, 0.0, 0.5)).norm() < 1e-12, "{m:?}");
        for p in [Vec3::new(0.3, -4.0, 2.0), Vec3::new(-7.0, 0.0, 1.5)] {
            assert!((f.scene_point(&f.point(&p)) - p).norm() < 1e-12);
            let v = Vec3::new(0.2, 0.1, -0.3);
            assert!((f.vector(&v).norm() - v.norm()).abs() < 1e-12);
        }
        assert!((f.heading(std::f64::consts::FRAC_PI_2)).abs() < 1e-12);
        assert!(MocapFrame::IDENTITY.is_identity() && !f.is_identity());
        assert_eq!(MocapFrame::IDENTITY.point(&p), p);
    }

    #[test]
    fn a_configuration_keeps_its_shape() {
        let f = MocapFrame::new(-1.0, 0.5, 0.0, 30.0).unwrap();
        let q =
            Configuration::from_degrees([1.0, 2.0, 3.0], [40.0, 15.0, 10.0], [70.0, 80.0, 90.0]);
        let m = f.configuration(&q);
        assert_eq!(m.alpha, q.alpha);
        let expected = rot_z(-f.yaw) * q.rotation();
        assert!((m.rotation() - expected).amax() < 1e-12);
        assert!((m.position - f.point(&q.position)).norm() < 1e-12);
        let [phi, theta, sigma] = m.tilt_torsion.to_degrees();
        assert!(
            (theta - 15.0).abs() < 1e-9 && (phi - 10.0).abs() < 1e-9,
            "{phi} {theta}"
        );
        assert!((sigma + 20.0).abs() < 1e-9, "{sigma}");
    }

    #[test]
    fn a_number_not_finite_is_refused() {
        assert!(MocapFrame::new(f64::NAN, 0.0, 0.0, 0.0).is_err());
        let e = MocapFrame::new(0.0, 0.0, 0.0, f64::INFINITY).unwrap_err();
        assert!(e.to_string().contains("finite"));
    }
}
