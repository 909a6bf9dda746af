//! The exact k-nearest query RRT*'s choose-parent and rewiring ask (docs/design.md
//! §Optimal planners): the same descent as [`BucketKd::nearest`], pruning a cell once its
//! incremental distance bound exceeds the k-th best distance so far, with every leaf point
//! compared by its exact `f64` squared distance (the `f32` filter of the nearest query would
//! gain little here: a query reads a handful of leaves and keeps k of their points).

use super::kernels::squared_distance;
use super::{BucketKd, LEAF};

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

impl BucketKd {
    /// The `k` points nearest to `q`, nearest first (ties to the lower index), as
    /// `(squared distance, index)` in `found` (cleared first).
    pub fn k_nearest(&self, points: &[f64], q: &[f64], k: usize, found: &mut Vec<(f64, u32)>) {
        found.clear();
        if k == 0 {
            return;
        }
        let mut offsets = vec![0.0; self.dim];
        self.gather(points, q, k, 0, 0.0, &mut offsets, found);
    }

    /// Searches cell `at`, whose squared distance from `q` is at least `bound`.
    #[allow(clippy::too_many_arguments)]
    fn gather(
        &self,
        points: &[f64],
        q: &[f64],
        k: usize,
        at: usize,
        bound: f64,
        offsets: &mut [f64],
        found: &mut Vec<(f64, u32)>,
    ) {
        let cell = self.cells[at];
        if cell.dim == LEAF {
            for &i in &self.leaves[cell.child as usize].ids {
                keep_best(found, k, squared_distance(self.point(points, i), q), i);
            }
            return;
        }
        let d = cell.dim as usize;
        let diff = q[d] - cell.value;
        let below = diff < 0.0;
        self.gather(
            points,
            q,
            k,
            (cell.child + u32::from(!below)) as usize,
            bound,
            offsets,
            found,
        );
        let old = offsets[d];
        let far_bound = bound - old * old + diff * diff;
        let worst = if found.len() < k {
            f64::INFINITY
        } else {
            found.last().map_or(f64::INFINITY, |w| w.0)
        };
        if far_bound <= worst {
            offsets[d] = diff;
            let far = (cell.child + u32::from(below)) as usize;
            self.gather(points, q, k, far, far_bound, offsets, found);
            offsets[d] = old;
        }
    }
}
