//! `POST /api/simulate` → the run's [`SimulationSummary`] (the bytes'
//! value of `simulate --json` and `summary.json`) and its series (the
//! columns of `response.csv`), with the beat envelope of each coordinate.
//!
//! Body (every field optional): `set`; `x0`, `v0`: one number per
//! coordinate, SI (m or rad, m/s or rad/s; default the library's
//! [`default_x0`] and rest); `mode`: start in mode k alone (1-based);
//! `duration_s` (default the model's, `Study::default_duration_s`: 10 s or four beat periods), `dt_s` (default 0.001); `method`: `exact`,
//! `rk45`, `verlet`, `newmark` (default: the facade's choice). The samples
//! `duration_s/dt_s + 1` are bounded by [`Limits::max_samples`], and by
//! [`Limits::max_series_values`] times the coordinates: ask a coarser
//! `dt_s` for a smaller answer (the exact method is exact at any step).
//!
//! `modal`: `{"amplitudes": [A_i], "phases_rad": [β_i]}`, one per mode,
//! instead of `x0`/`v0`: the start x = Σ A_i ψ_i sin(ω_i t + β_i) on the
//! unit shapes ([`modal_start`], the convention of `summary.modal`).
//!
//! `series`: the names of the series to answer (default every one of
//! [`SERIES`]); `summary` and `time_s` are always there.
//!
//! Answer, compact JSON: `{"summary": SimulationSummary, "time_s": [..],
//! "x": [[..] per coordinate], "v": [..], "kinetic_j": [..],
//! "potential_j": [..], "coordinate_energy_j": [[..] per coordinate],
//! "envelope": [[..] per coordinate] | null,
//! "spectra": [{"coordinate", "frequency_hz": [..], "amplitude": [..]}]}`
//! (the columns of `response.csv` and `spectrum.csv`, the series `series`
//! names); `coordinate_energy_j` is E_i = ½ v_i (M v)_i + ½ x_i (K x)_i
//! ([`Study::coordinate_energies`]: Σ_i E_i = T + U, the energy exchange
//! between the coordinates); the envelope is there for two vibrating
//! modes, undamped or classically damped ([`beat_envelopes`]).

use super::{at_most, parse, study_with, ApiError, ApiResult, Overrides};
use crate::limits::Limits;
use crate::reply::Reply;
use beatlab::facade::{
    beat_envelopes, default_x0, modal_start, Integrator, SimulateOptions, SimulationSummary,
    TimeGrid, DEFAULT_DT_S,
};
use beatlab::Study;
use serde::{Deserialize, Serialize};

/// The body of `POST /api/simulate` (module doc).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulateRequest {
    /// The overrides.
    #[serde(default)]
    pub set: Overrides,
    /// x₀, SI.
    pub x0: Option<Vec<f64>>,
    /// v₀, SI.
    pub v0: Option<Vec<f64>>,
    /// Start in this mode alone.
    pub mode: Option<usize>,
    /// T, s.
    pub duration_s: Option<f64>,
    /// Δt, s.
    pub dt_s: Option<f64>,
    /// The method's name.
    pub method: Option<String>,
    /// The start by modal amplitudes and phases.
    pub modal: Option<ModalStart>,
    /// The series to answer (names of [`SERIES`]); `None`: all.
    pub series: Option<Vec<String>>,
}

/// The series an answer can hold, by their fields' names.
pub const SERIES: [&str; 7] = [
    "x",
    "v",
    "kinetic_j",
    "potential_j",
    "coordinate_energy_j",
    "envelope",
    "spectra",
];

/// `modal` of the body: one amplitude (m or rad) and phase (rad) per mode.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalStart {
    /// A_i.
    pub amplitudes: Vec<f64>,
    /// β_i.
    pub phases_rad: Vec<f64>,
}

/// One coordinate's amplitude spectrum (the columns of `spectrum.csv`).
#[derive(Debug, Serialize)]
pub struct SpectrumSeries<'a> {
    /// The coordinate.
    pub coordinate: &'a str,
    /// The bins, Hz.
    pub frequency_hz: &'a [f64],
    /// The amplitudes, units of the coordinate.
    pub amplitude: &'a [f64],
}

/// The answer of `POST /api/simulate` (module doc).
#[derive(Debug, Serialize)]
pub struct SimulateAnswer<'a> {
    /// As `simulate --json` prints it.
    pub summary: &'a SimulationSummary,
    /// tₖ = k·Δt, s.
    pub time_s: Vec<f64>,
    /// x per coordinate, m or rad.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub x: Option<Vec<&'a [f64]>>,
    /// v per coordinate, m/s or rad/s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub v: Option<Vec<&'a [f64]>>,
    /// T(t) = ½vᵀMv, J.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kinetic_j: Option<&'a [f64]>,
    /// U(t) = ½xᵀKx, J.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub potential_j: Option<&'a [f64]>,
    /// E_i(t) per coordinate, J (module doc).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coordinate_energy_j: Option<Vec<Vec<f64>>>,
    /// The beat envelope per coordinate, m or rad (inner `None`: none for
    /// this model, `null`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub envelope: Option<Option<Vec<Vec<f64>>>>,
    /// The amplitude spectrum per coordinate.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spectra: Option<Vec<SpectrumSeries<'a>>>,
}

/// Whether the series `name` is asked (every one when `asked` is `None`).
fn wants(asked: &Option<Vec<String>>, name: &str) -> bool {
    asked.as_ref().is_none_or(|a| a.iter().any(|s| s == name))
}

/// The answer of `POST /api/simulate`.
///
/// # Errors
/// The body's and the bounds' (400), the library's (422).
pub fn answer(base: &Study, body: &[u8], limits: &Limits) -> ApiResult {
    let r: SimulateRequest = parse(body)?;
    run(&study_with(base, &r.set, limits)?, r, limits)
}

/// The answer of `r` for `study` (`r.set` already applied).
///
/// # Errors
/// The bounds' (400), the library's (422).
pub fn run(study: &Study, r: SimulateRequest, limits: &Limits) -> ApiResult {
    let n = study.model().dof();
    for (field, v) in [("x0", &r.x0), ("v0", &r.v0)] {
        if let Some(v) = v {
            if v.len() != n {
                return Err(ApiError::bad(format!(
                    "{field} has {} components, but the model has {n} coordinates",
                    v.len()
                )));
            }
        }
    }
    if let Some(bad) = r
        .series
        .iter()
        .flatten()
        .find(|s| !SERIES.contains(&s.as_str()))
    {
        return Err(ApiError::bad(format!(
            "series: \"{bad}\" is not a series: any of {}",
            SERIES.join(", ")
        )));
    }
    let duration_s = match r.duration_s {
        Some(t) => t,
        None => study
            .default_duration_s()
            .map_err(|e| ApiError::library("", &e))?,
    };
    let dt_s = r.dt_s.unwrap_or(DEFAULT_DT_S);
    let grid = TimeGrid::new(duration_s, dt_s, n).map_err(|e| ApiError::library("", &e))?;
    at_most(
        "duration_s/dt_s",
        grid.samples,
        limits.max_samples,
        "samples",
    )?;
    at_most(
        "duration_s/dt_s × coordinates",
        grid.samples * n,
        limits.max_series_values,
        "values",
    )?;
    let method = r
        .method
        .as_deref()
        .map(|m| {
            Integrator::ALL
                .into_iter()
                .find(|i| i.name() == m)
                .ok_or_else(|| {
                    let names: Vec<&str> = Integrator::ALL.iter().map(|i| i.name()).collect();
                    ApiError::bad(format!("method = \"{m}\": one of {}", names.join(", ")))
                })
        })
        .transpose()?;
    // The modes: for a modal start, and for the two-mode envelope when it
    // is asked (no solve for other models).
    let modes = (r.modal.is_some() || (n == 2 && wants(&r.series, "envelope")))
        .then(|| study.modes(&super::modes::cli_defaults()))
        .transpose()?;
    let (x0, v0) = match (&r.modal, &modes) {
        (Some(m), Some(modes)) => {
            if r.x0.is_some() || r.v0.is_some() || r.mode.is_some() {
                return Err(ApiError::bad(
                    "modal gives the start: leave out x0, v0 and mode",
                ));
            }
            let (x0, v0) = modal_start(modes, &m.amplitudes, &m.phases_rad)
                .map_err(|e| ApiError::library("modal", &e))?;
            (x0, Some(v0))
        }
        _ => (r.x0.unwrap_or_else(|| default_x0(n)), r.v0),
    };
    let options = SimulateOptions {
        v0,
        mode: r.mode,
        duration_s,
        dt_s,
        method,
        ..SimulateOptions::new(x0)
    };
    let sim = study.simulate(&options)?;
    let tr = &sim.trajectory;
    let time_s: Vec<f64> = (0..tr.grid.samples).map(|k| tr.grid.time(k)).collect();
    let want = |name: &str| wants(&r.series, name);
    let envelope = want("envelope").then(|| {
        modes
            .as_ref()
            .filter(|_| n == 2)
            .and_then(|m| beat_envelopes(m, &sim, &time_s))
    });
    let coordinate_energy_j = if want("coordinate_energy_j") {
        study.coordinate_energies(&sim)?
    } else {
        None
    };
    let answer = SimulateAnswer {
        summary: &sim.summary,
        x: want("x").then(|| (0..n).map(|j| tr.x(j)).collect()),
        v: want("v").then(|| (0..n).map(|j| tr.v(j)).collect()),
        kinetic_j: want("kinetic_j").then_some(&sim.energy.kinetic_j[..]),
        potential_j: want("potential_j").then_some(&sim.energy.potential_j[..]),
        coordinate_energy_j,
        envelope,
        spectra: want("spectra").then(|| {
            sim.summary
                .coordinates
                .iter()
                .zip(&sim.spectra)
                .map(|(q, s)| SpectrumSeries {
                    coordinate: q,
                    frequency_hz: &s.frequency_hz,
                    amplitude: &s.amplitude,
                })
                .collect()
        }),
        time_s,
    };
    Ok(Reply::json_compact(&answer))
}
