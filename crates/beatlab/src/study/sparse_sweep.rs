//! One-parameter sweeps of large models: the `count` lowest modes at every
//! value of a range, on the sparse path of `beatlab modes --sparse`.
//!
//! At each value v the model is assembled sparsely ([`Model::assemble_sparse`]
//! with the parameter set to v) and its lowest modes are computed exactly as
//! [`SparseModesReport::new`] computes them (shift σ = 0, or below zero for a
//! singular K), so a point and `modes --sparse --count N
//! --set NAME=v` give the same numbers. The ordering and symbolic Cholesky
//! factorisation of K − σM depend only on the pattern, which elements and
//! file matrices keep whatever the values: they are made once
//! ([`SymbolicCache`]) and every point makes only its numeric factorisations
//! (K − σM, and K − τM for the Sturm count). `symbolic_factorizations` in the
//! result says how many were made (1 unless an expression matrix's entry
//! became zero somewhere).
//!
//! Units: values SI; λ in rad²/s², ω in rad/s, f in Hz, T_b in s (the two
//! lowest reported modes, null when degenerate). Points are computed one
//! after the other (each solve is parallel inside); no shapes are kept, so
//! memory is that of one point. Veering and crossing detection need every
//! mode's shape at every point and are left to the dense [`super::Sweep`].
//!
//! # Errors
//! [`crate::error::SparseError::Damped`] for a damped model (the
//! sparse path computes undamped modes only),
//! [`crate::error::StudyError::RangeNotOfModel`], [`crate::error::StudyError::TooManyPoints`] past
//! [`super::sweep::MAX_SWEEP_POINTS`]; any assembly or solver error, wrapped
//! in [`crate::Error::AtPoint`] naming the value.

use super::range::{ParamRange, Spacing};
use super::sweep::{at_point, check_range};
use crate::error::Result;
use crate::model::Model;
use crate::report::Shapes;
use crate::report_sparse::{SparseMode, SparseModesReport, SymbolicCache};
use crate::sparse::SparseChecks;
use serde::Serialize;

/// The lowest modes at one value of the swept parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SparseSweepPoint {
    /// The parameter's value, SI.
    pub value: f64,
    /// σ used at this point, rad²/s².
    pub shift_rad2_s2: f64,
    /// The modes, ascending, without shapes.
    pub modes: Vec<SparseMode>,
    /// T_b of the two lowest reported modes, s; null when degenerate.
    pub beat_period_s: Option<f64>,
    /// Whether their frequencies coincide.
    pub degenerate: bool,
    /// Solves with K − σM.
    pub iterations: usize,
    /// The checks every mode passed.
    pub checks: SparseChecks,
}

/// `beatlab sweep --sparse --json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SparseSweep {
    /// The model's name.
    pub model: String,
    /// n.
    pub degrees_of_freedom: usize,
    /// Always `sparse-shift-invert-lanczos`.
    pub path: &'static str,
    /// The swept parameter.
    pub parameter: String,
    /// SI unit of the values.
    pub unit: String,
    /// Linear or logarithmic spacing.
    pub spacing: Spacing,
    /// Modes per point.
    pub count: usize,
    /// Orderings and symbolic factorisations made for the whole sweep.
    pub symbolic_factorizations: usize,
    /// The values, SI.
    pub values: Vec<f64>,
    /// The result at each value.
    pub points: Vec<SparseSweepPoint>,
}

impl SparseSweep {
    /// Sweeps `range.parameter()` of `model`: the `count` lowest modes at
    /// each value.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn run(model: &Model, range: &ParamRange, count: usize) -> Result<Self> {
        check_range(model, range)?;
        crate::report_sparse::refuse_damping(model)?;
        let values = range.values();
        let mut cache = SymbolicCache::default();
        let mut at = model.clone();
        let mut points = Vec::with_capacity(values.len());
        for &value in &values {
            crate::interrupt::check()?;
            let mut solve = || -> Result<SparseSweepPoint> {
                at.set_parameter(range.parameter(), value)?;
                let (m, k) = at.assemble_sparse()?;
                let r = SparseModesReport::from_pencil(
                    &at,
                    &m,
                    &k,
                    count,
                    None,
                    Shapes::Omit,
                    &mut cache,
                )?;
                Ok(SparseSweepPoint {
                    value,
                    shift_rad2_s2: r.shift_rad2_s2,
                    modes: r.modes,
                    beat_period_s: r.beat_period_s,
                    degenerate: r.degenerate,
                    iterations: r.iterations,
                    checks: r.checks,
                })
            };
            points.push(solve().map_err(|e| at_point(range, value, e))?);
        }
        Ok(Self {
            model: model.name().to_string(),
            degrees_of_freedom: model.dof(),
            path: "sparse-shift-invert-lanczos",
            parameter: range.parameter().to_string(),
            unit: range.unit().to_string(),
            spacing: range.spacing(),
            count,
            symbolic_factorizations: cache.made(),
            values,
            points,
        })
    }
}
