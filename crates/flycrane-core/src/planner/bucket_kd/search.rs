//! The exact nearest-neighbour query: the descent through the cells with the incremental
//! distance bound of Arya and Mount, the leaf scan in `f32` (compiled also for AVX2 with FMA
//! and picked at run time), and the candidates compared in `f64` when the search ends.

use super::filter::Filter;
use super::kernels::{
    block_distances, box_distance, fixed_block_distances, fixed_box_distance, squared_distance,
};
use super::{BucketKd, LANES, LEAF, Leaf, padded, rounded, scratch};
use multiversion::multiversion;
use multiversion::target::target_cfg;

impl BucketKd {
    /// The point nearest to `q` and its squared distance, `(0, ∞)` for an empty tree. Ties go
    /// to the lower index.
    pub fn nearest(&self, points: &[f64], q: &[f64]) -> (u32, f64) {
        let filter = Filter::new(self.dim, q, self.max_abs);
        let (mut stack32, mut heap32) = ([0.0f32; 64], Vec::new());
        let q32 = rounded(&mut stack32, &mut heap32, q, padded(self.dim));
        let mut search = Search {
            points,
            q,
            q32: filter.usable.then_some(q32),
            filter,
            best: (0u32, f64::INFINITY),
            upper: f64::INFINITY,
            candidates: [(0, 0.0); CANDIDATES],
            pending: 0,
        };
        let (mut stack, mut heap) = ([0.0f64; 64], Vec::new());
        let offsets = scratch(&mut stack, &mut heap, self.dim);
        self.search(&mut search, 0, 0.0, offsets);
        search.settle(self.dim);
        search.best
    }

    /// Searches cell `at`, whose squared distance from `q` is at least `bound` (the sum of the
    /// squares of `offsets`, one per coordinate).
    fn search(&self, s: &mut Search, at: usize, bound: f64, offsets: &mut [f64]) {
        let cell = self.cells[at];
        if cell.dim == LEAF {
            return self.scan(s, &self.leaves[cell.child as usize]);
        }
        let d = cell.dim as usize;
        let diff = s.q[d] - cell.value;
        let below = diff < 0.0;
        let near = cell.child + u32::from(!below);
        self.search(s, near as usize, bound, offsets);
        let old = offsets[d];
        let far_bound = bound - old * old + diff * diff;
        if far_bound <= s.upper {
            offsets[d] = diff;
            let far = cell.child + u32::from(below);
            self.search(s, far as usize, far_bound, offsets);
            offsets[d] = old;
        }
    }

    /// Compares the points of one leaf with the best so far.
    fn scan(&self, s: &mut Search, leaf: &Leaf) {
        let dim = self.dim;
        let Some(qf) = s.q32 else {
            for &i in &leaf.ids {
                s.offer(i, squared_distance(self.point(s.points, i), s.q));
            }
            return;
        };
        #[cfg(test)]
        if super::tests::BASELINE_SCAN.get() {
            return scan_dims::<false>(dim, leaf, qf, s);
        }
        scan_leaf(dim, leaf, qf, s);
    }
}

/// [`BucketKd::scan`] in `f32` (`qf` [`padded`]): compiled also for AVX2 with FMA, picked at
/// run time, where a block's eight distances are one register's work, and for the common
/// dimensions with their loops unrolled.
#[multiversion(targets("x86_64+avx2+fma"))]
fn scan_leaf(dim: usize, leaf: &Leaf, qf: &[f32], s: &mut Search) {
    // Fused multiply-adds where the CPU has them (every AVX2 one made since 2013): one
    // instruction instead of two a coordinate, and one rounding instead of two, inside the
    // filter's bound either way.
    #[target_cfg(target_feature = "fma")]
    const FMA: bool = true;
    #[target_cfg(not(target_feature = "fma"))]
    const FMA: bool = false;
    scan_dims::<FMA>(dim, leaf, qf, s)
}

/// [`scan_blocks`] for `dim` coordinates, specialised where common.
#[inline(always)]
fn scan_dims<const FMA: bool>(dim: usize, leaf: &Leaf, qf: &[f32], s: &mut Search) {
    match dim {
        18 => scan_blocks::<18, 3, FMA>(dim, leaf, qf, s),
        27 => scan_blocks::<27, 4, FMA>(dim, leaf, qf, s),
        _ => scan_blocks::<0, 0, FMA>(dim, leaf, qf, s),
    }
}

/// [`scan_leaf`] for `D` coordinates, `C` vectors of them [`padded`], or for any (`dim`) where
/// both are 0.
#[inline(always)]
fn scan_blocks<const D: usize, const C: usize, const FMA: bool>(
    dim: usize,
    leaf: &Leaf,
    qf: &[f32],
    s: &mut Search,
) {
    let dim = if D == 0 { dim } else { D };
    let (lo, hi, coords) = leaf.parts(dim);
    let gap = if C == 0 {
        box_distance(lo, hi, &qf[..lo.len()])
    } else {
        fixed_box_distance::<C>(lo, hi, qf)
    };
    if s.filter.proves_farther(gap) {
        return;
    }
    let size = dim * LANES;
    for (b, ids) in leaf.ids.chunks(LANES).enumerate() {
        let block = &coords[b * size..(b + 1) * size];
        let d2 = if D == 0 {
            block_distances(block, qf)
        } else {
            fixed_block_distances::<D, FMA>(block, qf, s.filter.cut)
        };
        // Most blocks lie wholly beyond the threshold: one vector comparison passes them.
        let cut = s.filter.cut;
        if d2.iter().fold(true, |all, &r| all & (r >= cut)) {
            continue;
        }
        // The block's nearest point bounds the best (one square root a block, not a point).
        let least = d2
            .iter()
            .fold(f32::INFINITY, |m, &r| if r < m { r } else { m });
        s.upper = s.upper.min(s.filter.bound_best(least));
        for (&i, &r) in ids.iter().zip(&d2) {
            if !s.filter.proves_farther(r) {
                s.candidate(dim, i, r);
            }
        }
    }
}

/// Points a query holds for comparison in `f64` before it compares them.
const CANDIDATES: usize = 16;

/// One query's state.
struct Search<'a> {
    points: &'a [f64],
    q: &'a [f64],
    /// The query in `f32`, unless the coordinates are too large for it.
    q32: Option<&'a [f32]>,
    filter: Filter,
    /// The nearest point compared in `f64` so far and its squared distance.
    best: (u32, f64),
    /// A bound the nearest point's squared distance is known to be within (from `f32`
    /// distances or `f64` ones), for pruning cells.
    upper: f64,
    /// Points not proved farther than the best when scanned, and their `f32` distances: the
    /// `f64` comparisons wait until the search ends (or this fills), when most of them are
    /// proved farther by a nearer point found since, and skipped. A query's nearest point is
    /// then usually the only one compared in `f64`, the only one read from the big array.
    candidates: [(u32, f32); CANDIDATES],
    pending: usize,
}

impl Search<'_> {
    /// Point `i` at exact squared distance `d2`: the new best if nearer, or as near with a
    /// lower index.
    fn offer(&mut self, i: u32, d2: f64) {
        if d2 < self.best.1 || (d2 == self.best.1 && i < self.best.0) {
            self.best = (i, d2);
            self.upper = self.upper.min(d2);
            self.filter.set_best(d2);
        }
    }

    /// Holds point `i`, at `f32` squared distance `r`, for [`Self::settle`].
    fn candidate(&mut self, dim: usize, i: u32, r: f32) {
        if self.pending == CANDIDATES {
            self.settle(dim);
        }
        self.candidates[self.pending] = (i, r);
        self.pending += 1;
    }

    /// Compares in `f64` the candidates still not proved farther than the best.
    fn settle(&mut self, dim: usize) {
        for k in 0..std::mem::take(&mut self.pending) {
            let (i, r) = self.candidates[k];
            if !self.filter.proves_farther(r) {
                let start = i as usize * dim;
                self.offer(
                    i,
                    squared_distance(&self.points[start..start + dim], self.q),
                );
            }
        }
    }
}
