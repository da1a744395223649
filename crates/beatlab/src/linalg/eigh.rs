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
//! Dispatch (one rule, [`super::band::band_pays`]): a C of half-bandwidth
//! b ≪ n (a chain, a finite-element model with lumped mass: C = D^−½ K D^−½
//! keeps the band of K) takes the band path of [`super::band`] — bulge
//! chasing to tridiagonal form, divide and conquer, blocked Q·Z — which
//! skips the dense O(n³) tridiagonalisation; any other C takes faer's dense
//! `self_adjoint_eigen`. Both see the same scaled C_s.
//!
//! Error bound (both paths, on the scaled matrix): backward error
//! O(n·ε)·‖C‖, |λ̂ − λ| ≤ O(n·ε)·‖C‖₂, whatever the units of C.

use super::band::{band_eigen, band_pays, bandwidth};
use faer::{Mat, Side};

/// Eigenvalues (ascending) and orthonormal eigenvectors (columns of the
/// returned matrix) of the symmetric `c` (its lower triangle is read).
///
/// # Errors
/// faer's [`faer::linalg::evd::EvdError`] if the iteration does not converge.
pub(crate) fn symmetric_eigen(
    c: &Mat<f64>,
) -> Result<(Vec<f64>, Mat<f64>), faer::linalg::evd::EvdError> {
    eigen_on(c, Path::Auto)
}

/// Which algorithm decomposes the scaled C.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Path {
    /// The dispatch rule [`band_pays`] on (n, bandwidth(C)).
    Auto,
    /// faer's dense decomposition (the tests' reference for the band path).
    #[cfg(test)]
    Dense,
    /// The band path, whatever the bandwidth.
    #[cfg(test)]
    Band,
}

/// [`symmetric_eigen`] by the given path.
fn eigen_on(c: &Mat<f64>, path: Path) -> Result<(Vec<f64>, Mat<f64>), faer::linalg::evd::EvdError> {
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
    let b = bandwidth(input);
    let band = match path {
        Path::Auto => band_pays(n, b),
        #[cfg(test)]
        Path::Dense => false,
        #[cfg(test)]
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

/// The e with 2^e ≤ `top` < 2^(e+1), clamped to ±1000 so that 2^−e is a
/// normal number; 0 for zero, subnormal or non-finite `top` (nothing to
/// scale).
fn unit_exponent(top: f64) -> i32 {
    super::binary_exponent(top).map_or(0, |e| e.clamp(-1000, 1000))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A symmetric tridiagonal-plus-coupling matrix with a wide spectrum,
    /// big enough (n = 300 > 128) for faer's divide and conquer.
    fn wide(n: usize, scale: f64) -> Mat<f64> {
        Mat::from_fn(n, n, |i, j| {
            let d = i.abs_diff(j);
            let v = match d {
                0 => 2.0 + (i as f64 / n as f64).powi(4) * 1e6,
                1 => -1.0,
                3 => 0.25,
                _ => 0.0,
            };
            v * scale
        })
    }

    fn backward_error(c: &Mat<f64>, values: &[f64], u: &Mat<f64>) -> f64 {
        let n = c.nrows();
        let norm = c.norm_l2();
        let r = c * u;
        (0..n)
            .map(|j| {
                let res: f64 = (0..n)
                    .map(|i| (r[(i, j)] - values[j] * u[(i, j)]).powi(2))
                    .sum();
                res.sqrt() / norm
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn the_backward_error_does_not_depend_on_the_scale() {
        // Without the scaling faer's divide and conquer reached a backward
        // error of 2e-10 at a scale of 1e-12 on this matrix.
        // Both paths: the band path (forced: b = 3) and faer's dense one.
        let n = 300;
        let tol = 4.0 * n as f64 * f64::EPSILON;
        for path in [Path::Auto, Path::Dense, Path::Band] {
            let (base, _) = eigen_on(&wide(n, 1.0), path).unwrap();
            for p in [-12, -6, 0, 3, 6, 9, 11, 13] {
                let scale = 10f64.powi(p);
                let c = wide(n, scale);
                let (values, u) = eigen_on(&c, path).unwrap();
                let be = backward_error(&c, &values, &u);
                assert!(
                    be <= tol,
                    "{path:?}, scale 1e{p}: backward error {be:e} > {tol:e}"
                );
                for (a, b) in values.iter().zip(&base) {
                    let want = b * scale;
                    assert!(
                        (a - want).abs() <= tol * base[n - 1] * scale,
                        "{path:?}, scale 1e{p}: {a} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_dispatch_takes_the_band_path_for_a_narrow_band_only() {
        assert_eq!(bandwidth(&wide(300, 1.0)), 3);
        assert!(band_pays(300, 1) && band_pays(300, 0));
        assert!(!band_pays(300, 3) && !band_pays(300, 299));
        assert!(!band_pays(100, 1));
    }

    #[test]
    fn the_exponent_puts_the_largest_entry_in_one_to_two() {
        for top in [1e-300, 3e-7, 1.0, 1.5, 2.0, 7e11, 1e300] {
            let e = unit_exponent(top);
            let s = top * (-e as f64).exp2();
            assert!((1.0..2.0).contains(&s), "{top}: {s}");
        }
        assert_eq!(unit_exponent(0.0), 0);
        assert_eq!(unit_exponent(f64::NAN), 0);
    }
}
