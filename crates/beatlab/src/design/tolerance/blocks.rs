//! The first pass of [`super::statistics::summarize`] over one block of
//! [`super::statistics::BLOCK`] values, and the compensated sums:
//!
//! ```text
//! Neumaier:  t = s + x;  c += (s − t) + x  if |s| ≥ |x|,  else (x − t) + s;  s = t     Σ = s + c
//! ```
//!
//! (error ≈ ε·Σ|x| rather than N·ε; Neumaier 1974). Per block: the
//! (s, c) pair of its values in index order, the least and greatest value
//! with the first index of each (strict comparisons in index order), the
//! range of the finite values and the count of +∞. The blocks' pairs are
//! summed in block order by the same rule ([`combine`]). The pass is its
//! own function so that a producer of the values can run it on a block
//! while the block is in cache (the Monte Carlo does, chunk by chunk).

/// One block's part of the first pass ([`first_pass_of`]): its Neumaier
/// pair, extremes with their first indices, finite range, +∞ count.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Block {
    pub(super) sum: (f64, f64),
    pub(super) min: (f64, usize),
    pub(super) max: (f64, usize),
    pub(super) finite: (f64, f64),
    pub(super) infinite: usize,
}

/// The first pass over block `part` (of [`BLOCK`] values, the last one
/// shorter) that starts at index `offset`: what [`summarize_blocks`] reads,
/// so that a producer can compute it while the block is in cache (the
/// Monte Carlo does, per chunk).
pub fn first_pass_of(part: &[f64], offset: usize) -> Block {
    crate::simd::run!(first_pass(part, offset, neumaier(part.iter().copied())))
}

/// [`first_pass_of`] of the blocks `parts` (of equal length, all starting
/// at index `offset`: one chunk of several columns), their sums computed
/// side by side, four columns a step in SIMD lanes — each lane the
/// sequential sum of its column, so the same bits.
pub fn first_passes(parts: &[&[f64]], offset: usize) -> Vec<Block> {
    crate::simd::run!({
        let mut sums = Vec::with_capacity(parts.len());
        for group in parts.chunks(4) {
            // A group of fewer than four repeats its first column.
            let columns: [&[f64]; 4] = std::array::from_fn(|k| *group.get(k).unwrap_or(&group[0]));
            sums.extend_from_slice(&neumaier4(columns)[..group.len()]);
        }
        // A loop, not an iterator chain: its closure would be compiled
        // outside this SIMD level.
        let mut blocks = Vec::with_capacity(parts.len());
        for (part, sum) in parts.iter().zip(sums) {
            blocks.push(first_pass(part, offset, sum));
        }
        blocks
    })
}

/// [`neumaier`] of four columns of equal length at once.
#[inline(always)]
fn neumaier4(columns: [&[f64]; 4]) -> [(f64, f64); 4] {
    let n = columns[0].len();
    let columns = columns.map(|c| &c[..n]);
    let (mut s, mut c) = ([0.0f64; 4], [0.0f64; 4]);
    for r in 0..n {
        for k in 0..4 {
            let v = columns[k][r];
            let t = s[k] + v;
            c[k] += if s[k].abs() >= v.abs() {
                (s[k] - t) + v
            } else {
                (v - t) + s[k]
            };
            s[k] = t;
        }
    }
    std::array::from_fn(|k| (s[k], c[k]))
}

/// The extremes (first index, strict comparisons) and infinite count of
/// one block starting at index `offset`, whose Neumaier pair is `sum`.
#[inline(always)]
fn first_pass(part: &[f64], offset: usize, sum: (f64, f64)) -> Block {
    // The common case, every value finite: the extremes' values by lanes
    // of strict comparisons (which vectorise), then the first index of
    // each (the first value equal to the least one is the one strict
    // comparisons in index order keep; it is reported, so a −0 keeps its
    // sign). A NaN is skipped by the comparisons but poisons the sum; a
    // ±∞ is an extreme: either sends the block to the loop below.
    let (lo, hi) = extremes(part);
    let plain = lo.is_finite() && hi.is_finite() && !(sum.0.is_nan() || sum.1.is_nan());
    if plain {
        let (i, j) = (first_equal(part, lo), first_equal(part, hi));
        return Block {
            sum,
            min: (part[i], offset + i),
            max: (part[j], offset + j),
            finite: (part[i], part[j]),
            infinite: 0,
        };
    }
    let mut b = Block {
        sum,
        min: (part[0], offset),
        max: (part[0], offset),
        finite: (f64::INFINITY, f64::NEG_INFINITY),
        infinite: 0,
    };
    for (r, &v) in part.iter().enumerate() {
        if v < b.min.0 {
            b.min = (v, offset + r);
        }
        if v > b.max.0 {
            b.max = (v, offset + r);
        }
        if v.is_infinite() {
            b.infinite += 1;
        } else {
            b.finite = (b.finite.0.min(v), b.finite.1.max(v));
        }
    }
    b
}

/// Values per lane group of [`extremes`] and [`first_equal`].
const LANES: usize = 8;

/// The least and greatest of the non-NaN values of `part` (+∞, −∞ when
/// there is none).
#[inline(always)]
fn extremes(part: &[f64]) -> (f64, f64) {
    let (mut lo, mut hi) = ([f64::INFINITY; LANES], [f64::NEG_INFINITY; LANES]);
    let mut groups = part.chunks_exact(LANES);
    for g in &mut groups {
        for k in 0..LANES {
            lo[k] = if g[k] < lo[k] { g[k] } else { lo[k] };
            hi[k] = if g[k] > hi[k] { g[k] } else { hi[k] };
        }
    }
    for &v in groups.remainder() {
        lo[0] = if v < lo[0] { v } else { lo[0] };
        hi[0] = if v > hi[0] { v } else { hi[0] };
    }
    let pick = |a: [f64; LANES], better: fn(f64, f64) -> bool| {
        a.into_iter()
            .fold(a[0], |m, v| if better(v, m) { v } else { m })
    };
    (pick(lo, |v, m| v < m), pick(hi, |v, m| v > m))
}

/// The first index of a value of `part` equal to `x` (which is one).
#[inline(always)]
fn first_equal(part: &[f64], x: f64) -> usize {
    let mut groups = part.chunks_exact(LANES);
    for (g, group) in (&mut groups).enumerate() {
        if group.iter().fold(false, |any, &v| any | (v == x)) {
            return g * LANES + group.iter().position(|&v| v == x).unwrap_or(0);
        }
    }
    let rest = part.len() - groups.remainder().len();
    rest + groups.remainder().iter().position(|&v| v == x).unwrap_or(0)
}

/// Σ of `values` with Neumaier's compensation (error ≈ ε·Σ|x|, not N·ε).
pub fn compensated_sum(values: impl Iterator<Item = f64>) -> f64 {
    let (s, c) = neumaier(values);
    s + c
}

/// Neumaier's running sum and compensation of `values`.
#[inline(always)]
pub(super) fn neumaier(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut s, mut c) = (0.0f64, 0.0f64);
    for v in values {
        let t = s + v;
        c += if s.abs() >= v.abs() {
            (s - t) + v
        } else {
            (v - t) + s
        };
        s = t;
    }
    (s, c)
}

/// The sum of blocks' (sum, compensation) pairs, in order, by the same rule:
/// one block gives its s + c exactly (module doc).
pub(super) fn combine(blocks: impl Iterator<Item = (f64, f64)>) -> f64 {
    compensated_sum(blocks.flat_map(|(s, c)| [s, c]))
}
