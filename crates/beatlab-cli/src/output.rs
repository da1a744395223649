//! Writing files atomically: each file is written to a temporary name in the
//! same folder and renamed into place, so a failed run never leaves a
//! partial file behind.

use anyhow::{Context, Result};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Writes `bytes` to `path` atomically (temporary file + rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic_with(path, |w| w.write_all(bytes).map_err(Into::into))
}

/// Calls `fill` with a buffered writer on a temporary file next to `path`,
/// then moves it into place with [`commit_all`] (a previous file is moved
/// aside first and removed after, so a failed run keeps it). On any error
/// the temporary file is removed.
pub fn write_atomic_with(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> Result<()>,
) -> Result<()> {
    let mut file = AtomicFile::create(path)?;
    fill(file.writer())?;
    commit_all(vec![file])
}

/// `.NAME.KIND-PID` next to `path`: the hidden name of a temporary
/// (`tmp`) or of the previous file moved aside (`old`).
fn hidden_name(path: &Path, kind: &str) -> PathBuf {
    let name = path
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{kind}-{}", std::process::id()))
}

/// A file written under a temporary name next to `path` and renamed into
/// place by [`commit_all`]; dropped uncommitted, the temporary is removed.
/// For commands that stream several files in one pass.
pub struct AtomicFile {
    path: PathBuf,
    tmp: PathBuf,
    writer: Option<std::io::BufWriter<std::fs::File>>,
}

impl AtomicFile {
    /// Creates the folder if needed and the temporary file.
    pub fn create(path: &Path) -> Result<Self> {
        let dir = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create folder {}", dir.display()))?;
        let tmp = hidden_name(path, "tmp");
        let file = std::fs::File::create(&tmp)
            .with_context(|| format!("cannot create {}", tmp.display()))?;
        Ok(Self {
            path: path.to_path_buf(),
            tmp,
            writer: Some(std::io::BufWriter::with_capacity(1 << 20, file)),
        })
    }

    /// The writer.
    pub fn writer(&mut self) -> &mut std::io::BufWriter<std::fs::File> {
        self.writer.as_mut().expect("writer present until commit")
    }

    /// The final path.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.writer.is_some() {
            self.writer = None;
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// Flushes and renames every file into place, in order, all or nothing: an
/// existing file at a target is first moved aside to a backup name, and if
/// any step fails, the files already renamed are removed and the backups
/// restored, so a failed run leaves the previous files exactly as they were.
pub fn commit_all(files: Vec<AtomicFile>) -> Result<()> {
    // Nothing is touched if a target is a folder (or unreadable as a path).
    for f in &files {
        if let Ok(meta) = std::fs::symlink_metadata(&f.path) {
            if meta.is_dir() {
                anyhow::bail!(
                    "cannot write {}: a folder of that name is in the way",
                    f.path.display()
                );
            }
        }
    }
    // (target, backup of the previous file if there was one)
    let mut done: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
    let mut result = Ok(());
    for mut f in files {
        let w = f.writer.take().expect("committed once");
        let step = (|| -> Result<Option<PathBuf>> {
            w.into_inner()
                .map_err(|e| e.into_error())
                .with_context(|| format!("cannot write {}", f.tmp.display()))?;
            let backup = if std::fs::symlink_metadata(&f.path).is_ok() {
                let b = hidden_name(&f.path, "old");
                std::fs::rename(&f.path, &b)
                    .with_context(|| format!("cannot replace {}", f.path.display()))?;
                Some(b)
            } else {
                None
            };
            // No fsync: the renames make the files appear whole or not at
            // all, which is the guarantee a failed run needs; durability
            // across power loss would cost more than the computation. Moving
            // the old file aside first (rather than renaming over it) also
            // spares ext4's flush-on-replace (auto_da_alloc).
            if let Err(e) = std::fs::rename(&f.tmp, &f.path) {
                if let Some(b) = &backup {
                    let _ = std::fs::rename(b, &f.path);
                }
                return Err(e).with_context(|| format!("cannot write {}", f.path.display()));
            }
            Ok(backup)
        })();
        match step {
            Ok(backup) => done.push((f.path.clone(), backup)),
            Err(e) => {
                let _ = std::fs::remove_file(&f.tmp);
                result = Err(e);
                break;
            }
        }
    }
    match result {
        Ok(()) => {
            for (_, backup) in done {
                if let Some(b) = backup {
                    let _ = std::fs::remove_file(b);
                }
            }
            Ok(())
        }
        Err(e) => {
            for (path, backup) in done.into_iter().rev() {
                let _ = std::fs::remove_file(&path);
                if let Some(b) = backup {
                    let _ = std::fs::rename(b, &path);
                }
            }
            Err(e)
        }
    }
}
