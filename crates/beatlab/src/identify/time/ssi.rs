//! Covariance-driven stochastic subspace identification on an ambient record.
//!
//! Under white-noise excitation the output correlations of a linear system
//! are R_k = E[y_{t+k} y_tᵀ] = C A^{k−1} G (k ≥ 1, G = E[x_{t+1} y_tᵀ]). They
//! are estimated from the record with s = N − 2r terms each,
//!
//! ```text
//! R̂_k = (1/s) Σ_{t<s} y_{t+k} y_tᵀ = P_kᵀ / s      (k = 0 … 2r, [`super::lags`])
//! ```
//!
//! and arranged in the block Hankel matrix of correlations (the block
//! Toeplitz matrix of the literature with its block columns reversed; the
//! same singular values) H₀, block (i, j) = R̂_{i+j+1}, = O_r C_r, and its
//! shift H₁, block (i, j) = R̂_{i+j+2}, = O_r A C_r (i, j = 0 … r − 1).
//! H₀ is only rm × rm: its SVD is taken directly (faer), and the
//! realisation ([`super::realise`]) is the same as ERA's.
//!
//! Noise floor: the correlation coefficients R̂_k,ij/√(R̂_0,ii R̂_0,jj) of a
//! white record (k ≥ 1) are estimates of 0 with standard deviation 1/√s, so
//! the normalised H̃₀ = W H₀ W (W = I_r ⊗ diag(R̂_0)^−½) is a random rm × rm
//! matrix whose largest singular value is ≈ 2√(rm/s) (the semicircle's
//! edge). A direction is significant when its σ̃ exceeds 4√(rm/s).
//! Measured (scaled by √(R̂_0,11 R̂_0,22 / s) instead of W, the same for
//! equal channels): a white 2-channel record (s = 2·10⁴, rm = 80) has its
//! largest at 1.1× the edge (threshold 2×); the paper's ambient response at
//! 40 dB (s = 2·10⁵) its 4 modal directions at 87–1500× the edge, its
//! largest noise direction at 0.7×.
//!
//! A DC offset in the record adds the same matrix to every R̂_k: a real pole
//! at μ = 1 (0 Hz), which the diagram drops with the other real poles.

use super::lags::lag_products;
use super::realise::Realisation;
use crate::error::IdentifyError;
use faer::Mat;

/// The lag products [P_0 … P_2r] (m × (2r + 1)m, [`super::lags`]) of
/// `data` (row-major N × m) with s = N − 2r terms each. They add over
/// disjoint ranges of terms: those of the sub-records
/// `data[a·m .. (b + 2r)·m]` (terms a … b − 1) sum to these.
pub fn gram(data: &[f64], m: usize, r: usize) -> [Mat<f64>; 1] {
    [lag_products(data, m, 2 * r)]
}

/// The realisation from the lag products `[P]` of `s` terms with `r` block
/// rows and `m` channels; keeps `k` singular triplets.
///
/// # Errors
/// [`IdentifyError::Decomposition`] if the SVD of H₀ fails.
pub fn realise(
    lags: &[Mat<f64>],
    s: usize,
    m: usize,
    k: usize,
    rate_hz: f64,
) -> Result<Realisation, IdentifyError> {
    let p = &lags[0];
    let r = (p.ncols() / m - 1) / 2;
    let s = s as f64;
    // R̂_k[(i, j)] = P_k[(j, i)] / s.
    let rm = r * m;
    let hankel = |shift: usize| {
        Mat::<f64>::from_fn(rm, rm, |row, col| {
            let (bi, i) = (row / m, row % m);
            let (bj, j) = (col / m, col % m);
            let lag = bi + bj + shift;
            p[(j, lag * m + i)] / s
        })
    };
    let h0 = hankel(1);
    let h1 = hankel(2);
    let svd = h0.thin_svd().map_err(|_| IdentifyError::Decomposition {
        what: "singular values of the correlation Hankel matrix",
        order: k,
    })?;
    let k = k.min(rm);
    let u = svd.U().subcols(0, k).to_owned();
    let v = svd.V().subcols(0, k).to_owned();
    let sigma: Vec<f64> = (0..k).map(|i| svd.S().column_vector()[i]).collect();
    let mm = u.transpose() * &h1 * &v;
    let w: Vec<f64> = (0..m)
        .map(|j| p[(j, j)].max(f64::MIN_POSITIVE).sqrt().recip() * s.sqrt())
        .collect();
    let normalised = Mat::<f64>::from_fn(rm, rm, |i, j| w[i % m] * h0[(i, j)] * w[j % m]);
    let threshold = 4.0 * (rm as f64 / s).sqrt();
    let significant = normalised
        .singular_values()
        .map_err(|_| IdentifyError::Decomposition {
            what: "singular values of the normalised correlation Hankel matrix",
            order: k,
        })?
        .iter()
        .filter(|v| **v > threshold)
        .count();
    Ok(Realisation {
        u,
        sigma,
        m: mm,
        channels: m,
        rate_hz,
        floor: rm as f64 * f64::EPSILON,
        significant,
    })
}
