//! The statistics of one sampled quantity: mean, standard deviation,
//! quantiles, extremes and a histogram, computed in index order (so that
//! equal samples give equal bits).
//!
//! ```text
//! mean  x̄ = Σ x_i / N                         (Neumaier-compensated sum)
//! std   s = √( Σ (x_i − x̄)² / (N − 1) )       (two passes; 0 for N = 1)
//! standard error of the mean  s/√N
//! quantile Q(p), sorted x_(0) ≤ … ≤ x_(N−1):  h = (N − 1)·p,  Q = x_(⌊h⌋) + (h − ⌊h⌋)·(x_(⌊h⌋+1) − x_(⌊h⌋))
//! ```
//!
//! The quantile is Hyndman & Fan's definition 7 (numpy's and R's default,
//! `linear`): a bench or a user checking with `np.quantile` gets the same
//! number (to rounding). A quantity that is +∞ at some samples (T_b at a
//! coalescence) has no mean or standard deviation (`None`), its quantiles
//! are +∞ (`None`) past the finite ones, and the histogram counts the finite
//! samples, the infinite ones counted apart. The histogram has `bins` equal
//! bins over [min, max] of the finite samples (the last one closed; one bin
//! when min = max).
//!
//! Two implementations: [`statistics`] sorts (the reference, kept for the
//! tests and for small inputs); [`summarize`], what the Monte Carlo uses,
//! does not sort: the quantiles' order statistics are selected exactly
//! (`order.rs`), and the sums are Neumaier sums over fixed blocks of
//! [`BLOCK`] values in parallel, the blocks' (sum, compensation) pairs then
//! summed in order by the same rule. That is deterministic (the blocks do
//! not depend on the thread count), equals the sequential sum bit for bit
//! up to one block, and keeps its error bound: |error| ≤ 2ε·|Σx| +
//! O(Nε²)·Σ|x|. Its quantiles and histogram equal the reference's exactly.

use super::order::{add_counts, order_statistics, select, Bins};
use rayon::prelude::*;
use serde::Serialize;

/// The statistics of one quantity's samples (in the quantity's unit).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SampleStatistics {
    /// x̄; `None` when a sample is +∞.
    pub mean: Option<f64>,
    /// s (N − 1 in the denominator); `None` when a sample is +∞.
    pub std: Option<f64>,
    /// s/√N, the Monte Carlo error of the mean (1σ); `None` with `mean`.
    pub mean_standard_error: Option<f64>,
    /// The smallest sample.
    pub min: f64,
    /// The largest sample (`None`: +∞).
    pub max: Option<f64>,
    /// Q(p) at each requested p (definition 7; `None`: +∞).
    pub quantiles: Vec<QuantileValue>,
    /// The histogram of the finite samples.
    pub histogram: Histogram,
    /// Samples at which the quantity is +∞ (degenerate T_b).
    pub infinite_samples: u64,
}

/// One quantile.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct QuantileValue {
    /// p ∈ [0, 1].
    pub probability: f64,
    /// Q(p); `None` when +∞.
    pub value: Option<f64>,
}

/// Equal bins over [min, max].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Histogram {
    /// bins + 1 edges, ascending.
    pub edges: Vec<f64>,
    /// Samples per bin.
    pub counts: Vec<u64>,
}

/// The statistics of `values` (N ≥ 1, finite or +∞), at `probabilities`
/// (each in [0, 1]), with `bins` ≥ 1 histogram bins, by sorting (the
/// reference of [`summarize`]). `values` is sorted in place.
pub fn statistics(values: &mut [f64], probabilities: &[f64], bins: usize) -> SampleStatistics {
    let n = values.len();
    let infinite = values.iter().filter(|v| v.is_infinite()).count();
    let (mean, std) = if infinite == 0 {
        let mean = compensated_sum(values.iter().copied()) / n as f64;
        let ss = compensated_sum(values.iter().map(|v| (v - mean) * (v - mean)));
        let std = if n > 1 {
            (ss / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        (Some(mean), Some(std))
    } else {
        (None, None)
    };
    // In parallel; the order is unique under total_cmp (equal keys are equal bits).
    values.par_sort_unstable_by(f64::total_cmp);
    let finite = &values[..n - infinite];
    let max = values[n - 1];
    SampleStatistics {
        mean,
        std,
        mean_standard_error: std.map(|s| s / (n as f64).sqrt()),
        min: values[0],
        max: max.is_finite().then_some(max),
        quantiles: probabilities
            .iter()
            .map(|&p| {
                let v = quantile_sorted(values, p);
                QuantileValue {
                    probability: p,
                    value: v.is_finite().then_some(v),
                }
            })
            .collect(),
        histogram: histogram(finite, bins),
        infinite_samples: infinite as u64,
    }
}

/// Q(p) of sorted `x` (definition 7).
pub fn quantile_sorted(x: &[f64], p: f64) -> f64 {
    let (lo, hi, h) = quantile_ranks(x.len(), p);
    interpolate(x[lo], x[hi], h, lo)
}

/// The ranks ⌊h⌋ and min(⌊h⌋ + 1, N − 1) definition 7 reads, and h = (N − 1)·p.
fn quantile_ranks(n: usize, p: f64) -> (usize, usize, f64) {
    let h = (n - 1) as f64 * p;
    let lo = h.floor() as usize;
    (lo, (lo + 1).min(n - 1), h)
}

/// Definition 7 between the order statistics a = x_(lo) ≤ b = x_(lo+1).
fn interpolate(a: f64, b: f64, h: f64, lo: usize) -> f64 {
    if a == b || b.is_infinite() && h == lo as f64 {
        return a;
    }
    a + (h - lo as f64) * (b - a)
}

/// Values per block of [`summarize`]'s sums.
pub const BLOCK: usize = 4096;

/// [`statistics`] without sorting, and the indices of the first smallest
/// and the first largest value (module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// The statistics; their quantiles and histogram are [`statistics`]'s.
    pub statistics: SampleStatistics,
    /// The index of the first smallest value.
    pub argmin: usize,
    /// The index of the first largest value (+∞ counts as largest).
    pub argmax: usize,
}

/// One block's part of the first pass.
#[derive(Debug, Clone, Copy)]
struct Block {
    sum: (f64, f64),
    min: (f64, usize),
    max: (f64, usize),
    finite: (f64, f64),
    infinite: usize,
}

/// The statistics of `values` (N ≥ 1, finite or +∞) at `probabilities`
/// (each in [0, 1]) with `bins` ≥ 1 histogram bins, without sorting: a
/// first pass (sums, extremes), a second (the squared deviations, the
/// histogram, the counts of the selection's bins), the selection's gathering.
pub fn summarize(values: &[f64], probabilities: &[f64], bins: usize) -> Summary {
    let n = values.len();
    let blocks: Vec<Block> = values
        .par_chunks(BLOCK)
        .enumerate()
        .map(|(b, part)| crate::simd::run!(first_pass(part, b * BLOCK)))
        .collect();
    let mut total = blocks[0];
    for b in &blocks[1..] {
        if b.min.0 < total.min.0 {
            total.min = b.min;
        }
        if b.max.0 > total.max.0 {
            total.max = b.max;
        }
        total.finite = (
            total.finite.0.min(b.finite.0),
            total.finite.1.max(b.finite.1),
        );
        total.infinite += b.infinite;
    }
    let infinite = total.infinite;
    let finite = n - infinite;
    let (lo, hi) = total.finite;
    let mean = (infinite == 0).then(|| combine(blocks.iter().map(|b| b.sum)) / n as f64);
    let spread = lo < hi;
    let coarse = Coarse {
        lo,
        width: (hi - lo) / bins as f64,
        bins,
    };
    let fine = Bins::new(lo, hi, finite);
    let second = values
        .par_chunks(BLOCK)
        .enumerate()
        .fold(
            || Second::new(spread, bins, fine.count()),
            |mut acc, (b, part)| {
                crate::simd::run!(acc.add(b, part, mean, spread.then_some((&coarse, &fine))));
                acc
            },
        )
        .reduce(|| Second::new(spread, bins, fine.count()), Second::join);
    let std = mean.map(|_| {
        let mut squares = second.squares;
        squares.sort_unstable_by_key(|s| s.0);
        let ss = combine(squares.into_iter().map(|s| s.1));
        if n > 1 {
            (ss / (n - 1) as f64).sqrt()
        } else {
            0.0
        }
    });
    let ranks: Vec<(usize, usize, f64)> = probabilities
        .iter()
        .map(|&p| quantile_ranks(n, p))
        .collect();
    let wanted: Vec<usize> = ranks.iter().flat_map(|&(a, b, _)| [a, b]).collect();
    let x = if spread {
        select(values, &fine, &second.fine, infinite, &wanted)
    } else {
        order_statistics(values, lo, hi, infinite, &wanted)
    };
    let quantiles = probabilities
        .iter()
        .zip(&ranks)
        .zip(x.chunks_exact(2))
        .map(|((&p, &(k, _, h)), ab)| {
            let v = interpolate(ab[0], ab[1], h, k);
            QuantileValue {
                probability: p,
                value: v.is_finite().then_some(v),
            }
        })
        .collect();
    let histogram = if spread {
        Histogram {
            edges: edges(lo, hi, bins, coarse.width),
            counts: second.coarse,
        }
    } else if finite > 0 {
        Histogram {
            edges: vec![lo, hi],
            counts: vec![finite as u64],
        }
    } else {
        histogram(&[], bins)
    };
    let max = total.max.0;
    Summary {
        statistics: SampleStatistics {
            mean,
            std,
            mean_standard_error: std.map(|s| s / (n as f64).sqrt()),
            min: total.min.0,
            max: max.is_finite().then_some(max),
            quantiles,
            histogram,
            infinite_samples: infinite as u64,
        },
        argmin: total.min.1,
        argmax: total.max.1,
    }
}

/// The histogram's bins: [`histogram`]'s formula.
#[derive(Debug, Clone, Copy)]
struct Coarse {
    lo: f64,
    width: f64,
    bins: usize,
}

impl Coarse {
    #[inline(always)]
    fn index(&self, v: f64) -> usize {
        (((v - self.lo) / self.width) as usize).min(self.bins - 1)
    }
}

/// The second pass's accumulator: per block its squared deviations' sum
/// (block index, Neumaier pair), the histogram and the selection's counts.
struct Second {
    squares: Vec<(usize, (f64, f64))>,
    coarse: Vec<u64>,
    fine: Vec<usize>,
}

impl Second {
    fn new(spread: bool, bins: usize, fine: usize) -> Self {
        Self {
            squares: Vec::new(),
            coarse: vec![0; if spread { bins } else { 0 }],
            fine: vec![0; if spread { fine } else { 0 }],
        }
    }

    /// Block `b`'s squared deviations from `mean` and its counts in `bins`.
    #[inline(always)]
    fn add(&mut self, b: usize, part: &[f64], mean: Option<f64>, bins: Option<(&Coarse, &Bins)>) {
        if let Some(mean) = mean {
            let squares = neumaier(part.iter().map(|v| (v - mean) * (v - mean)));
            self.squares.push((b, squares));
        }
        if let Some((coarse, fine)) = bins {
            for &v in part {
                if v.is_finite() {
                    self.coarse[coarse.index(v)] += 1;
                    self.fine[fine.index(v)] += 1;
                }
            }
        }
    }

    fn join(mut self, other: Self) -> Self {
        self.squares.extend(other.squares);
        self.coarse
            .iter_mut()
            .zip(other.coarse)
            .for_each(|(a, b)| *a += b);
        self.fine = add_counts(self.fine, other.fine);
        self
    }
}

/// The Neumaier sum, extremes (first index, strict comparisons) and
/// infinite count of one block starting at index `offset`.
#[inline(always)]
fn first_pass(part: &[f64], offset: usize) -> Block {
    let mut b = Block {
        sum: neumaier(part.iter().copied()),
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

/// The bins + 1 edges of [lo, hi], the last one hi exactly.
fn edges(lo: f64, hi: f64, bins: usize, width: f64) -> Vec<f64> {
    (0..=bins)
        .map(|b| if b == bins { hi } else { lo + b as f64 * width })
        .collect()
}

/// The histogram of sorted finite `x` in `bins` equal bins.
fn histogram(x: &[f64], bins: usize) -> Histogram {
    let (Some(&lo), Some(&hi)) = (x.first(), x.last()) else {
        return Histogram {
            edges: Vec::new(),
            counts: Vec::new(),
        };
    };
    if lo == hi {
        return Histogram {
            edges: vec![lo, hi],
            counts: vec![x.len() as u64],
        };
    }
    let width = (hi - lo) / bins as f64;
    let edges = edges(lo, hi, bins, width);
    let mut counts = vec![0u64; bins];
    for &v in x {
        let b = (((v - lo) / width) as usize).min(bins - 1);
        counts[b] += 1;
    }
    Histogram { edges, counts }
}

/// Σ of `values` with Neumaier's compensation (error ≈ ε·Σ|x|, not N·ε).
pub fn compensated_sum(values: impl Iterator<Item = f64>) -> f64 {
    let (s, c) = neumaier(values);
    s + c
}

/// Neumaier's running sum and compensation of `values`.
#[inline(always)]
fn neumaier(values: impl Iterator<Item = f64>) -> (f64, f64) {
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
fn combine(blocks: impl Iterator<Item = (f64, f64)>) -> f64 {
    compensated_sum(blocks.flat_map(|(s, c)| [s, c]))
}
