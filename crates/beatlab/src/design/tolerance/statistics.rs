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
//! O(Nε²)·Σ|x|. Its quantiles and histogram equal the reference's exactly
//! (the histogram read off the selection's counts, `histogram.rs`).

use super::blocks::{combine, neumaier};
pub use super::blocks::{compensated_sum, first_pass_of, Block};
use super::histogram::{Coarse, Split};
use super::order::{add_counts, for_each_bin, order_statistics, select_with, Bins};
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

/// The statistics of `values` (N ≥ 1, finite or +∞) at `probabilities`
/// (each in [0, 1]) with `bins` ≥ 1 histogram bins, without sorting: a
/// first pass (sums, extremes: `blocks.rs`), a second (the squared
/// deviations, the counts of the selection's bins), the selection's
/// gathering, which also gathers what the histogram needs (`histogram.rs`).
pub fn summarize(values: &[f64], probabilities: &[f64], bins: usize) -> Summary {
    let blocks: Vec<Block> = values
        .par_chunks(BLOCK)
        .enumerate()
        .map(|(b, part)| first_pass_of(part, b * BLOCK))
        .collect();
    summarize_blocks(values, &blocks, probabilities, bins)
}

/// [`summarize`] with the first pass already made: `blocks[b]` is
/// [`first_pass_of`] of `values`' block b (every block, in order).
pub fn summarize_blocks(
    values: &[f64],
    blocks: &[Block],
    probabilities: &[f64],
    bins: usize,
) -> Summary {
    let n = values.len();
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
        hi,
        width: (hi - lo) / bins as f64,
        bins,
    };
    let fine = Bins::new(lo, hi, finite);
    let second = values
        .par_chunks(BLOCK)
        .enumerate()
        .fold(
            || Second::new(spread, fine.count()),
            |mut acc, (b, part)| {
                crate::simd::run!(acc.add(b, part, mean, spread.then_some(&fine)));
                acc
            },
        )
        .reduce(|| Second::new(spread, fine.count()), Second::join);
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
    let (x, coarse_counts) = if spread {
        let split = Split::new(&coarse, &fine);
        let (x, gathered) = select_with(
            values,
            &fine,
            &second.fine,
            infinite,
            &wanted,
            &split.straddling,
        );
        (x, split.counts(&coarse, &second.fine, &gathered))
    } else {
        let x = order_statistics(values, lo, hi, infinite, &wanted);
        (x, Vec::new())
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
            edges: coarse.edges(),
            counts: coarse_counts,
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

/// The second pass's accumulator: per block its squared deviations' sum
/// (block index, Neumaier pair), and the selection's fine counts.
struct Second {
    squares: Vec<(usize, (f64, f64))>,
    fine: Vec<usize>,
}

impl Second {
    fn new(spread: bool, fine: usize) -> Self {
        Self {
            squares: Vec::new(),
            fine: vec![0; if spread { fine } else { 0 }],
        }
    }

    /// Block `b`'s squared deviations from `mean` and its counts in `fine`.
    #[inline(always)]
    fn add(&mut self, b: usize, part: &[f64], mean: Option<f64>, fine: Option<&Bins>) {
        if let Some(mean) = mean {
            let squares = neumaier(part.iter().map(|v| (v - mean) * (v - mean)));
            self.squares.push((b, squares));
        }
        if let Some(fine) = fine {
            let counts = &mut self.fine[..];
            for_each_bin(fine, part, |v, i| counts[i] += v.is_finite() as usize);
        }
    }

    fn join(mut self, other: Self) -> Self {
        self.squares.extend(other.squares);
        self.fine = add_counts(self.fine, other.fine);
        self
    }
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
    let coarse = Coarse {
        lo,
        hi,
        width: (hi - lo) / bins as f64,
        bins,
    };
    let mut counts = vec![0u64; bins];
    for &v in x {
        counts[coarse.index(v)] += 1;
    }
    Histogram {
        edges: coarse.edges(),
        counts,
    }
}
