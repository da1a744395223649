//! Time records from a CSV (a `t` column, or a rate) or a `.npy` array of
//! shape (samples, channels) (with a rate), in SI.
//!
//! A CSV's channels are its columns other than the time column (`t`,
//! `time`, `t_s`, `time [ms]`, …: [`super::header::time_column`]), named by the header,
//! in the header's units ([`super::header`]) or, for a name without one, in
//! the unit given for every channel (`units`), else SI. A `.npy` holds
//! float64 (`<f8`, or `>f8`), C or Fortran order, of shape (samples,) (one
//! channel) or (samples, channels); its channels are named `ch1`, `ch2`, …
//! and are in `units` (else SI). The header is read by
//! [`crate::npy::read_header`], the crate's one `.npy` header reader.
//!
//! # Errors
//! Those of [`super::table`], [`super::header`] and [`super::checks`];
//! [`IdentifyError::RecordColumn`] (no channel), [`IdentifyError::RecordOption`]
//! (no rate for a record without times, a rate that is not > 0),
//! [`IdentifyError::RecordNpy`], [`IdentifyError::RecordNonFinite`].

use super::checks::{self, ClipCheck, Positions};
use super::header::{self, Column};
use super::table::Table;
use super::TimeRecord;
use crate::error::{IdentifyError, RecordLayout, Result};
use std::path::Path;

/// How to read a time record: the options of [`from_csv`] and [`from_npy`].
#[derive(Debug, Clone, Copy, Default)]
pub struct TimeReading<'a> {
    /// The sampling rate, Hz: required without a `t` column.
    pub rate_hz: Option<f64>,
    /// The unit of every channel whose header gives none.
    pub units: Option<&'a str>,
    /// Whether clipped channels are refused.
    pub clipping: ClipCheck,
}

/// Refuses a rate that is not finite and > 0.
fn check_rate(file: &Path, rate: f64) -> Result<f64> {
    if rate.is_finite() && rate > 0.0 {
        return Ok(rate);
    }
    Err(IdentifyError::RecordOption {
        file: file.to_path_buf(),
        option: "rate_hz",
        value: rate.to_string(),
        problem: "a sampling rate must be a finite number > 0 (Hz)".into(),
    }
    .into())
}

/// The rate a record without times needs.
fn required_rate(file: &Path, rate: Option<f64>, what: &str) -> Result<f64> {
    match rate {
        Some(r) => check_rate(file, r),
        None => Err(IdentifyError::RecordOption {
            file: file.to_path_buf(),
            option: "rate_hz",
            value: "none".into(),
            problem: format!("{what} has no times: give its sampling rate (Hz)"),
        }
        .into()),
    }
}

/// The SI factor of `unit` given for every channel (1 without one).
fn option_factor(file: &Path, units: Option<&str>) -> Result<f64> {
    units.map_or(Ok(1.0), |u| header::channel_factor(file, (0, "units"), u))
}

/// A time record from `table`, the CSV `file`.
///
/// # Errors
/// See the module documentation.
pub fn from_csv(file: &Path, table: &Table, reading: TimeReading<'_>) -> Result<TimeRecord> {
    let columns: Vec<Column> = table.header.iter().map(|h| header::split(h)).collect();
    let names: Vec<&str> = columns.iter().map(|c| c.name.as_str()).collect();
    header::check_unique(file, table.header_line, &names)?;
    let time = header::find_time_column(file, table.header_line, &columns)?;
    let t_at = time.as_ref().map(|(j, _)| *j);
    let channel_at: Vec<usize> = (0..columns.len()).filter(|j| Some(*j) != t_at).collect();
    if channel_at.is_empty() {
        return Err(IdentifyError::RecordColumn {
            file: file.to_path_buf(),
            line: table.header_line,
            column: columns.len() + 1,
            found: format!("the header {:?} has no channel", table.header.join(",")),
            expected: "a time column `t` (optional) and one column per channel".into(),
        }
        .into());
    }
    let rate_hz = match t_at {
        Some(j) => {
            let factor = match time.as_ref().and_then(|(_, u)| u.as_ref()) {
                Some(u) => header::time_factor(file, (j + 1, &table.header[j]), u)?,
                None => 1.0,
            };
            let t: Vec<f64> = table.column(j).iter().map(|v| v * factor).collect();
            let given = reading.rate_hz.map(|r| check_rate(file, r)).transpose()?;
            checks::uniform_rate(file, &t, (&table.lines, j + 1), given)?
        }
        None => required_rate(
            file,
            reading.rate_hz,
            "a CSV without a time column (t, time, t_s, t [ms], …)",
        )?,
    };
    let default = option_factor(file, reading.units)?;
    let factors = channel_at
        .iter()
        .map(|&j| match &columns[j].unit {
            Some(u) => header::channel_factor(file, (j + 1, &table.header[j]), u),
            None => Ok(default),
        })
        .collect::<Result<Vec<f64>>>()?;
    let p = table.columns();
    let mut data = Vec::with_capacity(table.rows() * channel_at.len());
    for row in table.values.chunks_exact(p) {
        data.extend(channel_at.iter().zip(&factors).map(|(&j, f)| row[j] * f));
    }
    let record = TimeRecord {
        rate_hz,
        channels: channel_at.iter().map(|&j| names[j].to_string()).collect(),
        data,
    };
    if reading.clipping == ClipCheck::Refuse {
        let cols: Vec<usize> = channel_at.iter().map(|j| j + 1).collect();
        let at = Positions {
            layout: RecordLayout::Csv,
            lines: Some(&table.lines),
            columns: &cols,
        };
        checks::check_clipping(&record, file, at)?;
    }
    Ok(record)
}

/// A time record from the bytes of the `.npy` file `file`.
///
/// # Errors
/// See the module documentation.
pub fn from_npy(file: &Path, bytes: &[u8], reading: TimeReading<'_>) -> Result<TimeRecord> {
    let bad = |offset: usize, reason: String| IdentifyError::RecordNpy {
        file: file.to_path_buf(),
        offset,
        reason,
    };
    let h = crate::npy::read_header(bytes).map_err(|e| bad(e.offset, e.reason))?;
    let little = match h.descr.text.trim_matches(['\'', '"']) {
        "<f8" => true,
        ">f8" => false,
        d => {
            return Err(bad(
                h.descr.offset,
                format!("dtype {d}; allowed: float64 (<f8, >f8)"),
            )
            .into())
        }
    };
    let fortran = match h.fortran_order.text {
        "False" => false,
        "True" => true,
        o => {
            return Err(bad(
                h.fortran_order.offset,
                format!("fortran_order {o}; allowed: True, False"),
            )
            .into())
        }
    };
    let dims: Option<Vec<usize>> = h
        .shape
        .text
        .strip_prefix('(')
        .and_then(|s| s.strip_suffix(')'))
        .map(|s| {
            s.split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .map(|s| s.parse().ok())
                .collect::<Option<Vec<usize>>>()
        })
        .unwrap_or(None);
    let (n, p) = match dims.as_deref() {
        Some([n]) => (*n, 1),
        Some([n, p]) => (*n, *p),
        _ => {
            return Err(bad(
                h.shape.offset,
                format!(
                    "shape {}; allowed: (samples,) or (samples, channels)",
                    h.shape.text
                ),
            )
            .into())
        }
    };
    let body = &bytes[h.data_offset..];
    let expected = n.checked_mul(p).and_then(|c| c.checked_mul(8));
    if expected != Some(body.len()) || n == 0 || p == 0 {
        return Err(bad(
            h.data_offset,
            format!(
                "{} data bytes for the shape {} of float64 ({n}·{p}·8 bytes expected, at least one sample and one channel)",
                body.len(),
                h.shape.text
            ),
        )
        .into());
    }
    let rate_hz = required_rate(file, reading.rate_hz, "a .npy array")?;
    let factor = option_factor(file, reading.units)?;
    let value = |i: usize| {
        let b: [u8; 8] = body[8 * i..8 * i + 8].try_into().expect("8 bytes");
        if little {
            f64::from_le_bytes(b)
        } else {
            f64::from_be_bytes(b)
        }
    };
    let mut data = Vec::with_capacity(n * p);
    for k in 0..n {
        for j in 0..p {
            let v = value(if fortran { j * n + k } else { k * p + j });
            if !v.is_finite() {
                return Err(IdentifyError::RecordNonFinite {
                    file: file.to_path_buf(),
                    layout: RecordLayout::Array,
                    line: k + 1,
                    column: j + 1,
                    value: v.to_string(),
                }
                .into());
            }
            data.push(v * factor);
        }
    }
    let record = TimeRecord {
        rate_hz,
        channels: (1..=p).map(|j| format!("ch{j}")).collect(),
        data,
    };
    if reading.clipping == ClipCheck::Refuse {
        let cols: Vec<usize> = (1..=p).collect();
        let at = Positions {
            layout: RecordLayout::Array,
            lines: None,
            columns: &cols,
        };
        checks::check_clipping(&record, file, at)?;
    }
    Ok(record)
}

/// A time record from samples in memory (row-major, `channels` names),
/// checked as a file's: finite, not clipped. `source` names it in messages.
///
/// # Errors
/// [`IdentifyError::RecordEmpty`], [`IdentifyError::RecordOption`] (a length
/// that is not a whole number of rows, a rate that is not > 0),
/// [`IdentifyError::RecordNonFinite`], [`IdentifyError::RecordClipped`].
pub fn from_samples(
    source: &Path,
    data: Vec<f64>,
    channels: Vec<String>,
    rate_hz: f64,
    clipping: ClipCheck,
) -> Result<TimeRecord> {
    let p = channels.len();
    if p == 0 || data.is_empty() {
        return Err(IdentifyError::RecordEmpty {
            file: source.to_path_buf(),
            what: "no channel or no sample",
        }
        .into());
    }
    if !data.len().is_multiple_of(p) {
        return Err(IdentifyError::RecordOption {
            file: source.to_path_buf(),
            option: "data",
            value: format!("{} values", data.len()),
            problem: format!("not a whole number of rows of {p} channels"),
        }
        .into());
    }
    let rate_hz = check_rate(source, rate_hz)?;
    if let Some(i) = data.iter().position(|v| !v.is_finite()) {
        return Err(IdentifyError::RecordNonFinite {
            file: source.to_path_buf(),
            layout: RecordLayout::Array,
            line: i / p + 1,
            column: i % p + 1,
            value: data[i].to_string(),
        }
        .into());
    }
    let record = TimeRecord {
        rate_hz,
        channels,
        data,
    };
    if clipping == ClipCheck::Refuse {
        let cols: Vec<usize> = (1..=p).collect();
        let at = Positions {
            layout: RecordLayout::Array,
            lines: None,
            columns: &cols,
        };
        checks::check_clipping(&record, source, at)?;
    }
    Ok(record)
}
