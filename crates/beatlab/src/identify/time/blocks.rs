//! The variance of the identified poles, estimated from independent blocks
//! of the record: the delete-a-block jackknife.
//!
//! Both methods reduce the record to a statistic that is a sum over time:
//! ERA the Gram matrices [G₀, G₁] of its Hankel matrix (a sum over the
//! Hankel columns), SSI-cov the lag products [P₀ … P₂ᵣ] (a sum over the
//! correlation terms). The s columns (terms) are split into K contiguous
//! blocks of equal length, S = Σ_g S_g, each S_g computed from its own
//! stretch of samples (consecutive stretches share only the L = r or 2r
//! samples of the lag window, ≤ 1/8 of a block by the rule below). A pole
//! θ (its undamped frequency |λ|/2π, its damping ratio −Re λ/|λ|) is
//! realised from the whole statistic and from each S − S_g, at the same
//! order:
//!
//! ```text
//! var θ ≈ (K − 1)/K · Σ_g (θ_(g) − θ̄)²,      θ̄ = (1/K) Σ_g θ_(g)
//! ```
//!
//! The blocks' noise is independent, so this is the grouped jackknife of a
//! smooth function of a sum of independent terms. Its delete-one form
//! matters for a free decay: the early blocks hold most of the signal (high
//! leverage), where the infinitesimal form (the derivative in each block's
//! weight) underestimates — measured on the paper's free decay at 40 dB
//! (24 seeds, K = 24): the RMS of (f̂ − f)/σ_f was 1.66 with the
//! infinitesimal form and 1.10 with this one (SSI-cov: 0.91 and 0.87).
//!
//! Validity: small errors (at 20 dB the poles no longer move linearly with
//! the noise), independent blocks (for an ambient record, blocks much
//! longer than the response's correlation time 1/(ζω): the rule below makes
//! them ≥ 8L samples, and a record should span many such times), and the
//! variance only (an estimator's bias, e.g. ERA's damping bias from white
//! measurement noise, is not in it). The relative standard error of the
//! estimate itself is ≈ 1/√(2(K − 1)), 13 % at K = 32. Checked by Monte
//! Carlo in `tests/identify_variance.rs`.
//!
//! Blocks: K = min([`MAX_BLOCKS`], ⌊s / 8L⌋); fewer than [`MIN_BLOCKS`] (a
//! short record) gives no estimate. Cost: the statistic's pass over the
//! samples as before (the blocks partition it), then K realisations and K
//! eigenvalue problems per order asked for — O(K((rm)³ + n³)), small beside
//! the pass for a long record.

use super::realise::Realisation;
use super::{era, ssi};
use crate::error::IdentifyError;
use crate::identify::Method;
use crate::linalg::Complex64;
use faer::Mat;
use rayon::prelude::*;
use std::f64::consts::TAU;

/// The most blocks a record is split into (32).
pub const MAX_BLOCKS: usize = 32;
/// The fewest blocks that give a variance estimate (8).
pub const MIN_BLOCKS: usize = 8;
/// The smallest block, in lag windows L (8).
pub const BLOCK_LAGS: usize = 8;

/// A method's statistic of a record, its blocks, and what realises it.
#[derive(Debug, Clone)]
pub struct Statistic {
    method: Method,
    /// The sum over all blocks (the record's statistic).
    total: Vec<Mat<f64>>,
    /// One per block, in time order; empty when the record is too short.
    parts: Vec<Vec<Mat<f64>>>,
    /// Columns (terms) of the statistic.
    columns: usize,
    channels: usize,
    keep: usize,
    rate_hz: f64,
}

/// σ of one pole's frequency (Hz) and damping ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoleSigma {
    /// σ of |λ|/2π, Hz.
    pub frequency_hz: f64,
    /// σ of −Re λ/|λ|.
    pub damping_ratio: f64,
}

/// The lag window L of a method with `r` block rows.
fn lag_window(method: Method, r: usize) -> usize {
    match method {
        Method::SsiCov => 2 * r,
        _ => r,
    }
}

fn gram_of(method: Method, data: &[f64], m: usize, r: usize) -> Vec<Mat<f64>> {
    match method {
        Method::SsiCov => Vec::from(ssi::gram(data, m, r)),
        _ => Vec::from(era::gram(data, m, r)),
    }
}

impl Statistic {
    /// The statistic of `data` (row-major N × m, N > L) for `method` with
    /// `r` block rows, keeping `keep` singular triplets when realised.
    pub fn new(
        method: Method,
        data: &[f64],
        m: usize,
        r: usize,
        keep: usize,
        rate_hz: f64,
    ) -> Self {
        let lag = lag_window(method, r);
        let columns = data.len() / m - lag;
        let edges = block_edges(columns, BLOCK_LAGS * lag);
        let (total, parts) = if edges.len() < MIN_BLOCKS + 1 {
            (gram_of(method, data, m, r), Vec::new())
        } else {
            let parts: Vec<Vec<Mat<f64>>> = edges
                .par_windows(2)
                .map(|w| gram_of(method, &data[w[0] * m..(w[1] + lag) * m], m, r))
                .collect();
            let mut total = parts[0].clone();
            for p in &parts[1..] {
                for (t, x) in total.iter_mut().zip(p) {
                    *t += x;
                }
            }
            (total, parts)
        };
        Self {
            method,
            total,
            parts,
            columns,
            channels: m,
            keep,
            rate_hz,
        }
    }

    /// The blocks K (0: the record is too short for an estimate).
    pub fn blocks(&self) -> usize {
        self.parts.len()
    }

    /// The realisation of `statistic` (the total, or a perturbed one).
    fn realise_from(&self, statistic: &[Mat<f64>]) -> Result<Realisation, IdentifyError> {
        match self.method {
            Method::SsiCov => ssi::realise(
                statistic,
                self.columns,
                self.channels,
                self.keep,
                self.rate_hz,
            ),
            _ => era::realise(
                statistic,
                self.columns,
                self.channels,
                self.keep,
                self.rate_hz,
            ),
        }
    }

    /// The record's realisation.
    ///
    /// # Errors
    /// [`IdentifyError::Decomposition`] if its decomposition fails.
    pub fn realise(&self) -> Result<Realisation, IdentifyError> {
        self.realise_from(&self.total)
    }

    /// σ of each requested pole `(order, λ)` (module doc); `None` for all
    /// without blocks, and for a pole whose perturbed counterpart is not
    /// unambiguous (a perturbed realisation of lower rank, or a nearest pole
    /// farther from λ than half the distance from λ to its nearest
    /// neighbour among the record's own poles of that order).
    pub fn sigmas(&self, requests: &[(usize, Complex64)]) -> Vec<Option<PoleSigma>> {
        let k = self.blocks();
        if k == 0 || requests.is_empty() {
            return vec![None; requests.len()];
        }
        let mut orders: Vec<usize> = requests.iter().map(|r| r.0).collect();
        orders.sort_unstable();
        orders.dedup();
        // Half the distance from each requested λ to its nearest neighbour
        // among the record's own poles of that order: the radius in which a
        // perturbed pole is λ's counterpart.
        let Ok(own) = self.realise() else {
            return vec![None; requests.len()];
        };
        let radius: Vec<f64> = requests
            .iter()
            .map(|&(n, lambda)| {
                let poles = own.poles(n).unwrap_or_default();
                let mut d: Vec<f64> = poles
                    .iter()
                    .map(|p| (p.lambda_rad_s - lambda).norm())
                    .collect();
                d.sort_by(f64::total_cmp);
                // d[0] is λ itself (≈ 0), d[1] its nearest neighbour.
                0.5 * d.get(1).copied().unwrap_or(f64::INFINITY)
            })
            .collect();
        // θ_(g) of each request: [g][request].
        let deleted: Vec<Vec<Option<(f64, f64)>>> = (0..k)
            .into_par_iter()
            .map(|g| {
                let rest: Vec<Mat<f64>> = self
                    .total
                    .iter()
                    .zip(&self.parts[g])
                    .map(|(t, p)| t - p)
                    .collect();
                self.perturbed_poles(&rest, &orders, requests, &radius)
            })
            .collect();
        (0..requests.len())
            .map(|q| {
                let (f, z): (Vec<f64>, Vec<f64>) = deleted
                    .iter()
                    .map(|d| d[q])
                    .collect::<Option<Vec<_>>>()?
                    .into_iter()
                    .unzip();
                Some(PoleSigma {
                    frequency_hz: jackknife_variance(&f).sqrt(),
                    damping_ratio: jackknife_variance(&z).sqrt(),
                })
            })
            .collect()
    }

    /// (f, ζ) of each request's counterpart in the realisation of `s`.
    fn perturbed_poles(
        &self,
        s: &[Mat<f64>],
        orders: &[usize],
        requests: &[(usize, Complex64)],
        radius: &[f64],
    ) -> Vec<Option<(f64, f64)>> {
        let Ok(real) = self.realise_from(s) else {
            return vec![None; requests.len()];
        };
        let rank = real.rank();
        let poles: Vec<Option<Vec<Complex64>>> = orders
            .iter()
            .map(|&n| {
                (n <= rank)
                    .then(|| real.poles(n).ok())
                    .flatten()
                    .map(|p| p.iter().map(|p| p.lambda_rad_s).collect())
            })
            .collect();
        requests
            .iter()
            .zip(radius)
            .map(|(&(n, lambda), &radius)| {
                let at = orders.binary_search(&n).ok()?;
                let candidates = poles[at].as_ref()?;
                let l = candidates
                    .iter()
                    .filter(|l| l.im > 0.0 && l.is_finite())
                    .min_by(|a, b| (**a - lambda).norm().total_cmp(&(**b - lambda).norm()))?;
                ((l - lambda).norm() < radius).then(|| (l.norm() / TAU, -l.re / l.norm()))
            })
            .collect()
    }
}

/// The blocks' column edges 0 = c₀ < c₁ < … < c_K = `columns`: K equal
/// blocks of at least `shortest` columns, K ≤ [`MAX_BLOCKS`].
fn block_edges(columns: usize, shortest: usize) -> Vec<usize> {
    let k = (columns / shortest.max(1)).clamp(1, MAX_BLOCKS);
    (0..=k).map(|g| g * columns / k).collect()
}

/// (K − 1)/K · Σ (θ_g − θ̄)² of the K delete-one estimates θ_g.
fn jackknife_variance(theta: &[f64]) -> f64 {
    let k = theta.len() as f64;
    let mean = theta.iter().sum::<f64>() / k;
    (k - 1.0) / k * theta.iter().map(|t| (t - mean).powi(2)).sum::<f64>()
}
