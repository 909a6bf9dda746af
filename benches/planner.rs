//! The planner's own costs (`cargo bench --bench planner`): nearest-neighbour search (linear
//! scan against the k-d tree, 100 to 100,000 nodes, on the FlyCrane's R¹⁸ embedding and on R²)
//! and the overhead of one expansion at 10,000 nodes with a space whose cost and validity cost
//! nothing, so that what is measured is the planner: sampling, nearest neighbour, steering, the
//! transition test and refinement control, the tree. The step δ is the scenes' default 0.3 m
//! and 0.05 m (a denser tree, so that most random samples lie far from it: the hard case for an
//! exact nearest neighbour); `trrt_traced` is T-RRT with step tracing on
//! (`Planner::set_tracing`), the cost of recording a [`flycrane::planner::StepTrace`].

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use flycrane::planner::nearest::{NearestIndex, NearestStrategy};
use flycrane::planner::{Algorithm, Params, Planner, Space};
use flycrane::spaces::FlyCraneSpace;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;

/// Embeddings of `n` random FlyCrane configurations of the Rescue scene, and 256 queries.
fn flycrane_points(n: usize) -> (usize, Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let scene = flycrane::scene::builtin::rescue().expect("the built-in scene");
    let space = FlyCraneSpace::new(&scene);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let dim = space.embedding_dim();
    let embed = |rng: &mut ChaCha8Rng| {
        let mut e = vec![0.0; dim];
        space.embed(&space.sample(rng), &mut e);
        e
    };
    let points = (0..n).map(|_| embed(&mut rng)).collect();
    let queries = (0..256).map(|_| embed(&mut rng)).collect();
    (dim, points, queries)
}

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

/// A space whose states are FlyCrane embeddings (R¹⁸, 100,000 sampled Rescue configurations)
/// where every state is valid and costs 1 + its first coordinate: distance, steering, cost and
/// validity cost next to nothing, while nearest-neighbour search sees the FlyCrane's real
/// distribution of points. Samples are taken from the pool in turn (it is in random order), so
/// that a cache miss on the 14 MB pool, the space's own cost, is not counted as the planner's.
struct FreeFlyCrane {
    pool: Vec<[f64; 18]>,
    next: std::sync::atomic::AtomicUsize,
}

impl FreeFlyCrane {
    fn new() -> Self {
        let (_, points, _) = flycrane_points(100_000);
        let pool = points
            .iter()
            .map(|p| std::array::from_fn(|k| p[k]))
            .collect();
        Self {
            pool,
            next: 0.into(),
        }
    }
}

impl Space for FreeFlyCrane {
    type State = [f64; 18];
    fn sample(&self, _: &mut ChaCha8Rng) -> [f64; 18] {
        let k = self.next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        self.pool[k % self.pool.len()]
    }
    fn distance(&self, a: &[f64; 18], b: &[f64; 18]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).powi(2))
            .sum::<f64>()
            .sqrt()
    }
    fn interpolate(&self, a: &[f64; 18], b: &[f64; 18], t: f64) -> [f64; 18] {
        std::array::from_fn(|k| a[k] + (b[k] - a[k]) * t)
    }
    fn cost(&self, s: &[f64; 18]) -> Option<f64> {
        Some(1.0 + s[0].abs())
    }
    fn embedding_dim(&self) -> usize {
        18
    }
    fn embed(&self, s: &[f64; 18], out: &mut [f64]) {
        out.copy_from_slice(s);
    }
    fn edge_valid(&self, _: &[f64; 18], _: &[f64; 18], _: f64) -> bool {
        true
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
    ] {
        for &strategy in strategies {
            let params = Params {
                algorithm,
                bidirectional: false,
                step,
                goal_bias: 0.0,
                nearest: strategy,
                ..Params::default()
            };
            let grown = || {
                // A goal no node comes within δ of, so the tree grows without end.
                let (start, goal) = (space.pool[0], space.pool[1].map(|x| x + 100.0));
                let mut p = Planner::new(space.clone(), start, goal, params, 3)
                    .expect("valid start and goal");
                p.set_tracing(tracing);
                while p.nodes() < 10_000 {
                    p.step();
                }
                p
            };
            let mut planner = grown();
            // Time steps in a tree of 10,000–11,000 nodes: regrow (untimed) when it passes that.
            group.bench_function(format!("{label}/{strategy:?}"), |b| {
                b.iter_custom(|iters| {
                    let mut total = std::time::Duration::ZERO;
                    for _ in 0..iters {
                        if planner.nodes() > 11_000 || planner.is_solved() {
                            planner = grown();
                        }
                        let t = std::time::Instant::now();
                        black_box(planner.step());
                        total += t.elapsed();
                    }
                    total
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, nearest, overhead);
criterion_main!(benches);
