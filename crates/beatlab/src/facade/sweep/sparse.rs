//! The sparse sweep of [`super::SweepResult`]: the `count` lowest modes at
//! every value of a range, on the sparse path of [`crate::Study::modes`].
//!
//! At each value v the model is assembled sparsely ([`Model::assemble_sparse`]
//! with the parameter set to v) and its lowest modes are computed exactly as
//! [`crate::Study::modes`] computes them on the sparse path (shift σ = 0, or below zero for a
//! singular K), so a point and `modes --sparse --count N
//! --set NAME=v` give the same numbers. The ordering and symbolic Cholesky
//! factorisation of K − σM depend only on the pattern, which elements and
//! file matrices keep whatever the values: they are made once
//! (`SymbolicCache`) and every point makes only its numeric factorisations
//! (K − σM, and K − τM for the Sturm count). `symbolic_factorizations` in the
//! result says how many were made (1 unless an expression matrix's entry
//! became zero somewhere).
//!
//! Units: values SI; λ in rad²/s², ω in rad/s, f in Hz, T_b in s (the two
//! lowest reported modes, null when degenerate). Points are computed one
//! after the other (each solve is parallel inside); no shapes are kept, so
//! memory is that of one point. Veering and crossing detection need every
//! mode's shape at every point and are left to the dense sweep.
//!
//! # Errors
//! [`crate::error::SparseError::Damped`] for a damped model (the
//! sparse path computes undamped modes only),
//! [`crate::error::StudyError::RangeNotOfModel`], [`crate::error::StudyError::TooManyPoints`] past
//! [`super::MAX_SWEEP_POINTS`]; any assembly or solver error, wrapped
//! in [`crate::Error::AtPoint`] naming the value.

use super::dense::{at_point, check_range};
use super::{LanczosPoint, SweepPoint, SweepResult, SweepSolution};
use crate::error::Result;
use crate::facade::modes::{from_pencil, refuse_damping, Shapes, SymbolicCache};
use crate::model::Model;
use crate::study::range::ParamRange;

/// Sweeps `range.parameter()` of `model`: the `count` lowest modes at each
/// value.
///
/// # Errors
/// See the module documentation.
pub(super) fn run(model: &Model, range: &ParamRange, count: usize) -> Result<SweepResult> {
    check_range(model, range)?;
    refuse_damping(model)?;
    let values = range.values();
    let mut cache = SymbolicCache::default();
    let mut at = model.clone();
    let mut points = Vec::with_capacity(values.len());
    for &value in &values {
        crate::interrupt::check()?;
        let mut solve = || -> Result<SweepPoint> {
            at.set_parameter(range.parameter(), value)?;
            let (m, k) = at.assemble_sparse()?;
            let r = from_pencil(&at, &m, &k, count, None, Shapes::Omit, &mut cache)?;
            Ok(SweepPoint {
                value,
                modes: r.modes,
                beat_period_s: r.beat_period_s,
                degenerate: r.degenerate,
                damped: None,
                lanczos: Some(LanczosPoint {
                    shift_rad2_s2: r.solution.shift_rad2_s2,
                    iterations: r.solution.iterations,
                    checks: r.solution.checks,
                }),
            })
        };
        points.push(solve().map_err(|e| at_point(range, value, e))?);
    }
    Ok(SweepResult {
        model: model.name().to_string(),
        parameter: range.parameter().to_string(),
        unit: range.unit().to_string(),
        spacing: range.spacing(),
        values,
        points,
        veering: Vec::new(),
        crossings: Vec::new(),
        solution: SweepSolution::Sparse {
            degrees_of_freedom: model.dof(),
            count,
            symbolic_factorizations: cache.made(),
        },
    })
}
