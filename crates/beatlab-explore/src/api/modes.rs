//! `POST /api/modes` `{"set": {..}}` → the bytes `beatlab modes MODEL
//! --set NAME=VALUE … --json` prints: the facade's [`ModesJson`] of a solve
//! with the CLI's defaults (every mode, shapes included, the solver the
//! facade chooses, M and K by the model's size), pretty, with a newline.

use super::{parse, study_with, ApiResult, SetOnly};
use crate::limits::Limits;
use crate::reply::Reply;
use beatlab::facade::{Matrices, ModesOptions, Shapes, SolverChoice};
use beatlab::Study;

/// The options of `beatlab modes` without flags.
pub fn cli_defaults() -> ModesOptions {
    ModesOptions {
        count: None,
        above_hz: None,
        shapes: Shapes::Include,
        solver: SolverChoice::Auto,
    }
}

/// The answer of `POST /api/modes`.
///
/// # Errors
/// The body's (400) and the library's (422).
pub fn answer(base: &Study, body: &[u8], limits: &Limits) -> ApiResult {
    let request: SetOnly = parse(body)?;
    run(&study_with(base, &request.set, limits)?)
}

/// The answer for `study` (the overrides applied).
///
/// # Errors
/// The library's (422).
pub fn run(study: &Study) -> ApiResult {
    let result = study.modes(&cli_defaults())?;
    Ok(Reply::json(&result.json(Matrices::BySize)))
}
