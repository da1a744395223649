//! Moved from `crates/beatlab/src/sparse/twisted.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::sparse::matrix::PARALLEL_MIN_DIM;
use beatlab::__internals::sparse::pivot::PivotFailure;
use beatlab::__internals::sparse::twisted::*;
use beatlab::sparse::FactorKind;

/// Band storage of the tridiagonal with diagonal `d` and subdiagonal `e`.
fn storage(d: &[f64], e: &[f64]) -> Vec<f64> {
    let mut a = vec![0.0; 2 * d.len()];
    for (i, &v) in d.iter().enumerate() {
        a[2 * i] = v;
    }
    for (i, &v) in e.iter().enumerate() {
        a[2 * i + 1] = v;
    }
    a
}

/// max |Ax − b| / (max|A|·max|x|) for the solution of A x = b.
fn residual(d: &[f64], e: &[f64], f: &Twisted) -> f64 {
    let n = d.len();
    let b: Vec<f64> = (0..n).map(|i| ((i * 13 % 17) as f64 - 8.0) / 3.0).collect();
    let mut x = b.clone();
    f.solve(&mut x);
    let ax = |i: usize| {
        let mut s = d[i] * x[i];
        if i > 0 {
            s += e[i - 1] * x[i - 1];
        }
        if i + 1 < n {
            s += e[i] * x[i + 1];
        }
        s
    };
    let worst = (0..n).map(|i| (ax(i) - b[i]).abs()).fold(0.0, f64::max);
    let big = d.iter().chain(e).fold(0.0f64, |m, v| m.max(v.abs()));
    worst / (big * x.iter().fold(0.0f64, |m, v| m.max(v.abs())))
}

#[test]
fn solves_are_backward_stable_at_every_size_and_on_one_core_or_two() {
    for n in [1, 2, 3, 4, 7, 100, PARALLEL_MIN_DIM + 5] {
        for (shift, kind) in [(0.0, FactorKind::Llt), (2.7, FactorKind::Ldlt)] {
            let d: Vec<f64> = (0..n).map(|i| 3.0 + (i % 3) as f64 - shift).collect();
            let e: Vec<f64> = (0..n - 1).map(|i| -1.0 + 0.2 * (i % 5) as f64).collect();
            let f = Twisted::factor(n, storage(&d, &e), kind).unwrap();
            let r = residual(&d, &e, &f);
            assert!(r <= 32.0 * f64::EPSILON, "n {n}, shift {shift}: {r:e}");
            // One thread: the same bits.
            let b: Vec<f64> = (0..n).map(|i| (i % 11) as f64 - 5.0).collect();
            let (mut x1, mut x2) = (b.clone(), b);
            f.solve(&mut x1);
            rayon::ThreadPoolBuilder::new()
                .num_threads(1)
                .build()
                .unwrap()
                .install(|| f.solve(&mut x2));
            assert!(x1 == x2, "n {n}: threads changed the result");
        }
    }
}

#[test]
fn the_inertia_counts_the_chain_eigenvalues_below_the_shift() {
    // tridiag(−1, 2, −1): λ_j = 2 − 2cos(jπ/(n + 1)).
    for n in [1, 2, 5, 40, 41] {
        for sigma in [0.1, 1.1, 2.5, 3.9] {
            let below = (1..=n)
                .filter(|&j| {
                    2.0 - 2.0 * (j as f64 * std::f64::consts::PI / (n + 1) as f64).cos() < sigma
                })
                .count();
            let a = storage(&vec![2.0 - sigma; n], &vec![-1.0; n - 1]);
            let f = Twisted::factor(n, a, FactorKind::Ldlt).unwrap();
            assert_eq!(f.negative_pivots(), below, "n {n}, σ = {sigma}");
        }
    }
}

#[test]
fn failing_pivots_are_named_top_half_first_then_bottom_then_twist() {
    let n = 10; // k = 5
    let (d, e) = (vec![2.0; n], vec![-1.0; n - 1]);
    let mut top = d.clone();
    top[2] = -1.0;
    top[8] = -1.0;
    let fail = |d: &[f64], kind| Twisted::factor(n, storage(d, &e), kind).err();
    assert_eq!(
        fail(&top, FactorKind::Llt),
        Some(PivotFailure::NotPositive(2))
    );
    let mut bottom = d.clone();
    bottom[8] = -1.0;
    assert_eq!(
        fail(&bottom, FactorKind::Llt),
        Some(PivotFailure::NotPositive(8))
    );
    // Only the twist: γ_5 = a_55 − 1/d_4 − 1/r_6, d_4 = 6/5 and r_6 = 5/4.
    let mut twist = d.clone();
    twist[5] = 5.0 / 6.0 + 4.0 / 5.0 - 1e-3;
    assert_eq!(
        fail(&twist, FactorKind::Llt),
        Some(PivotFailure::NotPositive(5))
    );
    let mut zero = d;
    zero[0] = 0.0;
    assert_eq!(fail(&zero, FactorKind::Ldlt), Some(PivotFailure::Zero(0)));
}
