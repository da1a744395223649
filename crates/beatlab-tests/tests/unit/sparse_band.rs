//! Moved from `crates/beatlab/src/sparse/band.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::sparse::band::*;
use beatlab::__internals::sparse::pivot::PivotFailure;
use beatlab::sparse::FactorKind;
use beatlab::sparse::SparseSym;

/// A symmetric band matrix with half-bandwidth b, dominant diagonal
/// shifted by `shift` (negative shifts make it indefinite).
fn band_matrix(n: usize, b: usize, shift: f64) -> SparseSym {
    let mut t = Vec::new();
    for j in 0..n {
        t.push((j, j, 2.0 * b as f64 + 1.0 + (j % 3) as f64 - shift));
        for d in 1..=b.min(n - 1 - j) {
            let v = -1.0 + 0.3 * ((j * 7 + d) % 5) as f64 / 5.0;
            t.push((j + d, j, v));
            t.push((j, j + d, v));
        }
    }
    SparseSym::from_triplets(n, &t).unwrap()
}

fn residual(a: &SparseSym, f: &Band) -> f64 {
    let n = a.dim();
    let x: Vec<f64> = (0..n).map(|i| ((i * 13 % 17) as f64 - 8.0) / 3.0).collect();
    let mut b = vec![0.0; n];
    a.mul_vec(&x, &mut b);
    let mut y = b.clone();
    f.solve(&mut y);
    let mut ay = vec![0.0; n];
    a.mul_vec(&y, &mut ay);
    let r = ay
        .iter()
        .zip(&b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max);
    r / (a.max_abs() * y.iter().fold(0.0f64, |m, v| m.max(v.abs())))
}

#[test]
fn solves_are_backward_stable_for_every_bandwidth() {
    let n = 300;
    for b in [0, 1, 2, 5] {
        for (shift, kind) in [
            (0.0, FactorKind::Llt),
            (2.0 * b as f64 + 2.5, FactorKind::Ldlt),
        ] {
            let a = band_matrix(n, b, shift);
            assert_eq!(bandwidth(&a), b);
            let vals = Band::values(1.0, &a, 0.0, &a, b).unwrap();
            let f = Band::factor(n, b, vals, kind).unwrap();
            let r = residual(&a, &f);
            assert!(r <= 64.0 * (b + 1) as f64 * f64::EPSILON, "b {b}: {r:e}");
        }
    }
}

#[test]
fn the_inertia_is_the_count_of_eigenvalues_below_the_shift() {
    // The chain with k = m = 1: λ_j = 2 − 2cos(jπ/(n+1)) below σ.
    let n = 40;
    let mut t = Vec::new();
    for j in 0..n {
        t.push((j, j, 2.0));
        if j + 1 < n {
            t.push((j + 1, j, -1.0));
            t.push((j, j + 1, -1.0));
        }
    }
    let k = SparseSym::from_triplets(n, &t).unwrap();
    let m = SparseSym::from_diagonal(&vec![1.0; n]).unwrap();
    for sigma in [0.1, 1.1, 2.5, 3.9] {
        let below = (1..=n)
            .filter(|&j| {
                2.0 - 2.0 * (j as f64 * std::f64::consts::PI / (n + 1) as f64).cos() < sigma
            })
            .count();
        let vals = Band::values(1.0, &k, -sigma, &m, 1).unwrap();
        let f = Band::factor(n, 1, vals, FactorKind::Ldlt).unwrap();
        assert_eq!(f.negative_pivots(), below, "σ = {sigma}");
        let vals = Band::values(1.0, &k, -sigma, &m, 1).unwrap();
        // The first non-positive pivot of the twisted factorisation
        // (`twisted.rs`): the top half from row 0, then the bottom half
        // from row n − 1 (the chain is symmetric end to end: r_{n−1−j} =
        // d_j), then the twist k.
        let pivot = |j: usize| {
            let mut d = 2.0 - sigma;
            for _ in 0..j {
                d = 2.0 - sigma - 1.0 / d;
            }
            d
        };
        let k = n / 2;
        let first = (0..k)
            .find(|&j| !(pivot(j) > 0.0))
            .or((k + 1..n).rev().find(|&i| !(pivot(n - 1 - i) > 0.0)))
            .unwrap_or(k);
        assert_eq!(
            Band::factor(n, 1, vals, FactorKind::Llt).err(),
            Some(PivotFailure::NotPositive(first))
        );
    }
}

#[test]
fn a_zero_pivot_and_entries_outside_the_band_are_refused() {
    let a = band_matrix(10, 1, 0.0);
    assert!(Band::values(1.0, &a, 0.0, &a, 0).is_none());
    let mut vals = Band::values(1.0, &a, 0.0, &a, 1).unwrap();
    vals[0] = 0.0;
    assert_eq!(
        Band::factor(10, 1, vals, FactorKind::Ldlt).err(),
        Some(PivotFailure::Zero(0))
    );
}

#[test]
fn a_half_full_band_is_taken_and_a_ring_is_not() {
    assert_eq!(band_worth_it(&band_matrix(100, 1, 0.0)), Some(1));
    assert_eq!(band_worth_it(&band_matrix(100, 4, 0.0)), Some(4));
    // A ring couples the ends: b = n − 1 for 2n + n stored entries.
    let n = 100;
    let mut t: Vec<(usize, usize, f64)> = (0..n).map(|j| (j, j, 3.0)).collect();
    for j in 0..n {
        let i = (j + 1) % n;
        t.push((i, j, -1.0));
        t.push((j, i, -1.0));
    }
    let ring = SparseSym::from_triplets(n, &t).unwrap();
    assert_eq!(bandwidth(&ring), n - 1);
    assert_eq!(band_worth_it(&ring), None);
}
