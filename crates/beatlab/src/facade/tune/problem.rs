//! The targets of a model as a [`Problem`] of [`crate::design::targets`]
//! (here, in the facade, because it runs [`Study::sensitivities`]): the varied parameters set to
//! p_j = exp(u_j), the natural modes solved by the facade's dense path, and
//! the rows of `residual.rs` with the exact Jacobian
//!
//! ```text
//! ∂f_i/∂u_j = p_j ∂f_i/∂p_j,    ∂f_i/∂p_j = φ_iᵀ(∂K/∂p_j − λ_i ∂M/∂p_j)φ_i / (8π² f_i)
//! ```
//!
//! from [`Study::sensitivities`] ([`crate::design::sensitivity`]: φ_i
//! mass-normalised, λ_i = (2π f_i)², a cluster's directional derivative),
//! one dense modal solve per point; the frf-peak and transfer targets add
//! their [`Response`] (`responses.rs`).
//!
//! # Errors
//! [`ModelProblem::new`]: a target naming a mode the model does not have
//! ([`check_modes`]) or a coordinate it does not have ([`resolve`]); an
//! frf-peak on an undamped model, or on one whose ∂C/∂p is not formed
//! (modal damping) for a varied parameter. [`Problem::rows`]: the model's
//! errors at the point (assembly, validation, self-checks), which the
//! solver takes as a rejected step.

use super::point::FastPoint;
use super::responses::{responses, Want};
use crate::design::targets::{
    check_modes, resolve, rows_with, Bounds, ModalPoint, Problem, Response, Rows, Target,
    TargetKind, Vary,
};
use crate::error::{ModelError, OptionError, Result};
use crate::facade::{
    matrix_derivatives, DampingClass, DampingDerivative, ModesOptions, SensitivityOptions,
    SensitivityResult, SolverChoice, Study,
};
use crate::model::Model;

/// A model's targets in the log-parameters of its varied parameters.
#[derive(Debug, Clone)]
pub struct ModelProblem {
    model: Model,
    varied: Vec<Vary>,
    targets: Vec<Target>,
    /// The fast rows (`point.rs`), where they apply.
    fast: Option<FastPoint>,
}

impl ModelProblem {
    /// The targets of `model` with `varied` as the unknowns.
    ///
    /// # Errors
    /// As the module doc.
    pub fn new(model: Model, varied: Vec<Vary>, mut targets: Vec<Target>) -> Result<Self> {
        check_modes(&targets, model.dof())?;
        resolve(&mut targets, &model)?;
        if let Some(t) = targets
            .iter()
            .find(|t| matches!(t.kind, TargetKind::FrfPeak { .. }))
        {
            check_damped(&model, &varied, t)?;
        }
        let fast = FastPoint::new(&model, &varied, &targets);
        Ok(Self {
            model,
            varied,
            targets,
            fast,
        })
    }

    /// Whether the rows are evaluated by the fast path (`point.rs`): for the
    /// tests that compare it with the general one.
    #[doc(hidden)]
    pub fn uses_fast_rows(&self) -> bool {
        self.fast.is_some()
    }

    /// The varied parameters.
    pub fn varied(&self) -> &[Vary] {
        &self.varied
    }

    /// The targets.
    pub fn targets(&self) -> &[Target] {
        &self.targets
    }

    /// The box ln LO ≤ u ≤ ln HI.
    pub fn bounds(&self) -> Bounds {
        Bounds {
            lower: self.varied.iter().map(|v| v.lower_si.ln()).collect(),
            upper: self.varied.iter().map(|v| v.upper_si.ln()).collect(),
        }
    }

    /// u⁰ = ln p⁰ of the model's own values (a value ≤ 0, outside the
    /// log domain, is taken at its lower bound).
    pub fn origin(&self) -> Vec<f64> {
        let values = self.model.parameter_values();
        self.varied
            .iter()
            .map(|v| values[v.index].max(v.lower_si).ln())
            .collect()
    }

    /// The model with p_j = exp(u_j).
    ///
    /// # Errors
    /// A non-finite value.
    pub fn model_at(&self, u: &[f64]) -> Result<Model> {
        let mut m = self.model.clone();
        for (v, &x) in self.varied.iter().zip(u) {
            m.set_parameter(&v.name, x.exp())?;
        }
        Ok(m)
    }

    /// f_i and ∂f_i/∂u_j at `u`.
    ///
    /// # Errors
    /// As [`Problem::rows`].
    pub fn modal_point(&self, u: &[f64]) -> Result<ModalPoint> {
        let study = Study::new(self.model_at(u)?);
        Ok(modal_point(&self.sensitivities(&study)?))
    }

    fn sensitivities(&self, study: &Study) -> Result<SensitivityResult> {
        study.sensitivities(&SensitivityOptions {
            parameters: self.varied.iter().map(|v| v.name.clone()).collect(),
            count: None,
            solver: SolverChoice::Dense,
        })
    }

    /// f_i, ∂f_i/∂u_j and the response targets' [`Response`] at `u`.
    ///
    /// # Errors
    /// As [`Problem::rows`].
    pub fn point(&self, u: &[f64]) -> Result<(ModalPoint, Vec<Option<Response>>)> {
        // A failed fast point is evaluated again below, for the general
        // path's error (the same numbers, an unstable model explained).
        if let Some(Ok(p)) = self
            .fast
            .as_ref()
            .map(|f| f.point(&self.model, &self.varied, u))
        {
            return Ok((p, Vec::new()));
        }
        let study = Study::new(self.model_at(u)?);
        let s = self.sensitivities(&study)?;
        let r = if self
            .targets
            .iter()
            .any(|t| crate::design::targets::is_response(&t.kind))
        {
            responses(&study, &self.targets, Want::Gradients(&self.varied, &s))?
        } else {
            Vec::new()
        };
        Ok((modal_point(&s), r))
    }
}

/// Refuses an frf-peak target where |H| has no finite peak or no exact
/// derivative (module doc).
fn check_damped(model: &Model, varied: &[Vary], t: &Target) -> Result<()> {
    let refuse = |value: String, allowed: &str| -> crate::Error {
        OptionError::invalid("targets")(
            ModelError::OutOfRange {
                field: format!("target {}", t.text),
                value,
                allowed: allowed.to_string(),
            }
            .into(),
        )
    };
    let modes = Study::new(model.clone()).modes(&ModesOptions::default())?;
    let undamped = modes
        .dense()
        .is_some_and(|d| d.damping == DampingClass::None && d.loss_factor == 0.0);
    if undamped {
        return Err(refuse(
            format!("model {} (undamped)", model.name()),
            "a damped model (dampers, Rayleigh or modal damping, a loss factor): undamped, |H| is infinite at every natural frequency",
        ));
    }
    for v in varied {
        if let DampingDerivative::Unavailable { reason } =
            matrix_derivatives(model, &v.name)?.damping_state
        {
            return Err(refuse(
                format!("varied {} ({reason})", v.name),
                "damping whose ∂C/∂p is exact (dampers, damping matrices, Rayleigh, a loss factor)",
            ));
        }
    }
    Ok(())
}

fn modal_point(s: &SensitivityResult) -> ModalPoint {
    let frequencies_hz: Vec<f64> = s.modes.iter().map(|m| m.frequency_hz).collect();
    // ∂f_i/∂u_j = p_j ∂f_i/∂p_j; a rigid-body mode (f = 0) has no
    // derivative and no target can name it usefully: 0.
    let gradients = (0..frequencies_hz.len())
        .map(|i| {
            s.parameters
                .iter()
                .map(|p| p.value_si * p.modes[i].frequency_hz_per_si.unwrap_or(0.0))
                .collect()
        })
        .collect();
    ModalPoint {
        frequencies_hz,
        gradients,
    }
}

impl Problem for ModelProblem {
    fn unknowns(&self) -> usize {
        self.varied.len()
    }

    fn rows(&self, u: &[f64]) -> Result<Rows> {
        let (point, responses) = self.point(u)?;
        Ok(rows_with(&self.targets, &point, &responses))
    }
}
