//! The Cholesky factors the relative-accuracy certificate solves with
//! (M = L Lᵀ for ‖M⁻¹x‖_M = ‖L⁻¹x‖₂, and K + σM for ‖(K + σM)⁻¹x‖_M):
//! banded when the matrix is, dense otherwise.
//!
//! A matrix of half-bandwidth b ≤ n/[`BAND_FRACTION`] (a chain, a
//! finite-element model in band order) is factored in band storage
//! ([`crate::linalg::profile::band`], O(n·b²) flops, O(n·b) memory) and
//! solved in O(n·b) per right-hand side; any other with faer's dense
//! blocked Cholesky (n³/3 flops). Pencils up to
//! [`super::eigen::DENSE_MAX_DOF`] coordinates keep the dense factor (their
//! certificate is bit for bit the one of earlier releases).
//!
//! Error bound: both are backward stable, (A + δA) = L̂L̂ᵀ with
//! |δA| ≤ γ_{w+1}|L̂||L̂ᵀ| (w = b for the band, n for the dense factor), so
//! the banded factor is at least as accurate as the dense one.
//!
//! # Panics
//! Never on finite input; a matrix that is not positive definite gives
//! `None` from the constructors.

use super::eigen::{BAND_FRACTION, DENSE_MAX_DOF};
use crate::linalg::profile::band::Band;
use crate::linalg::profile::pattern::half_bandwidth;
use crate::linalg::Matrix;
use faer::linalg::solvers::{Llt, Solve};
use faer::{Mat, MatMut};

/// A Cholesky factor A = L Lᵀ, banded or dense.
pub(super) enum Factor {
    /// faer's dense factor.
    Dense(Llt<f64>),
    /// The factor in band storage.
    Band(Band),
}

impl Factor {
    /// The factor of `a` + σ·`m` for `shift` = Some((σ, m)), of `a` alone
    /// for `None`; `None` when it is not positive definite.
    pub(super) fn new(a: &Matrix, shift: Option<(f64, &Matrix)>) -> Option<Self> {
        let n = a.dim();
        let width = match shift {
            Some((sigma, m)) if sigma != 0.0 => half_bandwidth(a).max(half_bandwidth(m)),
            _ => half_bandwidth(a),
        };
        if n <= DENSE_MAX_DOF || width > n / BAND_FRACTION {
            let mut dense = a.to_faer();
            if let Some((sigma, m)) = shift {
                if sigma != 0.0 {
                    dense += faer::Scale(sigma) * m.to_faer();
                }
            }
            return dense.llt(faer::Side::Lower).ok().map(Self::Dense);
        }
        let mut band = Band::from_fn(n, width, |i, j| match shift {
            Some((sigma, m)) if sigma != 0.0 => a[(i, j)] + sigma * m[(i, j)],
            _ => a[(i, j)],
        });
        band.factor().ok()?;
        Some(Self::Band(band))
    }

    /// X := L⁻¹X.
    pub(super) fn solve_lower_in_place(&self, x: MatMut<'_, f64>) {
        match self {
            Self::Dense(llt) => llt.L().solve_lower_triangular_in_place(x),
            Self::Band(band) => band.solve_lower_columns(x, |_| 0),
        }
    }

    /// A⁻¹X.
    pub(super) fn solve(&self, x: &Mat<f64>) -> Mat<f64> {
        match self {
            Self::Dense(llt) => llt.solve(x),
            Self::Band(band) => {
                let mut y = x.clone();
                band.solve_lower_columns(y.as_mut(), |_| 0);
                band.solve_upper_columns(y.as_mut());
                y
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tridiagonal (−1, 2 + h, −1) of size n and a diagonal M.
    fn chain(n: usize) -> (Matrix, Matrix) {
        let mut k = Matrix::zeros(n);
        let mut m = Matrix::zeros(n);
        for i in 0..n {
            k[(i, i)] = 2.0 + 1e-3 * i as f64;
            m[(i, i)] = 1.0 + (i % 3) as f64;
            if i + 1 < n {
                k[(i, i + 1)] = -1.0;
                k[(i + 1, i)] = -1.0;
            }
        }
        (k, m)
    }

    #[test]
    fn the_band_factor_solves_as_the_dense_one() {
        let n = 400;
        let (k, m) = chain(n);
        let sigma = 0.25;
        let band = Factor::new(&k, Some((sigma, &m))).unwrap();
        assert!(matches!(band, Factor::Band(_)));
        let mut shifted = k.to_faer();
        shifted += faer::Scale(sigma) * m.to_faer();
        let dense = Factor::Dense(shifted.llt(faer::Side::Lower).unwrap());
        let x = Mat::from_fn(n, 3, |i, j| ((i * 7 + j * 13) % 11) as f64 - 5.0);
        let (a, b) = (band.solve(&x), dense.solve(&x));
        // (K + σM)·A⁻¹x = x to the solve's backward error, for both.
        let back = &shifted * &a;
        let tol = 64.0 * n as f64 * f64::EPSILON;
        for j in 0..3 {
            let scale = x.col(j).norm_l2();
            assert!((back.col(j) - x.col(j)).norm_l2() <= tol * 4.0 * scale);
            assert!((a.col(j) - b.col(j)).norm_l2() <= tol * a.col(j).norm_l2() * 32.0);
        }
        let (mut la, mut lb) = (x.clone(), x.clone());
        let mass = Factor::new(&m, None).unwrap();
        assert!(matches!(mass, Factor::Band(_)));
        mass.solve_lower_in_place(la.as_mut());
        Factor::Dense(m.to_faer().llt(faer::Side::Lower).unwrap())
            .solve_lower_in_place(lb.as_mut());
        for i in 0..n {
            // L = diag(√m_i): the quotients agree to one rounding.
            assert!((la[(i, 0)] - lb[(i, 0)]).abs() <= 2.0 * f64::EPSILON * la[(i, 0)].abs());
        }
    }

    #[test]
    fn small_and_wide_matrices_keep_the_dense_factor() {
        let (k, _) = chain(100);
        assert!(matches!(Factor::new(&k, None), Some(Factor::Dense(_))));
        let mut neg = chain(300).0;
        neg[(5, 5)] = -10.0;
        assert!(Factor::new(&neg, None).is_none());
    }
}
