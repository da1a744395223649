//! Shared test models with closed-form answers, and a seeded generator.
#![allow(dead_code)]

use beatlab::linalg::Matrix;
use std::path::PathBuf;

/// Path of a shipped model file.
pub fn model_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../models")
        .join(name)
}

/// Asserts |a − b| ≤ rel·|b| with a message.
#[track_caller]
pub fn assert_rel(a: f64, b: f64, rel: f64, what: &str) {
    assert!(
        (a - b).abs() <= rel * b.abs(),
        "{what}: {a} vs {b} (rel err {:.3e} > {rel:e})",
        ((a - b) / b).abs()
    );
}

/// Asserts that `a` rounds to `printed` at `decimals` decimal places.
#[track_caller]
pub fn assert_printed(a: f64, printed: f64, decimals: i32, what: &str) {
    let half_ulp = 0.5 * 10f64.powi(-decimals);
    assert!(
        (a - printed).abs() <= half_ulp * (1.0 + 1e-9),
        "{what}: beatlab {a} does not round to the paper's {printed} at {decimals} decimals"
    );
}

/// splitmix64: a small, well-known, seeded generator.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [-1, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// A random symmetric positive definite matrix B Bᵀ + shift·I.
pub fn random_spd(rng: &mut Rng, n: usize, shift: f64) -> Matrix {
    let b: Vec<f64> = (0..n * n).map(|_| rng.uniform()).collect();
    let mut m = Matrix::zeros(n);
    for i in 0..n {
        for j in 0..=i {
            let v: f64 = (0..n).map(|k| b[i * n + k] * b[j * n + k]).sum::<f64>() / n as f64;
            m[(i, j)] = v;
            m[(j, i)] = v;
        }
        m[(i, i)] += shift;
    }
    m
}
