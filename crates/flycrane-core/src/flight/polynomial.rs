//! Each robot's trajectory as piecewise polynomials, in the form Crazyflie's high-level
//! commander uploads (the `uav_trajectories` CSV: each piece its duration, then eight
//! coefficients, lowest power first, of x, y, z and yaw in the piece's own time). Yaw is
//! fitted as the positions are, to within [`YAW_TOLERANCE`].
//!
//! Each piece is a 7th-degree polynomial that matches the trajectory's position, velocity and
//! acceleration at both of its ends, so that the pieces join twice differentiably; its two
//! remaining coefficients (a multiple of `τ³(T−τ)³` times a line, which leaves the ends alone)
//! are fitted to the samples inside it by least squares. The pieces are made as long as the
//! tolerance allows: from each piece's start the farthest end (up to [`MAX_PIECE`]) whose
//! polynomial stays within the tolerance of every sample inside it, found by doubling and
//! bisection; a piece never shorter than [`MIN_PIECE`] (unless the trajectory is).

use crate::model::Vec3;

/// The longest piece, s (well inside the compressed format's 65.5 s, and short enough that
/// a Crazyflie evaluating the coefficients in single precision loses nothing that counts).
pub const MAX_PIECE: f64 = 10.0;
/// The shortest piece the fit makes (where the trajectory is longer), s.
pub const MIN_PIECE: f64 = 0.02;

/// One piece: its duration and the coefficients of x, y, z and yaw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// Duration, s.
    pub duration: f64,
    /// `[x, y, z, yaw]`, each `c_0 … c_7` of `c_0 + c_1 τ + … + c_7 τ⁷`.
    pub coefficients: [[f64; 8]; 4],
}

/// How far a piece's yaw may stray from the robot's yaw track, rad (1°).
pub const YAW_TOLERANCE: f64 = 0.017_453_292_519_943_295;
/// How far the fit lets it stray: [`YAW_TOLERANCE`] less the compressed format's rounding to
/// tenths of a degree, so that stored either way the yaw keeps within the tolerance.
pub const YAW_FIT: f64 = YAW_TOLERANCE - super::compressed::YAW_ROUNDING;

/// A robot's trajectory at one instant: time, position, velocity, acceleration, and its yaw
/// with the yaw's rate and acceleration (rad, rad/s, rad/s²; [`super::yaw`]).
pub type State = (f64, Vec3, Vec3, Vec3, [f64; 3]);

impl Piece {
    /// The quintic from `a` to `b` in x, y, z and yaw: the ends' value, rate and
    /// acceleration, the two top coefficients 0.
    fn between(a: &State, b: &State) -> Self {
        let t = b.0 - a.0;
        let mut coefficients = [[0.0; 8]; 4];
        let axis = |s: &State, d: usize| {
            if d < 3 {
                (s.1[d], s.2[d], s.3[d])
            } else {
                (s.4[0], s.4[1], s.4[2])
            }
        };
        for (d, c) in coefficients.iter_mut().enumerate() {
            let (p0, v0, a0) = axis(a, d);
            let (p1, v1, a1) = axis(b, d);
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

    /// The 7th-degree piece through `states` (its first and last the ends): the quintic
    /// between the ends plus `(α + β (2u − 1)) u³ (1 − u)³` in each axis, `u = τ / T`, with
    /// `α`, `β` the least-squares fit to the samples inside.
    fn fitted(states: &[State]) -> Self {
        let (a, b) = (&states[0], &states[states.len() - 1]);
        let mut piece = Self::between(a, b);
        let t = piece.duration;
        // φ0 = τ³(T − τ)³ / T⁶ and φ1 = (2τ/T − 1) φ0, in powers of τ.
        let mut phi0 = [0.0; 8];
        phi0[3] = 1.0 / t.powi(3);
        phi0[4] = -3.0 / t.powi(4);
        phi0[5] = 3.0 / t.powi(5);
        phi0[6] = -1.0 / t.powi(6);
        let mut phi1 = [0.0; 8];
        for k in 0..7 {
            phi1[k + 1] += 2.0 * phi0[k] / t;
            phi1[k] -= phi0[k];
        }
        let inner = &states[1..states.len() - 1];
        let mut m = [[0.0; 2]; 2];
        let mut rhs = [[0.0; 2]; 4];
        for s in inner {
            let tau = s.0 - a.0;
            let u = tau / t;
            let f0 = (u * (1.0 - u)).powi(3);
            let f1 = (2.0 * u - 1.0) * f0;
            m[0][0] += f0 * f0;
            m[0][1] += f0 * f1;
            m[1][1] += f1 * f1;
            let q = piece.position(tau);
            let yaw = piece.yaw(tau);
            for (d, r) in rhs.iter_mut().enumerate() {
                let residual = if d < 3 { s.1[d] - q[d] } else { s.4[0] - yaw };
                r[0] += f0 * residual;
                r[1] += f1 * residual;
            }
        }
        let det = m[0][0] * m[1][1] - m[0][1] * m[0][1];
        let regular = det > 1e-12 * (m[0][0] * m[1][1]).max(f64::MIN_POSITIVE);
        if !regular {
            return piece;
        }
        for (c, r) in piece.coefficients.iter_mut().zip(rhs) {
            let alpha = (m[1][1] * r[0] - m[0][1] * r[1]) / det;
            let beta = (m[0][0] * r[1] - m[0][1] * r[0]) / det;
            for k in 0..8 {
                c[k] += alpha * phi0[k] + beta * phi1[k];
            }
        }
        piece
    }

    /// The position, velocity and acceleration at `tau` s into the piece.
    pub fn state(&self, tau: f64) -> [Vec3; 3] {
        let mut out = [Vec3::zeros(); 3];
        for (d, c) in self.coefficients.iter().take(3).enumerate() {
            for (order, o) in out.iter_mut().enumerate() {
                // The `order`-th derivative's coefficients, by Horner's rule.
                o[d] = (order..8).rev().fold(0.0, |acc, k| {
                    let falling: f64 = (0..order).map(|j| (k - j) as f64).product();
                    acc * tau + falling * c[k]
                });
            }
        }
        out
    }

    /// The yaw at `tau` s into the piece, rad.
    pub fn yaw(&self, tau: f64) -> f64 {
        self.coefficients[3]
            .iter()
            .rev()
            .fold(0.0, |acc, &k| acc * tau + k)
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
/// (and [`YAW_FIT`] in yaw) of the samples inside it where [`MIN_PIECE`] allows, each as long as that allows.
pub fn fit(states: &[State], tolerance: f64) -> Vec<Piece> {
    fit_prefix(states, tolerance, usize::MAX).0
}

/// At most `limit` pieces from the start of `states` (as [`fit`] makes them): the pieces and
/// the index of the sample where the last one ends (the last sample where they cover all).
pub fn fit_prefix(states: &[State], tolerance: f64, limit: usize) -> (Vec<Piece>, usize) {
    let mut out = Vec::new();
    let mut a = 0;
    while a + 1 < states.len() && out.len() < limit {
        let (piece, b) = longest(states, a, tolerance);
        out.push(piece);
        a = b;
    }
    (out, a)
}

/// The longest piece from sample `a` within `tolerance` (at least [`MIN_PIECE`], at most
/// [`MAX_PIECE`]; no tail shorter than [`MIN_PIECE`] left after it) and the sample it ends at.
fn longest(states: &[State], a: usize, tolerance: f64) -> (Piece, usize) {
    let last = states.len() - 1;
    let t0 = states[a].0;
    let first_at = |d: f64| (a + states[a..].partition_point(|s| s.0 - t0 < d)).min(last);
    let shortest = first_at(MIN_PIECE).max(a + 1);
    let farthest = (a + states[a..].partition_point(|s| s.0 - t0 <= MAX_PIECE) - 1).max(shortest);
    let within = |b: usize| {
        let piece = Piece::fitted(&states[a..=b]);
        let (off, yaw_off) = deviation(&piece, &states[a..=b]);
        (off <= tolerance && yaw_off <= YAW_FIT).then_some(piece)
    };
    let Some(piece) = within(shortest) else {
        return (Piece::fitted(&states[a..=shortest]), shortest);
    };
    let mut best = (piece, shortest);
    // Doubling, then bisection between the last end that fits and the first that does not.
    let (mut lo, mut hi) = (shortest, None);
    let mut step = (shortest - a).max(1);
    while lo < farthest {
        let b = (lo + step).min(farthest);
        match within(b) {
            Some(piece) => {
                best = (piece, b);
                lo = b;
                step *= 2;
            }
            None => {
                hi = Some(b);
                break;
            }
        }
    }
    if let Some(mut hi) = hi {
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            match within(mid) {
                Some(piece) => {
                    best = (piece, mid);
                    lo = mid;
                }
                None => hi = mid,
            }
        }
    }
    let b = best.1;
    if b < last && states[last].0 - states[b].0 < MIN_PIECE {
        // A sliver would be left: take it in, or leave a piece of MIN_PIECE.
        if let Some(piece) = within(last) {
            return (piece, last);
        }
        let t_end = states[last].0 - MIN_PIECE;
        let b = (a + states[a..].partition_point(|s| s.0 <= t_end)).saturating_sub(1);
        if b > a {
            return (Piece::fitted(&states[a..=b]), b);
        }
    }
    best
}

/// The farthest `piece` strays from `states` (its first at the piece's start): in position,
/// m, and in yaw, rad.
fn deviation(piece: &Piece, states: &[State]) -> (f64, f64) {
    let t0 = states[0].0;
    states.iter().fold((0.0, 0.0), |(p, y), s| {
        let tau = s.0 - t0;
        (
            p.max((piece.position(tau) - s.1).norm()),
            y.max((piece.yaw(tau) - s.4[0]).abs()),
        )
    })
}

/// The farthest `pieces` (played one after the other from `states[0]`'s time) stray from
/// `states`, m.
pub fn max_error(pieces: &[Piece], states: &[State]) -> f64 {
    max_errors(pieces, states).0
}

/// The farthest `pieces` (played one after the other from `states[0]`'s time) stray from
/// `states` in position, m, and in yaw, rad.
pub fn max_errors(pieces: &[Piece], states: &[State]) -> (f64, f64) {
    let Some(first) = states.first() else {
        return (0.0, 0.0);
    };
    if pieces.is_empty() {
        return (0.0, 0.0);
    }
    let mut starts = Vec::with_capacity(pieces.len());
    let mut t = first.0;
    for p in pieces {
        starts.push(t);
        t += p.duration;
    }
    states.iter().fold((0.0, 0.0), |(e, y), s| {
        let k = starts
            .partition_point(|&t0| t0 <= s.0)
            .clamp(1, pieces.len())
            - 1;
        let tau = s.0 - starts[k];
        (
            e.max((pieces[k].position(tau) - s.1).norm()),
            y.max((pieces[k].yaw(tau) - s.4[0]).abs()),
        )
    })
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
            [0.2 * t * t, 0.4 * t, 0.4],
        )
    }

    #[test]
    fn a_quintic_is_one_exact_piece() {
        let states: Vec<State> = (0..=100).map(|k| state(k as f64 * 0.01)).collect();
        let pieces = fit(&states, 1e-9);
        assert_eq!(pieces.len(), 1);
        assert!(max_error(&pieces, &states) < 1e-9);
        // The yaw too: a quadratic, reproduced.
        assert!(max_errors(&pieces, &states).1 < 1e-9);
    }

    #[test]
    fn a_wiggle_is_split_until_it_fits() {
        let w = |t: f64| {
            (
                t,
                Vec3::new((7.0 * t).sin(), 0.0, 1.0),
                Vec3::new(7.0 * (7.0 * t).cos(), 0.0, 0.0),
                Vec3::new(-49.0 * (7.0 * t).sin(), 0.0, 0.0),
                [
                    (3.0 * t).sin(),
                    3.0 * (3.0 * t).cos(),
                    -9.0 * (3.0 * t).sin(),
                ],
            )
        };
        let states: Vec<State> = (0..=3000).map(|k| w(k as f64 * 0.001)).collect();
        let pieces = fit(&states, 1e-3);
        assert!(pieces.len() > 2);
        assert!(max_error(&pieces, &states) <= 1e-3);
        assert!(max_errors(&pieces, &states).1 <= YAW_TOLERANCE);
        let total: f64 = pieces.iter().map(|p| p.duration).sum();
        assert!((total - 3.0).abs() < 1e-9);
        assert_eq!(csv_header().split(',').count(), 33);
        assert_eq!(csv_row(&pieces[0]).split(',').count(), 33);
    }
}
