//! Large models: matrices read from files, generated coordinate names, and
//! the limit of the dense commands.
//!
//! ```toml
//! coordinates = { count = 1000000, prefix = "q" }   # q1 … qN
//! mass_matrix = { file = "M.mtx" }                   # Matrix Market or .npy
//! stiffness_matrix = { file = "K.mtx" }              # paths relative to the model file
//! damping_matrix = { file = "C.npy" }
//! ```
//!
//! A file matrix holds numbers in SI units (kg, N/m, N·s/m for translational
//! coordinates); it adds to the elements, expression matrices and energies
//! like a `mass_matrix = [[…]]` would. It must be n × n for the model's n
//! coordinates and symmetric to 16ε·max|a| (the rule of [`super::System`];
//! a Matrix Market file declared `symmetric` is exactly symmetric as read,
//! and is not checked again); formats and their errors are those of
//! [`super::matrix_file`].
//!
//! Dense commands (everything but the sparse path of `modes`) form n × n
//! matrices and refuse models with n > [`MAX_DENSE_DOF`]
//! ([`Model::check_dense`]) with an error that says so, instead of running
//! out of memory.
//!
//! # Errors
//! [`ModelError::WrongLength`] for a matrix of the wrong size,
//! [`ModelError::NotSymmetric`] naming the first asymmetric entry,
//! [`ModelError::OutOfRange`] for n beyond the dense limit, and the readers'
//! [`crate::error::MatrixFileError`]s.

use super::matrix_file::{read_matrix_declared, MatrixData, Symmetry};
use super::Model;
use crate::error::{ModelError, Result};
use crate::sparse::csr_entries;

/// The most coordinates a dense command accepts (M and K as n × n dense
/// matrices: 200 MB each at the limit).
pub const MAX_DENSE_DOF: usize = 5000;

/// Which matrix a file gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MatrixRole {
    /// M (`mass_matrix`).
    Mass,
    /// K (`stiffness_matrix`).
    Stiffness,
    /// C (`damping_matrix`).
    Damping,
}

impl MatrixRole {
    /// Its key in a model file.
    pub fn key(self) -> &'static str {
        match self {
            Self::Mass => "mass_matrix",
            Self::Stiffness => "stiffness_matrix",
            Self::Damping => "damping_matrix",
        }
    }

    fn name(self) -> &'static str {
        match self {
            Self::Mass => "mass",
            Self::Stiffness => "stiffness",
            Self::Damping => "damping",
        }
    }
}

/// A matrix read from a file.
#[derive(Debug, Clone, PartialEq)]
pub struct FileMatrix {
    /// The file, as written in the model (resolved against its folder).
    pub path: String,
    /// The values.
    pub data: MatrixData,
    /// [`Symmetry::Declared`] for a Matrix Market file declared
    /// `symmetric` (exactly symmetric as read); otherwise checked to
    /// 16ε·max|a| when the model took it.
    pub symmetry: Symmetry,
}

/// The file matrices of a model.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FileMatrices {
    /// M from a file.
    pub mass: Option<FileMatrix>,
    /// K from a file.
    pub stiffness: Option<FileMatrix>,
    /// C from a file.
    pub damping: Option<FileMatrix>,
}

impl FileMatrices {
    /// The matrix of `role`.
    pub fn get(&self, role: MatrixRole) -> Option<&FileMatrix> {
        match role {
            MatrixRole::Mass => self.mass.as_ref(),
            MatrixRole::Stiffness => self.stiffness.as_ref(),
            MatrixRole::Damping => self.damping.as_ref(),
        }
    }

    /// Takes the matrix of `role` out (for [`Model::into_sparse`]).
    pub(crate) fn take(&mut self, role: MatrixRole) -> Option<FileMatrix> {
        match role {
            MatrixRole::Mass => self.mass.take(),
            MatrixRole::Stiffness => self.stiffness.take(),
            MatrixRole::Damping => self.damping.take(),
        }
    }
}

impl Model {
    /// Reads the matrix of `role` from `path` (relative paths against
    /// `base`, the model file's folder) and adds it to the model.
    ///
    /// # Errors
    /// The reader's errors; a matrix that is not n × n or not symmetric.
    pub fn with_matrix_file(
        self,
        role: MatrixRole,
        path: &str,
        base: Option<&std::path::Path>,
    ) -> Result<Self> {
        let full = match base {
            Some(b) if std::path::Path::new(path).is_relative() => b.join(path),
            _ => std::path::PathBuf::from(path),
        };
        let (data, symmetry) = read_matrix_declared(&full)?;
        let field = format!("{} = {{ file = \"{path}\" }}", role.key());
        let path = full.display().to_string();
        self.with_checked_matrix(role, field, path, data, symmetry)
    }

    /// Adds the matrix of `role` from values in memory (e.g. NumPy arrays
    /// from Python), checked as a file's are; `label` names it in errors
    /// and in [`FileMatrix::path`].
    ///
    /// # Errors
    /// A matrix that is not n × n, not consistent
    /// ([`MatrixData::check_structure`]) or not symmetric.
    pub fn with_matrix_data(self, role: MatrixRole, label: &str, data: MatrixData) -> Result<Self> {
        let field = format!("{} ({label})", role.key());
        self.with_checked_matrix(role, field, label.to_string(), data, Symmetry::Undeclared)
    }

    /// The checks of a matrix of `role` (n × n, symmetric unless the file
    /// declared it so, which makes it exactly symmetric; errors name
    /// `field`), then stores it as coming from `path`.
    fn with_checked_matrix(
        mut self,
        role: MatrixRole,
        field: String,
        path: String,
        data: MatrixData,
        symmetry: Symmetry,
    ) -> Result<Self> {
        let n = self.dof();
        if let Err(reason) = data.check_structure() {
            return Err(ModelError::OutOfRange {
                field,
                value: reason,
                allowed: "an n × n matrix: n² dense values, or compressed rows with n + 1 \
                          non-decreasing offsets from 0 to nnz and nnz columns < n"
                    .into(),
            }
            .into());
        }
        if data.dim() != n {
            return Err(ModelError::WrongLength {
                field,
                what: "rows and columns",
                found: data.dim(),
                expected: n,
            }
            .into());
        }
        if symmetry == Symmetry::Undeclared {
            check_symmetric(role, &data)?;
        }
        let m = FileMatrix {
            path,
            data,
            symmetry,
        };
        match role {
            MatrixRole::Mass => self.file_matrices.mass = Some(m),
            MatrixRole::Stiffness => self.file_matrices.stiffness = Some(m),
            MatrixRole::Damping => self.file_matrices.damping = Some(m),
        }
        Ok(self)
    }

    /// The matrices read from files.
    pub fn file_matrices(&self) -> &FileMatrices {
        &self.file_matrices
    }

    /// Refuses `what` (a dense computation) when n > [`MAX_DENSE_DOF`].
    ///
    /// # Errors
    /// [`ModelError::OutOfRange`] naming n and the limit.
    pub fn check_dense(&self, what: &str) -> Result<()> {
        let n = self.dof();
        if n > MAX_DENSE_DOF {
            return Err(ModelError::OutOfRange {
                field: "coordinates".into(),
                value: format!("{n} degrees of freedom"),
                allowed: format!(
                    "{what} forms dense n × n matrices and needs n ≤ {MAX_DENSE_DOF}; \
                     for the lowest modes of a large model use `beatlab modes --sparse --count N`"
                ),
            }
            .into());
        }
        Ok(())
    }
}

/// Refuses an asymmetric matrix, naming its first asymmetric entry (1-based).
fn check_symmetric(role: MatrixRole, data: &MatrixData) -> Result<()> {
    let fail = |i: usize, j: usize, a: f64, b: f64| {
        Err(ModelError::NotSymmetric {
            matrix: role.name(),
            row: i + 1,
            col: j + 1,
            a_ij: a,
            a_ji: b,
        }
        .into())
    };
    match data {
        MatrixData::Dense { n, values } => {
            let n = *n;
            let tol = 16.0 * f64::EPSILON * values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for i in 0..n {
                for j in 0..i {
                    let (a, b) = (values[i * n + j], values[j * n + i]);
                    if (a - b).abs() > tol {
                        return fail(i, j, a, b);
                    }
                }
            }
        }
        MatrixData::Sparse {
            row_ptr,
            cols,
            values,
            ..
        } => {
            let tol = 16.0 * f64::EPSILON * values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if symmetric_sorted(row_ptr, cols, values, tol) {
                return Ok(());
            }
            // (min, max, value at (i, j) with i < j or i > j) sorted, then
            // each off-diagonal pair compared with its mirror.
            let mut lower: Vec<(usize, usize, f64)> = Vec::new();
            let mut upper: Vec<(usize, usize, f64)> = Vec::new();
            for (i, j, v) in csr_entries(row_ptr, cols, values) {
                match i.cmp(&j) {
                    std::cmp::Ordering::Greater => lower.push((i, j, v)),
                    std::cmp::Ordering::Less => upper.push((j, i, v)),
                    std::cmp::Ordering::Equal => {}
                }
            }
            lower.sort_unstable_by_key(|t| (t.0, t.1));
            upper.sort_unstable_by_key(|t| (t.0, t.1));
            let (mut a, mut b) = (0, 0);
            while a < lower.len() || b < upper.len() {
                let l = lower.get(a).copied();
                let u = upper.get(b).copied();
                let (i, j, x, y) = match (l, u) {
                    (Some(l), Some(u)) if (l.0, l.1) == (u.0, u.1) => {
                        a += 1;
                        b += 1;
                        (l.0, l.1, l.2, u.2)
                    }
                    (Some(l), Some(u)) if (l.0, l.1) < (u.0, u.1) => {
                        a += 1;
                        (l.0, l.1, l.2, 0.0)
                    }
                    (Some(l), None) => {
                        a += 1;
                        (l.0, l.1, l.2, 0.0)
                    }
                    (_, Some(u)) => {
                        b += 1;
                        (u.0, u.1, 0.0, u.2)
                    }
                    (None, None) => break,
                };
                if (x - y).abs() > tol {
                    return fail(i, j, x, y);
                }
            }
        }
    }
    Ok(())
}

/// Whether every |a_ij − a_ji| ≤ tol, for compressed rows in the readers'
/// form (the columns of each row strictly increasing), in one pass with a
/// binary search in row j for each (i, j): the common case of
/// [`check_symmetric`] without its sorted copies. `false` also when a row
/// is not in that form; the caller then runs the full check, which names
/// the first asymmetric entry. The structure is the caller's, checked.
fn symmetric_sorted(row_ptr: &[usize], cols: &[usize], values: &[f64], tol: f64) -> bool {
    let row = |i: usize| row_ptr[i]..row_ptr[i + 1];
    let sorted = (0..row_ptr.len() - 1).all(|i| cols[row(i)].windows(2).all(|w| w[0] < w[1]));
    sorted
        && csr_entries(row_ptr, cols, values).all(|(i, j, v)| {
            let r = row(j);
            let mirror = cols[r.clone()]
                .binary_search(&i)
                .map_or(0.0, |p| values[r.start + p]);
            i == j || (v - mirror).abs() <= tol
        })
}
