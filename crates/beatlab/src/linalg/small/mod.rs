//! Allocation-free dense linear algebra for small matrices (n ≲ a dozen),
//! on plain row-major `&[f64]` slices of length n².
//!
//! | operation | function | cost |
//! |---|---|---|
//! | A = L Lᵀ (Cholesky) | [`cholesky`] | n³/3 |
//! | L⁻¹ (inverse factor) | [`inverse_lower`] | n³/3 |
//! | C = L⁻¹ A L⁻ᵀ (two triangular solves, symmetrised) | [`reduce_congruence`] | 2n³ |
//! | C = T A Tᵀ (explicit T) | [`congruence`] | 2n³ |
//! | y = A x | [`mul_vec`] | n² |
//! | A += v·g gᵀ (sparse g, exactly symmetric) | [`add_rank_one`] | nnz(g)² |
//! | eigenvalues of symmetric A (cyclic Jacobi) | [`jacobi_eigenvalues`] | ≈ 6n³ per sweep… 3–6 sweeps |
//! | eigenvalues and eigenvectors (same rotations, accumulated) | [`jacobi_eigen`] | ≈ 9n³ per sweep |
//! | smallest and largest eigenvalue | [`extreme_eigenvalues`] | Jacobi, or faer past [`JACOBI_MAX_DOF`] |
//! | 3 × 3 solve (partial pivoting) | [`solve3`] | 27 |
//!
//! # Why not faer here
//!
//! faer (used by [`crate::modal`] for the modal analysis proper) is built for
//! large matrices: each call allocates its workspace and pays a fixed set-up
//! cost. The map engine and the coalescence search solve one tiny pencil per
//! grid cell, 10⁴–10⁸ times, with buffers they reuse, from many threads.
//! Measured (`cargo bench -p beatlab-bench --bench small_linalg`: eigenvalues
//! of one symmetric positive definite n × n matrix, median per call, on this
//! project's 2-core machine; table in `bench/README.md`):
//!
//! | n | 2 | 3 | 4 | 6 | 8 | 12 | 16 |
//! |---|---|---|---|---|---|---|---|
//! | [`jacobi_eigenvalues`] | 0.08 µs | 0.63 µs | 1.4 µs | 4.1 µs | 9.9 µs | 32 µs | 71 µs |
//! | faer `self_adjoint_eigenvalues` | 1.3 µs | 2.4 µs | 2.9 µs | 5.6 µs | 8.2 µs | 15 µs | 26 µs |
//!
//! so for speed alone the crossover is n ≈ 7. [`JACOBI_MAX_DOF`] is 12
//! nevertheless: n = 3 maps take the closed form first (Jacobi only for the
//! cells it declines), the per-cell path for n ≥ 4 is the fallback of the
//! row-wise engine, and two-sided Jacobi on a positive definite matrix keeps
//! *relative* accuracy of small eigenvalues where the matrix is scaled
//! diagonally dominant (Demmel & Veselić 1992), which a tridiagonal QR solver
//! does not; up to n = 12 that costs at most 2× per cell. Past 12, faer.
//!
//! # Accuracy
//! Cholesky and the triangular solves are backward stable (‖ΔA‖ ≲ c·n·ε‖A‖);
//! cyclic Jacobi is backward stable with absolute eigenvalue error a small
//! multiple of ε‖A‖₂ (and high *relative* accuracy on well-scaled positive
//! definite matrices). Each function is tested against faer in residual
//! form in `tests.rs`.
//!
//! # Panics
//! Slices shorter than n² (or n) panic on indexing; none of these functions
//! allocates.

mod cholesky;
pub(crate) mod jacobi;

pub use cholesky::{cholesky, cholesky_solve, congruence, inverse_lower, reduce_congruence};
pub use jacobi::{
    extreme_eigenvalues, jacobi_eigen, jacobi_eigenvalues, NotConverged, JACOBI_MAX_DOF,
    JACOBI_MAX_SWEEPS, JACOBI_VECTORS_MAX_DOF,
};

/// y = A x for the n × n row-major `a`.
pub fn mul_vec(a: &[f64], n: usize, x: &[f64], y: &mut [f64]) {
    for p in 0..n {
        y[p] = (0..n).map(|q| a[p * n + q] * x[q]).sum();
    }
}

/// `a += value · g gᵀ` for a sparse vector g given as (index, coefficient).
/// Only the pairs i ≤ j are computed and then mirrored, so the result is
/// exactly symmetric when `a` was.
pub fn add_rank_one(a: &mut [f64], n: usize, value: f64, g: &[(usize, f64)]) {
    for &(i, gi) in g {
        for &(j, gj) in g {
            if i <= j {
                let v = value * gi * gj;
                a[i * n + j] += v;
                if i != j {
                    a[j * n + i] += v;
                }
            }
        }
    }
}

/// Solves the 3 × 3 system A x = b by Gaussian elimination with partial
/// pivoting; `None` when a pivot is zero or NaN, or x is not finite.
pub fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> Option<[f64; 3]> {
    for c in 0..3 {
        let p = (c..3).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c] == 0.0 || a[p][c].is_nan() {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..3 {
            let f = a[r][c] / a[c][c];
            for q in c..3 {
                a[r][q] -= f * a[c][q];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; 3];
    for c in (0..3).rev() {
        let s: f64 = (c + 1..3).map(|q| a[c][q] * x[q]).sum();
        x[c] = (b[c] - s) / a[c][c];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}
