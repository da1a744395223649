//! [`Csr`]: the nonzeros of a dense [`Matrix`] in compressed sparse rows,
//! for the products of the modal self-checks on sparse models (chains,
//! finite elements) stored dense.
//!
//! ```text
//! ptr[i] .. ptr[i+1]     the entries of row i, columns ascending
//! (A x)_i = Σ_p vals[p]·x[cols[p]]     (|A||x| likewise with |vals|, |x|)
//! ```
//!
//! Built once by one O(n²) scan of the dense matrix; a product then costs
//! O(nnz) instead of O(n²). Exact zeros are left out, which changes no sum
//! (x + 0 = x exactly); the rounding of a row's sum is then bounded by
//! γ_k|A||x| with k = the row's nonzeros ([`Csr::max_row_terms`]), in any
//! summation order. Units are the caller's.

use super::Matrix;

/// A square matrix's nonzeros by rows.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Csr {
    ptr: Vec<usize>,
    cols: Vec<u32>,
    vals: Vec<f64>,
    max_row_terms: usize,
}

impl Csr {
    /// The nonzeros of `a`; `None` when it has more than `max_terms` (the
    /// scan stops there).
    pub(crate) fn from_dense(a: &Matrix, max_terms: usize) -> Option<Self> {
        let n = a.dim();
        let mut ptr = Vec::with_capacity(n + 1);
        let (mut cols, mut vals) = (Vec::new(), Vec::new());
        let mut max_row_terms = 0;
        ptr.push(0);
        for i in 0..n {
            for (j, &v) in a.row(i).iter().enumerate() {
                if v != 0.0 {
                    cols.push(j as u32);
                    vals.push(v);
                }
            }
            if vals.len() > max_terms {
                return None;
            }
            max_row_terms = max_row_terms.max(vals.len() - ptr[i]);
            ptr.push(vals.len());
        }
        Some(Self {
            ptr,
            cols,
            vals,
            max_row_terms,
        })
    }

    /// The dimension n.
    pub(crate) fn dim(&self) -> usize {
        self.ptr.len() - 1
    }

    /// The number of stored nonzeros.
    pub(crate) fn nnz(&self) -> usize {
        self.vals.len()
    }

    /// The most nonzeros in a row (at least 1).
    pub(crate) fn max_row_terms(&self) -> usize {
        self.max_row_terms.max(1)
    }

    /// The diagonal when every off-diagonal entry is zero.
    pub(crate) fn diagonal(&self) -> Option<Vec<f64>> {
        let n = self.dim();
        let mut d = vec![0.0; n];
        for (i, di) in d.iter_mut().enumerate() {
            for p in self.ptr[i]..self.ptr[i + 1] {
                if self.cols[p] as usize != i {
                    return None;
                }
                *di = self.vals[p];
            }
        }
        Some(d)
    }

    /// y = A x and z = |A||x|.
    pub(crate) fn mul_with_abs(&self, x: &[f64], y: &mut [f64], z: &mut [f64]) {
        for i in 0..self.dim() {
            let (mut s, mut a) = (0.0, 0.0);
            for p in self.ptr[i]..self.ptr[i + 1] {
                let (v, xq) = (self.vals[p], x[self.cols[p] as usize]);
                s += v * xq;
                a += v.abs() * xq.abs();
            }
            y[i] = s;
            z[i] = a;
        }
    }

    /// Y = A X for X with columns of length n (column-major faer matrices).
    pub(crate) fn mul_mat(&self, x: faer::MatRef<'_, f64>, mut y: faer::MatMut<'_, f64>) {
        for j in 0..x.ncols() {
            let xj = x.col(j);
            for i in 0..self.dim() {
                let mut s = 0.0;
                for p in self.ptr[i]..self.ptr[i + 1] {
                    s += self.vals[p] * xj[self.cols[p] as usize];
                }
                y[(i, j)] = s;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_are_those_of_the_dense_matrix() {
        let a = Matrix::from_rows(&[
            vec![2.0, -1.0, 0.0],
            vec![-1.0, 2.0, -1.0],
            vec![0.0, -1.0, 1.0],
        ]);
        let c = Csr::from_dense(&a, 9).unwrap();
        assert_eq!((c.dim(), c.nnz(), c.max_row_terms()), (3, 7, 3));
        assert!(Csr::from_dense(&a, 6).is_none());
        assert_eq!(c.diagonal(), None);
        let x = [1.0, -2.0, 0.5];
        let (mut y, mut z) = ([0.0; 3], [0.0; 3]);
        c.mul_with_abs(&x, &mut y, &mut z);
        assert_eq!(y.to_vec(), a.mul_vec(&x));
        assert_eq!(z, [4.0, 5.5, 2.5]);
        let xm = faer::Mat::from_fn(3, 2, |i, j| x[i] * (j + 1) as f64);
        let mut ym = faer::Mat::zeros(3, 2);
        c.mul_mat(xm.as_ref(), ym.as_mut());
        for i in 0..3 {
            assert_eq!(ym[(i, 1)], 2.0 * y[i]);
        }
        let d = Csr::from_dense(&Matrix::identity(2), 2).unwrap();
        assert_eq!(d.diagonal(), Some(vec![1.0, 1.0]));
    }
}
