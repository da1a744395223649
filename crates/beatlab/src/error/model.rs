//! Errors of the model layer: a model file, or a value given with it
//! (overrides, quantities with units, expressions, initial conditions,
//! options), that cannot be used. Every variant names the field and the
//! offending value and, for a closed set of names, the closest valid one.

use super::{Shown, Suggestion};

/// `line L, column C: ` (or nothing).
fn at_line_column(position: Option<(usize, usize)>) -> String {
    position.map_or_else(String::new, |(l, c)| format!("line {l}, column {c}: "))
}

/// A model, or a value given with it, that cannot be used.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// The model text is not valid TOML.
    #[error("model is not valid TOML: {}{message}", at_line_column(*.position))]
    Syntax {
        /// 1-based line and column (in characters) of the problem, if known.
        position: Option<(usize, usize)>,
        /// What is wrong (the TOML parser's message, without its snippet).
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
    /// An energy expression names something that is neither a parameter,
    /// a coordinate nor a velocity.
    #[error("unknown name `{name}` in {field}{suggestion}; names: {allowed}")]
    UnknownName {
        /// The name as written.
        name: String,
        /// Where it was used.
        field: String,
        /// The closest name.
        suggestion: Suggestion,
        /// Parameters, coordinates and velocities (`x1'`), comma separated.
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
    #[error("{field} = {} is not finite; every number must be finite", Shown(*.value))]
    NonFinite {
        /// The field.
        field: String,
        /// The value.
        value: f64,
    },
    /// An inertia element (mass or rotary inertia) that is not positive.
    #[error("{element}: inertia value = {} must be > 0 (kg or kg·m²)", Shown(*.value))]
    NonPositiveInertia {
        /// The element (`[[inertia]] "m1"`).
        element: String,
        /// The value.
        value: f64,
    },
    /// A spring with negative stiffness.
    #[error("{element}: spring value = {} must be ≥ 0 (N/m or N·m/rad)", Shown(*.value))]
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
        "{matrix} matrix is not symmetric: entry ({row},{col}) = {} but ({col},{row}) = {}",
        Shown(*.a_ij),
        Shown(*.a_ji)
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
    /// A `NAME=VALUE` override that cannot be applied.
    #[error("override \"{text}\": {reason}")]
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
    /// A kinetic energy (or dissipation function) that is not a quadratic
    /// form ½ q̇ᵀ A(q) q̇ in the velocities.
    #[error("{field} = \"{expression}\": {problem}; it must be ½ q̇ᵀ A(q) q̇, a quadratic form in the velocities whose coefficients may depend on the coordinates")]
    NotQuadratic {
        /// `kinetic` or `dissipation`.
        field: &'static str,
        /// The expression (abbreviated).
        expression: String,
        /// What is wrong, naming the coordinate.
        problem: String,
    },
    /// A given equilibrium where ∂U/∂q does not vanish.
    #[error("equilibrium: ∂U/∂{coordinate} = {} at {at}, not 0 ({}); correct the value or write equilibrium = \"solve\"", Shown(*.derivative), allowed_gradient(coordinate, *.tolerance, *.relative))]
    NotAnEquilibrium {
        /// The coordinate whose derivative does not vanish.
        coordinate: String,
        /// ∂U/∂q there (N or N·m).
        derivative: f64,
        /// The point, `x1 = 0.1, x2 = 0`.
        at: String,
        /// The largest |∂U/∂q| accepted.
        tolerance: f64,
        /// The relative tolerance behind it.
        relative: f64,
    },
    /// An equilibrium at which K = ∂²U/∂q² is not positive semidefinite.
    #[error("the equilibrium {at} is unstable: K = ∂²U/∂q∂q there has the negative eigenvalue {min_eigenvalue:.6e} (tolerance {tolerance:.3e}); small motions about it grow instead of oscillating")]
    UnstableEquilibrium {
        /// The point, `theta = 3.14159`.
        at: String,
        /// The smallest eigenvalue of K.
        min_eigenvalue: f64,
        /// The rigid-body tolerance it was compared with.
        tolerance: f64,
    },
}

/// What [`ModelError::NotAnEquilibrium`] allows: `allowed: |∂U/∂x| ≤ tol, …`,
/// or, where the terms of ∂U/∂x overflow (a tolerance of ∞ or NaN), that
/// they do; never a limit of NaN or ∞.
fn allowed_gradient(coordinate: &str, tolerance: f64, relative: f64) -> String {
    if tolerance.is_finite() {
        format!(
            "allowed: |∂U/∂{coordinate}| ≤ {tolerance:.3e}, {} of the size of its terms",
            Shown(relative)
        )
    } else {
        format!("∂U/∂{coordinate} and the size of its terms are not finite there: the arithmetic overflows")
    }
}
