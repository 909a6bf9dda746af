//! The take-off and landing ramps (`fly --takeoff-height`, `--landing-height`; docs/design.md
//! §Flight): the whole FlyCrane, rigid in the shape of the path's first (or last)
//! configuration, moved straight up from a hover with the platform point P at a stated height
//! to the path's start (or down from its end to a hover). A vertical translation changes
//! nothing of the statics (the Jacobian, the tensions and the thrusts depend on the crane's
//! shape and orientation alone), so the cables stay as taut at the hover as at the path's
//! start; only the ramp's vertical acceleration adds to the load.
//!
//! Each ramp is a quintic in time, `z(τ) = z0 + Δz (10u³ − 15u⁴ + 6u⁵)`, `u = τ / T`: at rest
//! (zero velocity and acceleration) at both ends. Its duration `T` is the shortest (to 1 ms)
//! whose motion keeps every limit the schedule keeps ([`super::constraints`]: the inertial
//! wrench inside `κ E`, each robot's thrust, acceleration and speed), with the same
//! [`TIGHTEN`] margin, checked at [`CHECKS`] instants. It owns that search, the ramp's
//! samples, and the check that the ramp's configurations touch nothing. No I/O.

use super::constraints::{PointLimits, PointModel, TIGHTEN};
use super::path_spline::{PathSpline, configuration_of, point_of};
use super::trajectory::{Sample, sample_of};
use crate::model::Configuration;
use crate::scene::Scene;
use crate::validity::Validator;

/// Instants (equal steps of `u`) at which a ramp's limits are checked.
pub const CHECKS: usize = 400;
/// The longest ramp, s.
pub const MAX_DURATION: f64 = 600.0;
/// The shortest rise or descent, m.
pub const MIN_HEIGHT: f64 = 1e-3;
/// Spacing of the collision checks along a ramp, m.
const COLLISION_STEP: f64 = 0.01;

/// Which end of the flight a ramp is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    /// From the hover up to the path's start.
    Takeoff,
    /// From the path's end down to the hover.
    Landing,
}

impl Which {
    /// Its name in messages: `take-off`, `landing`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Takeoff => "take-off",
            Self::Landing => "landing",
        }
    }
}

/// Why a ramp cannot be flown.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RampError {
    /// The hover is not below the path's end.
    #[error(
        "the {} height {height} m must be below the path's {} (P at z = {z:.3} m) by at least \
         {MIN_HEIGHT} m",
        which.name(),
        if *which == Which::Takeoff { "start" } else { "end" }
    )]
    NotBelow {
        /// Which ramp.
        which: Which,
        /// The hover height asked for, m.
        height: f64,
        /// P's height at the path's end, m.
        z: f64,
    },
    /// A configuration of the ramp touches something.
    #[error("the {} ramp touches something with P at z = {z:.3} m: {why}", which.name())]
    Contact {
        /// Which ramp.
        which: Which,
        /// Where.
        z: f64,
        /// What `flycrane check` would say.
        why: String,
    },
    /// The crane's Jacobian is singular in the ramp's shape.
    #[error("the crane is singular in the {} ramp's shape: no statics", which.name())]
    Singular {
        /// Which ramp.
        which: Which,
    },
    /// No duration up to [`MAX_DURATION`] keeps the limits.
    #[error(
        "no {} ramp of up to {MAX_DURATION} s keeps within the limits (the crane cannot hover \
         in the path's {} shape with the disturbance budget)",
        which.name(),
        if *which == Which::Takeoff { "first" } else { "last" }
    )]
    NoDuration {
        /// Which ramp.
        which: Which,
    },
}

/// A ramp: its straight vertical path, its duration and its constraints.
#[derive(Clone, Debug)]
pub struct Ramp {
    /// Which end of the flight.
    pub which: Which,
    /// The vertical segment, from the ramp's first configuration to its last.
    pub spline: PathSpline,
    /// Its duration, s.
    pub duration: f64,
    /// P's height at the ramp's start and end, m.
    pub z: (f64, f64),
    /// The most-used limit over the ramp at that duration, and its share.
    pub binding: (super::Bound, f64),
    kappa: f64,
    /// The crane at the ramp's start.
    start: PointModel,
}

/// `σ(u) = 10u³ − 15u⁴ + 6u⁵` and its first two derivatives in `u`.
pub fn quintic(u: f64) -> (f64, f64, f64) {
    let u = u.clamp(0.0, 1.0);
    let (u2, u3) = (u * u, u * u * u);
    (
        u3 * (10.0 - 15.0 * u + 6.0 * u2),
        30.0 * u2 * (1.0 - u) * (1.0 - u),
        60.0 * u * (1.0 - u) * (1.0 - 2.0 * u),
    )
}

impl Ramp {
    /// The ramp between `end` (the path's first or last configuration) and the hover with P
    /// at `height` below it, in `scene` with `kappa`.
    pub fn new(
        scene: &Scene,
        validator: &Validator,
        which: Which,
        end: &Configuration,
        height: f64,
        kappa: f64,
    ) -> Result<Self, RampError> {
        let z_end = end.position.z;
        if !(height.is_finite() && height <= z_end - MIN_HEIGHT) {
            return Err(RampError::NotBelow {
                which,
                height,
                z: z_end,
            });
        }
        let mut hover = *end;
        hover.position.z = height;
        let rise = z_end - height;
        for k in 0..=(rise / COLLISION_STEP).ceil() as usize {
            let mut q = hover;
            q.position.z = (height + k as f64 * COLLISION_STEP).min(z_end);
            if !validator.collision_free(&q) {
                // The contacts alone: the scene's bounds are the planner's, not the ramp's.
                let why = validator
                    .inspect(&q)
                    .violations
                    .into_iter()
                    .filter(|v| v.contains("collide"))
                    .collect::<Vec<_>>()
                    .join("; ");
                return Err(RampError::Contact {
                    which,
                    z: q.position.z,
                    why,
                });
            }
        }
        let (from, to) = match which {
            Which::Takeoff => (hover, *end),
            Which::Landing => (*end, hover),
        };
        let arm = scene.crane.params().cable_lengths.iter().sum::<f64>() / 6.0;
        let spline = PathSpline::through(&[point_of(&from), point_of(&to)], arm).ok_or(
            RampError::NotBelow {
                which,
                height,
                z: z_end,
            },
        )?;
        let length = spline.length();
        let limits = (0..=CHECKS)
            .map(|k| {
                let (sigma, _, _) = quintic(k as f64 / CHECKS as f64);
                PointModel::at(&scene.crane, &scene.dynamics, &spline, length * sigma)
                    .map(|m| m.limits(&scene.crane, &scene.dynamics, kappa, 0.0))
                    .map_err(|_| RampError::Singular { which })
            })
            .collect::<Result<Vec<PointLimits>, _>>()?;
        let worst = |t: f64| {
            (0..=CHECKS)
                .map(|k| {
                    let (_, d1, d2) = quintic(k as f64 / CHECKS as f64);
                    let (sdot, sddot) = (length * d1 / t, length * d2 / (t * t));
                    limits[k].utilisation(sddot, sdot * sdot).into_iter().fold(
                        (super::Bound::Wrench, 0.0),
                        |a, b| if b.1 > a.1 { b } else { a },
                    )
                })
                .fold(
                    (super::Bound::Wrench, 0.0),
                    |a, b| if b.1 > a.1 { b } else { a },
                )
        };
        let keep = 1.0 - TIGHTEN;
        // Doubling to a duration that keeps the limits, then bisection to 1 ms.
        let mut hi = 0.05;
        while worst(hi).1 > keep {
            hi *= 2.0;
            if hi > MAX_DURATION {
                return Err(RampError::NoDuration { which });
            }
        }
        let mut lo = hi / 2.0;
        if worst(lo).1 <= keep {
            lo = 0.0;
        }
        while hi - lo > 1e-3 {
            let mid = 0.5 * (lo + hi);
            if worst(mid).1 <= keep {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let duration = (hi * 1000.0).ceil() / 1000.0;
        let start = PointModel::at(&scene.crane, &scene.dynamics, &spline, 0.0)
            .map_err(|_| RampError::Singular { which })?;
        Ok(Self {
            start,
            which,
            spline,
            duration,
            z: (from.position.z, to.position.z),
            binding: worst(duration),
            kappa,
        })
    }

    /// `(s, ṡ, s̈)` on the ramp's own segment at `tau` s into it.
    fn profile(&self, tau: f64) -> (f64, f64, f64) {
        let t = self.duration;
        let length = self.spline.length();
        let (sigma, d1, d2) = quintic(tau / t);
        (length * sigma, length * d1 / t, length * d2 / (t * t))
    }

    /// The configuration `tau` s into the ramp.
    pub fn configuration_at(&self, tau: f64) -> Configuration {
        configuration_of(&self.spline.eval(self.profile(tau).0)[0])
    }

    /// The ramp at `tau` s into it, stamped `t` s of the flight, with `path_s` (the path's
    /// `s` where the ramp meets it) as its `s`; its `ṡ`, `s̈` are the ramp's own (P's
    /// vertical speed and acceleration, signed along the ramp).
    pub fn sample(&self, scene: &Scene, tau: f64, t: f64, path_s: f64) -> Sample {
        let (s, sdot, sddot) = self.profile(tau);
        // The shape's statics were solved at every check point when the ramp was made, and a
        // translation keeps them; where the differences fail anyway, the start's model.
        let model = PointModel::at(&scene.crane, &scene.dynamics, &self.spline, s)
            .unwrap_or_else(|_| self.start.clone());
        let mut out = sample_of(scene, self.kappa, &model, t, (s, sdot, sddot));
        out.s = path_s;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flight::Schedule;

    fn rescue() -> (Scene, Validator, Configuration) {
        let scene = crate::scene::builtin::rescue().unwrap();
        let validator = Validator::new(&scene);
        let start = scene.start;
        (scene, validator, start)
    }

    #[test]
    fn the_quintic_is_at_rest_at_both_ends() {
        for u in [0.0, 1.0] {
            let (s, v, a) = quintic(u);
            assert!((s - u).abs() < 1e-15 && v.abs() < 1e-15 && a.abs() < 1e-15);
        }
        let (s, v, _) = quintic(0.5);
        assert!((s - 0.5).abs() < 1e-15 && (v - 1.875).abs() < 1e-12);
    }

    #[test]
    fn a_take_off_ramp_starts_and_ends_at_rest_within_the_limits() {
        let (scene, validator, start) = rescue();
        let height = start.position.z - 0.6;
        let ramp = Ramp::new(&scene, &validator, Which::Takeoff, &start, height, 0.5).unwrap();
        assert!(
            ramp.duration > 0.1 && ramp.duration < 60.0,
            "{}",
            ramp.duration
        );
        assert!(ramp.binding.1 <= 1.0 - TIGHTEN + 1e-9, "{:?}", ramp.binding);
        let first = ramp.sample(&scene, 0.0, 0.0, 0.0);
        let last = ramp.sample(&scene, ramp.duration, ramp.duration, 0.0);
        assert!((first.q.position.z - height).abs() < 1e-12);
        assert!((last.q.position - start.position).norm() < 1e-9);
        for s in [&first, &last] {
            for r in &s.robots {
                assert!(r[1].norm() < 1e-12 && r[2].norm() < 1e-9, "{r:?}");
            }
        }
        let dynamics = &scene.dynamics;
        for k in 0..=200 {
            let tau = ramp.duration * k as f64 / 200.0;
            let s = ramp.sample(&scene, tau, tau, 0.0);
            assert!(
                s.binding.1 <= 1.0 - TIGHTEN + 1e-6,
                "{tau}: {:?}",
                s.binding
            );
            for (r, thrust) in s.robots.iter().zip(s.thrusts) {
                assert!(r[1].norm() <= dynamics.robot_max_speed);
                assert!(r[2].norm() <= dynamics.robot_max_acceleration);
                assert!(thrust < scene.crane.params().max_thrust[0]);
                // Straight up, as one body.
                assert!(r[1].x.abs() < 1e-9 && r[1].y.abs() < 1e-9 && r[1].z >= -1e-12);
            }
            assert!(s.tensions.min() > 0.0);
        }
    }

    #[test]
    fn a_landing_ramp_goes_down_and_a_hover_above_is_refused() {
        let (scene, validator, start) = rescue();
        let ramp = Ramp::new(
            &scene,
            &validator,
            Which::Landing,
            &start,
            start.position.z - 0.3,
            0.5,
        )
        .unwrap();
        assert!((ramp.z.0 - start.position.z).abs() < 1e-12);
        let mid = ramp.sample(&scene, 0.5 * ramp.duration, 0.0, 1.0);
        assert!(mid.robots[0][1].z < 0.0 && mid.s == 1.0);
        let e = Ramp::new(
            &scene,
            &validator,
            Which::Takeoff,
            &start,
            start.position.z,
            0.5,
        )
        .unwrap_err();
        assert!(matches!(e, RampError::NotBelow { .. }), "{e}");
        assert!(e.to_string().contains("below the path's start"), "{e}");
    }

    #[test]
    fn a_schedule_with_ramps_is_the_ramps_around_the_path() {
        let (scene, validator, start) = rescue();
        let mut next = start;
        next.position.x += 0.2;
        let path = [start, next];
        let plain = Schedule::new(&scene, &validator, &path, 0.5).unwrap();
        let z = start.position.z - 0.4;
        let ramped = plain
            .clone()
            .with_ramps(&scene, &validator, Some(z), Some(z))
            .unwrap();
        let (up, down) = (
            ramped.takeoff.as_ref().unwrap().duration,
            ramped.landing.as_ref().unwrap().duration,
        );
        let d = ramped.duration();
        assert!((d - (up + plain.duration() + down)).abs() < 1e-9);
        assert!((ramped.configuration_at(0.0).position.z - z).abs() < 1e-12);
        assert!((ramped.configuration_at(d).position.z - z).abs() < 1e-12);
        let tau = 0.5 * plain.duration();
        let at = ramped.sample(&scene, up + tau);
        let plain_at = plain.sample(&scene, tau);
        assert!((at.q.position - plain_at.q.position).norm() < 1e-12);
        assert_eq!(at.t, up + tau);
    }
}
