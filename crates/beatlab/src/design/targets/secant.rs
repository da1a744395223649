//! The second-order term that Gauss–Newton drops, for targets that cannot
//! be met (large residuals), by the structured secant update of Dennis, Gay
//! and Welsch (NL2SOL, ACM TOMS 7, 1981; Dennis & Schnabel §10.3).
//!
//! ```text
//! cost       c(u) = ½ Σ_r (W_r e_r)²
//! Hessian    ∇²c = JᵀW²J + S,   S = Σ_r W_r² e_r ∇²e_r
//! after an accepted step s, u → u₊ (J, e at u; J₊, e₊ at u₊):
//!   y#  = (J₊ − J)ᵀ W² e₊                 the change S must explain: S₊ s = y#
//!   y   = g₊ − g = J₊ᵀW²e₊ − JᵀW²e         the change of the whole gradient
//!   τ   = min(1, |sᵀy#| / |sᵀS s|)         sizing: S ← τ S first (S ≠ 0)
//!   w   = y# − S s
//!   S₊  = S + (w yᵀ + y wᵀ)/(yᵀs) − (wᵀs) y yᵀ/(yᵀs)²
//!   no update where yᵀs ≤ 0 (no positive curvature seen along s)
//! model      the next step's Hessian is JᵀW²J + S (augmented) when that
//!            model predicted the last accepted step's reduction more
//!            closely than Gauss–Newton's JᵀW²J, else JᵀW²J (NL2SOL's rule);
//!            the first step is Gauss–Newton (S = 0)
//! ```
//!
//! Where the targets are met (e → 0) S → 0 and Gauss–Newton is already
//! quadratically convergent; where they cannot be (a T_b above what the
//! box allows, a compromise between conflicting targets) S is of the
//! size of JᵀW²J or larger — at a maximum of T_b, J → 0 and S is all the
//! curvature there is — and without it the iteration converges linearly
//! (the paper's c3 for an unreachable T_b: 38 evaluations a start, 32 with
//! only the rounding stop of `lm.rs`, 21 with S; bench/README.md, "Tune
//! where the targets cannot be met"). The update keeps S symmetric and
//! meets the secant condition S₊ s = y# to rounding
//! (`crates/beatlab-tests/tests/design_secant.rs`).
//!
//! # Panics
//! Never: the vectors have the unknowns' length n by construction
//! (`lm.rs`), and a step with yᵀs ≤ 0 or sᵀS s = 0 skips the division.

use super::dense::dot;
use super::residual::Rows;

/// Which curvature the next step uses (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    /// A = JᵀW²J.
    GaussNewton,
    /// A + S.
    Augmented,
}

/// The secant estimate S of the dropped term and the model in use.
#[derive(Debug, Clone, PartialEq)]
pub struct Secant {
    /// S, n × n, symmetric.
    pub s: Vec<Vec<f64>>,
    /// The model of the next step.
    pub model: Model,
}

impl Secant {
    /// S = 0, Gauss–Newton first.
    pub fn new(n: usize) -> Self {
        Self {
            s: vec![vec![0.0; n]; n],
            model: Model::GaussNewton,
        }
    }

    /// The Hessian of the model in use: `a` (= JᵀW²J), plus S when augmented.
    pub fn hessian(&self, a: &[Vec<f64>]) -> Vec<Vec<f64>> {
        match self.model {
            Model::GaussNewton => a.to_vec(),
            Model::Augmented => a
                .iter()
                .zip(&self.s)
                .map(|(ra, rs)| ra.iter().zip(rs).map(|(x, y)| x + y).collect())
                .collect(),
        }
    }

    /// ½ sᵀ S s, what the augmented model's prediction subtracts from
    /// Gauss–Newton's.
    pub fn half_curvature(&self, step: &[f64]) -> f64 {
        0.5 * dot(step, &mat_vec(&self.s, step))
    }

    /// After the accepted `step` from `old` to `new` rows: the model for
    /// the next step by the predictions (`actual` = c − c₊, `gauss_newton`
    /// = −gᵀs − ½ sᵀA s), then S updated (module doc).
    pub fn update(&mut self, step: &[f64], old: &Rows, new: &Rows, actual: f64, gauss_newton: f64) {
        let augmented = gauss_newton - self.half_curvature(step);
        self.model = if (actual - augmented).abs() < (actual - gauss_newton).abs() {
            Model::Augmented
        } else {
            Model::GaussNewton
        };
        let n = step.len();
        let (mut y_sharp, mut y) = (vec![0.0; n], vec![0.0; n]);
        for r in 0..new.values.len() {
            let w2 = new.weights[r].powi(2);
            let (e_new, e_old) = (w2 * new.values[r], w2 * old.values[r]);
            for j in 0..n {
                let (jn, jo) = (new.jacobian[r][j], old.jacobian[r][j]);
                y_sharp[j] += (jn - jo) * e_new;
                y[j] += jn * e_new - jo * e_old;
            }
        }
        let ys = dot(&y, step);
        if ys <= 0.0 || !ys.is_finite() {
            return;
        }
        let sss = 2.0 * self.half_curvature(step);
        if sss != 0.0 {
            let tau = (dot(step, &y_sharp).abs() / sss.abs()).min(1.0);
            for v in self.s.iter_mut().flatten() {
                *v *= tau;
            }
        }
        let ss = mat_vec(&self.s, step);
        let w: Vec<f64> = y_sharp.iter().zip(&ss).map(|(a, b)| a - b).collect();
        let ws = dot(&w, step);
        for i in 0..n {
            for j in 0..n {
                self.s[i][j] += (w[i] * y[j] + y[i] * w[j]) / ys - ws * y[i] * y[j] / (ys * ys);
            }
        }
    }
}

/// S x.
fn mat_vec(s: &[Vec<f64>], x: &[f64]) -> Vec<f64> {
    s.iter().map(|row| dot(row, x)).collect()
}
