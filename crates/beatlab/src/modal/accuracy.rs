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
//! The bound is relative however small λ̂ is, and gap-free; r must then be
//! computed in compensated arithmetic ([`super::compensated`]), since in
//! plain arithmetic its rounding error nε(|K||φ| + |λ̂||M||φ|) would swamp b
//! where Kφ and λ̂Mφ cancel. The solves use a Cholesky factor of K, which is
//! accurate on graded K (its error depends on the scaled
//! κ(D⁻¹ᐟ²KD⁻¹ᐟ²), not on κ(K)). A small but well-determined eigenvalue
//! gets b ≈ ε·κ(scaled); an eigenvalue the data determine only normwise
//! (cancellation, K nearly singular in every scaling) gets b ≈ ε‖K‖/λ̂.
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
//! # Evaluation, and what it costs
//!
//! 1. All modes at once ([`Certifier::normwise`]): R = KΦ − MΦΛ from the
//!    products of [`super::products`] with the rigorous rounding bound
//!    E = γ(|K||Φ| + |Λ||M||Φ|) + ε|R|, γ = 1.01·γ_{k+2}, k = the most
//!    nonzeros in a row of K or M (an exact zero adds no rounding, in any
//!    summation order; the 1.01 covers the rounding of the bound's own
//!    products), and b_M of every mode from one triangular solve
//!    L_M⁻¹[R E] with many right-hand sides: BLAS-3, a fraction of the
//!    solve.
//! 2. Only the modes whose b_M exceeds [`RELATIVE_ACCURACY_LIMIT`] — the
//!    small eigenvalues, a handful on a finite-element model — take the
//!    compensated bound: O(nnz(K) + nnz(M)) each for the residual, and the
//!    solves of all of them as one matrix solve. At most
//!    [`compensated_mode_budget`] modes do (≥ n on sparse matrices, n/32 on
//!    dense ones, so that this step stays within about the cost of the
//!    solve); any beyond keep b_M.
//! 3. On graded pencils only (the scaled reduction of [`super::graded`],
//!    whose vectors are componentwise accurate), a mode that is still not
//!    certified takes one step of inverse iteration in the original
//!    coordinates, x = (K − λ̂M)⁻¹Mφ (a dense LU, O(n³)), and b is
//!    evaluated again for (λ̂, x) — the bound holds for any vector, so the
//!    smaller counts; the reported shape stays φ. b is first order in the
//!    error of φ while the eigenvalue's error is second order, so a stiff
//!    mode of a coupled, graded M can need it. At most
//!    [`INVERSE_ITERATION_LIMIT`] modes per analysis take it.
//!
//! Above [`crate::rules::EXACT_CHECK_MAX_DIM`], step 1 is replaced by the
//! O(nnz·n) or O(p·n²) bound of `large.rs` (rigorous from sparse products,
//! probabilistic from probes), and this step 1 runs only on the modes that
//! one leaves above the limit.
//!
//! [`CertificateWork`] counts the modes of each step. The self-checks run
//! before steps 2–3, so a wrong solve is refused before it costs anything.

use super::compensated::{self, gamma, Pair, Pattern};
use super::factor::Factor;
use super::products::{MassScale, ModeProducts};
use crate::linalg::Matrix;
use crate::rules::{compensated_mode_budget, INVERSE_ITERATION_LIMIT, RELATIVE_ACCURACY_LIMIT};
use faer::linalg::solvers::Solve;
use rayon::prelude::*;
use serde::Serialize;

/// Whether modes the compensated bound leaves uncertified are refined.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Refinement {
    /// Graded pencils: one step of inverse iteration, for at most
    /// [`INVERSE_ITERATION_LIMIT`] modes.
    InverseIteration,
    /// Other pencils: none; the normwise and compensated bounds are final.
    None,
}

/// How many modes took each step of the relative-accuracy certificate.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct CertificateWork {
    /// Modes bounded (all of them) by the BLAS-3 normwise bound b_M.
    pub normwise_modes: usize,
    /// Compensated bounds evaluated (O(nnz) each, plus their share of
    /// the matrix solves).
    pub compensated_modes: usize,
    /// Modes left with b_M because the compensated budget was spent.
    pub over_budget_modes: usize,
    /// Steps of inverse iteration (a dense LU of K − k̂²M, O(n³), each).
    pub inverse_iterations: usize,
    /// Of the normwise modes, those whose b_M is the probabilistic bound of
    /// the residual probes (dense pencils above the exact-check size: it
    /// fails with probability below 4e-14 per mode; `probes.rs`).
    pub probed_modes: usize,
}

/// The state of one certificate: M's Cholesky factor, the nonzero pattern,
/// the refinement allowed and the work done so far.
pub struct Certifier<'a> {
    mass: &'a Matrix,
    stiffness: &'a Matrix,
    /// M's Cholesky factor: the dense reduction's when it made one
    /// ([`Certifier::with_mass_factor`]), else formed on first use for large
    /// pencils.
    mass_llt: Option<Factor>,
    pattern: Pattern,
    refinement: Refinement,
    budget: usize,
    pub work: CertificateWork,
}

impl<'a> Certifier<'a> {
    /// `None` when M has no Cholesky factor (then no mode is certified);
    /// `mass_factor`: M's dense lower factor if the reduction made it
    /// ([`Certifier::with_mass_factor`]).
    pub fn new(
        mass: &'a Matrix,
        stiffness: &'a Matrix,
        refinement: Refinement,
        mass_factor: Option<faer::Mat<f64>>,
    ) -> Option<Self> {
        let mut c = Self::deferred(mass, stiffness, refinement).with_mass_factor(mass_factor);
        if !c.factor_mass() {
            return None;
        }
        Some(c)
    }

    /// Takes M's factor from `l`, the lower factor the dense reduction made
    /// of this M ([`Factor::from_dense_lower`]: the factor `Factor::new`
    /// would form, bit for bit), instead of forming it again; `None`, or a
    /// band-stored M, leaves it to be formed.
    pub fn with_mass_factor(mut self, l: Option<faer::Mat<f64>>) -> Self {
        if let Some(l) = l {
            self.mass_llt = Factor::from_dense_lower(self.mass, l);
        }
        self
    }

    /// As [`Certifier::new`] with M's factor formed only when a mode needs
    /// it (a mode whose bound then cannot be formed keeps ∞).
    pub fn deferred(mass: &'a Matrix, stiffness: &'a Matrix, refinement: Refinement) -> Self {
        let pattern = Pattern::new(mass, stiffness);
        let budget = compensated_mode_budget(mass.dim(), pattern.terms);
        Self {
            mass,
            stiffness,
            mass_llt: None,
            pattern,
            refinement,
            budget,
            work: CertificateWork::default(),
        }
    }

    /// Forms M's factor if not yet done; whether it exists.
    fn factor_mass(&mut self) -> bool {
        if self.mass_llt.is_none() {
            self.mass_llt = Factor::new(self.mass, None);
        }
        self.mass_llt.is_some()
    }

    /// b_M of every mode (step 1): plain residuals and their rigorous
    /// rounding bound; ∞ where λ̂ ≤ 0.
    pub fn normwise(&mut self, values: &[f64], p: &ModeProducts) -> Vec<f64> {
        self.normwise_with(values, p, None)
    }

    /// As [`Certifier::normwise`] with ‖L_M⁻¹x‖₂ bounded by `scale` (no
    /// factor of M) when given.
    pub(super) fn normwise_with(
        &mut self,
        values: &[f64],
        p: &ModeProducts,
        scale: Option<&MassScale>,
    ) -> Vec<f64> {
        let n = self.mass.dim();
        let count = values.len();
        if scale.is_none() && !self.factor_mass() {
            return vec![f64::INFINITY; count];
        }
        let k = 1.01 * gamma(self.pattern.max_row_terms + 2);
        let abs_k = p.abs_product(self.stiffness);
        let abs_m = p.abs_product(self.mass);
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
        let norms: Vec<f64> = match scale {
            Some(scale) => (0..2 * count)
                .map(|c| {
                    let x: Vec<f64> = re.col(c).iter().copied().collect();
                    scale.inverse_norm(&x)
                })
                .collect(),
            None => {
                if let Some(llt) = &self.mass_llt {
                    llt.solve_lower_in_place(re.as_mut());
                }
                (0..2 * count).map(|c| re.col(c).norm_l2()).collect()
            }
        };
        self.work.normwise_modes += count;
        (0..count)
            .map(|j| {
                let l = values[j];
                let bm = (norms[j] + norms[count + j]) / (p.phi_m_norm[j] * l);
                let bm = bm / (1.0 - bm);
                if l > 0.0 && bm >= 0.0 && bm.is_finite() {
                    bm
                } else {
                    f64::INFINITY
                }
            })
            .collect()
    }

    /// Steps 2–3 for the modes `modes` (ascending), for the pencil
    /// (K + σM, M): each one's bound on the relative error of values[j]
    /// itself (the factor (λ̂ + σ)/λ̂ included), starting from `normwise`.
    /// `None` when K + σM has no Cholesky factor.
    pub(super) fn refine(
        &mut self,
        values: &[f64],
        phi: &faer::Mat<f64>,
        phi_m_norm: &[f64],
        normwise: &[f64],
        modes: &[usize],
        sigma: f64,
    ) -> Option<Vec<(usize, f64)>> {
        if modes.is_empty() {
            return Some(Vec::new());
        }
        let (mass, stiffness) = (self.mass, self.stiffness);
        let pencil = Factor::new(stiffness, Some((sigma, mass)))?;
        if !self.factor_mass() {
            return None;
        }
        let take = modes.len().min(self.budget);
        self.budget -= take;
        self.work.compensated_modes += take;
        self.work.over_budget_modes += modes.len() - take;
        let (now, later) = modes.split_at(take);
        let columns: Vec<Vec<f64>> = now
            .iter()
            .map(|&j| phi.col(j).iter().copied().collect())
            .collect();
        let pairs: Vec<Pair<'_>> = now
            .iter()
            .zip(&columns)
            .map(|(&j, phi)| Pair {
                lambda: values[j],
                phi,
                phi_m_norm: phi_m_norm[j],
            })
            .collect();
        let b = compensated::bounds(
            mass,
            stiffness,
            &self.pattern,
            self.mass_llt.as_ref()?,
            &pencil,
            sigma,
            &pairs,
        );
        let mut out: Vec<(usize, f64)> = now
            .iter()
            .zip(b)
            .map(|(&j, b)| (j, normwise[j].min(b)))
            .collect();
        out.extend(later.iter().map(|&j| (j, normwise[j])));
        if self.refinement == Refinement::InverseIteration {
            self.inverse_iteration(values, &columns, &pencil, sigma, &mut out);
        }
        Some(out)
    }

    /// Step 3 on the first [`INVERSE_ITERATION_LIMIT`] (in all) of the
    /// compensated modes still above the limit.
    fn inverse_iteration(
        &mut self,
        values: &[f64],
        columns: &[Vec<f64>],
        pencil: &Factor,
        sigma: f64,
        out: &mut [(usize, f64)],
    ) {
        let left = INVERSE_ITERATION_LIMIT - self.work.inverse_iterations;
        let todo: Vec<usize> = (0..columns.len())
            .filter(|&t| !(out[t].1 <= RELATIVE_ACCURACY_LIMIT))
            .take(left)
            .collect();
        self.work.inverse_iterations += todo.len();
        let (mass, stiffness) = (self.mass, self.stiffness);
        let refined: Vec<(usize, Option<Vec<f64>>)> = todo
            .par_iter()
            .map(|&t| {
                (
                    t,
                    inverse_step(mass, stiffness, values[out[t].0], &columns[t]),
                )
            })
            .collect();
        for (t, x) in refined {
            let Some(x) = x else { continue };
            let mx = mass.mul_vec(&x);
            let norm = x.iter().zip(&mx).map(|(a, b)| a * b).sum::<f64>().sqrt();
            let pair = Pair {
                lambda: values[out[t].0],
                phi: &x,
                phi_m_norm: norm,
            };
            let Some(mass_llt) = self.mass_llt.as_ref() else {
                continue;
            };
            let b = compensated::bounds(
                mass,
                stiffness,
                &self.pattern,
                mass_llt,
                pencil,
                sigma,
                std::slice::from_ref(&pair),
            );
            out[t].1 = out[t].1.min(b[0]);
        }
    }
}

/// One step of inverse iteration in the original coordinates,
/// x = (K − λ̂M)⁻¹ M φ (LU with partial pivoting); `None` if not finite.
fn inverse_step(mass: &Matrix, stiffness: &Matrix, lambda: f64, phi: &[f64]) -> Option<Vec<f64>> {
    let n = mass.dim();
    let a = crate::linalg::tiled_from_fn(n, n, |i, j| stiffness[(i, j)] - lambda * mass[(i, j)]);
    let mphi = mass.mul_vec(phi);
    let rhs = faer::Mat::from_fn(n, 1, |i, _| mphi[i]);
    let x = a.partial_piv_lu().solve(&rhs);
    let x: Vec<f64> = (0..n).map(|i| x[(i, 0)]).collect();
    x.iter().all(|v| v.is_finite()).then_some(x)
}
