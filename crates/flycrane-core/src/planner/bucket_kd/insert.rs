//! Insertion: a point descends the cells to its leaf, and a full bucket splits at the median
//! of its widest coordinate (found from the leaf's `f32` block where that decides, else in
//! `f64`).

use super::{BUCKET, BucketKd, Cell, F32_SAFE, LEAF, Leaf, max_abs, padded, rounded, scratch};

impl BucketKd {
    /// Adds point `item` (already in `points`).
    pub fn insert(&mut self, points: &[f64], item: u32) {
        let p = self.point(points, item);
        self.max_abs = max_abs(self.max_abs, p);
        let mut at = 0usize;
        let leaf = loop {
            let cell = self.cells[at];
            if cell.dim == LEAF {
                break cell.child as usize;
            }
            // Below unless not less (a NaN goes above, as in the search).
            let below = p[cell.dim as usize] < cell.value;
            at = (cell.child + u32::from(!below)) as usize;
        };
        let (mut stack, mut heap) = ([0.0f32; 64], Vec::new());
        let p32 = rounded(&mut stack, &mut heap, p, padded(self.dim));
        self.leaves[leaf].push(self.dim, item, p32);
        if self.leaves[leaf].ids.len() > BUCKET {
            self.split(points, at, leaf);
        }
    }

    /// Splits cell `at` (leaf `leaf`) at the median of its widest coordinate (nothing to do
    /// when all its points coincide: the bucket just grows).
    fn split(&mut self, points: &[f64], at: usize, leaf: usize) {
        let dim = self.dim;
        if let Some((d, value, below)) = self.split_in_f32(points, leaf) {
            self.split_by(at, leaf, d, value, &below);
            return;
        }
        let ids = std::mem::take(&mut self.leaves[leaf].ids);
        let mut widest = (0usize, 0.0f64);
        for d in 0..dim {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for &i in &ids {
                let x = self.point(points, i)[d];
                lo = lo.min(x);
                hi = hi.max(x);
            }
            if hi - lo > widest.1 {
                widest = (d, hi - lo);
            }
        }
        let d = widest.0;
        let mut values: Vec<f64> = ids.iter().map(|&i| self.point(points, i)[d]).collect();
        values.sort_by(f64::total_cmp);
        let mut value = values[values.len() / 2];
        if value <= values[0] {
            // Many equal to the minimum: split just above it so both sides get points.
            value = values
                .iter()
                .copied()
                .find(|&v| v > values[0])
                .unwrap_or(value);
        }
        if widest.1 <= 0.0 || value <= values[0] {
            self.leaves[leaf].ids = ids;
            return;
        }
        let below: Vec<bool> = ids
            .iter()
            .map(|&i| self.point(points, i)[d] < value)
            .collect();
        self.leaves[leaf].ids = ids;
        self.split_by(at, leaf, d, value, &below);
    }

    /// The split [`Self::split`] chooses, found from the leaf's own `f32` block (no gathering
    /// from the big array): its widest coordinate by the box, the median of the rounded
    /// values there (an `f32`, so exact as an `f64`), and which points go below. A rounded
    /// value below or above the median proves the `f64` one is too (the median is a whole
    /// `f32` step away, more than the rounding); only a point that rounds to the median itself
    /// is looked up. `None` where that cannot split the leaf in two (sub-`f32` spreads, huge
    /// coordinates): the caller works in `f64`.
    fn split_in_f32(&self, points: &[f64], leaf: usize) -> Option<(usize, f64, Vec<bool>)> {
        if self.max_abs.is_nan() || self.max_abs >= F32_SAFE {
            return None;
        }
        let dim = self.dim;
        let leaf = &self.leaves[leaf];
        let (lo, hi, _) = leaf.parts(dim);
        let mut widest = (0usize, 0.0f32);
        for (d, (l, h)) in lo.iter().zip(hi).enumerate() {
            if h - l > widest.1 {
                widest = (d, h - l);
            }
        }
        let d = widest.0;
        let n = leaf.ids.len();
        let mut values: Vec<f32> = (0..n).map(|k| leaf.coord(dim, k, d)).collect();
        let least = lo[d];
        // The median: what a sort would put at n/2.
        let mut value = *values.select_nth_unstable_by(n / 2, f32::total_cmp).1;
        if value <= least {
            value = values
                .iter()
                .copied()
                .filter(|&v| v > least)
                .min_by(f32::total_cmp)?;
        }
        let value = f64::from(value);
        let below: Vec<bool> = (0..n)
            .map(|k| {
                let x = f64::from(leaf.coord(dim, k, d));
                if x == value {
                    self.point(points, leaf.ids[k])[d] < value
                } else {
                    x < value
                }
            })
            .collect();
        let count = below.iter().filter(|&&b| b).count();
        (0 < count && count < n).then_some((d, value, below))
    }

    /// Splits cell `at` (leaf `leaf`) on coordinate `d` at `value`, `below[k]` saying where the
    /// leaf's `k`-th point goes.
    fn split_by(&mut self, at: usize, leaf: usize, d: usize, value: f64, below: &[bool]) {
        let dim = self.dim;
        let (mut under, mut over) = (Leaf::new(dim), Leaf::new(dim));
        let old = &self.leaves[leaf];
        let (mut stack, mut heap) = ([0.0f32; 64], Vec::new());
        let p = scratch(&mut stack, &mut heap, padded(dim));
        for (k, (&i, &b)) in old.ids.iter().zip(below).enumerate() {
            old.point(dim, k, p);
            let side = if b { &mut under } else { &mut over };
            side.push(dim, i, p);
        }
        self.leaves[leaf] = under;
        self.cells[at] = Cell {
            dim: d as u32,
            child: self.cells.len() as u32,
            value,
        };
        self.cells.push(Cell::leaf(leaf));
        self.cells.push(Cell::leaf(self.leaves.len()));
        self.leaves.push(over);
    }
}
