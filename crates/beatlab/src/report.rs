//! Serialisable result documents, one per command, with units in field names.
//!
//! These structs are the single source of every exported number: the CLI
//! prints them as JSON, and text output and files are rendered from them.

use crate::damping::{DampedAnalysis, Damping, DampingClass};
use crate::error::Result;
use crate::lagrange::NamedPoint;
use crate::linalg::Matrix;
use crate::modal::{BeatPeriod, CharacteristicPolynomial, ModalAnalysis, Mode, SelfChecks};
use crate::model::{Model, Parameter, System};
use serde::{Serialize, Serializer};

/// The result of `beatlab modes`.
#[derive(Debug, Clone, Serialize)]
pub struct ModesReport {
    /// Model name.
    pub model: String,
    /// Coordinate names.
    pub coordinates: Vec<String>,
    /// Parameters by name, SI values.
    #[serde(serialize_with = "parameters_as_map")]
    pub parameters: Vec<Parameter>,
    /// M (kg, kg·m²).
    pub mass_matrix: Matrix,
    /// K (N/m, N·m/rad).
    pub stiffness_matrix: Matrix,
    /// A, B, C and roots for n = 2, else null.
    pub characteristic_polynomial: Option<CharacteristicPolynomial>,
    /// Modes, ascending.
    pub modes: Vec<Mode>,
    /// T_b of modes 1 and 2, s; null when degenerate or n = 1.
    pub beat_period_s: Option<f64>,
    /// Whether ω1 = ω2.
    pub degenerate: bool,
    /// Beats of every adjacent pair.
    pub beat_periods: Vec<BeatPeriod>,
    /// Self-checks.
    pub checks: SelfChecks,
    /// `none`, `classical` or `non-classical`.
    pub damping: DampingClass,
    /// The damped modes (absent for an undamped model).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damped: Option<DampedAnalysis>,
    /// The equilibrium q* a model written as energies is linearised about
    /// (absent for a model of elements and matrices alone, linear about q = 0).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub equilibrium: Option<NamedPoint>,
}

impl ModesReport {
    /// Assembles, analyses and reports `model`.
    ///
    /// # Errors
    /// Any assembly, validation or self-check error.
    pub fn new(model: &Model) -> Result<Self> {
        let system = model.assemble()?;
        let modal = ModalAnalysis::new(&system)?;
        Self::from_parts(model, system, modal)
    }

    /// From an already assembled and analysed model (its damping is
    /// analysed here). For a damped model `beat_period_s` is that of the
    /// damped frequencies.
    ///
    /// # Errors
    /// The errors of [`Damping::new`] and [`DampedAnalysis::new`].
    pub fn from_parts(model: &Model, system: System, modal: ModalAnalysis) -> Result<Self> {
        let damped = if model.is_damped() {
            let damping = Damping::new(model, &system, &modal)?;
            Some(DampedAnalysis::new(&system, &modal, &damping)?)
        } else {
            None
        };
        // The assembly of `system` found this equilibrium already, with the
        // same parameters; it cannot fail now.
        let equilibrium = model
            .equilibrium()
            .ok()
            .flatten()
            .map(|q| NamedPoint::new(&system.coordinates, &q));
        let undamped_beat = modal.beat_period_s();
        Ok(Self {
            damping: damped.as_ref().map_or(DampingClass::None, |d| d.class),
            beat_period_s: match &damped {
                Some(d) if d.class != DampingClass::None => d.beat_period_s,
                _ => undamped_beat,
            },
            damped,
            equilibrium,
            model: model.name().to_string(),
            coordinates: system.coordinates,
            parameters: model.parameters().to_vec(),
            mass_matrix: system.mass_matrix,
            stiffness_matrix: system.stiffness_matrix,
            characteristic_polynomial: modal.characteristic_polynomial,
            degenerate: modal.degenerate(),
            modes: modal.modes,
            beat_periods: modal.beats,
            checks: modal.checks,
        })
    }
}

/// Whether a result carries the mode shape vectors.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shapes {
    /// Every shape (the default).
    Include,
    /// No shape vectors (`--no-shapes`): the JSON of a mode then has no
    /// `shape_unit`, `shape_mass_normalized` or `amplitude_ratios`.
    Omit,
}

impl ModesReport {
    /// Keeps the lowest `count` modes (all of them when `None` or ≥ n) and
    /// the beat periods among them; with [`Shapes::Omit`] drops their shape
    /// vectors. The self-checks are those of the whole analysis, which
    /// every mode passed.
    pub fn select(mut self, count: Option<usize>, shapes: Shapes) -> Self {
        if let Some(c) = count {
            self.modes.truncate(c);
            self.beat_periods.retain(|b| b.modes[1] <= c);
        }
        if shapes == Shapes::Omit {
            for m in &mut self.modes {
                m.shape_unit = Vec::new();
                m.shape_mass_normalized = Vec::new();
                m.amplitude_ratios = Vec::new();
            }
        }
        self
    }
}

/// Serialises parameters as an ordered `{name: value_si}` map.
pub fn parameters_as_map<S: Serializer>(
    p: &[Parameter],
    s: S,
) -> std::result::Result<S::Ok, S::Error> {
    s.collect_map(p.iter().map(|p| (&p.name, p.value_si)))
}
