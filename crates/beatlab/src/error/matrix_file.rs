//! Errors of the matrix-file readers ([`crate::model::matrix_file`]): a
//! Matrix Market (`.mtx`, `.mm`) or NumPy (`.npy`) file that cannot be read
//! as one finite square real matrix.
//!
//! Every variant names the file. Text formats also carry the 1-based line
//! and the offending text (abbreviated to 80 characters); `.npy` variants
//! carry the byte offset of the problem. Messages say what is allowed.

/// `extension `.x`` (or `no extension`).
fn extension(found: &str) -> String {
    if found.is_empty() {
        "no extension".to_string()
    } else {
        format!("extension `{found}`")
    }
}

/// A matrix file that cannot be read as a finite square real matrix.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MatrixFileError {
    /// The file could not be read.
    #[error("{path}")]
    Io {
        /// The file.
        path: String,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// A file name whose extension names no format that can be read.
    #[error(
        "{path}: cannot tell the matrix format from the name ({}); allowed: {allowed}",
        extension(found)
    )]
    Extension {
        /// The file.
        path: String,
        /// The extension as given (empty if none).
        found: String,
        /// The extensions that are read.
        allowed: &'static str,
    },
    /// A Matrix Market file that is not UTF-8 text.
    #[error("{path}, line {line}: the file is not UTF-8 text (invalid byte at offset {offset})")]
    NotText {
        /// The file.
        path: String,
        /// 1-based line of the first invalid byte.
        line: usize,
        /// Byte offset of the first invalid byte.
        offset: usize,
    },
    /// A malformed `%%MatrixMarket` header line.
    #[error("{path}, line {line}: bad header \"{text}\": {reason}")]
    BadHeader {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// The line as written.
        text: String,
        /// What is wrong and what is expected.
        reason: String,
    },
    /// A well-formed header declaring a kind of matrix that is not read.
    #[error("{path}, line {line}: {what} `{word}` is not supported; allowed: {allowed}")]
    Unsupported {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// `object`, `format`, `field` or `symmetry`.
        what: &'static str,
        /// The word as written.
        word: String,
        /// The words that are read.
        allowed: &'static str,
    },
    /// The file ends before the size line.
    #[error("{path}, line {line}: expected the size line `{expected}`, found the end of the file")]
    MissingSize {
        /// The file.
        path: String,
        /// 1-based line where the size line was expected.
        line: usize,
        /// The size line's fields.
        expected: &'static str,
    },
    /// A malformed size line.
    #[error("{path}, line {line}: bad size line \"{text}\": {reason}")]
    BadSize {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// The line as written.
        text: String,
        /// What is wrong and what is expected.
        reason: String,
    },
    /// A matrix that is not square.
    #[error("{path}, line {line}: the matrix is {rows} × {cols}; only square matrices are read")]
    NotSquare {
        /// The file.
        path: String,
        /// 1-based line of the size line.
        line: usize,
        /// Rows.
        rows: u64,
        /// Columns.
        cols: u64,
    },
    /// A dimension or entry count beyond the reader's limits.
    #[error("{path}, line {line}: {what} = {value} is too large; at most {limit} are read")]
    TooLarge {
        /// The file.
        path: String,
        /// 1-based line of the size.
        line: usize,
        /// `rows` or `entries`.
        what: &'static str,
        /// The value given.
        value: u64,
        /// The largest value accepted.
        limit: u64,
    },
    /// An entry line with the wrong number of fields.
    #[error("{path}, line {line}: entry \"{text}\" has {found} fields; expected {expected}")]
    WrongFieldCount {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// The line as written.
        text: String,
        /// How many whitespace-separated fields it has.
        found: usize,
        /// The fields expected.
        expected: &'static str,
    },
    /// A field that does not parse as what it must be.
    #[error("{path}, line {line}: entry \"{text}\": `{token}` is not {expected}")]
    InvalidNumber {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// The line as written.
        text: String,
        /// The offending field.
        token: String,
        /// What it must be (`a real number`, `a row index (an integer ≥ 1)`, …).
        expected: &'static str,
    },
    /// A row or column index outside 1..=n.
    #[error("{path}, line {line}: entry \"{text}\": {which} index {index} is out of range; allowed: 1 to {n}")]
    IndexOutOfRange {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// The line as written.
        text: String,
        /// `row` or `column`.
        which: &'static str,
        /// The 1-based index as written.
        index: u64,
        /// The matrix dimension.
        n: usize,
    },
    /// A value that is NaN or infinite.
    #[error("{path}, line {line}: entry \"{text}\": value `{token}` is not finite; every value must be finite")]
    NonFinite {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// The line as written.
        text: String,
        /// The value as written.
        token: String,
    },
    /// An entry above the diagonal in a file declared symmetric.
    #[error("{path}, line {line}: entry \"{text}\" at row {row}, column {col} is in the upper triangle, but the file is declared symmetric and must store only the lower triangle (row ≥ column)")]
    UpperTriangle {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// The line as written.
        text: String,
        /// 1-based row.
        row: usize,
        /// 1-based column.
        col: usize,
    },
    /// The file ends before all announced entries.
    #[error("{path}, line {line}: the file ends after {found} entries, but the size line (line {size_line}) announces {expected}")]
    TooFewEntries {
        /// The file.
        path: String,
        /// 1-based last line of the file.
        line: usize,
        /// Entries found.
        found: u64,
        /// Entries announced.
        expected: u64,
        /// 1-based line of the size line.
        size_line: usize,
    },
    /// An entry after all announced entries.
    #[error("{path}, line {line}: entry \"{text}\" is one too many: the size line (line {size_line}) announces {expected} entries")]
    TooManyEntries {
        /// The file.
        path: String,
        /// 1-based line of the first extra entry.
        line: usize,
        /// The line as written.
        text: String,
        /// Entries announced.
        expected: u64,
        /// 1-based line of the size line.
        size_line: usize,
    },
    /// A malformed `.npy` preamble or header dictionary.
    #[error("{path}, byte {offset}: bad .npy header: {reason}")]
    NpyHeader {
        /// The file.
        path: String,
        /// Byte offset of the problem.
        offset: usize,
        /// What is wrong and what is expected.
        reason: String,
    },
    /// A `.npy` dtype that is not read.
    #[error("{path}, byte {offset}: dtype {descr} is not supported ({reason}); allowed: '<f8', '<f4', '<i8', '<i4'")]
    NpyDtype {
        /// The file.
        path: String,
        /// Byte offset of the `descr` value.
        offset: usize,
        /// The `descr` as written.
        descr: String,
        /// Why (big-endian, object, structured, …).
        reason: &'static str,
    },
    /// A `.npy` shape that is not a square 2-D one.
    #[error("{path}, byte {offset}: shape {shape} is not supported: {reason}")]
    NpyShape {
        /// The file.
        path: String,
        /// Byte offset of the `shape` value.
        offset: usize,
        /// The shape as written.
        shape: String,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// `.npy` data of the wrong length for the shape and dtype.
    #[error(
        "{path}, byte {offset}: the data has {found} bytes, but shape and dtype need {expected}"
    )]
    NpyDataLength {
        /// The file.
        path: String,
        /// Byte offset of the data.
        offset: usize,
        /// Bytes present.
        found: u64,
        /// Bytes needed.
        expected: u64,
    },
    /// A `.npy` value that is NaN or infinite.
    #[error("{path}, byte {offset}: value at row {row}, column {col} is {value}; every value must be finite")]
    NpyNonFinite {
        /// The file.
        path: String,
        /// Byte offset of the value.
        offset: usize,
        /// 1-based row.
        row: usize,
        /// 1-based column.
        col: usize,
        /// The value.
        value: f64,
    },
}
