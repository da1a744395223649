//! Column names and their units: `x1`, `x1 [mm]`, `a1 [m/s^2]`, `t [ms]`.
//!
//! The convention: a name, then optionally its unit in square brackets at
//! the end. The unit is any expression of [`crate::units`] (`mm`, `m/s^2`,
//! `cm/s`, `in`, `deg`); its factor to SI is that of [`parse_quantity`]
//! (`"1 mm"` is 0.001 m), angles counted in radians. A channel's unit must be
//! of a length, velocity or acceleration, or of an angle, angular velocity
//! or angular acceleration ([`CHANNEL_DIMENSIONS`]); the time column's of a
//! time.
//!
//! # Errors
//! [`IdentifyError::RecordUnit`] (an unknown unit, or one of another
//! dimension), [`IdentifyError::RecordDuplicateColumn`].

use crate::error::{IdentifyError, Result};
use crate::units::{parse_quantity, AngleCount, Dimension};
use std::path::Path;

/// A header name split into its name and its unit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Column {
    /// The name, trimmed (`x1`).
    pub name: String,
    /// The unit inside `[…]`, trimmed, if any (`mm`).
    pub unit: Option<String>,
}

/// Splits `x1 [mm]` into `x1` and `mm`; a name without a trailing `[…]` has
/// no unit.
pub fn split(raw: &str) -> Column {
    let raw = raw.trim();
    if let Some(open) = raw.rfind('[') {
        if let Some(unit) = raw[open + 1..].strip_suffix(']') {
            return Column {
                name: raw[..open].trim().to_string(),
                unit: Some(unit.trim().to_string()),
            };
        }
    }
    Column {
        name: raw.to_string(),
        unit: None,
    }
}

/// The dimensions a channel's unit may have: length, velocity,
/// acceleration, and their angular counterparts (rad, rad/s, rad/s²).
pub const CHANNEL_DIMENSIONS: [Dimension; 6] = [
    Dimension::LENGTH,
    Dimension::VELOCITY,
    Dimension::new(0, 1, -2),
    Dimension::NONE,
    Dimension::FREQUENCY,
    Dimension::new(0, 0, -2),
];

/// What [`CHANNEL_DIMENSIONS`] allows, for messages.
const CHANNEL_UNITS: &str = "a unit of length, velocity or acceleration (m, mm, m/s, m/s^2, in/s, …) or of an angle, angular velocity or angular acceleration (rad, deg, rad/s, rad/s^2)";

/// The SI factor of `unit` in `dimensions`, angles in radians. `column` and
/// `name` place it in `file` (column 0: a unit given for every channel).
///
/// # Errors
/// [`IdentifyError::RecordUnit`].
pub fn factor(
    file: &Path,
    (column, name): (usize, &str),
    unit: &str,
    dimensions: &[Dimension],
    allowed: &'static str,
) -> Result<f64> {
    let bad = |problem: String| IdentifyError::RecordUnit {
        file: file.to_path_buf(),
        column,
        name: name.to_string(),
        problem,
        expected: allowed,
    };
    let q = parse_quantity(name, &format!("1 {unit}"), None).map_err(|e| bad(e.to_string()))?;
    match q.dimension {
        Some(d) if dimensions.contains(&d) => Ok(q.counted_in(AngleCount::Radians)),
        Some(d) => Err(bad(format!("[{unit}] is {}", d.describe())).into()),
        None => Err(bad(format!("[{unit}] is not a unit")).into()),
    }
}

/// The SI factor of a channel's unit ([`CHANNEL_DIMENSIONS`]).
///
/// # Errors
/// [`IdentifyError::RecordUnit`].
pub fn channel_factor(file: &Path, at: (usize, &str), unit: &str) -> Result<f64> {
    factor(file, at, unit, &CHANNEL_DIMENSIONS, CHANNEL_UNITS)
}

/// The factor to seconds of the time column's unit.
///
/// # Errors
/// [`IdentifyError::RecordUnit`].
pub fn time_factor(file: &Path, at: (usize, &str), unit: &str) -> Result<f64> {
    factor(
        file,
        at,
        unit,
        &[Dimension::TIME],
        "a unit of time (s, ms, us, min)",
    )
}

/// Refuses a name given twice (`line` is the header's).
///
/// # Errors
/// [`IdentifyError::RecordDuplicateColumn`].
pub fn check_unique(file: &Path, line: usize, names: &[&str]) -> Result<()> {
    let mut seen = std::collections::HashMap::with_capacity(names.len());
    for (j, name) in names.iter().enumerate() {
        if let Some(first) = seen.insert(*name, j + 1) {
            return Err(IdentifyError::RecordDuplicateColumn {
                file: file.to_path_buf(),
                line,
                column: j + 1,
                name: name.to_string(),
                first,
            }
            .into());
        }
    }
    Ok(())
}
