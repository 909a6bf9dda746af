//! Time-optimal path parameterisation by reachability analysis (TOPP-RA, Pham and Pham,
//! IEEE T-RO 2018), for constraints that are convex in `(u, x) = (s̈, ṡ²)` at each grid
//! point; it knows nothing of FlyCranes.
//!
//! On a grid `s_0 < … < s_N`, `x` is piecewise linear in `s` (`x_{i+1} = x_i + 2 Δ_i u_i`,
//! `u` constant between grid points). The backward pass computes each grid point's
//! controllable set `K_i = [0, x̄_i]`: the squared speeds from which some admissible `u`
//! reaches `K_{i+1}`, with `K_N = {0}` (at rest at the end). The forward pass starts at rest
//! and takes the largest admissible `u` that stays controllable: the profile then lies on
//! the boundary of what is reachable or of what is controllable at every grid point, which is
//! time-optimal for the discretised constraints. Where the constraints are convex, each
//! `K_i` is an interval, found by bisection on `x` (the admissible `u` for one `x` is an
//! interval, given by [`PointConstraints::accelerations`]). Each interval's acceleration is
//! held to the constraints at both of its ends (TOPP-RA's first-order interpolation): with
//! `u` constant between them, the end it arrives at must admit it too.

/// One grid point's constraints.
pub trait PointConstraints {
    /// The path accelerations `u` admissible at squared speed `x` (`None`: no `u` is).
    fn accelerations(&self, x: f64) -> Option<(f64, f64)>;
    /// The `u` with which the grid point before this one, `delta` away, at squared speed
    /// `x`, arrives here admissibly: this point's constraints at `(u, x + 2 delta u)`.
    fn arriving(&self, x: f64, delta: f64) -> Option<(f64, f64)>;
    /// A squared speed above which nothing is admissible (a speed limit), finite.
    fn x_cap(&self) -> f64;
}

/// A parameterisation: at each grid point `s_i`, the squared speed `x_i` and the time `t_i`;
/// between `s_i` and `s_{i+1}`, the constant path acceleration `u_i`.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    /// The grid, `s_0 = 0` to `s_N`.
    pub s: Vec<f64>,
    /// `ṡ²` at each grid point.
    pub x: Vec<f64>,
    /// `s̈` on each interval (one fewer than grid points).
    pub u: Vec<f64>,
    /// The time at each grid point, s.
    pub t: Vec<f64>,
    /// `x̄_i`, the top of each grid point's controllable set.
    pub controllable: Vec<f64>,
}

impl Profile {
    /// The schedule's duration, s.
    pub fn duration(&self) -> f64 {
        self.t[self.t.len() - 1]
    }

    /// `(s, ṡ, s̈)` at time `t` (clamped to the schedule).
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let t = t.clamp(0.0, self.duration());
        let i = self
            .t
            .partition_point(|&ti| ti <= t)
            .clamp(1, self.t.len() - 1)
            - 1;
        let tau = t - self.t[i];
        let (v0, u) = (self.x[i].max(0.0).sqrt(), self.u[i]);
        let s = (self.s[i] + v0 * tau + 0.5 * u * tau * tau).clamp(self.s[i], self.s[i + 1]);
        (s, (v0 + u * tau).max(0.0), u)
    }
}

/// Why a path has no parameterisation.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ToppError {
    /// Fewer than two grid points.
    #[error("a parameterisation needs at least two grid points")]
    TooShort,
    /// A grid point where even rest is not admissible.
    #[error("at s = {s:.4}, not even rest is admissible")]
    NotAtRest {
        /// The grid point's `s`.
        s: f64,
    },
}

/// Bisection steps on `x`: 2⁻⁶⁰ of the search range.
const BISECTIONS: usize = 60;

/// The admissible `u` from grid point `c` at squared speed `x` into `[lo, hi]` at the next
/// point `d`, `delta` away, admissible at both.
fn into_next<C: PointConstraints>(
    (c, d): (&C, &C),
    x: f64,
    delta: f64,
    (lo, hi): (f64, f64),
) -> Option<(f64, f64)> {
    let (a, b) = c.accelerations(x)?;
    let (e, f) = d.arriving(x, delta)?;
    let (a, b) = (
        a.max(e).max((lo - x) / (2.0 * delta)),
        b.min(f).min((hi - x) / (2.0 * delta)),
    );
    (a <= b).then_some((a, b))
}

/// The time-optimal profile over `grid` with `points[i]` the constraints at `grid[i]`,
/// starting and ending at rest, no squared speed above `cap`.
pub fn parameterise<C: PointConstraints>(
    grid: &[f64],
    points: &[C],
    cap: f64,
) -> Result<Profile, ToppError> {
    let n = grid.len();
    if n < 2 || points.len() != n {
        return Err(ToppError::TooShort);
    }
    // Backward: the controllable sets.
    let mut top = vec![0.0; n];
    for i in (0..n - 1).rev() {
        let delta = grid[i + 1] - grid[i];
        let next = (0.0, top[i + 1]);
        let pair = (&points[i], &points[i + 1]);
        let ok = |x: f64| into_next(pair, x, delta, next).is_some();
        if !ok(0.0) {
            return Err(ToppError::NotAtRest { s: grid[i] });
        }
        let high = points[i].x_cap().min(cap);
        top[i] = if ok(high) {
            high
        } else {
            let (mut good, mut bad) = (0.0, high);
            for _ in 0..BISECTIONS {
                let mid = 0.5 * (good + bad);
                if ok(mid) { good = mid } else { bad = mid }
            }
            good
        };
    }
    // Forward: the largest admissible acceleration that stays controllable.
    let mut x = vec![0.0; n];
    let mut u = vec![0.0; n - 1];
    for i in 0..n - 1 {
        let delta = grid[i + 1] - grid[i];
        let next = (0.0, top[i + 1]);
        let pair = (&points[i], &points[i + 1]);
        let (_, best) = into_next(pair, x[i], delta, next)
            // Only rounding can leave x_i outside K_i; rest is then still admissible.
            .or_else(|| into_next(pair, 0.0, delta, next))
            .unwrap_or((0.0, 0.0));
        x[i + 1] = (x[i] + 2.0 * delta * best).clamp(0.0, top[i + 1]);
        u[i] = (x[i + 1] - x[i]) / (2.0 * delta);
    }
    let mut t = vec![0.0; n];
    for i in 0..n - 1 {
        let speeds = x[i].sqrt() + x[i + 1].sqrt();
        let dt = if speeds > 0.0 {
            2.0 * (grid[i + 1] - grid[i]) / speeds
        } else {
            f64::INFINITY
        };
        t[i + 1] = t[i] + dt;
    }
    Ok(Profile {
        s: grid.to_vec(),
        x,
        u,
        t,
        controllable: top,
    })
}

/// The largest squared speed at which grid point `c` admits `u = 0` (cruising), at most `cap`.
pub fn cruise_cap(c: &impl PointConstraints, cap: f64) -> f64 {
    let ok = |x: f64| {
        c.accelerations(x)
            .is_some_and(|(a, b)| a <= 0.0 && 0.0 <= b)
    };
    let high = c.x_cap().min(cap);
    if ok(high) {
        return high;
    }
    let (mut good, mut bad) = (0.0, high);
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (good + bad);
        if ok(mid) { good = mid } else { bad = mid }
    }
    good
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `|u| ≤ a`, `x ≤ v²`: a double integrator.
    struct Box2 {
        a: f64,
        v: f64,
    }

    impl PointConstraints for Box2 {
        fn accelerations(&self, x: f64) -> Option<(f64, f64)> {
            (x <= self.v * self.v + 1e-12).then_some((-self.a, self.a))
        }
        fn arriving(&self, x: f64, delta: f64) -> Option<(f64, f64)> {
            let (a, b) = self.accelerations(0.0)?;
            let top = (self.v * self.v - x) / (2.0 * delta);
            (a <= b.min(top)).then_some((a, b.min(top)))
        }
        fn x_cap(&self) -> f64 {
            self.v * self.v
        }
    }

    fn grid(length: f64, n: usize) -> Vec<f64> {
        (0..=n).map(|k| length * k as f64 / n as f64).collect()
    }

    #[test]
    fn a_double_integrator_gets_its_bang_bang_time() {
        // |s̈| ≤ 1 over 4 m with no speed limit: accelerate 2 m, brake 2 m, T = 2·2 = 4 s.
        let g = grid(4.0, 400);
        let pts: Vec<Box2> = g.iter().map(|_| Box2 { a: 1.0, v: 100.0 }).collect();
        let p = parameterise(&g, &pts, f64::INFINITY).unwrap();
        assert!((p.duration() - 4.0).abs() < 0.02, "{}", p.duration());
        // With a speed limit of 1 m/s: 1 s up, 2 m cruise, 1 s down = 4 s... plus 1 s: 5 s.
        let pts: Vec<Box2> = g.iter().map(|_| Box2 { a: 1.0, v: 1.0 }).collect();
        let p = parameterise(&g, &pts, f64::INFINITY).unwrap();
        assert!((p.duration() - 5.0).abs() < 0.02, "{}", p.duration());
        assert_eq!(p.x[0], 0.0);
        assert!(p.x[p.x.len() - 1] < 1e-9);
        assert!(p.u.iter().all(|u| u.abs() <= 1.0 + 1e-9));
    }

    #[test]
    fn the_profile_samples_back_its_own_grid() {
        let g = grid(4.0, 40);
        let pts: Vec<Box2> = g.iter().map(|_| Box2 { a: 1.0, v: 1.0 }).collect();
        let p = parameterise(&g, &pts, f64::INFINITY).unwrap();
        for i in [1, 10, 20, 39] {
            let (s, v, _) = p.at(p.t[i]);
            assert!((s - g[i]).abs() < 1e-9 && (v - p.x[i].sqrt()).abs() < 1e-9);
        }
        assert_eq!(cruise_cap(&pts[3], f64::INFINITY), 1.0);
    }

    #[test]
    fn rest_that_is_not_admissible_is_named() {
        struct Never;
        impl PointConstraints for Never {
            fn accelerations(&self, _: f64) -> Option<(f64, f64)> {
                None
            }
            fn arriving(&self, _: f64, _: f64) -> Option<(f64, f64)> {
                None
            }
            fn x_cap(&self) -> f64 {
                1.0
            }
        }
        let g = grid(1.0, 2);
        let err = parameterise(&g, &[Never, Never, Never], 1.0).unwrap_err();
        assert!(matches!(err, ToppError::NotAtRest { .. }));
    }
}
