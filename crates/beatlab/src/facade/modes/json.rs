//! The JSON of a [`ModalResult`] (`modes --json`), one layout per solver:
//!
//! ```text
//! dense:  [path: "dense", path_reason,]  model, coordinates, parameters {name: SI},
//!         mass_matrix, stiffness_matrix | matrices, characteristic_polynomial, modes,
//!         beat_period_s, degenerate, beat_periods, checks, damping, [damped,] [equilibrium]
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
//!
//! With [`ModesJson::units`] rpm or cpm, every mode (dense or sparse) also
//! has `frequency_rpm` (or `frequency_cpm`) = 60·`frequency_hz`, after its
//! other fields ([`FrequencyUnit::convert`]); Hz and rad/s are there already
//! (`frequency_hz`, `omega_rad_s`), so they add nothing.
//!
//! Where M and K go is the [`Matrices`] of a [`ModesJson`]: the rows of
//! `mass_matrix` and `stiffness_matrix` (what [`ModalResult`]'s own
//! `Serialize` writes, whatever n); by size, the rows for a small model
//! (n ≤ [`SMALL_MODEL_MAX_DOF`]) and above it, in their place, `matrices:
//! {omitted}` saying why and how to have them; or `matrices: {mass_matrix,
//! stiffness_matrix}` naming the `.npy` files the caller wrote them to.
//! Everything else is the same, and is written as it is serialised (no
//! intermediate JSON value: `serde_json::to_writer` streams it).

use super::{DenseReason, ModalResult, ModalSolution, Mode, SPARSE_PATH};
use crate::model::{parameters_as_map, Parameter};
use crate::units::{AngleCount, FrequencyUnit};
use serde::ser::{SerializeMap, SerializeSeq};
use serde::{Serialize, Serializer};
use std::path::Path;

/// The most coordinates of a *small* model, whose outputs hold every
/// number: its JSON has M and K as rows, its text report every mode. 50:
/// the paper and every shipped model (n ≤ 4) and every golden case below
/// the sparse chains are far inside it, and at n = 50 the 2n² = 5000
/// entries of M and K (≈ 0.15 MB of JSON) are still fewer than the 3n²
/// numbers of the shapes the same JSON holds; above it M and K grow to
/// most of the output (n = 3000: 18·10⁶ numbers, 200 MB) and are written
/// as `.npy` only when asked (`modes --matrices DIR`).
pub const SMALL_MODEL_MAX_DOF: usize = 50;

/// Whether a model of `n` coordinates is small ([`SMALL_MODEL_MAX_DOF`]).
pub fn is_small_model(n: usize) -> bool {
    n <= SMALL_MODEL_MAX_DOF
}

/// Where the JSON of a dense [`ModalResult`] puts M and K.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Matrices<'a> {
    /// As rows, whatever n (`mass_matrix`, `stiffness_matrix`).
    Rows,
    /// As rows for a small model ([`is_small_model`]); above it left out,
    /// with `matrices: {omitted}` saying so.
    BySize,
    /// Written by the caller to these `.npy` files (float64, n × n, C
    /// order), which `matrices: {mass_matrix, stiffness_matrix}` names.
    Files {
        /// The file of M.
        mass: &'a Path,
        /// The file of K.
        stiffness: &'a Path,
    },
}

/// A [`ModalResult`] with the choice of where its M and K go: the JSON of
/// `modes --json` (module doc).
#[derive(Debug, Clone, Copy)]
pub struct ModesJson<'a> {
    /// The result.
    pub result: &'a ModalResult,
    /// Where M and K go (ignored by a sparse solve, which has no dense M, K).
    pub matrices: Matrices<'a>,
    /// The unit of an extra frequency field per mode (module doc); `None`:
    /// none.
    pub units: Option<FrequencyUnit>,
}

/// The JSON field of a frequency in `unit` beside `frequency_hz`:
/// `frequency_<suffix>` (`frequency_rpm`), one rule for the modes and the
/// sweep's columns.
pub(crate) fn frequency_field(unit: FrequencyUnit) -> String {
    format!("frequency_{}", unit.suffix())
}

/// The extra field of a mode in `unit`: `frequency_<suffix>`, only for a
/// unit that `frequency_hz` and `omega_rad_s` do not already give.
#[derive(Clone, Copy)]
struct InUnit {
    unit: FrequencyUnit,
    frequency_hz: f64,
}

impl InUnit {
    /// The field of a mode of frequency `frequency_hz` in `unit`, if any.
    fn of(unit: Option<FrequencyUnit>, frequency_hz: f64) -> Option<Self> {
        let unit = FrequencyUnit::beside_hz_and_rad_s(unit);
        (unit != FrequencyUnit::Hz).then_some(Self { unit, frequency_hz })
    }
}

impl Serialize for InUnit {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(1))?;
        map.serialize_entry(
            &frequency_field(self.unit),
            &self.unit.convert(self.frequency_hz, AngleCount::Turns),
        )?;
        map.end()
    }
}

/// The modes of a dense solve: [`Mode`]'s fields, each with its
/// [`InUnit`] field when asked.
pub(crate) struct DenseModes<'a>(pub &'a [Mode], pub Option<FrequencyUnit>);

/// One mode of [`DenseModes`] with its extra field.
#[derive(Serialize)]
struct DenseMode<'a> {
    #[serde(flatten)]
    mode: &'a Mode,
    #[serde(flatten)]
    in_unit: Option<InUnit>,
}

impl Serialize for DenseModes<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if InUnit::of(self.1, 0.0).is_none() {
            return self.0.serialize(s);
        }
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for m in self.0 {
            seq.serialize_element(&DenseMode {
                mode: m,
                in_unit: InUnit::of(self.1, m.frequency_hz),
            })?;
        }
        seq.end()
    }
}

/// `matrices` in the JSON when M and K are not there as rows.
#[derive(Serialize)]
#[serde(untagged)]
enum MatricesField {
    Omitted {
        omitted: String,
    },
    Files {
        mass_matrix: String,
        stiffness_matrix: String,
    },
}

/// A matrix as its rows, each serialised from the matrix itself (the same
/// JSON as `Matrix`'s own, without its copy as `Vec<Vec<f64>>`).
struct Rows<'a>(&'a crate::linalg::Matrix);

impl Serialize for Rows<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let n = self.0.dim();
        let mut seq = s.serialize_seq(Some(n))?;
        for i in 0..n {
            seq.serialize_element(self.0.row(i))?;
        }
        seq.end()
    }
}

/// The dense layout.
#[derive(Serialize)]
struct Dense<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    path: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    path_reason: Option<DenseReason>,
    model: &'a str,
    coordinates: &'a [String],
    #[serde(skip_serializing_if = "Option::is_none")]
    coordinate_units: Option<Vec<&'static str>>,
    #[serde(serialize_with = "parameters_as_map")]
    parameters: &'a [Parameter],
    #[serde(skip_serializing_if = "Option::is_none")]
    mass_matrix: Option<Rows<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    stiffness_matrix: Option<Rows<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    matrices: Option<MatricesField>,
    characteristic_polynomial: &'a Option<crate::modal::CharacteristicPolynomial>,
    modes: DenseModes<'a>,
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
/// relative bound of mode i, with the [`InUnit`] field of a unit.
pub(crate) struct SparseModes<'a>(
    pub &'a [Mode],
    pub &'a [Option<f64>],
    pub Option<FrequencyUnit>,
);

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
    #[serde(flatten)]
    in_unit: Option<InUnit>,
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
                in_unit: InUnit::of(self.2, m.frequency_hz),
            })?;
        }
        seq.end()
    }
}

impl Serialize for ModalResult {
    /// The JSON with M and K as rows ([`Matrices::Rows`]).
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.json(Matrices::Rows).serialize(s)
    }
}

impl ModalResult {
    /// This result's JSON with M and K where `matrices` says.
    pub fn json<'a>(&'a self, matrices: Matrices<'a>) -> ModesJson<'a> {
        ModesJson {
            result: self,
            matrices,
            units: None,
        }
    }
}

impl Matrices<'_> {
    /// Whether M and K go in as rows for a model of `n` coordinates, else
    /// what `matrices` says instead.
    fn field(&self, n: usize) -> Option<MatricesField> {
        match self {
            Matrices::Rows => None,
            Matrices::BySize if is_small_model(n) => None,
            Matrices::BySize => Some(MatricesField::Omitted {
                omitted: format!(
                    "n = {n} > {SMALL_MODEL_MAX_DOF}: M and K are not written as JSON \
                     above {SMALL_MODEL_MAX_DOF} coordinates; --matrices DIR writes them \
                     as DIR/mass_matrix.npy and DIR/stiffness_matrix.npy"
                ),
            }),
            Matrices::Files { mass, stiffness } => Some(MatricesField::Files {
                mass_matrix: mass.display().to_string(),
                stiffness_matrix: stiffness.display().to_string(),
            }),
        }
    }
}

impl Serialize for ModesJson<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let r = self.result;
        match &r.solution {
            ModalSolution::Dense(d) => {
                let matrices = self.matrices.field(r.degrees_of_freedom());
                let rows = matrices.is_none();
                Dense {
                    path: d.chosen.map(|_| "dense"),
                    path_reason: d.chosen,
                    model: &r.model,
                    coordinates: &r.coordinates,
                    coordinate_units: r.coordinate_units(),
                    parameters: &r.parameters,
                    mass_matrix: rows.then_some(Rows(&d.mass_matrix)),
                    stiffness_matrix: rows.then_some(Rows(&d.stiffness_matrix)),
                    matrices,
                    characteristic_polynomial: &d.characteristic_polynomial,
                    modes: DenseModes(&r.modes, self.units),
                    beat_period_s: r.beat_period_s,
                    degenerate: r.degenerate,
                    beat_periods: &d.beat_periods,
                    checks: &d.checks,
                    damping: d.damping,
                    damped: &d.damped,
                    equilibrium: &d.equilibrium,
                }
                .serialize(s)
            }
            ModalSolution::Sparse(p) => Sparse {
                model: &r.model,
                degrees_of_freedom: r.degrees_of_freedom(),
                path: SPARSE_PATH,
                shift_rad2_s2: p.shift_rad2_s2,
                mass_nnz: p.mass_nnz,
                stiffness_nnz: p.stiffness_nnz,
                factor_nnz: p.factor_nnz,
                iterations: p.iterations,
                restarts: p.restarts,
                reorthogonalized_steps: p.reorthogonalized_steps,
                modes: SparseModes(&r.modes, &p.checks.relative_bounds, self.units),
                beat_period_s: r.beat_period_s,
                degenerate: r.degenerate,
                checks: &p.checks,
            }
            .serialize(s),
        }
    }
}
