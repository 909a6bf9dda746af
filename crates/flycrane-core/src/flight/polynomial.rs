//! Each robot's trajectory as piecewise polynomials, in the form Crazyflie's high-level
//! commander uploads (the `uav_trajectories` CSV: each piece its duration, then eight
//! coefficients, lowest power first, of x, y, z and yaw in the piece's own time).
//!
//! Each piece is the quintic that matches the trajectory's position, velocity and
//! acceleration at both of its ends (the two top coefficients stay 0), so that the pieces
//! join twice differentiably; a piece whose polynomial strays from the samples inside it by
//! more than the tolerance is split in two, down to [`MIN_PIECE`].

use crate::model::Vec3;

/// The longest piece, s.
pub const MAX_PIECE: f64 = 2.0;
/// The shortest piece a split may make, s.
pub const MIN_PIECE: f64 = 0.02;

/// One piece: its duration and the coefficients of x, y, z and yaw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// Duration, s.
    pub duration: f64,
    /// `[x, y, z, yaw]`, each `c_0 … c_7` of `c_0 + c_1 τ + … + c_7 τ⁷`.
    pub coefficients: [[f64; 8]; 4],
}

/// A robot's trajectory at one instant: time, position, velocity, acceleration.
pub type State = (f64, Vec3, Vec3, Vec3);

impl Piece {
    /// The quintic from `a` to `b` (yaw 0 all along).
    fn between(a: &State, b: &State) -> Self {
        let t = b.0 - a.0;
        let mut coefficients = [[0.0; 8]; 4];
        for (d, c) in coefficients.iter_mut().take(3).enumerate() {
            let (p0, v0, a0) = (a.1[d], a.2[d], a.3[d]);
            let (p1, v1, a1) = (b.1[d], b.2[d], b.3[d]);
            let c2 = 0.5 * a0;
            let big_p = p1 - (p0 + v0 * t + c2 * t * t);
            let big_v = v1 - (v0 + 2.0 * c2 * t);
            let big_a = a1 - 2.0 * c2;
            c[0] = p0;
            c[1] = v0;
            c[2] = c2;
            c[3] = (10.0 * big_p - 4.0 * big_v * t + 0.5 * big_a * t * t) / t.powi(3);
            c[4] = (-15.0 * big_p + 7.0 * big_v * t - big_a * t * t) / t.powi(4);
            c[5] = (6.0 * big_p - 3.0 * big_v * t + 0.5 * big_a * t * t) / t.powi(5);
        }
        Self {
            duration: t,
            coefficients,
        }
    }

    /// The position at `tau` s into the piece.
    pub fn position(&self, tau: f64) -> Vec3 {
        let eval = |c: &[f64; 8]| c.iter().rev().fold(0.0, |acc, &k| acc * tau + k);
        Vec3::new(
            eval(&self.coefficients[0]),
            eval(&self.coefficients[1]),
            eval(&self.coefficients[2]),
        )
    }
}

/// The pieces through `states` (in time order, densely sampled), each within `tolerance` m
/// of the samples inside it where [`MIN_PIECE`] allows.
pub fn fit(states: &[State], tolerance: f64) -> Vec<Piece> {
    let mut out = Vec::new();
    if states.len() < 2 {
        return out;
    }
    let span = states[states.len() - 1].0 - states[0].0;
    let n = (span / MAX_PIECE).ceil().max(1.0) as usize;
    let mut starts: Vec<usize> = (0..n).map(|k| k * (states.len() - 1) / n).collect();
    starts.push(states.len() - 1);
    for w in starts.windows(2) {
        split(states, w[0], w[1], tolerance, &mut out);
    }
    out
}

/// The piece from sample `a` to `b`, or its halves where it strays.
fn split(states: &[State], a: usize, b: usize, tolerance: f64, out: &mut Vec<Piece>) {
    let piece = Piece::between(&states[a], &states[b]);
    let strays = deviation(&piece, &states[a..=b]) > tolerance;
    let mid = (a + b) / 2;
    if strays && mid > a && mid < b && states[b].0 - states[a].0 >= 2.0 * MIN_PIECE {
        split(states, a, mid, tolerance, out);
        split(states, mid, b, tolerance, out);
    } else {
        out.push(piece);
    }
}

/// The farthest `piece` strays from `states` (its first at the piece's start), m.
fn deviation(piece: &Piece, states: &[State]) -> f64 {
    let t0 = states[0].0;
    states
        .iter()
        .map(|s| (piece.position(s.0 - t0) - s.1).norm())
        .fold(0.0, f64::max)
}

/// The farthest `pieces` (played one after the other from `states[0]`'s time) stray from
/// `states`, m.
pub fn max_error(pieces: &[Piece], states: &[State]) -> f64 {
    let Some(first) = states.first() else {
        return 0.0;
    };
    let mut starts = Vec::with_capacity(pieces.len());
    let mut t = first.0;
    for p in pieces {
        starts.push(t);
        t += p.duration;
    }
    states
        .iter()
        .map(|s| {
            let k = starts
                .partition_point(|&t0| t0 <= s.0)
                .clamp(1, pieces.len())
                - 1;
            (pieces[k].position(s.0 - starts[k]) - s.1).norm()
        })
        .fold(0.0, f64::max)
}

/// The `uav_trajectories` CSV's header.
pub fn csv_header() -> String {
    let mut cols = vec!["Duration".to_string()];
    for axis in ["x", "y", "z", "yaw"] {
        cols.extend((0..8).map(|k| format!("{axis}^{k}")));
    }
    cols.join(",")
}

/// One piece as a CSV row.
pub fn csv_row(piece: &Piece) -> String {
    let mut cols = vec![format!("{}", piece.duration)];
    for axis in &piece.coefficients {
        cols.extend(axis.iter().map(|c| format!("{c}")));
    }
    cols.join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(t: f64) -> State {
        // A quintic in each axis: reproduced exactly.
        let p = |k: f64| 0.3 * t.powi(5) - k * t.powi(3) + t;
        let v = |k: f64| 1.5 * t.powi(4) - 3.0 * k * t * t + 1.0;
        let a = |k: f64| 6.0 * t.powi(3) - 6.0 * k * t;
        (
            t,
            Vec3::new(p(1.0), p(2.0), p(0.5)),
            Vec3::new(v(1.0), v(2.0), v(0.5)),
            Vec3::new(a(1.0), a(2.0), a(0.5)),
        )
    }

    #[test]
    fn a_quintic_is_one_exact_piece() {
        let states: Vec<State> = (0..=100).map(|k| state(k as f64 * 0.01)).collect();
        let pieces = fit(&states, 1e-9);
        assert_eq!(pieces.len(), 1);
        assert!(max_error(&pieces, &states) < 1e-9);
    }

    #[test]
    fn a_wiggle_is_split_until_it_fits() {
        let w = |t: f64| {
            (
                t,
                Vec3::new((7.0 * t).sin(), 0.0, 1.0),
                Vec3::new(7.0 * (7.0 * t).cos(), 0.0, 0.0),
                Vec3::new(-49.0 * (7.0 * t).sin(), 0.0, 0.0),
            )
        };
        let states: Vec<State> = (0..=3000).map(|k| w(k as f64 * 0.001)).collect();
        let pieces = fit(&states, 1e-3);
        assert!(pieces.len() > 2);
        assert!(max_error(&pieces, &states) <= 1e-3);
        let total: f64 = pieces.iter().map(|p| p.duration).sum();
        assert!((total - 3.0).abs() < 1e-9);
        assert_eq!(csv_header().split(',').count(), 33);
        assert_eq!(csv_row(&pieces[0]).split(',').count(), 33);
    }
}
