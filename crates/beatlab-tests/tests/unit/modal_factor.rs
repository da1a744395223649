//! Moved from `crates/beatlab/src/modal/factor.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::modal::factor::*;
use beatlab::linalg::Matrix;
use faer::Mat;

/// The tridiagonal (−1, 2 + h, −1) of size n and a diagonal M.
fn chain(n: usize) -> (Matrix, Matrix) {
    let mut k = Matrix::zeros(n);
    let mut m = Matrix::zeros(n);
    for i in 0..n {
        k[(i, i)] = 2.0 + 1e-3 * i as f64;
        m[(i, i)] = 1.0 + (i % 3) as f64;
        if i + 1 < n {
            k[(i, i + 1)] = -1.0;
            k[(i + 1, i)] = -1.0;
        }
    }
    (k, m)
}

#[test]
fn the_band_factor_solves_as_the_dense_one() {
    let n = 400;
    let (k, m) = chain(n);
    let sigma = 0.25;
    let band = Factor::new(&k, Some((sigma, &m))).unwrap();
    assert!(matches!(band, Factor::Band(_)));
    let mut shifted = k.to_faer();
    shifted += faer::Scale(sigma) * m.to_faer();
    let dense = Factor::Dense(shifted.llt(faer::Side::Lower).unwrap().L().to_owned());
    let x = Mat::from_fn(n, 3, |i, j| ((i * 7 + j * 13) % 11) as f64 - 5.0);
    let (a, b) = (band.solve(&x), dense.solve(&x));
    // (K + σM)·A⁻¹x = x to the solve's backward error, for both.
    let back = &shifted * &a;
    let tol = 64.0 * n as f64 * f64::EPSILON;
    for j in 0..3 {
        let scale = x.col(j).norm_l2();
        assert!((back.col(j) - x.col(j)).norm_l2() <= tol * 4.0 * scale);
        assert!((a.col(j) - b.col(j)).norm_l2() <= tol * a.col(j).norm_l2() * 32.0);
    }
    let (mut la, mut lb) = (x.clone(), x.clone());
    let mass = Factor::new(&m, None).unwrap();
    assert!(matches!(mass, Factor::Band(_)));
    mass.solve_lower_in_place(la.as_mut());
    Factor::Dense(m.to_faer().llt(faer::Side::Lower).unwrap().L().to_owned())
        .solve_lower_in_place(lb.as_mut());
    for i in 0..n {
        // L = diag(√m_i): the quotients agree to one rounding.
        assert!((la[(i, 0)] - lb[(i, 0)]).abs() <= 2.0 * f64::EPSILON * la[(i, 0)].abs());
    }
}

#[test]
fn small_and_wide_matrices_keep_the_dense_factor() {
    let (k, _) = chain(100);
    assert!(matches!(Factor::new(&k, None), Some(Factor::Dense(_))));
    let mut neg = chain(300).0;
    neg[(5, 5)] = -10.0;
    assert!(Factor::new(&neg, None).is_none());
}

/// A dense SPD matrix of size n: B Bᵀ/n + I with B's entries in [−1, 1].
fn dense_spd(n: usize, seed: u64) -> Matrix {
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64) / (1u64 << 52) as f64 - 1.0
    };
    let b = Mat::from_fn(n, n, |_, _| next());
    let a = &b * b.transpose() * faer::Scale(1.0 / n as f64);
    let mut m = Matrix::zeros(n);
    for i in 0..n {
        for j in 0..n {
            m[(i, j)] = 0.5 * (a[(i, j)] + a[(j, i)]) + if i == j { 1.0 } else { 0.0 };
        }
    }
    m
}

#[test]
fn the_dense_factor_is_faers_llt_bit_for_bit_and_a_given_one_is_too() {
    let n = 300;
    let a = dense_spd(n, 7);
    let llt = a.to_faer().llt(faer::Side::Lower).unwrap();
    let Some(Factor::Dense(l)) = Factor::new(&a, None) else {
        panic!("a dense 300 × 300 matrix is factored densely");
    };
    assert!(l.as_ref() == llt.L(), "L differs from faer's Llt");
    let x = Mat::from_fn(n, 2, |i, j| ((i * 5 + j * 3) % 7) as f64 - 3.0);
    let want = faer::linalg::solvers::Solve::solve(&llt, &x);
    let given = Factor::from_dense_lower(&a, l.clone()).expect("a's own factor is taken");
    assert!(
        given.solve(&x) == want,
        "the solve differs from faer's Llt::solve"
    );
    let mut lower = x.clone();
    given.solve_lower_in_place(lower.as_mut());
    let mut want_lower = x.clone();
    llt.L().solve_lower_triangular_in_place(want_lower.as_mut());
    assert!(lower == want_lower);
}

#[test]
fn a_factor_of_another_matrix_or_of_a_band_is_not_taken() {
    let n = 300;
    let a = dense_spd(n, 7);
    let other = Factor::new(&dense_spd(n, 8), None);
    let Some(Factor::Dense(l_other)) = other else {
        panic!("dense");
    };
    assert!(Factor::from_dense_lower(&a, l_other).is_none());
    // One entry of a's own factor off by 1e-9 relative on the diagonal.
    let Some(Factor::Dense(mut l)) = Factor::new(&a, None) else {
        panic!("dense");
    };
    l[(17, 17)] *= 1.0 + 1e-9;
    assert!(Factor::from_dense_lower(&a, l).is_none());
    // A chain is band-stored by Factor::new: a dense L of it is not taken.
    let (k, _) = chain(n);
    let l_chain = k.to_faer().llt(faer::Side::Lower).unwrap().L().to_owned();
    assert!(Factor::from_dense_lower(&k, l_chain).is_none());
}
