//! The extreme eigenvalues of the mass matrix, λ_min(M) and λ_max(M) (kg),
//! which give κ(M) = λ_max/λ_min for the rounding tolerances and the
//! [`crate::rules::MASS_CONDITION_LIMIT`] refusal, and τ₀ (through λ_min).
//!
//! ```text
//! M diagonal:            λ_min, λ_max = min m_ii, max m_ii              exact, O(n)
//! n ≤ EXACT_MAX_DOF:     all eigenvalues of M (faer)                    O(n³), as before
//! otherwise:             θ_max(M) and 1/θ_max(M⁻¹) by Lanczos           ≤ 2·MAX_STEPS products/solves
//! ```
//!
//! The Lanczos values ([`crate::linalg::profile::lanczos`]) are Ritz values,
//! inside the spectrum: θ_max(M) ≤ λ_max and 1/θ_max(M⁻¹) ≥ λ_min, so the
//! estimated κ(M) is from below. M⁻¹ is applied by the two triangular
//! solves with the Cholesky factor the reduction has already computed
//! (banded: O(n·b) a step; dense: O(n²)). Observed (tests in `tests.rs` and
//! the pencils of docs/METHODS.md, "Reduction to standard form"): both
//! extremes within 1e-6 relative after 10–40 steps on finite-element mass
//! matrices and on well-separated spectra; on a spectrum with a cluster at
//! an end the stall test may stop early, with a relative error up to about
//! STALL·(steps) — far below the factor 2 that the tolerances tolerate.

use crate::error::{NumericError, Result};
use crate::linalg::profile::band::dot;
use crate::linalg::profile::lanczos::largest_eigenvalue;
use crate::linalg::small::{jacobi_eigenvalues, JACOBI_MAX_DOF};
use crate::linalg::Matrix;
use faer::{Mat, Side};

/// Largest n for which the full spectrum of M is computed (O(n³), a few ms
/// at n = 200); above it, the Lanczos estimate.
pub const EXACT_MAX_DOF: usize = 200;

/// λ_min(M), λ_max(M) from all eigenvalues of M: cyclic Jacobi for n ≤
/// [`JACOBI_MAX_DOF`] (relative accuracy for a λ_min(M) far below ‖M‖ on a
/// well-scaled M, and no allocation set-up: 0.12 µs at n = 2 against faer's
/// 1.5 µs), faer beyond.
///
/// # Errors
/// [`NumericError::Eigensolver`] if the iteration does not converge.
pub fn exact(mass: &Matrix) -> Result<(f64, f64)> {
    let n = mass.dim();
    if n <= JACOBI_MAX_DOF {
        let mut a: Vec<f64> = (0..n * n).map(|k| mass[(k / n, k % n)]).collect();
        let mut eigs = vec![0.0; n];
        jacobi_eigenvalues(&mut a, n, &mut eigs).map_err(|e| NumericError::Eigensolver {
            what: "the mass matrix",
            source: e.into(),
        })?;
        return Ok((eigs[0], eigs[n - 1]));
    }
    let eigs = mass
        .to_faer()
        .self_adjoint_eigenvalues(Side::Lower)
        .map_err(|e| NumericError::Eigensolver {
            what: "the mass matrix",
            source: e.into(),
        })?;
    Ok((eigs[0], eigs[n - 1]))
}

/// λ_min, λ_max estimated by Lanczos from `mul` (x ↦ M x) and `inverse`
/// (x ↦ M⁻¹ x), both writing their second argument.
pub(crate) fn estimate(
    n: usize,
    mul: impl FnMut(&[f64], &mut [f64]),
    inverse: impl FnMut(&[f64], &mut [f64]),
) -> (f64, f64) {
    let (top, _) = largest_eigenvalue(n, mul);
    let (inverse_top, _) = largest_eigenvalue(n, inverse);
    (1.0 / inverse_top, top)
}

/// The error when M has no Cholesky factor, with the smallest eigenvalue of
/// M (computed in full: only on this path).
pub(crate) fn not_positive_definite(mass: &Matrix) -> crate::Error {
    match exact(mass) {
        Ok((min_eigenvalue, _)) => NumericError::MassNotPositiveDefinite { min_eigenvalue }.into(),
        Err(e) => e,
    }
}

/// Overwrites the lower triangle of `l` (which holds that of A) with the
/// Cholesky factor of A by faer's blocked algorithm, zeroes the strict upper
/// triangle (as `faer::Mat::llt` does); false if A is not positive definite.
pub(crate) fn cholesky_in_place(l: &mut Mat<f64>) -> bool {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::cholesky::llt::factor;
    let n = l.nrows();
    let par = faer::get_global_parallelism();
    let mut mem = MemBuffer::new(factor::cholesky_in_place_scratch::<f64>(
        n,
        par,
        Default::default(),
    ));
    let ok = factor::cholesky_in_place(
        l.as_mut(),
        Default::default(),
        par,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .is_ok();
    for j in 1..n {
        for i in 0..j {
            l[(i, j)] = 0.0;
        }
    }
    ok
}

/// y := (L Lᵀ)⁻¹ y with a dense lower-triangular factor (column sweeps,
/// contiguous).
pub(crate) fn solve_factor(l: &Mat<f64>, y: &mut [f64]) {
    let n = y.len();
    for j in 0..n {
        let col = l.col(j).try_as_col_major().expect("contiguous").as_slice();
        y[j] /= col[j];
        let yj = y[j];
        for (v, &c) in y[j + 1..].iter_mut().zip(&col[j + 1..]) {
            *v -= c * yj;
        }
    }
    for i in (0..n).rev() {
        let col = l.col(i).try_as_col_major().expect("contiguous").as_slice();
        y[i] = (y[i] - dot(&col[i + 1..], &y[i + 1..])) / col[i];
    }
}

/// κ(L Lᵀ) of a dense factor: exact (from `entry`, the entries of L Lᵀ)
/// for n ≤ [`EXACT_MAX_DOF`], else Lanczos with products and solves by L.
///
/// # Errors
/// [`NumericError::Eigensolver`] if faer does not converge (exact case).
pub(crate) fn factor_condition(l: &Mat<f64>, entry: impl Fn(usize, usize) -> f64) -> Result<f64> {
    let n = l.nrows();
    if n <= EXACT_MAX_DOF {
        let eigs = Mat::from_fn(n, n, entry)
            .self_adjoint_eigenvalues(Side::Lower)
            .map_err(|e| NumericError::Eigensolver {
                what: "the scaled mass matrix",
                source: e.into(),
            })?;
        return Ok(eigs[n - 1] / eigs[0]);
    }
    let mul = |x: &[f64], y: &mut [f64]| {
        // t = Lᵀ x, then y = L t.
        let t: Vec<f64> = (0..n)
            .map(|i| {
                let col = l.col(i).try_as_col_major().expect("contiguous").as_slice();
                dot(&col[i..], &x[i..])
            })
            .collect();
        y.fill(0.0);
        for (j, &tj) in t.iter().enumerate() {
            let col = l.col(j).try_as_col_major().expect("contiguous").as_slice();
            for (v, &c) in y[j..].iter_mut().zip(&col[j..]) {
                *v += c * tj;
            }
        }
    };
    let inverse = |x: &[f64], y: &mut [f64]| {
        y.copy_from_slice(x);
        solve_factor(l, y);
    };
    let (lo, hi) = estimate(n, mul, inverse);
    Ok(hi / lo)
}
