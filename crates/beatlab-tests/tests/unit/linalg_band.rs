//! Moved from `crates/beatlab/src/linalg/band/mod.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Identities of the band path with tolerances c·n·ε: the band reduction
//! keeps the spectrum (against faer's dense decomposition), Q is orthogonal
//! and A = Q T Qᵀ; the whole path's backward error and orthogonality; and
//! the relative accuracy of small eigenvalues against Sturm bisection.

use beatlab::__internals::linalg::band::band_eigen;
use beatlab::__internals::linalg::band::reduce::tridiagonalize;
use beatlab::__internals::linalg::band::storage::bandwidth;
use beatlab::__internals::linalg::band::tridiag::{bisection_eigenvalues, tridiagonal_eigen};
use beatlab::__internals::linalg::eigh::{eigen_on, Path};
use faer::Mat;

/// SplitMix64 in [−1, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// A random symmetric matrix of half-bandwidth exactly b (dense storage).
fn random_band(n: usize, b: usize, seed: u64) -> Mat<f64> {
    let mut rng = Rng(seed);
    let mut a = Mat::<f64>::zeros(n, n);
    for j in 0..n {
        for i in j..n.min(j + b + 1) {
            let v = rng.next() + if i == j { 2.0 } else { 0.0 };
            a[(i, j)] = v;
            a[(j, i)] = v;
        }
        if j + b < n {
            a[(j + b, j)] = 0.5;
            a[(j, j + b)] = 0.5;
        }
    }
    a
}

/// The tridiagonal matrix (d, e) as a dense one.
fn dense_tridiagonal(d: &[f64], e: &[f64]) -> Mat<f64> {
    let n = d.len();
    Mat::from_fn(n, n, |i, j| match i.abs_diff(j) {
        0 => d[i],
        1 => e[i.min(j)],
        _ => 0.0,
    })
}

fn max_abs(a: &Mat<f64>) -> f64 {
    let mut m = 0.0f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            m = m.max(a[(i, j)].abs());
        }
    }
    m
}

/// ‖UᵀU − I‖_max.
fn orthogonality(u: &Mat<f64>) -> f64 {
    let g = u.transpose() * u;
    max_abs(&(g - Mat::<f64>::identity(u.ncols(), u.ncols())))
}

/// max_j ‖A u_j − λ_j u_j‖₂ / ‖A‖_F.
fn backward_error(a: &Mat<f64>, values: &[f64], u: &Mat<f64>) -> f64 {
    let r = a * u;
    let norm = a.norm_l2();
    (0..u.ncols())
        .map(|j| {
            let s: f64 = (0..u.nrows())
                .map(|i| (r[(i, j)] - values[j] * u[(i, j)]).powi(2))
                .sum();
            s.sqrt() / norm
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_bandwidth_is_read_from_the_lower_triangle() {
    assert_eq!(bandwidth(&Mat::<f64>::zeros(0, 0)), 0);
    assert_eq!(bandwidth(&Mat::<f64>::identity(5, 5)), 0);
    for b in [1, 2, 5, 17] {
        assert_eq!(bandwidth(&random_band(60, b, 7)), b);
    }
    let mut a = Mat::<f64>::identity(9, 9);
    a[(8, 0)] = 1e-300;
    assert_eq!(bandwidth(&a), 8);
    a[(8, 0)] = 0.0;
    a[(6, 5)] = f64::NAN;
    assert_eq!(bandwidth(&a), 1);
}

#[test]
fn the_reduction_keeps_the_eigenvalues_and_q_is_orthogonal() {
    for (n, b) in [(300, 1), (400, 2), (500, 5), (600, 17), (301, 17)] {
        let a = random_band(n, b, 11 + b as u64);
        let t = tridiagonalize(&a, b);
        let tol = 8.0 * n as f64 * f64::EPSILON;
        let norm = a.norm_l2();
        // The spectrum of T is that of A (faer's dense decomposition of A,
        // through the library: instantiated here it would run unoptimised,
        // this package being built at opt-level 0).
        let (want, _) = eigen_on(&a, Path::Dense).unwrap();
        let (got, _) = tridiagonal_eigen(&t.d, &t.e).unwrap();
        for (i, g) in got.iter().enumerate() {
            let w = want[i];
            assert!((g - w).abs() <= tol * norm, "n {n} b {b}: λ{i} {g} vs {w}");
        }
        // Q explicitly (Q·I), orthogonal, and A = Q T Qᵀ.
        let mut q = Mat::<f64>::identity(n, n);
        t.q.apply(q.as_mut(), 16);
        let orth = orthogonality(&q);
        assert!(orth <= tol, "n {n} b {b}: ‖QᵀQ − I‖ = {orth:e}");
        let back = &q * dense_tridiagonal(&t.d, &t.e) * q.transpose();
        let rel = (back - &a).norm_l2() / norm;
        assert!(rel <= tol, "n {n} b {b}: ‖A − QTQᵀ‖/‖A‖ = {rel:e}");
    }
}

#[test]
fn the_group_width_does_not_change_q() {
    let (n, b) = (200, 6);
    let t = tridiagonalize(&random_band(n, b, 3), b);
    let mut one = Mat::<f64>::identity(n, n);
    t.q.apply(one.as_mut(), 1);
    for nb in [2, 7, 64, 1000] {
        let mut q = Mat::<f64>::identity(n, n);
        t.q.apply(q.as_mut(), nb);
        let d = max_abs(&(q - &one));
        assert!(d <= 8.0 * n as f64 * f64::EPSILON, "nb {nb}: {d:e}");
    }
}

#[test]
fn the_band_path_is_backward_stable_at_n_1000_b_40() {
    let (n, b) = (1000, 40);
    let a = random_band(n, b, 5);
    let (values, u) = band_eigen(&a, b).unwrap();
    let tol = 4.0 * n as f64 * f64::EPSILON;
    assert!(values.windows(2).all(|w| w[0] <= w[1]));
    let be = backward_error(&a, &values, &u);
    assert!(be <= tol, "backward error {be:e}");
    let orth = orthogonality(&u);
    assert!(orth <= tol, "‖UᵀU − I‖ = {orth:e}");
}

/// C = D^−½ K D^−½ of a fixed–fixed chain of n masses with springs and
/// masses spread over `decades` decades (random).
fn chain(n: usize, decades: f64, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let mut rng = Rng(seed);
    let k: Vec<f64> = (0..=n)
        .map(|_| 1e3 * 10f64.powf(decades * rng.next()))
        .collect();
    let m: Vec<f64> = (0..n)
        .map(|_| 10f64.powf(0.5 * decades * rng.next()))
        .collect();
    let d = (0..n).map(|i| (k[i] + k[i + 1]) / m[i]).collect();
    let e = (0..n - 1)
        .map(|i| -k[i + 1] / (m[i] * m[i + 1]).sqrt())
        .collect();
    (d, e)
}

#[test]
fn the_chain_of_3000_is_backward_stable_and_orthogonal() {
    let n = 3000;
    let (d, e) = chain(n, 0.5, 9);
    let c = dense_tridiagonal(&d, &e);
    let (values, u) = beatlab::__internals::linalg::eigh::symmetric_eigen(&c).unwrap();
    let tol = 4.0 * n as f64 * f64::EPSILON;
    let be = backward_error(&c, &values, &u);
    assert!(be <= tol, "backward error {be:e}");
    let orth = orthogonality(&u);
    assert!(orth <= tol, "‖UᵀU − I‖ = {orth:e}");
}

/// Relative distance of every eigenvalue from bisection's.
fn worst_relative(got: &[f64], want: &[f64]) -> (usize, f64) {
    got.iter()
        .zip(want)
        .map(|(g, w)| ((g - w) / w).abs())
        .enumerate()
        .fold((0, 0.0), |m, (i, r)| if r > m.1 { (i, r) } else { m })
}

#[test]
fn a_graded_tridiagonal_keeps_its_small_eigenvalues_to_relative_accuracy() {
    // d_i from 1 to 1e12 (geometric), e_i = 0.3·√(d_i d_{i+1}): scaled
    // diagonally dominant, so every eigenvalue is determined to O(n·ε)
    // relative by the entries (Barlow–Demmel), and bisection finds it so.
    // Divide and conquer has no relative bound (normwise only: n·ε·‖T‖/λ
    // ≈ 1e-4 for λ ≈ 1); it reaches 1.0e-12 here (λ₇₁ ≈ 123), and the test
    // holds it to issue 26's 1e-9.
    let n = 400;
    let d: Vec<f64> = (0..n)
        .map(|i| 10f64.powf(12.0 * i as f64 / (n - 1) as f64))
        .collect();
    let e: Vec<f64> = (0..n - 1).map(|i| 0.3 * (d[i] * d[i + 1]).sqrt()).collect();
    let want = bisection_eigenvalues(&d, &e);
    assert!(
        want[0] > 0.1 && want[n - 1] < 2e12,
        "{} {}",
        want[0],
        want[n - 1]
    );
    let c = dense_tridiagonal(&d, &e);
    let (got, _) = beatlab::__internals::linalg::eigh::symmetric_eigen(&c).unwrap();
    let (i, worst) = worst_relative(&got, &want);
    assert!(worst <= 1e-9, "λ{i}: {} vs {}: {worst:e}", got[i], want[i]);
}

#[test]
fn bisection_matches_a_closed_form() {
    // tridiag(−1, 2, −1): λ_k = 2 − 2cos(kπ/(n+1)).
    let n = 50;
    let got = bisection_eigenvalues(&vec![2.0; n], &vec![-1.0; n - 1]);
    for (k, g) in got.iter().enumerate() {
        let w = 2.0 - 2.0 * ((k + 1) as f64 * std::f64::consts::PI / (n + 1) as f64).cos();
        assert!((g - w).abs() <= 8.0 * f64::EPSILON * 4.0, "{k}: {g} vs {w}");
    }
}

#[test]
fn a_random_chain_of_3000_with_diagonal_mass_is_within_1e_9_of_bisection() {
    // Issue 26: C = D^−½ K D^−½ (what `ModalAnalysis::from_matrices` forms
    // for a diagonal M), springs over two decades: every eigenvalue within
    // 1e-9 relative of bisection of the same tridiagonal C.
    let n = 3000;
    let (d, e) = chain(n, 1.0, 21);
    let want = bisection_eigenvalues(&d, &e);
    let (got, _) =
        beatlab::__internals::linalg::eigh::symmetric_eigen(&dense_tridiagonal(&d, &e)).unwrap();
    let (i, worst) = worst_relative(&got, &want);
    eprintln!("chain 3000: worst relative {worst:e} at λ{i}");
    assert!(worst <= 1e-9, "λ{i}: {} vs {}: {worst:e}", got[i], want[i]);
}
