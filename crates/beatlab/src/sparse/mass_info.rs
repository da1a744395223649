//! What the checks of `checks.rs` need of the mass matrix M: its
//! extreme eigenvalues (λ_min(M) in kg, and κ(M)) and a way to apply M⁻¹.
//!
//! ```text
//! M = diag(d):  λ_min = min d_i,  κ = max d_i / min d_i,  M⁻¹ = diag(1/d)   (exact)
//! otherwise:    λ_max ≤ Gershgorin bound g_hi;  λ_min = Gershgorin g_lo when positive,
//!               else 1/μ after 30 steps of inverse iteration (μ → 1/λ_min from below);
//!               M = LLᵀ (sparse Cholesky), which also proves M positive definite
//! ‖M⁻¹r‖_M = √(rᵀM⁻¹r)
//! ```
//!
//! # Errors
//! [`SparseError::NotPositiveDefinite`] when M is not positive
//! definite (a diagonal entry ≤ 0, or a failed Cholesky pivot), naming the
//! coordinate.

use super::factor::{Factor, SymbolicFactor};
use super::kernels::{weighted_dot, Mass};
use super::matrix::{SparseSym, PARALLEL_MIN_DIM};
use super::FactorKind;
use crate::error::{SparseError, MASS_MATRIX};
use rayon::prelude::*;

/// What the checks need of M: λ_min, κ, and M⁻¹ (1/d, or a factor).
pub(super) struct MassInfo {
    pub min_eigenvalue: f64,
    pub condition: f64,
    inverse: Result<Vec<f64>, Factor>,
}

impl MassInfo {
    pub fn new(mass: &SparseSym, op: &Mass<'_>) -> Result<Self, SparseError> {
        let not_pd = |coordinate| SparseError::NotPositiveDefinite {
            matrix: MASS_MATRIX,
            shift: None,
            coordinate,
        };
        if let Mass::Diagonal(d) = op {
            // In parallel for large n only (pieces of at least
            // PARALLEL_MIN_DIM); min and max do not depend on the order.
            let par = || d.par_iter().with_min_len(PARALLEL_MIN_DIM);
            if let Some(i) = par().position_first(|&x| !(x > 0.0)) {
                return Err(not_pd(i));
            }
            let lo = par().copied().reduce(|| f64::INFINITY, f64::min);
            let hi = par().copied().reduce(|| 0.0, f64::max);
            let inverse = par().map(|x| 1.0 / x).collect();
            return Ok(Self {
                min_eigenvalue: lo,
                condition: hi / lo,
                inverse: Ok(inverse),
            });
        }
        let factor = SymbolicFactor::new(mass)?
            .factor(mass, FactorKind::Llt)
            .map_err(|e| match e {
                SparseError::NotPositiveDefinite { coordinate, .. } => not_pd(coordinate),
                other => other,
            })?;
        let (g_lo, g_hi) = mass.gershgorin();
        let lo = if g_lo > 0.0 {
            g_lo
        } else {
            // 30 steps of inverse iteration: 1/‖M⁻¹x‖ → λ_min(M) from above.
            let mut x: Vec<f64> = (0..mass.dim())
                .map(|i| 1.0 + (i % 7) as f64 / 7.0)
                .collect();
            let mut mu = 0.0;
            for _ in 0..30 {
                let norm = weighted_dot(&x, &x, None).sqrt();
                x.iter_mut().for_each(|v| *v /= norm);
                factor.solve_in_place(&mut x);
                mu = weighted_dot(&x, &x, None).sqrt();
            }
            1.0 / mu
        };
        Ok(Self {
            min_eigenvalue: lo,
            condition: g_hi / lo,
            inverse: Err(factor),
        })
    }

    /// 1/d for a diagonal M = diag(d).
    pub(super) fn inverse_diagonal(&self) -> Option<&[f64]> {
        self.inverse.as_ref().ok().map(|d| &d[..])
    }

    /// ‖M⁻¹r‖_M = √(rᵀM⁻¹r) for each of the `ncols` columns of `r`.
    pub(super) fn inverse_norms(&self, r: &[f64], ncols: usize) -> Vec<f64> {
        let n = r.len() / ncols;
        match &self.inverse {
            Ok(dinv) => r
                .chunks(n)
                .map(|c| weighted_dot(c, c, Some(dinv)).max(0.0).sqrt())
                .collect(),
            Err(f) => {
                let mut x = r.to_vec();
                f.solve_columns_in_place(&mut x, ncols);
                x.chunks(n)
                    .zip(r.chunks(n))
                    .map(|(a, b)| weighted_dot(a, b, None).max(0.0).sqrt())
                    .collect()
            }
        }
    }
}
