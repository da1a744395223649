//! The Eigensystem Realization Algorithm on a free-decay record, through the
//! Gram matrices of the block Hankel matrix (never formed).
//!
//! A free decay of a linear system is y_t = C Aᵗ x₀, so the block Hankel
//! matrix of r block rows and s = N − r columns, block (i, k) = y_{i+k},
//! factors as H₀ = O_r X (observability × states) and its shift H₁
//! (block (i, k) = y_{i+1+k}) as O_r A X. With the Gram matrices
//!
//! ```text
//! G₀ = H₀ H₀ᵀ = U Σ² Uᵀ   (rm × rm),    G₁ = H₁ H₀ᵀ   (rm × rm)
//! V_n = H₀ᵀ U_n Σ_n⁻¹   ⇒   U_nᵀ H₁ V_n = (Uᵀ G₁ U Σ⁻¹)_{n×n}
//! ```
//!
//! so A_n = Σ_n^−½ U_nᵀ H₁ V_n Σ_n^−½ exactly as from the SVD of H₀ (the
//! right singular vectors, s × n with s ≈ N, are never needed). The blocks of
//! G₀ and G₁ are Q(a, b) = Σ_{k<s} y_{a+k} y_{b+k}ᵀ for 0 ≤ a, b ≤ r: the lag
//! products P_d = Q(0, d) ([`super::lags`]) and the exact edge recurrence
//!
//! ```text
//! Q(a + 1, a + 1 + d) = Q(a, a + d) − y_a y_{a+d}ᵀ + y_{a+s} y_{a+s+d}ᵀ
//! ```
//!
//! Cost: 2(r + 1)m²s flops for the lags, O(r²m²) for the recurrence,
//! O((rm)³) for the eigendecomposition — against 2(rm)²s for a textbook SVD
//! of H₀ (r·m ≈ 2·order: ≈ 10× fewer flops at m = 8, and no rm × s copy).
//!
//! Noise floor: for a white record of variance v, G₀/s has its
//! eigenvalues in v(1 ± √c)², c = rm/s (Marchenko–Pastur). The floor is the
//! median of the lower half of G₀'s eigenvalues (the noise directions, as
//! r·m ≥ 2·n_max); a direction is significant when its eigenvalue exceeds
//! (1 + 4√c)² times it. Measured: a white 2-channel record (s = 2·10⁴,
//! rm = 80) has its largest at 1.20× the floor (threshold 1.57×); the
//! paper's free decay at 20 dB, its 4 modal directions at 1700–7800×.
//!
//! Accuracy: G₀'s eigenvalues are σ²: singular values below ≈ √(rm·ε)·σ₁
//! (1.3·10⁻⁷·σ₁ at rm = 80) are lost in rounding, so the realisation's floor
//! is that; a measured record's noise floor (20–60 dB SNR: 10⁻¹…10⁻³·σ₁) is
//! far above it.

use super::lags::{add_outer, lag_products};
use super::realise::Realisation;
use crate::error::IdentifyError;
use crate::linalg::symmetric_eigen;
use faer::Mat;

/// The Gram matrices [G₀, G₁] (each rm × rm) of the Hankel matrix of
/// `data` (row-major N × m) with `r` block rows and its s = N − r columns
/// (module doc). They add over disjoint column ranges: the Gram matrices of
/// the sub-records `data[a·m .. (b + r)·m]` (columns a … b − 1) sum to these.
pub fn gram(data: &[f64], m: usize, r: usize) -> [Mat<f64>; 2] {
    let n = data.len() / m;
    let s = n - r;
    let p = lag_products(data, m, r);
    // q[a][d] = Q(a, a + d), a + d ≤ r.
    let mut q: Vec<Vec<Mat<f64>>> = Vec::with_capacity(r + 1);
    q.push(
        (0..=r)
            .map(|d| p.submatrix(0, d * m, m, m).to_owned())
            .collect(),
    );
    for a in 0..r {
        let next: Vec<Mat<f64>> = (0..r - a)
            .map(|d| {
                let mut b = q[a][d].clone();
                add_outer(&mut b, data, m, (a, a + d), -1.0, (0, 0));
                add_outer(&mut b, data, m, (a + s, a + s + d), 1.0, (0, 0));
                b
            })
            .collect();
        q.push(next);
    }
    let block = |a: usize, b: usize| -> Mat<f64> {
        if a <= b {
            q[a][b - a].clone()
        } else {
            q[b][a - b].transpose().to_owned()
        }
    };
    let rm = r * m;
    let mut g0 = Mat::<f64>::zeros(rm, rm);
    let mut g1 = Mat::<f64>::zeros(rm, rm);
    for i in 0..r {
        for j in 0..r {
            g0.submatrix_mut(i * m, j * m, m, m).copy_from(block(i, j));
            g1.submatrix_mut(i * m, j * m, m, m)
                .copy_from(block(i + 1, j));
        }
    }
    [g0, g1]
}

/// The realisation from the Gram matrices `[G₀, G₁]` of a Hankel matrix of
/// `s` columns and `m` channels; keeps `k` singular triplets.
///
/// # Errors
/// [`IdentifyError::Decomposition`] if the eigendecomposition of G₀ fails.
pub fn realise(
    gram: &[Mat<f64>],
    s: usize,
    m: usize,
    k: usize,
    rate_hz: f64,
) -> Result<Realisation, IdentifyError> {
    let (g0, g1) = (&gram[0], &gram[1]);
    let rm = g0.nrows();
    let (values, vectors) = symmetric_eigen(g0).map_err(|_| IdentifyError::Decomposition {
        what: "eigenvalues of the Hankel matrix's Gram matrix",
        order: k,
    })?;
    let mut lower: Vec<f64> = values[..rm / 2].to_vec();
    let floor = crate::identify::stabilise::median(&mut lower).max(0.0);
    let kappa = (1.0 + 4.0 * (rm as f64 / s as f64).sqrt()).powi(2);
    let significant = values.iter().filter(|v| **v > kappa * floor).count();
    // Descending σ = √λ.
    let k = k.min(rm);
    let order: Vec<usize> = (0..rm).rev().take(k).collect();
    let sigma: Vec<f64> = order.iter().map(|&c| values[c].max(0.0).sqrt()).collect();
    let u = Mat::<f64>::from_fn(rm, k, |i, j| vectors[(i, order[j])]);
    let ug1u = u.transpose() * g1 * &u;
    let mm = Mat::<f64>::from_fn(k, k, |i, j| match sigma[j] > 0.0 {
        true => ug1u[(i, j)] / sigma[j],
        false => 0.0,
    });
    Ok(Realisation {
        u,
        sigma,
        m: mm,
        channels: m,
        rate_hz,
        floor: (rm as f64 * f64::EPSILON).sqrt(),
        significant,
    })
}
