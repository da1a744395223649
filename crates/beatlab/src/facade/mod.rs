//! The facade: the one way into beatlab for every front end (the CLI, the
//! Python package, the explorer) and for library users who want results,
//! not the numerical layers.
//!
//! A [`Study`] is one model — a preset, a TOML file, or a [`Model`] built in
//! code (elements, energies, dense or sparse matrices) — with its `--set`
//! overrides applied. Each analysis is one method of `Study`, taking an
//! options struct whose docs list every default and returning one result
//! type that serialises to the documented JSON:
//!
//! | method | options | result |
//! |---|---|---|
//! | [`Study::modes`] | [`ModesOptions`] | [`ModalResult`] (dense or sparse solve, one type) |
//! | [`Study::sweep`] | [`SweepOptions`] | [`SweepResult`] (dense or sparse, one type) |
//! | [`Study::frf`] | [`FrfOptions`] | [`FrfResult`] |
//! | [`Study::simulate`] | [`SimulateOptions`] | [`SimulationResult`] (free, forced, base-excited, nonlinear) |
//! | [`Study::map`] ([`Study::map_plan`]: streamed or by row blocks) | [`MapOptions`] | [`MapResult`] ([`BeatMap`]) |
//! | [`Study::sensitivities`] | [`SensitivityOptions`] | [`SensitivityResult`] (exact ∂λ, ∂ω, ∂f, ∂T_b per parameter) |
//! | [`Study::tune`] | [`TuneOptions`] | [`TuneResult`] (targets solved) |
//! | [`Study::tolerances`] | [`ToleranceOptions`] | [`ToleranceResult`] |
//! | [`identify`] (a [`Measurement`], no model) | [`IdentifyOptions`] | [`IdentifyResult`] (poles, diagram, modes) |
//!
//! The rules that compose the numerical layers live here once: which
//! eigensolver runs (dense below [`crate::model::MAX_DENSE_DOF`] coordinates
//! or for a large share of the spectrum, shift-invert Lanczos above; an
//! override forces either), and that forces and base motions apply to the
//! linear equations of motion.
//!
//! A front end reads its arguments into an options struct, calls one method
//! and renders the result; it imports this module and the result types it
//! re-exports, nothing else of the library.
//!
//! # Errors
//! Every method returns [`crate::Error`]: the model's, the numerical
//! layers' and the self-checks' errors, each naming the offending value.
//!
//! ```
//! use beatlab::facade::{ModesOptions, Study};
//! let study = Study::load("paper")?;
//! let modes = study.modes(&ModesOptions::default())?;
//! assert!((modes.modes()[0].omega_rad_s - 18.6518).abs() < 5e-5);
//! # Ok::<(), beatlab::Error>(())
//! ```

use crate::error::Result;
// What the front ends name besides the analyses' options and results:
// re-exported here so that a front end imports this module only
// (`tools/front_end_imports.py` checks it).
pub use crate::choice::Choice;
pub use crate::damping::DampingClass;
pub use crate::frf::FrfKind;
pub use crate::model::{preset, MatrixData, MatrixRole, Model, MAX_DENSE_DOF, PRESETS};
pub use crate::response::{EnergyHistory, Trajectory};
pub use crate::simulation::{beat_envelope, LineKind, Simulation};
pub use crate::spectrum::{AmplitudeSpectrum, Window};
pub use crate::study::{
    BeatMap, MapChunk, MapData, MapSummary, NpyWriter, ParamRange, Quantity, Spacing,
};
pub use crate::units::{
    parse_frequency, parse_quantity, AngleCount, Dimension, FrequencyUnit, RADIANS_PER_TURN,
};
pub use crate::{grid, interrupt, text};
use std::sync::Arc;

mod absorber;
pub(crate) mod frf;
mod identify;
pub(crate) mod map;
mod modal_form;
pub(crate) mod modes;
mod record_length;
pub(crate) mod response;
mod sensitivity;
pub(crate) mod sweep;
mod tolerance;
mod tune;

pub use absorber::*;
pub use frf::*;
pub use identify::*;
pub use map::*;
pub use modal_form::{beat_envelopes, modal_start};
pub use modes::*;
pub use record_length::{default_duration_s, MAX_DEFAULT_DURATION_S};
pub use response::*;
pub use sensitivity::*;
pub use sweep::*;
pub use tolerance::*;
pub use tune::*;

/// One model and its overrides; cheap to clone (the model is shared), `Send`
/// and `Sync`, so a front end may keep one and run analyses from any thread.
#[derive(Debug, Clone)]
pub struct Study {
    model: Arc<Model>,
}

impl Study {
    /// A study of `source`: a preset name (`paper`, `chain`, `pendulums`,
    /// `free-pair`) or the path of a model file (`.toml`).
    ///
    /// # Errors
    /// [`crate::error::ModelError`] for an unknown preset (with the closest
    /// name), an unreadable or invalid file (naming the file, field and
    /// value).
    pub fn load(source: &str) -> Result<Self> {
        Ok(Self::new(Model::load(source)?))
    }

    /// A study of a model built in code.
    pub fn new(model: Model) -> Self {
        Self {
            model: Arc::new(model),
        }
    }

    /// Applies one override `NAME=VALUE` (a quantity with an optional unit,
    /// `c1=2.5 kN/m`), in order after any earlier ones.
    ///
    /// # Errors
    /// [`crate::error::ModelError`] naming the parameter and the value: an
    /// unknown name (with the closest one), a malformed quantity or a unit of
    /// the wrong dimension.
    pub fn set(&mut self, text: &str) -> Result<()> {
        Arc::make_mut(&mut self.model).apply_override(text)
    }

    /// A copy with the override `NAME=VALUE` applied.
    ///
    /// # Errors
    /// As [`Study::set`].
    pub fn with(&self, text: &str) -> Result<Self> {
        let mut s = self.clone();
        s.set(text)?;
        Ok(s)
    }

    /// A study of a model a front end already shares (as Python does).
    pub fn from_shared(model: Arc<Model>) -> Self {
        Self { model }
    }

    /// The model, with the overrides applied.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The shared model (for a front end that keeps it, as Python does).
    pub fn shared_model(&self) -> Arc<Model> {
        self.model.clone()
    }
}
