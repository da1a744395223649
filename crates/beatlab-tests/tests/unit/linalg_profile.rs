//! Moved from `crates/beatlab/src/linalg/profile/mod.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::linalg::profile::band::{dot, Band};
use beatlab::__internals::linalg::profile::lanczos::largest_eigenvalue;
use beatlab::__internals::linalg::profile::pattern::{half_bandwidth, is_diagonal, Pattern};
use beatlab::__internals::linalg::profile::rcm::reverse_cuthill_mckee;
use beatlab::linalg::Matrix;

/// A deterministic pseudo-random sequence in [−1, 1).
fn noise(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// A random symmetric positive definite band matrix (diagonally dominant).
fn spd_band(n: usize, b: usize, seed: u64) -> Matrix {
    let mut r = noise(seed);
    let mut a = Matrix::zeros(n);
    for i in 0..n {
        for j in i.saturating_sub(b)..i {
            let v = r();
            a[(i, j)] = v;
            a[(j, i)] = v;
        }
    }
    for i in 0..n {
        a[(i, i)] = 2.0 * b as f64 + 1.0 + r().abs();
    }
    a
}

/// A random permutation of 0..n (Fisher–Yates).
pub(crate) fn shuffle(n: usize, seed: u64) -> Vec<usize> {
    let mut r = noise(seed);
    let mut p: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        let j = (((r() + 1.0) / 2.0) * (i + 1) as f64) as usize;
        p.swap(i, j.min(i));
    }
    p
}

#[test]
fn the_band_factor_reproduces_the_matrix_to_its_rounding_bound() {
    let (n, b) = (60, 5);
    let a = spd_band(n, b, 1);
    assert_eq!(half_bandwidth(&a), b);
    let mut l = Band::from_dense(&a, b, None);
    l.factor().unwrap();
    // L Lᵀ e_j, column by column, through the solves' inverse: check
    // A x = y for x = (L Lᵀ)⁻¹ y instead, and L Lᵀ = A through y = A x.
    let mut r = noise(2);
    let x: Vec<f64> = (0..n).map(|_| r()).collect();
    let mut y = a.mul_vec(&x);
    l.solve_lower(&mut y, 0);
    l.solve_upper(&mut y);
    let gamma = (b + 2) as f64 * f64::EPSILON;
    let kappa = 4.0 * b as f64 + 2.0; // Gershgorin: λ ∈ [1, 4b + 2]
    for (p, q) in y.iter().zip(&x) {
        assert!((p - q).abs() <= 8.0 * gamma * kappa, "{p} vs {q}");
    }
    // The stored band times a vector is the dense product.
    let m = Band::from_dense(&a, b, None);
    let mut z = vec![0.0; n];
    m.mul_vec(&x, &mut z);
    for (p, q) in z.iter().zip(a.mul_vec(&x)) {
        assert!(
            (p - q).abs() <= gamma * a.max_abs() * n as f64,
            "{p} vs {q}"
        );
    }
    // Not positive definite: the failing row is reported.
    let mut bad = a.clone();
    bad[(30, 30)] = -1.0;
    assert_eq!(Band::from_dense(&bad, b, None).factor(), Err(30));
}

#[test]
fn a_solve_started_below_the_zeros_equals_the_full_solve() {
    let (n, b) = (40, 3);
    let mut l = Band::from_dense(&spd_band(n, b, 3), b, None);
    l.factor().unwrap();
    let mut r = noise(4);
    let mut y: Vec<f64> = (0..n).map(|i| if i < 17 { 0.0 } else { r() }).collect();
    let mut full = y.clone();
    l.solve_lower(&mut y, 17);
    l.solve_lower(&mut full, 0);
    assert_eq!(y, full);
    // The multi-column drivers are the single-vector sweeps.
    let mut cols = faer::Mat::from_fn(n, 13, |i, j| if i + 5 < j { 0.0 } else { (i * j) as f64 });
    let reference = cols.clone();
    l.solve_lower_columns(cols.as_mut(), |j| j.saturating_sub(5));
    l.solve_upper_columns(cols.as_mut());
    for j in 0..13 {
        let mut v: Vec<f64> = (0..n).map(|i| reference[(i, j)]).collect();
        l.solve_lower(&mut v, 0);
        l.solve_upper(&mut v);
        for i in 0..n {
            assert_eq!(cols[(i, j)], v[i], "({i}, {j})");
        }
    }
    assert_eq!(dot(&[1.0, 2.0, 3.0, 4.0, 5.0], &[1.0; 5]), 15.0);
}

/// The 5-point grid graph of nx × ny vertices as a matrix pattern, in a
/// shuffled numbering.
fn shuffled_grid(nx: usize, ny: usize, seed: u64) -> (Matrix, Vec<usize>) {
    let n = nx * ny;
    let p = shuffle(n, seed);
    let mut a = Matrix::identity(n);
    for x in 0..nx {
        for y in 0..ny {
            let v = x * ny + y;
            for w in [(x + 1 < nx).then(|| v + ny), (y + 1 < ny).then(|| v + 1)]
                .into_iter()
                .flatten()
            {
                a[(p[v], p[w])] = 1.0;
                a[(p[w], p[v])] = 1.0;
            }
        }
    }
    (a, p)
}

#[test]
fn reverse_cuthill_mckee_recovers_a_narrow_band_from_a_shuffled_grid() {
    let (a, _) = shuffled_grid(30, 8, 5);
    let n = a.dim();
    assert!(!is_diagonal(&a));
    let g = Pattern::union(&a, &Matrix::identity(n), n).unwrap();
    let order = reverse_cuthill_mckee(&g);
    let mut seen = order.clone();
    seen.sort_unstable();
    assert_eq!(seen, (0..n).collect::<Vec<_>>(), "a permutation");
    let identity: Vec<usize> = (0..n).collect();
    assert_eq!(g.bandwidth(&identity), half_bandwidth(&a));
    // Level sets of a 30 × 8 grid from a corner have at most 8 vertices,
    // so the band is below 2·8; shuffled, it is about n.
    let width = g.bandwidth(&order);
    assert!(width <= 16, "RCM bandwidth {width}");
    assert!(half_bandwidth(&a) > 100);
    // A path graph is recovered exactly; components are all numbered.
    let (chain, _) = shuffled_grid(50, 1, 6);
    let g = Pattern::union(&chain, &Matrix::zeros(50), 50).unwrap();
    assert_eq!(g.bandwidth(&reverse_cuthill_mckee(&g)), 1);
    let mut two = Matrix::identity(4);
    two[(0, 3)] = 1.0;
    two[(3, 0)] = 1.0;
    let g = Pattern::union(&two, &two, 4).unwrap();
    assert_eq!(reverse_cuthill_mckee(&g).len(), 4);
    // Too dense: no structure is built.
    assert!(Pattern::union(&a, &a, 2).is_none());
}

#[test]
fn lanczos_finds_the_largest_eigenvalue_from_below() {
    // diag(1, …, n) in a rotated basis is just as good: use the diagonal.
    let n = 400;
    let d: Vec<f64> = (1..=n).map(|i| (i as f64).powi(2)).collect();
    let (theta, steps) = largest_eigenvalue(n, |x, y| {
        for i in 0..n {
            y[i] = d[i] * x[i];
        }
    });
    let top = d[n - 1];
    assert!(theta <= top * (1.0 + 1e-12), "{theta} > {top}");
    // The stall test stops within a few STALL of the top (documented).
    assert!(
        (top - theta) / top < 1e-4,
        "{theta} vs {top} after {steps} steps"
    );
    // An invariant subspace: the iteration stops with the exact value.
    let (theta, steps) = largest_eigenvalue(3, |x, y| y.copy_from_slice(x));
    assert!((theta - 1.0).abs() < 1e-14 && steps <= 3);
}
