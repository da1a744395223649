//! Moved from `crates/beatlab/src/linalg/small/mod.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! The small kernels against faer, in residual form: each identity must hold
//! to a tolerance c·n·ε·(norms), and eigenvalues must agree with faer's.

use crate::unit::linalg_small_testing::spd;
use beatlab::linalg::small::*;

fn norm(a: &[f64]) -> f64 {
    a.iter().map(|v| v * v).sum::<f64>().sqrt()
}

fn matmul(a: &[f64], b: &[f64], n: usize) -> Vec<f64> {
    let mut c = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            c[i * n + j] = (0..n).map(|p| a[i * n + p] * b[p * n + j]).sum();
        }
    }
    c
}

fn transpose(a: &[f64], n: usize) -> Vec<f64> {
    (0..n * n).map(|k| a[(k % n) * n + k / n]).collect()
}

fn faer_eigenvalues(a: &[f64], n: usize) -> Vec<f64> {
    faer::Mat::from_fn(n, n, |i, j| a[i * n + j])
        .self_adjoint_eigenvalues(faer::Side::Lower)
        .unwrap()
}

const SIZES: [usize; 7] = [1, 2, 3, 4, 7, 12, 13];

#[test]
fn cholesky_reproduces_a_and_matches_faer() {
    let mut st = 11u64;
    for n in SIZES {
        for _ in 0..10 {
            let a = spd(&mut st, n, 0.1);
            let mut l = vec![f64::NAN; n * n];
            assert!(cholesky(&a, n, &mut l));
            let llt = matmul(&l, &transpose(&l, n), n);
            let r: Vec<f64> = llt.iter().zip(&a).map(|(x, y)| x - y).collect();
            let tol = 4.0 * n as f64 * f64::EPSILON * norm(&a);
            assert!(
                norm(&r) <= tol,
                "n={n}: ‖LLᵀ − A‖ = {:e} > {tol:e}",
                norm(&r)
            );
            for i in 0..n {
                assert!(l[i * n + i] > 0.0);
                for j in i + 1..n {
                    assert_eq!(l[i * n + j], 0.0, "upper part of L");
                }
            }
            let f = faer::Mat::from_fn(n, n, |i, j| a[i * n + j])
                .llt(faer::Side::Lower)
                .unwrap();
            for i in 0..n {
                for j in 0..=i {
                    assert!((l[i * n + j] - f.L()[(i, j)]).abs() <= 64.0 * f64::EPSILON * norm(&a));
                }
            }
        }
    }
    // Indefinite and NaN matrices are refused.
    let mut l = [0.0; 4];
    assert!(!cholesky(&[1.0, 2.0, 2.0, 1.0], 2, &mut l));
    assert!(!cholesky(&[f64::NAN, 0.0, 0.0, 1.0], 2, &mut l));
}

#[test]
fn inverse_and_congruences_are_consistent() {
    let mut st = 5u64;
    for n in SIZES {
        let m = spd(&mut st, n, 0.5);
        let k = spd(&mut st, n, 0.0);
        let mut l = vec![0.0; n * n];
        assert!(cholesky(&m, n, &mut l));
        let mut inv = vec![0.0; n * n];
        inverse_lower(&l, n, &mut inv);
        // L·L⁻¹ = I.
        let id = matmul(&l, &inv, n);
        for i in 0..n {
            for j in 0..n {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((id[i * n + j] - want).abs() <= 16.0 * n as f64 * f64::EPSILON * 10.0);
            }
        }
        // L⁻¹ K L⁻ᵀ two ways, and L C Lᵀ = K.
        let (mut x, mut c) = (vec![0.0; n * n], vec![0.0; n * n]);
        reduce_congruence(&l, &k, n, &mut x, &mut c);
        let (mut ta, mut c2) = (vec![0.0; n * n], vec![0.0; n * n]);
        congruence(&inv, &k, n, &mut ta, &mut c2);
        let scale = norm(&c).max(f64::MIN_POSITIVE);
        for (a, b) in c.iter().zip(&c2) {
            assert!((a - b).abs() <= 64.0 * n as f64 * f64::EPSILON * scale);
        }
        assert_eq!(
            c,
            transpose(&c, n),
            "reduce_congruence is exactly symmetric"
        );
        let back = matmul(&matmul(&l, &c, n), &transpose(&l, n), n);
        let r: Vec<f64> = back.iter().zip(&k).map(|(a, b)| a - b).collect();
        assert!(norm(&r) <= 64.0 * n as f64 * f64::EPSILON * norm(&k).max(scale));
    }
}

#[test]
fn jacobi_matches_faer_and_reports_failure() {
    let mut st = 9u64;
    for n in SIZES {
        for _ in 0..10 {
            let a = spd(&mut st, n, -0.3); // indefinite too
            let mut work = a.clone();
            let mut ev = vec![0.0; n];
            jacobi_eigenvalues(&mut work, n, &mut ev).unwrap();
            let want = faer_eigenvalues(&a, n);
            let tol = 8.0 * n as f64 * f64::EPSILON * norm(&a);
            for (g, w) in ev.iter().zip(&want) {
                assert!((g - w).abs() <= tol, "n={n}: {g} vs {w}");
            }
            // Trace and Frobenius norm are invariants of the rotations.
            let trace: f64 = (0..n).map(|i| a[i * n + i]).sum();
            assert!((ev.iter().sum::<f64>() - trace).abs() <= tol * n as f64);
            let fro2: f64 = ev.iter().map(|v| v * v).sum();
            assert!((fro2.sqrt() - norm(&a)).abs() <= tol);
            let mut w2 = a.clone();
            let (lo, hi) = extreme_eigenvalues(&mut w2, n, &mut ev).unwrap();
            assert!((lo - want[0]).abs() <= tol && (hi - want[n - 1]).abs() <= tol);
        }
    }
    // Cut short, the iteration says so (one sweep cannot diagonalise a
    // dense 4 × 4 matrix: each rotation refills entries zeroed before).
    let mut st = 21u64;
    let mut a = spd(&mut st, 4, 0.0);
    let mut ev = [0.0; 4];
    let e = beatlab::__internals::linalg::small::jacobi::jacobi_sweeps(&mut a, 4, &mut ev, 1)
        .unwrap_err();
    assert_eq!(e.sweeps, 1);
    assert!(e.off_diagonal > 0.0);
    assert!(
        e.to_string().contains("did not converge in 1 sweeps"),
        "{e}"
    );
}

#[test]
fn past_the_crossover_extremes_come_from_faer() {
    let mut st = 3u64;
    let n = JACOBI_MAX_DOF + 8;
    let a = spd(&mut st, n, 1.0);
    let want = faer_eigenvalues(&a, n);
    let mut ev = vec![0.0; n];
    let (lo, hi) = extreme_eigenvalues(&mut a.clone(), n, &mut ev).unwrap();
    assert_eq!((lo, hi), (want[0], want[n - 1]));
}

#[test]
fn rank_one_mul_vec_and_solve3() {
    let mut a = vec![0.0; 9];
    add_rank_one(&mut a, 3, 8.0, &[(0, 1.0), (1, 0.5)]);
    assert_eq!(a, [8.0, 4.0, 0.0, 4.0, 2.0, 0.0, 0.0, 0.0, 0.0]);
    let mut y = [0.0; 3];
    mul_vec(&a, 3, &[1.0, 2.0, 3.0], &mut y);
    assert_eq!(y, [16.0, 8.0, 0.0]);
    // A x = b with a pivot that needs a row swap; residual ≤ cε‖A‖‖x‖.
    let m = [[0.0, 2.0, 1.0], [1.0, 1.0, 1.0], [4.0, -1.0, 3.0]];
    let x = solve3(m, [3.0, 3.0, 6.0]).unwrap();
    for (r, row) in m.iter().enumerate() {
        let ax: f64 = row.iter().zip(&x).map(|(a, b)| a * b).sum();
        assert!(
            (ax - [3.0, 3.0, 6.0][r]).abs() <= 32.0 * f64::EPSILON * 6.0,
            "{x:?}"
        );
    }
    assert!((x[0] - 1.0).abs() < 1e-14 && (x[1] - 1.0).abs() < 1e-14 && (x[2] - 1.0).abs() < 1e-14);
    assert!(solve3(
        [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]],
        [1.0; 3]
    )
    .is_none());
}

#[test]
fn jacobi_eigen_vectors_diagonalise_and_values_match_the_values_only_kernel() {
    let mut state = 7u64;
    for n in [1, 2, 3, 5, 8, JACOBI_MAX_DOF] {
        let a = spd(&mut state, n, 0.1);
        let (mut w1, mut w2) = (a.clone(), a.clone());
        let mut ev = vec![0.0; n];
        jacobi_eigenvalues(&mut w1, n, &mut ev).unwrap();
        let (mut values, mut vectors, mut work) =
            (vec![0.0; n], vec![0.0; n * n], vec![0.0; n * n]);
        beatlab::linalg::small::jacobi_eigen(&mut w2, n, &mut values, &mut vectors, &mut work)
            .unwrap();
        assert_eq!(values, ev, "same rotations, same bits (n = {n})");
        // Vᵀ A V = diag(values), Vᵀ V = I.
        let av = matmul(&a, &vectors, n);
        let vt = transpose(&vectors, n);
        let d = matmul(&vt, &av, n);
        let vtv = matmul(&vt, &vectors, n);
        let scale = norm(&a);
        for i in 0..n {
            for j in 0..n {
                let want = if i == j { values[i] } else { 0.0 };
                assert!((d[i * n + j] - want).abs() <= 1e-13 * scale, "n = {n}");
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((vtv[i * n + j] - want).abs() <= 1e-13, "n = {n}");
            }
        }
    }
}
