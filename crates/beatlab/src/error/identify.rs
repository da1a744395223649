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
    /// LSCF asked of a time record.
    #[error("lscf fits measured FRFs; this measurement is a time record (use era or ssi-cov)")]
    LscfNeedsFrf,
    // --- beats and updating (update) ---
}
