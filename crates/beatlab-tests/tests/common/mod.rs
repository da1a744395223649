//! Shared test models with closed-form answers, and a seeded generator.
//! Also included by path (`#[path]`) by the tests of the CLI's CSV writers
//! and of `beatlab-paper`, so each closed form is written once.
#![allow(dead_code)]

pub mod damped;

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

/// The roots k²₁ ≤ k²₂ of a 2-DOF system's characteristic equation (Eqs.
/// 10–11), A k⁴ − B k² + C = 0 with A = a11 a22 − a12²,
/// B = a11 c22 + a22 c11 − 2 a12 c12, C = c11 c22 − c12², computed here
/// from M = (a_ij) and K = (c_ij), not by the solver; and their difference
/// √(B² − 4AC)/A, formed without cancellation (k²₁ = 2C/(B + √(B² − 4AC))).
pub fn eq11(mass: &Matrix, stiffness: &Matrix) -> ([f64; 2], f64) {
    let (a, c) = (mass, stiffness);
    let big_a = a[(0, 0)] * a[(1, 1)] - a[(0, 1)] * a[(0, 1)];
    let big_b = a[(0, 0)] * c[(1, 1)] + a[(1, 1)] * c[(0, 0)] - 2.0 * a[(0, 1)] * c[(0, 1)];
    let big_c = c[(0, 0)] * c[(1, 1)] - c[(0, 1)] * c[(0, 1)];
    let root = (big_b * big_b - 4.0 * big_a * big_c).max(0.0).sqrt();
    let roots = [2.0 * big_c / (big_b + root), (big_b + root) / (2.0 * big_a)];
    (roots, root / big_a)
}

/// T_b = 2π/(ω₂ − ω₁) of a 2-DOF system from [`eq11`]:
/// ω₂ − ω₁ = (k²₂ − k²₁)/(ω₁ + ω₂).
pub fn eq11_beat_period(mass: &Matrix, stiffness: &Matrix) -> f64 {
    let ([l1, l2], diff) = eq11(mass, stiffness);
    2.0 * std::f64::consts::PI * (l1.sqrt() + l2.sqrt()) / diff
}

/// The SI value of `model`'s parameter `name` (panics if there is none).
pub fn param(model: &beatlab::model::Model, name: &str) -> f64 {
    let i = model
        .parameter_index(name)
        .unwrap_or_else(|e| panic!("{}", e.report()));
    model.parameters()[i].value_si
}

/// ω of the pendulums from models/pendulums.toml: √(g/L) in phase and
/// √(g/L + 2ka²/(mL²)) in antiphase, from the model's parameters.
pub fn pendulum_omegas(model: &beatlab::model::Model, k: f64) -> [f64; 2] {
    let (m, l, g, a) = (
        param(model, "m"),
        param(model, "L"),
        param(model, "g"),
        param(model, "a"),
    );
    [
        (g / l).sqrt(),
        (g / l + 2.0 * k * a * a / (m * l * l)).sqrt(),
    ]
}
