//! The contribution rule: a free-decay mode must stand above the record's
//! noise floor (the rule is stated in the module doc of [`super`]).
//!
//! The candidate modes' discrete poles μ_q = e^{λ_q/f_s} (λ_q from f and ζ)
//! and a constant give the basis of a linear least-squares fit of the record
//! y_t (t = 0 … N − 1, m channels), with free real coefficients per channel:
//!
//! ```text
//! y_t ≈ c + Σ_q (α_q Re μ_qᵗ + β_q Im μ_qᵗ)         (α_q, β_q, c ∈ ℝᵐ)
//! ```
//!
//! The Gram matrix G of the 2Q + 1 basis columns is closed-form (geometric
//! sums S(z) = Σ_t zᵗ = (1 − zᴺ)/(1 − z) of μ_pμ_q and μ_p μ̄_q), the
//! right-hand sides P_q = Σ_t μ_qᵗ y_t one pass over the samples per mode
//! (the modes in parallel, each summed in sample order: the bits do not
//! depend on the thread count). The energy a subset B of the columns
//! explains is E(B) = tr(R_Bᵀ G_B⁺ R_B) (G_B⁺ the pseudo-inverse of the
//! unit-diagonal scaled G_B, eigenvalues below 10⁻¹² of the largest
//! dropped: a candidate that repeats the others explains nothing). The
//! mode's contribution is its extra sum of squares over the noise variance
//!
//! ```text
//! W_q = (E(all) − E(all \ q)) / σ̂²,   σ̂² = (‖y‖² − E(all)) / (N·m − (2Q + 1)·m)
//! ```
//!
//! which for a mode absent from the record is χ² with 2m degrees of freedom
//! (mean 2m, the F-test of a linear model; the Wald statistic of q's
//! coefficients). σ̂² is floored at ε·‖y‖²/(N·m) (a noise-free record).

use super::super::record::TimeRecord;
use super::super::IdentifiedMode;
use crate::linalg::{symmetric_eigen, Complex64};
use faer::Mat;
use rayon::prelude::*;
use std::f64::consts::TAU;

/// Relative eigenvalue floor of the scaled Gram matrix (pseudo-inverse).
const GRAM_FLOOR: f64 = 1e-12;
/// Samples between re-anchorings μᵗ = μ.powu(t) of the recurrence.
const ANCHOR: usize = 4096;

/// Σ_{t<n} zᵗ.
fn geometric(z: Complex64, n: usize) -> Complex64 {
    let one = Complex64::new(1.0, 0.0);
    let d = one - z;
    if d.norm() < 1e-12 {
        return Complex64::new(n as f64, 0.0);
    }
    (one - z.powu(n as u32)) / d
}

/// μ = e^{λ/f_s} of a mode, λ = −ζω + iω√(1 − ζ²).
fn discrete_pole(mode: &IdentifiedMode, rate_hz: f64) -> Complex64 {
    let w = TAU * mode.undamped_frequency_hz;
    let z = mode.damping_ratio;
    (Complex64::new(-z * w, w * (1.0 - z * z).max(0.0).sqrt()) / rate_hz).exp()
}

/// P = Σ_t μᵗ y_t per channel (one pass; re-anchored every [`ANCHOR`]).
fn projection(data: &[f64], m: usize, mu: Complex64) -> Vec<Complex64> {
    let mut p = vec![Complex64::new(0.0, 0.0); m];
    for (block, rows) in data.chunks(ANCHOR * m).enumerate() {
        let mut z = mu.powu((block * ANCHOR) as u32);
        for row in rows.chunks_exact(m) {
            for (acc, y) in p.iter_mut().zip(row) {
                *acc += z * *y;
            }
            z *= mu;
        }
    }
    p
}

/// The basis columns' Gram matrix: 0 the constant, 1 + 2q Re μ_qᵗ, 2 + 2q Im μ_qᵗ.
fn gram(mu: &[Complex64], n: usize) -> Mat<f64> {
    let k = 1 + 2 * mu.len();
    let mut g = Mat::<f64>::zeros(k, k);
    g[(0, 0)] = n as f64;
    for (q, &b) in mu.iter().enumerate() {
        let s = geometric(b, n);
        for (i, v) in [(1 + 2 * q, s.re), (2 + 2 * q, s.im)] {
            g[(0, i)] = v;
            g[(i, 0)] = v;
        }
        for (p, &a) in mu.iter().enumerate() {
            // With x = aᵗ, y = bᵗ: Re x Re y = ½Re(xy + xȳ),
            // Im x Im y = ½Re(xȳ − xy), Re x Im y = ½Im(xy − xȳ).
            let (same, conj) = (geometric(a * b, n), geometric(a * b.conj(), n));
            g[(1 + 2 * p, 1 + 2 * q)] = 0.5 * (same.re + conj.re);
            g[(2 + 2 * p, 2 + 2 * q)] = 0.5 * (conj.re - same.re);
            let cross = 0.5 * (same.im - conj.im);
            g[(1 + 2 * p, 2 + 2 * q)] = cross;
            g[(2 + 2 * q, 1 + 2 * p)] = cross;
        }
    }
    g
}

/// E(B) = tr(R_Bᵀ G_B⁺ R_B) of the columns `keep` (module doc).
fn explained(g: &Mat<f64>, r: &[Vec<f64>], keep: &[usize]) -> f64 {
    let k = keep.len();
    let d: Vec<f64> = keep
        .iter()
        .map(|&i| g[(i, i)].max(f64::MIN_POSITIVE).sqrt().recip())
        .collect();
    let scaled = Mat::<f64>::from_fn(k, k, |i, j| d[i] * g[(keep[i], keep[j])] * d[j]);
    let Ok((w, u)) = symmetric_eigen(&scaled) else {
        return 0.0;
    };
    let top = w.iter().copied().fold(0.0, f64::max);
    let mut e = 0.0;
    for col in r {
        for (c, &wc) in w.iter().enumerate() {
            if wc > GRAM_FLOOR * top {
                let x: f64 = (0..k).map(|i| u[(i, c)] * d[i] * col[keep[i]]).sum();
                e += x * x / wc;
            }
        }
    }
    e
}

/// W_q of each of `modes` in the free decay `record` (module doc); `None`
/// when the record has too few samples for the fit (N·m ≤ (2Q + 1)·m).
pub fn contributions(record: &TimeRecord, modes: &[IdentifiedMode]) -> Option<Vec<f64>> {
    let (n, m) = (record.samples(), record.channels.len());
    let columns = 1 + 2 * modes.len();
    if m == 0 || n <= columns {
        return None;
    }
    let mu: Vec<Complex64> = modes
        .iter()
        .map(|mode| discrete_pole(mode, record.rate_hz))
        .collect();
    let p: Vec<Vec<Complex64>> = mu
        .par_iter()
        .map(|&z| projection(&record.data, m, z))
        .collect();
    // r[j][i]: column i's product with channel j.
    let r: Vec<Vec<f64>> = (0..m)
        .map(|j| {
            let mut col = Vec::with_capacity(columns);
            col.push(record.data.iter().skip(j).step_by(m).sum());
            for pq in &p {
                col.extend([pq[j].re, pq[j].im]);
            }
            col
        })
        .collect();
    let g = gram(&mu, n);
    let total: f64 = record.data.iter().map(|v| v * v).sum();
    let all: Vec<usize> = (0..columns).collect();
    let full = explained(&g, &r, &all);
    let dof = ((n - columns) * m) as f64;
    let sigma2 = (total - full).max(f64::EPSILON * total) / dof;
    Some(
        (0..modes.len())
            .map(|q| {
                let without: Vec<usize> = all
                    .iter()
                    .copied()
                    .filter(|&i| i != 1 + 2 * q && i != 2 + 2 * q)
                    .collect();
                (full - explained(&g, &r, &without)).max(0.0) / sigma2
            })
            .collect(),
    )
}
