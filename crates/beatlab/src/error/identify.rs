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
    // --- frequency domain (freq) ---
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
