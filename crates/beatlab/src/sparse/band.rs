//! Banded LDLᵀ in the natural order, for A = K − σM whose entries all lie
//! within a narrow band |i − j| ≤ b (chains, beams and strips numbered
//! along their length — the common large lumped models).
//!
//! ```text
//! A = L D Lᵀ,  L unit lower triangular with L_ij = 0 for i − j > b
//! d_j    = a_jj − Σ_{k=j−b}^{j−1} L_jk² d_k
//! L_ij   = (a_ij − Σ_{k=i−b}^{j−1} L_ik L_jk d_k) / d_j      (j < i ≤ j + b)
//! solve:  y_i = x_i − Σ_{k<i} L_ik y_k;   x_j = y_j/d_j − Σ_{i>j} L_ij x_i
//! ν(σ) = #{d_j < 0}  (Sylvester: the eigenvalues of (K, M) below σ)
//! ```
//!
//! **Why here, not faer.** faer's sparse Cholesky has no band kernel: on a
//! tridiagonal A of n = 10⁶ its symbolic analysis and numeric factorisation
//! take about 0.2 s each, and its simplicial solve carries l_jj divisions
//! or multiplications on the sweeps' critical path. A band factor needs no
//! symbolic analysis (the band *is* the pattern of L), costs n·b² flops, and
//! its sweeps are one fused multiply–add per entry of L on the critical
//! path (D is applied off it, inside the backward sweep). Whenever the band
//! is at least half full ([`band_worth_it`]: n·(b + 1) ≤ 2·nnz(tril A)) no
//! ordering can give a factor with less than half its entries, so the band
//! is within a factor 2 of the least storage and work; otherwise `factor.rs`
//! orders with AMD and factors with faer. For b = 1 (chains) the factor is
//! the twisted factorisation of `twisted.rs` in the same storage: two
//! independent half-length chains, factored and solved one per core.
//!
//! **Stability.** Without pivoting, as faer's LDLᵀ in `factor.rs`: for a
//! positive definite A (the LLᵀ kind) LDLᵀ is backward stable
//! (|ΔA| ≤ c·b·ε·|L||D||Lᵀ|) and fails exactly when a pivot d_j ≤ 0; for an
//! indefinite A a tiny pivot makes L grow, which the residual checks of
//! `checks.rs` see. The LLᵀ kind refuses d_j ≤ 0 (A not positive definite,
//! with the coordinate j); the LDLᵀ kind refuses d_j = 0 only.
//!
//! Storage: column j holds d_j and L_{j+1,j} … L_{j+b,j} at
//! `a[j·(b+1)..(j+1)·(b+1)]` (zeros past n), and 1/d_j apart; no index
//! arrays. Units: those of A (N/m); solves return x in the units of the
//! right-hand side divided by N/m.
//!
//! # Panics
//! [`Band::solve`] with a right-hand side of the wrong length.

use super::matrix::PARALLEL_MIN_DIM;
use super::pivot::PivotFailure;
use super::twisted::Twisted;
use super::{FactorKind, SparseSym};
use rayon::prelude::*;

/// The half-bandwidth b = max |i − j| over the stored entries of `a`.
pub(super) fn bandwidth(a: &SparseSym) -> usize {
    // In parallel for large n only (pieces of at least PARALLEL_MIN_DIM).
    (0..a.dim())
        .into_par_iter()
        .with_min_len(PARALLEL_MIN_DIM)
        .map(|j| {
            let (rows, _) = a.col(j);
            rows.last().map_or(0, |&i| i.saturating_sub(j))
        })
        .max()
        .unwrap_or(0)
}

/// Whether a band of half-width b in dimension n is at least half full
/// with `nnz` stored entries (both triangles): n·(b + 1) ≤ 2·nnz(tril A)
/// (module doc). The one rule of the band plan.
pub(super) fn half_full(n: usize, b: usize, nnz: usize) -> bool {
    n.saturating_mul(b + 1) <= 2 * ((nnz + n) / 2)
}

/// The half-bandwidth b of `a` when its band is at least half full.
pub(super) fn band_worth_it(a: &SparseSym) -> Option<usize> {
    let b = bandwidth(a);
    half_full(a.dim(), b, a.nnz()).then_some(b)
}

/// A = LDLᵀ of a band matrix (module doc); for b = 1 the twisted
/// factorisation of `twisted.rs`, solved from both ends at once.
#[derive(Debug, Clone)]
pub(super) enum Band {
    /// b = 1.
    Tridiagonal(Twisted),
    /// Any b.
    General {
        n: usize,
        b: usize,
        /// d_j, then L_{j+1..=j+b, j}, column by column.
        a: Vec<f64>,
        inv_d: Vec<f64>,
        negative: usize,
    },
}

impl Band {
    /// The band of α·K + β·M, column-major as in [`Band`]'s storage, or
    /// `None` when an entry of K or M lies outside the band.
    pub fn values(
        alpha: f64,
        k: &SparseSym,
        beta: f64,
        m: &SparseSym,
        b: usize,
    ) -> Option<Vec<f64>> {
        let (n, s) = (k.dim(), b + 1);
        let mut a = vec![0.0; n * s];
        for (scale, mat) in [(alpha, k), (beta, m)] {
            if scale == 0.0 {
                continue;
            }
            for j in 0..n {
                let (rows, vals) = mat.col(j);
                let start = rows.partition_point(|&i| i < j);
                for (&i, &v) in rows[start..].iter().zip(&vals[start..]) {
                    let d = i - j;
                    if d > b {
                        return None;
                    }
                    a[j * s + d] += scale * v;
                }
            }
        }
        Some(a)
    }

    /// LDLᵀ of the band `a` (n·(b + 1) values, [`Band`]'s storage), in
    /// place; the LLᵀ `kind` refuses d_j ≤ 0.
    pub fn factor(
        n: usize,
        b: usize,
        mut a: Vec<f64>,
        kind: FactorKind,
    ) -> Result<Self, PivotFailure> {
        let s = b + 1;
        assert_eq!(a.len(), n * s, "band storage");
        if b == 1 {
            return Twisted::factor(n, a, kind).map(Band::Tridiagonal);
        }
        let mut inv_d = vec![0.0; n];
        let mut negative = 0;
        for j in 0..n {
            // Left-looking: column j −= Σ_k L_jk d_k · column k (rows j..k+b).
            for k in j.saturating_sub(b)..j {
                let w = a[k * s + (j - k)] * a[k * s];
                for i in j..(k + s).min(n) {
                    a[j * s + (i - j)] -= a[k * s + (i - k)] * w;
                }
            }
            let d = a[j * s];
            PivotFailure::check(d, kind, j)?;
            negative += usize::from(d < 0.0);
            let inv = 1.0 / d;
            inv_d[j] = inv;
            a[j * s + 1..(j + 1) * s].iter_mut().for_each(|l| *l *= inv);
        }
        Ok(Band::General {
            n,
            b,
            a,
            inv_d,
            negative,
        })
    }

    /// The number of pivots d_j < 0: ν(σ).
    pub fn negative_pivots(&self) -> usize {
        match self {
            Band::Tridiagonal(t) => t.negative_pivots(),
            Band::General { negative, .. } => *negative,
        }
    }

    /// Stored entries (d and L, the band).
    pub fn nnz(&self) -> usize {
        match self {
            Band::Tridiagonal(t) => t.len(),
            Band::General { a, .. } => a.len(),
        }
    }

    /// x ← A⁻¹x: a forward sweep with unit L, then a backward sweep that
    /// applies D⁻¹ off its critical path (b = 1: `twisted.rs`).
    ///
    /// # Panics
    /// If x is not of length n.
    pub fn solve(&self, x: &mut [f64]) {
        let (n, b, a, inv_d) = match self {
            Band::Tridiagonal(t) => return t.solve(x),
            Band::General { n, b, a, inv_d, .. } => (*n, *b, a, inv_d),
        };
        assert_eq!(x.len(), n, "band solve: length");
        let s = b + 1;
        for i in 0..n {
            let mut v = x[i];
            for d in 1..=b.min(i) {
                v -= a[(i - d) * s + d] * x[i - d];
            }
            x[i] = v;
        }
        for j in (0..n).rev() {
            let mut v = x[j] * inv_d[j];
            for d in 1..=b.min(n - 1 - j) {
                v -= a[j * s + d] * x[j + d];
            }
            x[j] = v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
