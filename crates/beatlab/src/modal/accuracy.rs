//! The per-mode relative-accuracy check: a componentwise residual bound that
//! sees what the normwise backward error of [`super::SelfChecks`] cannot.
//!
//! For an approximate eigenpair (λ̂, φ) of K φ = λ M φ with K positive
//! definite, r = Kφ − λ̂Mφ, and ‖x‖_M = √(xᵀMx):
//!
//! ```text
//! b = ‖K⁻¹ r‖_M / ‖φ‖_M = ‖φ − λ̂ K⁻¹Mφ‖_M / ‖φ‖_M
//! ⇒ some eigenvalue λ_j satisfies |λ̂ − λ_j| / λ_j ≤ b          (dimensionless)
//! ```
//!
//! Proof: with M = LLᵀ, A = L⁻¹KL⁻ᵀ and y = Lᵀφ, LᵀK⁻¹r = y − λ̂A⁻¹y is the
//! residual of (1/λ̂, y) for A⁻¹ times λ̂, so A⁻¹ has an eigenvalue 1/λ_j
//! with |1/λ_j − 1/λ̂| ≤ b/λ̂. With the M-orthogonality check passed and
//! separated intervals λ̂_i/(1 ± b_i), λ_j is the i-th eigenvalue.
//!
//! The bound is relative however small λ̂ is, and gap-free. Rounding: r̂ is
//! computed in compensated arithmetic (Dot2, as if in twice the working
//! precision), with |r̂ − r| ≤ e = ε|r̂| + γ²(|K||φ| + |λ̂||M||φ|),
//! γ = 3nε/(1 − 3nε) — in plain arithmetic e ≈ nε(|K||φ| + |λ̂||M||φ|)
//! would swamp b where Kφ and λ̂Mφ cancel. b is evaluated as
//! (‖K⁻¹r̂‖_M + ‖K⁻¹e‖_M)/‖φ‖_M
//! (exact for the Stieltjes K of spring networks, whose inverse is ≥ 0;
//! an estimate of ‖|K⁻¹|e‖_M otherwise). The solves use a Cholesky factor of
//! K, which is accurate on graded K (its error depends on the scaled
//! κ(D⁻¹ᐟ²KD⁻¹ᐟ²), not on κ(K)). A small but well-determined eigenvalue
//! gets b ≈ ε·κ(scaled); an eigenvalue the data determine only normwise
//! (cancellation, K nearly singular in every scaling) gets b ≈ ε‖K‖/λ̂.
//!
//! b is first order in the error of φ, while the eigenvalue's error is
//! second order: a vector that is accurate enough for k̂² can still give a
//! large b (a stiff mode of a coupled, graded M). So when b exceeds
//! [`RELATIVE_ACCURACY_LIMIT`], one step of inverse iteration in the original
//! coordinates, x = (K − λ̂M)⁻¹Mφ, refines the vector and b is evaluated
//! again for (λ̂, x) — the bound holds for any vector, so the smaller counts.
//! The reported shape stays φ.
//!
//! b is sharp for the small eigenvalues and weak for the large ones (first
//! order, b ≈ (λ̂/λ_min)·‖δφ‖_M), where the normwise residual bound is sharp
//! instead:
//!
//! ```text
//! b_M = β/(1 − β),  β = ‖M⁻¹r‖_M/(λ̂‖φ‖_M)   (|λ̂ − λ_j| ≤ ‖L⁻¹r‖₂ = βλ̂)
//! ```
//!
//! (≈ (λ_max/λ̂)·‖δφ‖_M). Both are rigorous; each mode takes the smaller.
//!
//! When K is singular (rigid-body modes), the shifted pencil K + σM,
//! σ = the smallest non-rigid λ̂ (> 0), has eigenvalues λ + σ; its bound b_σ
//! gives, to first order, |λ̂ − λ|/λ ≤ b_σ·(λ̂ + σ)/λ̂ ≤ 2b_σ for each
//! non-rigid mode.

use crate::linalg::{Cholesky, Matrix};
use crate::rules::RELATIVE_ACCURACY_LIMIT;
use faer::linalg::solvers::Solve;

/// b_i of every eigenpair (`values[i]`, `vectors[i]`) for the pencil
/// (K + σM, M), as a bound on the relative error of values[i] itself (the
/// factor (λ̂ + σ)/λ̂ included); `None` when K + σM has no Cholesky factor.
/// A pair with λ̂ ≤ 0 (σ = 0) or a non-finite bound gets ∞.
pub(super) fn relative_bounds(
    mass: &Matrix,
    stiffness: &Matrix,
    values: &[f64],
    vectors: &[Vec<f64>],
    sigma: f64,
) -> Option<Vec<f64>> {
    let n = mass.dim();
    let mut shifted = stiffness.clone();
    if sigma != 0.0 {
        for i in 0..n {
            for j in 0..n {
                shifted[(i, j)] += sigma * mass[(i, j)];
            }
        }
    }
    let chol = Cholesky::new(&shifted)?;
    let mass_chol = Cholesky::new(mass)?;
    // Dot2 (Ogita, Rump & Oishi 2005) over the 3n terms of each row:
    // |r̂ − r| ≤ ε|r̂| + γ²·(|K||φ| + |λ̂||M||φ|), γ = 3nε/(1 − 3nε).
    let g = 3.0 * n as f64 * f64::EPSILON;
    let gamma2 = (g / (1.0 - g)).powi(2);
    let m_norm = |x: &[f64]| {
        let mx = mass.mul_vec(x);
        x.iter().zip(&mx).map(|(a, b)| a * b).sum::<f64>().sqrt()
    };
    let bound_of = |lambda: f64, phi: &[f64]| -> f64 {
        let mut r = vec![0.0; n];
        let mut e = vec![0.0; n];
        for p in 0..n {
            let mut acc = Dot2::default();
            let mut abs = 0.0;
            for q in 0..n {
                let (k, m) = (stiffness[(p, q)], mass[(p, q)]);
                acc.add_product(k, phi[q]);
                let (h, l) = two_prod(m, phi[q]);
                acc.add_product(-lambda, h);
                acc.add_product(-lambda, l);
                abs += (k.abs() + lambda.abs() * m.abs()) * phi[q].abs();
            }
            r[p] = acc.value();
            e[p] = f64::EPSILON * r[p].abs() + gamma2 * abs;
        }
        let phi_norm = m_norm(phi);
        // The normwise bound |λ̂ − λ_j| ≤ ‖M⁻¹r‖_M/‖φ‖_M, made relative.
        let (mut rm, mut em) = (r.clone(), e.clone());
        mass_chol.solve_in_place(&mut rm);
        mass_chol.solve_in_place(&mut em);
        let bm = (m_norm(&rm) + m_norm(&em)) / (phi_norm * lambda);
        let bm = bm / (1.0 - bm);
        chol.solve_in_place(&mut r);
        chol.solve_in_place(&mut e);
        let b = (m_norm(&r) + m_norm(&e)) / phi_norm;
        let b = if sigma != 0.0 {
            b * (lambda + sigma) / lambda
        } else {
            b
        };
        let b = if bm > 0.0 && bm < b { bm } else { b };
        if lambda > 0.0 && b.is_finite() {
            b
        } else {
            f64::INFINITY
        }
    };
    // O(n²) per mode, independent: in parallel for large models (the
    // result is the same, mode by mode, as a sequential loop).
    use rayon::prelude::*;
    let min_len = if n >= 64 { 1 } else { usize::MAX };
    let bounds = values
        .par_iter()
        .zip(vectors)
        .with_min_len(min_len)
        .map(|(&lambda, phi)| {
            let b = bound_of(lambda, phi);
            if b <= RELATIVE_ACCURACY_LIMIT {
                return b;
            }
            inverse_iteration(mass, stiffness, lambda, phi)
                .map_or(b, |x| b.min(bound_of(lambda, &x)))
        })
        .collect();
    Some(bounds)
}

/// One step of inverse iteration in the original coordinates,
/// x = (K − λ̂M)⁻¹ M φ (LU with partial pivoting); `None` if not finite.
fn inverse_iteration(
    mass: &Matrix,
    stiffness: &Matrix,
    lambda: f64,
    phi: &[f64],
) -> Option<Vec<f64>> {
    let n = mass.dim();
    let a = faer::Mat::from_fn(n, n, |i, j| stiffness[(i, j)] - lambda * mass[(i, j)]);
    let mphi = mass.mul_vec(phi);
    let rhs = faer::Mat::from_fn(n, 1, |i, _| mphi[i]);
    let x = a.partial_piv_lu().solve(&rhs);
    let x: Vec<f64> = (0..n).map(|i| x[(i, 0)]).collect();
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// a·b = p + e exactly (fused multiply–add).
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// A compensated sum of products (Dot2): the sum plus its rounding errors.
#[derive(Default)]
struct Dot2 {
    sum: f64,
    err: f64,
}

impl Dot2 {
    fn add_product(&mut self, a: f64, b: f64) {
        let (p, pe) = two_prod(a, b);
        let s = self.sum + p;
        let z = s - self.sum;
        self.err += (self.sum - (s - z)) + (p - z) + pe;
        self.sum = s;
    }

    fn value(&self) -> f64 {
        self.sum + self.err
    }
}
