//! Damped map cells: ζ₁, ζ₂ and the damped beat period at one (x, y).
//!
//! The map engine's kernels solve the undamped pencil K φ = λ M φ only, so a
//! damped quantity takes, at every cell, the path `modes` takes on the model
//! set there: M and K assembled, the undamped modal analysis with its
//! self-checks, C assembled ([`Damping::at`]: dampers, matrix, Rayleigh,
//! modal, dissipation) and the damped modes ([`DampedAnalysis`], classical
//! closed form or the 2n state space, with its backward-error check). The
//! value is then
//!
//! ```text
//! zeta1, zeta2          ζᵢ of numbered damped mode i (DampedAnalysis::numbered)
//! damped-beat-period    2π/|ω_d2 − ω_d1| of the two lowest oscillatory modes, s
//!                       (+∞ when they coincide or fewer than two oscillate)
//! ```
//!
//! A ζᵢ that does not exist at a cell (a rigid-body mode, or a non-classical
//! pair split into real poles so that fewer than i modes oscillate) is an
//! error naming the cell, never a made-up number. The cost is that of
//! `modes` per cell (tens of µs for n = 2), not the kernels' nanoseconds.
//!
//! # Errors
//! Those of the assembly, the modal and damped analyses, and
//! [`StudyError::NoDampingRatio`].

use crate::damping::{DampedAnalysis, Damping};
use crate::error::{Result, StudyError};
use crate::modal::ModalAnalysis;
use crate::model::{Model, System};
use crate::study::cell::Quantity;

/// The value of the damped `quantity` of `model` at the parameter values
/// `params` (SI).
pub(crate) fn damped_value(model: &Model, params: &[f64], quantity: Quantity) -> Result<f64> {
    let (m, k) = model.assemble_with(params)?;
    let system = System::new(model.coordinates().to_vec(), m, k)?;
    let modal = ModalAnalysis::new(&system)?;
    let damping = Damping::at(model, params, &system, &modal)?;
    let d = DampedAnalysis::new(&system, &modal, &damping)?;
    let zeta = |i: usize| -> Result<f64> {
        match d.numbered().nth(i - 1) {
            Some(m) => m.damping_ratio.ok_or_else(|| {
                StudyError::NoDampingRatio {
                    mode: i,
                    why: "it is a rigid-body mode",
                }
                .into()
            }),
            None => Err(StudyError::NoDampingRatio {
                mode: i,
                why: "its pair of poles has split into real poles (overdamped)",
            }
            .into()),
        }
    };
    match quantity {
        Quantity::Zeta1 => zeta(1),
        Quantity::Zeta2 => zeta(2),
        _ => Ok(d.beat_period_s.unwrap_or(f64::INFINITY)),
    }
}
