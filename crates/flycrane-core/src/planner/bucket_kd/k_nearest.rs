//! The exact k-nearest query RRT*'s choose-parent and rewiring ask (docs/design.md
//! §Optimal planners): the same descent as [`BucketKd::nearest`], pruning a cell once its
//! incremental distance bound exceeds the k-th best distance so far. A leaf is scanned in
//! `f32` as the nearest query scans it: a leaf whose box, or a point whose rounded distance,
//! the [`Filter`] proves strictly farther than the k-th best is passed over, and every other
//! point is compared by its exact `f64` squared distance, so the answer (ties included) is
//! an all-`f64` search's.

use super::filter::Filter;
use super::kernels::{block_distances, box_distance, squared_distance};
use super::{BucketKd, LANES, LEAF, Leaf, padded, rounded};

/// Keeps `found` the `k` best `(squared distance, index)` pairs seen, nearest first, ties to
/// the lower index; true when `(d2, i)` was kept.
pub(crate) fn keep_best(found: &mut Vec<(f64, u32)>, k: usize, d2: f64, i: u32) -> bool {
    let better = |a: &(f64, u32)| a.0 < d2 || (a.0 == d2 && a.1 < i);
    if found.len() >= k && found.last().is_none_or(better) {
        return false;
    }
    let at = found.partition_point(better);
    found.insert(at, (d2, i));
    found.truncate(k);
    true
}

/// One k-nearest query's state.
struct Gather<'a> {
    points: &'a [f64],
    q: &'a [f64],
    /// The query in `f32` ([`padded`]), unless the coordinates are too large for it.
    q32: Option<&'a [f32]>,
    filter: Filter,
    k: usize,
    found: &'a mut Vec<(f64, u32)>,
}

impl Gather<'_> {
    /// The k-th best squared distance so far (∞ until there are k).
    fn worst(&self) -> f64 {
        if self.found.len() < self.k {
            f64::INFINITY
        } else {
            self.found.last().map_or(f64::INFINITY, |w| w.0)
        }
    }

    /// Compares point `i` in `f64`; tightens the filter when it joins a full set.
    fn offer(&mut self, i: u32, p: &[f64]) {
        if keep_best(self.found, self.k, squared_distance(p, self.q), i)
            && self.found.len() == self.k
        {
            let worst = self.worst();
            self.filter.set_best(worst);
        }
    }
}

impl BucketKd {
    /// The `k` points nearest to `q`, nearest first (ties to the lower index), as
    /// `(squared distance, index)` in `found` (cleared first).
    pub fn k_nearest(&self, points: &[f64], q: &[f64], k: usize, found: &mut Vec<(f64, u32)>) {
        found.clear();
        if k == 0 {
            return;
        }
        let filter = Filter::new(self.dim, q, self.max_abs);
        let (mut stack32, mut heap32) = ([0.0f32; 64], Vec::new());
        let q32 = rounded(&mut stack32, &mut heap32, q, padded(self.dim));
        let mut g = Gather {
            points,
            q,
            q32: filter.usable.then_some(q32),
            filter,
            k,
            found,
        };
        let mut offsets = vec![0.0; self.dim];
        self.gather(&mut g, 0, 0.0, &mut offsets);
    }

    /// Searches cell `at`, whose squared distance from `q` is at least `bound`.
    fn gather(&self, g: &mut Gather, at: usize, bound: f64, offsets: &mut [f64]) {
        let cell = self.cells[at];
        if cell.dim == LEAF {
            return self.gather_leaf(g, &self.leaves[cell.child as usize]);
        }
        let d = cell.dim as usize;
        let diff = g.q[d] - cell.value;
        let below = diff < 0.0;
        self.gather(g, (cell.child + u32::from(!below)) as usize, bound, offsets);
        let old = offsets[d];
        let far_bound = bound - old * old + diff * diff;
        if far_bound <= g.worst() {
            offsets[d] = diff;
            let far = (cell.child + u32::from(below)) as usize;
            self.gather(g, far, far_bound, offsets);
            offsets[d] = old;
        }
    }

    /// Offers one leaf's points not proved farther than the k-th best.
    fn gather_leaf(&self, g: &mut Gather, leaf: &Leaf) {
        let dim = self.dim;
        let Some(qf) = g.q32 else {
            for &i in &leaf.ids {
                g.offer(i, self.point(g.points, i));
            }
            return;
        };
        let (lo, hi, coords) = leaf.parts(dim);
        if g.filter.proves_farther(box_distance(lo, hi, qf)) {
            return;
        }
        let size = dim * LANES;
        for (b, ids) in leaf.ids.chunks(LANES).enumerate() {
            let d2 = block_distances(&coords[b * size..(b + 1) * size], qf);
            for (&i, &r) in ids.iter().zip(&d2) {
                if !g.filter.proves_farther(r) {
                    g.offer(i, self.point(g.points, i));
                }
            }
        }
    }
}
