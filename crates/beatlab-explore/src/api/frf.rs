//! `POST /api/frf` → the facade's [`FrfResult`]: `names`,
//! `frequencies_hz`, `values` (H per output, `{"re", "im"}` per
//! frequency: the numbers of `frf.csv`) and `summary` (`summary.json` of
//! `beatlab frf`, with the refined peaks and antiresonances), compact.
//!
//! Body: `set`; `input` (required): a coordinate or a base input;
//! `outputs` (required): coordinates; `from_hz`, `to_hz`, `points`
//! (required; 0 ≤ from < to, 2 ≤ points ≤ [`Limits::max_points`]);
//! `log` (default `false`); `kind`: `receptance` (default), `mobility`,
//! `accelerance`.

use super::{at_most, choice, parse, study_with, ApiResult, Overrides};
use crate::limits::Limits;
use crate::reply::Reply;
use beatlab::facade::{Frequencies, FrfKind, FrfOptions, FrfResult, Spacing};
use beatlab::Study;
use serde::Deserialize;

/// The body of `POST /api/frf` (module doc).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrfRequest {
    /// The overrides.
    #[serde(default)]
    pub set: Overrides,
    /// The excited coordinate or base input.
    pub input: String,
    /// The responding coordinates.
    pub outputs: Vec<String>,
    /// The first frequency, Hz.
    pub from_hz: f64,
    /// The last frequency, Hz.
    pub to_hz: f64,
    /// How many frequencies.
    pub points: usize,
    /// Logarithmic spacing.
    #[serde(default)]
    pub log: bool,
    /// The kind's name.
    pub kind: Option<String>,
}

/// The answer of `POST /api/frf`.
///
/// # Errors
/// The body's and the bounds' (400), the library's (422).
pub fn answer(base: &Study, body: &[u8], limits: &Limits) -> ApiResult {
    let r: FrfRequest = parse(body)?;
    run(&study_with(base, &r.set, limits)?, &r, limits)
}

/// The answer of `r` for `study` (`r.set` already applied).
///
/// # Errors
/// The bounds' (400), the library's (422).
pub fn run(study: &Study, r: &FrfRequest, limits: &Limits) -> ApiResult {
    at_most("points", r.points, limits.max_points, "frequencies")?;
    at_most("outputs", r.outputs.len(), limits.max_parameters, "outputs")?;
    let kind: FrfKind = match &r.kind {
        Some(k) => choice("kind", k)?,
        None => FrfKind::Receptance,
    };
    let frequencies = Frequencies::Range {
        start_hz: r.from_hz,
        stop_hz: r.to_hz,
        count: r.points,
        spacing: if r.log { Spacing::Log } else { Spacing::Linear },
    };
    let result: FrfResult = study.frf(&FrfOptions {
        kind,
        ..FrfOptions::new(&r.input, &r.outputs, frequencies)
    })?;
    Ok(Reply::json_compact(&result))
}
