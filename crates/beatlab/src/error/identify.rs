//! Errors of identification ([`crate::identify`]): records that cannot be
//! read or trusted, and fits that find no physical mode. No command-line
//! words: the CLI adds the option or argument that gave the value.
//!
//! Sections by owner (issue 30): records (`io`), time domain (`time`),
//! frequency domain (`freq`), beats and updating (`update`). Add variants at
//! the end of your own section.

use std::path::PathBuf;

/// How a record's positions are counted in messages: CSV files by line and
/// column, arrays (`.npy`, in-memory samples) by sample and channel; both
/// 1-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RecordLayout {
    /// A CSV file: `line L, column C` (the header is a line).
    Csv,
    /// An array of samples × channels: `sample K, channel J`.
    Array,
}

/// `line L, column C` or `sample K, channel J`.
fn place(layout: RecordLayout, line: usize, column: usize) -> String {
    match layout {
        RecordLayout::Csv => format!("line {line}, column {column}"),
        RecordLayout::Array => format!("sample {line}, channel {column}"),
    }
}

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
    /// A record file with no data: no header line, or no row after it.
    #[error("{}: {what}", file.display())]
    RecordEmpty {
        /// The file.
        file: PathBuf,
        /// What is missing (`no header line`, `no data row after the header`).
        what: &'static str,
    },
    /// A CSV row with more or fewer cells than the header has columns.
    #[error("{}: line {line}: {found} cells, but the header (line {header_line}) has {expected} columns; every row must have one cell per column", file.display())]
    RecordRagged {
        /// The file.
        file: PathBuf,
        /// 1-based line of the row.
        line: usize,
        /// 1-based line of the header.
        header_line: usize,
        /// Cells in the row.
        found: usize,
        /// Columns of the header.
        expected: usize,
    },
    /// A column name given twice in the header.
    #[error("{}: line {line}, column {column}: the column {name:?} is also column {first}; each column name must be unique", file.display())]
    RecordDuplicateColumn {
        /// The file.
        file: PathBuf,
        /// 1-based line of the header.
        line: usize,
        /// 1-based column of the second occurrence.
        column: usize,
        /// The name (without its unit).
        name: String,
        /// 1-based column of the first occurrence.
        first: usize,
    },
    /// A header without a column the format needs, or with one it does not
    /// know.
    #[error("{}: line {line}, column {column}: {found}; allowed: {expected}", file.display())]
    RecordColumn {
        /// The file.
        file: PathBuf,
        /// 1-based line of the header.
        line: usize,
        /// 1-based column (of the offending column; the header's last + 1 when one is missing).
        column: usize,
        /// What the header has (or lacks).
        found: String,
        /// What the format allows there.
        expected: String,
    },
    /// A NaN or an infinity where a sample or a value belongs.
    #[error("{}: {}: {value} is not finite; every sample must be a finite number (a lost sample cannot be identified around: cut the record or repair it)", file.display(), place(*layout, *line, *column))]
    RecordNonFinite {
        /// The file.
        file: PathBuf,
        /// CSV lines or array rows.
        layout: RecordLayout,
        /// 1-based line (CSV) or sample (array).
        line: usize,
        /// 1-based column (CSV) or channel (array).
        column: usize,
        /// The value as written (`nan`, `inf`, `-inf`).
        value: String,
    },
    /// A time column whose samples are not uniformly spaced.
    #[error("{}: line {line}, column {column}: t = {found_s} s, but a uniform record has t = {expected_s} s there ({basis}): {deviation:.3} sample periods off, allowed at most {tolerance} of a period", file.display())]
    RecordSampling {
        /// The file.
        file: PathBuf,
        /// 1-based line of the sample.
        line: usize,
        /// 1-based column of `t`.
        column: usize,
        /// Its time, s.
        found_s: f64,
        /// The time of a uniform record there, s.
        expected_s: f64,
        /// |found − expected| in sample periods.
        deviation: f64,
        /// The tolerance in sample periods ([`crate::identify::record::SAMPLING_TOLERANCE`]).
        tolerance: f64,
        /// Where the uniform grid comes from (`from the first and last t`, `from the given rate`).
        basis: &'static str,
    },
    /// A channel held at its largest or smallest value for several samples:
    /// the sensor or the recorder saturated.
    #[error("{}: {}: channel {channel:?} stays at its {extreme} value {value} for {run} consecutive samples; a run of {limit} or more samples at a channel's extreme is taken as clipping (saturated sensor or range): re-record with a larger range, or cut the record", file.display(), place(*layout, *line, *column))]
    RecordClipped {
        /// The file.
        file: PathBuf,
        /// CSV lines or array rows.
        layout: RecordLayout,
        /// 1-based line (CSV) or sample (array) of the run's first sample.
        line: usize,
        /// 1-based column (CSV) or channel (array).
        column: usize,
        /// The channel's name.
        channel: String,
        /// `largest` or `smallest`.
        extreme: &'static str,
        /// The value held.
        value: f64,
        /// The run's length, samples.
        run: usize,
        /// The shortest run taken as clipping ([`crate::identify::record::CLIP_RUN`]).
        limit: usize,
    },
    /// A record with too few samples (or an FRF with too few lines) for
    /// what is asked of it.
    #[error("{what} has {found}, but {needed} are needed: {why}")]
    RecordTooShort {
        /// `the record` (or the file).
        what: String,
        /// How many samples (lines) it has, with the word.
        found: String,
        /// How many are needed, with the word.
        needed: String,
        /// The rule.
        why: String,
    },
    /// FRF lines whose frequencies do not strictly increase from ≥ 0.
    #[error("{}: line {line}, column {column}: f = {found}{}; the frequencies must be ≥ 0 and strictly increasing", file.display(), previous.map_or(String::new(), |p| format!(" after f = {p}")))]
    RecordFrequencies {
        /// The file.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column of the frequency.
        column: usize,
        /// The frequency there, in the column's unit.
        found: f64,
        /// The frequency of the line before (`None` on the first line).
        previous: Option<f64>,
    },
    /// A unit in a header (or given for the channels) that is not one of a
    /// channel or of time.
    #[error("{}: column {column} ({name:?}): {problem}; allowed: {expected}", file.display())]
    RecordUnit {
        /// The file.
        file: PathBuf,
        /// 1-based column (0: the unit given by option for every channel).
        column: usize,
        /// The column's name as written.
        name: String,
        /// What is wrong with its unit.
        problem: String,
        /// What is allowed.
        expected: &'static str,
    },
    /// A reading option that does not fit the file.
    #[error("{}: {option} = {value}: {problem}", file.display())]
    RecordOption {
        /// The file.
        file: PathBuf,
        /// The option (`rate_hz`, `kind`, `units`).
        option: &'static str,
        /// Its value.
        value: String,
        /// Why it does not fit.
        problem: String,
    },
    /// A `.npy` record that is not a float64 array of shape (samples,) or
    /// (samples, channels).
    #[error("{}: byte {offset}: {reason}", file.display())]
    RecordNpy {
        /// The file.
        file: PathBuf,
        /// Byte offset of the problem.
        offset: usize,
        /// What is wrong, and what is allowed.
        reason: String,
    },
    /// A sensor or the noise of a simulated measurement that cannot be made.
    #[error("{what}: {problem}; allowed: {expected}")]
    Sensor {
        /// The option refused: `sensors` or `noise_snr_db`.
        option: &'static str,
        /// The sensor (`sensor "x9"`) or the option (`noise_snr_db = nan`).
        what: String,
        /// What is wrong.
        problem: &'static str,
        /// What is allowed.
        expected: String,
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
    HankelTooShort {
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
