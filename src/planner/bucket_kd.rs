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

use multiversion::multiversion;
use multiversion::target::target_cfg;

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

/// Coordinates [`fixed_block_distances`] sums before it checks whether a block is already too
/// far: 6 took the fewest instructions per query on the FlyCrane's R¹⁸ (4, 9 more).
const PARTIAL: usize = 6;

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
struct Leaf {
    ids: Vec<u32>,
    data: Vec<f32>,
}

impl Leaf {
    fn new(dim: usize) -> Self {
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
    fn push(&mut self, dim: usize, id: u32, p: &[f32]) {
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
    fn parts(&self, dim: usize) -> (&[f32], &[f32], &[f32]) {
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
    fn point(&self, dim: usize, k: usize, out: &mut [f32]) {
        let (columns, _) = self.data[Self::block_start(dim, k)..].as_chunks::<LANES>();
        for (x, column) in out[..dim].iter_mut().zip(columns) {
            *x = column[k % LANES];
        }
    }

    /// Coordinate `d` of this leaf's `k`-th point, rounded.
    fn coord(&self, dim: usize, k: usize, d: usize) -> f32 {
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
        if tests::BASELINE_SCAN.get() {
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

/// When an `f32` squared distance proves a point (or a box) strictly farther than the best.
///
/// With u = 2⁻²⁴ and M the largest |coordinate| of the query and the points, each rounded
/// coordinate is within uM of its `f64` value and each rounded difference t̃ₖ within 4.01uM
/// of the exact one, so |t̃ − t| ≤ κ = √dim · 6uM; summing dim squares in `f32` is within a
/// relative γ = 2(dim + 2)u of Σt̃ₖ². Hence |t| ≥ √(s̃ / (1 + γ)) − κ, and s̃ > (1 + γ)(√best +
/// κ)² proves |t| > √best. The same holds for the distance to the box of a leaf's rounded
/// points: the exact points lie within uM of it in each coordinate, and the rounded gaps are
/// within 3.01uM of the exact ones, 4.01uM in all, inside the same κ.
struct Filter {
    /// False when the coordinates are too large for `f32`.
    usable: bool,
    kappa: f64,
    gamma: f64,
    /// 1 / (1 − γ), rounded up.
    shrunk: f64,
    /// Squared `f32` distances above this prove a point farther than the best.
    threshold: f64,
    /// The least `f32` above the threshold (NaN while it is +∞, which no `f32` exceeds): an
    /// `f32` squared distance `r` proves a point farther exactly when `r >= cut`.
    cut: f32,
}

impl Filter {
    fn new(dim: usize, q: &[f64], max_abs: f64) -> Self {
        let m = self::max_abs(max_abs, q);
        let gamma = 2.0 * (dim as f64 + 2.0) * U32;
        Self {
            // Far below `F32_SAFE`, the bound for rounding coordinates alone.
            usable: m.is_finite() && m < f32_distance_limit(dim),
            kappa: (dim as f64).sqrt() * 6.0 * U32 * m,
            gamma,
            shrunk: (1.0 + 1e-12) / (1.0 - gamma),
            threshold: f64::INFINITY,
            cut: f32::NAN,
        }
    }

    /// Sets the threshold, and the `cut` that goes with it.
    fn set_threshold(&mut self, threshold: f64) {
        self.threshold = threshold;
        self.cut = if threshold == f64::INFINITY {
            f32::NAN
        } else {
            // Rounded to nearest, so the least f32 above is this or the next.
            let t = threshold as f32;
            if f64::from(t) > threshold {
                t
            } else {
                t.next_up()
            }
        };
    }

    /// The threshold for a best at distance at most `r − κ`: (1 + γ) r², where the last
    /// factor and term absorb this line's own rounding and f32 underflow.
    fn threshold_within(&self, r: f64) -> f64 {
        (1.0 + self.gamma) * r * r * (1.0 + 1e-12) + 1e-30
    }

    /// The best is now at squared distance `d2`.
    fn set_best(&mut self, d2: f64) {
        self.set_threshold(self.threshold_within(d2.sqrt() + self.kappa));
    }

    /// Some point has `f32` squared distance `s`, so the best is at most (√(s / (1 − γ)) +
    /// κ)² away: tightens the threshold to that (never loosens it), and returns that bound on
    /// the best's squared distance (∞ when it is no tighter than the threshold).
    fn bound_best(&mut self, s: f32) -> f64 {
        // NaN or no tighter than the threshold: nothing to gain.
        if f64::from(s).partial_cmp(&self.threshold) != Some(std::cmp::Ordering::Less) {
            return f64::INFINITY;
        }
        let r = (f64::from(s) * self.shrunk).sqrt() * (1.0 + 1e-12) + self.kappa;
        let upper = r * r * (1.0 + 1e-12);
        // As `set_best(upper)`, whose √upper + κ is at most r(1 + 1e-12) + κ, without its
        // square root.
        let threshold = self.threshold_within(r * (1.0 + 1e-12) + self.kappa);
        if threshold < self.threshold {
            self.set_threshold(threshold);
        }
        upper
    }

    /// True when `s` (an `f32` squared distance) proves the point strictly farther than the
    /// best; a NaN proves nothing.
    fn proves_farther(&self, s: f32) -> bool {
        f64::from(s) > self.threshold
    }
}

/// `|p − q|²`, in four independent running sums so that it vectorises (no early exit: in
/// R¹⁸ the whole sum costs less than the branches that would cut it short).
#[inline(always)]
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

/// The squared `f32` distances from `q` to a block's [`LANES`] points (coordinate `d` of lane
/// `j` at `block[d * LANES + j]`), each summed over the coordinates in order.
#[inline(always)]
fn block_distances(block: &[f32], q: &[f32]) -> [f32; LANES] {
    let mut acc = [0.0f32; LANES];
    let (columns, _) = block.as_chunks::<LANES>();
    for (column, &x) in columns.iter().zip(q) {
        for (a, &c) in acc.iter_mut().zip(column) {
            let t = c - x;
            *a += t * t;
        }
    }
    acc
}

/// [`block_distances`] for `D` coordinates; all +∞ once the sums over the first [`PARTIAL`]
/// coordinates reach `cut` in every lane (adding squares never lowers an `f32` sum, so the
/// whole sums would too). The coordinates come largest spread first (the spaces' principal
/// axes), so those few settle most far blocks. (Its own loop over an array: built on
/// [`block_distances`] over a slice it took 2% more instructions an expansion.)
#[inline(always)]
fn fixed_block_distances<const D: usize, const FMA: bool>(
    block: &[f32],
    q: &[f32],
    cut: f32,
) -> [f32; LANES] {
    let (Some(columns), Some(q)) = (
        block.as_chunks::<LANES>().0.first_chunk::<D>(),
        q.first_chunk::<D>(),
    ) else {
        return block_distances(block, q);
    };
    let mut acc = [0.0f32; LANES];
    for (k, (column, &x)) in columns.iter().zip(q).enumerate() {
        for (a, &c) in acc.iter_mut().zip(column) {
            let t = c - x;
            *a = if FMA { t.mul_add(t, *a) } else { *a + t * t };
        }
        if k + 1 == PARTIAL && acc.iter().fold(true, |all, &r| all & (r >= cut)) {
            return [f32::INFINITY; LANES];
        }
    }
    acc
}

/// The squared distance from `q` to the box `[lo, hi]`, in `f32` (all three [`padded`]: the
/// extra coordinates, 0 in each, add nothing).
#[inline(always)]
fn box_distance(lo: &[f32], hi: &[f32], q: &[f32]) -> f32 {
    let mut acc = [0.0f32; LANES];
    let (lc, hc, qc) = (
        lo.as_chunks::<LANES>().0,
        hi.as_chunks::<LANES>().0,
        q.as_chunks::<LANES>().0,
    );
    for ((l, h), x) in lc.iter().zip(hc).zip(qc) {
        add_gaps(&mut acc, l, h, x);
    }
    lane_sum(&acc)
}

/// [`box_distance`] for `C` vectors of coordinates, unrolled.
#[inline(always)]
fn fixed_box_distance<const C: usize>(lo: &[f32], hi: &[f32], q: &[f32]) -> f32 {
    let (Some(lc), Some(hc), Some(qc)) = (
        lo.as_chunks::<LANES>().0.first_chunk::<C>(),
        hi.as_chunks::<LANES>().0.first_chunk::<C>(),
        q.as_chunks::<LANES>().0.first_chunk::<C>(),
    ) else {
        return box_distance(lo, hi, q);
    };
    let mut acc = [0.0f32; LANES];
    for c in 0..C {
        add_gaps(&mut acc, &lc[c], &hc[c], &qc[c]);
    }
    lane_sum(&acc)
}

/// Adds to `acc` the squared gaps between `x` and `[l, h]`, lane by lane.
#[inline(always)]
fn add_gaps(acc: &mut [f32; LANES], l: &[f32; LANES], h: &[f32; LANES], x: &[f32; LANES]) {
    for (((a, &l), &h), &x) in acc.iter_mut().zip(l).zip(h).zip(x) {
        let (below, above) = (l - x, x - h);
        let g = if below > above { below } else { above };
        let g = if g > 0.0 { g } else { 0.0 };
        *a += g * g;
    }
}

/// The sum of a vector's lanes. The sum goes through [`std::hint::black_box`], which costs one
/// store: seen through, the compiler takes the whole box distance for one reduction tree and
/// computes it two lanes at a time, with twice the instructions (measured by callgrind, in
/// `benches/expansion_instructions.rs`). What it computes is the same either way.
#[inline(always)]
fn lane_sum(acc: &[f32; LANES]) -> f32 {
    std::hint::black_box(acc).iter().fold(0.0, |s, &a| s + a)
}

#[cfg(test)]
mod tests {
    use super::*;

    thread_local! {
        /// Set, this thread's queries scan leaves with the code CPUs without AVX2 and FMA run
        /// (compiled for the baseline target, no fused multiply-adds), which the dispatcher
        /// never picks on the machines the tests run on.
        pub(super) static BASELINE_SCAN: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    }

    /// The baseline leaf scan answers as the dispatched one and as brute force does, index
    /// and squared distance, in the specialised dimensions and another, on FlyCrane-like
    /// spreads and on a grid of exact ties.
    #[test]
    fn the_baseline_scan_agrees_with_brute_force() {
        use rand::{RngExt, SeedableRng};
        for dim in [18, 27, 5] {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(dim as u64 + 11);
            for grid in [false, true] {
                let mut random = |n: usize| -> Vec<f64> {
                    (0..n)
                        .map(|_| {
                            if grid {
                                f64::from(rng.random_range(0..4u8)) * 0.5
                            } else {
                                rng.random_range(-3.0..3.0)
                            }
                        })
                        .collect()
                };
                let n = 2000;
                let points = random(dim * n);
                let mut tree = BucketKd::new(dim);
                for k in 0..n as u32 {
                    tree.insert(&points, k);
                }
                for q in random(dim * 100).chunks(dim) {
                    let brute = (0..n as u32)
                        .map(|i| (i, squared_distance(&points[dim * i as usize..][..dim], q)))
                        .fold((0, f64::INFINITY), |b, c| if c.1 < b.1 { c } else { b });
                    let dispatched = tree.nearest(&points, q);
                    BASELINE_SCAN.set(true);
                    let baseline = tree.nearest(&points, q);
                    BASELINE_SCAN.set(false);
                    assert_eq!(dispatched, brute, "dim {dim}, grid {grid}");
                    assert_eq!(baseline, brute, "dim {dim}, grid {grid}");
                }
            }
        }
    }

    /// Points that differ from the query below f32's resolution: the filter must never pass
    /// over the exact nearest, however close the race.
    #[test]
    fn near_ties_below_f32_resolution_are_decided_in_f64() {
        let dim = 3;
        let base = [1000.0, -250.0, 12.5];
        let mut points = Vec::new();
        let mut tree = BucketKd::new(dim);
        for k in 0..200u32 {
            let eps = 1e-9 * f64::from(200 - k);
            points.extend([base[0] + eps, base[1] - eps, base[2] + eps]);
            tree.insert(&points, k);
        }
        let (i, d2) = tree.nearest(&points, &base);
        assert_eq!(i, 199);
        assert_eq!(d2, squared_distance(&points[199 * 3..200 * 3], &base));
    }

    /// The four running maxima give what one `f64::max` fold gives, NaNs and all lengths.
    #[test]
    fn max_abs_is_the_plain_fold() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for n in 0..12 {
            for _ in 0..50 {
                let x: Vec<f64> = (0..n)
                    .map(|_| match rng.random_range(0..6u8) {
                        0 => f64::NAN,
                        1 => f64::NEG_INFINITY,
                        _ => rng.random_range(-5.0..5.0),
                    })
                    .collect();
                let m: f64 = rng.random_range(0.0..3.0);
                let plain = x.iter().fold(m, |m, v| m.max(v.abs()));
                assert_eq!(max_abs(m, &x).to_bits(), plain.to_bits(), "{x:?}");
            }
        }
    }

    #[test]
    fn huge_coordinates_fall_back_to_f64() {
        let mut points = Vec::new();
        let mut tree = BucketKd::new(2);
        for k in 0..100u32 {
            points.extend([1e35 * f64::from(k), -1e35]);
            tree.insert(&points, k);
        }
        assert_eq!(tree.nearest(&points, &[3.1e36, -1e35]).0, 31);
    }

    /// Coordinates that fit `f32` but whose squared `f32` distances would overflow (here
    /// about 1e50), and ones just inside the limit: both answered exactly.
    #[test]
    fn distances_too_large_for_f32_are_taken_in_f64() {
        use rand::{RngExt, SeedableRng};
        for scale in [1e25, 0.9 * f32_distance_limit(3)] {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
            let mut random = |n: usize| -> Vec<f64> {
                (0..n)
                    .map(|_| scale * rng.random_range(-1.0..1.0))
                    .collect()
            };
            let points = random(3 * 500);
            let mut tree = BucketKd::new(3);
            for k in 0..500 {
                tree.insert(&points, k);
            }
            for q in random(3 * 50).chunks(3) {
                let brute = (0..500u32)
                    .map(|i| (i, squared_distance(&points[3 * i as usize..][..3], q)))
                    .fold((0, f64::INFINITY), |b, c| if c.1 < b.1 { c } else { b });
                assert_eq!(tree.nearest(&points, q), brute, "scale {scale:e}");
            }
        }
    }
}
