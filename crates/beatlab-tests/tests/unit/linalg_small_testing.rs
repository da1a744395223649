//! Moved from `crates/beatlab/src/linalg/small/mod.rs` (its `testing` module; issue 27: the library compiles once).
//!
//! Test matrices shared by the tests of the small kernels and of their
//! callers: a deterministic generator and random symmetric (positive
//! definite) matrices.

/// splitmix64 in [-1, 1).
pub(crate) fn rng(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
}

/// B Bᵀ + shift·I, symmetric (positive definite for shift > 0).
pub(crate) fn spd(state: &mut u64, n: usize, shift: f64) -> Vec<f64> {
    let b: Vec<f64> = (0..n * n).map(|_| rng(state)).collect();
    let mut m = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            m[i * n + j] = (0..n).map(|p| b[i * n + p] * b[j * n + p]).sum::<f64>();
        }
        m[i * n + i] += shift;
    }
    m
}
