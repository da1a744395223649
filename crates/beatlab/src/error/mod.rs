//! The library's errors, in layers joined into one [`Error`]:
//!
//! - [`ModelError`] (`model.rs`): model files and the values given with them;
//! - [`NumericError`] (`numeric.rs`): matrices, solvers, self-checks;
//! - [`SparseError`] (`sparse.rs`): the sparse path only (sparse matrices,
//!   their factorisations, shift-invert Lanczos, Sturm checks);
//! - [`StudyError`] (`study.rs`): ranges, sweeps and maps;
//! - [`OptionError`] (`option.rs`): an analysis' options (the facade's);
//! - I/O: [`Error::Io`], the file and the operating system's error as its
//!   source; [`Error::InFile`], any error in a model file with the file;
//!   and [`Error::AtPoint`], any error with the point of a sweep or map
//!   where it happened, as its source.
//!
//! Every variant carries the offending name and value and, where the input
//! came from a closed set (keys, parameters, coordinates, units, presets), the
//! closest valid name, so that a message can be acted on without reading the
//! source. Causes are [`std::error::Error::source`]s, never repeated in the
//! message. No variant carries command-line words: the CLI adds the option
//! as context. The CLI maps every error to exit status 2.

mod identify;
mod matrix_file;
mod model;
pub(crate) mod number;
mod numeric;
mod option;
mod sparse;
mod study;

pub use identify::{IdentifyError, RecordLayout};
pub use matrix_file::MatrixFileError;
pub use model::ModelError;
pub use number::{fmt_value, Shown};
pub use numeric::{EigenFailure, NumericError};
pub use option::OptionError;
pub use sparse::SparseError;
pub(crate) use sparse::MASS_MATRIX;
pub use study::StudyError;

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

/// Everything that can go wrong in beatlab: one layer's error, or a cause
/// with the place it happened.
///
/// Display shows this level only; the cause is [`std::error::Error::source`]
/// (print the chain, e.g. with [`Error::report`], to see every level once).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A model or a value given with it.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A matrix, a solver or a self-check.
    #[error(transparent)]
    Numeric(#[from] NumericError),
    /// A sparse matrix, factorisation or eigensolve (the sparse path only).
    #[error(transparent)]
    Sparse(#[from] SparseError),
    /// The set-up of a sweep or map.
    #[error(transparent)]
    Study(#[from] StudyError),
    /// An analysis' options ([`crate::facade`]).
    #[error(transparent)]
    Options(#[from] OptionError),
    /// A matrix file (Matrix Market or `.npy`) that cannot be read.
    #[error(transparent)]
    MatrixFile(#[from] MatrixFileError),
    /// A measured record or an identification ([`crate::identify`]).
    #[error(transparent)]
    Identify(#[from] IdentifyError),
    /// A file could not be read or written.
    #[error("{path}")]
    Io {
        /// The file.
        path: String,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// An error in a model file: the file, and what is wrong in it as the
    /// cause (so that every message about a file names it, once).
    #[error("{path}")]
    InFile {
        /// The file, as given.
        path: String,
        /// What is wrong in it.
        #[source]
        cause: Box<Error>,
    },
    /// The computation was stopped by [`crate::interrupt::request`]
    /// (Ctrl-C in Python) before it finished.
    #[error("interrupted before the computation finished")]
    Interrupted,
    /// An error at one point of a sweep or map.
    #[error("at {point}")]
    AtPoint {
        /// The point, e.g. `c1 = 500, c2 = 750`.
        point: String,
        /// What went wrong there.
        #[source]
        cause: Box<Error>,
    },
}

impl Error {
    /// The message with every cause, outermost first, joined by `: `
    /// (each level once).
    pub fn report(&self) -> String {
        let mut out = self.to_string();
        let mut cause = std::error::Error::source(self);
        while let Some(c) = cause {
            out.push_str(": ");
            out.push_str(&c.to_string());
            cause = c.source();
        }
        out
    }

    /// The innermost error of the library's own layers (through
    /// [`Error::AtPoint`], [`Error::InFile`] and [`OptionError::Invalid`]).
    pub fn root(&self) -> &Error {
        match self {
            Error::AtPoint { cause, .. }
            | Error::InFile { cause, .. }
            | Error::Options(OptionError::Invalid { cause, .. }) => cause.root(),
            other => other,
        }
    }
}

/// `text` trimmed and cut to 80 characters (with `…`), for messages.
#[doc(hidden)]
pub fn abbreviate(text: &str) -> String {
    const MAX: usize = 80;
    let text = text.trim();
    match text.char_indices().nth(MAX) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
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
