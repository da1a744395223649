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
//!
//! # Evaluation (BLAS-3 first, compensated where it matters)
//!
//! All modes at once: R = KΦ − MΦΛ from the products of [`super::products`]
//! with the rigorous rounding bound E = γ(|K||Φ| + |Λ||M||Φ|) + ε|R|,
//! γ = 1.01·γ_{n+2} (any summation order; the 1.01 covers the rounding of
//! the bound's own products), and b_M of every mode from one triangular
//! solve L_M⁻¹[R E] with many right-hand sides. Only the modes whose b_M
//! exceeds [`RELATIVE_ACCURACY_LIMIT`] — the small eigenvalues, typically a
//! handful — take the compensated residual and the K-solves above, one mode
//! at a time (O(n²) each). A mode's b_i is b_M when that certifies it, else
//! min(b, b_M).

use super::products::ModeProducts;
use crate::linalg::{Cholesky, Matrix};
use crate::rules::RELATIVE_ACCURACY_LIMIT;
use faer::linalg::solvers::Solve;
use rayon::prelude::*;

/// b_i of every eigenpair (`values[i]`, column i of `p.phi`) for the pencil
/// (K + σM, M), as a bound on the relative error of values[i] itself (the
/// factor (λ̂ + σ)/λ̂ included); `None` when M, or K + σM where it is
/// needed, has no Cholesky factor. A pair with λ̂ ≤ 0 (σ = 0) or a
/// non-finite bound gets ∞.
pub(super) fn relative_bounds(
    mass: &Matrix,
    stiffness: &Matrix,
    values: &[f64],
    p: &ModeProducts,
    sigma: f64,
) -> Option<Vec<f64>> {
    let n = mass.dim();
    let count = values.len();
    let normwise = normwise_bounds(mass, stiffness, values, p)?;
    let pending: Vec<usize> = (0..count)
        .filter(|&j| !(normwise[j] <= RELATIVE_ACCURACY_LIMIT))
        .collect();
    if pending.is_empty() {
        return Some(normwise);
    }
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
    let refined: Vec<(usize, f64)> = pending
        .par_iter()
        .map(|&j| {
            let phi: Vec<f64> = p.phi.col(j).iter().copied().collect();
            let lambda = values[j];
            let bound =
                |x: &[f64]| compensated_bound(mass, stiffness, &chol, &mass_chol, lambda, x, sigma);
            let b = normwise[j].min(bound(&phi));
            if b <= RELATIVE_ACCURACY_LIMIT {
                return (j, b);
            }
            let b =
                inverse_iteration(mass, stiffness, lambda, &phi).map_or(b, |x| b.min(bound(&x)));
            (j, b)
        })
        .collect();
    let mut out = normwise;
    for (j, b) in refined {
        out[j] = b;
    }
    Some(out)
}

/// b_M of every mode with plain (BLAS-3) residuals and their rigorous
/// rounding bound (module documentation); ∞ where λ̂ ≤ 0.
fn normwise_bounds(
    mass: &Matrix,
    stiffness: &Matrix,
    values: &[f64],
    p: &ModeProducts,
) -> Option<Vec<f64>> {
    let n = mass.dim();
    let count = values.len();
    let k = 1.01 * gamma(n + 2);
    let abs_k = p.abs_product(stiffness);
    let abs_m = p.abs_product(mass);
    // [R E], n × 2·count.
    let mut re = faer::Mat::<f64>::zeros(n, 2 * count);
    for j in 0..count {
        let l = values[j];
        for i in 0..n {
            let r = p.kphi[(i, j)] - l * p.mphi[(i, j)];
            re[(i, j)] = r;
            re[(i, count + j)] =
                k * (abs_k[(i, j)] + l.abs() * abs_m[(i, j)]) + f64::EPSILON * r.abs();
        }
    }
    // ‖M⁻¹x‖_M = ‖L⁻¹x‖₂ with M = LLᵀ.
    let llt = mass.to_faer().llt(faer::Side::Lower).ok()?;
    llt.L().solve_lower_triangular_in_place(re.as_mut());
    Some(
        (0..count)
            .map(|j| {
                let l = values[j];
                let norm = |c: usize| re.col(c).norm_l2();
                let bm = (norm(j) + norm(count + j)) / (p.phi_m_norm[j] * l);
                let bm = bm / (1.0 - bm);
                if l > 0.0 && bm >= 0.0 && bm.is_finite() {
                    bm
                } else {
                    f64::INFINITY
                }
            })
            .collect(),
    )
}

/// γ_m = mε/(1 − mε).
fn gamma(m: usize) -> f64 {
    let g = m as f64 * f64::EPSILON;
    g / (1.0 - g)
}

/// min(b, b_M) of one pair with the residual in compensated arithmetic.
fn compensated_bound(
    mass: &Matrix,
    stiffness: &Matrix,
    chol: &Cholesky,
    mass_chol: &Cholesky,
    lambda: f64,
    phi: &[f64],
    sigma: f64,
) -> f64 {
    let n = mass.dim();
    // Dot2 (Ogita, Rump & Oishi 2005) over the 3n terms of each row:
    // |r̂ − r| ≤ ε|r̂| + γ²·(|K||φ| + |λ̂||M||φ|), γ = 3nε/(1 − 3nε).
    let gamma2 = gamma(3 * n).powi(2);
    let m_norm = |x: &[f64]| {
        let mx = mass.mul_vec(x);
        x.iter().zip(&mx).map(|(a, b)| a * b).sum::<f64>().sqrt()
    };
    let mut r = vec![0.0; n];
    let mut e = vec![0.0; n];
    for p in 0..n {
        let mut acc = Dot2::default();
        let mut abs = 0.0;
        let (krow, mrow) = (stiffness.row(p), mass.row(p));
        for q in 0..n {
            let (k, m) = (krow[q], mrow[q]);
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
