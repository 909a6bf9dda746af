//! A fixed amount of planner work, for counting instructions rather than timing them (timings
//! on a shared machine vary by ±20% run to run; instruction counts do not vary at all):
//! grows the T-RRT bench tree of `benches/planner.rs` to 10,000 nodes (δ 0.3 m, or the step
//! given as the first argument) and runs 3,000 more expansions in [`expansions`]. Under
//! Valgrind,
//!
//! ```text
//! cargo bench --bench expansion_instructions --no-run
//! valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*expansions*' \
//!     target/release/deps/expansion_instructions-* 0.3
//! ```
//!
//! prints the instructions those 3,000 expansions took ("Collected"). With `nearest 18` (or
//! `nearest 2`) it runs instead 3,000 nearest-neighbour queries in [`queries`], on 10,000
//! random FlyCrane embeddings (or points of a 10 m square), the other thing a leaf size is
//! chosen by:
//!
//! ```text
//! valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*queries*' \
//!     target/release/deps/expansion_instructions-* nearest 18
//! ```

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test or a benchmark: a failure should stop it, naming what failed"
)]

#[path = "support/free_flycrane.rs"]
mod free_flycrane;

use flycrane::planner::nearest::{NearestIndex, NearestStrategy};
use flycrane::planner::{Params, Space, TreePlanner};
use rand::{RngExt, SeedableRng};
use std::hint::black_box;
use std::time::Instant;

/// Runs `n` expansions of `planner`.
#[inline(never)]
fn expansions<S: Space>(planner: &mut TreePlanner<S>, n: usize) {
    for _ in 0..n {
        black_box(planner.step());
    }
}

/// Answers `queries` in `index`.
#[inline(never)]
fn queries(index: &NearestIndex, queries: &[Vec<f64>]) {
    for q in queries {
        black_box(index.nearest(q));
    }
}

/// 3,000 nearest-neighbour queries among 10,000 points in R^`dim` (18: FlyCrane embeddings,
/// 2: a 10 m square).
fn nearest(dim: usize) {
    let (points, qs) = if dim == 18 {
        let (_, points, _) = free_flycrane::flycrane_points(13_000);
        let (points, qs) = points.split_at(10_000);
        (points.to_vec(), qs.to_vec())
    } else {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        let mut p = || vec![rng.random_range(0.0..10.0), rng.random_range(0.0..10.0)];
        (
            (0..10_000).map(|_| p()).collect(),
            (0..3_000).map(|_| p()).collect(),
        )
    };
    let mut index = NearestIndex::new(dim, NearestStrategy::Buckets);
    for p in &points {
        index.push(p);
    }
    let t = Instant::now();
    queries(&index, &qs);
    println!(
        "3,000 nearest-neighbour queries among 10,000 points in R^{dim}: {:.2} µs each",
        t.elapsed().as_secs_f64() / 3_000.0 * 1e6
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(k) = args.iter().position(|a| a == "nearest") {
        let dim = args.get(k + 1).and_then(|a| a.parse().ok()).unwrap_or(18);
        return nearest(dim);
    }
    // `cargo bench` passes `--bench`; a number is the step.
    let step = std::env::args()
        .skip(1)
        .find_map(|a| a.parse::<f64>().ok())
        .unwrap_or(0.3);
    let space = std::sync::Arc::new(free_flycrane::FreeFlyCrane::new());
    let params = Params {
        bidirectional: false,
        step,
        goal_bias: 0.0,
        ..Params::default()
    };
    let mut planner =
        free_flycrane::grown(&space, (flycrane::planner::Algorithm::Trrt, params), false);
    let t = Instant::now();
    expansions(&mut planner, 3_000);
    println!(
        "3,000 T-RRT expansions at 10,000 nodes, δ {step} m: {:.2} µs each ({} nodes after)",
        t.elapsed().as_secs_f64() / 3_000.0 * 1e6,
        planner.nodes()
    );
}
