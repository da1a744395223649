//! The `.npy` files of `modes`: `--shapes-out FILE.npy` (dense and sparse
//! paths) and `--matrices DIR` (M and K of a dense solve), all float64, C
//! order, little-endian, streamed row by row (no copy of a matrix).
//!
//! Each is an [`AtomicFile`] created before the solve (a path that cannot be
//! written is refused at once), filled here after it and committed by the
//! caller with the others of the run ([`crate::output::commit_all`]): all
//! of them or none, and no partial file.
//!
//! # Errors
//! A path that cannot be created or written (its folder cannot be made, a
//! folder is in the way, no permission), named in the message.

use crate::output::AtomicFile;
use anyhow::Context;
use beatlab::facade::{Matrix, NpyWriter};
use std::path::{Path, PathBuf};

/// The file names of `--matrices DIR`, as the JSON keys they replace.
pub const MASS_FILE: &str = "mass_matrix.npy";
/// See [`MASS_FILE`].
pub const STIFFNESS_FILE: &str = "stiffness_matrix.npy";

/// `DIR/mass_matrix.npy` and `DIR/stiffness_matrix.npy`.
pub fn matrix_paths(dir: &Path) -> [PathBuf; 2] {
    [dir.join(MASS_FILE), dir.join(STIFFNESS_FILE)]
}

/// The file of `--shapes-out FILE.npy`, created (for [`write_shapes`]).
pub fn create_shapes(path: &Path) -> anyhow::Result<AtomicFile> {
    create(path, "--shapes-out")
}

/// A file of `--matrices`, created (for [`write_matrix`]).
pub fn create_matrix(path: &Path) -> anyhow::Result<AtomicFile> {
    create(path, "--matrices")
}

/// `FILE.npy`: shape (n, count), column j the mass-normalised shape of
/// mode j + 1.
pub fn write_shapes(file: &mut AtomicFile, columns: &[&[f64]]) -> anyhow::Result<()> {
    let n = columns.first().map_or(0, |c| c.len());
    fill(file, "--shapes-out", &[n, columns.len()], |npy| {
        let mut row = vec![0.0; columns.len()];
        for i in 0..n {
            for (r, c) in row.iter_mut().zip(columns) {
                *r = c[i];
            }
            npy.write(&row)?;
        }
        Ok(())
    })
}

/// The n × n matrix `m` (row i = row i of `m`).
pub fn write_matrix(file: &mut AtomicFile, m: &Matrix) -> anyhow::Result<()> {
    let n = m.dim();
    fill(file, "--matrices", &[n, n], |npy| {
        for i in 0..n {
            npy.write(m.row(i))?;
        }
        Ok(())
    })
}

/// The [`AtomicFile`] at `path`; `flag` names the option in messages.
fn create(path: &Path, flag: &str) -> anyhow::Result<AtomicFile> {
    AtomicFile::create(path).with_context(|| format!("{flag} {}", path.display()))
}

/// Writes into `file` an array of `shape` that `rows` fills.
fn fill(
    file: &mut AtomicFile,
    flag: &str,
    shape: &[usize],
    rows: impl FnOnce(&mut NpyWriter<&mut dyn std::io::Write>) -> std::io::Result<()>,
) -> anyhow::Result<()> {
    let written = (|| -> std::io::Result<()> {
        let w: &mut dyn std::io::Write = file.writer();
        let mut npy = NpyWriter::new(w, shape)?;
        rows(&mut npy)?;
        npy.finish()?;
        Ok(())
    })();
    written
        .map_err(anyhow::Error::from)
        .with_context(|| format!("{flag} {}", file.path().display()))
}
