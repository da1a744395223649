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
//! throughout: SIGINT and SIGTERM wait for the commit or its rollback.
//! Before it, the folders of the targets are locked against other
//! processes' commits ([`super::lock`]): two runs into one folder commit one
//! after the other, never interleaved. Only
//! a SIGKILL or a crash of the machine between steps 3 and 5 can leave a mix
//! of new and old targets (each one whole) and hidden `.old` links.

use super::atomic::{hidden_name, AtomicFile};
use super::live;
use super::lock::lock_folders;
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
    // Taken before the registry, so that a signal while another process
    // commits still cleans up at once.
    let _folders = lock_folders(
        files
            .iter()
            .filter(|f| f.tmp.is_some())
            .map(|f| folder_of(&f.real)),
    );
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
    let mut writers = writers.into_iter();
    for (p, w) in parts.iter().zip(writers.by_ref()) {
        let flushed = w.into_inner().map_err(|e| e.into_error()).and_then(|file| {
            if p.tmp.is_some() {
                file.sync_all()?;
            }
            Ok(())
        });
        if let Err(e) = flushed {
            // The buffers not yet flushed are dropped unwritten (a FIFO or
            // device gets no more bytes of a failed run).
            writers.for_each(|w| drop(w.into_parts()));
            return Err(e).with_context(|| format!("cannot write {}", p.path.display()));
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
    let replaced = (|| -> Result<()> {
        // 2. Hidden links to the previous versions.
        for p in parts.iter_mut().filter(|p| p.tmp.is_some()) {
            if std::fs::symlink_metadata(&p.real).is_ok() {
                let b = hidden_name(&p.real, "old");
                let _ = std::fs::remove_file(&b);
                if std::fs::hard_link(&p.real, &b).is_err() {
                    if let Err(e) = std::fs::copy(&p.real, &b) {
                        let _ = std::fs::remove_file(&b);
                        return Err(e).with_context(|| {
                            format!(
                                "cannot replace {}: cannot keep its previous version",
                                p.path.display()
                            )
                        });
                    }
                }
                p.backup = Some(b);
            }
        }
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
