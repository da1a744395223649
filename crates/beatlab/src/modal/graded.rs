//! The reduction for graded pencils: exact diagonal scaling, Cholesky of the
//! scaled mass matrix, Jacobi on the scaled reduced matrix.
//!
//! A pencil is *graded* when the diagonal of M or of K spans more than
//! [`GRADING_RATIO`] (max/min over the positive diagonal entries). Then
//!
//! ```text
//! S  = diag(s_i),  s_i = 2^round(−log₂(m_ii)/2)      (exact: powers of two)
//! P  orders the coordinates by ascending s_i² k_ii
//! M̃ = P S M S Pᵀ  (diagonal in [½, 2)),   K̃ = P S K S Pᵀ  (no rounding)
//! M̃ = L̃ L̃ᵀ,   C̃ = L̃⁻¹ K̃ L̃⁻ᵀ,   C̃ v = λ v,   φ = S Pᵀ L̃⁻ᵀ v
//! ```
//!
//! The ordering matters when M is coupled: row i of L̃⁻¹K̃ is a combination
//! of rows 1…i of K̃, so with ascending diagonal only rows of smaller scale
//! enter each row and C̃ keeps the grading of K̃; in the other order a stiff
//! row would be added to a soft one and the soft eigenvalue would be left
//! to cancellation (measured: relative error ~1e-9 at a mass ratio of 1e8).
//!
//! The congruence by S does not change the eigenvalues λ (rad²/s²), and the
//! φ are still mass-normalised (φᵀMφ = vᵀv = 1). Cholesky of M̃ is accurate
//! relative to κ(M̃) instead of κ(M) (van der Sluis: κ(M̃) ≤ n·min_D κ(DMD)),
//! so a mass ratio alone costs no digits. C̃ inherits the grading of K̃, and
//! two-sided Jacobi ([`jacobi_eigen`], n ≤ [`JACOBI_MAX_DOF`]) computes the
//! eigenvalues of a positive definite C̃ = D A D (D diagonal, A with unit
//! diagonal) with *relative* error O(n·ε·κ(A)) (Demmel & Veselić 1992),
//! where a QR-based solver only guarantees O(ε·‖C̃‖). Past
//! [`JACOBI_MAX_DOF`] faer solves C̃ (the mass scaling still applies). The
//! relative accuracy actually reached is measured, per mode, by
//! [`super::accuracy`], not assumed.
//!
//! # Large pencils
//!
//! Past [`JACOBI_MAX_DOF`] the same scaled pencil is reduced by the kernels
//! of [`super::eigen`] instead of scalar O(n³) loops: with M diagonal the
//! scaling changes nothing (√(s_i² m_ii) = s_i·√m_ii exactly, s_i a power
//! of two, so D̃⁻¹K̃D̃⁻¹ = D⁻¹KD⁻¹ entry for entry) and the exact diagonal
//! reduction is used in the given order (K's band is kept, and no ordering
//! is needed: row i of D⁻¹K is row i of K divided); with M coupled, faer's
//! blocked Cholesky and triangular solves on P S M S Pᵀ and P S K S Pᵀ
//! (the same operations, summed in another order). κ(M) and κ(M̃) are then
//! computed as in `eigen/spectrum.rs` (exact up to its size rule, Lanczos
//! from below beyond).

use super::eigen::{spectrum, Scaling};
use super::GeneralizedEigen;
use crate::error::{NumericError, Result};
use crate::linalg::profile::pattern::is_diagonal;
use crate::linalg::small::{
    cholesky, extreme_eigenvalues, jacobi_eigen, reduce_congruence, JACOBI_MAX_DOF,
};
use crate::linalg::Matrix;
use crate::rules::GRADING_RATIO;

/// Whether the diagonal of M or of K spans more than [`GRADING_RATIO`].
pub(crate) fn is_graded(mass: &Matrix, stiffness: &Matrix) -> bool {
    spread(mass) > GRADING_RATIO || spread(stiffness) > GRADING_RATIO
}

/// s_i = 2^round(−log₂(m_ii)/2) (1 for a non-positive or non-finite m_ii).
fn scale_factors(mass: &Matrix) -> Vec<f64> {
    (0..mass.dim())
        .map(|i| {
            let m = mass[(i, i)];
            if m > 0.0 && m.is_finite() {
                (-(m.log2() / 2.0).round()).exp2()
            } else {
                1.0
            }
        })
        .collect()
}

/// max/min of the positive diagonal entries (1 when there are none).
fn spread(a: &Matrix) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for i in 0..a.dim() {
        let d = a[(i, i)];
        if d > 0.0 {
            lo = lo.min(d);
            hi = hi.max(d);
        }
    }
    if hi > 0.0 {
        hi / lo
    } else {
        1.0
    }
}

/// The scaled solve; the returned `mass_min`/`mass_max` are the extreme
/// eigenvalues of M (reported as κ(M)), `scaled_mass_condition` is κ(M̃).
///
/// # Errors
/// [`NumericError::MassNotPositiveDefinite`] if M̃ has no Cholesky factor,
/// [`NumericError::Eigensolver`] if Jacobi (or faer) does not converge.
pub(crate) fn solve(mass: &Matrix, stiffness: &Matrix) -> Result<GeneralizedEigen> {
    let n = mass.dim();
    if n > JACOBI_MAX_DOF && is_diagonal(mass) {
        let mut eig = super::eigen::diagonal(mass, stiffness, None)?;
        let scaled = scale_factors(mass);
        let d = (0..n).map(|i| scaled[i] * scaled[i] * mass[(i, i)]);
        let (lo, hi) = d.fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
        eig.scaled_mass_condition = Some(hi / lo);
        return Ok(eig);
    }
    let s = scale_factors(mass);
    // Coordinates ordered by ascending scaled stiffness s_i²k_ii, so that
    // each row of L̃⁻¹ adds only rows of smaller scale to its own.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| {
        (s[i] * s[i] * stiffness[(i, i)]).total_cmp(&(s[j] * s[j] * stiffness[(j, j)]))
    });
    if n > JACOBI_MAX_DOF {
        let scaling = Scaling::Graded {
            s: &s,
            order: &order,
        };
        return super::eigen::dense(mass, stiffness, &scaling);
    }
    let (mass_min, mass_max) = spectrum::exact(mass)?;
    let scale = |a: &Matrix| -> Vec<f64> {
        let mut out = vec![0.0; n * n];
        for (i, &p) in order.iter().enumerate() {
            for (j, &q) in order.iter().enumerate() {
                out[i * n + j] = s[p] * a[(p, q)] * s[q];
            }
        }
        out
    };
    let (m, k) = (scale(mass), scale(stiffness));
    let mut l = vec![0.0; n * n];
    if !cholesky(&m, n, &mut l) {
        return Err(NumericError::MassNotPositiveDefinite {
            min_eigenvalue: mass_min,
        }
        .into());
    }
    let mut work = m.clone();
    let mut ev = vec![0.0; n];
    let scaled_condition = match extreme_eigenvalues(&mut work, n, &mut ev) {
        Ok((lo, hi)) => hi / lo,
        Err(e) => return Err(eigensolver("the scaled mass matrix", e.into())),
    };
    let (mut x, mut c) = (vec![0.0; n * n], vec![0.0; n * n]);
    reduce_congruence(&l, &k, n, &mut x, &mut c);
    let mut values = vec![0.0; n];
    let mut v = vec![0.0; n * n];
    jacobi_eigen(&mut c, n, &mut values, &mut v, &mut x)
        .map_err(|e| eigensolver(WHAT, e.into()))?;
    // φ = S L̃⁻ᵀ v, column by column (back substitution with L̃ᵀ).
    let mut vectors = faer::Mat::<f64>::zeros(n, n);
    let mut y = vec![0.0; n];
    for j in 0..n {
        for i in 0..n {
            y[i] = v[i * n + j];
        }
        for i in (0..n).rev() {
            let t: f64 = (i + 1..n).map(|p| l[p * n + i] * y[p]).sum();
            y[i] = (y[i] - t) / l[i * n + i];
        }
        for (i, &p) in order.iter().enumerate() {
            vectors[(p, j)] = s[p] * y[i];
        }
    }
    Ok(GeneralizedEigen {
        values,
        vectors,
        mass_min_eigenvalue: mass_min,
        mass_max_eigenvalue: mass_max,
        scaled_mass_condition: Some(scaled_condition),
    })
}

const WHAT: &str = "the scaled reduced stiffness matrix L̃⁻¹K̃L̃⁻ᵀ";

fn eigensolver(what: &'static str, source: crate::error::EigenFailure) -> crate::Error {
    NumericError::Eigensolver { what, source }.into()
}
