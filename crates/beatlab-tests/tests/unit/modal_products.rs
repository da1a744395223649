//! Moved from `crates/beatlab/src/modal/products.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::modal::products::*;
use beatlab::linalg::Matrix;
use faer::Mat;

#[test]
fn products_equal_matrix_vector_products() {
    let m = Matrix::from_rows(&[vec![2.0, 0.0], vec![0.0, 3.0]]);
    let k = Matrix::from_rows(&[vec![5.0, -1.0], vec![-1.0, 4.0]]);
    let v = [vec![1.0, -2.0], vec![0.5, 0.25]];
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
