//! Moved from `crates/beatlab/src/linalg/eigh.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::linalg::band::band_pays;
use beatlab::__internals::linalg::band::storage::bandwidth;
use beatlab::__internals::linalg::eigh::*;
use faer::Mat;

/// A symmetric tridiagonal-plus-coupling matrix with a wide spectrum,
/// big enough (n = 300 > 128) for faer's divide and conquer.
fn wide(n: usize, scale: f64) -> Mat<f64> {
    Mat::from_fn(n, n, |i, j| {
        let d = i.abs_diff(j);
        let v = match d {
            0 => 2.0 + (i as f64 / n as f64).powi(4) * 1e6,
            1 => -1.0,
            3 => 0.25,
            _ => 0.0,
        };
        v * scale
    })
}

fn backward_error(c: &Mat<f64>, values: &[f64], u: &Mat<f64>) -> f64 {
    let n = c.nrows();
    let norm = c.norm_l2();
    let r = c * u;
    (0..n)
        .map(|j| {
            let res: f64 = (0..n)
                .map(|i| (r[(i, j)] - values[j] * u[(i, j)]).powi(2))
                .sum();
            res.sqrt() / norm
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_backward_error_does_not_depend_on_the_scale() {
    // Without the scaling faer's divide and conquer reached a backward
    // error of 2e-10 at a scale of 1e-12 on this matrix.
    // Both paths: the band path (forced: b = 3) and faer's dense one.
    let n = 300;
    let tol = 4.0 * n as f64 * f64::EPSILON;
    for path in [Path::Auto, Path::Dense, Path::Band] {
        let (base, _) = eigen_on(&wide(n, 1.0), path).unwrap();
        for p in [-12, -6, 0, 3, 6, 9, 11, 13] {
            let scale = 10f64.powi(p);
            let c = wide(n, scale);
            let (values, u) = eigen_on(&c, path).unwrap();
            let be = backward_error(&c, &values, &u);
            assert!(
                be <= tol,
                "{path:?}, scale 1e{p}: backward error {be:e} > {tol:e}"
            );
            for (a, b) in values.iter().zip(&base) {
                let want = b * scale;
                assert!(
                    (a - want).abs() <= tol * base[n - 1] * scale,
                    "{path:?}, scale 1e{p}: {a} vs {want}"
                );
            }
        }
    }
}

#[test]
fn the_dispatch_takes_the_band_path_for_a_narrow_band_only() {
    assert_eq!(bandwidth(&wide(300, 1.0)), 3);
    assert!(band_pays(300, 1) && band_pays(300, 0));
    assert!(!band_pays(300, 3) && !band_pays(300, 299));
    assert!(!band_pays(100, 1));
}

#[test]
fn the_exponent_puts_the_largest_entry_in_one_to_two() {
    for top in [1e-300, 3e-7, 1.0, 1.5, 2.0, 7e11, 1e300] {
        let e = unit_exponent(top);
        let s = top * (-e as f64).exp2();
        assert!((1.0..2.0).contains(&s), "{top}: {s}");
    }
    assert_eq!(unit_exponent(0.0), 0);
    assert_eq!(unit_exponent(f64::NAN), 0);
}

/// A symmetric n × n matrix from a fixed sequence: entries in [−1, 1),
/// plus `shift` on the diagonal.
fn seeded(n: usize, seed: u64, shift: f64) -> Mat<f64> {
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    };
    let mut a = Mat::from_fn(n, n, |_, _| 0.0);
    for j in 0..n {
        for i in j..n {
            let v = next() + if i == j { shift } else { 0.0 };
            a[(i, j)] = v;
            a[(j, i)] = v;
        }
    }
    a
}

fn orthogonality_error(u: &Mat<f64>) -> f64 {
    let n = u.nrows();
    let g = u.transpose() * u;
    (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .map(|(i, j)| (g[(i, j)] - if i == j { 1.0 } else { 0.0 }).abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_small_path_is_backward_stable_and_orthonormal_at_every_scale() {
    // Jacobi (n ≤ JACOBI_VECTORS_MAX_DOF under Auto, and forced beyond):
    // definite and indefinite matrices, from 1e-12 to 1e13.
    for n in [2, 3, 4, 5, 6, 9] {
        let tol = 4.0 * n as f64 * f64::EPSILON;
        for (seed, shift) in [(1, 0.0), (2, 3.0), (3, -0.5), (4, 1e-3)] {
            for p in [-12, 0, 7, 13] {
                let scale = 10f64.powi(p);
                let c = seeded(n, seed, shift) * faer::Scale(scale);
                for path in [Path::Auto, Path::Jacobi] {
                    let (values, u) = eigen_on(&c, path).unwrap();
                    let be = backward_error(&c, &values, &u);
                    let oe = orthogonality_error(&u);
                    let what = format!("{path:?}, n = {n}, seed {seed}, scale 1e{p}");
                    assert!(be <= tol, "{what}: backward error {be:e} > {tol:e}");
                    assert!(oe <= tol, "{what}: ‖UᵀU − I‖ {oe:e} > {tol:e}");
                    assert!(
                        values.windows(2).all(|w| w[0] <= w[1]),
                        "{what}: {values:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn a_2x2_is_diagonalised_by_one_rotation() {
    // C = R(θ) diag(1, 3) R(θ)ᵀ: λ = 1, 3 and u₁ = ±(cos θ, sin θ).
    let (s, c) = 0.7f64.sin_cos();
    let m = Mat::from_fn(2, 2, |i, j| {
        let r = [[c, -s], [s, c]];
        r[i][0] * r[j][0] + 3.0 * r[i][1] * r[j][1]
    });
    let (values, u) = eigen_on(&m, Path::Auto).unwrap();
    assert!((values[0] - 1.0).abs() <= 4.0 * f64::EPSILON, "{values:?}");
    assert!((values[1] - 3.0).abs() <= 12.0 * f64::EPSILON, "{values:?}");
    let cos = (u[(0, 0)] * c + u[(1, 0)] * s).abs();
    assert!(
        (cos - 1.0).abs() <= 4.0 * f64::EPSILON,
        "u₁ · (cos θ, sin θ) = {cos}"
    );
}

#[test]
fn the_small_path_keeps_the_relative_accuracy_of_a_graded_matrix() {
    // C = D A D with D a permutation of diag(1, 1e-3, 1e-6, 1e-9) and A
    // well conditioned (unit diagonal, ρ = 0.2 off it): every eigenvalue is
    // determined to a few ulps relatively by the stored entries (Demmel &
    // Veselić 1992), so Π λ_i = det C = det(D)² det A to O(nε) when each
    // is computed so. Jacobi does it in every order (6e-16); faer's
    // tridiagonal QR, which the small path replaces, misses λ_min ≈ 1e-18
    // by 3e-3 relatively in the increasing order and 5e-5 in the mixed one
    // (measured, faer 0.24).
    let n = 4;
    let det_a = 0.8f64.powi(3) * 1.6; // (1 − ρ)³(1 + 3ρ)
    let a = |i: usize, j: usize| if i == j { 1.0 } else { 0.2 };
    for d in [
        [1.0, 1e-3, 1e-6, 1e-9],
        [1e-9, 1e-6, 1e-3, 1.0],
        [1e-6, 1.0, 1e-9, 1e-3],
    ] {
        let c = Mat::from_fn(n, n, |i, j| d[i] * a(i, j) * d[j]);
        let det = det_a * d.iter().map(|v| v * v).product::<f64>();
        for path in [Path::Auto, Path::Jacobi] {
            let (values, _) = eigen_on(&c, path).unwrap();
            let product: f64 = values.iter().product();
            let error = ((product - det) / det).abs();
            assert!(
                error <= 8.0 * n as f64 * f64::EPSILON,
                "{path:?}, D = {d:?}: Π λ off det C by {error:e} ({values:?})"
            );
        }
    }
}
