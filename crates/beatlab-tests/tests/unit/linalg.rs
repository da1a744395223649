//! Moved from `crates/beatlab/src/linalg/mod.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::linalg::*;

#[test]
fn rank_one_is_symmetric_and_correct() {
    let mut m = Matrix::zeros(3);
    m.add_rank_one(8.0, &[(0, 1.0), (1, 0.5)]);
    assert_eq!(
        m.to_rows(),
        vec![vec![8.0, 4.0, 0.0], vec![4.0, 2.0, 0.0], vec![0.0; 3]]
    );
    assert!(m.asymmetry(0.0).is_none());
    assert_eq!(m.mul_vec(&[1.0, 2.0, 3.0]), vec![16.0, 8.0, 0.0]);
    assert_eq!(Matrix::identity(2).norm_fro(), 2f64.sqrt());
}

#[test]
fn cholesky_solves() {
    let a = Matrix::from_rows(&[
        vec![4.0, 2.0, 0.0],
        vec![2.0, 5.0, 1.0],
        vec![0.0, 1.0, 3.0],
    ]);
    let c = Cholesky::new(&a).unwrap();
    let x = [1.0, -2.0, 0.5];
    let mut b = a.mul_vec(&x);
    c.solve_in_place(&mut b);
    for (p, q) in b.iter().zip(x) {
        assert!((p - q).abs() < 1e-15, "{b:?}");
    }
    let inv = c.solve_matrix(&a);
    assert!((inv[(0, 0)] - 1.0).abs() < 1e-15 && inv[(1, 0)].abs() < 1e-15);
    assert!(Cholesky::new(&Matrix::from_rows(&[vec![1.0, 2.0], vec![2.0, 1.0]])).is_none());
}
