//! [`Study::sweep`]: the modes at every value of one parameter's range, as
//! one [`SweepResult`] whichever eigensolver ran.
//!
//! Units: parameter values SI (their unit in `unit`), ω in rad/s, f in Hz,
//! T_b in s (of the two lowest modes at each point; null when degenerate).
//!
//! - dense (`dense.rs`): every mode at every point (computed in parallel),
//!   exactly as [`Study::modes`] computes them with the parameter set; the
//!   damped modes' ratios for a damped model ([`DampedPoint`]); veering and
//!   crossings of neighbouring modes ([`crate::study::veering`], by the
//!   modal assurance criterion);
//! - sparse (`sparse.rs`): the `count` lowest modes at each point, one
//!   ordering and symbolic factorisation for the whole sweep while the
//!   pattern is the same; no shapes are kept, so no veering or crossing
//!   detection (both lists stay empty and are not in the JSON).
//!
//! - streamed (`stream.rs`, [`Study::sweep_plan`]): the dense sweep's
//!   columns (ω, f, T_b, degenerate, damped) chunk by chunk by the map
//!   engine's kernels (`points.rs`), with veering and crossings, up to
//!   [`MAX_STREAMED_SWEEP_POINTS`] in the memory of one chunk — what the
//!   CLI's CSV and text use;
//! - columns (`columns.rs`, [`Study::sweep_columns`]): the streamed sweep's
//!   columns held together, one array per mode (`sweep --json --layout columns`, [`SweepLayout`]).
//!
//! The solver: [`SolverChoice`] as for [`Study::modes`]; with
//! [`SolverChoice::PreferSparse`] only a damped model within the dense
//! limit is sent to the dense solver ([`DenseReason::Damped`], stated in
//! the result). At most [`MAX_SWEEP_POINTS`] values.
//!
//! The JSON (`sweep --json`, `json` below) is that of the solver that ran:
//!
//! ```text
//! dense:  [path: "dense", path_reason,] model, parameter, unit, spacing, values,
//!         points [{value, modes, beat_period_s, degenerate, [damped]}], veering, crossings
//! sparse: model, degrees_of_freedom, path: "sparse-shift-invert-lanczos", parameter,
//!         unit, spacing, count, symbolic_factorizations, values,
//!         points [{value, shift_rad2_s2, modes, beat_period_s, degenerate, iterations, checks}]
//! ```
//!
//! # Errors
//! [`crate::error::StudyError::RangeNotOfModel`],
//! [`crate::error::StudyError::TooManyPoints`]; `count` with the dense
//! solver, or none with the sparse one ([`ModelError::OutOfRange`], field
//! `count`); [`crate::error::SparseError::Damped`]; any assembly,
//! validation, solver or self-check error, wrapped in
//! [`crate::Error::AtPoint`] naming the value.

use super::modes::{
    DenseModes, DenseReason, Mode, Shapes, Solver, SolverChoice, SparseModes, MAX_DENSE_DOF,
};
use super::Study;
use crate::error::{ModelError, Result};
use crate::sparse::SparseChecks;
use crate::units::FrequencyUnit;
use serde::{Serialize, Serializer};

pub use crate::study::{Crossing, ParamRange, Spacing, Veering};
pub use columns::{ColumnCollector, ColumnsJson, SweepColumns, SweepLayout, MAX_COLUMN_VALUES};
pub use dense::{DampedPoint, MAX_SWEEP_POINTS};
pub use stream::{
    SweepChunk, SweepPlan, SweepSummary, BLOCK_POINTS, CHUNK_POINTS, MAX_STREAMED_SWEEP_POINTS,
};

mod columns;
pub(crate) mod dense;
pub(crate) mod points;
mod sparse;
pub(crate) mod stream;
pub(crate) mod valleys;

/// How [`Study::sweep`] solves each point; every field has a default.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SweepOptions {
    /// The lowest `count` modes per point: required by the sparse solver,
    /// refused by the dense one (which reports every mode). Default `None`.
    pub count: Option<usize>,
    /// Default [`SolverChoice::Auto`].
    pub solver: SolverChoice,
}

/// The result of [`Study::sweep`], from either solver.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepResult {
    /// The model's name.
    pub model: String,
    /// The swept parameter.
    pub parameter: String,
    /// SI unit of the values.
    pub unit: String,
    /// Linear, logarithmic or explicit spacing.
    pub spacing: Spacing,
    /// The values, SI.
    pub values: Vec<f64>,
    /// The modes at each value.
    pub points: Vec<SweepPoint>,
    /// Intervals where neighbouring modes veer (dense solver only).
    pub veering: Vec<Veering>,
    /// Values where neighbouring frequencies truly coincide (dense only).
    pub crossings: Vec<Crossing>,
    /// What the solver that ran adds.
    pub solution: SweepSolution,
}

/// The solver of a [`SweepResult`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepSolution {
    /// Every mode at every point; `chosen`: why the dense solver ran where
    /// the sparse one was asked for.
    Dense {
        /// The rule's reason (`path: "dense"`, `path_reason`).
        chosen: Option<DenseReason>,
    },
    /// The `count` lowest modes at every point, by shift-invert Lanczos.
    Sparse {
        /// n.
        degrees_of_freedom: usize,
        /// Modes per point.
        count: usize,
        /// Orderings and symbolic factorisations made for the whole sweep.
        symbolic_factorizations: usize,
    },
}

/// The modes at one value of the swept parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// The parameter's value, SI.
    pub value: f64,
    /// The modes, ascending (dense: with shapes, the fields of
    /// `modes --json`; sparse: without shapes).
    pub modes: Vec<Mode>,
    /// T_b of the two lowest modes, s; `None` when degenerate or n = 1.
    pub beat_period_s: Option<f64>,
    /// Whether their frequencies coincide (within the degenerate threshold).
    pub degenerate: bool,
    /// The damped modes' ratios and frequencies (dense, damped models).
    pub damped: Option<DampedPoint>,
    /// How the sparse solver found the modes (sparse only).
    pub lanczos: Option<LanczosPoint>,
}

/// The sparse solve of one [`SweepPoint`].
#[derive(Debug, Clone, PartialEq)]
pub struct LanczosPoint {
    /// σ used at this point, rad²/s².
    pub shift_rad2_s2: f64,
    /// Solves with K − σM.
    pub iterations: usize,
    /// The checks every mode passed.
    pub checks: SparseChecks,
}

impl SweepResult {
    /// Modes per point (the columns of the sweep's table and CSV).
    pub fn modes_per_point(&self) -> usize {
        match self.solution {
            SweepSolution::Sparse { count, .. } => count,
            SweepSolution::Dense { .. } => self.points.first().map_or(0, |p| p.modes.len()),
        }
    }
}

impl Study {
    /// Sweeps `range.parameter()` (the other parameters as in the model):
    /// the modes at each value by the solver of `o` (module doc).
    ///
    /// # Errors
    /// See the module documentation.
    pub fn sweep(&self, range: &ParamRange, o: &SweepOptions) -> Result<SweepResult> {
        let model = self.model();
        match (self.sweep_solver(o), o.count) {
            (Solver::Dense(None), Some(_)) => Err(count_error(
                "none with the dense sweep, which reports every mode",
            )),
            (Solver::Dense(chosen), _) => dense::run(model, range, chosen),
            (Solver::Sparse, Some(count)) => sparse::run(model, range, count),
            (Solver::Sparse, None) => Err(count_error(
                "a count: the sparse path follows the lowest `count` modes",
            )),
        }
    }

    /// The solver [`Study::sweep`] runs for `o` (a front end asks before
    /// it runs, to refuse its own flags): [`Solver::Sparse`], or
    /// [`Solver::Dense`] with [`DenseReason::Damped`] when the rule
    /// redirected a request for the sparse solver (`None`: as asked).
    pub fn sweep_solver(&self, o: &SweepOptions) -> Solver {
        let model = self.model();
        let large = model.dof() > MAX_DENSE_DOF;
        match (o.solver, o.count) {
            (SolverChoice::Dense, _) => Solver::Dense(None),
            (SolverChoice::Auto, _) if !large => Solver::Dense(None),
            (SolverChoice::Sparse, _) => Solver::Sparse,
            (_, Some(count)) => match Solver::choose(model, count, None) {
                redirected @ Solver::Dense(Some(DenseReason::Damped)) => redirected,
                _ => Solver::Sparse,
            },
            (_, None) => Solver::Sparse,
        }
    }
}

/// [`ModelError::OutOfRange`] for the option `count`.
fn count_error(allowed: &str) -> crate::Error {
    ModelError::OutOfRange {
        field: "count".into(),
        value: "given".into(),
        allowed: allowed.into(),
    }
    .into()
}

/// The dense layout.
#[derive(Serialize)]
struct DenseJson<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    path: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    path_reason: Option<DenseReason>,
    model: &'a str,
    parameter: &'a str,
    unit: &'a str,
    spacing: Spacing,
    values: &'a [f64],
    points: Points<'a>,
    veering: &'a [Veering],
    crossings: &'a [Crossing],
}

/// The sparse layout.
#[derive(Serialize)]
struct SparseJson<'a> {
    model: &'a str,
    degrees_of_freedom: usize,
    path: &'static str,
    parameter: &'a str,
    unit: &'a str,
    spacing: Spacing,
    count: usize,
    symbolic_factorizations: usize,
    values: &'a [f64],
    points: Points<'a>,
}

/// A [`SweepResult`]'s JSON with every mode's `frequency_rpm` (or
/// `_cpm`) field of [`SweepResult::json`] (the modes' JSON,
/// [`super::ModesJson`]).
#[derive(Debug, Clone, Copy)]
pub struct SweepJson<'a> {
    /// The sweep.
    pub result: &'a SweepResult,
    /// The unit of an extra frequency field per mode; `None`: none.
    pub units: Option<FrequencyUnit>,
}

impl SweepResult {
    /// This sweep with each point's shape vectors that `shapes` leaves out
    /// dropped (`sweep --no-shapes`: [`Shapes::Omit`]), so that its JSON
    /// has none of those fields. The veering intervals, found from the
    /// shapes while the sweep ran, stay.
    pub fn with_shapes(mut self, shapes: Shapes) -> Self {
        for p in &mut self.points {
            super::modes::keep_shapes(&mut p.modes, shapes);
        }
        self
    }

    /// This sweep's JSON, each mode with a field in `units` (rpm or cpm;
    /// Hz and rad/s are there already).
    pub fn json(&self, units: Option<FrequencyUnit>) -> SweepJson<'_> {
        SweepJson {
            result: self,
            units,
        }
    }
}

impl Serialize for SweepResult {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        self.json(None).serialize(s)
    }
}

/// The points of a sweep, their modes with the field in a unit.
struct Points<'a>(&'a [SweepPoint], Option<FrequencyUnit>);

impl Serialize for Points<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for p in self.0 {
            seq.serialize_element(&PointJson(p, self.1))?;
        }
        seq.end()
    }
}

impl Serialize for SweepJson<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let r = self.result;
        let points = Points(&r.points, self.units);
        match r.solution {
            SweepSolution::Dense { chosen } => DenseJson {
                path: chosen.map(|_| "dense"),
                path_reason: chosen,
                model: &r.model,
                parameter: &r.parameter,
                unit: &r.unit,
                spacing: r.spacing,
                values: &r.values,
                points,
                veering: &r.veering,
                crossings: &r.crossings,
            }
            .serialize(s),
            SweepSolution::Sparse {
                degrees_of_freedom,
                count,
                symbolic_factorizations,
            } => SparseJson {
                model: &r.model,
                degrees_of_freedom,
                path: super::modes::SPARSE_PATH,
                parameter: &r.parameter,
                unit: &r.unit,
                spacing: r.spacing,
                count,
                symbolic_factorizations,
                values: &r.values,
                points,
            }
            .serialize(s),
        }
    }
}

/// A dense point.
#[derive(Serialize)]
struct DensePointJson<'a> {
    value: f64,
    modes: DenseModes<'a>,
    beat_period_s: Option<f64>,
    degenerate: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    damped: &'a Option<DampedPoint>,
}

/// A sparse point.
#[derive(Serialize)]
struct SparsePointJson<'a> {
    value: f64,
    shift_rad2_s2: f64,
    modes: SparseModes<'a>,
    beat_period_s: Option<f64>,
    degenerate: bool,
    iterations: usize,
    checks: &'a SparseChecks,
}

impl Serialize for SweepPoint {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        PointJson(self, None).serialize(s)
    }
}

/// A point's JSON, its modes with the field in a unit.
struct PointJson<'a>(&'a SweepPoint, Option<FrequencyUnit>);

impl Serialize for PointJson<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let (p, units) = (self.0, self.1);
        match &p.lanczos {
            None => DensePointJson {
                value: p.value,
                modes: DenseModes(&p.modes, units),
                beat_period_s: p.beat_period_s,
                degenerate: p.degenerate,
                damped: &p.damped,
            }
            .serialize(s),
            Some(l) => SparsePointJson {
                value: p.value,
                shift_rad2_s2: l.shift_rad2_s2,
                modes: SparseModes(&p.modes, &l.checks.relative_bounds, units),
                beat_period_s: p.beat_period_s,
                degenerate: p.degenerate,
                iterations: l.iterations,
                checks: &l.checks,
            }
            .serialize(s),
        }
    }
}
