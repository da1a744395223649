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
//! The time column ([`time_column`]) is the one named `t` or `time` (any
//! case), its unit in brackets (`t [ms]`, `Time [s]`) or after an
//! underscore (`t_s`, `time_ms`, `T_us`: a unit of time; `t_x` is a channel),
//! seconds without one. A header with two such columns is refused: which
//! one holds the times is not for the reader to guess.
//!
//! # Errors
//! [`IdentifyError::RecordUnit`] (an unknown unit, or one of another
//! dimension), [`IdentifyError::RecordDuplicateColumn`],
//! [`IdentifyError::RecordColumn`] (two time columns, or a time column
//! with a unit in its name and another in brackets).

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

/// The names of the time column, case aside.
pub const TIME_NAMES: [&str; 2] = ["t", "time"];

/// What the reader accepts as a time column, for messages.
pub const TIME_SPELLINGS: &str =
    "t or time (any case), with its unit in brackets (t [ms]) or after an underscore (t_s, time_ms)";

/// Whether `column` is a time column, with the unit its name gives:
/// `Some(None)` for seconds (`t`, `Time`), `Some(Some("ms"))` for `t_ms`
/// (the unit after `_` must be of a time), `None` for a channel.
pub fn time_column(column: &Column) -> Option<Option<String>> {
    let lower = column.name.to_lowercase();
    if TIME_NAMES.contains(&lower.as_str()) {
        return Some(None);
    }
    let (base, unit) = column.name.split_once('_')?;
    let is_time = parse_quantity("t", &format!("1 {unit}"), None)
        .is_ok_and(|q| q.dimension == Some(Dimension::TIME));
    (TIME_NAMES.contains(&base.to_lowercase().as_str()) && is_time).then(|| Some(unit.into()))
}

/// The index of `columns`' time column, if any, and its unit (in the name
/// or in brackets; `None`: seconds).
///
/// # Errors
/// [`IdentifyError::RecordColumn`] for two time columns, or a unit both in
/// the name and in brackets (`line` is the header's).
pub fn find_time_column(
    file: &Path,
    line: usize,
    columns: &[Column],
) -> Result<Option<(usize, Option<String>)>> {
    let found: Vec<(usize, Option<String>)> = columns
        .iter()
        .enumerate()
        .filter_map(|(j, c)| time_column(c).map(|u| (j, u)))
        .collect();
    let shown = |j: usize| match &columns[j].unit {
        Some(u) => format!("{} [{u}]", columns[j].name),
        None => columns[j].name.clone(),
    };
    // `beatlab simulate`'s response.csv has `t` and its energies T, U, E:
    // the measurement-like file is the one to identify.
    let energies = ["T", "U", "E"].map(|e| columns.iter().any(|c| c.name == e));
    let hint = if energies.iter().all(|&e| e) {
        "; T, U, E look like the energies of `beatlab simulate`'s response.csv: \
         identify the measurement.csv of `simulate --sensors` (e.g. --sensors x1,x2), \
         or keep only t and the motion columns"
    } else {
        ""
    };
    let bad = |column: usize, found: String| IdentifyError::RecordColumn {
        file: file.to_path_buf(),
        line,
        column: column + 1,
        found,
        expected: format!("one time column: {TIME_SPELLINGS}; rename the others{hint}"),
    };
    match found.as_slice() {
        [] => Ok(None),
        [(j, named)] => match (named, &columns[*j].unit) {
            (Some(a), Some(b)) => Err(bad(
                *j,
                format!(
                    "the time column {:?} gives two units, {a} and [{b}]",
                    shown(*j)
                ),
            )
            .into()),
            (a, b) => Ok(Some((*j, a.clone().or_else(|| b.clone())))),
        },
        [(a, _), (b, _), ..] => Err(bad(
            *b,
            format!(
                "two time columns: column {} {:?} and column {} {:?}",
                a + 1,
                shown(*a),
                b + 1,
                shown(*b)
            ),
        )
        .into()),
    }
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
