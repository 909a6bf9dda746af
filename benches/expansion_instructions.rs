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
//! prints the instructions those 3,000 expansions took ("Collected").

#[path = "support/free_flycrane.rs"]
mod free_flycrane;

use flycrane::planner::{Params, Planner, Space};
use std::hint::black_box;
use std::time::Instant;

/// Runs `n` expansions of `planner`.
#[inline(never)]
fn expansions<S: Space>(planner: &mut Planner<S>, n: usize) {
    for _ in 0..n {
        black_box(planner.step());
    }
}

fn main() {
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
    let mut planner = free_flycrane::grown(&space, params, false);
    let t = Instant::now();
    expansions(&mut planner, 3_000);
    println!(
        "3,000 T-RRT expansions at 10,000 nodes, δ {step} m: {:.2} µs each ({} nodes after)",
        t.elapsed().as_secs_f64() / 3_000.0 * 1e6,
        planner.nodes()
    );
}
