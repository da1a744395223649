//! The NumPy `.npy` reader
//! (<https://numpy.org/doc/stable/reference/generated/numpy.lib.format.html>).
//!
//! # Contract
//!
//! ```text
//! \x93NUMPY  MAJOR MINOR  HEADER_LEN  HEADER  DATA
//! HEADER_LEN  u16 little-endian (version 1.0), u32 (2.0 and 3.0)
//! HEADER      "{'descr': '<f8', 'fortran_order': False, 'shape': (n, n), }"
//!             a Python dict literal, padded with spaces and ended by '\n'
//! DATA        n² values, C order (row by row) or Fortran order (column by column)
//! ```
//!
//! - Versions 1.0, 2.0 and 3.0 (the header is read as ASCII/UTF-8; its
//!   padding and alignment are not checked, so files from any numpy and from
//!   [`crate::npy::NpyWriter`] are read).
//! - The dict must hold exactly `descr`, `fortran_order` and `shape`, keys in
//!   any order, quoted with `'` or `"`.
//! - dtype `<f8` (float64) as is; `<f4`, `<i8` and `<i4` are converted to
//!   f64 (`<f4` exactly, integers to the nearest f64, exact up to 2⁵³).
//!   Big-endian (`>f8`, …), object (`|O`), structured and every other dtype
//!   are refused, naming the allowed ones.
//! - The shape must be 2-D and square, 1 ≤ n ≤ [`MAX_DIM`]; the data must be
//!   exactly n² values long (checked before anything is allocated).
//! - `fortran_order` True or False: the result is [`MatrixData::Dense`],
//!   row-major either way. No symmetry is assumed or checked.
//! - Values are the file's numbers, taken as SI; they must be finite.
//!
//! # Errors
//!
//! A [`MatrixFileError`] naming the file and the byte offset of the problem:
//! [`MatrixFileError::NpyHeader`] (magic, version, truncated or malformed
//! dict, missing or unknown keys), [`MatrixFileError::NpyDtype`],
//! [`MatrixFileError::NpyShape`], [`MatrixFileError::NpyDataLength`],
//! [`MatrixFileError::NpyNonFinite`] (with the row and column).

use super::{abbreviate, MatrixData, MAX_DIM};
use crate::error::MatrixFileError;

/// The first bytes of every `.npy` file.
pub(super) const MAGIC: &[u8] = b"\x93NUMPY";

/// Refuses `head` (the first bytes of a file) unless it starts with
/// [`MAGIC`]: checked before the rest of the file is read.
///
/// # Errors
/// [`MatrixFileError::NpyHeader`] at byte 0.
pub(super) fn check_magic(head: &[u8], path: &str) -> Result<(), MatrixFileError> {
    if head.len() < MAGIC.len() || &head[..MAGIC.len()] != MAGIC {
        return Err(MatrixFileError::NpyHeader {
            path: path.to_string(),
            offset: 0,
            reason: "not a .npy file: it does not start with \\x93NUMPY".into(),
        });
    }
    Ok(())
}

/// The dtypes that are read (all little-endian).
#[derive(Clone, Copy)]
enum Dtype {
    F8,
    F4,
    I8,
    I4,
}

/// A value of the header dict: its text and its offset in the file.
#[derive(Clone, Copy)]
struct Item<'a> {
    text: &'a str,
    offset: usize,
}

/// Reads a `.npy` file's bytes; `path` names it in messages.
///
/// # Errors
/// See the module documentation.
pub fn parse_npy(bytes: &[u8], path: &str) -> Result<MatrixData, MatrixFileError> {
    let bad = |offset: usize, reason: String| MatrixFileError::NpyHeader {
        path: path.to_string(),
        offset,
        reason,
    };
    check_magic(bytes, path)?;
    let (start, len) = match bytes.get(6..8) {
        Some([1, 0]) => (
            10,
            bytes
                .get(8..10)
                .map(|b| u16::from_le_bytes([b[0], b[1]]) as usize),
        ),
        Some([2 | 3, 0]) => (
            12,
            bytes
                .get(8..12)
                .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize),
        ),
        Some([major, minor]) => {
            return Err(bad(
                6,
                format!("version {major}.{minor}; allowed: 1.0, 2.0, 3.0"),
            ))
        }
        _ => return Err(bad(6, "the file ends before the version".into())),
    };
    let len = len.ok_or_else(|| bad(8, "the file ends in the header length".into()))?;
    let end = start + len;
    let header = bytes.get(start..end).ok_or_else(|| {
        bad(
            start,
            format!(
                "the header of {len} bytes runs past the end of the file ({} bytes)",
                bytes.len()
            ),
        )
    })?;
    let header = std::str::from_utf8(header)
        .map_err(|e| bad(start + e.valid_up_to(), "the header is not text".into()))?;
    let [descr, fortran, shape] = dict(header, start, path)?;

    let descr_text = descr.text.trim_matches(|c| c == '\'' || c == '"');
    let quoted = descr.text.len() >= 2 && descr.text.starts_with(['\'', '"']);
    let dtype_err = |reason| MatrixFileError::NpyDtype {
        path: path.to_string(),
        offset: descr.offset,
        descr: abbreviate(descr.text),
        reason,
    };
    let dtype = match descr_text {
        "<f8" if quoted => Dtype::F8,
        "<f4" if quoted => Dtype::F4,
        "<i8" if quoted => Dtype::I8,
        "<i4" if quoted => Dtype::I4,
        _ if descr.text.starts_with('[') => {
            return Err(dtype_err(
                "a structured dtype (a list of fields); only plain numbers are read",
            ))
        }
        _ if !quoted => return Err(dtype_err("not a quoted dtype string")),
        d if d.starts_with('>') => return Err(dtype_err("big-endian data is not read")),
        d if d.trim_start_matches(['|', '<', '=']).starts_with('O') => {
            return Err(dtype_err(
                "object arrays (pickled Python objects) are not read",
            ))
        }
        _ => return Err(dtype_err("not one of the numeric dtypes that are read")),
    };
    let fortran_order = match fortran.text {
        "True" => true,
        "False" => false,
        other => {
            return Err(bad(
                fortran.offset,
                format!(
                    "fortran_order is `{}`; allowed: True, False",
                    abbreviate(other)
                ),
            ))
        }
    };
    let n = square(shape, path)?;
    let size = match dtype {
        Dtype::F8 | Dtype::I8 => 8,
        Dtype::F4 | Dtype::I4 => 4,
    };

    let found = (bytes.len() - end) as u64;
    let expected = (n as u64) * (n as u64) * size as u64; // n ≤ 10⁷: no overflow
    if found != expected {
        return Err(MatrixFileError::NpyDataLength {
            path: path.to_string(),
            offset: end,
            found,
            expected,
        });
    }
    let mut values = vec![0.0; n * n];
    for (k, chunk) in bytes[end..].chunks_exact(size).enumerate() {
        // `chunks_exact` gives `size` bytes: the fallbacks are never taken.
        let v = match dtype {
            Dtype::F8 => f64::from_le_bytes(chunk.try_into().unwrap_or([0; 8])),
            Dtype::F4 => f32::from_le_bytes(chunk.try_into().unwrap_or([0; 4])) as f64,
            Dtype::I8 => i64::from_le_bytes(chunk.try_into().unwrap_or([0; 8])) as f64,
            Dtype::I4 => i32::from_le_bytes(chunk.try_into().unwrap_or([0; 4])) as f64,
        };
        let (i, j) = if fortran_order {
            (k % n, k / n)
        } else {
            (k / n, k % n)
        };
        if !v.is_finite() {
            return Err(MatrixFileError::NpyNonFinite {
                path: path.to_string(),
                offset: end + k * size,
                row: i + 1,
                col: j + 1,
                value: v,
            });
        }
        values[i * n + j] = v;
    }
    Ok(MatrixData::Dense { n, values })
}

/// The dimension of a square 2-D `shape` tuple.
fn square(shape: Item<'_>, path: &str) -> Result<usize, MatrixFileError> {
    let err = |reason: String| MatrixFileError::NpyShape {
        path: path.to_string(),
        offset: shape.offset,
        shape: abbreviate(shape.text),
        reason,
    };
    let inner = shape
        .text
        .strip_prefix('(')
        .and_then(|s| s.strip_suffix(')'))
        .ok_or_else(|| err("it must be a tuple `(n, n)`".into()))?;
    let mut dims = [0u64; 2];
    let mut count = 0;
    for d in inner.split(',').map(str::trim).filter(|d| !d.is_empty()) {
        let v: u64 = d
            .trim_end_matches('L')
            .parse()
            .map_err(|_| err(format!("`{}` is not a non-negative integer", abbreviate(d))))?;
        if count < 2 {
            dims[count] = v;
        }
        count += 1;
    }
    if count != 2 {
        return Err(err(format!(
            "the array has {count} dimensions; a matrix file holds a 2-D array (n, n)"
        )));
    }
    if dims[0] != dims[1] {
        return Err(err(format!(
            "the array is {} × {}; only square matrices are read",
            dims[0], dims[1]
        )));
    }
    if dims[0] == 0 || dims[0] > MAX_DIM as u64 {
        return Err(err(format!("n = {}; allowed: 1 to {MAX_DIM}", dims[0])));
    }
    Ok(dims[0] as usize)
}

/// The `descr`, `fortran_order` and `shape` values of the header dict
/// `text`, which starts at byte `base` of the file.
fn dict<'a>(text: &'a str, base: usize, path: &str) -> Result<[Item<'a>; 3], MatrixFileError> {
    const KEYS: [&str; 3] = ["descr", "fortran_order", "shape"];
    let bad = |pos: usize, reason: String| MatrixFileError::NpyHeader {
        path: path.to_string(),
        offset: base + pos,
        reason,
    };
    let b = text.as_bytes();
    let skip = |mut p: usize| {
        while p < b.len() && b[p].is_ascii_whitespace() {
            p += 1;
        }
        p
    };
    let mut p = skip(0);
    if b.get(p) != Some(&b'{') {
        return Err(bad(p, "the header must be a dict `{'descr': …}`".into()));
    }
    p += 1;
    let mut found: [Option<Item<'a>>; 3] = [None; 3];
    loop {
        p = skip(p);
        if b.get(p) == Some(&b'}') {
            break;
        }
        let key_at = p;
        let key_end =
            literal_end(b, p).ok_or_else(|| bad(p, "expected a quoted key or `}`".into()))?;
        let key = &text[p + 1..key_end - 1];
        let slot = KEYS.iter().position(|k| *k == key).ok_or_else(|| {
            bad(
                key_at,
                format!(
                    "unknown key `{}`; the header holds exactly descr, fortran_order, shape",
                    abbreviate(key)
                ),
            )
        })?;
        p = skip(key_end);
        if b.get(p) != Some(&b':') {
            return Err(bad(p, format!("expected `:` after the key `{key}`")));
        }
        p = skip(p + 1);
        let value_at = p;
        p = value_end(b, p)
            .ok_or_else(|| bad(value_at, format!("unterminated value of `{key}`")))?;
        found[slot] = Some(Item {
            text: text[value_at..p].trim_end(),
            offset: base + value_at,
        });
        p = skip(p);
        match b.get(p) {
            Some(b',') => p += 1,
            Some(b'}') => {}
            _ => return Err(bad(p, "expected `,` or `}` after a value".into())),
        }
    }
    let mut items = [Item {
        text: "",
        offset: 0,
    }; 3];
    for (k, item) in found.into_iter().enumerate() {
        items[k] = item.ok_or_else(|| bad(p, format!("the key `{}` is missing", KEYS[k])))?;
    }
    Ok(items)
}

/// The end (exclusive) of the quoted string starting at `p`.
fn literal_end(b: &[u8], p: usize) -> Option<usize> {
    let quote = *b.get(p).filter(|q| **q == b'\'' || **q == b'"')?;
    let close = b[p + 1..].iter().position(|c| *c == quote)?;
    Some(p + close + 2)
}

/// The end (exclusive) of the value starting at `p`: a quoted string, a
/// bracketed `(…)` or `[…]` (nested), or a bare word up to `,` or `}`.
fn value_end(b: &[u8], p: usize) -> Option<usize> {
    match b.get(p)? {
        b'\'' | b'"' => literal_end(b, p),
        b'(' | b'[' => {
            let mut depth = 0usize;
            let mut q = p;
            while q < b.len() {
                match b[q] {
                    b'\'' | b'"' => q = literal_end(b, q)? - 1,
                    b'(' | b'[' => depth += 1,
                    b')' | b']' => {
                        depth -= 1;
                        if depth == 0 {
                            return Some(q + 1);
                        }
                    }
                    _ => {}
                }
                q += 1;
            }
            None
        }
        _ => Some(p + b[p..].iter().position(|c| *c == b',' || *c == b'}')?),
    }
}

#[cfg(test)]
#[path = "npy_tests.rs"]
mod tests;
