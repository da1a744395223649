//! The CSV layer of the record readers: a header line of names, then rows of
//! numbers, each cell a finite f64.
//!
//! Cells are separated by `,` and trimmed of blanks; a header name may be in
//! double quotes; empty lines and lines starting with `#` are skipped. Lines
//! end with `\n` or `\r\n`. Numbers are Rust's `f64` syntax (`1`, `-2.5e-3`,
//! `+4`); `nan`, `inf` and `infinity` are read and refused as non-finite.
//!
//! # Errors
//! [`IdentifyError::RecordEmpty`] (no header, or no row), [`IdentifyError::RecordRagged`],
//! [`IdentifyError::RecordCell`] (not a number), [`IdentifyError::RecordNonFinite`];
//! positions 1-based, as an editor shows them. A row is checked for its
//! cell count before its cells are read.

use crate::error::{IdentifyError, RecordLayout, Result};
use rayon::prelude::*;
use std::path::Path;

/// A CSV read into numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The header's names as written (trimmed, unquoted).
    pub header: Vec<String>,
    /// 1-based line of the header.
    pub header_line: usize,
    /// 1-based line of each row.
    pub lines: Vec<usize>,
    /// The cells, row-major: `values[k * header.len() + j]`.
    pub values: Vec<f64>,
}

impl Table {
    /// The number of columns.
    pub fn columns(&self) -> usize {
        self.header.len()
    }

    /// The number of rows.
    pub fn rows(&self) -> usize {
        self.lines.len()
    }

    /// Column `j` (a strided copy).
    pub fn column(&self, j: usize) -> Vec<f64> {
        self.values
            .iter()
            .skip(j)
            .step_by(self.columns())
            .copied()
            .collect()
    }
}

/// Whether a line carries nothing (empty, blank or a `#` comment).
fn skipped(line: &str) -> bool {
    let t = line.trim();
    t.is_empty() || t.starts_with('#')
}

/// Rows parsed by one parallel task.
const BLOCK_ROWS: usize = 4096;

/// Appends the `p` cells of `row` (at `line`; the header at `header_line`)
/// to `values`.
fn parse_row(
    file: &Path,
    (line, header_line): (usize, usize),
    row: &str,
    p: usize,
    values: &mut Vec<f64>,
) -> Result<()> {
    let found = row.split(',').count();
    if found != p {
        return Err(IdentifyError::RecordRagged {
            file: file.to_path_buf(),
            line,
            header_line,
            found,
            expected: p,
        }
        .into());
    }
    for (j, cell) in row.split(',').enumerate() {
        let cell = cell.trim();
        let v: f64 = cell.parse().map_err(|_| IdentifyError::RecordCell {
            file: file.to_path_buf(),
            line,
            column: j + 1,
            found: cell.to_string(),
            expected: "a number",
        })?;
        if !v.is_finite() {
            return Err(IdentifyError::RecordNonFinite {
                file: file.to_path_buf(),
                layout: RecordLayout::Csv,
                line,
                column: j + 1,
                value: cell.to_string(),
            }
            .into());
        }
        values.push(v);
    }
    Ok(())
}

/// Reads `text`, the contents of `file`.
///
/// # Errors
/// See the module documentation.
pub fn read(file: &Path, text: &str) -> Result<Table> {
    let mut numbered = text
        .split('\n')
        .enumerate()
        .map(|(i, l)| (i + 1, l.strip_suffix('\r').unwrap_or(l)))
        .filter(|(_, l)| !skipped(l));
    let Some((header_line, head)) = numbered.next() else {
        return Err(IdentifyError::RecordEmpty {
            file: file.to_path_buf(),
            what: "no header line (the file is empty or holds only comments)",
        }
        .into());
    };
    let header: Vec<String> = head
        .split(',')
        .map(|c| {
            let c = c.trim();
            c.strip_prefix('"')
                .and_then(|c| c.strip_suffix('"'))
                .unwrap_or(c)
                .trim()
                .to_string()
        })
        .collect();
    let p = header.len();
    // Rows are parsed in parallel blocks; each block stops at its first bad
    // row and the first block in file order with one reports it, so the
    // error is the one a sequential reader finds.
    let rows: Vec<(usize, &str)> = numbered.collect();
    let blocks: Vec<Result<Vec<f64>>> = rows
        .par_chunks(BLOCK_ROWS)
        .map(|block| {
            let mut values = Vec::with_capacity(block.len() * p);
            for &(line, row) in block {
                parse_row(file, (line, header_line), row, p, &mut values)?;
            }
            Ok(values)
        })
        .collect();
    let mut values = Vec::with_capacity(rows.len() * p);
    for block in blocks {
        values.extend(block?);
    }
    let lines: Vec<usize> = rows.iter().map(|(line, _)| *line).collect();
    if lines.is_empty() {
        return Err(IdentifyError::RecordEmpty {
            file: file.to_path_buf(),
            what: "no data row after the header",
        }
        .into());
    }
    Ok(Table {
        header,
        header_line,
        lines,
        values,
    })
}
