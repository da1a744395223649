//! `POST /api/sweep` → the JSON `beatlab sweep --json` prints (the facade's
//! `SweepResult::json`: every mode at every value, the veering intervals
//! and the crossings; with `"layout": "columns"` that of `sweep --json
//! --layout columns`, `SweepColumns::json`: one array per mode), compact.
//!
//! Body: `set`; `param` (required): `NAME=START:STOP:COUNT` as `--param`;
//! `log` (default `false`); `sparse` (default `false`: the facade's
//! choice; `true`: the sparse path, `sweep --sparse`) with `count`, the
//! lowest modes it follows (required there, refused on the dense path:
//! the dense sweep reports every mode); `shapes` (default `true`;
//! `false`: no shape vectors in the modes, `sweep --no-shapes`; the
//! columns have none, and refuse `true`); `layout` (`points`, the default,
//! or `columns`: dense path only). The points are bounded by
//! [`Limits::max_points`].

use super::{at_most, choice, parse, study_with, ApiError, ApiResult, Overrides};
use crate::limits::Limits;
use crate::reply::Reply;
use beatlab::facade::{
    ParamRange, Shapes, Solver, SolverChoice, Spacing, SweepLayout, SweepOptions,
};
use beatlab::Study;
use serde::Deserialize;

/// The body of `POST /api/sweep` (module doc).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepRequest {
    /// The overrides.
    #[serde(default)]
    pub set: Overrides,
    /// The swept range.
    pub param: String,
    /// Logarithmic spacing.
    #[serde(default)]
    pub log: bool,
    /// Prefer the sparse path.
    #[serde(default)]
    pub sparse: bool,
    /// The modes of the sparse path.
    pub count: Option<usize>,
    /// Each mode's shape vectors (`false`: `sweep --no-shapes`); `None`:
    /// as the layout has them (points: yes).
    pub shapes: Option<bool>,
    /// The JSON's layout's name (`points` when `None`).
    pub layout: Option<String>,
}

/// The answer of `POST /api/sweep`.
///
/// # Errors
/// The body's and the bounds' (400), the library's (422).
pub fn answer(base: &Study, body: &[u8], limits: &Limits) -> ApiResult {
    let r: SweepRequest = parse(body)?;
    run(&study_with(base, &r.set, limits)?, &r, limits)
}

/// The answer of `r` for `study` (`r.set` already applied).
///
/// # Errors
/// The bounds' (400), the library's (422).
pub fn run(study: &Study, r: &SweepRequest, limits: &Limits) -> ApiResult {
    let spacing = if r.log { Spacing::Log } else { Spacing::Linear };
    let range = ParamRange::parse(&r.param, spacing, study.model())
        .map_err(|e| ApiError::library("param", &e))?;
    at_most("param", range.count(), limits.max_points, "points")?;
    let options = SweepOptions {
        count: r.count,
        solver: if r.sparse {
            SolverChoice::PreferSparse
        } else {
            SolverChoice::Auto
        },
    };
    let layout: SweepLayout = match &r.layout {
        Some(name) => choice("layout", name)?,
        None => SweepLayout::Points,
    };
    match (study.sweep_solver(&options), r.count) {
        (Solver::Dense(None), Some(_)) => {
            return Err(ApiError::bad(
                "count chooses how many modes the sparse path follows: add \"sparse\": true",
            ))
        }
        (Solver::Sparse, None) => {
            return Err(ApiError::bad(format!(
                "count is required on the sparse path (the model has {} coordinates)",
                study.model().dof()
            )))
        }
        (Solver::Sparse, _) if layout == SweepLayout::Columns => {
            return Err(ApiError::bad(
                "layout columns is the dense sweep's; the sparse path answers one object per point (layout points)",
            ))
        }
        _ => {}
    }
    if layout == SweepLayout::Columns {
        if r.shapes == Some(true) {
            return Err(ApiError::bad(
                "shapes: the columns layout has no shape vectors (layout points has them)",
            ));
        }
        let columns = study.sweep_columns(&range, &options)?;
        return Ok(Reply::json_compact(&columns.json(None)));
    }
    let shapes = if r.shapes.unwrap_or(true) {
        Shapes::Include
    } else {
        Shapes::Omit
    };
    let sweep = study.sweep(&range, &options)?.with_shapes(shapes);
    Ok(Reply::json_compact(&sweep.json(None)))
}
