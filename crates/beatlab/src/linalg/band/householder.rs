//! Householder reflectors and the three kernels of the bulge chase, on a
//! [`BandMatrix`] in place.
//!
//! ```text
//! H = I − τ v vᵀ,  v₀ = 1,  H x = β e₁,  β = −sign(x₀)·‖x‖,  τ = (β − x₀)/β
//! two-sided (diagonal block S = A[r, r], m × m):
//!     p = τ S v,  w = p − (τ/2)(pᵀv) v,  S ← H S H = S − v wᵀ − w vᵀ
//! right (block B = A[s, r] below the band):   B ← B H = B − τ (B v) vᵀ
//! left  (block B = A[r, c]):                  B ← H B = B − τ v (vᵀ B)
//! ```
//!
//! This is LAPACK's `dlarfg` (with τ = 0 when x₁.. = 0: H = I) and the
//! symmetric rank-2 update of `dsytd2`; every kernel walks the band storage
//! down its columns (contiguous slices). Flops for an m-vector: two-sided
//! 4m², right 4·m·|s|, left 4·m·|c|.
//!
//! Error bound (Wilkinson; Higham, *Accuracy and Stability*, §19.3): each
//! applied reflector is exactly orthogonal up to O(m·ε), and the computed
//! S, B are those of an exactly orthogonal transformation of a matrix within
//! O(m·ε)·‖A‖ of the input.

use super::storage::BandMatrix;

/// Overwrites x with the Householder vector v (v₀ = 1) of H x = β e₁ and
/// returns (τ, β).
pub(super) fn reflector(x: &mut [f64]) -> (f64, f64) {
    let alpha = x[0];
    let tail = &mut x[1..];
    // ‖x₁..‖ scaled by its largest entry, so that nothing under- or
    // overflows whatever the grading of the band.
    let top = tail.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if top == 0.0 || !top.is_finite() {
        x[0] = 1.0;
        return (0.0, alpha);
    }
    let sigma = top * tail.iter().map(|v| (v / top).powi(2)).sum::<f64>().sqrt();
    let norm = alpha.hypot(sigma);
    let beta = if alpha >= 0.0 { -norm } else { norm };
    let tau = (beta - alpha) / beta;
    let scale = 1.0 / (alpha - beta);
    for v in tail.iter_mut() {
        *v *= scale;
    }
    x[0] = 1.0;
    (tau, beta)
}

/// A[r, r] ← H A[r, r] H on the m rows from `r0` (lower triangle), with
/// `work` of length ≥ m.
pub(super) fn two_sided(a: &mut BandMatrix, r0: usize, v: &[f64], tau: f64, work: &mut [f64]) {
    let m = v.len();
    if tau == 0.0 {
        return;
    }
    let p = &mut work[..m];
    p.fill(0.0);
    for q in 0..m {
        let col = a.col(r0 + q, r0 + q, m - q);
        let vq = v[q];
        let mut s = col[0] * vq;
        for (i, c) in col.iter().enumerate().skip(1) {
            s += c * v[q + i];
            p[q + i] += c * vq;
        }
        p[q] += s;
    }
    let mut pv = 0.0;
    for (pi, vi) in p.iter_mut().zip(v) {
        *pi *= tau;
        pv += *pi * vi;
    }
    let half = 0.5 * tau * pv;
    for (pi, vi) in p.iter_mut().zip(v) {
        *pi -= half * vi;
    }
    for q in 0..m {
        let (vq, wq) = (v[q], p[q]);
        let col = a.col_mut(r0 + q, r0 + q, m - q);
        for (i, c) in col.iter_mut().enumerate() {
            *c -= v[q + i] * wq + p[q + i] * vq;
        }
    }
}

/// A[s, r] ← A[s, r] H for the rows `s0 .. s0 + ms` and the columns
/// `r0 .. r0 + v.len()`, with `work` of length ≥ ms.
pub(super) fn right(
    a: &mut BandMatrix,
    s0: usize,
    ms: usize,
    r0: usize,
    v: &[f64],
    tau: f64,
    work: &mut [f64],
) {
    if tau == 0.0 {
        return;
    }
    let y = &mut work[..ms];
    y.fill(0.0);
    for (q, vq) in v.iter().enumerate() {
        for (yi, c) in y.iter_mut().zip(a.col(r0 + q, s0, ms)) {
            *yi += c * vq;
        }
    }
    for (q, vq) in v.iter().enumerate() {
        let f = tau * vq;
        for (c, yi) in a.col_mut(r0 + q, s0, ms).iter_mut().zip(y.iter()) {
            *c -= f * yi;
        }
    }
}

/// A[r, c] ← H A[r, c] for the rows `r0 .. r0 + v.len()` and the columns
/// `c0 .. c0 + nc`.
pub(super) fn left(a: &mut BandMatrix, r0: usize, c0: usize, nc: usize, v: &[f64], tau: f64) {
    if tau == 0.0 {
        return;
    }
    let m = v.len();
    for j in c0..c0 + nc {
        let col = a.col_mut(j, r0, m);
        let s: f64 = col.iter().zip(v).map(|(c, vi)| c * vi).sum();
        let f = tau * s;
        for (c, vi) in col.iter_mut().zip(v) {
            *c -= f * vi;
        }
    }
}
