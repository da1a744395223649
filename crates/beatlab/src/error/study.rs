//! Errors of the study layer: ranges, sweeps and maps that cannot be set
//! up. No command-line words: the CLI adds the option that gave the text.

use super::Shown;

/// A parametric study that cannot be set up.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// A `NAME=START:STOP:COUNT` range that cannot be read.
    #[error("range \"{text}\": {reason}")]
    BadRange {
        /// The text as given.
        text: String,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// A range with fewer than two points.
    #[error("{name}: COUNT = {count} must be at least 2")]
    RangeCount {
        /// The parameter.
        name: String,
        /// The count given.
        count: usize,
    },
    /// A range whose ends coincide.
    #[error("{name}: START = STOP = {} (SI); a range needs two different ends", Shown(*.value))]
    EmptyRange {
        /// The parameter.
        name: String,
        /// The common value, SI.
        value: f64,
    },
    /// A logarithmic range with an end ≤ 0.
    #[error("{name}: a log-spaced range needs START > 0 and STOP > 0 (SI), got START = {}, STOP = {}", Shown(*.start), Shown(*.stop))]
    LogRangeNotPositive {
        /// The parameter.
        name: String,
        /// START, SI.
        start: f64,
        /// STOP, SI.
        stop: f64,
    },
    /// A study with more points than allowed.
    #[error("{what} has {points} points, more than the limit of {limit}; use fewer points")]
    TooManyPoints {
        /// What (`sweep of c1`, `map c1 × c2`).
        what: String,
        /// The number of points asked for.
        points: u64,
        /// The limit.
        limit: usize,
    },
    /// A block of map rows that is empty or past the last row.
    #[error("rows {start}..{stop} of a map with {rows} rows: expected 0 ≤ start < stop ≤ {rows}")]
    BadRows {
        /// First row asked for.
        start: usize,
        /// One past the last row asked for.
        stop: usize,
        /// Rows of the map.
        rows: usize,
    },
    /// A study that needs more degrees of freedom than the model has.
    #[error("{what} needs at least {needed} degrees of freedom; model `{model}` has {found}")]
    TooFewDof {
        /// What needs them.
        what: String,
        /// The model.
        model: String,
        /// How many are needed.
        needed: usize,
        /// How many the model has.
        found: usize,
    },
    /// A damped quantity asked of a model without damping.
    #[error("{quantity} needs a damped model; model `{model}` has no dampers, damping matrix, Rayleigh, modal or hysteretic damping")]
    NotDamped {
        /// The quantity (`zeta1`, …).
        quantity: &'static str,
        /// The model.
        model: String,
    },
    /// An output unit of frequency asked of a quantity that is not one.
    #[error("--units {unit} applies to frequencies, but {quantity} is {what}; give --units with omega1, omega2, separation, frequency1, frequency2 or beat-frequency")]
    NotAFrequency {
        /// The quantity (`beat-period`, …).
        quantity: &'static str,
        /// What it is instead (`a time (s)`).
        what: &'static str,
        /// The unit asked for (`rpm`).
        unit: &'static str,
    },
    /// ζᵢ of a damped mode that does not have one at a point.
    #[error("damped mode {mode} has no damping ratio here: {why}")]
    NoDampingRatio {
        /// The damped mode (1-based).
        mode: usize,
        /// Why (a rigid-body mode, or the pair split into real poles).
        why: &'static str,
    },
    /// A map whose two axes are the same parameter.
    #[error("both axes are `{name}`; a map needs two different parameters")]
    SameAxis {
        /// The parameter.
        name: String,
    },
    /// A range used with a model other than the one it was built for.
    #[error("the range of `{parameter}` was built for another model: parameter {index} of model `{model}` is `{found}`")]
    RangeNotOfModel {
        /// The range's parameter.
        parameter: String,
        /// Its index in the model it was built for.
        index: usize,
        /// The model it was used with.
        model: String,
        /// That model's parameter at the index (or `(none)`).
        found: String,
    },
}
