//! Exact order statistics of a large sample without sorting it: the k-th
//! smallest values x_(k) that the quantiles (definition 7, `statistics.rs`)
//! interpolate between.
//!
//! Why not a sort: the Monte Carlo's quantiles need a handful of ranks of
//! each column of 10⁶ values, and a sort of the column was most of the
//! run's time. Instead, for values whose finite ones lie in [lo, hi]:
//!
//! ```text
//! bin(x) = min(round((x − lo)·B/(hi − lo)), B − 1)      (B = [`bins_for`] bins)
//! ```
//!
//! is non-decreasing in x (each floating-point step is monotone), so the
//! bins split the sorted order into consecutive runs. One pass counts the
//! values per bin; the cumulative counts give, for each wanted rank, its
//! bin and its rank inside the bin; a second pass gathers the values of
//! those few bins, and `select_nth_unstable_by(f64::total_cmp)` picks the
//! rank inside each. The result is the value a full sort under
//! `f64::total_cmp` puts at that rank — exactly, whatever the bins: their
//! width only sets how many values the second pass gathers. +∞ values sort
//! after every finite one: a rank past the finite values is +∞.
//!
//! Both passes run over fixed chunks in parallel; the counts are integers
//! and a rank's value does not depend on the order values are gathered in,
//! so the result is the same for any number of threads.

use rayon::prelude::*;

/// Values per parallel task.
const CHUNK: usize = 1 << 14;
/// 2⁵²: adding it to t ∈ [0, 2⁵¹) rounds t to an integer.
const TWO_52: f64 = 4_503_599_627_370_496.0;

/// Bins of the counting pass for `n` values: about 256 values per bin,
/// between 64 and 65 536 bins.
pub fn bins_for(n: usize) -> usize {
    (n / 256).clamp(64, 1 << 16)
}

/// The counting bins over [lo, hi] (module doc).
#[derive(Debug, Clone, Copy)]
pub struct Bins {
    lo: f64,
    scale: f64,
    count: usize,
}

impl Bins {
    /// [`bins_for`]`(finite)` bins over [lo, hi], lo < hi (one bin when
    /// the width overflows).
    pub fn new(lo: f64, hi: f64, finite: usize) -> Self {
        let count = bins_for(finite);
        let scale = count as f64 / (hi - lo);
        if scale.is_finite() {
            Self { lo, scale, count }
        } else {
            Self {
                lo,
                scale: 0.0,
                count: 1,
            }
        }
    }

    /// The number of bins.
    pub fn count(&self) -> usize {
        self.count
    }

    /// The bin of finite x ∈ [lo, hi]: non-decreasing in x.
    #[inline(always)]
    pub fn index(&self, x: f64) -> usize {
        // t ∈ [0, B(1 + ε)] rounded to an integer by adding 2⁵²: its bits
        // minus those of 2⁵² are round(t) (monotone, no conversion).
        let t = (x - self.lo) * self.scale + TWO_52;
        (t.to_bits().wrapping_sub(TWO_52.to_bits()) as usize).min(self.count - 1)
    }
}

/// x_(k) for each rank k in `ranks` (0-based, each < `values.len()`) of
/// `values`: finite values in [`lo`, `hi`] (their least and greatest) and
/// `infinite` values +∞ (no NaN).
pub fn order_statistics(
    values: &[f64],
    lo: f64,
    hi: f64,
    infinite: usize,
    ranks: &[usize],
) -> Vec<f64> {
    let finite = values.len() - infinite;
    if !(lo < hi) {
        return ranks
            .iter()
            .map(|&k| if k < finite { lo } else { f64::INFINITY })
            .collect();
    }
    let bins = Bins::new(lo, hi, finite);
    let counts = values
        .par_chunks(CHUNK)
        .fold(
            || vec![0usize; bins.count()],
            |mut c, part| {
                crate::simd::run!(count_into(&bins, part, &mut c));
                c
            },
        )
        .reduce(|| vec![0usize; bins.count()], add_counts);
    select(values, &bins, &counts, infinite, ranks)
}

/// Values per group of [`for_each_bin`]'s index buffer.
const GROUP: usize = 512;

/// `f(x, bins.index(x))` for every x of `part`, in order, the indices
/// computed a group at a time in a loop that vectorises. A non-finite x
/// gets some index < `bins.count()` (`f` tests finiteness itself).
#[inline(always)]
pub fn for_each_bin(bins: &Bins, part: &[f64], mut f: impl FnMut(f64, usize)) {
    let mut index = [0u32; GROUP];
    for group in part.chunks(GROUP) {
        let index = &mut index[..group.len()];
        for (i, &x) in index.iter_mut().zip(group) {
            // < count ≤ 2¹⁶ (`bins_for`), so u32 holds it.
            *i = bins.index(x) as u32;
        }
        for (&x, &i) in group.iter().zip(index.iter()) {
            f(x, i as usize);
        }
    }
}

/// Adds the finite values of `part` to their bins' `counts`.
#[inline(always)]
pub fn count_into(bins: &Bins, part: &[f64], counts: &mut [usize]) {
    for &x in part {
        if x.is_finite() {
            counts[bins.index(x)] += 1;
        }
    }
}

/// The element-wise sum of two count vectors.
pub fn add_counts(mut a: Vec<usize>, b: Vec<usize>) -> Vec<usize> {
    for (a, b) in a.iter_mut().zip(b) {
        *a += b;
    }
    a
}

/// x_(k) for each rank of `ranks` from the finite values' `counts` per bin
/// of `bins` (every finite value of `values` counted once): the values of
/// the bins holding the ranks gathered, then selected.
pub fn select(
    values: &[f64],
    bins: &Bins,
    counts: &[usize],
    infinite: usize,
    ranks: &[usize],
) -> Vec<f64> {
    select_with(values, bins, counts, infinite, ranks, &[]).0
}

/// [`select`], and the values of the bins `extra` (each bin's, in any
/// order) gathered by the same pass.
pub fn select_with(
    values: &[f64],
    bins: &Bins,
    counts: &[usize],
    infinite: usize,
    ranks: &[usize],
    extra: &[usize],
) -> (Vec<f64>, Vec<Vec<f64>>) {
    let bins = *bins;
    let finite = values.len() - infinite;
    let mut before = Vec::with_capacity(counts.len());
    let mut total = 0;
    for c in counts {
        before.push(total);
        total += c;
    }
    // Per finite rank: (its bin, its rank inside the bin).
    let place = |k: usize| {
        let i = before.partition_point(|&s| s <= k) - 1;
        (i, k - before[i])
    };
    // slot[bin]: where a wanted bin's values are gathered (NONE: not wanted).
    const NONE: u32 = u32::MAX;
    let mut slot = vec![NONE; counts.len()];
    let mut wanted = 0u32;
    let rank_bins = ranks.iter().filter(|&&k| k < finite).map(|&k| place(k).0);
    for i in rank_bins.chain(extra.iter().copied()) {
        if slot[i] == NONE {
            slot[i] = wanted;
            wanted += 1;
        }
    }
    let empty = || vec![Vec::new(); wanted as usize];
    let mut gathered = values
        .par_chunks(CHUNK)
        .fold(empty, |mut g, part| {
            crate::simd::run!(for_each_bin(&bins, part, |x, i| {
                let s = slot[i];
                if s != NONE && x.is_finite() {
                    g[s as usize].push(x);
                }
            }));
            g
        })
        .reduce(empty, |mut a, b| {
            for (a, b) in a.iter_mut().zip(b) {
                a.extend(b);
            }
            a
        });
    let x = ranks
        .iter()
        .map(|&k| {
            if k >= finite {
                return f64::INFINITY;
            }
            let (i, r) = place(k);
            *gathered[slot[i] as usize]
                .select_nth_unstable_by(r, f64::total_cmp)
                .1
        })
        .collect();
    let extra = extra
        .iter()
        .map(|&i| gathered[slot[i] as usize].clone())
        .collect();
    (x, extra)
}
