//! [`commit_all`]: the files of one run replace their targets together.
//!
//! 1. Every writer is flushed and every temporary fsynced (FIFOs and devices
//!    are only flushed). Any error here removes every temporary and touches
//!    no target.
//! 2. Each existing target gets a hard link under a hidden `.NAME.old-PID`
//!    (a copy where the file system has no hard links).
//! 3. The temporaries are renamed over their targets in order; each rename
//!    is atomic, so a target is at every instant its old or its new version.
//! 4. Each folder that received a file is fsynced (and the parent of each
//!    folder the run created), which makes the renames durable.
//! 5. The hidden links are removed.
//!
//! If step 2, 3 or 4 fails, the targets already replaced are put back by
//! renaming their hidden links over them (new files are removed), so an
//! error leaves every previous file as it was. The registry lock is held
//! throughout: SIGINT and SIGTERM wait for the commit or its rollback. Only
//! a SIGKILL or a crash of the machine between steps 3 and 5 can leave a mix
//! of new and old targets (each one whole) and hidden `.old` links.

use super::atomic::{hidden_name, AtomicFile};
use super::live;
use super::target::folder_of;
use anyhow::{Context, Result};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// One file taken out of its [`AtomicFile`] for the commit.
struct Part {
    path: PathBuf,
    real: PathBuf,
    /// `None` when written directly.
    tmp: Option<PathBuf>,
    /// The hidden link to the previous target, once made.
    backup: Option<PathBuf>,
    /// Renamed over its target.
    renamed: bool,
}

/// Flushes and fsyncs every file, then renames each temporary over its
/// target, all or nothing (see the module documentation).
pub fn commit_all(files: Vec<AtomicFile>) -> Result<()> {
    let mut live = live::lock();
    let mut parts = Vec::with_capacity(files.len());
    let mut writers = Vec::with_capacity(files.len());
    for mut f in files {
        writers.push(f.writer.take().expect("committed once"));
        parts.push(Part {
            path: std::mem::take(&mut f.path),
            real: std::mem::take(&mut f.real),
            tmp: f.tmp.take(),
            backup: None,
            renamed: false,
        });
    }
    let result = commit_locked(&mut live, &mut parts, writers);
    if result.is_err() {
        for p in &parts {
            if let Some(tmp) = &p.tmp {
                live.remove_temp(tmp);
            }
        }
        live.prune_folders();
    }
    result
}

fn commit_locked(
    live: &mut live::Live,
    parts: &mut [Part],
    writers: Vec<std::io::BufWriter<std::fs::File>>,
) -> Result<()> {
    // 1. Flush and fsync: nothing is touched if a byte cannot be written.
    for (p, w) in parts.iter().zip(writers) {
        let file = w
            .into_inner()
            .map_err(|e| e.into_error())
            .with_context(|| format!("cannot write {}", p.path.display()))?;
        if p.tmp.is_some() {
            file.sync_all()
                .with_context(|| format!("cannot write {}", p.path.display()))?;
        }
    }
    // A folder may have appeared at a target since its file was created.
    for p in parts.iter().filter(|p| p.tmp.is_some()) {
        if std::fs::symlink_metadata(&p.real).is_ok_and(|m| m.is_dir()) {
            anyhow::bail!(
                "cannot write {}: a folder of that name is in the way",
                p.path.display()
            );
        }
    }
    // 2. Hidden links to the previous versions.
    for p in parts.iter_mut().filter(|p| p.tmp.is_some()) {
        if std::fs::symlink_metadata(&p.real).is_ok() {
            let b = hidden_name(&p.real, "old");
            let _ = std::fs::remove_file(&b);
            if std::fs::hard_link(&p.real, &b).is_err() {
                std::fs::copy(&p.real, &b).with_context(|| {
                    format!(
                        "cannot replace {}: cannot keep its previous version",
                        p.path.display()
                    )
                })?;
            }
            p.backup = Some(b);
        }
    }
    let replaced = (|| -> Result<()> {
        // 3. Rename over the targets, in order.
        for p in parts.iter_mut() {
            if let Some(tmp) = &p.tmp {
                std::fs::rename(tmp, &p.real)
                    .with_context(|| format!("cannot write {}", p.path.display()))?;
                p.renamed = true;
                live.forget_temp(tmp);
            }
        }
        // 4. Make the renames (and the new folders' entries) durable.
        let committed: Vec<&Path> = parts
            .iter()
            .filter(|p| p.tmp.is_some())
            .map(|p| p.real.as_path())
            .collect();
        let mut dirs: BTreeSet<&Path> = committed.iter().map(|r| folder_of(r)).collect();
        for f in live.created_folders() {
            if committed.iter().any(|r| r.starts_with(f)) {
                dirs.insert(folder_of(f));
            }
        }
        for d in dirs {
            sync_folder(d).with_context(|| format!("cannot write into {}", d.display()))?;
        }
        live.keep_folders_of(&committed);
        Ok(())
    })();
    match replaced {
        Ok(()) => {
            // 5. The previous versions are no longer needed.
            for b in parts.iter().filter_map(|p| p.backup.as_ref()) {
                let _ = std::fs::remove_file(b);
            }
            Ok(())
        }
        Err(e) => {
            roll_back(parts);
            Err(e)
        }
    }
}

/// Puts every previous version back (new files are removed) and removes
/// the hidden links; targets not yet replaced are left alone.
fn roll_back(parts: &[Part]) {
    for p in parts.iter().rev().filter(|p| p.tmp.is_some()) {
        match &p.backup {
            Some(b) if p.renamed => {
                let _ = std::fs::rename(b, &p.real);
            }
            Some(b) => {
                let _ = std::fs::remove_file(b);
            }
            None if p.renamed => {
                let _ = std::fs::remove_file(&p.real);
            }
            None => {}
        }
    }
    let dirs: BTreeSet<&Path> = parts.iter().map(|p| folder_of(&p.real)).collect();
    for d in dirs {
        let _ = sync_folder(d);
    }
}

/// fsync of a folder: its entries (the renames) reach the disk.
fn sync_folder(dir: &Path) -> std::io::Result<()> {
    std::fs::File::open(dir)?.sync_all()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;
    use std::io::Write;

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
    /// were already renamed over their targets: the temporary of the third
    /// of four files is removed behind the committer's back, so its rename
    /// fails. Every earlier file is rolled back (a new one removed, a
    /// replaced one restored from its hidden hard link), the failing one
    /// keeps its previous version, the last is never committed, and no
    /// temporary or hidden link is left.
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

    /// A folder appearing at a target after its file was created stops the
    /// commit before anything is renamed, and the temporaries are removed.
    /// (A folder already there is refused by `AtomicFile::create`.)
    #[test]
    fn a_folder_in_the_way_touches_nothing() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("a.csv"), "old a").unwrap();
        let files = vec![
            staged(dir.path(), "a.csv", "new a"),
            staged(dir.path(), "b.csv", "new b"),
        ];
        std::fs::create_dir(dir.path().join("b.csv")).unwrap();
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

    /// A successful commit replaces every file and leaves no hidden link.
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

#[cfg(test)]
mod symlink_tests {
    use super::*;
    use std::io::Write;

    /// A commit through a symlink replaces the link's target (in the
    /// target's folder) and keeps the link; a rolled-back one restores the
    /// target's previous version.
    #[test]
    fn a_symlink_keeps_and_its_target_is_replaced_or_restored() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real");
        std::fs::create_dir(&real).unwrap();
        std::fs::write(real.join("a.csv"), "old a").unwrap();
        std::os::unix::fs::symlink(real.join("a.csv"), dir.path().join("a.csv")).unwrap();
        let stage = |text: &str| {
            let mut f = AtomicFile::create(&dir.path().join("a.csv")).unwrap();
            f.writer().write_all(text.as_bytes()).unwrap();
            f
        };
        // Rolled back: a second file's temporary is gone.
        let mut other = AtomicFile::create(&dir.path().join("b.csv")).unwrap();
        other.writer().write_all(b"b").unwrap();
        std::fs::remove_file(hidden_name(&dir.path().join("b.csv"), "tmp")).unwrap();
        assert!(commit_all(vec![stage("new a"), other]).is_err());
        assert_eq!(
            std::fs::read_to_string(real.join("a.csv")).unwrap(),
            "old a"
        );
        assert_eq!(std::fs::read_dir(&real).unwrap().count(), 1);
        // Committed.
        commit_all(vec![stage("new a")]).unwrap();
        assert!(std::fs::symlink_metadata(dir.path().join("a.csv"))
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(
            std::fs::read_to_string(real.join("a.csv")).unwrap(),
            "new a"
        );
        assert_eq!(std::fs::read_dir(&real).unwrap().count(), 1);
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
    }
}
