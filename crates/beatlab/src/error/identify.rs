//! Errors of identification ([`crate::identify`]): records that cannot be
//! read or trusted, and fits that find no physical mode. No command-line
//! words: the CLI adds the option or argument that gave the value.
//!
//! Sections by owner (issue 30): records (`io`), time domain (`time`),
//! frequency domain (`freq`), beats and updating (`update`). Add variants at
//! the end of your own section.

use std::path::PathBuf;

/// A measurement or an identification that cannot be used.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum IdentifyError {
    // --- records (io) ---
    /// A record file's cell that cannot be read.
    #[error("{}: line {line}, column {column}: {found:?} is not {expected}", file.display())]
    RecordCell {
        /// The file.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What the cell holds.
        found: String,
        /// What was expected there.
        expected: &'static str,
    },
    // --- time domain (time) ---
    /// No order of the diagram gave a stable, positively damped pole.
    #[error("no physical mode: no pole is stable across {orders} orders with positive damping")]
    NoPhysicalMode {
        /// How many orders were fitted.
        orders: usize,
    },
    /// Orders that cannot be fitted.
    #[error("orders: {field} = {value} is not allowed: {allowed}")]
    InvalidOrders {
        /// `min`, `max` or `step`.
        field: &'static str,
        /// The value given.
        value: usize,
        /// What is allowed.
        allowed: String,
    },
    /// A Hankel size that cannot be used.
    #[error("Hankel block rows = {value} with {channels} channels is not allowed: {allowed}")]
    BlockRows {
        /// The block rows r.
        value: usize,
        /// The record's channels.
        channels: usize,
        /// What is allowed.
        allowed: String,
    },
    /// A record too short for the Hankel matrix.
    #[error("the record has {samples} samples; {block_rows} Hankel block rows need at least {needed} (fewer orders or block rows, or a longer record)")]
    RecordTooShort {
        /// Samples in the record.
        samples: usize,
        /// Samples needed.
        needed: usize,
        /// The block rows r.
        block_rows: usize,
    },
    /// A decomposition that did not converge.
    #[error("the {what} did not converge (order {order})")]
    Decomposition {
        /// Which decomposition.
        what: &'static str,
        /// The model order.
        order: usize,
    },
    /// A frequency band that is not an interval of positive frequencies.
    #[error("band {low_hz}:{high_hz} Hz is not allowed: 0 ≤ low < high, both finite")]
    InvalidBand {
        /// Lower edge, Hz.
        low_hz: f64,
        /// Upper edge, Hz.
        high_hz: f64,
    },
    /// A method that does not apply to the measurement.
    #[error("method {method} does not apply to {measurement}; allowed: {allowed}")]
    MethodNotForMeasurement {
        /// The method asked for.
        method: &'static str,
        /// `time records` or `FRFs`.
        measurement: &'static str,
        /// The methods that apply.
        allowed: &'static str,
    },
    /// Identification from FRFs is not built in this version.
    #[error("identification from FRFs (lscf) is not available in this build")]
    FrfUnavailable,
    // --- frequency domain (freq) ---
    /// An LSCF option that does not fit the record.
    #[error("lscf: {field} = {value} does not fit: allowed {allowed}")]
    LscfOption {
        /// The option's field (`band_hz`, `orders`).
        field: &'static str,
        /// Its value (or what it selects).
        value: String,
        /// What is allowed.
        allowed: &'static str,
    },
    /// A frequency-domain fit that fails its self-check.
    #[error("lscf: {what} are not finite or fail their check (singular to working precision)")]
    FrfFit {
        /// What failed.
        what: &'static str,
    },
    // --- beats and updating (update) ---
    /// No channel of the measurement maps to a coordinate of the model.
    #[error("no channel of the measurement ({channels}) names a coordinate of the model ({coordinates}): name the channels as the coordinates, or map them (channel=coordinate)")]
    UnmappedChannels {
        /// The measurement's channels, comma-separated.
        channels: String,
        /// The model's coordinates, comma-separated.
        coordinates: String,
    },
    /// A channel map naming a channel or coordinate that does not exist.
    #[error("channel map: {kind} {name:?} does not exist; allowed: {allowed}")]
    ChannelMapName {
        /// `channel` or `coordinate`.
        kind: &'static str,
        /// The name given.
        name: String,
        /// The names that exist, comma-separated.
        allowed: String,
    },
    /// An identified mode whose frequency uncertainty cannot weigh it.
    #[error("identified mode {mode}: frequency σ {sigma_hz} Hz is not a positive finite number (updating weighs each mode by 1/σ)")]
    FrequencySigma {
        /// The mode, 1-based.
        mode: usize,
        /// σ, Hz.
        sigma_hz: f64,
    },
    /// Nothing identified to compare the model with.
    #[error("the identification has no mode to compare with the model")]
    NoIdentifiedMode,
}
