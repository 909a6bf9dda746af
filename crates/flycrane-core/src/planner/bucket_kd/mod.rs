//! An incremental k-d tree over points stored elsewhere (the nearest-neighbour index's
//! contiguous `f64` array), for exact nearest-neighbour queries in a few to a few dozen
//! dimensions.
//!
//! Points go into leaf buckets; a full bucket splits at the median of its widest coordinate,
//! so the tree adapts to where the points spread (on the FlyCrane's embedding, in principal
//! axes, the first few coordinates) rather than cycling through every coordinate as a
//! textbook k-d tree does, which in R¹⁸ with ten thousand points never gets past the eighth.
//!
//! Each leaf keeps, in one contiguous block, an `f32` copy of its points and their bounding
//! box, so that a query streams through a leaf from one allocation instead of gathering its
//! points from the big array. The points are stored coordinate by coordinate in blocks of
//! eight, so that a query computes a block's distances side by side (in one AVX2 register,
//! with fused multiply-adds, where the CPU has them: the leaf scan is compiled twice and
//! picked at run time). Queries are still exact:
//! - subtrees are pruned with the incremental distance bound of Arya and Mount (the squared
//!   distance from the query to a cell, summed over the coordinates split on the way down),
//!   computed in `f64` from the split planes;
//! - a leaf is skipped, and a leaf point is passed over, only when its `f32` distance (or a
//!   partial sum of it) proves it strictly farther than the best point so far (`Filter`
//!   bounds the rounding); every other point is compared, when the search ends, by its exact
//!   `f64` squared distance from the big array.
//!
//! So the answer, ties included, is the one an all-`f64` search gives.
//!
//! This module owns the tree's storage: the cells, the leaf buckets (the layout of their `f32`
//! block) and the constants the parts share. `insert` adds points and splits full buckets,
//! `search` answers a query (descending the cells and scanning leaves), `filter` bounds the
//! `f32` rounding, and `kernels` holds the vectorised distance loops. The leaves stay here,
//! with the tree, because the insertion and the scan inline their methods.

mod filter;
mod insert;
mod k_nearest;
mod kernels;
mod search;
#[cfg(test)]
mod tests;

pub(crate) use k_nearest::keep_best;
pub(crate) use kernels::squared_distance;

/// Points per leaf before it splits. Instructions an expansion at 10,000 nodes, δ 0.3 / 0.05 m,
/// and a query among 10,000 random FlyCrane nodes (`benches/expansion_instructions.rs`):
/// 16: 9,933 / 20,425 / 6,260; 32: 9,141 / 14,328 / 5,754; 48: 9,025 / 12,728 / 5,773;
/// 56: 8,839 / 11,935 / 5,836; 64: 9,301 / 12,267 / 5,868 (before fused multiply-adds, which
/// took 2–3% more off). On R² the leaf size hardly matters (1,819 instructions a query at 16,
/// 1,926 at 56).
const BUCKET: usize = 56;

/// Above this magnitude coordinates are not copied to `f32` (whose range ends near 3.4e38);
/// every point is then compared in `f64`.
const F32_SAFE: f64 = 1e30;

/// The largest |coordinate| for which `f32` squared distances over `dim` coordinates stay
/// finite (each gap is at most twice it), with room to spare for rounding. Beyond it an
/// overflowed +∞ would "prove" a near point farther than a far one.
fn f32_distance_limit(dim: usize) -> f64 {
    (f64::from(f32::MAX) / (8.0 * dim.max(1) as f64)).sqrt()
}

/// The unit roundoff of `f32` (round to nearest): 2⁻²⁴.
const U32: f64 = 1.0 / 16_777_216.0;

/// A cell of the tree: a leaf, or a split whose two cells are next to each other in
/// [`BucketKd::cells`], below first (16 bytes, and a child picked without a branch).
#[derive(Clone, Copy, Debug)]
struct Cell {
    /// The coordinate split on, or [`LEAF`].
    dim: u32,
    /// A split's cell below (the one above is next); a leaf's number in [`BucketKd::leaves`].
    child: u32,
    /// Points with `x[dim] < value` are below, the others above.
    value: f64,
}

/// [`Cell::dim`] of a leaf.
const LEAF: u32 = u32::MAX;

impl Cell {
    fn leaf(leaf: usize) -> Self {
        Self {
            dim: LEAF,
            child: leaf as u32,
            value: 0.0,
        }
    }
}

/// Points per block of a leaf's `f32` copy: the block stores each coordinate's `LANES` values
/// together, so that one query's distances to a block's points are computed side by side in
/// vector registers.
const LANES: usize = 8;

/// `dim` rounded up to whole [`LANES`]: the length of a leaf box's corners and of a query in
/// `f32`, whose extra coordinates are all 0, so that a box distance is whole vectors' work.
fn padded(dim: usize) -> usize {
    dim.next_multiple_of(LANES)
}

/// One bucket: its points' indices and, in `data`, the lower and upper corners of the box of
/// their `f32` coordinates (each [`padded`] with 0s), then the points' `f32` coordinates in
/// blocks of [`LANES`] points, coordinate by coordinate (`dim × LANES` numbers a block; a last
/// block's empty lanes hold +∞, which is never near anything).
#[derive(Clone, Debug)]
pub(super) struct Leaf {
    pub(super) ids: Vec<u32>,
    data: Vec<f32>,
}

impl Leaf {
    pub(super) fn new(dim: usize) -> Self {
        let pad = padded(dim) - dim;
        let mut data = Vec::with_capacity((BUCKET + LANES) * dim + 2 * padded(dim));
        for corner in [f32::INFINITY, f32::NEG_INFINITY] {
            data.extend(std::iter::repeat_n(corner, dim));
            data.extend(std::iter::repeat_n(0.0, pad));
        }
        Self {
            ids: Vec::with_capacity(BUCKET + 1),
            data,
        }
    }

    /// Adds point `id`, whose rounded coordinates are `p` ([`padded`] with 0s).
    pub(super) fn push(&mut self, dim: usize, id: u32, p: &[f32]) {
        let k = self.ids.len();
        self.ids.push(id);
        let pad = padded(dim);
        let (lo, rest) = self.data.split_at_mut(pad);
        // Whole vectors: the 0s pad the box with 0s.
        for ((l, h), &x) in lo.iter_mut().zip(&mut rest[..pad]).zip(&p[..pad]) {
            *l = if x < *l { x } else { *l };
            *h = if x > *h { x } else { *h };
        }
        if k.is_multiple_of(LANES) {
            self.data
                .extend(std::iter::repeat_n(f32::INFINITY, dim * LANES));
        }
        let block = self.data.len() - dim * LANES;
        let lane = k % LANES;
        let (columns, _) = self.data[block..].as_chunks_mut::<LANES>();
        for (column, &x) in columns.iter_mut().zip(&p[..dim]) {
            column[lane] = x;
        }
    }

    /// The lower and upper corners of the box, and the blocks of points.
    pub(super) fn parts(&self, dim: usize) -> (&[f32], &[f32], &[f32]) {
        let (bounds, blocks) = self.data.split_at(2 * padded(dim));
        let (lo, hi) = bounds.split_at(padded(dim));
        (lo, hi, blocks)
    }

    /// Where in `data` the block holding this leaf's `k`-th point starts; the point is lane
    /// `k % LANES` of each of the block's columns (one a coordinate).
    fn block_start(dim: usize, k: usize) -> usize {
        2 * padded(dim) + (k / LANES) * dim * LANES
    }

    /// Copies this leaf's `k`-th point, rounded, to the first `dim` numbers of `out`.
    pub(super) fn point(&self, dim: usize, k: usize, out: &mut [f32]) {
        let (columns, _) = self.data[Self::block_start(dim, k)..].as_chunks::<LANES>();
        for (x, column) in out[..dim].iter_mut().zip(columns) {
            *x = column[k % LANES];
        }
    }

    /// Coordinate `d` of this leaf's `k`-th point, rounded.
    pub(super) fn coord(&self, dim: usize, k: usize, d: usize) -> f32 {
        self.data[Self::block_start(dim, k) + d * LANES + k % LANES]
    }
}

/// The tree; point `i`'s coordinates are `points[i*dim .. (i+1)*dim]` of the slice every call
/// is given.
#[derive(Clone, Debug)]
pub struct BucketKd {
    dim: usize,
    cells: Vec<Cell>,
    leaves: Vec<Leaf>,
    /// The largest |coordinate| inserted.
    max_abs: f64,
}

impl BucketKd {
    /// An empty tree for points of `dim` coordinates.
    pub fn new(dim: usize) -> Self {
        Self {
            dim,
            cells: vec![Cell::leaf(0)],
            leaves: vec![Leaf::new(dim)],
            max_abs: 0.0,
        }
    }

    fn point<'a>(&self, points: &'a [f64], i: u32) -> &'a [f64] {
        let s = i as usize * self.dim;
        &points[s..s + self.dim]
    }
}

/// The largest of `m` and the |xₖ|, NaNs passed over (as [`f64::max`] does), in four running
/// maxima so that it vectorises.
fn max_abs(m: f64, x: &[f64]) -> f64 {
    let larger = |m: f64, x: f64| if x.abs() > m { x.abs() } else { m };
    let mut acc = [m; 4];
    let (chunks, rest) = x.as_chunks::<4>();
    for c in chunks {
        for (a, &x) in acc.iter_mut().zip(c) {
            *a = larger(*a, x);
        }
    }
    let m = rest.iter().fold(acc[0], |m, &x| larger(m, x));
    acc[1..].iter().fold(m, |m, &a| larger(m, a))
}

/// `n` zeroed numbers of working space: on the stack for up to 64, else on the heap.
fn scratch<'a, T: Copy + Default>(
    stack: &'a mut [T; 64],
    heap: &'a mut Vec<T>,
    n: usize,
) -> &'a mut [T] {
    if n <= stack.len() {
        &mut stack[..n]
    } else {
        heap.resize(n, T::default());
        &mut heap[..]
    }
}

/// `x` rounded to `f32` and padded with 0s to `n` numbers, in working space from [`scratch`].
fn rounded<'a>(stack: &'a mut [f32; 64], heap: &'a mut Vec<f32>, x: &[f64], n: usize) -> &'a [f32] {
    let out = scratch(stack, heap, n);
    for (r, &v) in out.iter_mut().zip(x) {
        *r = v as f32;
    }
    out
}
