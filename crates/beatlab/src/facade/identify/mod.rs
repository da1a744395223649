//! [`identify`]: a measurement ([`Measurement`]: time records or FRFs) →
//! the stabilisation diagram, the physical modes, the beat period; and,
//! with a model, [`crate::facade::Study::compare`] and
//! [`crate::facade::Study::update`] (issue 30).
//!
//! Units: frequencies in Hz, damping ratios dimensionless, times in s;
//! shapes complex with the largest component 1 + 0i (see
//! [`crate::identify`]).
//!
//! OWNERS: `io` (Measurement::load, ReadOptions), `time` and `freq` (the
//! dispatch in [`identify`]), `update` (compare, update: `update.rs`), `cli`
//! (nothing here: the CLI calls these).
//!
//! # Errors
//! [`crate::error::IdentifyError`]: a record that cannot be read or trusted
//! (naming the file, line, column and what was expected), options that do
//! not fit the record, no physical mode.

mod read;
mod time;

pub use read::{ClipCheck, ReadOptions, CLIP_RUN, SAMPLING_TOLERANCE};

use crate::choice::Choice;
use crate::error::{IdentifyError, Result};
pub use crate::identify::beats::{
    Agreement, BeatReport, ChannelEnvelope, EnvelopeBeat, EnvelopeState, Exchange, ExchangeEntry,
    ExchangeState, PoleBeat,
};
pub use crate::identify::freq::{LscfFit, LscfOptions};
pub use crate::identify::record::{FrfRecord, TimeRecord};
pub use crate::identify::stabilise::{ModeSelection, StabilityTolerances};
pub use crate::identify::time::Orders;
pub use crate::identify::{
    DiagramPole, IdentifiedMode, Method, OrderPoles, PoleStatus, StabilisationDiagram, Uncertainty,
    UncertaintySource,
};
use serde::Serialize;

mod spectrum;
pub use spectrum::{measured_frf_unit, MeasuredSpectrum, SpectrumOf};

mod update;
pub use update::*;

mod lscf;

/// A measurement: time records or FRFs.
#[derive(Debug, Clone, PartialEq)]
pub enum Measurement {
    /// Free-decay or ambient time records.
    Time(TimeRecord),
    /// Measured FRFs of one input.
    Frf(FrfRecord),
}

/// What [`identify`] does with a measurement.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct IdentifyOptions {
    /// The method. Default `None`: ERA for a time record, LSCF for FRFs.
    pub method: Option<Method>,
    /// The orders of the diagram. Default [`Orders::default`] (2 to 40 in 2s).
    pub orders: Orders,
    /// The stability tolerances and the selection of the physical modes.
    /// Default [`ModeSelection::default`]: frequency 1 %, damping 5 %, MAC 0.98
    /// between consecutive orders; stable at ≥ 5 orders; damping ratio in
    /// (0, 0.2]; MPC ≥ 0.5.
    pub selection: ModeSelection,
    /// Block rows r of the time-domain Hankel matrix. Default `None`:
    /// max(2, ⌈2·orders.max / channels⌉) (see [`crate::identify::time`]).
    pub block_rows: Option<usize>,
    /// Keep only poles (and, for FRFs, lines) with frequency in [lo, hi] Hz.
    /// Default `None`: all. (LSCF fits only the lines inside it.)
    pub band_hz: Option<(f64, f64)>,
}

/// What [`identify`] found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IdentifyResult {
    /// The method that ran.
    pub method: Method,
    /// The physical modes, ascending in frequency.
    pub modes: Vec<IdentifiedMode>,
    /// The stabilisation diagram.
    pub diagram: StabilisationDiagram,
    /// The record's channel (or the FRFs' output) names: the order of every
    /// shape's components, which [`crate::facade::Study::compare`] maps to the model's
    /// coordinates.
    pub channels: Vec<String>,
    /// The beat period (poles and envelope) and the energy exchange, for a
    /// time record with at least two channels and two modes
    /// ([`crate::identify::beats::beat_report`]); `None` otherwise.
    pub beats: Option<BeatReport>,
    /// LSCF: the fitted FRFs (LSFD) on the measured lines of the band, of
    /// the record's kind; `None` for a time record. JSON: `{frequencies_hz,
    /// outputs, kind, unit, values_si: [[[re, im] per output] per line]}`.
    #[serde(serialize_with = "crate::identify::freq::synthesized_json")]
    pub synthesized: Option<FrfRecord>,
}

impl IdentifyResult {
    /// A result holding `modes` of `channels` alone (an empty diagram, no
    /// beats): modes identified elsewhere, or a model's own, to compare a
    /// model with ([`crate::facade::Study::compare`]) or update it from.
    pub fn from_modes(method: Method, modes: Vec<IdentifiedMode>, channels: Vec<String>) -> Self {
        Self {
            method,
            modes,
            diagram: StabilisationDiagram::default(),
            channels,
            beats: None,
            synthesized: None,
        }
    }
}

/// Identifies the modes of `measurement`.
///
/// # Errors
/// See the module's `# Errors`.
pub fn identify(measurement: &Measurement, options: &IdentifyOptions) -> Result<IdentifyResult> {
    if let Some((low_hz, high_hz)) = options.band_hz {
        if !(low_hz.is_finite() && high_hz.is_finite() && 0.0 <= low_hz && low_hz < high_hz) {
            return Err(IdentifyError::InvalidBand { low_hz, high_hz }.into());
        }
    }
    match (measurement, options.method) {
        (Measurement::Time(record), None | Some(Method::Era)) => {
            time::identify(record, Method::Era, options)
        }
        (Measurement::Time(record), Some(Method::SsiCov)) => {
            time::identify(record, Method::SsiCov, options)
        }
        (Measurement::Time(_), Some(method @ Method::Lscf)) => {
            Err(IdentifyError::MethodNotForMeasurement {
                method: method.name(),
                measurement: "time records",
                allowed: "era, ssi-cov",
            }
            .into())
        }
        (Measurement::Frf(_), Some(method @ (Method::Era | Method::SsiCov))) => {
            Err(IdentifyError::MethodNotForMeasurement {
                method: method.name(),
                measurement: "FRFs",
                allowed: "lscf",
            }
            .into())
        }
        (Measurement::Frf(record), None | Some(Method::Lscf)) => {
            lscf::identify_frf(record, options)
        }
    }
}
