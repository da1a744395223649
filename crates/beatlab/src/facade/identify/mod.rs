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

mod read;

pub use read::{ClipCheck, ReadOptions, CLIP_RUN, SAMPLING_TOLERANCE};

use crate::error::Result;
pub use crate::identify::record::{FrfRecord, TimeRecord};
pub use crate::identify::time::Orders;
pub use crate::identify::{
    DiagramPole, IdentifiedMode, Method, OrderPoles, PoleStatus, StabilisationDiagram, Uncertainty,
    UncertaintySource,
};
use serde::Serialize;

mod spectrum;
pub use spectrum::{MeasuredSpectrum, SpectrumOf};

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
}

/// Identifies the modes of `measurement`.
///
/// # Errors
/// See the module's `# Errors`.
pub fn identify(measurement: &Measurement, options: &IdentifyOptions) -> Result<IdentifyResult> {
    let _ = (measurement, options);
    unimplemented!("helpers time/freq: dispatch")
}
