//! Each robot's yaw along its trajectory (`fly --yaw`, docs/usage.md §fly): fixed, or facing
//! along its horizontal motion. The cables hang from the robot's centre, so yaw changes
//! nothing of the crane's statics; it is the robots' heading alone, in the frame their files
//! are written in ([`super::frame`]).
//!
//! **Along the motion**: the heading of the horizontal velocity, `atan2(v_y, v_x)`, where the
//! robot moves horizontally faster than [`HOLD_SPEED`]; where slower (a hover, a stop, a
//! vertical ramp) the heading is held from the last faster sample (before the first, the
//! first's). The held heading is unwrapped (no jump of 2π) and smoothed by three passes of a
//! moving average [`SMOOTHING`] s wide (a quadratic B-spline kernel), which leaves it twice
//! continuously differentiable, as the polynomial pieces need (a reversal becomes a turn of
//! about 1.5 × [`SMOOTHING`] s). Its rate and acceleration are central differences of it.
//! It owns [`YawMode`] and the yaw tracks. No I/O.

use crate::model::Vec3;

/// Below this horizontal speed the heading along the motion is held, m/s.
pub const HOLD_SPEED: f64 = 0.05;
/// The width of each of the three moving averages smoothing the heading, s.
pub const SMOOTHING: f64 = 0.4;

/// How each robot's yaw is chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum YawMode {
    /// The same yaw all along, rad (in the robots' frame).
    Fixed(f64),
    /// Facing along the robot's horizontal motion.
    Along,
}

impl Default for YawMode {
    fn default() -> Self {
        Self::Fixed(0.0)
    }
}

impl YawMode {
    /// Its name on the command line: `fixed:DEG` or `along`.
    pub fn name(&self) -> String {
        match self {
            Self::Fixed(y) => format!("fixed:{}", y.to_degrees()),
            Self::Along => "along".into(),
        }
    }

    /// Whether the yaw stays the same all along.
    pub fn is_constant(&self) -> bool {
        matches!(self, Self::Fixed(_))
    }
}

/// The yaw (rad), its rate (rad/s) and its acceleration (rad/s²) at each of `times` (in
/// order, about evenly spaced) for a robot moving with `velocities` there.
pub fn track(mode: YawMode, times: &[f64], velocities: &[Vec3]) -> Vec<[f64; 3]> {
    let n = times.len().min(velocities.len());
    let yaw = match mode {
        YawMode::Fixed(y) => return vec![[y, 0.0, 0.0]; n],
        YawMode::Along => along(times, velocities),
    };
    if n < 3 {
        return yaw.iter().map(|&y| [y, 0.0, 0.0]).collect();
    }
    (0..n)
        .map(|i| {
            // The parabola through the samples around `i` (at the ends, the three nearest).
            let m = i.clamp(1, n - 2);
            let (a, b) = (m - 1, m + 1);
            let (h0, h1) = (times[m] - times[a], times[b] - times[m]);
            let (d0, d1) = ((yaw[m] - yaw[a]) / h0, (yaw[b] - yaw[m]) / h1);
            let second = 2.0 * (d1 - d0) / (h0 + h1);
            // The rate at `i` from the parabola through a, m, b.
            let rate = d0 + second * (times[i] - times[a] - 0.5 * h0);
            [yaw[i], rate, second]
        })
        .collect()
}

/// The smoothed heading along the motion at each sample, rad.
fn along(times: &[f64], velocities: &[Vec3]) -> Vec<f64> {
    let n = times.len().min(velocities.len());
    let fast = |v: &Vec3| v.x.hypot(v.y) >= HOLD_SPEED;
    let Some(first) = velocities[..n].iter().find(|v| fast(v)) else {
        return vec![0.0; n];
    };
    let mut held = first.y.atan2(first.x);
    let mut raw = Vec::with_capacity(n);
    for v in &velocities[..n] {
        if fast(v) {
            let h = v.y.atan2(v.x);
            held += crate::model::tilt_torsion::wrap_angle(h - held);
        }
        raw.push(held);
    }
    let dt = if n > 1 {
        (times[n - 1] - times[0]) / (n - 1) as f64
    } else {
        1.0
    };
    let half = ((0.5 * SMOOTHING / dt.max(1e-9)).round() as usize).max(1);
    let mut out = raw;
    for _ in 0..3 {
        out = moving_average(&out, half);
    }
    out
}

/// The mean over `2 half + 1` samples around each (the ends held beyond the signal).
fn moving_average(v: &[f64], half: usize) -> Vec<f64> {
    let n = v.len();
    if n == 0 {
        return Vec::new();
    }
    let at = |i: isize| v[i.clamp(0, n as isize - 1) as usize];
    let width = (2 * half + 1) as f64;
    let h = half as isize;
    let mut sum: f64 = (-h..=h).map(at).sum();
    let mut out = Vec::with_capacity(n);
    for i in 0..n as isize {
        out.push(sum / width);
        sum += at(i + h + 1) - at(i - h);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn times(n: usize) -> Vec<f64> {
        (0..n).map(|k| k as f64 * 1e-3).collect()
    }

    #[test]
    fn fixed_is_constant() {
        let t = times(10);
        let v = vec![Vec3::new(1.0, 1.0, 0.0); 10];
        let y = track(YawMode::Fixed(0.5), &t, &v);
        assert!(y.iter().all(|y| *y == [0.5, 0.0, 0.0]));
        assert_eq!(YawMode::Fixed(PI).name(), "fixed:180");
    }

    #[test]
    fn along_faces_the_horizontal_motion_and_holds_it_when_slow() {
        // North-east for 2 s, then a hover of 2 s, then straight up (slow horizontally).
        let n = 6000;
        let t = times(n);
        let v: Vec<Vec3> = t
            .iter()
            .map(|&t| match t {
                t if t < 2.0 => Vec3::new(0.5, 0.5, 0.0),
                t if t < 4.0 => Vec3::zeros(),
                _ => Vec3::new(0.0, 0.01, 0.3),
            })
            .collect();
        let y = track(YawMode::Along, &t, &v);
        let quarter = std::f64::consts::FRAC_PI_4;
        assert!((y[500][0] - quarter).abs() < 1e-9, "{:?}", y[500]);
        // Held through the hover and the climb.
        assert!((y[3000][0] - quarter).abs() < 1e-9);
        assert!((y[n - 1][0] - quarter).abs() < 1e-9);
        assert!(y.iter().all(|y| y[1].abs() < 1e-9));
    }

    #[test]
    fn a_turn_is_smooth_and_unwrapped() {
        // East, then turning through north to west and on to south-west: no 2π jump.
        let n = 8000;
        let t = times(n);
        let heading = |t: f64| {
            if t < 2.0 {
                0.0
            } else {
                (t - 2.0).min(4.0) * 0.3 * PI
            }
        };
        let v: Vec<Vec3> = t
            .iter()
            .map(|&t| Vec3::new(heading(t).cos(), heading(t).sin(), 0.0))
            .collect();
        let y = track(YawMode::Along, &t, &v);
        assert!(y[500][0].abs() < 1e-9);
        assert!((y[n - 1][0] - 1.2 * PI).abs() < 1e-6, "{}", y[n - 1][0]);
        assert!(y.windows(2).all(|w| (w[1][0] - w[0][0]).abs() < 1e-3));
        // Rate and acceleration are bounded and continuous.
        let max_rate = y.iter().map(|y| y[1].abs()).fold(0.0, f64::max);
        assert!(
            max_rate < 0.3 * PI * 1.01 && max_rate > 0.3 * PI * 0.9,
            "{max_rate}"
        );
        assert!(y.windows(2).all(|w| (w[1][1] - w[0][1]).abs() < 0.01));
        let middle = y[4000];
        assert!((middle[1] - 0.3 * PI).abs() < 1e-6, "{middle:?}");
    }

    #[test]
    fn a_reversal_turns_through_a_half_turn_smoothly() {
        let n = 6000;
        let t = times(n);
        let v: Vec<Vec3> = t
            .iter()
            .map(|&t| Vec3::new((t - 3.0) * 0.5, 0.0, 0.0))
            .collect();
        let y = track(YawMode::Along, &t, &v);
        assert!((y[0][0] - PI).abs() < 1e-9);
        let turn = (y[n - 1][0] - y[0][0]).abs();
        assert!((turn - PI).abs() < 1e-9, "{turn}");
        let max_rate = y.iter().map(|y| y[1].abs()).fold(0.0, f64::max);
        assert!(max_rate < PI / (0.75 * SMOOTHING), "{max_rate}");
        assert!(max_rate > FRAC_PI_2 / SMOOTHING, "{max_rate}");
    }
}
