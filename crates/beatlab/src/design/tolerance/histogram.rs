//! The histogram of [`super::statistics::summarize`] without a division per
//! value: its counts read off the fine counts the quantiles' selection
//! makes anyway (`order.rs`), exactly.
//!
//! ```text
//! coarse(x) = min(⌊(x − lo)/w⌋, B − 1),   w = (hi − lo)/B        (the histogram's bin, B bins)
//! fine(x)   = min(round((x − lo)·F/(hi − lo)), F − 1)             (order.rs's bin, F ≈ N/256)
//! ```
//!
//! Both are non-decreasing in x. Each boundary b = 1 … B − 1 of the
//! histogram is the least float x_b ∈ [lo, hi] with coarse(x_b) ≥ b, found
//! by bisection over the floats' order (≤ 64 steps). A fine bin f holds
//! values on both sides of x_b exactly when fine(x_b⁻) = fine(x_b) = f
//! (x_b⁻ the float before x_b): it *straddles* b. Every other fine bin
//! lies inside one histogram bin, #{b : fine(x_b) ≤ f}, and adds its count
//! there; a straddling bin's values (≈ N/F each, at most B − 1 bins) are
//! gathered by the selection's pass and counted one by one by coarse(x).
//! So the counts are the direct ones bit for bit (integers), whatever the
//! two binnings, at ≈ B·64 evaluations of coarse instead of N.

use super::order::Bins;

/// The histogram's bins over [lo, hi] (module doc).
#[derive(Debug, Clone, Copy)]
pub(super) struct Coarse {
    pub lo: f64,
    pub hi: f64,
    pub width: f64,
    pub bins: usize,
}

impl Coarse {
    /// coarse(x) of finite x ∈ [lo, hi].
    #[inline(always)]
    pub fn index(&self, v: f64) -> usize {
        (((v - self.lo) / self.width) as usize).min(self.bins - 1)
    }

    /// The bins + 1 edges, the last one hi exactly.
    pub fn edges(&self) -> Vec<f64> {
        (0..=self.bins)
            .map(|b| {
                if b == self.bins {
                    self.hi
                } else {
                    self.lo + b as f64 * self.width
                }
            })
            .collect()
    }
}

/// The fine bins' place in the histogram (module doc).
#[derive(Debug, Clone)]
pub(super) struct Split {
    /// Per fine bin: its histogram bin (meaningless where it straddles).
    pub bin_of: Vec<usize>,
    /// The fine bins that straddle a boundary, ascending.
    pub straddling: Vec<usize>,
}

/// The ordered key of a non-NaN float (−0 just before +0).
fn key(x: f64) -> u64 {
    let b = x.to_bits();
    if b >> 63 == 0 {
        b | 1 << 63
    } else {
        !b
    }
}

/// The float of a key.
fn unkey(k: u64) -> f64 {
    f64::from_bits(if k >> 63 == 1 { k & !(1 << 63) } else { !k })
}

impl Split {
    /// The split of `fine`'s bins by `coarse`'s boundaries (same lo < hi).
    pub fn new(coarse: &Coarse, fine: &Bins) -> Self {
        let mut straddling = Vec::new();
        let mut firsts = Vec::with_capacity(coarse.bins);
        let (lo, hi) = (key(coarse.lo), key(coarse.hi));
        for b in 1..coarse.bins {
            if coarse.index(coarse.hi) < b {
                break;
            }
            // coarse(lo) = 0 < b ≤ coarse(hi): bisect, coarse(a) < b ≤ coarse(z).
            let (mut a, mut z) = (lo, hi);
            while z - a > 1 {
                let m = a + (z - a) / 2;
                if coarse.index(unkey(m)) >= b {
                    z = m;
                } else {
                    a = m;
                }
            }
            let f = fine.index(unkey(z));
            if fine.index(unkey(z - 1)) == f && straddling.last() != Some(&f) {
                straddling.push(f);
            }
            firsts.push(f);
        }
        // bin_of[f] = #{b : fine(x_b) ≤ f}; `firsts` is non-decreasing.
        let mut bin_of = Vec::with_capacity(fine.count());
        let mut below = 0;
        for f in 0..fine.count() {
            while below < firsts.len() && firsts[below] <= f {
                below += 1;
            }
            bin_of.push(below);
        }
        Self { bin_of, straddling }
    }

    /// The histogram's counts from the fine `counts` and the values of the
    /// straddling bins (`gathered[k]`: those of `straddling[k]`).
    pub fn counts(&self, coarse: &Coarse, counts: &[usize], gathered: &[Vec<f64>]) -> Vec<u64> {
        let mut out = vec![0u64; coarse.bins];
        let mut next = self.straddling.iter().peekable();
        for (f, (&c, &b)) in counts.iter().zip(&self.bin_of).enumerate() {
            if next.peek() == Some(&&f) {
                next.next();
                continue;
            }
            out[b] += c as u64;
        }
        for &v in gathered.iter().flatten() {
            out[coarse.index(v)] += 1;
        }
        out
    }
}
