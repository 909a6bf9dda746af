//! What the planner benches share: FlyCrane embeddings, and a space over them whose own costs
//! are next to nothing, so that what is measured is the planner.

use flycrane::planner::{Algorithm, Params, Space, TreePlanner};
use flycrane::spaces::FlyCraneSpace;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::sync::Arc;

/// Embeddings of `n` random FlyCrane configurations of the Rescue scene, and 256 queries.
pub fn flycrane_points(n: usize) -> (usize, Vec<Vec<f64>>, Vec<Vec<f64>>) {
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

/// A space whose states are FlyCrane embeddings (R¹⁸, 100,000 sampled Rescue configurations)
/// where every state is valid and costs 1 + its first coordinate: distance, steering, cost and
/// validity cost next to nothing, while nearest-neighbour search sees the FlyCrane's real
/// distribution of points. Samples are taken from the pool in turn (it is in random order), so
/// that a cache miss on the 14 MB pool, the space's own cost, is not counted as the planner's.
pub struct FreeFlyCrane {
    pub pool: Vec<[f64; 18]>,
    next: std::sync::atomic::AtomicUsize,
}

impl FreeFlyCrane {
    pub fn new() -> Self {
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
    fn dimension(&self) -> usize {
        9
    }
    fn embed(&self, s: &[f64; 18], out: &mut [f64]) {
        out.copy_from_slice(s);
    }
    fn edge_valid(&self, _: &[f64; 18], _: &[f64; 18], _: f64) -> bool {
        true
    }
}

/// A planner over `space` grown to 10,000 nodes toward a goal no node comes within δ of, so
/// that it grows without end.
pub fn grown(
    space: &Arc<FreeFlyCrane>,
    (algorithm, params): (Algorithm, Params),
    tracing: bool,
) -> TreePlanner<Arc<FreeFlyCrane>> {
    let (start, goal) = (space.pool[0], space.pool[1].map(|x| x + 100.0));
    let mut p = TreePlanner::new(space.clone(), start, goal, (algorithm, params), 3)
        .expect("valid start and goal");
    p.set_tracing(tracing);
    while p.nodes() < 10_000 {
        p.step();
    }
    p
}
