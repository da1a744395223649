//! [`identify`]: a measurement ([`Measurement`]: time records or FRFs) →
//! the stabilisation diagram, the physical modes, the beat period; and,
//! with a model, [`Study::compare`] and [`Study::update`] (issue 30).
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

use crate::error::Result;
pub use crate::identify::freq::{LscfFit, LscfOptions};
pub use crate::identify::record::{FrfRecord, TimeRecord};
pub use crate::identify::time::Orders;
pub use crate::identify::{
    DiagramPole, IdentifiedMode, Method, OrderPoles, PoleStatus, StabilisationDiagram, Uncertainty,
    UncertaintySource,
};
use serde::Serialize;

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
    /// The band (low, high), Hz: LSCF fits only the lines inside it and
    /// keeps only poles inside it. Default `None`: every line.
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
    /// LSCF: the fitted FRFs (LSFD) on the measured lines of the band, of
    /// the record's kind; `None` for a time record. JSON: `{frequencies_hz,
    /// outputs, kind, unit, values_si: [[[re, im] per output] per line]}`.
    #[serde(serialize_with = "crate::identify::freq::synthesized_json")]
    pub synthesized: Option<FrfRecord>,
}

/// Identifies the modes of `measurement`.
///
/// # Errors
/// See the module's `# Errors`.
pub fn identify(measurement: &Measurement, options: &IdentifyOptions) -> Result<IdentifyResult> {
    match (options.method, measurement) {
        (Some(Method::Lscf) | None, Measurement::Frf(record)) => {
            lscf::identify_frf(record, options)
        }
        (Some(Method::Lscf), Measurement::Time(_)) => {
            Err(crate::error::IdentifyError::LscfNeedsFrf.into())
        }
        _ => unimplemented!("helper time: dispatch"),
    }
}
