//! Whole-row array updates of the row-wise assembly (see
//! `study::engine::rows`): constants and rank-one terms added to every cell
//! of a row, compiled for AVX-512 and AVX2 as well (`crate::simd::run!`).
//!
//! Each is the per-cell operation of the cell-by-cell assembly applied to
//! every column j, with the same arithmetic in the same order, so the
//! assembled entries are identical to it.

/// dst[j] += c (the same constant added to every cell).
pub(crate) fn add_to_all(dst: &mut [f64], c: f64) {
    crate::simd::run!(add_to_all_kernel(dst, c));
}

/// dst[j] += (src[j]·g₀)·g₁, the rank-one assembly term of one cell.
pub(crate) fn add_scaled(dst: &mut [f64], src: &[f64], g: [f64; 2]) {
    crate::simd::run!(add_scaled_kernel(dst, src, g));
}

/// dst[j] += w·src[j]² (a term of ‖K‖²_F).
pub(crate) fn add_squares(dst: &mut [f64], src: &[f64], w: f64) {
    crate::simd::run!(add_squares_kernel(dst, src, w));
}

#[inline(always)]
fn add_squares_kernel(dst: &mut [f64], src: &[f64], w: f64) {
    for (e, &v) in dst.iter_mut().zip(src) {
        *e += w * v * v;
    }
}

/// dst[j] = c.
pub(crate) fn set_all(dst: &mut [f64], c: f64) {
    crate::simd::run!(set_all_kernel(dst, c));
}

#[inline(always)]
fn set_all_kernel(dst: &mut [f64], c: f64) {
    dst.fill(c);
}

#[inline(always)]
fn add_to_all_kernel(dst: &mut [f64], c: f64) {
    dst.iter_mut().for_each(|e| *e += c);
}

#[inline(always)]
fn add_scaled_kernel(dst: &mut [f64], src: &[f64], g: [f64; 2]) {
    for (e, &v) in dst.iter_mut().zip(src) {
        *e += v * g[0] * g[1];
    }
}
