//! The dense symmetric eigendecomposition with vectors, C = U diag(λ) Uᵀ,
//! by faer — made invariant under the scale of C.
//!
//! ```text
//! s = 2^−e,  e = the binary exponent of max|c_ij|    (exact: a power of two)
//! C_s = s·C  (max|c_ij| in [1, 2), no rounding),   C_s = U diag(μ) Uᵀ,   λ = μ/s
//! ```
//!
//! faer 0.24 solves the tridiagonal problem by divide and conquer past 128
//! rows without scaling it, and two of its tolerances are absolute: the
//! secular-equation root finder (`linalg::svd::bidiag_svd::secular_eq_root_finder`,
//! shared with the SVD, which scales its matrix first) stops the secant
//! iteration when two values of f(μ) = 1/ρ + Σ z²/(d − μ) differ by less
//! than ε, on a function whose size is 1/‖C‖; and deflation uses
//! 8ε·max(max|d|, max|z|) with |z| ≤ 1. On a C with ‖C‖ ≫ 1 (a steel
//! finite-element pencil has ‖C‖ ≈ 1e11…1e13 rad²/s²) the roots stop early
//! and the eigenvectors built from them lose orthogonality (measured at
//! n = 240: backward error 1.5e-5); on ‖C‖ ≪ 1 too much deflates (2e-10 at
//! ‖C‖ ≈ 1e-6, n = 300). LAPACK's dstedc scales the tridiagonal matrix to
//! unit norm before divide and conquer; this does the same with an exact
//! power of two, so the eigenvalues change by nothing but that power.
//!
//! Dispatch: n ≤ [`JACOBI_VECTORS_MAX_DOF`] (the paper's pair, the small
//! models users write) takes cyclic Jacobi with the rotations accumulated
//! ([`super::small::jacobi_eigen`]: no allocation past the result, 0.17 µs
//! at n = 2 against faer's 2.1 µs; a 2 × 2 is diagonalised by its one
//! rotation). Otherwise (one rule, [`super::band::band_pays`]) a C of
//! half-bandwidth b ≪ n (a chain, a finite-element model with lumped mass:
//! C = D^−½ K D^−½ keeps the band of K) takes the band path of
//! [`super::band`] — bulge chasing to tridiagonal form, divide and conquer,
//! blocked Q·Z — which skips the dense O(n³) tridiagonalisation; any other C
//! takes faer's dense `self_adjoint_eigen`. All see the same scaled C_s.
//!
//! Error bound (every path, on the scaled matrix): backward error
//! O(n·ε)·‖C‖, |λ̂ − λ| ≤ O(n·ε)·‖C‖₂, whatever the units of C; Jacobi
//! besides keeps the relative accuracy of small eigenvalues of a positive
//! definite C that is scaled diagonally dominant (Demmel & Veselić 1992).

use super::band::{band_eigen, band_pays, bandwidth};
use super::small::{jacobi_eigen, JACOBI_VECTORS_MAX_DOF};
use faer::linalg::evd::EvdError;
use faer::{Mat, Side};

/// Eigenvalues (ascending) and orthonormal eigenvectors (columns of the
/// returned matrix) of the symmetric `c` (its lower triangle is read).
///
/// # Errors
/// faer's [`faer::linalg::evd::EvdError`] if the iteration does not converge.
pub fn symmetric_eigen(c: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>), faer::linalg::evd::EvdError> {
    eigen_on(c, Path::Auto)
}

/// Which algorithm decomposes the scaled C.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Path {
    /// Jacobi for n ≤ [`JACOBI_VECTORS_MAX_DOF`], then the rule
    /// [`band_pays`] on (n, bandwidth(C)).
    Auto,
    /// Cyclic Jacobi, whatever n (the tests' second opinion).
    Jacobi,
    /// faer's dense decomposition (the tests' reference for the band path).
    Dense,
    /// The band path, whatever the bandwidth.
    Band,
}

/// [`symmetric_eigen`] by the given path.
pub fn eigen_on(
    c: &Mat<f64>,
    path: Path,
) -> Result<(Vec<f64>, Mat<f64>), faer::linalg::evd::EvdError> {
    let n = c.nrows();
    let top = (0..n)
        .flat_map(|j| (j..n).map(move |i| (i, j)))
        .fold(0.0f64, |m, (i, j)| m.max(c[(i, j)].abs()));
    let e = unit_exponent(top);
    let scaled;
    let input = if e == 0 {
        c
    } else {
        let s = (-e as f64).exp2();
        scaled = Mat::from_fn(n, n, |i, j| c[(i, j)] * s);
        &scaled
    };
    let back = (e as f64).exp2();
    if path == Path::Jacobi || (path == Path::Auto && n <= JACOBI_VECTORS_MAX_DOF) {
        let (mut values, u) = jacobi(input)?;
        values.iter_mut().for_each(|v| *v *= back);
        return Ok((values, u));
    }
    let b = bandwidth(input);
    let band = match path {
        Path::Auto => band_pays(n, b),
        Path::Dense | Path::Jacobi => false,
        Path::Band => true,
    };
    if band {
        let (mut values, u) = band_eigen(input, b)?;
        values.iter_mut().for_each(|v| *v *= back);
        return Ok((values, u));
    }
    let evd = input.self_adjoint_eigen(Side::Lower)?;
    let values = (0..n).map(|i| evd.S()[i] * back).collect();
    Ok((values, evd.U().to_owned()))
}

/// [`jacobi_eigen`] on the lower triangle of `c` (mirrored), as faer's
/// shapes: ascending values, the vectors as columns.
fn jacobi(c: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>), EvdError> {
    let n = c.nrows();
    let mut a = vec![0.0; n * n];
    for j in 0..n {
        for i in j..n {
            a[i * n + j] = c[(i, j)];
            a[j * n + i] = c[(i, j)];
        }
    }
    let mut values = vec![0.0; n];
    let (mut v, mut work) = (vec![0.0; n * n], vec![0.0; n * n]);
    jacobi_eigen(&mut a, n, &mut values, &mut v, &mut work).map_err(|_| EvdError::NoConvergence)?;
    Ok((values, Mat::from_fn(n, n, |i, j| v[i * n + j])))
}

/// The e with 2^e ≤ `top` < 2^(e+1), clamped to ±1000 so that 2^−e is a
/// normal number; 0 for zero, subnormal or non-finite `top` (nothing to
/// scale).
pub fn unit_exponent(top: f64) -> i32 {
    super::binary_exponent(top).map_or(0, |e| e.clamp(-1000, 1000))
}
