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
//! The dense reduction of [`super::eigen`] factors M itself (the same
//! algorithm, so the same bits); [`Factor::from_dense_lower`] keeps that
//! factor instead of forming it a second time.
//!
//! Error bound: both are backward stable, (A + δA) = L̂L̂ᵀ with
//! |δA| ≤ γ_{w+1}|L̂||L̂ᵀ| (w = b for the band, n for the dense factor), so
//! the banded factor is at least as accurate as the dense one.
//!
//! # Panics
//! Never on finite input; a matrix that is not positive definite gives
//! `None` from the constructors.

use super::eigen::spectrum::cholesky_in_place;
use super::eigen::{BAND_FRACTION, DENSE_MAX_DOF};
use crate::linalg::profile::band::Band;
use crate::linalg::profile::pattern::half_bandwidth;
use crate::linalg::Matrix;
use faer::{Mat, MatMut};

/// A Cholesky factor A = L Lᵀ, banded or dense.
pub enum Factor {
    /// L of faer's blocked dense factorisation (strict upper triangle zero,
    /// as `faer::Mat::llt` leaves it).
    Dense(Mat<f64>),
    /// The factor in band storage.
    Band(Band),
}

/// Whether [`Factor::new`] factors the n × n matrix of half-bandwidth
/// `width` densely.
fn dense(n: usize, width: usize) -> bool {
    n <= DENSE_MAX_DOF || width > n / BAND_FRACTION
}

impl Factor {
    /// The factor of `a` + σ·`m` for `shift` = Some((σ, m)), of `a` alone
    /// for `None`; `None` when it is not positive definite.
    pub fn new(a: &Matrix, shift: Option<(f64, &Matrix)>) -> Option<Self> {
        let n = a.dim();
        let width = match shift {
            Some((sigma, m)) if sigma != 0.0 => half_bandwidth(a).max(half_bandwidth(m)),
            _ => half_bandwidth(a),
        };
        if dense(n, width) {
            let mut l = a.to_faer();
            if let Some((sigma, m)) = shift {
                if sigma != 0.0 {
                    l += faer::Scale(sigma) * m.to_faer();
                }
            }
            // faer's `Llt::new` factors a copy of the lower triangle alone.
            for j in 1..n {
                for i in 0..j {
                    l[(i, j)] = 0.0;
                }
            }
            return cholesky_in_place(&mut l).then_some(Self::Dense(l));
        }
        let mut band = Band::from_fn(n, width, |i, j| match shift {
            Some((sigma, m)) if sigma != 0.0 => a[(i, j)] + sigma * m[(i, j)],
            _ => a[(i, j)],
        });
        band.factor().ok()?;
        Some(Self::Band(band))
    }

    /// The factor of `a` when [`Factor::new`] would form it densely, taken
    /// from `l`: the lower factor of `a` by faer's blocked Cholesky with its
    /// strict upper triangle zeroed (what the dense reduction made), so the
    /// result is the one `Factor::new(a, None)` would give, bit for bit.
    /// `None` when `Factor::new` would use band storage instead.
    /// Also `None` for an `l` that is not `a`'s: the diagonal of L Lᵀ must
    /// be `a`'s within the Cholesky factor's backward error, 4nε·a_ii (an
    /// O(n²) guard against a factor of another matrix).
    pub fn from_dense_lower(a: &Matrix, l: Mat<f64>) -> Option<Self> {
        let n = a.dim();
        if l.nrows() != n || l.ncols() != n || !dense(n, half_bandwidth(a)) {
            return None;
        }
        let mut diagonal = vec![0.0; n];
        for k in 0..n {
            for i in k..n {
                diagonal[i] += l[(i, k)] * l[(i, k)];
            }
        }
        let tolerance = 4.0 * n as f64 * f64::EPSILON;
        let own = (0..n).all(|i| (diagonal[i] - a[(i, i)]).abs() <= tolerance * a[(i, i)].abs());
        own.then_some(Self::Dense(l))
    }

    /// X := L⁻¹X.
    pub fn solve_lower_in_place(&self, x: MatMut<'_, f64>) {
        match self {
            Self::Dense(l) => l.solve_lower_triangular_in_place(x),
            Self::Band(band) => band.solve_lower_columns(x, |_| 0),
        }
    }

    /// A⁻¹X.
    pub fn solve(&self, x: &Mat<f64>) -> Mat<f64> {
        match self {
            Self::Dense(l) => {
                // faer's `Llt::solve`, on this L.
                use faer::dyn_stack::{MemBuffer, MemStack};
                use faer::linalg::cholesky::llt::solve;
                let par = faer::get_global_parallelism();
                let mut y = x.clone();
                let mut mem = MemBuffer::new(solve::solve_in_place_scratch::<f64>(
                    l.nrows(),
                    y.ncols(),
                    par,
                ));
                solve::solve_in_place_with_conj(
                    l.as_ref(),
                    faer::Conj::No,
                    y.as_mut(),
                    par,
                    MemStack::new(&mut mem),
                );
                y
            }
            Self::Band(band) => {
                let mut y = x.clone();
                band.solve_lower_columns(y.as_mut(), |_| 0);
                band.solve_upper_columns(y.as_mut());
                y
            }
        }
    }
}
