//! `POST /api/tune` → the facade's [`TuneResult`] (the value `beatlab tune
//! --json` is built from: status, the answer, every solution, the traced
//! curve), compact.
//!
//! Body: `set`; `vary` (required): `NAME=LO:HI` per varied parameter, as
//! `--vary`; `targets` (required): as `--target` (`beat-period=4s`). The
//! search is the facade's default (16 starts, seed 28). At most
//! [`Limits::max_parameters`] of each.

use super::{at_most, parse, study_with, ApiResult, Overrides};
use crate::limits::Limits;
use crate::reply::Reply;
use beatlab::facade::{TuneOptions, TuneResult};
use beatlab::Study;
use serde::Deserialize;

/// The body of `POST /api/tune` (module doc).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TuneRequest {
    /// The overrides.
    #[serde(default)]
    pub set: Overrides,
    /// The varied parameters.
    pub vary: Vec<String>,
    /// The targets.
    pub targets: Vec<String>,
}

/// The answer of `POST /api/tune`.
///
/// # Errors
/// The body's and the bounds' (400), the library's (422).
pub fn answer(base: &Study, body: &[u8], limits: &Limits) -> ApiResult {
    let r: TuneRequest = parse(body)?;
    run(&study_with(base, &r.set, limits)?, r, limits)
}

/// The answer of `r` for `study` (`r.set` already applied).
///
/// # Errors
/// The bounds' (400), the library's (422).
pub fn run(study: &Study, r: TuneRequest, limits: &Limits) -> ApiResult {
    at_most("vary", r.vary.len(), limits.max_parameters, "parameters")?;
    at_most("targets", r.targets.len(), limits.max_parameters, "targets")?;
    let result: TuneResult = study.tune(&TuneOptions {
        vary: r.vary,
        targets: r.targets,
        ..TuneOptions::default()
    })?;
    Ok(Reply::json_compact(&result))
}
