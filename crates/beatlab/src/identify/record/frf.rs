//! Measured FRFs from a CSV: a frequency column and, per output, its real
//! and imaginary parts or its magnitude and phase.
//!
//! The header is recognised by its names ([`FREQUENCY_COLUMNS`] and the
//! suffixes [`Part`]): `f_hz` (or `f_rad_s`, `f_rpm`, `f_cpm`, converted
//! into Hz), then for each output `NAME_re,NAME_im` or
//! `NAME_abs,NAME_phase_deg` (H = |H|·e^{iφ}, φ in degrees), in any order;
//! outputs are listed in the order of their first column. An output with
//! all four (as `beatlab frf` writes them) is read from re/im, its abs/phase
//! ignored. Values are SI for the kind (m/N, m/(N·s), m/(N·s²)) unless a
//! value column names its unit in brackets, `x1_re [mm/N]`, `x1_abs [um/N]`,
//! `v1_re [mm/s/N]`: any unit of [`crate::units`] of the kind's dimension
//! ([`kind_dimensions`]: length, velocity or acceleration per force, or
//! their angular counterparts per moment), converted into SI by its
//! factor (`"1 mm/N"` is 0.001 m/N). Both columns of an output's pair give
//! a unit or neither (a unit on one only would read the other as SI: a
//! silent factor); the phase (degrees by its name) and the frequency column
//! (unit in its name) take none. `g` is the gram, not the standard gravity:
//! `[g/N]` is refused as a mass per force.
//!
//! # Errors
//! Those of [`super::table`]; [`IdentifyError::RecordDuplicateColumn`];
//! [`IdentifyError::RecordColumn`] (no or two frequency columns, a column
//! that is not `NAME_<part>`, an output without both parts of a pair);
//! [`IdentifyError::RecordFrequencies`] (not ≥ 0 and strictly increasing);
//! [`IdentifyError::RecordUnit`] (a unit not of the kind's dimension, on a
//! phase or frequency column, or on one part of a pair only).

use super::table::Table;
use super::FrfRecord;
use crate::error::{IdentifyError, Result};
use crate::frf::FrfKind;
use crate::linalg::Complex64;
use crate::units::{AngleCount, Dimension, FrequencyUnit};
use std::path::Path;

/// The frequency columns: `f_` and a [`FrequencyUnit::suffix`].
pub fn frequency_unit(name: &str) -> Option<FrequencyUnit> {
    let suffix = name.strip_prefix("f_")?;
    FrequencyUnit::ALL
        .into_iter()
        .find(|u| u.suffix() == suffix)
}

/// The names [`frequency_unit`] accepts, for messages.
pub const FREQUENCY_COLUMNS: &str = "f_hz, f_rad_s, f_rpm, f_cpm";

/// A part of an output's value, by its column suffix.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// `_re`: Re H.
    Re,
    /// `_im`: Im H.
    Im,
    /// `_abs`: |H|.
    Abs,
    /// `_phase_deg`: arg H, degrees.
    PhaseDeg,
}

impl Part {
    /// Every part, as the suffixes are tried.
    pub const ALL: [Self; 4] = [Self::Re, Self::Im, Self::Abs, Self::PhaseDeg];

    /// Its column suffix.
    pub fn suffix(self) -> &'static str {
        match self {
            Self::Re => "_re",
            Self::Im => "_im",
            Self::Abs => "_abs",
            Self::PhaseDeg => "_phase_deg",
        }
    }

    /// `(output, part)` of a column name, if it ends with a part's suffix.
    pub fn split(name: &str) -> Option<(&str, Self)> {
        Self::ALL.into_iter().find_map(|p| {
            name.strip_suffix(p.suffix())
                .filter(|o| !o.is_empty())
                .map(|o| (o, p))
        })
    }
}

/// Whether a header is an FRF's: it has a frequency column.
pub fn is_frf_header(header: &[String]) -> bool {
    header
        .iter()
        .any(|h| frequency_unit(&super::header::split(h).name).is_some())
}

/// The dimensions of an FRF value of `kind` for a force (or moment) input:
/// receptance m/N (rad/(N·m)), mobility m/(N·s) (rad/(N·m·s)), accelerance
/// m/(N·s²) (rad/(N·m·s²)); N = kg·m/s², angles dimensionless.
pub fn kind_dimensions(kind: FrfKind) -> [Dimension; 2] {
    let s = match kind {
        FrfKind::Receptance => 2,
        FrfKind::Mobility => 1,
        FrfKind::Accelerance => 0,
    };
    [Dimension::new(-1, 0, s), Dimension::new(-1, -2, s)]
}

/// What [`kind_dimensions`] allows, for messages.
fn kind_units(kind: FrfKind) -> &'static str {
    match kind {
        FrfKind::Receptance => "a receptance, displacement per force (m/N, mm/N, um/N, in/lbf) or rotation per moment (rad/N/m)",
        FrfKind::Mobility => "a mobility, velocity per force (m/s/N, mm/s/N, in/s/lbf) or angular velocity per moment (rad/s/N/m)",
        FrfKind::Accelerance => "an accelerance, acceleration per force (m/s^2/N, mm/s^2/N) or angular acceleration per moment (rad/s^2/N/m); g is the gram here, write m/s^2",
    }
}

/// One output's columns (0-based), by part.
#[derive(Debug, Default)]
struct Output<'a> {
    name: &'a str,
    parts: [Option<usize>; 4],
}

/// FRFs of `kind` from `table`, the CSV `file`.
///
/// # Errors
/// See the module documentation.
pub fn from_csv(file: &Path, table: &Table, kind: FrfKind) -> Result<FrfRecord> {
    let columns: Vec<super::header::Column> = table
        .header
        .iter()
        .map(|h| super::header::split(h))
        .collect();
    let names: Vec<&str> = columns.iter().map(|c| c.name.as_str()).collect();
    super::header::check_unique(file, table.header_line, &names)?;
    let column = |column: usize, found: String, expected: String| IdentifyError::RecordColumn {
        file: file.to_path_buf(),
        line: table.header_line,
        column,
        found,
        expected,
    };
    let mut freq: Option<(usize, FrequencyUnit)> = None;
    let mut outputs: Vec<Output<'_>> = Vec::new();
    for (j, name) in names.iter().enumerate() {
        if let Some(u) = frequency_unit(name) {
            if let Some((first, _)) = freq {
                return Err(column(
                    j + 1,
                    format!(
                        "a second frequency column {name:?} (the first is column {})",
                        first + 1
                    ),
                    format!("one frequency column, {FREQUENCY_COLUMNS}"),
                )
                .into());
            }
            freq = Some((j, u));
            continue;
        }
        let Some((output, part)) = Part::split(name) else {
            return Err(column(
                j + 1,
                format!("the column {name:?} is neither a frequency nor NAME_re, NAME_im, NAME_abs, NAME_phase_deg"),
                format!("{FREQUENCY_COLUMNS}, and per output NAME_re,NAME_im or NAME_abs,NAME_phase_deg"),
            )
            .into());
        };
        let at = match outputs.iter().position(|o| o.name == output) {
            Some(i) => i,
            None => {
                outputs.push(Output {
                    name: output,
                    ..Output::default()
                });
                outputs.len() - 1
            }
        };
        outputs[at].parts[part as usize] = Some(j);
    }
    let end = names.len() + 1;
    let Some((f_at, unit)) = freq else {
        return Err(column(
            end,
            format!("no frequency column in {:?}", table.header.join(",")),
            FREQUENCY_COLUMNS.to_string(),
        )
        .into());
    };
    if outputs.is_empty() {
        return Err(column(
            end,
            "no output column".into(),
            "per output NAME_re,NAME_im or NAME_abs,NAME_phase_deg".into(),
        )
        .into());
    }
    // Per output: the columns (re, im) or (abs, phase) it is read from.
    let mut pairs = Vec::with_capacity(outputs.len());
    for o in &outputs {
        let [re, im, abs, ph] = o.parts;
        let pair = match (re, im, abs, ph) {
            (Some(a), Some(b), _, _) => (a, b, Part::Re),
            (_, _, Some(a), Some(b)) => (a, b, Part::Abs),
            _ => {
                let has: Vec<&str> = Part::ALL
                    .into_iter()
                    .filter(|p| o.parts[*p as usize].is_some())
                    .map(Part::suffix)
                    .collect();
                let at = o.parts.iter().flatten().min().map_or(end, |j| j + 1);
                return Err(column(
                    at,
                    format!("the output {:?} has only {}", o.name, has.join(", ")),
                    format!("{0}_re and {0}_im, or {0}_abs and {0}_phase_deg", o.name),
                )
                .into());
            }
        };
        pairs.push(pair);
    }
    let factors = unit_factors(file, table, &columns, &pairs, (f_at, kind))?;
    let per_hz = unit.convert(1.0, AngleCount::Turns);
    let p = table.columns();
    let mut frequencies_hz = Vec::with_capacity(table.rows());
    let mut values = Vec::with_capacity(table.rows() * pairs.len());
    let mut previous: Option<f64> = None;
    for (row, &line) in table.values.chunks_exact(p).zip(&table.lines) {
        let f = row[f_at];
        if !(f >= 0.0 && previous.is_none_or(|before| f > before)) {
            return Err(IdentifyError::RecordFrequencies {
                file: file.to_path_buf(),
                line,
                column: f_at + 1,
                found: f,
                previous,
            }
            .into());
        }
        previous = Some(f);
        frequencies_hz.push(f / per_hz);
        values.extend(
            pairs
                .iter()
                .zip(&factors)
                .map(|(&(a, b, how), f)| match how {
                    Part::Re => Complex64::new(row[a], row[b]) * f,
                    _ => Complex64::from_polar(row[a] * f, row[b].to_radians()),
                }),
        );
    }
    Ok(FrfRecord {
        frequencies_hz,
        outputs: outputs.iter().map(|o| o.name.to_string()).collect(),
        kind,
        values,
    })
}

/// The SI factor of each output's pair (module doc); refuses a unit on the
/// frequency or a phase column, on one part of a pair only, or not of
/// `kind`'s dimension.
fn unit_factors(
    file: &Path,
    table: &Table,
    columns: &[super::header::Column],
    pairs: &[(usize, usize, Part)],
    (f_at, kind): (usize, FrfKind),
) -> Result<Vec<f64>> {
    let bad = |j: usize, problem: String, expected: &'static str| IdentifyError::RecordUnit {
        file: file.to_path_buf(),
        column: j + 1,
        name: table.header[j].trim().to_string(),
        problem,
        expected,
    };
    if let Some(u) = &columns[f_at].unit {
        return Err(bad(
            f_at,
            format!("[{u}] on the frequency column, whose unit is in its name"),
            "no unit in brackets: f_hz, f_rad_s, f_rpm, f_cpm",
        )
        .into());
    }
    let mut factors = Vec::with_capacity(pairs.len());
    for &(a, b, how) in pairs {
        let factor = match (how, &columns[a].unit, &columns[b].unit) {
            (Part::Re, None, None) | (Part::Abs, None, None) => 1.0,
            (Part::Abs, _, Some(u)) => {
                return Err(bad(
                    b,
                    format!("[{u}] on a phase column, in degrees by its name"),
                    "no unit on NAME_phase_deg",
                )
                .into())
            }
            (Part::Re, Some(ua), Some(ub)) => {
                let fa = super::header::factor(
                    file,
                    (a + 1, &table.header[a]),
                    ua,
                    &kind_dimensions(kind),
                    kind_units(kind),
                )?;
                let fb = super::header::factor(
                    file,
                    (b + 1, &table.header[b]),
                    ub,
                    &kind_dimensions(kind),
                    kind_units(kind),
                )?;
                if fa != fb {
                    return Err(bad(
                        b,
                        format!("[{ub}] differs from [{ua}] of the real part"),
                        "the same unit on NAME_re and NAME_im",
                    )
                    .into());
                }
                fa
            }
            (Part::Abs, Some(u), None) => super::header::factor(
                file,
                (a + 1, &table.header[a]),
                u,
                &kind_dimensions(kind),
                kind_units(kind),
            )?,
            (_, ua, _) => {
                let (j, other) = if ua.is_some() { (b, a) } else { (a, b) };
                return Err(bad(
                    j,
                    format!(
                        "no unit, but its pair {:?} has one (it would be read as SI)",
                        table.header[other].trim()
                    ),
                    "a unit on both NAME_re and NAME_im, or on neither (SI)",
                )
                .into());
            }
        };
        factors.push(factor);
    }
    Ok(factors)
}
