//! The fast evaluation of [`super::ModelProblem`]'s rows for the models
//! whose matrix derivatives are constant: an undamped model without inputs
//! or energies, K and M linear in each varied parameter with fixed maps
//! (`design::sensitivity::constant_terms`: every spring or inertia a
//! varied parameter enters has it as its value), frequency targets only
//! (beat period, frequency, ratio, separation, avoid). Per point u:
//!
//! ```text
//! p = p⁰ with p_j = exp(u_j)                    (the parameter values alone: no model copy)
//! M, K = the model's walk at p,  K φ = λ M φ    (System::new, `unchecked_modes`)
//! ∂f_i/∂u_j = p_j · (φ_iᵀ K′_j φ_i − λ_i φ_iᵀ M′_j φ_i)/(2ω_i)/(2π)   (Hz; 0 for a rigid-body mode)
//! ```
//!
//! The modes' self-checks (a quarter of an evaluation) are not run at
//! these points: they are the solver's trial points, whose numbers are
//! never printed — every reported point is solved again by a checked,
//! independent `modes` run (`tune.rs`, `verified_point`) and refused if it
//! fails. The mass condition and the sign of the eigenvalues are still
//! refused at every point, and a point with an eigenvalue within τ₀ of zero
//! (a rigid-body mode is the checks' to decide) is solved checked. A point
//! the checks would refuse (a mode whose relative accuracy is not
//! certified) is not refused here: the solver may step there, and if it
//! ends there the reported point's checked run refuses it.
//!
//! K′_j = ∂K/∂p_j, M′_j = ∂M/∂p_j are formed once (they do not depend on
//! p), and ∂λ_i/∂p_j is computed only for the modes the targets read
//! (their sensitivity clusters whole, `eigenvalue_derivatives_of`); the
//! gradients of the other modes are left 0 and no row reads them. Every
//! operation is the general path's ([`crate::facade::Study::sensitivities`]
//! on a copy of the model), in the same order, so wherever the checks pass
//! the rows are the same bits — the tests compare the two paths point by
//! point. Where the general path would
//! report a different error text (an unstable model's explanation), the
//! caller re-evaluates a failed point by the general path.
//!
//! # Errors
//! [`FastPoint::point`]: a non-finite parameter, the walk's checks,
//! [`System::new`]'s and [`ModalAnalysis::new`]'s.

use crate::design::sensitivity::{constant_terms, eigenvalue_derivatives_of, Terms};
use crate::design::targets::{is_response, ModalPoint, Target, TargetKind, Vary};
use crate::error::{ModelError, NumericError, Result};
use crate::linalg::Matrix;
use crate::modal::{eigen, make_modes, ModalAnalysis, Mode};
use crate::model::{Model, System, MAX_DENSE_DOF};
use crate::rules::{check_mass_condition, zero_eigenvalue_tolerance};
use std::f64::consts::PI;

/// The constant derivatives and the modes the targets read.
#[derive(Debug, Clone)]
pub(super) struct FastPoint {
    /// p⁰, every parameter of the model.
    base: Vec<f64>,
    /// ∂M/∂p_j, ∂K/∂p_j of each varied parameter.
    terms: Vec<Terms>,
    /// Per mode (by position): whether a target reads its gradient.
    needed: Vec<bool>,
}

impl FastPoint {
    /// The fast path of `model` with `varied` and `targets`, `None` where it
    /// does not apply (module doc) — then the general path runs.
    pub(super) fn new(model: &Model, varied: &[Vary], targets: &[Target]) -> Option<Self> {
        let n = model.dof();
        if model.is_damped()
            || !model.inputs().is_empty()
            || model.energies().is_some()
            || n > MAX_DENSE_DOF
            || targets.iter().any(|t| is_response(&t.kind))
        {
            return None;
        }
        let base = model.parameter_values();
        let terms = varied
            .iter()
            .map(|v| constant_terms(model, v.index, &base).ok().flatten())
            .collect::<Option<Vec<Terms>>>()?;
        let mut needed = vec![false; n];
        for t in targets {
            match t.kind {
                TargetKind::Frequency { mode } => needed[mode - 1] = true,
                TargetKind::BeatPeriod { upper, lower } | TargetKind::Ratio { upper, lower } => {
                    needed[upper - 1] = true;
                    needed[lower - 1] = true;
                }
                _ => needed.fill(true),
            }
        }
        Some(Self {
            base,
            terms,
            needed,
        })
    }

    /// f_i and ∂f_i/∂u_j at `u` (module doc).
    ///
    /// # Errors
    /// As the module doc.
    pub(super) fn point(&self, model: &Model, varied: &[Vary], u: &[f64]) -> Result<ModalPoint> {
        let mut params = self.base.clone();
        for (v, &x) in varied.iter().zip(u) {
            let value = x.exp();
            if !value.is_finite() {
                return Err(ModelError::NonFinite {
                    field: format!("parameter {}", v.name),
                    value,
                }
                .into());
            }
            params[v.index] = value;
        }
        let (m, k) = model.assemble_with(&params)?;
        let system = System::new(model.coordinates().to_vec(), m, k)?;
        let (mass, stiffness) = (&system.mass_matrix, &system.stiffness_matrix);
        let modes = match unchecked_modes(mass, stiffness)? {
            Some(modes) => modes,
            None => ModalAnalysis::new(&system)?.modes,
        };
        let eigenvalues: Vec<f64> = modes.iter().map(|m| m.eigenvalue).collect();
        let shapes: Vec<&[f64]> = modes
            .iter()
            .map(|m| m.shape_mass_normalized.as_slice())
            .collect();
        let numbers: Vec<usize> = modes.iter().map(|m| m.index).collect();
        let mut gradients = vec![vec![0.0; varied.len()]; eigenvalues.len()];
        for (j, (v, t)) in varied.iter().zip(&self.terms).enumerate() {
            let value = params[v.index];
            let d = eigenvalue_derivatives_of(&eigenvalues, &shapes, &numbers, t, &self.needed);
            for ((g, m), d) in gradients.iter_mut().zip(&modes).zip(d) {
                let w = m.omega_rad_s;
                if let Some(d) = d.filter(|_| !m.rigid_body && w > 0.0) {
                    let dw = d.derivative / (2.0 * w);
                    g[j] = value * (dw / (2.0 * PI));
                }
            }
        }
        Ok(ModalPoint {
            frequencies_hz: modes.iter().map(|m| m.frequency_hz).collect(),
            gradients,
        })
    }
}

/// The modes of [`ModalAnalysis::from_matrices`] without the self-checks
/// (module doc): the mass condition and a negative eigenvalue are refused
/// as there, and the modes are the checked ones bit for bit wherever the
/// checks pass. `None` when an eigenvalue is within τ₀ of zero (whether it
/// is a rigid-body mode is the checks' to decide).
///
/// # Errors
/// [`NumericError::IllConditioned`], [`NumericError::NegativeEigenvalue`],
/// [`NumericError::MassNotPositiveDefinite`], [`NumericError::Eigensolver`].
fn unchecked_modes(mass: &Matrix, stiffness: &Matrix) -> Result<Option<Vec<Mode>>> {
    let eig = eigen::solve(mass, stiffness)?;
    check_mass_condition(eig.mass_min_eigenvalue, eig.mass_max_eigenvalue)?;
    if let Some(scaled) = eig.scaled_mass_condition {
        check_mass_condition(1.0, scaled)?;
    }
    let n = mass.dim();
    let zero_tol = zero_eigenvalue_tolerance(n, stiffness.norm_fro(), eig.mass_min_eigenvalue);
    if let Some(i) = eig.values.iter().position(|&l| l < -zero_tol) {
        return Err(NumericError::NegativeEigenvalue {
            index: i + 1,
            eigenvalue: eig.values[i],
            tolerance: zero_tol,
        }
        .into());
    }
    if eig.values.iter().any(|l| l.abs() <= zero_tol) {
        return Ok(None);
    }
    Ok(Some(make_modes(&eig, &vec![false; n])))
}
