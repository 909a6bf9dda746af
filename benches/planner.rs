//! The planner's own costs (`cargo bench --bench planner`): nearest-neighbour search (linear
//! scan against the k-d tree, 100 to 100,000 nodes, on the FlyCrane's R¹⁸ embedding and on R²)
//! and the overhead of one expansion at 10,000 nodes with a space whose cost and validity cost
//! nothing, so that what is measured is the planner: sampling, nearest neighbour, steering, the
//! transition test and refinement control, the tree. The step δ is the scenes' default 0.3 m
//! and 0.05 m (a denser tree, so that most random samples lie far from it: the hard case for an
//! exact nearest neighbour); `trrt_traced` is T-RRT with step tracing on
//! (`TreePlanner::set_tracing`), the cost of recording a [`flycrane::planner::StepTrace`];
//! `rrtstar` and `trrtstar` add choose-parent and rewiring over the k = 31 nearest nodes
//! (k-nearest query, edge costs at the edge resolution, subtree updates): the optimal
//! planners' overhead beside T-RRT's.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test or a benchmark: a failure should stop it, naming what failed"
)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use flycrane::planner::nearest::{NearestIndex, NearestStrategy};
use flycrane::planner::{Algorithm, Params, Planner, TreePlanner};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;

#[path = "support/free_flycrane.rs"]
mod free_flycrane;
use free_flycrane::{FreeFlyCrane, flycrane_points};

fn plane_points(n: usize) -> (usize, Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let p = |rng: &mut ChaCha8Rng| vec![rng.random_range(0.0..10.0), rng.random_range(0.0..10.0)];
    let points = (0..n).map(|_| p(&mut rng)).collect();
    let queries = (0..256).map(|_| p(&mut rng)).collect();
    (2, points, queries)
}

fn nearest(c: &mut Criterion) {
    for (label, make) in [
        ("nearest/flycrane_r18", flycrane_points as fn(usize) -> _),
        ("nearest/plane_r2", plane_points),
    ] {
        let mut group = c.benchmark_group(label);
        for n in [100, 1_000, 10_000, 100_000] {
            let (dim, points, queries) = make(n);
            for strategy in [
                NearestStrategy::Linear,
                NearestStrategy::KdTree,
                NearestStrategy::Buckets,
            ] {
                let mut index = NearestIndex::new(dim, strategy);
                for p in &points {
                    index.push(p);
                }
                let mut k = 0;
                group.bench_with_input(BenchmarkId::new(format!("{strategy:?}"), n), &n, |b, _| {
                    b.iter(|| {
                        k = (k + 1) % queries.len();
                        black_box(index.nearest(&queries[k]))
                    })
                });
            }
        }
        group.finish();
    }
}

fn overhead(c: &mut Criterion) {
    let space = std::sync::Arc::new(FreeFlyCrane::new());
    let mut group = c.benchmark_group("expansion_overhead_10k_nodes");
    let all = [
        NearestStrategy::Linear,
        NearestStrategy::KdTree,
        NearestStrategy::Buckets,
    ];
    let ours = [NearestStrategy::Buckets];
    for (label, algorithm, tracing, step, strategies) in [
        ("trrt", Algorithm::Trrt, false, 0.3, &all[..]),
        ("rrt", Algorithm::Rrt, false, 0.3, &ours[..]),
        ("trrt_traced", Algorithm::Trrt, true, 0.3, &ours[..]),
        ("trrt_step_0.05", Algorithm::Trrt, false, 0.05, &all[..]),
        ("rrt_step_0.05", Algorithm::Rrt, false, 0.05, &ours[..]),
        ("rrtstar", Algorithm::RrtStar, false, 0.3, &ours[..]),
        ("trrtstar", Algorithm::TrrtStar, false, 0.3, &ours[..]),
    ] {
        for &strategy in strategies {
            let params = Params {
                bidirectional: false,
                step,
                goal_bias: 0.0,
                nearest: strategy,
                ..Params::default()
            };
            let grown = || free_flycrane::grown(&space, (algorithm, params), tracing);
            let mut planner = grown();
            // Time steps in a tree of 10,000–11,100 nodes: regrown when it passes 11,000.
            group.bench_function(format!("{label}/{strategy:?}"), |b| {
                b.iter_custom(|iters| {
                    let full = |p: &TreePlanner<_>| p.nodes() > 11_000 || p.is_finished();
                    timed_steps(iters, &mut planner, &grown, full, |p| {
                        black_box(p.step());
                    })
                })
            });
        }
    }
    // T-RRT stepped as every tool steps it, through the `Planner` trait object (one virtual
    // call per step): beside `trrt/Buckets`, the trait's overhead.
    let params = Params {
        bidirectional: false,
        goal_bias: 0.0,
        ..Params::default()
    };
    let grown = || -> Box<dyn Planner<_>> {
        Box::new(free_flycrane::grown(
            &space,
            (Algorithm::Trrt, params),
            false,
        ))
    };
    let mut planner = grown();
    group.bench_function("trrt_as_planner/Buckets", |b| {
        b.iter_custom(|iters| {
            let full = |p: &dyn Planner<_>| p.nodes() > 11_000 || p.is_finished();
            timed_steps(
                iters,
                &mut planner,
                &grown,
                |p| full(p.as_ref()),
                |p| {
                    black_box(p.step());
                },
            )
        })
    });
    group.finish();
}

/// The time of `iters` steps of `planner`, in runs of up to 100 (so that reading the clock
/// costs next to nothing), the planner regrown (untimed) by `grown` whenever it is `full`.
fn timed_steps<P>(
    iters: u64,
    planner: &mut P,
    grown: &impl Fn() -> P,
    full: impl Fn(&P) -> bool,
    step: impl Fn(&mut P),
) -> std::time::Duration {
    let mut total = std::time::Duration::ZERO;
    let mut left = iters;
    while left > 0 {
        if full(planner) {
            *planner = grown();
        }
        let run = left.min(100);
        let t = std::time::Instant::now();
        for _ in 0..run {
            step(planner);
        }
        total += t.elapsed();
        left -= run;
    }
    total
}

criterion_group!(benches, nearest, overhead);
criterion_main!(benches);
