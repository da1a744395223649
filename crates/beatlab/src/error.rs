//! The library's one error type.
//!
//! Every variant carries the offending name and value and, where the input
//! came from a closed set (keys, parameters, coordinates, units, presets), the
//! closest valid name, so that a message can be acted on without reading the
//! source. The CLI maps every variant to exit status 2.

use std::fmt;

/// Result alias used throughout beatlab.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// A suggestion rendered as `; did you mean `x`?` (or nothing).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Suggestion(pub Option<String>);

impl fmt::Display for Suggestion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            Some(s) => write!(f, "; did you mean `{s}`?"),
            None => Ok(()),
        }
    }
}

impl Suggestion {
    /// The closest of `candidates` to `name`: the smallest edit distance (at
    /// most one edit per three characters, and at least one), ties broken by
    /// Jaro–Winkler similarity; or a candidate with similarity ≥ 0.85.
    pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Self {
        let allowed_edits = (name.chars().count() / 3).max(1);
        let best = candidates
            .into_iter()
            .map(|c| {
                (
                    strsim::levenshtein(name, c),
                    strsim::jaro_winkler(name, c),
                    c,
                )
            })
            .filter(|(d, jw, _)| *d <= allowed_edits || *jw >= 0.85)
            .min_by(|a, b| a.0.cmp(&b.0).then(b.1.total_cmp(&a.1)));
        Suggestion(best.map(|(_, _, c)| c.to_string()))
    }
}

/// Everything that can go wrong in beatlab.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// The model text is not valid TOML.
    #[error("model is not valid TOML: {message}")]
    Syntax {
        /// The TOML parser's message (with line and column).
        message: String,
    },
    /// A key that the schema does not know.
    #[error("unknown key `{key}` in {section}{suggestion}; allowed keys: {allowed}")]
    UnknownKey {
        /// Where the key stands (`model`, `[[spring]] #2`, ...).
        section: String,
        /// The key as written.
        key: String,
        /// The closest allowed key.
        suggestion: Suggestion,
        /// Every allowed key, comma separated.
        allowed: String,
    },
    /// A required key is absent.
    #[error("missing key `{key}` in {section}")]
    MissingKey {
        /// Where it was expected.
        section: String,
        /// The key.
        key: String,
    },
    /// A value has the wrong TOML type or shape.
    #[error("`{field}` must be {expected}, found {found}")]
    WrongType {
        /// The field.
        field: String,
        /// What is allowed.
        expected: String,
        /// What was given.
        found: String,
    },
    /// An expression or parameter names a parameter that does not exist.
    #[error("unknown parameter `{name}` in {field}{suggestion}; parameters: {allowed}")]
    UnknownParameter {
        /// The name as written.
        name: String,
        /// Where it was used.
        field: String,
        /// The closest parameter.
        suggestion: Suggestion,
        /// All parameters, comma separated (or `(none)`).
        allowed: String,
    },
    /// A map names a coordinate that does not exist.
    #[error("unknown coordinate `{name}` in {field}{suggestion}; coordinates: {allowed}")]
    UnknownCoordinate {
        /// The name as written.
        name: String,
        /// Where it was used.
        field: String,
        /// The closest coordinate.
        suggestion: Suggestion,
        /// All coordinates, comma separated.
        allowed: String,
    },
    /// A unit that beatlab does not know.
    #[error("unknown unit `{unit}` in {field} = \"{text}\"{suggestion}; known units: {allowed}")]
    UnknownUnit {
        /// The field the quantity was given for.
        field: String,
        /// The whole text.
        text: String,
        /// The unit symbol that was not recognised.
        unit: String,
        /// The closest known unit.
        suggestion: Suggestion,
        /// The known unit symbols.
        allowed: String,
    },
    /// A quantity of the wrong physical dimension.
    #[error("{field} = \"{text}\" is {found}, but {field} must be {expected}")]
    WrongDimension {
        /// The field.
        field: String,
        /// The text as given.
        text: String,
        /// The expected dimension (e.g. `a time (s)`).
        expected: String,
        /// The dimension found.
        found: String,
    },
    /// A quantity or number that could not be read.
    #[error("{field} = \"{text}\" is not a number{hint}")]
    InvalidNumber {
        /// The field.
        field: String,
        /// The text.
        text: String,
        /// What is allowed.
        hint: String,
    },
    /// An arithmetic expression that does not parse.
    #[error("{field}: cannot parse expression \"{expr}\" at column {column}: {message}")]
    Expression {
        /// The field holding the expression.
        field: String,
        /// The expression.
        expr: String,
        /// 1-based column of the problem.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// A value that is NaN or infinite.
    #[error("{field} = {value} is not finite; every number must be finite")]
    NonFinite {
        /// The field.
        field: String,
        /// The value.
        value: f64,
    },
    /// An inertia element (mass or rotary inertia) that is not positive.
    #[error("{element}: inertia value = {value} must be > 0 (kg or kg·m²)")]
    NonPositiveInertia {
        /// The element (`[[inertia]] "m1"`).
        element: String,
        /// The value.
        value: f64,
    },
    /// A spring with negative stiffness.
    #[error("{element}: spring value = {value} must be ≥ 0 (N/m or N·m/rad)")]
    NegativeStiffness {
        /// The element.
        element: String,
        /// The value.
        value: f64,
    },
    /// A name given twice.
    #[error("{kind} `{name}` is defined twice")]
    Duplicate {
        /// What kind of name.
        kind: &'static str,
        /// The name.
        name: String,
    },
    /// A name that is reserved or malformed.
    #[error("{kind} name `{name}` is not allowed: {reason}")]
    InvalidName {
        /// What kind of name.
        kind: &'static str,
        /// The name.
        name: String,
        /// Why.
        reason: String,
    },
    /// A model without coordinates or without any inertia.
    #[error("{what}")]
    EmptyModel {
        /// What is missing.
        what: String,
    },
    /// A matrix or vector of the wrong size.
    #[error("{field} has {found} {what}, expected {expected}")]
    WrongLength {
        /// The field.
        field: String,
        /// Rows, entries, components.
        what: &'static str,
        /// How many were given.
        found: usize,
        /// How many are needed.
        expected: usize,
    },
    /// A matrix that should be symmetric and is not.
    #[error(
        "{matrix} matrix is not symmetric: entry ({row},{col}) = {a_ij} but ({col},{row}) = {a_ji}"
    )]
    NotSymmetric {
        /// `mass` or `stiffness`.
        matrix: &'static str,
        /// 1-based row.
        row: usize,
        /// 1-based column.
        col: usize,
        /// The (row, col) entry.
        a_ij: f64,
        /// The (col, row) entry.
        a_ji: f64,
    },
    /// The mass matrix is not positive definite.
    #[error("mass matrix is not positive definite (smallest eigenvalue {min_eigenvalue:.6e} kg); every coordinate needs inertia")]
    MassNotPositiveDefinite {
        /// The smallest eigenvalue of M.
        min_eigenvalue: f64,
    },
    /// The stiffness matrix has a negative eigenvalue.
    #[error("stiffness matrix is not positive semidefinite (smallest eigenvalue {min_eigenvalue:.6e}, tolerance {tolerance:.3e}): the model is statically unstable")]
    StiffnessIndefinite {
        /// The smallest eigenvalue of K.
        min_eigenvalue: f64,
        /// How negative an eigenvalue may be and still count as zero.
        tolerance: f64,
    },
    /// A generalised eigenvalue k² that is clearly negative.
    #[error("mode {index}: eigenvalue k² = {eigenvalue:.6e} rad²/s² is negative beyond rounding (tolerance {tolerance:.3e}): the model is unstable")]
    NegativeEigenvalue {
        /// 1-based mode index.
        index: usize,
        /// The eigenvalue, rad²/s².
        eigenvalue: f64,
        /// The rounding tolerance it exceeded.
        tolerance: f64,
    },
    /// The mass matrix is too ill-conditioned for trustworthy results.
    #[error("mass matrix condition number {condition:.3e} exceeds {limit:.0e}: results would have too few correct digits")]
    IllConditioned {
        /// The 2-norm condition number of M.
        condition: f64,
        /// The limit.
        limit: f64,
    },
    /// A self-check on a computed result failed; the numbers are withheld.
    #[error("self-check failed: {check} = {value:.3e} exceeds tolerance {tolerance:.3e}; results withheld")]
    SelfCheckFailed {
        /// Which check.
        check: &'static str,
        /// Its value.
        value: f64,
        /// The tolerance it had to meet.
        tolerance: f64,
    },
    /// The eigen solver reported a failure.
    #[error("eigen solver failed: {message}")]
    Solver {
        /// The solver's message.
        message: String,
    },
    /// A `NAME=VALUE` override that cannot be applied.
    #[error("--set \"{text}\": {reason}")]
    BadOverride {
        /// The text as given.
        text: String,
        /// Why.
        reason: String,
    },
    /// A preset name that does not exist (and is not a file).
    #[error("model `{name}` is neither a file nor a preset{suggestion}; presets: {allowed}")]
    UnknownPreset {
        /// The name.
        name: String,
        /// The closest preset.
        suggestion: Suggestion,
        /// All presets.
        allowed: String,
    },
    /// A value outside its allowed range.
    #[error("{field} = {value} is out of range: {allowed}")]
    OutOfRange {
        /// The field.
        field: String,
        /// The value, as text.
        value: String,
        /// The allowed range.
        allowed: String,
    },
    /// A `NAME=START:STOP:COUNT` range that cannot be read.
    #[error("{flag} \"{text}\": {reason}")]
    BadRange {
        /// The option (`--param`, `--x`, `--y`).
        flag: String,
        /// The text as given.
        text: String,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// A range with fewer than two points.
    #[error("{flag} {name}: COUNT = {count} must be at least 2")]
    RangeCount {
        /// The option.
        flag: String,
        /// The parameter.
        name: String,
        /// The count given.
        count: usize,
    },
    /// A range whose ends coincide.
    #[error("{flag} {name}: START = STOP = {value} (SI); a range needs two different ends")]
    EmptyRange {
        /// The option.
        flag: String,
        /// The parameter.
        name: String,
        /// The common value, SI.
        value: f64,
    },
    /// A logarithmic range with an end ≤ 0.
    #[error("{flag} {name}: a log-spaced range needs START > 0 and STOP > 0 (SI), got START = {start}, STOP = {stop}")]
    LogRangeNotPositive {
        /// The option.
        flag: String,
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
    /// A map whose two axes are the same parameter.
    #[error("--x and --y are both `{name}`; a map needs two different parameters")]
    SameAxis {
        /// The parameter.
        name: String,
    },
    /// An error at one point of a sweep or map.
    #[error("at {point}: {cause}")]
    AtPoint {
        /// The point, e.g. `c1 = 500, c2 = 750`.
        point: String,
        /// What went wrong there.
        cause: Box<Error>,
    },
}

/// Joins names with `, ` for messages; `(none)` if empty.
pub(crate) fn join_names<'a>(names: impl IntoIterator<Item = &'a str>) -> String {
    let v: Vec<&str> = names.into_iter().collect();
    if v.is_empty() {
        "(none)".to_string()
    } else {
        v.join(", ")
    }
}
