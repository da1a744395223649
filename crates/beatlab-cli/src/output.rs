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

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    /// Every file in `dir` (hidden ones too) with its contents.
    fn contents(dir: &Path) -> BTreeMap<String, String> {
        std::fs::read_dir(dir)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                let name = e.file_name().to_string_lossy().into_owned();
                (name, std::fs::read_to_string(e.path()).unwrap())
            })
            .collect()
    }

    fn staged(dir: &Path, name: &str, text: &str) -> AtomicFile {
        let mut f = AtomicFile::create(&dir.join(name)).unwrap();
        f.writer().write_all(text.as_bytes()).unwrap();
        f
    }

    fn before(dir: &Path) -> BTreeMap<String, String> {
        for (name, text) in [("a.csv", "old a"), ("b.csv", "old b"), ("c.csv", "old c")] {
            std::fs::write(dir.join(name), text).unwrap();
        }
        contents(dir)
    }

    /// A failure in the middle of a multi-file commit, after earlier files
    /// were already renamed into place: the temporary of the third of four
    /// files is removed behind the committer's back, so its rename fails.
    /// Every earlier file is rolled back (a new one removed, a replaced one
    /// restored from its backup), the failing one keeps its previous
    /// version, the last is never committed, and no temporary or backup is
    /// left.
    #[test]
    fn a_failed_commit_rolls_back_every_file() {
        let dir = tempfile::tempdir().unwrap();
        let old = before(dir.path());
        let files = vec![
            staged(dir.path(), "new.csv", "new file"),
            staged(dir.path(), "a.csv", "new a"),
            staged(dir.path(), "b.csv", "new b"),
            staged(dir.path(), "c.csv", "new c"),
        ];
        std::fs::remove_file(hidden_name(&dir.path().join("b.csv"), "tmp")).unwrap();
        let err = commit_all(files).unwrap_err();
        assert!(
            format!("{err:#}").contains(&format!(
                "cannot write {}",
                dir.path().join("b.csv").display()
            )),
            "{err:#}"
        );
        assert_eq!(contents(dir.path()), old);
    }

    /// The same when the failing target had no previous file.
    #[test]
    fn a_failed_commit_of_a_new_file_rolls_back_the_others() {
        let dir = tempfile::tempdir().unwrap();
        let old = before(dir.path());
        let files = vec![
            staged(dir.path(), "a.csv", "new a"),
            staged(dir.path(), "b.csv", "new b"),
            staged(dir.path(), "d.csv", "new d"),
            staged(dir.path(), "c.csv", "new c"),
        ];
        std::fs::remove_file(hidden_name(&dir.path().join("d.csv"), "tmp")).unwrap();
        assert!(commit_all(files).is_err());
        assert_eq!(contents(dir.path()), old);
    }

    /// A folder in the way of a target stops the commit before anything is
    /// renamed, and the temporaries are removed.
    #[test]
    fn a_folder_in_the_way_touches_nothing() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("b.csv")).unwrap();
        std::fs::write(dir.path().join("a.csv"), "old a").unwrap();
        let files = vec![
            staged(dir.path(), "a.csv", "new a"),
            staged(dir.path(), "b.csv", "new b"),
        ];
        let err = commit_all(files).unwrap_err();
        assert!(format!("{err:#}").contains("a folder of that name is in the way"));
        let names: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect::<std::collections::BTreeSet<_>>()
            .into_iter()
            .collect();
        assert_eq!(names, ["a.csv", "b.csv"]);
        assert_eq!(
            std::fs::read_to_string(dir.path().join("a.csv")).unwrap(),
            "old a"
        );
    }

    /// A successful commit replaces every file and leaves no backup.
    #[test]
    fn a_commit_replaces_every_file() {
        let dir = tempfile::tempdir().unwrap();
        before(dir.path());
        let files = vec![
            staged(dir.path(), "a.csv", "new a"),
            staged(dir.path(), "b.csv", "new b"),
            staged(dir.path(), "d.csv", "new d"),
        ];
        commit_all(files).unwrap();
        let want: BTreeMap<String, String> = [
            ("a.csv", "new a"),
            ("b.csv", "new b"),
            ("c.csv", "old c"),
            ("d.csv", "new d"),
        ]
        .map(|(n, t)| (n.to_string(), t.to_string()))
        .into_iter()
        .collect();
        assert_eq!(contents(dir.path()), want);
    }
}
