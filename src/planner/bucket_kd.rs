//! An incremental k-d tree over points stored elsewhere (the nearest-neighbour index's
//! contiguous array), for exact nearest-neighbour queries in a few to a few dozen dimensions.
//!
//! Points go into leaf buckets; a full bucket splits at the median of its widest coordinate,
//! so the tree adapts to where the points spread (on the FlyCrane's embedding, in principal
//! axes, the first few coordinates) rather than cycling through every coordinate as a
//! textbook k-d tree does, which in R¹⁸ with ten thousand points never gets past the eighth.
//! Queries are exact: subtrees are pruned with the incremental distance bound of Arya and
//! Mount (the squared distance from the query to a cell, summed over the coordinates split on
//! the way down), and leaf points are compared by their full squared distance (vectorised).

/// Points per leaf before it splits.
const BUCKET: usize = 12;

#[derive(Clone, Debug)]
enum Cell {
    /// Indices of the points in this cell.
    Leaf(Vec<u32>),
    /// Points with `x[dim] < value` are under `below`, the others under `above`.
    Split {
        dim: u32,
        value: f64,
        below: u32,
        above: u32,
    },
}

/// The tree; point `i`'s coordinates are `points[i*dim .. (i+1)*dim]` of the slice every call
/// is given.
#[derive(Clone, Debug)]
pub struct BucketKd {
    dim: usize,
    cells: Vec<Cell>,
}

impl BucketKd {
    /// An empty tree for points of `dim` coordinates.
    pub fn new(dim: usize) -> Self {
        Self {
            dim,
            cells: vec![Cell::Leaf(Vec::with_capacity(BUCKET))],
        }
    }

    fn point<'a>(&self, points: &'a [f64], i: u32) -> &'a [f64] {
        let s = i as usize * self.dim;
        &points[s..s + self.dim]
    }

    /// Adds point `item` (already in `points`).
    pub fn insert(&mut self, points: &[f64], item: u32) {
        let p = self.point(points, item);
        let mut at = 0usize;
        while let Cell::Split {
            dim,
            value,
            below,
            above,
        } = &self.cells[at]
        {
            at = if p[*dim as usize] < *value {
                *below
            } else {
                *above
            } as usize;
        }
        let Cell::Leaf(items) = &mut self.cells[at] else {
            return;
        };
        items.push(item);
        if items.len() > BUCKET {
            self.split(points, at);
        }
    }

    /// Splits leaf `at` at the median of its widest coordinate (nothing to do when all its
    /// points coincide: the bucket just grows).
    fn split(&mut self, points: &[f64], at: usize) {
        let Cell::Leaf(items) = &self.cells[at] else {
            return;
        };
        let mut widest = (0usize, 0.0f64);
        for d in 0..self.dim {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for &i in items {
                let x = self.point(points, i)[d];
                lo = lo.min(x);
                hi = hi.max(x);
            }
            if hi - lo > widest.1 {
                widest = (d, hi - lo);
            }
        }
        if widest.1 <= 0.0 {
            return;
        }
        let d = widest.0;
        let mut values: Vec<f64> = items.iter().map(|&i| self.point(points, i)[d]).collect();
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
        let (below, above): (Vec<u32>, Vec<u32>) = items
            .iter()
            .partition(|&&i| self.point(points, i)[d] < value);
        let b = self.cells.len() as u32;
        self.cells.push(Cell::Leaf(below));
        self.cells.push(Cell::Leaf(above));
        self.cells[at] = Cell::Split {
            dim: d as u32,
            value,
            below: b,
            above: b + 1,
        };
    }

    /// The point nearest to `q` and its squared distance, `(0, ∞)` for an empty tree. Ties go
    /// to the lower index.
    pub fn nearest(&self, points: &[f64], q: &[f64]) -> (u32, f64) {
        let mut best = (0u32, f64::INFINITY);
        let mut offsets = [0.0f64; 64];
        if self.dim <= offsets.len() {
            self.search(points, q, 0, 0.0, &mut offsets[..self.dim], &mut best);
        } else {
            let mut offsets = vec![0.0; self.dim];
            self.search(points, q, 0, 0.0, &mut offsets, &mut best);
        }
        best
    }

    /// Searches cell `at`, whose squared distance from `q` is at least `bound` (the sum of the
    /// squares of `offsets`, one per coordinate).
    fn search(
        &self,
        points: &[f64],
        q: &[f64],
        at: usize,
        bound: f64,
        offsets: &mut [f64],
        best: &mut (u32, f64),
    ) {
        match &self.cells[at] {
            Cell::Leaf(items) => {
                for &i in items {
                    let p = self.point(points, i);
                    let d2 = squared_distance(p, q);
                    if d2 < best.1 || (d2 == best.1 && i < best.0) {
                        *best = (i, d2);
                    }
                }
            }
            &Cell::Split {
                dim,
                value,
                below,
                above,
            } => {
                let d = dim as usize;
                let diff = q[d] - value;
                let (near, far) = if diff < 0.0 {
                    (below, above)
                } else {
                    (above, below)
                };
                self.search(points, q, near as usize, bound, offsets, best);
                let old = offsets[d];
                let far_bound = bound - old * old + diff * diff;
                if far_bound <= best.1 {
                    offsets[d] = diff;
                    self.search(points, q, far as usize, far_bound, offsets, best);
                    offsets[d] = old;
                }
            }
        }
    }
}

/// `|p − q|²`, in four independent running sums so that it vectorises (no early exit: in
/// R¹⁸ the whole sum costs less than the branches that would cut it short).
pub(crate) fn squared_distance(p: &[f64], q: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let (pc, pr) = p.as_chunks::<4>();
    let (qc, qr) = q.as_chunks::<4>();
    for (a, b) in pc.iter().zip(qc) {
        for k in 0..4 {
            let t = a[k] - b[k];
            acc[k] += t * t;
        }
    }
    let mut d2 = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (a, b) in pr.iter().zip(qr) {
        let t = a - b;
        d2 += t * t;
    }
    d2
}
