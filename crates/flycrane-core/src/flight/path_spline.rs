//! The geometric path a schedule times: a natural cubic spline through the waypoints' ten
//! numbers `(x, y, z, q_w, q_x, q_y, q_z, α_16, α_23, α_45)`: the orientation as a unit
//! quaternion (each waypoint's sign chosen on the side of the one before, the spline's
//! value normalised), since the tilt-and-torsion angles turn their azimuth freely near zero
//! tilt where the platform barely moves; over the arc parameter `s`: the knots lie apart by
//! `sqrt(|Δp|² + ℓ² (Δθ² + |Δα|²))`, Δθ the rotation angle between the waypoints and ℓ the
//! mean cable length, about how far the robots move. A polyline's corners would need
//! infinite acceleration; the spline is twice differentiable, so a schedule need not stop at
//! them.

use crate::model::{Configuration, TiltTorsion, Vec3};
use nalgebra::{Quaternion, Rotation3, UnitQuaternion};

/// How many numbers a point has.
const N: usize = 10;

/// Ten numbers: a configuration on the spline.
pub type Point = [f64; N];

/// A natural cubic spline through [`Point`]s.
#[derive(Clone, Debug, PartialEq)]
pub struct PathSpline {
    /// The knots' `s`, increasing from 0.
    knots: Vec<f64>,
    /// The points at the knots.
    points: Vec<Point>,
    /// The second derivatives at the knots (natural: zero at both ends).
    second: Vec<Point>,
}

/// The ten numbers of `q` (radians).
pub fn point_of(q: &Configuration) -> Point {
    let r = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(q.rotation()));
    let p = &q.position;
    [
        p.x, p.y, p.z, r.w, r.i, r.j, r.k, q.alpha[0], q.alpha[1], q.alpha[2],
    ]
}

/// The orientation of a point (its quaternion normalised).
fn rotation_of(v: &Point) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(v[3], v[4], v[5], v[6]))
}

/// The configuration of ten numbers (the tilt-and-torsion angles canonical, as the scenes'
/// bounds hold them).
pub fn configuration_of(v: &Point) -> Configuration {
    let r = rotation_of(v).to_rotation_matrix().into_inner();
    Configuration {
        position: Vec3::new(v[0], v[1], v[2]),
        tilt_torsion: TiltTorsion::from_rotation(&r),
        alpha: [v[7], v[8], v[9]],
    }
}

impl PathSpline {
    /// The spline through `points` (at least two distinct ones; repeated points are dropped),
    /// `arm` the length that turns angles into distances (the mean cable length, m).
    pub fn through(points: &[Point], arm: f64) -> Option<Self> {
        let mut kept: Vec<Point> = Vec::with_capacity(points.len());
        let mut knots = Vec::with_capacity(points.len());
        for p in points {
            let mut p = *p;
            if let Some(last) = kept.last() {
                // q and −q are one rotation: take the one nearer the last.
                if (3..7).map(|d| last[d] * p[d]).sum::<f64>() < 0.0 {
                    p[3..7].iter_mut().for_each(|v| *v = -*v);
                }
                let d = distance(last, &p, arm);
                if d < 1e-9 {
                    continue;
                }
                knots.push(knots.last().copied().unwrap_or(0.0) + d);
            } else {
                knots.push(0.0);
            }
            kept.push(p);
        }
        if kept.len() < 2 {
            return None;
        }
        let second = natural_second_derivatives(&knots, &kept);
        Some(Self {
            knots,
            points: kept,
            second,
        })
    }

    /// The arc parameter's end (`s` runs from 0 to it).
    pub fn length(&self) -> f64 {
        self.knots[self.knots.len() - 1]
    }

    /// Knot `k`'s `s`.
    pub fn knot(&self, k: usize) -> f64 {
        self.knots[k]
    }

    /// The knots' points.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// The knot interval holding `s` (clamped to the spline).
    pub fn interval(&self, s: f64) -> usize {
        let k = self.knots.partition_point(|&t| t <= s);
        k.clamp(1, self.knots.len() - 1) - 1
    }

    /// The point at `s` and its first and second derivatives in `s`.
    pub fn eval(&self, s: f64) -> [Point; 3] {
        let s = s.clamp(0.0, self.length());
        let k = self.interval(s);
        let (t0, t1) = (self.knots[k], self.knots[k + 1]);
        let h = t1 - t0;
        let (a, b) = ((t1 - s) / h, (s - t0) / h);
        let (y0, y1, m0, m1) = (
            &self.points[k],
            &self.points[k + 1],
            &self.second[k],
            &self.second[k + 1],
        );
        let mut out = [[0.0; N]; 3];
        for d in 0..N {
            out[0][d] = a * y0[d]
                + b * y1[d]
                + ((a * a * a - a) * m0[d] + (b * b * b - b) * m1[d]) * h * h / 6.0;
            out[1][d] = (y1[d] - y0[d]) / h
                + ((1.0 - 3.0 * a * a) * m0[d] + (3.0 * b * b - 1.0) * m1[d]) * h / 6.0;
            out[2][d] = a * m0[d] + b * m1[d];
        }
        out
    }

    /// The same spline with `midpoint` of the waypoints' segment holding `s` added as a
    /// knot: the spline then keeps closer to that straight segment (which the planner checked).
    pub fn pulled_towards_segment(
        &self,
        s: f64,
        arm: f64,
        midpoint: impl Fn(&Point, &Point) -> Point,
    ) -> Option<Self> {
        let k = self.interval(s);
        let mid = midpoint(&self.points[k], &self.points[k + 1]);
        let mut points = self.points.clone();
        points.insert(k + 1, mid);
        Self::through(&points, arm)
    }
}

/// The knot spacing between two points.
fn distance(a: &Point, b: &Point, arm: f64) -> f64 {
    let sq = |r: std::ops::Range<usize>| r.map(|d| (b[d] - a[d]).powi(2)).sum::<f64>();
    let turn = rotation_of(a).angle_to(&rotation_of(b));
    (sq(0..3) + arm * arm * (turn * turn + sq(7..N))).sqrt()
}

/// The natural spline's second derivatives at the knots (the tridiagonal system solved by
/// the Thomas algorithm, one right-hand side per number).
fn natural_second_derivatives(knots: &[f64], points: &[Point]) -> Vec<Point> {
    let n = knots.len();
    let mut m = vec![[0.0; N]; n];
    if n < 3 {
        return m;
    }
    let h: Vec<f64> = knots.windows(2).map(|w| w[1] - w[0]).collect();
    // Rows 1..n-1: h[k-1] M[k-1] + 2 (h[k-1] + h[k]) M[k] + h[k] M[k+1] = rhs[k].
    let mut diag = vec![0.0; n];
    let mut rhs = vec![[0.0; N]; n];
    for k in 1..n - 1 {
        diag[k] = 2.0 * (h[k - 1] + h[k]);
        for d in 0..N {
            rhs[k][d] = 6.0
                * ((points[k + 1][d] - points[k][d]) / h[k]
                    - (points[k][d] - points[k - 1][d]) / h[k - 1]);
        }
    }
    for k in 2..n - 1 {
        let w = h[k - 1] / diag[k - 1];
        diag[k] -= w * h[k - 1];
        let before = rhs[k - 1];
        for (r, b) in rhs[k].iter_mut().zip(before) {
            *r -= w * b;
        }
    }
    for k in (1..n - 1).rev() {
        for d in 0..N {
            let next = if k + 1 < n - 1 { m[k + 1][d] } else { 0.0 };
            m[k][d] = (rhs[k][d] - h[k] * next) / diag[k];
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64, yaw_deg: f64) -> Point {
        point_of(&Configuration::from_degrees(
            [x, y, 1.0],
            [0.0, 3.0, yaw_deg],
            [50.0; 3],
        ))
    }

    #[test]
    fn passes_through_its_waypoints_with_continuous_derivatives() {
        let pts = [
            p(0.0, 0.0, 0.0),
            p(1.0, 0.5, 20.0),
            p(2.0, 0.0, 10.0),
            p(3.0, 1.0, 0.0),
        ];
        let s = PathSpline::through(&pts, 2.0).unwrap();
        for (k, q) in pts.iter().enumerate() {
            let at = s.eval(s.knots[k])[0];
            assert!((0..N).all(|d| (at[d] - s.points[k][d]).abs() < 1e-12));
            let (a, b) = (configuration_of(&at), configuration_of(q));
            assert!((a.rotation() - b.rotation()).norm() < 1e-9);
        }
        let e = 1e-7;
        for &t in &s.knots[1..3] {
            let (l, r) = (s.eval(t - e), s.eval(t + e));
            for d in 0..N {
                assert!((l[1][d] - r[1][d]).abs() < 1e-5, "first derivative jumps");
                assert!((l[2][d] - r[2][d]).abs() < 1e-4, "second derivative jumps");
            }
        }
        // Natural: no curvature at the ends.
        assert!(s.eval(0.0)[2].iter().all(|v| v.abs() < 1e-12));
        // The first derivative is the value's: a finite-difference check.
        let mid = 1.3;
        let fd = (s.eval(mid + e)[0][1] - s.eval(mid - e)[0][1]) / (2.0 * e);
        assert!((fd - s.eval(mid)[1][1]).abs() < 1e-6);
    }

    #[test]
    fn a_turn_through_zero_tilt_is_short_and_repeated_points_are_dropped() {
        // At zero tilt the azimuth is free: 150° of it is no turn at all.
        let a = Configuration::from_degrees([0.0; 3], [-150.0, 0.5, 90.0], [50.0; 3]);
        let b = Configuration::from_degrees([0.0; 3], [0.0, 0.0, 90.0], [50.0; 3]);
        let s = PathSpline::through(&[point_of(&a), point_of(&a), point_of(&b)], 2.0).unwrap();
        assert_eq!(s.points().len(), 2);
        assert!(s.length() < 2.0 * 0.6f64.to_radians(), "{}", s.length());
        assert!(PathSpline::through(&[point_of(&a); 2], 2.0).is_none());
    }

    #[test]
    fn a_knot_at_the_midpoint_pulls_the_spline_to_the_segment() {
        let pts = [p(0.0, 0.0, 0.0), p(1.0, 1.0, 0.0), p(2.0, 0.0, 0.0)];
        let s = PathSpline::through(&pts, 2.0).unwrap();
        let off = |sp: &PathSpline, at: f64| {
            let q = sp.eval(at)[0];
            (q[1] - q[0].min(2.0 - q[0])).abs()
        };
        let half = |a: &Point, b: &Point| std::array::from_fn(|d| 0.5 * (a[d] + b[d]));
        let pulled = s.pulled_towards_segment(0.3, 2.0, half).unwrap();
        assert_eq!(pulled.points().len(), 4);
        let at = 0.5 * s.length() * 0.5;
        assert!(off(&pulled, at) <= off(&s, at) + 1e-12);
    }
}
