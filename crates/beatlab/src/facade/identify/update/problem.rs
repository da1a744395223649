//! The identified modes as a [`Problem`] of the tune solver
//! ([`crate::design::targets`]): rows e(u) in the log-parameters u = ln p
//! with their exact Jacobian, for each paired mode (model i, identified j).
//!
//! ```text
//! frequency row   e = f_i(u)/f̂_j − 1,   W = f̂_j/σ_j      (W e = (f_i − f̂_j)/σ_j)
//!                 ∂e/∂u_k = p_k ∂f_i/∂p_k / f̂_j           (Study::sensitivities)
//! shape rows      r = ψ̂ − s φ,  s = φᵀψ̂/(φᵀφ),  ψ̂ = ψ/‖ψ‖   (Re and Im of each mapped component)
//!                 ‖r‖² = 1 − MAC(φ, ψ),  W = 1/σ_shape
//!                 ∂r/∂u_k = −(δφ s + φ δs),  δs = (δφᵀψ̂ − 2s φᵀδφ)/(φᵀφ),  δφ = p_k ∂φ/∂p_k
//! ```
//!
//! φ is the model's mass-normalised undamped shape on the mapped
//! coordinates and ∂φ/∂p its exact derivative by Nelson's method
//! ([`Study::shape_sensitivities`]); within a cluster of the model's
//! eigenvalues the shapes have no derivative and their rows' Jacobian is
//! taken as 0. The shape rows are the residual of the best fit of ψ̂ by φ
//! (its modal scale factor s): their squared norm is 1 − MAC exactly, and,
//! unlike 1 − MAC, they have a nonzero Jacobian where MAC = 1, so they
//! inform the confidence intervals.
//!
//! # Errors
//! The model's errors at the point, which the solver takes as a rejected step.

use crate::design::targets::{Problem, RowKind, Rows};
use crate::error::Result;
use crate::facade::{ModelProblem, SensitivityOptions, SolverChoice, Study};
use crate::linalg::Complex64;

/// One paired mode as the rows see it.
#[derive(Debug, Clone)]
pub(super) struct Observed {
    /// The model's mode, 0-based.
    pub model: usize,
    /// The identified mode, 0-based.
    pub identified: usize,
    /// f̂, Hz.
    pub frequency_hz: f64,
    /// σ(f̂), Hz.
    pub sigma_hz: f64,
    /// ψ̂ on the mapped channels, unit norm.
    pub shape: Vec<Complex64>,
}

/// The update problem (module doc).
#[derive(Debug, Clone)]
pub(super) struct UpdateProblem {
    /// The varied parameters, bounds and the model at u.
    pub base: ModelProblem,
    /// The paired modes.
    pub observed: Vec<Observed>,
    /// The mapped coordinates, in the channels' order.
    pub coordinates: Vec<usize>,
    /// σ of a shape row; `None`: no shape rows.
    pub shape_sigma: Option<f64>,
}

impl UpdateProblem {
    fn options(&self) -> SensitivityOptions {
        SensitivityOptions {
            parameters: self.base.varied().iter().map(|v| v.name.clone()).collect(),
            count: None,
            solver: SolverChoice::Dense,
        }
    }
}

impl Problem for UpdateProblem {
    fn unknowns(&self) -> usize {
        self.base.varied().len()
    }

    fn rows(&self, u: &[f64]) -> Result<Rows> {
        let study = Study::new(self.base.model_at(u)?);
        let o = self.options();
        let s = study.sensitivities(&o)?;
        let n = self.unknowns();
        let mut out = Rows::default();
        let mut push = |target: usize, value: f64, grad: Vec<f64>, weight: f64| {
            out.values.push(value);
            out.jacobian.push(grad);
            out.weights.push(weight);
            out.kinds.push(RowKind::Equation);
            out.target.push(target);
        };
        for (k, ob) in self.observed.iter().enumerate() {
            let f = s.modes[ob.model].frequency_hz;
            let grad = s
                .parameters
                .iter()
                .map(|p| {
                    p.value_si * p.modes[ob.model].frequency_hz_per_si.unwrap_or(0.0)
                        / ob.frequency_hz
                })
                .collect();
            push(
                k,
                f / ob.frequency_hz - 1.0,
                grad,
                ob.frequency_hz / ob.sigma_hz,
            );
        }
        let Some(sigma) = self.shape_sigma else {
            return Ok(out);
        };
        let sh = study.shape_sensitivities(&o)?;
        for (k, ob) in self.observed.iter().enumerate() {
            let phi: Vec<f64> = self
                .coordinates
                .iter()
                .map(|&c| sh.shapes[ob.model][c])
                .collect();
            let dphi: Vec<Vec<f64>> = sh
                .parameters
                .iter()
                .zip(&s.parameters)
                .map(|((_, per_mode), p)| match &per_mode[ob.model] {
                    Some(d) => self
                        .coordinates
                        .iter()
                        .map(|&c| p.value_si * d[c])
                        .collect(),
                    None => vec![0.0; phi.len()],
                })
                .collect();
            let pp: f64 = phi.iter().map(|a| a * a).sum();
            let scale: Complex64 = phi
                .iter()
                .zip(&ob.shape)
                .map(|(a, b)| b * *a)
                .sum::<Complex64>()
                / pp;
            let ds: Vec<Complex64> = dphi
                .iter()
                .map(|d| {
                    let cross: Complex64 = d.iter().zip(&ob.shape).map(|(a, b)| b * *a).sum();
                    let pd: f64 = phi.iter().zip(d).map(|(a, b)| a * b).sum();
                    (cross - scale * (2.0 * pd)) / pp
                })
                .collect();
            for c in 0..phi.len() {
                let r = ob.shape[c] - scale * phi[c];
                let dr: Vec<Complex64> = (0..n)
                    .map(|j| -(scale * dphi[j][c] + ds[j] * phi[c]))
                    .collect();
                let target = self.observed.len() + k;
                push(target, r.re, dr.iter().map(|z| z.re).collect(), 1.0 / sigma);
                push(target, r.im, dr.iter().map(|z| z.im).collect(), 1.0 / sigma);
            }
        }
        Ok(out)
    }
}
