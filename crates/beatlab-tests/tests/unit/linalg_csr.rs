//! Moved from `crates/beatlab/src/linalg/csr.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::linalg::csr::*;
use beatlab::linalg::Matrix;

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
