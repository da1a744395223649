//! Symmetric band matrices in row-wise lower band storage, their Cholesky
//! factor, and banded triangular solves on many right-hand sides.
//!
//! ```text
//! storage:   row i holds a_ij for j = i−b … i at data[i(b+1) + j − i + b]
//!            (entries with j < 0 are zero padding)
//! Cholesky:  l_ij = (a_ij − Σ_{k=max(0,i−b)}^{j−1} l_ik l_jk) / l_jj   (j < i)
//!            l_ii = √(a_ii − Σ_{k=max(0,i−b)}^{i−1} l_ik²)            n·b² flops
//! forward:   x_i = (y_i − Σ_{k=max(s,i−b)}^{i−1} l_ik x_k) / l_ii     2·n·b per column
//! backward:  Lᵀ x = y column-oriented: x_i = y_i/l_ii, y_k −= l_ik x_i (k = i−b … i−1)
//! ```
//!
//! L of a band matrix has the same band (no fill outside it), and every
//! entry is an inner product of at most b + 1 terms, so the rounding bounds
//! of dense Cholesky and substitution hold with n replaced by b + 1
//! (Higham, *Accuracy and Stability*, 2nd ed., Thms 8.5 and 10.3; γ_k =
//! k·u/(1 − k·u), u = 2⁻⁵³):
//!
//! ```text
//! L̂ L̂ᵀ = A + ΔA,        |ΔA| ≤ γ_{b+1} |L̂| |L̂ᵀ|
//! (L̂ + ΔL) x̂ = y,       |ΔL| ≤ γ_{b+1} |L̂|
//! ```
//!
//! A forward solve whose right-hand side is zero above row s starts at s:
//! the rows above stay zero exactly (`start`), which is how the reduction
//! skips the structural zeros of a banded K. The inner products are summed
//! with four accumulators (vectorised; the bound above is for any order).

use crate::linalg::Matrix;
use faer::MatMut;
use rayon::prelude::*;

/// A symmetric band matrix (lower band), or its Cholesky factor.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    n: usize,
    b: usize,
    data: Vec<f64>,
}

/// Columns per parallel task of the multi-column solves.
/// Band storage and the band reduction (`modal::eigen`, `modal::factor`,
/// `linalg::profile::band::has_cholesky_factor`) are used for half-bandwidths b ≤ n/`BAND_FRACTION`: there
/// the band reduction's 3·n²·b flops are at most a fifth of the dense
/// reduction's (n³/3 + 2n³ + n³) and the parallel blocked dense kernels do
/// not catch up (measured at n = 1000 and 3000, docs/METHODS.md).
pub(crate) const BAND_FRACTION: usize = 16;

const CHUNK: usize = 8;

impl Band {
    /// The lower band of half-width `b` of P A Pᵀ, where new index k is old
    /// index `order[k]` (the identity when `order` is `None`); entries of A
    /// outside the band are not read (the caller measured the band).
    pub fn from_dense(a: &Matrix, b: usize, order: Option<&[usize]>) -> Self {
        let n = a.dim();
        let p = |k: usize| order.map_or(k, |o| o[k]);
        let mut data = vec![0.0; n * (b + 1)];
        for i in 0..n {
            for j in i.saturating_sub(b)..=i {
                data[i * (b + 1) + j + b - i] = a[(p(i), p(j))];
            }
        }
        Self { n, b, data }
    }

    /// Row i of the band: entries j = i−b … i (the first b − i are padding
    /// when i < b).
    /// The band of half-bandwidth `b` of the symmetric matrix whose
    /// lower-triangle entries (i ≥ j) are `f(i, j)`.
    pub(crate) fn from_fn(n: usize, b: usize, f: impl Fn(usize, usize) -> f64) -> Self {
        let mut data = vec![0.0; n * (b + 1)];
        for i in 0..n {
            for j in i.saturating_sub(b)..=i {
                data[i * (b + 1) + j + b - i] = f(i, j);
            }
        }
        Self { n, b, data }
    }

    fn row(&self, i: usize) -> &[f64] {
        &self.data[i * (self.b + 1)..(i + 1) * (self.b + 1)]
    }

    /// Overwrites the band with its Cholesky factor L. Returns the row at
    /// which a pivot was not positive (or not finite) when A is not
    /// positive definite; the band is then left partly factored.
    pub fn factor(&mut self) -> Result<(), usize> {
        let (n, b, w) = (self.n, self.b, self.b + 1);
        for i in 0..n {
            let j0 = i.saturating_sub(b);
            let (done, rest) = self.data.split_at_mut(i * w);
            let row_i = &mut rest[..w];
            for j in j0..=i {
                // Entries k = j0 … j−1 of rows i and j.
                let len = j - j0;
                let lo_i = j0 + b - i;
                let s = if j < i {
                    let row_j = &done[j * w..(j + 1) * w];
                    let lo_j = j0 + b - j;
                    row_i[j + b - i] - dot(&row_i[lo_i..lo_i + len], &row_j[lo_j..lo_j + len])
                } else {
                    row_i[b] - dot(&row_i[lo_i..lo_i + len], &row_i[lo_i..lo_i + len])
                };
                if j < i {
                    row_i[j + b - i] = s / done[j * w + b];
                } else if s > 0.0 && s.is_finite() {
                    row_i[b] = s.sqrt();
                } else {
                    return Err(i);
                }
            }
        }
        Ok(())
    }

    /// y = A x for the symmetric A stored (before [`Band::factor`]).
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let b = self.b;
        y.fill(0.0);
        for i in 0..self.n {
            let j0 = i.saturating_sub(b);
            let row = &self.row(i)[j0 + b - i..];
            y[i] += dot(row, &x[j0..=i]);
            for (k, &a) in row[..row.len() - 1].iter().enumerate() {
                y[j0 + k] += a * x[i];
            }
        }
    }

    /// Solves L x = y in place (`x` holds y on entry); y is zero above row
    /// `start`, which the sweep skips.
    pub fn solve_lower(&self, x: &mut [f64], start: usize) {
        let b = self.b;
        for i in start..self.n {
            let k0 = start.max(i.saturating_sub(b));
            let row = self.row(i);
            let s = dot(&row[k0 + b - i..b], &x[k0..i]);
            x[i] = (x[i] - s) / row[b];
        }
    }

    /// Solves Lᵀ x = y in place (`x` holds y on entry).
    pub fn solve_upper(&self, x: &mut [f64]) {
        let b = self.b;
        for i in (0..self.n).rev() {
            let row = self.row(i);
            let xi = x[i] / row[b];
            x[i] = xi;
            let k0 = i.saturating_sub(b);
            for (xk, &l) in x[k0..i].iter_mut().zip(&row[k0 + b - i..b]) {
                *xk -= l * xi;
            }
        }
    }

    /// L X = Y in place for every column of `y` (in parallel); column j of Y
    /// is zero above row `start(j)`.
    pub fn solve_lower_columns(&self, y: MatMut<'_, f64>, start: impl Fn(usize) -> usize + Sync) {
        y.par_col_chunks_mut(CHUNK)
            .enumerate()
            .for_each(|(c, mut chunk)| {
                for j in 0..chunk.ncols() {
                    let col = column(chunk.as_mut(), j);
                    self.solve_lower(col, start(c * CHUNK + j).min(self.n));
                }
            });
    }

    /// Lᵀ X = Y in place for every column of `y` (in parallel).
    pub fn solve_upper_columns(&self, y: MatMut<'_, f64>) {
        y.par_col_chunks_mut(CHUNK).for_each(|mut chunk| {
            for j in 0..chunk.ncols() {
                self.solve_upper(column(chunk.as_mut(), j));
            }
        });
    }
}

/// Largest n for which [`has_cholesky_factor`] factors on the stack.
const SMALL_FACTOR_MAX_DOF: usize = 8;

/// Whether A + τI (A symmetric, its lower triangle read) has a Cholesky
/// factor: in band storage when A's half-bandwidth b is at most
/// n/[`BAND_FRACTION`]
/// (O(n·b²)), with faer's dense factor otherwise (n³/3), and for n ≤
/// [`SMALL_FACTOR_MAX_DOF`] with the allocation-free
/// [`crate::linalg::small::cholesky`] on the stack (faer's factor, its
/// allocation and set-up, was 5 % of the tune loop's time on the paper's
/// pair, whose trial points check two factors each). All
/// are the same Cholesky arithmetic up to the order of the sums, so they
/// decide alike up to rounding.
pub(crate) fn has_cholesky_factor(a: &Matrix, tau: f64) -> bool {
    let n = a.dim();
    if n <= SMALL_FACTOR_MAX_DOF {
        let mut shifted = [0.0; SMALL_FACTOR_MAX_DOF * SMALL_FACTOR_MAX_DOF];
        let mut l = [0.0; SMALL_FACTOR_MAX_DOF * SMALL_FACTOR_MAX_DOF];
        for i in 0..n {
            for j in 0..n {
                shifted[i * n + j] = a[(i, j)] + if i == j { tau } else { 0.0 };
            }
        }
        return crate::linalg::small::cholesky(&shifted, n, &mut l);
    }
    let b = super::pattern::half_bandwidth(a);
    if b > n / BAND_FRACTION {
        let mut dense = a.to_faer();
        for i in 0..n {
            dense[(i, i)] += tau;
        }
        return dense.llt(faer::Side::Lower).is_ok();
    }
    let mut band = Band::from_fn(
        n,
        b,
        |i, j| if i == j { a[(i, i)] + tau } else { a[(i, j)] },
    );
    band.factor().is_ok()
}

/// Column j of a column-major faer matrix as a slice.
fn column(m: MatMut<'_, f64>, j: usize) -> &mut [f64] {
    m.col_mut(j)
        .try_as_col_major_mut()
        .expect("faer columns are contiguous")
        .as_slice_mut()
}

/// Σ a_k b_k with four accumulators.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut s = [0.0f64; 4];
    let (ca, ra) = a.split_at(n - n % 4);
    let (cb, rb) = b.split_at(n - n % 4);
    for (x, y) in ca.chunks_exact(4).zip(cb.chunks_exact(4)) {
        for k in 0..4 {
            s[k] += x[k] * y[k];
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (s[0] + s[1]) + (s[2] + s[3]) + tail
}
