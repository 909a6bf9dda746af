//! A path → its time-optimal schedule (docs/design.md §Flight): the spline through the
//! waypoints, pulled back towards the planner's straight segments wherever it would leave
//! the valid space, a grid on it, the FlyCrane's constraints at every grid point
//! ([`super::constraints`]) and TOPP-RA over them ([`super::topp`]); beside it, the
//! constant-speed schedule under the same constraints, for comparison.

use super::constraints::{PointLimits, PointModel, TIGHTEN};
use super::path_spline::{PathSpline, Point, configuration_of, point_of};
use super::ramps::{Ramp, RampError, Which};
use super::topp::{Profile, ToppError, cruise_cap, parameterise};
use crate::model::Configuration;
use crate::scene::Scene;
use crate::spaces::flycrane::interpolate;
use crate::validity::Validator;

/// The grid's spacing in `s`, m (at most; at least [`MIN_GRID`] intervals).
pub const GRID_STEP: f64 = 0.01;
/// The fewest grid intervals.
pub const MIN_GRID: usize = 200;
/// The most grid intervals.
pub const MAX_GRID: usize = 4000;
/// How many times the spline may be pulled towards the waypoints' segments.
const PULLS: usize = 16;

/// A path's schedule.
#[derive(Clone, Debug)]
pub struct Schedule {
    /// The geometric path.
    pub spline: PathSpline,
    /// The crane at each grid point.
    pub points: Vec<PointModel>,
    /// The constraints at each grid point.
    pub limits: Vec<PointLimits>,
    /// The time-optimal profile.
    pub profile: Profile,
    /// The constant-speed profile under the same constraints (the same ramps at the ends).
    pub constant_speed: Profile,
    /// κ.
    pub kappa: f64,
    /// Knots added to keep the spline valid.
    pub knots_added: usize,
    /// Where the planned path itself is invalid (the schedule follows it there).
    pub contacts: Vec<Contact>,
    /// The take-off ramp before the path, if any ([`Self::with_ramps`]).
    pub takeoff: Option<Ramp>,
    /// The landing ramp after it, if any.
    pub landing: Option<Ramp>,
}

/// Why a path cannot be scheduled.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FlightError {
    /// Fewer than two distinct waypoints.
    #[error("the path needs at least two distinct waypoints")]
    TooShort,
    /// The spline leaves the valid space even close to the waypoints' segments.
    #[error(
        "the smooth path through the waypoints is invalid near waypoint {waypoint} \
         (s = {s:.3}) even pulled {PULLS} times towards the straight segments: {why}"
    )]
    Invalid {
        /// 1-based waypoint before the place.
        waypoint: usize,
        /// Where.
        s: f64,
        /// What `flycrane check` would say.
        why: String,
    },
    /// The screw Jacobian is singular somewhere on the spline.
    #[error("the crane is singular at s = {s:.3}: no statics")]
    Singular {
        /// Where.
        s: f64,
    },
    /// No schedule (the crane cannot even hover somewhere).
    #[error(
        "no schedule: {0} (the thrust a robot needs at rest there, with the disturbance \
         budget (1 - kappa) E, exceeds its max_thrust; a larger kappa leaves less for motion)"
    )]
    Topp(#[from] ToppError),
}

/// The grid over `[0, length]`.
fn grid(length: f64) -> Vec<f64> {
    let n = ((length / GRID_STEP).ceil() as usize).clamp(MIN_GRID, MAX_GRID);
    (0..=n).map(|k| length * k as f64 / n as f64).collect()
}

/// Grid points in each knot interval, at least: where knots crowd (a spline pulled to a
/// corner), the constraints change over the knots' spacing, not the grid's.
const PER_KNOT: usize = 4;

/// The schedule's grid on `spline`: [`grid`] with every knot, and [`PER_KNOT`] points in each
/// knot interval.
fn knot_grid(spline: &PathSpline) -> Vec<f64> {
    let mut out = grid(spline.length());
    for k in 0..spline.points().len() - 1 {
        let (a, b) = (spline.knot(k), spline.knot(k + 1));
        out.extend((0..PER_KNOT).map(|j| a + (b - a) * j as f64 / PER_KNOT as f64));
    }
    out.sort_by(f64::total_cmp);
    out.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    out
}

/// Where the planned path itself touches something or leaves the valid space: the planner
/// checks its edges every `edge_resolution` (in its metric), and a robot may move farther
/// than that between two checks. The schedule follows the path there as planned, and says so.
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    /// The 1-based waypoint the segment starts at.
    pub waypoint: usize,
    /// From and to, in `s`.
    pub s: (f64, f64),
    /// What `flycrane check` would say there.
    pub why: String,
}

/// The spline through `path`, pulled towards its straight segments wherever it is invalid
/// and they are not; the stretches where the segments themselves are invalid.
fn valid_spline(
    scene: &Scene,
    validator: &Validator,
    path: &[Configuration],
) -> Result<(PathSpline, usize, Vec<Contact>), FlightError> {
    let arm = scene.crane.params().cable_lengths.iter().sum::<f64>() / 6.0;
    let points: Vec<_> = path.iter().map(point_of).collect();
    let original = PathSpline::through(&points, arm).ok_or(FlightError::TooShort)?;
    let mut spline = original.clone();
    let midpoint = |a: &Point, b: &Point| {
        let (qa, qb) = (configuration_of(a), configuration_of(b));
        point_of(&interpolate(&qa, &qb, 0.5))
    };
    for _ in 0..=PULLS {
        let mut contacts: Vec<Contact> = Vec::new();
        let mut pulls: Vec<f64> = Vec::new();
        for s in grid(spline.length()) {
            let q = configuration_of(&spline.eval(s)[0]);
            if validator.is_valid(&q) {
                continue;
            }
            // The straight segment between the knots around `s`, at the same place.
            let k = spline.interval(s);
            let (a, b) = (&spline.points()[k], &spline.points()[k + 1]);
            let (ka, kb) = (spline.knot(k), spline.knot(k + 1));
            let t = ((s - ka) / (kb - ka)).clamp(0.0, 1.0);
            let straight = interpolate(&configuration_of(a), &configuration_of(b), t);
            if validator.is_valid(&straight) {
                if pulls.last().is_none_or(|&p| spline.interval(p) != k) {
                    pulls.push(s);
                }
                continue;
            }
            match contacts.last_mut() {
                Some(c) if s - c.s.1 <= 2.0 * GRID_STEP => c.s.1 = s,
                _ => contacts.push(Contact {
                    waypoint: original.interval(s) + 1,
                    s: (s, s),
                    why: validator.inspect(&straight).violations.join("; "),
                }),
            }
        }
        if pulls.is_empty() {
            let added = spline.points().len() - original.points().len();
            return Ok((spline, added, contacts));
        }
        // The knots' `s` stay about where they were (a midpoint about halves its segment),
        // so the places found still name their segments after each insertion.
        for s in pulls {
            spline = spline
                .pulled_towards_segment(s, arm, midpoint)
                .ok_or(FlightError::TooShort)?;
        }
    }
    let s = grid(spline.length())
        .into_iter()
        .find(|&s| !validator.is_valid(&configuration_of(&spline.eval(s)[0])))
        .unwrap_or(0.0);
    let why = validator
        .inspect(&configuration_of(&spline.eval(s)[0]))
        .violations
        .join("; ");
    Err(FlightError::Invalid {
        waypoint: original.interval(s) + 1,
        s,
        why,
    })
}

/// Rounds of refining the grid where the profile passes a limit between grid points.
const REFINEMENTS: usize = 4;
/// Where between two grid points the limits are checked (shares of the interval).
const BETWEEN: [f64; 3] = [0.25, 0.5, 0.75];
/// A limit used this much at an interval's end has its interval checked between.
const NEAR: f64 = 0.9;

/// The crane at `s` on `spline`.
fn model(scene: &Scene, spline: &PathSpline, s: f64) -> Result<PointModel, FlightError> {
    PointModel::at(&scene.crane, &scene.dynamics, spline, s)
        .map_err(|_| FlightError::Singular { s })
}

/// The midpoints of the intervals of `grid` where `profile` passes a limit between the grid
/// points (where the constraints change faster than the grid: knots crowded at a corner).
fn passed_between(
    scene: &Scene,
    spline: &PathSpline,
    kappa: f64,
    (grid, limits): (&[f64], &[PointLimits]),
    profile: &Profile,
) -> Result<Vec<f64>, FlightError> {
    let near = |k: usize, u: f64| {
        limits[k]
            .utilisation(u, profile.x[k])
            .iter()
            .any(|b| b.1 > NEAR)
    };
    let mut out = Vec::new();
    for i in 0..grid.len() - 1 {
        let u = profile.u[i];
        if !(near(i, u) || near(i + 1, u)) {
            continue;
        }
        for f in BETWEEN {
            let s = grid[i] + f * (grid[i + 1] - grid[i]);
            let x = profile.x[i] + f * (profile.x[i + 1] - profile.x[i]);
            let here = model(scene, spline, s)?.limits(&scene.crane, &scene.dynamics, kappa, 0.0);
            if here
                .utilisation(u, x)
                .iter()
                .any(|b| b.1 > 1.0 - 0.5 * TIGHTEN)
            {
                out.push(0.5 * (grid[i] + grid[i + 1]));
                break;
            }
        }
    }
    Ok(out)
}

impl Schedule {
    /// The time-optimal schedule of `path` (the waypoints of a plan) in `scene`, the inertial
    /// wrench in `kappa` times the wrench ellipsoid.
    pub fn new(
        scene: &Scene,
        validator: &Validator,
        path: &[Configuration],
        kappa: f64,
    ) -> Result<Self, FlightError> {
        let (spline, knots_added, contacts) = valid_spline(scene, validator, path)?;
        let mut points = knot_grid(&spline)
            .into_iter()
            .map(|s| model(scene, &spline, s))
            .collect::<Result<Vec<_>, _>>()?;
        let (mut grid, mut limits, mut profile);
        let mut round = 0;
        loop {
            grid = points.iter().map(|p| p.s).collect::<Vec<f64>>();
            limits = points
                .iter()
                .map(|p| p.limits(&scene.crane, &scene.dynamics, kappa, TIGHTEN))
                .collect::<Vec<PointLimits>>();
            profile = parameterise(&grid, &limits, f64::INFINITY)?;
            let passed = passed_between(scene, &spline, kappa, (&grid, &limits), &profile)?;
            round += 1;
            if passed.is_empty() || round > REFINEMENTS {
                break;
            }
            for s in passed {
                points.push(model(scene, &spline, s)?);
            }
            points.sort_by(|a, b| a.s.total_cmp(&b.s));
        }
        let cruise = limits
            .iter()
            .map(|l| cruise_cap(l, f64::INFINITY))
            .fold(f64::INFINITY, f64::min);
        let constant_speed = parameterise(&grid, &limits, cruise)?;
        Ok(Self {
            spline,
            points,
            limits,
            profile,
            constant_speed,
            kappa,
            knots_added,
            contacts,
            takeoff: None,
            landing: None,
        })
    }

    /// The same schedule with a take-off ramp up from a hover with P at `takeoff` m to the
    /// path's start and a landing ramp down from its end to a hover at `landing` m, each
    /// where given ([`super::ramps`]).
    pub fn with_ramps(
        mut self,
        scene: &Scene,
        validator: &Validator,
        takeoff: Option<f64>,
        landing: Option<f64>,
    ) -> Result<Self, RampError> {
        let path = |s: f64| configuration_of(&self.spline.eval(s)[0]);
        let (first, last) = (path(0.0), path(self.spline.length()));
        self.takeoff = takeoff
            .map(|z| Ramp::new(scene, validator, Which::Takeoff, &first, z, self.kappa))
            .transpose()?;
        self.landing = landing
            .map(|z| Ramp::new(scene, validator, Which::Landing, &last, z, self.kappa))
            .transpose()?;
        Ok(self)
    }

    /// The flight's duration, s: the path's and the ramps'.
    pub fn duration(&self) -> f64 {
        let ramp = |r: &Option<Ramp>| r.as_ref().map_or(0.0, |r| r.duration);
        ramp(&self.takeoff) + self.path_duration() + ramp(&self.landing)
    }

    /// The path's own duration (without the ramps), s.
    pub fn path_duration(&self) -> f64 {
        self.profile.duration()
    }
}
