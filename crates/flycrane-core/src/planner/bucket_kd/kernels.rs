//! The distance loops, written to vectorise: the exact `f64` squared distance, and in `f32`
//! the distances from a query to a block of [`LANES`] points and to a leaf's box.

use super::LANES;

/// Coordinates [`fixed_block_distances`] sums before it checks whether a block is already too
/// far: 6 took the fewest instructions per query on the FlyCrane's R¹⁸ (4, 9 more).
const PARTIAL: usize = 6;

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
pub(super) fn block_distances(block: &[f32], q: &[f32]) -> [f32; LANES] {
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
pub(super) fn fixed_block_distances<const D: usize, const FMA: bool>(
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

/// The squared distance from `q` to the box `[lo, hi]`, in `f32` (all three
/// [`padded`](super::padded): the extra coordinates, 0 in each, add nothing).
#[inline(always)]
pub(super) fn box_distance(lo: &[f32], hi: &[f32], q: &[f32]) -> f32 {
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
pub(super) fn fixed_box_distance<const C: usize>(lo: &[f32], hi: &[f32], q: &[f32]) -> f32 {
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
