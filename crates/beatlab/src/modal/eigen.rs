//! The generalised symmetric-definite eigenproblem K φ = λ M φ, λ = k² = ω².
//!
//! Reduction to a standard problem by Cholesky (M = L Lᵀ):
//!
//! ```text
//! C = L⁻¹ K L⁻ᵀ,   C y = λ y,   φ = L⁻ᵀ y,   so   Φᵀ M Φ = Yᵀ Y = I.
//! ```
//!
//! C is formed with two triangular solves and symmetrised; its eigenpairs come
//! from faer's self-adjoint eigensolver (ascending order), applied to C
//! scaled to unit size by a power of two ([`crate::linalg::symmetric_eigen`]:
//! faer's divide and conquer has an absolute tolerance, and on the unscaled
//! C of a steel finite-element model, ‖C‖ ≈ 1e11 rad²/s², it returned
//! vectors with backward errors of 1e-5). The eigenvectors φ
//! returned are therefore mass-normalised. The eigenvalues of M are computed
//! too: they give κ(M), on which the rounding tolerances depend. Graded
//! pencils (diagonal spread > [`crate::rules::GRADING_RATIO`]) take the
//! scaled reduction of [`super::graded`] instead.

use super::GeneralizedEigen;
use crate::error::{NumericError, Result};
use crate::linalg::Matrix;
use faer::{Mat, Side};

/// Solves K φ = λ M φ for symmetric K and symmetric positive definite M.
///
/// # Errors
/// [`NumericError::MassNotPositiveDefinite`] if the Cholesky factorisation fails,
/// [`NumericError::Eigensolver`] if the eigensolver does not converge.
pub(crate) fn solve(mass: &Matrix, stiffness: &Matrix) -> Result<GeneralizedEigen> {
    let n = mass.dim();
    let m = mass.to_faer();
    let k = stiffness.to_faer();
    let mass_eigs =
        m.self_adjoint_eigenvalues(Side::Lower)
            .map_err(|e| NumericError::Eigensolver {
                what: "the mass matrix",
                source: e.into(),
            })?;
    let (mass_min, mass_max) = (mass_eigs[0], mass_eigs[n - 1]);
    if super::graded::is_graded(mass, stiffness) {
        return super::graded::solve(mass, stiffness, mass_min, mass_max);
    }
    let llt = m
        .llt(Side::Lower)
        .map_err(|_| NumericError::MassNotPositiveDefinite {
            min_eigenvalue: mass_min,
        })?;
    let l = llt.L();
    // X = L⁻¹ K; then C = L⁻¹ Xᵀ = L⁻¹ K L⁻ᵀ.
    let mut x = k.clone();
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut c: Mat<f64> = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(c.as_mut());
    for i in 0..n {
        for j in i + 1..n {
            let v = 0.5 * (c[(i, j)] + c[(j, i)]);
            c[(i, j)] = v;
            c[(j, i)] = v;
        }
    }
    let (values, mut y) =
        crate::linalg::symmetric_eigen(&c).map_err(|e| NumericError::Eigensolver {
            what: "the reduced stiffness matrix L⁻¹KL⁻ᵀ",
            source: e.into(),
        })?;
    l.transpose().solve_upper_triangular_in_place(y.as_mut());
    Ok(GeneralizedEigen {
        values,
        vectors: y,
        mass_min_eigenvalue: mass_min,
        mass_max_eigenvalue: mass_max,
        scaled_mass_condition: None,
    })
}
