//! The products of all modes at once: Φ (n × m, the mass-normalised
//! eigenvectors as columns), KΦ, MΦ and ‖φᵢ‖_M = √(φᵢᵀMφᵢ), formed once
//! per modal analysis with matrix–matrix products (faer, BLAS-3, parallel)
//! and shared by the self-checks ([`super::checks`]) and the accuracy
//! bounds ([`super::accuracy`]).
//!
//! A diagonal matrix (the lumped masses of most models) is applied as a
//! row scaling, exactly (one rounding per entry), instead of a product.
//! Rounding of a product: |fl(AΦ) − AΦ| ≤ γ_n|A||Φ| for any summation
//! order, which [`ModeProducts::abs_product`] provides the right side of.

//!
//! # Sparse K and M above the exact-check size
//!
//! When both have few nonzeros ([`crate::rules::sparse_check_terms`]),
//! [`stream`] forms, mode by mode (in parallel, no n × n product stored),
//! Kφ, Mφ, |K||φ| and |M||φ| from their [`Csr`] forms in O(nnz) each, and
//! keeps per mode ‖r‖₂ for r = Kφ − k̂²Mφ and for k² := 0, ‖φ‖_M, and the
//! normwise bound b_M of [`super::accuracy`] from r and its rounding
//! bound e = γ(|K||φ| + |k̂²||M||φ|) + ε|r| (γ = 1.01·γ_{k+2}, k the most
//! nonzeros in a row): with ‖L_M⁻¹x‖₂ = ‖D^{-1/2}x‖₂ exactly for a
//! diagonal M = D, else ‖L_M⁻¹x‖₂ ≤ ‖x‖₂/√λ_lo(M) ([`MassScale`]).

use super::compensated::gamma;
use crate::linalg::{Csr, Matrix};
use faer::Mat;
use rayon::prelude::*;

/// Φ, KΦ, MΦ and the M-norms of the columns.
#[derive(Debug, Clone)]
pub struct ModeProducts {
    pub phi: Mat<f64>,
    pub kphi: Mat<f64>,
    pub mphi: Mat<f64>,
    /// ‖φᵢ‖_M per column.
    pub phi_m_norm: Vec<f64>,
}

impl ModeProducts {
    /// The products of the columns `vectors` with `mass` and `stiffness`.
    pub fn new(mass: &Matrix, stiffness: &Matrix, vectors: &Mat<f64>) -> Self {
        let n = mass.dim();
        let phi = vectors.clone();
        let kphi = product(stiffness, &phi, false);
        let mphi = product(mass, &phi, false);
        let phi_m_norm = (0..phi.ncols())
            .map(|j| {
                let (a, b) = (phi.col(j), mphi.col(j));
                (0..n).map(|i| a[i] * b[i]).sum::<f64>().sqrt()
            })
            .collect();
        Self {
            phi,
            kphi,
            mphi,
            phi_m_norm,
        }
    }

    /// |A||Φ| (entrywise absolute values).
    pub fn abs_product(&self, a: &Matrix) -> Mat<f64> {
        product(a, &self.phi, true)
    }
}

/// How ‖L_M⁻¹x‖₂ (M = L_M L_Mᵀ) is bounded without the factor.
#[derive(Debug, Clone)]
pub(crate) enum MassScale {
    /// M = diag(d): ‖D^{-1/2}x‖₂ exactly (to rounding, covered by a
    /// factor 1 + γ_{n+4}).
    Diagonal(Vec<f64>),
    /// ‖x‖₂/√λ_lo with λ_lo ≤ λ_min(M) (∞ when λ_lo ≤ 0).
    Bounded { min_eigenvalue: f64 },
}

impl MassScale {
    /// An upper bound of ‖L_M⁻¹x‖₂.
    pub(crate) fn inverse_norm(&self, x: &[f64]) -> f64 {
        let grow = 1.0 + gamma(x.len() + 4);
        match self {
            MassScale::Diagonal(d) => {
                grow * x.iter().zip(d).map(|(v, d)| v * v / d).sum::<f64>().sqrt()
            }
            MassScale::Bounded { min_eigenvalue } if *min_eigenvalue > 0.0 => {
                grow * x.iter().map(|v| v * v).sum::<f64>().sqrt() / min_eigenvalue.sqrt()
            }
            MassScale::Bounded { .. } => f64::INFINITY,
        }
    }

    /// A lower bound of ‖x‖_M from ‖x‖₂ (√λ_lo·‖x‖₂; exact for diagonal M).
    pub(crate) fn m_norm_lower(&self, x: &[f64]) -> f64 {
        match self {
            MassScale::Diagonal(d) => x.iter().zip(d).map(|(v, d)| v * v * d).sum::<f64>().sqrt(),
            MassScale::Bounded { min_eigenvalue } => {
                min_eigenvalue.max(0.0).sqrt() * x.iter().map(|v| v * v).sum::<f64>().sqrt()
            }
        }
        .max(0.0)
            / (1.0 + gamma(x.len() + 4))
    }
}

/// What [`stream`] keeps of one mode.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StreamedMode {
    /// ‖Kφ − k̂²Mφ‖₂.
    pub residual: f64,
    /// ‖Kφ‖₂ (the residual with k² := 0, for a rigid-body mode).
    pub residual_at_zero: f64,
    /// ‖φ‖_M.
    pub phi_m_norm: f64,
    /// b_M (∞ where k̂² ≤ 0).
    pub normwise: f64,
}

/// The per-mode quantities of every column of `phi` from the sparse K and M
/// (module documentation), in parallel over the modes.
pub(crate) fn stream(
    stiffness: &Csr,
    mass: &Csr,
    scale: &MassScale,
    phi: &Mat<f64>,
    values: &[f64],
) -> Vec<StreamedMode> {
    let n = phi.nrows();
    let g = 1.01 * gamma(stiffness.max_row_terms().max(mass.max_row_terms()) + 2);
    (0..phi.ncols())
        .into_par_iter()
        .map_init(
            || vec![vec![0.0; n]; 6],
            |buf, j| {
                let x: &[f64] = phi.col(j).try_as_col_major().unwrap().as_slice();
                let [kx, akx, mx, amx, r, e] = &mut buf[..] else {
                    unreachable!()
                };
                stiffness.mul_with_abs(x, kx, akx);
                mass.mul_with_abs(x, mx, amx);
                let l = values[j];
                for i in 0..n {
                    r[i] = kx[i] - l * mx[i];
                    e[i] = g * (akx[i] + l.abs() * amx[i]) + f64::EPSILON * r[i].abs();
                }
                let residual = r.iter().map(|v| v * v).sum::<f64>().sqrt();
                let residual_at_zero = kx.iter().map(|v| v * v).sum::<f64>().sqrt();
                let phi_m_norm = x
                    .iter()
                    .zip(mx.iter())
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
                    .sqrt();
                let beta = (scale.inverse_norm(r) + scale.inverse_norm(e)) / (phi_m_norm * l);
                let bm = beta / (1.0 - beta);
                StreamedMode {
                    residual,
                    residual_at_zero,
                    phi_m_norm,
                    normwise: if l > 0.0 && bm >= 0.0 && bm.is_finite() {
                        bm
                    } else {
                        f64::INFINITY
                    },
                }
            },
        )
        .collect()
}

/// AΦ, or |A||Φ| with `abs`.
fn product(a: &Matrix, phi: &Mat<f64>, abs: bool) -> Mat<f64> {
    let n = a.dim();
    let f = |x: f64| if abs { x.abs() } else { x };
    if is_diagonal(a) {
        return Mat::from_fn(n, phi.ncols(), |i, j| f(a[(i, i)]) * f(phi[(i, j)]));
    }
    let am = crate::linalg::tiled_from_fn(n, n, |i, j| f(a[(i, j)]));
    if abs {
        let pm = Mat::from_fn(n, phi.ncols(), |i, j| phi[(i, j)].abs());
        &am * &pm
    } else {
        &am * phi
    }
}

/// Whether every off-diagonal entry is exactly zero.
fn is_diagonal(a: &Matrix) -> bool {
    let n = a.dim();
    (0..n).all(|i| {
        a.row(i)
            .iter()
            .enumerate()
            .all(|(j, &v)| i == j || v == 0.0)
    })
}
