//! The scaled reduction of graded pencils (the method is described in
//! [`crate::modal::graded`], which detects them): exact scaling by powers
//! of two, ascending-stiffness order, Cholesky of M̃, Jacobi on C̃ for
//! n ≤ [`JACOBI_MAX_DOF`]; past it, the kernels of [`super::reduce`].

use super::spectrum;
use super::{dense, diagonal, Scaling};
use crate::error::{NumericError, Result};
use crate::linalg::profile::pattern::is_diagonal;
use crate::linalg::small::{
    cholesky, extreme_eigenvalues, jacobi_eigen, reduce_congruence, JACOBI_MAX_DOF,
};
use crate::linalg::Matrix;
use crate::modal::graded::scale_factors;
use crate::modal::GeneralizedEigen;

/// The scaled solve; the returned `mass_min`/`mass_max` are the extreme
/// eigenvalues of M (reported as κ(M)), `scaled_mass_condition` is κ(M̃).
///
/// # Errors
/// [`NumericError::MassNotPositiveDefinite`] if M̃ has no Cholesky factor,
/// [`NumericError::Eigensolver`] if Jacobi (or faer) does not converge.
pub(crate) fn solve(mass: &Matrix, stiffness: &Matrix) -> Result<GeneralizedEigen> {
    let n = mass.dim();
    if n > JACOBI_MAX_DOF && is_diagonal(mass) {
        let mut eig = diagonal(mass, stiffness, None)?;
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
        return dense(mass, stiffness, &scaling);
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
        mass_factor: None,
    })
}

const WHAT: &str = "the scaled reduced stiffness matrix L̃⁻¹K̃L̃⁻ᵀ";

fn eigensolver(what: &'static str, source: crate::error::EigenFailure) -> crate::Error {
    NumericError::Eigensolver { what, source }.into()
}
