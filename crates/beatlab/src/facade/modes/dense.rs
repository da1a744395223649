//! The dense solve of [`super::ModalResult`]: every mode of K φ = k² M φ
//! ([`ModalAnalysis`]), the damped modes of a damped model
//! ([`DampedAnalysis`]), and the equilibrium a model of energies is
//! linearised about. For a damped model `beat_period_s` is that of the
//! damped frequencies.
//!
//! # Errors
//! Those of [`Model::assemble`], [`ModalAnalysis::new`], [`Damping::new`]
//! and [`DampedAnalysis::new`].

use super::{DenseReason, DenseSolution, ModalResult, ModalSolution, Shapes};
use crate::damping::{DampedAnalysis, Damping, DampingClass};
use crate::error::Result;
use crate::lagrange::NamedPoint;
use crate::modal::ModalAnalysis;
use crate::model::{Model, System};

/// Every mode of `model`, the lowest `count` kept, shapes as `shapes` says;
/// `chosen`: why the dense solver ran where the sparse one was asked for.
///
/// # Errors
/// See the module documentation.
pub(super) fn modes(
    model: &Model,
    count: Option<usize>,
    shapes: Shapes,
    chosen: Option<DenseReason>,
) -> Result<ModalResult> {
    let system = model.assemble()?;
    let modal = ModalAnalysis::new(&system)?;
    let mut r = ModalResult::from_parts(model, system, modal)?.select(count, shapes);
    if let ModalSolution::Dense(d) = &mut r.solution {
        d.chosen = chosen;
    }
    Ok(r)
}

impl ModalResult {
    /// The dense result of an already assembled and analysed model (its
    /// damping is analysed here), every mode with its shapes.
    ///
    /// # Errors
    /// The errors of [`Damping::new`] and [`DampedAnalysis::new`].
    pub fn from_parts(model: &Model, system: System, modal: ModalAnalysis) -> Result<Self> {
        // The damping (C, η and the inputs' coupling) of a damped model or
        // one with inputs; the damped modes of a damped one.
        let damping = if model.is_damped() || !model.inputs().is_empty() {
            Some(Damping::new(model, &system, &modal)?)
        } else {
            None
        };
        let damped = match &damping {
            Some(d) if model.is_damped() => Some(DampedAnalysis::new(&system, &modal, d)?),
            _ => None,
        };
        let (damping_matrix, loss_factor, input_coupling) = match damping {
            Some(d) => (d.matrix, d.loss_factor, d.coupling),
            None => (None, 0.0, None),
        };
        // The assembly of `system` found this equilibrium already, with the
        // same parameters; it cannot fail now.
        let equilibrium = model
            .equilibrium()
            .ok()
            .flatten()
            .map(|q| NamedPoint::new(&system.coordinates, &q));
        let undamped_beat = modal.beat_period_s();
        let beat_period_s = match &damped {
            Some(d) if d.class != DampingClass::None => d.beat_period_s,
            _ => undamped_beat,
        };
        Ok(Self {
            model: model.name().to_string(),
            coordinates: system.coordinates,
            coordinate_kinds: model.coordinate_kinds(),
            parameters: model.parameters().to_vec(),
            beat_period_s,
            degenerate: modal.degenerate(),
            modes: modal.modes,
            solution: ModalSolution::Dense(Box::new(DenseSolution {
                chosen: None,
                damping: damped.as_ref().map_or(DampingClass::None, |d| d.class),
                damped,
                equilibrium,
                damping_matrix,
                loss_factor,
                input_coupling,
                mass_matrix: system.mass_matrix,
                stiffness_matrix: system.stiffness_matrix,
                characteristic_polynomial: modal.characteristic_polynomial,
                beat_periods: modal.beats,
                checks: modal.checks,
            })),
        })
    }
}
