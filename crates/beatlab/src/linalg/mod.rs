//! Dense square matrices in row-major order, and the few vector operations the
//! rest of the library needs.
//!
//! [`Matrix`] is a plain value type (serialised as a list of rows) so that the
//! public API does not expose a linear-algebra crate's types. Two engines do
//! the work:
//!
//! - `faer`, for the modal analysis proper ([`crate::modal`]: the symmetric
//!   generalised eigenproblem with vectors, through `eigh`, which scales the
//!   matrix to unit size by a power of two first) and for the factor of
//!   [`Cholesky`];
//! - [`small`], allocation-free kernels on row-major slices for the tiny
//!   pencils solved once per grid cell by the map engine and the coalescence
//!   search (Cholesky, triangular solves, inverse factor, congruences,
//!   Jacobi eigenvalues, 3 × 3 solves, rank-one updates); its module doc gives
//!   the measured crossover with faer.
//!
//! Norms: [`Matrix::norm_fro`] is the Frobenius norm ‖A‖_F = √(Σ a_ij²), which
//! bounds the 2-norm from above; [`norm2`] is the Euclidean vector norm.

pub(crate) mod band;
pub(crate) mod csr;
pub(crate) mod eigh;
pub(crate) mod pow2;
pub(crate) mod profile;
pub mod small;

/// The crate's complex number (FRF values, damped eigenvalues and vectors):
/// `num_complex::Complex64`, from the `num-complex` dependency the crate owns,
/// so that the public API names no type of the linear-algebra backend
/// (faer, which uses the same type inside, can be upgraded without
/// breaking users).
pub use num_complex::Complex64;

pub(crate) use csr::Csr;
pub(crate) use eigh::symmetric_eigen;
pub(crate) use pow2::{binary_exponent, ldexp};

use serde::{Serialize, Serializer};

/// A dense n × n matrix stored row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrix {
    n: usize,
    data: Vec<f64>,
}

impl Matrix {
    /// The n × n zero matrix.
    pub fn zeros(n: usize) -> Self {
        Self {
            n,
            data: vec![0.0; n * n],
        }
    }

    /// The n × n identity.
    pub fn identity(n: usize) -> Self {
        let mut m = Self::zeros(n);
        for i in 0..n {
            m[(i, i)] = 1.0;
        }
        m
    }

    /// A matrix from rows.
    ///
    /// # Panics
    /// If the rows are not all of length `rows.len()`.
    pub fn from_rows(rows: &[Vec<f64>]) -> Self {
        let n = rows.len();
        let mut m = Self::zeros(n);
        for (i, r) in rows.iter().enumerate() {
            assert_eq!(r.len(), n, "row {i} has {} entries, expected {n}", r.len());
            m.data[i * n..(i + 1) * n].copy_from_slice(r);
        }
        m
    }

    /// The dimension n.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// The rows as vectors.
    pub fn to_rows(&self) -> Vec<Vec<f64>> {
        self.data
            .chunks(self.n.max(1))
            .map(|r| r.to_vec())
            .collect()
    }

    /// The entries, row-major.
    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }

    /// The entries, row-major, to change in place.
    pub fn as_mut_slice(&mut self) -> &mut [f64] {
        &mut self.data
    }

    /// Row `i` as a slice.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.n..(i + 1) * self.n]
    }

    /// Adds `value · g gᵀ` for a sparse vector g given as (index, coefficient).
    /// Only the upper triangle is computed and then mirrored, so the result is
    /// exactly symmetric.
    pub fn add_rank_one(&mut self, value: f64, g: &[(usize, f64)]) {
        small::add_rank_one(&mut self.data, self.n, value, g);
    }

    /// y = A x.
    pub fn mul_vec(&self, x: &[f64]) -> Vec<f64> {
        (0..self.n).map(|i| dot(self.row(i), x)).collect()
    }

    /// Frobenius norm.
    pub fn norm_fro(&self) -> f64 {
        self.data.iter().map(|v| v * v).sum::<f64>().sqrt()
    }

    /// Largest |a_ij|.
    pub fn max_abs(&self) -> f64 {
        self.data.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// The first (i, j) with i < j where |a_ij − a_ji| > tol, if any.
    pub fn asymmetry(&self, tol: f64) -> Option<(usize, usize)> {
        for i in 0..self.n {
            for j in i + 1..self.n {
                if (self[(i, j)] - self[(j, i)]).abs() > tol {
                    return Some((i, j));
                }
            }
        }
        None
    }

    /// As a faer matrix.
    #[doc(hidden)]
    pub fn to_faer(&self) -> faer::Mat<f64> {
        tiled_from_fn(self.n, self.n, |i, j| self[(i, j)])
    }
}

/// `faer::Mat::from_fn(rows, cols, f)` (the same entries, f called once per
/// entry), with f called tile by tile (32 × 32) instead of column by column.
/// When f reads a row-major n × n array (a [`Matrix`]), a column-by-column
/// walk touches a new memory page per entry; at n = 3000 those TLB misses
/// made each conversion ≈ 0.2 s, a quarter of a dense self-check.
pub fn tiled_from_fn(rows: usize, cols: usize, f: impl Fn(usize, usize) -> f64) -> faer::Mat<f64> {
    const TILE: usize = 32;
    let mut out = faer::Mat::<f64>::zeros(rows, cols);
    for i0 in (0..rows).step_by(TILE) {
        for j0 in (0..cols).step_by(TILE) {
            for j in j0..(j0 + TILE).min(cols) {
                for i in i0..(i0 + TILE).min(rows) {
                    out[(i, j)] = f(i, j);
                }
            }
        }
    }
    out
}

impl std::ops::Index<(usize, usize)> for Matrix {
    type Output = f64;
    fn index(&self, (i, j): (usize, usize)) -> &f64 {
        &self.data[i * self.n + j]
    }
}

impl std::ops::IndexMut<(usize, usize)> for Matrix {
    fn index_mut(&mut self, (i, j): (usize, usize)) -> &mut f64 {
        &mut self.data[i * self.n + j]
    }
}

impl Serialize for Matrix {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.to_rows().serialize(s)
    }
}

/// A Cholesky factor A = L Lᵀ of a symmetric positive definite matrix,
/// factored by faer and kept as a plain lower-triangular [`Matrix`] so that
/// the per-step solves of the time integrators (small n, called 10⁴–10⁶
/// times) are two allocation-free triangular sweeps.
#[derive(Debug, Clone, PartialEq)]
pub struct Cholesky {
    l: Matrix,
    /// Lᵀ, so that the backward sweep reads rows (contiguous), in the same
    /// order of operations as a sweep over the columns of L.
    lt: Matrix,
}

impl Cholesky {
    /// Factors `a`; `None` if it is not positive definite.
    pub fn new(a: &Matrix) -> Option<Self> {
        let llt = a.to_faer().llt(faer::Side::Lower).ok()?;
        let f = llt.L();
        let n = a.dim();
        let mut l = Matrix::zeros(n);
        let mut lt = Matrix::zeros(n);
        for i in 0..n {
            for j in 0..=i {
                l[(i, j)] = f[(i, j)];
                lt[(j, i)] = f[(i, j)];
            }
        }
        Some(Self { l, lt })
    }

    /// Overwrites `b` with A⁻¹ b.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        let n = self.l.dim();
        for i in 0..n {
            let row = self.l.row(i);
            let s: f64 = b[..i].iter().zip(&row[..i]).map(|(x, l)| x * l).sum();
            b[i] = (b[i] - s) / row[i];
        }
        for i in (0..n).rev() {
            let row = self.lt.row(i);
            let mut s = 0.0;
            for k in i + 1..n {
                s += row[k] * b[k];
            }
            b[i] = (b[i] - s) / row[i];
        }
    }

    /// A⁻¹ B for a square B (column by column).
    pub fn solve_matrix(&self, b: &Matrix) -> Matrix {
        let n = b.dim();
        let mut out = Matrix::zeros(n);
        let mut col = vec![0.0; n];
        for j in 0..n {
            for i in 0..n {
                col[i] = b[(i, j)];
            }
            self.solve_in_place(&mut col);
            for i in 0..n {
                out[(i, j)] = col[i];
            }
        }
        out
    }
}

/// Σ aᵢ bᵢ.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Euclidean norm.
pub fn norm2(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}
