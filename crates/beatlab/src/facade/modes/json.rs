//! The JSON of a [`ModalResult`] (`modes --json`), one layout per solver:
//!
//! ```text
//! dense:  [path: "dense", path_reason,]  model, coordinates, parameters {name: SI},
//!         mass_matrix, stiffness_matrix, characteristic_polynomial, modes, beat_period_s,
//!         degenerate, beat_periods, checks, damping, [damped,] [equilibrium]
//! sparse: model, degrees_of_freedom, path: "sparse-shift-invert-lanczos", shift_rad2_s2,
//!         mass_nnz, stiffness_nnz, factor_nnz, iterations, restarts,
//!         reorthogonalized_steps, modes, beat_period_s, degenerate, checks
//! ```
//!
//! `path`/`path_reason` lead the dense layout only when the rule chose the
//! dense solver over a requested sparse one. A dense mode is
//! [`Mode`]'s fields; a sparse mode is `index, eigenvalue, omega_rad_s,
//! frequency_hz, period_s, rigid_body, relative_accuracy_bound,
//! [shape_mass_normalized]` ([`SparseModes`], also the modes of a sparse
//! sweep point).

use super::{DenseReason, ModalResult, ModalSolution, Mode, SPARSE_PATH};
use crate::model::{parameters_as_map, Parameter};
use serde::ser::SerializeSeq;
use serde::{Serialize, Serializer};

/// The dense layout.
#[derive(Serialize)]
struct Dense<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    path: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    path_reason: Option<DenseReason>,
    model: &'a str,
    coordinates: &'a [String],
    #[serde(serialize_with = "parameters_as_map")]
    parameters: &'a [Parameter],
    mass_matrix: &'a crate::linalg::Matrix,
    stiffness_matrix: &'a crate::linalg::Matrix,
    characteristic_polynomial: &'a Option<crate::modal::CharacteristicPolynomial>,
    modes: &'a [Mode],
    beat_period_s: Option<f64>,
    degenerate: bool,
    beat_periods: &'a [crate::modal::BeatPeriod],
    checks: &'a crate::modal::SelfChecks,
    damping: crate::damping::DampingClass,
    #[serde(skip_serializing_if = "Option::is_none")]
    damped: &'a Option<crate::damping::DampedAnalysis>,
    #[serde(skip_serializing_if = "Option::is_none")]
    equilibrium: &'a Option<crate::lagrange::NamedPoint>,
}

/// The sparse layout.
#[derive(Serialize)]
struct Sparse<'a> {
    model: &'a str,
    degrees_of_freedom: usize,
    path: &'static str,
    shift_rad2_s2: f64,
    mass_nnz: usize,
    stiffness_nnz: usize,
    factor_nnz: usize,
    iterations: usize,
    restarts: usize,
    reorthogonalized_steps: usize,
    modes: SparseModes<'a>,
    beat_period_s: Option<f64>,
    degenerate: bool,
    checks: &'a crate::sparse::SparseChecks,
}

/// Modes of a sparse solve in their layout, `bounds[i]` the certified
/// relative bound of mode i.
pub(crate) struct SparseModes<'a>(pub &'a [Mode], pub &'a [Option<f64>]);

/// One mode of [`SparseModes`].
#[derive(Serialize)]
struct SparseMode<'a> {
    index: usize,
    eigenvalue: f64,
    omega_rad_s: f64,
    frequency_hz: f64,
    period_s: Option<f64>,
    rigid_body: bool,
    relative_accuracy_bound: Option<f64>,
    #[serde(skip_serializing_if = "<[f64]>::is_empty")]
    shape_mass_normalized: &'a [f64],
}

impl Serialize for SparseModes<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for (i, m) in self.0.iter().enumerate() {
            seq.serialize_element(&SparseMode {
                index: m.index,
                eigenvalue: m.eigenvalue,
                omega_rad_s: m.omega_rad_s,
                frequency_hz: m.frequency_hz,
                period_s: m.period_s,
                rigid_body: m.rigid_body,
                relative_accuracy_bound: self.1.get(i).copied().flatten(),
                shape_mass_normalized: &m.shape_mass_normalized,
            })?;
        }
        seq.end()
    }
}

impl Serialize for ModalResult {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match &self.solution {
            ModalSolution::Dense(d) => Dense {
                path: d.chosen.map(|_| "dense"),
                path_reason: d.chosen,
                model: &self.model,
                coordinates: &self.coordinates,
                parameters: &self.parameters,
                mass_matrix: &d.mass_matrix,
                stiffness_matrix: &d.stiffness_matrix,
                characteristic_polynomial: &d.characteristic_polynomial,
                modes: &self.modes,
                beat_period_s: self.beat_period_s,
                degenerate: self.degenerate,
                beat_periods: &d.beat_periods,
                checks: &d.checks,
                damping: d.damping,
                damped: &d.damped,
                equilibrium: &d.equilibrium,
            }
            .serialize(s),
            ModalSolution::Sparse(p) => Sparse {
                model: &self.model,
                degrees_of_freedom: self.degrees_of_freedom(),
                path: SPARSE_PATH,
                shift_rad2_s2: p.shift_rad2_s2,
                mass_nnz: p.mass_nnz,
                stiffness_nnz: p.stiffness_nnz,
                factor_nnz: p.factor_nnz,
                iterations: p.iterations,
                restarts: p.restarts,
                reorthogonalized_steps: p.reorthogonalized_steps,
                modes: SparseModes(&self.modes, &p.checks.relative_bounds),
                beat_period_s: self.beat_period_s,
                degenerate: self.degenerate,
                checks: &p.checks,
            }
            .serialize(s),
        }
    }
}
