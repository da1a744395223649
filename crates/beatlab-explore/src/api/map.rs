//! `POST /api/map` → the map's [`MapResult`]: `summary` (`summary.json` of
//! `beatlab map`: axes with their values, extremes, coalescence points) and
//! `values`, the (ny, nx) grid row-major (row i is y_i; its shape is
//! `summary.shape` = [ny, nx]), SI, compact JSON; an infinite value (T_b
//! where ω₁ = ω₂) is `null`.
//!
//! Body: `set`; `x`, `y` (required): `NAME=START:STOP:COUNT` as `--x`,
//! `--y`; `quantity` (default `beat-period`; any of `map --quantity`);
//! `log`: the logarithmic axes, `["x"]`, `["y"]` or `["x", "y"]` (default
//! none; the CLI's `--log x|y|both`). The cells nx·ny are
//! bounded by [`Limits::max_map_cells`], checked before anything runs.

use super::{at_most, choice, parse, study_with, ApiError, ApiResult, Overrides};
use crate::limits::Limits;
use crate::reply::Reply;
use beatlab::facade::{MapOptions, ParamRange, Quantity, Spacing};
use beatlab::Study;
use serde::Deserialize;

/// An axis of the map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MapAxis {
    /// The columns.
    X,
    /// The rows.
    Y,
}

/// The body of `POST /api/map` (module doc).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapRequest {
    /// The overrides.
    #[serde(default)]
    pub set: Overrides,
    /// The columns' range.
    pub x: String,
    /// The rows' range.
    pub y: String,
    /// The quantity's name.
    pub quantity: Option<String>,
    /// The logarithmic axes.
    #[serde(default)]
    pub log: Vec<MapAxis>,
}

/// The answer of `POST /api/map`.
///
/// # Errors
/// The body's and the bounds' (400), the library's (422, naming `x` or `y`
/// for a range).
pub fn answer(base: &Study, body: &[u8], limits: &Limits) -> ApiResult {
    let r: MapRequest = parse(body)?;
    run(&study_with(base, &r.set, limits)?, &r, limits)
}

/// The answer of `r` for `study` (`r.set` already applied).
///
/// # Errors
/// The bounds' (400), the library's (422, naming `x` or `y`).
pub fn run(study: &Study, r: &MapRequest, limits: &Limits) -> ApiResult {
    let (log_x, log_y) = (r.log.contains(&MapAxis::X), r.log.contains(&MapAxis::Y));
    let spacing = |log: bool| if log { Spacing::Log } else { Spacing::Linear };
    let range = |field: &str, text: &str, log: bool| {
        ParamRange::parse(text, spacing(log), study.model())
            .map_err(|e| ApiError::library(field, &e))
    };
    let x = range("x", &r.x, log_x)?;
    let y = range("y", &r.y, log_y)?;
    at_most(
        "x × y",
        x.count().saturating_mul(y.count()),
        limits.max_map_cells,
        "cells",
    )?;
    let quantity: Quantity = match &r.quantity {
        Some(q) => choice("quantity", q)?,
        None => Quantity::BeatPeriod,
    };
    let map = study.map(&MapOptions {
        quantity,
        ..MapOptions::new(x, y)
    })?;
    Ok(Reply::json_compact(&map))
}
