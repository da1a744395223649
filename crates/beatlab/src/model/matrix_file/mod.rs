//! Readers of square real matrices from files: Matrix Market (`.mtx`,
//! `.mm`) and NumPy (`.npy`).
//!
//! # Contract
//!
//! - **Formats.** [`read_matrix`] chooses the reader by the file's extension
//!   (case-insensitive): `.mtx` and `.mm` are Matrix Market
//!   ([`parse_matrix_market`]: `coordinate` or `array`, field `real`,
//!   `double` or `integer`, symmetry `general` or `symmetric`), `.npy` is
//!   NumPy ([`parse_npy`]: versions 1.0, 2.0 and 3.0, little-endian `<f8`,
//!   `<f4`, `<i8` or `<i4`, C or Fortran order, 2-D). Any other extension
//!   is refused, naming the allowed ones. Formats are described in each
//!   reader's module.
//! - **Shape.** The matrix must be square, 1 ≤ n ≤ [`MAX_DIM`]; a coordinate
//!   file holds at most [`MAX_ENTRIES`] entries. Sizes are checked against
//!   the limits and against the file's length before anything is allocated,
//!   so a header claiming 10¹² entries is an error, not an abort.
//! - **Symmetry.** A file declared symmetric stores the lower triangle; it is
//!   expanded to both triangles (the diagonal once), so the matrix is exactly
//!   symmetric (`read_matrix_declared` says so, and the model does not check
//!   it again). Nothing is checked or assumed about the symmetry of a
//!   `general` file or of a `.npy` array: a caller that needs a symmetric M
//!   or K checks it.
//! - **Values.** Every value must be finite (NaN and ±∞ are refused, with
//!   their place). Integers are converted to the nearest f64 (exact up to
//!   2⁵³). There are no units in these formats: the values are whatever the
//!   file holds, which beatlab takes to be SI (kg, N/m, …).
//! - **Result.** Coordinate files give [`MatrixData::Sparse`]: 0-based
//!   triplets sorted by row, then column, each position once (duplicates in
//!   the file are summed, in file order, as scipy does; explicit zeros are
//!   kept). Array files and `.npy` give [`MatrixData::Dense`], row-major
//!   whatever the order in the file.
//!
//! # Errors
//!
//! Every failure is a [`MatrixFileError`] naming the file and, for Matrix
//! Market, the 1-based line and its text (for `.npy`, the byte offset): I/O,
//! unknown extension, bad or unsupported header, missing or bad size line,
//! non-square or too large matrices, too few or too many entries, indices
//! out of range, non-numeric or non-finite values, entries in the upper
//! triangle of a symmetric file, unsupported dtypes, wrong data length.
//! No input makes the readers panic.

mod mtx;
mod mtx_parallel;
mod npy;

pub use mtx::parse_matrix_market;
pub use npy::parse_npy;

use crate::error::MatrixFileError;
use std::path::Path;

/// The largest dimension n read (10⁸).
pub const MAX_DIM: usize = 100_000_000;

/// The most entries a coordinate file may announce (10⁹).
pub const MAX_ENTRIES: usize = 1_000_000_000;

/// The largest n that [`MatrixData::to_dense`] expands: the dense limit of
/// the whole crate ([`super::MAX_DENSE_DOF`], one rule).
pub const MAX_DENSE_DIM: usize = super::MAX_DENSE_DOF;

/// The extensions [`read_matrix`] reads, for messages.
pub const ALLOWED_EXTENSIONS: &str = ".mtx, .mm (Matrix Market), .npy (NumPy)";

/// A square matrix read from a file: dense row-major, or sparse coordinate
/// triplets.
#[derive(Debug, Clone, PartialEq)]
pub enum MatrixData {
    /// Every value, row-major: entry (i, j) is `values[i * n + j]`.
    Dense {
        /// The dimension.
        n: usize,
        /// n² values, row-major.
        values: Vec<f64>,
    },
    /// Entry (rows\[k\], cols\[k\]) is values\[k\] (0-based); all others are 0.
    /// As read, sorted by row then column, each position at most once.
    Sparse {
        /// The dimension.
        n: usize,
        /// 0-based row of each entry.
        rows: Vec<usize>,
        /// 0-based column of each entry.
        cols: Vec<usize>,
        /// The values.
        values: Vec<f64>,
    },
}

impl MatrixData {
    /// The dimension n of the n × n matrix.
    pub fn dim(&self) -> usize {
        match self {
            MatrixData::Dense { n, .. } | MatrixData::Sparse { n, .. } => *n,
        }
    }

    /// The number of non-zeros: for [`MatrixData::Sparse`] the stored
    /// entries (explicit zeros included, like scipy's `nnz`), for
    /// [`MatrixData::Dense`] the values that are not 0.
    pub fn nnz(&self) -> usize {
        match self {
            MatrixData::Dense { values, .. } => values.iter().filter(|v| **v != 0.0).count(),
            MatrixData::Sparse { values, .. } => values.len(),
        }
    }

    /// Whether the matrix is stored sparse.
    pub fn is_sparse(&self) -> bool {
        matches!(self, MatrixData::Sparse { .. })
    }

    /// The n² values, row-major (sparse entries at the same position are
    /// summed); `None` if n > [`MAX_DENSE_DIM`], or if the data is
    /// inconsistent (lengths that differ, an index ≥ n), which a reader
    /// never returns.
    pub fn to_dense(&self) -> Option<Vec<f64>> {
        let n = self.dim();
        if n > MAX_DENSE_DIM {
            return None;
        }
        match self {
            MatrixData::Dense { values, .. } => (values.len() == n * n).then(|| values.clone()),
            MatrixData::Sparse {
                rows, cols, values, ..
            } => {
                if rows.len() != values.len() || cols.len() != values.len() {
                    return None;
                }
                let mut dense = vec![0.0; n * n];
                for ((&i, &j), &v) in rows.iter().zip(cols).zip(values) {
                    if i >= n || j >= n {
                        return None;
                    }
                    dense[i * n + j] += v;
                }
                Some(dense)
            }
        }
    }

    /// Whether A = Aᵀ exactly (no tolerance; `false` for a dense matrix of
    /// the wrong length). Sparse matrices are compared entry by entry
    /// without expanding them, in the form the readers return (each
    /// position once); explicit zeros match absent entries.
    pub fn is_symmetric(&self) -> bool {
        match self {
            MatrixData::Dense { n, values } => {
                let n = *n;
                values.len() == n * n
                    && (0..n).all(|i| (0..i).all(|j| values[i * n + j] == values[j * n + i]))
            }
            MatrixData::Sparse {
                rows, cols, values, ..
            } => {
                let mut upper: Vec<(usize, usize, f64)> = Vec::new();
                let mut lower: Vec<(usize, usize, f64)> = Vec::new();
                for ((&i, &j), &v) in rows.iter().zip(cols).zip(values) {
                    match i.cmp(&j) {
                        std::cmp::Ordering::Less => upper.push((j, i, v)),
                        std::cmp::Ordering::Greater => lower.push((i, j, v)),
                        std::cmp::Ordering::Equal => {}
                    }
                }
                let key = |t: &(usize, usize, f64)| (t.0, t.1);
                upper.sort_by_key(key);
                lower.sort_by_key(key);
                upper.retain(|t| t.2 != 0.0);
                lower.retain(|t| t.2 != 0.0);
                upper == lower
            }
        }
    }
}

/// Reads a square matrix from `path`, the format chosen by the extension:
/// `.mtx` or `.mm` → [`parse_matrix_market`], `.npy` → [`parse_npy`].
///
/// # Errors
/// [`MatrixFileError::Extension`] for any other extension,
/// [`MatrixFileError::Io`] if the file cannot be read, and the readers'
/// errors (see the module documentation).
pub fn read_matrix(path: &Path) -> Result<MatrixData, MatrixFileError> {
    read_matrix_declared(path).map(|(data, _)| data)
}

/// [`read_matrix`], and whether the file declares the matrix symmetric
/// (Matrix Market `symmetric`: then it is exactly symmetric, by
/// construction), so that a caller need not check it again.
///
/// # Errors
/// As [`read_matrix`].
pub(crate) fn read_matrix_declared(path: &Path) -> Result<(MatrixData, bool), MatrixFileError> {
    let shown = path.display().to_string();
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    type Parse = fn(&[u8], &str) -> Result<(MatrixData, bool), MatrixFileError>;
    let parse: Parse = match ext.as_str() {
        "mtx" | "mm" => mtx::parse_declared,
        "npy" => |bytes, shown| parse_npy(bytes, shown).map(|data| (data, false)),
        _ => {
            return Err(MatrixFileError::Extension {
                path: shown,
                found: path
                    .extension()
                    .map(|e| format!(".{}", e.to_string_lossy()))
                    .unwrap_or_default(),
                allowed: ALLOWED_EXTENSIONS,
            })
        }
    };
    let bytes = std::fs::read(path).map_err(|source| MatrixFileError::Io {
        path: shown.clone(),
        source,
    })?;
    parse(&bytes, &shown)
}

/// `text` trimmed and cut to 80 characters (with `…`), for messages.
pub(crate) fn abbreviate(text: &str) -> String {
    const MAX: usize = 80;
    let text = text.trim();
    match text.char_indices().nth(MAX) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
}

/// Sorts 0-based triplets (every index < n), with the mirror image of each
/// off-diagonal one if `mirror`, by row, then column, and sums entries at
/// the same position in their input order: the form of [`MatrixData::Sparse`].
/// Triplets already in that form are returned as they are.
pub(crate) fn canonical_sparse(
    n: usize,
    rows: Vec<usize>,
    cols: Vec<usize>,
    values: Vec<f64>,
    mirror: bool,
) -> MatrixData {
    let key = |k: usize| (rows[k], cols[k]);
    if !mirror && (1..values.len()).all(|k| key(k - 1) < key(k)) {
        return MatrixData::Sparse {
            n,
            rows,
            cols,
            values,
        };
    }
    let mut len = values.len();
    if mirror {
        len += rows.iter().zip(&cols).filter(|(i, j)| i != j).count();
    }
    let mut out = Triplets::with_capacity(len);
    if n <= 2 * len + 1024 {
        // Counting sort by row (O(n + len)), then each row by column (stable).
        let mut start = vec![0usize; n + 1];
        each_entry(&rows, &cols, &values, mirror, |i, _, _| start[i + 1] += 1);
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut next = start[..n].to_vec();
        let mut placed = vec![(0usize, 0.0f64); len];
        each_entry(&rows, &cols, &values, mirror, |i, j, v| {
            placed[next[i]] = (j, v);
            next[i] += 1;
        });
        for i in 0..n {
            let row = &mut placed[start[i]..start[i + 1]];
            if !row.is_sorted_by_key(|t| t.0) {
                row.sort_by_key(|t| t.0);
            }
            for &(j, v) in row.iter() {
                out.push(i, j, v);
            }
        }
    } else {
        let mut sorted = Vec::with_capacity(len);
        each_entry(&rows, &cols, &values, mirror, |i, j, v| {
            sorted.push((i, j, v))
        });
        sorted.sort_by_key(|t| (t.0, t.1));
        for (i, j, v) in sorted {
            out.push(i, j, v);
        }
    }
    MatrixData::Sparse {
        n,
        rows: out.rows,
        cols: out.cols,
        values: out.values,
    }
}

/// f(i, j, v) for every entry, then for its mirror image (j, i, v) if
/// `mirror` and i ≠ j, in input order.
#[inline(always)]
fn each_entry(
    rows: &[usize],
    cols: &[usize],
    values: &[f64],
    mirror: bool,
    mut f: impl FnMut(usize, usize, f64),
) {
    for ((&i, &j), &v) in rows.iter().zip(cols).zip(values) {
        f(i, j, v);
        if mirror && i != j {
            f(j, i, v);
        }
    }
}

/// The row-major n × n matrix from Matrix Market array-format values: column-major n²
/// values, or the lower triangle column by column if symmetric.
pub(crate) fn dense_from_columns(n: usize, symmetric: bool, values: &[f64]) -> Vec<f64> {
    let mut dense = vec![0.0; n * n];
    let mut k = 0;
    for j in 0..n {
        for i in if symmetric { j } else { 0 }..n {
            dense[i * n + j] = values[k];
            if symmetric {
                dense[j * n + i] = values[k];
            }
            k += 1;
        }
    }
    dense
}

/// Triplets being built in sorted order, summing repeated positions.
struct Triplets {
    rows: Vec<usize>,
    cols: Vec<usize>,
    values: Vec<f64>,
}

impl Triplets {
    fn with_capacity(len: usize) -> Self {
        Self {
            rows: Vec::with_capacity(len),
            cols: Vec::with_capacity(len),
            values: Vec::with_capacity(len),
        }
    }

    /// Appends (i, j, v), or adds v to the last entry if it is at (i, j).
    fn push(&mut self, i: usize, j: usize, v: f64) {
        match self.values.last_mut() {
            Some(last) if self.rows.last() == Some(&i) && self.cols.last() == Some(&j) => {
                *last += v
            }
            _ => {
                self.rows.push(i);
                self.cols.push(j);
                self.values.push(v);
            }
        }
    }
}

#[cfg(test)]
mod tests;
