//! Tests of the bucketed k-d tree: the baseline and dispatched leaf scans against brute
//! force, near ties below `f32` resolution, huge coordinates, and the running maxima.

use super::*;

thread_local! {
    /// Set, this thread's queries scan leaves with the code CPUs without AVX2 and FMA run
    /// (compiled for the baseline target, no fused multiply-adds), which the dispatcher
    /// never picks on the machines the tests run on.
    pub(super) static BASELINE_SCAN: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// The baseline leaf scan answers as the dispatched one and as brute force does, index
/// and squared distance, in the specialised dimensions and another, on FlyCrane-like
/// spreads and on a grid of exact ties.
#[test]
fn the_baseline_scan_agrees_with_brute_force() {
    use rand::{RngExt, SeedableRng};
    for dim in [18, 27, 5] {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(dim as u64 + 11);
        for grid in [false, true] {
            let mut random = |n: usize| -> Vec<f64> {
                (0..n)
                    .map(|_| {
                        if grid {
                            f64::from(rng.random_range(0..4u8)) * 0.5
                        } else {
                            rng.random_range(-3.0..3.0)
                        }
                    })
                    .collect()
            };
            let n = 2000;
            let points = random(dim * n);
            let mut tree = BucketKd::new(dim);
            for k in 0..n as u32 {
                tree.insert(&points, k);
            }
            for q in random(dim * 100).chunks(dim) {
                let brute = (0..n as u32)
                    .map(|i| (i, squared_distance(&points[dim * i as usize..][..dim], q)))
                    .fold((0, f64::INFINITY), |b, c| if c.1 < b.1 { c } else { b });
                let dispatched = tree.nearest(&points, q);
                BASELINE_SCAN.set(true);
                let baseline = tree.nearest(&points, q);
                BASELINE_SCAN.set(false);
                assert_eq!(dispatched, brute, "dim {dim}, grid {grid}");
                assert_eq!(baseline, brute, "dim {dim}, grid {grid}");
            }
        }
    }
}

/// Points that differ from the query below f32's resolution: the filter must never pass
/// over the exact nearest, however close the race.
#[test]
fn near_ties_below_f32_resolution_are_decided_in_f64() {
    let dim = 3;
    let base = [1000.0, -250.0, 12.5];
    let mut points = Vec::new();
    let mut tree = BucketKd::new(dim);
    for k in 0..200u32 {
        let eps = 1e-9 * f64::from(200 - k);
        points.extend([base[0] + eps, base[1] - eps, base[2] + eps]);
        tree.insert(&points, k);
    }
    let (i, d2) = tree.nearest(&points, &base);
    assert_eq!(i, 199);
    assert_eq!(d2, squared_distance(&points[199 * 3..200 * 3], &base));
}

/// The four running maxima give what one `f64::max` fold gives, NaNs and all lengths.
#[test]
fn max_abs_is_the_plain_fold() {
    use rand::{RngExt, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    for n in 0..12 {
        for _ in 0..50 {
            let x: Vec<f64> = (0..n)
                .map(|_| match rng.random_range(0..6u8) {
                    0 => f64::NAN,
                    1 => f64::NEG_INFINITY,
                    _ => rng.random_range(-5.0..5.0),
                })
                .collect();
            let m: f64 = rng.random_range(0.0..3.0);
            let plain = x.iter().fold(m, |m, v| m.max(v.abs()));
            assert_eq!(max_abs(m, &x).to_bits(), plain.to_bits(), "{x:?}");
        }
    }
}

#[test]
fn huge_coordinates_fall_back_to_f64() {
    let mut points = Vec::new();
    let mut tree = BucketKd::new(2);
    for k in 0..100u32 {
        points.extend([1e35 * f64::from(k), -1e35]);
        tree.insert(&points, k);
    }
    assert_eq!(tree.nearest(&points, &[3.1e36, -1e35]).0, 31);
}

/// Coordinates that fit `f32` but whose squared `f32` distances would overflow (here
/// about 1e50), and ones just inside the limit: both answered exactly.
#[test]
fn distances_too_large_for_f32_are_taken_in_f64() {
    use rand::{RngExt, SeedableRng};
    for scale in [1e25, 0.9 * f32_distance_limit(3)] {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let mut random = |n: usize| -> Vec<f64> {
            (0..n)
                .map(|_| scale * rng.random_range(-1.0..1.0))
                .collect()
        };
        let points = random(3 * 500);
        let mut tree = BucketKd::new(3);
        for k in 0..500 {
            tree.insert(&points, k);
        }
        for q in random(3 * 50).chunks(3) {
            let brute = (0..500u32)
                .map(|i| (i, squared_distance(&points[3 * i as usize..][..3], q)))
                .fold((0, f64::INFINITY), |b, c| if c.1 < b.1 { c } else { b });
            assert_eq!(tree.nearest(&points, q), brute, "scale {scale:e}");
        }
    }
}
