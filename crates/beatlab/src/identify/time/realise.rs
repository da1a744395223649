//! The balanced realisation shared by ERA and SSI-cov, truncated per order.
//!
//! With H₀ = U Σ Vᵀ the (block) Hankel matrix and H₁ its one-block shift,
//! the realisation of order n keeps the n largest singular triplets:
//!
//! ```text
//! A_n = Σ_n^−½ U_nᵀ H₁ V_n Σ_n^−½ ,     C_n = (first m rows of U_n) Σ_n^½
//! A_n ψ = μ ψ   →   λ = ln(μ)·f_s  (rad/s),   shape φ = C_n ψ
//! ```
//!
//! Both methods hand over U, σ and M = U_kᵀ H₁ V_k for the largest order k;
//! every order n ≤ k is the leading n × n block of M — one decomposition
//! serves the whole diagram (truncate, never recompute), and the orders are
//! realised in parallel (rayon).
//!
//! Noise: each method counts the singular directions above the noise
//! floor of its Hankel matrix (ERA: [`super::era`], SSI-cov:
//! [`super::ssi`]), both at four times the random-matrix deviation of a
//! white record's singular values (the edge of the Marchenko–Pastur law for
//! ERA's Gram matrix, of the semicircle for SSI's correlations). None above
//! it: the record holds no mode at all.
//!
//! Orders above the numerical rank (σ_n ≤ [`Realisation::floor`]·σ_1) are
//! left out of the diagram: Σ_n^−½ would amplify rounding, not data.

use super::super::Pole;
use crate::error::IdentifyError;
use crate::linalg::Complex64;
use faer::Mat;
use rayon::prelude::*;

/// U_k, σ_1 ≥ … ≥ σ_k and M = U_kᵀ H₁ V_k (module doc).
#[derive(Debug, Clone)]
pub struct Realisation {
    /// Left singular vectors, (r·m) × k.
    pub u: Mat<f64>,
    /// Singular values, descending.
    pub sigma: Vec<f64>,
    /// U_kᵀ H₁ V_k, k × k.
    pub m: Mat<f64>,
    /// The channels m (rows of C).
    pub channels: usize,
    /// The sampling rate of the samples the Hankel matrix was built from, Hz.
    pub rate_hz: f64,
    /// Relative floor of the kept singular values (σ_n > floor · σ_1).
    pub floor: f64,
    /// How many singular directions stand above the record's noise floor
    /// (each method's rule); 0: the record is noise.
    pub significant: usize,
}

impl Realisation {
    /// The largest order whose singular values are all above the floor.
    pub fn rank(&self) -> usize {
        let top = self.sigma.first().copied().unwrap_or(0.0);
        self.sigma
            .iter()
            .take_while(|s| **s > self.floor * top && s.is_finite())
            .count()
    }

    /// The poles of order n (n ≤ [`Realisation::rank`]), both halves of the
    /// complex plane and real ones included.
    ///
    /// # Errors
    /// [`IdentifyError::Decomposition`] if the eigenvalue iteration fails.
    pub fn poles(&self, n: usize) -> Result<Vec<Pole>, IdentifyError> {
        let w: Vec<f64> = self.sigma[..n].iter().map(|s| s.sqrt().recip()).collect();
        let a = Mat::<f64>::from_fn(n, n, |i, j| w[i] * self.m[(i, j)] * w[j]);
        let eig = a.eigen().map_err(|_| IdentifyError::Decomposition {
            what: "eigenvalues of the realised system matrix",
            order: n,
        })?;
        let (vectors, values) = (eig.U(), eig.S().column_vector());
        let c = Mat::<f64>::from_fn(self.channels, n, |i, j| self.u[(i, j)] / w[j]);
        Ok((0..n)
            .map(|q| {
                let mu: Complex64 = values[q];
                let shape = (0..self.channels)
                    .map(|i| (0..n).map(|j| vectors[(j, q)] * c[(i, j)]).sum())
                    .collect();
                Pole {
                    lambda_rad_s: mu.ln() * self.rate_hz,
                    shape,
                }
            })
            .collect())
    }

    /// The poles of each order in `orders` up to the rank, in parallel.
    ///
    /// # Errors
    /// As [`Realisation::poles`].
    pub fn all_poles(&self, orders: &[usize]) -> Result<Vec<(usize, Vec<Pole>)>, IdentifyError> {
        let rank = self.rank();
        orders
            .par_iter()
            .filter(|n| **n <= rank)
            .map(|&n| self.poles(n).map(|p| (n, p)))
            .collect()
    }
}
