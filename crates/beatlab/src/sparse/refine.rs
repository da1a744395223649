//! The Rayleigh–Ritz refinement of the Lanczos vectors in the original
//! pencil, with the compensated residuals of `residual.rs`.
//!
//! ```text
//! R = KX − MXΛ̂ (compensated),  XᵀKX = XᵀR + (XᵀMX)Λ̂,
//! (XᵀKX) q = μ (XᵀMX) q,  X ← X·Z,  λ_i = z_iᵀ(XᵀKX)z_i / z_iᵀ(XᵀMX)z_i
//! ```
//!
//! Why: the Lanczos works with the factor of K − σM, i.e. with K + E,
//! |E| ≲ c·ε|L||Lᵀ| (absolute errors of about ε·‖K‖ per entry). Its small
//! eigenvalues then carry an absolute error ~ φᵀEφ, which relative to λ₁ of
//! a long chain is 10⁻¹⁰…10⁻⁸, and its vectors mix nearby modes by
//! φ_kᵀEφ_i/(λ_k − λ_i). With the residual in twice the working precision,
//! XᵀKX is formed as if from K exactly; its eigenvalues (Rayleigh quotients,
//! second order in the vector error) are accurate to a few ε relative, and
//! the rotation Z removes the mixing among the modes found (what remains is
//! the mixing with modes not found, O(‖E‖/(λ_{c+1} − λ_i))). The same
//! residual, with its bound e, feeds the relative-accuracy check.
//!
//! # Errors
//! [`NumericError::SelfCheckFailed`] if XᵀMX is not positive definite (the
//! Ritz vectors are not independent), [`NumericError::Eigensolver`].

use super::kernels::{eigen_desc, mass_gram, max_abs, scale, transform, Mass};
use super::matrix::SparseSym;
use super::residual::residual_gram;
use crate::error::NumericError;
use crate::linalg::small::{cholesky, reduce_congruence};

/// Rayleigh–Ritz of (K, M) on span(X) (X n × c, from the Lanczos): with
/// R = KX − MXΛ̂ in compensated arithmetic, XᵀKX = XᵀR + (XᵀMX)Λ̂ keeps the
/// relative accuracy of small eigenvalues that the factor's rounding (an
/// error E in K) costs the Lanczos values, and the rotation removes the
/// O(‖E‖/gap) mixing of nearby modes. Returns λ ascending, each the Rayleigh
/// quotient of its new vector; X rotated, M-normalised and signed.
pub(super) fn refine(
    stiffness: &SparseSym,
    mass: &SparseSym,
    op: &Mass<'_>,
    lambdas: &[f64],
    x: &mut [f64],
) -> Result<Vec<f64>, NumericError> {
    let (n, c) = (mass.dim(), lambdas.len());
    let a = residual_gram(stiffness, mass, lambdas, x);
    let g = mass_gram(op, x, n, c);
    let mut sk = vec![0.0; c * c];
    let mut sm = vec![0.0; c * c];
    for i in 0..c {
        for j in 0..c {
            let (ij, ji) = (j * c + i, i * c + j);
            sk[i * c + j] = 0.5 * (a[ij] + a[ji]) + 0.5 * (g[ij] * lambdas[j] + g[ji] * lambdas[i]);
            sm[i * c + j] = 0.5 * (g[ij] + g[ji]);
        }
    }
    let mut l = vec![0.0; c * c];
    if !cholesky(&sm, c, &mut l) {
        return Err(NumericError::SelfCheckFailed {
            check: "Ritz vectors M-positive (XᵀMX = LLᵀ)",
            value: f64::NAN,
            tolerance: 0.0,
        });
    }
    let (mut tmp, mut reduced) = (vec![0.0; c * c], vec![0.0; c * c]);
    reduce_congruence(&l, &sk, c, &mut tmp, &mut reduced);
    let (_, q) = eigen_desc(&reduced, c)?;
    // Z = L⁻ᵀQ (column-major c × c), columns of ascending eigenvalues.
    let mut zmat = vec![0.0; c * c];
    for col in 0..c {
        let qc = &q[(c - 1 - col) * c..(c - col) * c];
        for i in (0..c).rev() {
            let s = qc[i]
                - (i + 1..c)
                    .map(|p| l[p * c + i] * zmat[col * c + p])
                    .sum::<f64>();
            zmat[col * c + i] = s / l[i * c + i];
        }
    }
    let quad = |s: &[f64], zc: &[f64]| {
        (0..c)
            .map(|i| zc[i] * (0..c).map(|j| s[i * c + j] * zc[j]).sum::<f64>())
            .sum::<f64>()
    };
    let mut out: Vec<(f64, usize)> = (0..c)
        .map(|k| {
            (
                quad(&sk, &zmat[k * c..(k + 1) * c]) / quad(&sm, &zmat[k * c..(k + 1) * c]),
                k,
            )
        })
        .collect();
    out.sort_by(|p, q| p.0.total_cmp(&q.0));
    let order: Vec<f64> = out
        .iter()
        .flat_map(|&(_, k)| zmat[k * c..(k + 1) * c].to_vec())
        .collect();
    transform(x, n, c, &order, c);
    let mut z = vec![0.0; n];
    for col in x.chunks_mut(n) {
        let norm = op.norm(col, &mut z);
        let top = max_abs(col);
        let first = col
            .iter()
            .copied()
            .find(|v| v.abs() > f64::EPSILON.sqrt() * top)
            .unwrap_or(1.0);
        scale(col, first.signum() / norm);
    }
    Ok(out.into_iter().map(|p| p.0).collect())
}
