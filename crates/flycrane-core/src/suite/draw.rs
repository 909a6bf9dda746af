//! The random draws the generators share, from one [`ChaCha8Rng`] per problem: uniform
//! numbers (made from the generator's raw 64-bit output, so a problem depends on the ChaCha8
//! stream alone, not on a `rand` version's sampling), numbers rounded to what a file holds,
//! the size's interpolation between a family's loosest and tightest value, and points kept
//! apart (a Poisson-disc draw).

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// A uniform number in `[0, 1)`.
pub fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A uniform number in `[lo, hi)` (`lo` where they are equal).
pub fn uniform(rng: &mut ChaCha8Rng, [lo, hi]: [f64; 2]) -> f64 {
    lo + (hi - lo) * unit(rng)
}

/// A uniform whole number in `0..n` (`n` ≥ 1).
#[cfg(test)]
fn index(rng: &mut ChaCha8Rng, n: usize) -> usize {
    ((unit(rng) * n as f64) as usize).min(n.saturating_sub(1))
}

/// True with probability `p`.
pub fn chance(rng: &mut ChaCha8Rng, p: f64) -> bool {
    unit(rng) < p
}

/// `-1` or `1`, evenly.
pub fn sign(rng: &mut ChaCha8Rng) -> f64 {
    if chance(rng, 0.5) { -1.0 } else { 1.0 }
}

/// The value at `size` (0 loosest, 1 tightest) between a family's `[loosest, tightest]`.
pub fn at_size([loosest, tightest]: [f64; 2], size: f64) -> f64 {
    loosest + (tightest - loosest) * size
}

/// `v` rounded to `decimals` decimal places.
pub fn round(v: f64, decimals: i32) -> f64 {
    let k = 10f64.powi(decimals);
    let r = (v * k).round() / k;
    if r == 0.0 { 0.0 } else { r }
}

/// Metres as files hold them: to the millimetre.
pub fn mm(v: f64) -> f64 {
    round(v, 3)
}

/// Each of `v` to the millimetre.
pub fn mm3(v: [f64; 3]) -> [f64; 3] {
    v.map(mm)
}

/// Degrees as files hold them: to a tenth of a degree (which never looks like radians to the
/// loader: no such value lies within 0.002 of a multiple of π/12).
pub fn deg(v: f64) -> f64 {
    round(v, 1)
}

/// Up to `count` points in the rectangle `[x, y]`, each at least `gap` from the others, from
/// `tries` uniform draws: a Poisson-disc sample.
pub fn spread_points(
    rng: &mut ChaCha8Rng,
    [x, y]: [[f64; 2]; 2],
    gap: f64,
    count: usize,
    tries: usize,
) -> Vec<[f64; 2]> {
    let mut points: Vec<[f64; 2]> = Vec::new();
    for _ in 0..tries {
        if points.len() >= count {
            break;
        }
        let p = [uniform(rng, x), uniform(rng, y)];
        if points.iter().all(|q| distance(p, *q) >= gap) {
            points.push(p);
        }
    }
    points
}

/// The Euclidean distance between two points of the plane.
pub fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn draws_stay_in_their_ranges_and_repeat_per_seed() {
        let mut a = ChaCha8Rng::seed_from_u64(3);
        let mut b = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..1000 {
            let v = uniform(&mut a, [2.0, 3.0]);
            assert!((2.0..3.0).contains(&v));
            assert_eq!(v, uniform(&mut b, [2.0, 3.0]));
            assert!(index(&mut a, 4) < 4);
            let _ = index(&mut b, 4);
        }
    }

    #[test]
    fn spread_points_keep_their_gap() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let p = spread_points(&mut rng, [[0.0, 10.0], [0.0, 4.0]], 2.0, 100, 500);
        assert!(p.len() > 4);
        for (i, a) in p.iter().enumerate() {
            for b in &p[i + 1..] {
                assert!(distance(*a, *b) >= 2.0);
            }
        }
    }

    #[test]
    fn rounding_and_sizes() {
        assert_eq!(mm(1.23456), 1.235);
        assert_eq!(deg(-0.04), 0.0);
        assert_eq!(at_size([3.0, 2.0], 0.5), 2.5);
    }
}
