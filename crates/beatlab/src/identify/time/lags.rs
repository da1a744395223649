//! Lagged products of a record, the one pass over the samples that both ERA
//! and SSI-cov make.
//!
//! For a record y_t ∈ ℝᵐ (t = 0 … N − 1, stored row-major: sample t's m
//! channels are contiguous) and a largest lag L, with s = N − L columns:
//!
//! ```text
//! P_d = Σ_{t=0}^{s−1} y_t y_{t+d}ᵀ      (m × m,  d = 0 … L)
//! ```
//!
//! The block Hankel matrix of the samples, block (i, k) = y_{i+k}, is the
//! row-major record read with row stride 1 and column stride m — a view of
//! the record, never copied. [P_0 P_1 … P_L] = Y₀ Hᵀ is one GEMM of
//! m × s by s × (L + 1)m, here split into column chunks of [`CHUNK`]
//! samples, each a sequential faer GEMM on one rayon worker, summed: cost
//! 2(L + 1)m²s flops, memory (L + 1)m² per worker.
//!
//! Why not FFT: the full correlation by FFT costs m FFTs of length 2N plus
//! m² inverse FFTs (≈ m² · 5 · 2N log₂ 2N flops, 64 · 2·10⁸ ≈ 1.3·10¹⁰ for
//! N = 10⁶, m = 8), while the identification needs only L + 1 ≈ 2·40/m + 1
//! to 4·40/m + 1 lags: the GEMM (≈ 2(L + 1)m²N ≈ 1.4·10⁹ to 2.7·10⁹ flops)
//! is 5–10× cheaper for every L below ≈ 5 log₂ 2N ≈ 100.
//!
//! Rounding: each P_d is a sum of s products, error ≤ s·ε·Σ|y_t||y_{t+d}|
//! (pairwise within faer's kernel, chunk sums added in order).

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par};
use rayon::prelude::*;

/// Samples per GEMM chunk (64 Ki: 4 MiB of an 8-channel record, in L2/L3).
pub const CHUNK: usize = 1 << 16;

/// [P_0 … P_L] as an m × (L + 1)m matrix: block d (columns d·m … d·m + m − 1)
/// is P_d (module doc). `data` holds N·m values, N > L.
pub fn lag_products(data: &[f64], m: usize, lags: usize) -> Mat<f64> {
    let n = data.len() / m;
    let s = n - lags;
    let width = (lags + 1) * m;
    let chunks: Vec<(usize, usize)> = (0..s)
        .step_by(CHUNK)
        .map(|a| (a, (a + CHUNK).min(s)))
        .collect();
    let partial = chunks
        .par_iter()
        .map(|&(a, b)| {
            let cols = b - a;
            // y_a … y_{b−1}: m × cols; the Hankel rows y_{a+d}: width × cols.
            let y0 = MatRef::from_column_major_slice_with_stride(&data[a * m..], m, cols, m);
            let h = MatRef::from_column_major_slice_with_stride(&data[a * m..], width, cols, m);
            let mut p = Mat::<f64>::zeros(m, width);
            matmul(&mut p, Accum::Replace, y0, h.transpose(), 1.0, Par::Seq);
            p
        })
        .collect::<Vec<_>>();
    let mut total = Mat::<f64>::zeros(m, width);
    for p in &partial {
        total += p;
    }
    total
}

/// y_a y_bᵀ added (sign +1) or subtracted (−1) into the m × m block at
/// (row0, col0) of `g`.
pub fn add_outer(
    g: &mut Mat<f64>,
    data: &[f64],
    m: usize,
    (a, b): (usize, usize),
    sign: f64,
    (row0, col0): (usize, usize),
) {
    let ya = &data[a * m..(a + 1) * m];
    let yb = &data[b * m..(b + 1) * m];
    for (i, x) in ya.iter().enumerate() {
        for (j, y) in yb.iter().enumerate() {
            g[(row0 + i, col0 + j)] += sign * x * y;
        }
    }
}
