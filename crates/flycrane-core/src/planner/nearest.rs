//! Nearest-neighbour search on a space's Euclidean embedding: a linear scan over a contiguous
//! array, `kiddo`'s k-d tree on the whole embedding (R², R¹⁸, R²⁷), or our own bucketed k-d
//! tree (`super::bucket_kd`) that splits on the widest coordinate. The planner's benchmark
//! (`cargo bench --bench planner`) and the scenes decide the default; all give the exact
//! nearest node, and a test checks them against brute force.

use kiddo::leaf_strategies::VecOfArrays;
use kiddo::{Eytzinger, KdTree, SquaredEuclidean};

use super::bucket_kd::{BucketKd, keep_best, squared_distance};

/// Points per leaf bucket: 8 and 16 measured slower on the FlyCrane's R¹⁸, 64 no faster.
const BUCKET: usize = 32;

/// kiddo's mutable k-d tree over `K` numbers with `BUCKET`-point leaves.
type MutableKdTree<const K: usize> =
    KdTree<f64, u32, Eytzinger, VecOfArrays<f64, u32, K, BUCKET>, K, BUCKET>;

/// How the nearest node is found.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NearestStrategy {
    /// Scan every node (fastest for small trees).
    Linear,
    /// A k-d tree on the whole embedding once the tree has [`KD_THRESHOLD`] nodes, a scan
    /// before that.
    KdTree,
    /// `BucketKd`: leaf buckets split at the median of their widest coordinate, exact
    /// search with incremental distance bounds; a scan below [`KD_THRESHOLD`] nodes.
    #[default]
    Buckets,
}

/// Below this many nodes a scan beats the k-d tree (measured by `benches/planner.rs`).
pub const KD_THRESHOLD: usize = 64;

enum Kd {
    D2(MutableKdTree<2>),
    D18(MutableKdTree<18>),
    D27(MutableKdTree<27>),
}

impl Kd {
    fn new(dim: usize) -> Option<Self> {
        match dim {
            2 => Some(Self::D2(MutableKdTree::default())),
            18 => Some(Self::D18(MutableKdTree::default())),
            27 => Some(Self::D27(MutableKdTree::default())),
            _ => None,
        }
    }

    fn add(&mut self, e: &[f64], item: u32) -> bool {
        fn add<const K: usize>(t: &mut MutableKdTree<K>, e: &[f64], item: u32) -> bool {
            <&[f64; K]>::try_from(e).is_ok_and(|p| t.add(p, item).is_ok())
        }
        match self {
            Self::D2(t) => add(t, e, item),
            Self::D18(t) => add(t, e, item),
            Self::D27(t) => add(t, e, item),
        }
    }

    fn nearest(&self, q: &[f64]) -> Option<(u32, f64)> {
        fn nearest<const K: usize>(t: &MutableKdTree<K>, q: &[f64]) -> Option<(u32, f64)> {
            let p = <&[f64; K]>::try_from(q).ok()?;
            if t.size() == 0 {
                return None;
            }
            let r = t.query(p).nearest_one::<SquaredEuclidean<f64>>().execute();
            Some((r.item, r.distance))
        }
        match self {
            Self::D2(t) => nearest(t, q),
            Self::D18(t) => nearest(t, q),
            Self::D27(t) => nearest(t, q),
        }
    }
}

/// The embeddings of a tree's nodes, indexed for nearest-neighbour queries.
pub struct NearestIndex {
    dim: usize,
    embeddings: Vec<f64>,
    strategy: NearestStrategy,
    kd: Option<Kd>,
    buckets: Option<BucketKd>,
    /// Nodes the k-d tree refused (e.g. many identical points); scanned on every query.
    overflow: Vec<u32>,
}

impl std::fmt::Debug for NearestIndex {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NearestIndex")
            .field("dim", &self.dim)
            .field("len", &self.len())
            .field("strategy", &self.strategy)
            .field("kd", &self.kd.is_some())
            .finish()
    }
}

impl Clone for NearestIndex {
    fn clone(&self) -> Self {
        let mut out = Self::new(self.dim, self.strategy);
        for e in self.embeddings.chunks_exact(self.dim) {
            out.push(e);
        }
        out
    }
}

impl NearestIndex {
    /// An empty index for embeddings of `dim` numbers.
    pub fn new(dim: usize, strategy: NearestStrategy) -> Self {
        Self {
            dim,
            embeddings: Vec::new(),
            strategy,
            kd: None,
            buckets: None,
            overflow: Vec::new(),
        }
    }

    /// Number of indexed points.
    pub fn len(&self) -> usize {
        self.embeddings.len() / self.dim.max(1)
    }

    /// True when nothing is indexed.
    pub fn is_empty(&self) -> bool {
        self.embeddings.is_empty()
    }

    /// The embedding of point `i`.
    pub fn embedding(&self, i: u32) -> &[f64] {
        let i = i as usize * self.dim;
        &self.embeddings[i..i + self.dim]
    }

    /// Adds the next point (its index is the previous `len`).
    pub fn push(&mut self, e: &[f64]) {
        debug_assert_eq!(e.len(), self.dim);
        let item = self.len() as u32;
        self.embeddings.extend_from_slice(e);
        if self.strategy == NearestStrategy::Buckets {
            if let Some(tree) = &mut self.buckets {
                tree.insert(&self.embeddings, item);
            } else if self.len() >= KD_THRESHOLD {
                let mut tree = BucketKd::new(self.dim);
                for i in 0..self.len() as u32 {
                    tree.insert(&self.embeddings, i);
                }
                self.buckets = Some(tree);
            }
            return;
        }
        if self.strategy == NearestStrategy::KdTree && self.kd.is_none() {
            if self.len() < KD_THRESHOLD {
                return;
            }
            let Some(mut kd) = Kd::new(self.dim) else {
                return;
            };
            for (i, p) in self.embeddings.chunks_exact(self.dim).enumerate() {
                if !kd.add(p, i as u32) {
                    self.overflow.push(i as u32);
                }
            }
            self.kd = Some(kd);
            return;
        }
        if let Some(kd) = &mut self.kd
            && !kd.add(e, item)
        {
            self.overflow.push(item);
        }
    }

    fn squared_distance(&self, i: u32, q: &[f64]) -> f64 {
        squared_distance(self.embedding(i), q)
    }

    /// The point nearest to `q` and its squared distance (`(0, ∞)` when empty). Ties go to the
    /// lower index in a scan; the k-d tree may pick another of equally near points.
    pub fn nearest(&self, q: &[f64]) -> (u32, f64) {
        let mut best = (0u32, f64::INFINITY);
        if let Some(tree) = &self.buckets {
            return tree.nearest(&self.embeddings, q);
        }
        if let Some(found) = self.kd.as_ref().and_then(|kd| kd.nearest(q)) {
            best = found;
            for &i in &self.overflow {
                let d2 = self.squared_distance(i, q);
                if d2 < best.1 {
                    best = (i, d2);
                }
            }
            return best;
        }
        for (i, e) in self.embeddings.chunks_exact(self.dim).enumerate() {
            let d2 = squared_distance(e, q);
            if d2 < best.1 {
                best = (i as u32, d2);
            }
        }
        best
    }
}

impl NearestIndex {
    /// The `k` points nearest to `q`, nearest first (ties to the lower index), as
    /// `(squared distance, index)` in `found` (cleared first). The bucketed tree answers it
    /// where it is built; otherwise (below [`KD_THRESHOLD`] nodes, or with the other
    /// strategies, which only RRT and T-RRT's nearest query uses) a scan.
    pub fn k_nearest(&self, q: &[f64], k: usize, found: &mut Vec<(f64, u32)>) {
        if let Some(tree) = &self.buckets {
            return tree.k_nearest(&self.embeddings, q, k, found);
        }
        found.clear();
        if k == 0 {
            return;
        }
        for (i, e) in self.embeddings.chunks_exact(self.dim).enumerate() {
            keep_best(found, k, squared_distance(e, q), i as u32);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn check(dim: usize, n: usize, strategy: NearestStrategy) {
        let mut rng = ChaCha8Rng::seed_from_u64(dim as u64);
        let mut index = NearestIndex::new(dim, strategy);
        let mut points = Vec::new();
        for _ in 0..n {
            let p: Vec<f64> = (0..dim).map(|_| rng.random_range(-1.0..1.0)).collect();
            index.push(&p);
            points.push(p);
        }
        for _ in 0..200 {
            let q: Vec<f64> = (0..dim).map(|_| rng.random_range(-1.2..1.2)).collect();
            let brute = points
                .iter()
                .map(|p| {
                    p.iter()
                        .zip(&q)
                        .map(|(a, b)| (a - b) * (a - b))
                        .sum::<f64>()
                })
                .fold(f64::INFINITY, f64::min);
            let (i, d2) = index.nearest(&q);
            assert!(
                (d2 - brute).abs() <= 1e-12 * brute.max(1.0),
                "{d2} vs {brute}"
            );
            let again: f64 = points[i as usize]
                .iter()
                .zip(&q)
                .map(|(a, b)| (a - b) * (a - b))
                .sum();
            assert!((again - d2).abs() <= 1e-12 * brute.max(1.0));
        }
    }

    #[test]
    fn kd_tree_and_scan_agree_with_brute_force() {
        for dim in [2, 18, 27, 5, 8, 1] {
            for n in [1, 10, 63, 64, 65, 3000] {
                check(dim, n, NearestStrategy::KdTree);
                check(dim, n, NearestStrategy::Buckets);
                check(dim, n, NearestStrategy::Linear);
            }
        }
    }

    /// Points on a grid of 0.3 mm steps near 4 km: many exact ties, and coordinates f32 rounds
    /// by up to 0.24 mm, so its distances misorder points unless the filter's error bound is
    /// right, and many points round to the value a leaf splits at (sending one to the wrong
    /// side of the split fails this test). The bucketed tree must give the scan's answer,
    /// index included.
    #[test]
    fn buckets_break_ties_like_the_scan() {
        for dim in [2, 18] {
            let mut rng = ChaCha8Rng::seed_from_u64(7);
            let mut scan = NearestIndex::new(dim, NearestStrategy::Linear);
            let mut buckets = NearestIndex::new(dim, NearestStrategy::Buckets);
            let grid = |rng: &mut ChaCha8Rng| -> Vec<f64> {
                (0..dim)
                    .map(|_| 4096.0 + 3e-4 * f64::from(rng.random_range(0..6u8)))
                    .collect()
            };
            for _ in 0..2000 {
                let p = grid(&mut rng);
                scan.push(&p);
                buckets.push(&p);
            }
            for _ in 0..300 {
                let q = grid(&mut rng);
                assert_eq!(buckets.nearest(&q), scan.nearest(&q), "dim {dim}");
            }
        }
    }

    #[test]
    fn many_identical_points_do_not_break_the_kd_tree() {
        for (dim, strategy) in [(2, NearestStrategy::KdTree), (5, NearestStrategy::Buckets)] {
            let mut index = NearestIndex::new(dim, strategy);
            let mut p = vec![0.5; dim];
            for _ in 0..500 {
                index.push(&p);
            }
            p[0] = 3.0;
            index.push(&p);
            let mut q = p.clone();
            q[1] = 0.6;
            assert_eq!(index.nearest(&q).0, 500);
            assert_eq!(index.nearest(&vec![0.5; dim]).1, 0.0);
        }
    }

    #[test]
    fn k_nearest_agrees_with_sorting_every_point() {
        for (dim, strategy) in [
            (2, NearestStrategy::Buckets),
            (18, NearestStrategy::Buckets),
            (3, NearestStrategy::Linear),
        ] {
            let mut rng = ChaCha8Rng::seed_from_u64(11);
            let mut index = NearestIndex::new(dim, strategy);
            let mut points: Vec<Vec<f64>> = Vec::new();
            for n in 0..2500 {
                // Every tenth point repeats an earlier one: ties must go to the lower index.
                let p: Vec<f64> = if n % 10 == 9 {
                    points[n / 2].clone()
                } else {
                    (0..dim).map(|_| rng.random_range(-1.0..1.0)).collect()
                };
                index.push(&p);
                points.push(p);
            }
            let mut found = Vec::new();
            for k in [0, 1, 7, 40] {
                for _ in 0..50 {
                    let q: Vec<f64> = (0..dim).map(|_| rng.random_range(-1.2..1.2)).collect();
                    let mut all: Vec<(f64, u32)> = points
                        .iter()
                        .enumerate()
                        .map(|(i, p)| (squared_distance(p, &q), i as u32))
                        .collect();
                    all.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                    all.truncate(k);
                    index.k_nearest(&q, k, &mut found);
                    assert_eq!(found, all, "dim {dim}, k {k}");
                }
            }
        }
    }
}
