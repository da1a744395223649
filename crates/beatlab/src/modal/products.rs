//! The products of all modes at once: Φ (n × m, the mass-normalised
//! eigenvectors as columns), KΦ, MΦ and ‖φᵢ‖_M = √(φᵢᵀMφᵢ), formed once
//! per modal analysis with matrix–matrix products (faer, BLAS-3, parallel)
//! and shared by the self-checks ([`super::checks`]) and the accuracy
//! bounds ([`super::accuracy`]).
//!
//! A diagonal matrix (the lumped masses of most models) is applied as a
//! row scaling, exactly (one rounding per entry), instead of a product.
//! Rounding of a product: |fl(AΦ) − AΦ| ≤ γ_n|A||Φ| for any summation
//! order, which [`ModeProducts::abs_product`] provides the right side of.

use crate::linalg::Matrix;
use faer::Mat;

/// Φ, KΦ, MΦ and the M-norms of the columns.
#[derive(Debug, Clone)]
pub(crate) struct ModeProducts {
    pub phi: Mat<f64>,
    pub kphi: Mat<f64>,
    pub mphi: Mat<f64>,
    /// ‖φᵢ‖_M per column.
    pub phi_m_norm: Vec<f64>,
}

impl ModeProducts {
    /// The products of the columns `vectors` with `mass` and `stiffness`.
    pub(crate) fn new(mass: &Matrix, stiffness: &Matrix, vectors: &Mat<f64>) -> Self {
        let n = mass.dim();
        let phi = vectors.clone();
        let kphi = product(stiffness, &phi, false);
        let mphi = product(mass, &phi, false);
        let phi_m_norm = (0..phi.ncols())
            .map(|j| {
                let (a, b) = (phi.col(j), mphi.col(j));
                (0..n).map(|i| a[i] * b[i]).sum::<f64>().sqrt()
            })
            .collect();
        Self {
            phi,
            kphi,
            mphi,
            phi_m_norm,
        }
    }

    /// |A||Φ| (entrywise absolute values).
    pub(crate) fn abs_product(&self, a: &Matrix) -> Mat<f64> {
        product(a, &self.phi, true)
    }
}

/// AΦ, or |A||Φ| with `abs`.
fn product(a: &Matrix, phi: &Mat<f64>, abs: bool) -> Mat<f64> {
    let n = a.dim();
    let f = |x: f64| if abs { x.abs() } else { x };
    if is_diagonal(a) {
        return Mat::from_fn(n, phi.ncols(), |i, j| f(a[(i, i)]) * f(phi[(i, j)]));
    }
    let am = Mat::from_fn(n, n, |i, j| f(a[(i, j)]));
    if abs {
        let pm = Mat::from_fn(n, phi.ncols(), |i, j| phi[(i, j)].abs());
        &am * &pm
    } else {
        &am * phi
    }
}

/// Whether every off-diagonal entry is exactly zero.
fn is_diagonal(a: &Matrix) -> bool {
    let n = a.dim();
    (0..n).all(|i| {
        a.row(i)
            .iter()
            .enumerate()
            .all(|(j, &v)| i == j || v == 0.0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_equal_matrix_vector_products() {
        let m = Matrix::from_rows(&[vec![2.0, 0.0], vec![0.0, 3.0]]);
        let k = Matrix::from_rows(&[vec![5.0, -1.0], vec![-1.0, 4.0]]);
        let v = vec![vec![1.0, -2.0], vec![0.5, 0.25]];
        let p = ModeProducts::new(&m, &k, &Mat::from_fn(2, 2, |i, j| v[j][i]));
        for (j, x) in v.iter().enumerate() {
            let (kx, mx) = (k.mul_vec(x), m.mul_vec(x));
            for i in 0..2 {
                assert_eq!(p.kphi[(i, j)], kx[i]);
                assert_eq!(p.mphi[(i, j)], mx[i]);
            }
            let mn = (x[0] * mx[0] + x[1] * mx[1]).sqrt();
            assert_eq!(p.phi_m_norm[j], mn);
        }
        let ak = p.abs_product(&k);
        assert_eq!(ak[(0, 0)], 5.0 * 1.0 + 1.0 * 2.0);
    }
}
