//! Commits into one folder by different processes, one at a time.
//!
//! [`commit_all`](super::commit_all) renames a run's files over their
//! targets one after the other; two runs committing into the same folder
//! at once could interleave (run A's `map.npy` beside run B's
//! `summary.json`). So each commit first takes an exclusive `flock` on
//! every folder it renames into — on the folder itself, opened read-only,
//! so no lock file is left behind — and holds it until its files are all
//! in place (or rolled back). Folders are locked in the order of their
//! (device, inode), the same in every process, so two runs with several
//! folders (`paper`: DIR, DIR/data, DIR/panels) cannot deadlock; a folder
//! named twice (or by two paths) is locked once. The last run to commit
//! leaves a folder holding its whole set of files.
//!
//! The lock is advisory (other programs ignore it) and best effort: a
//! folder that cannot be opened or locked (no read permission, a file
//! system without `flock`) is committed into without it, as before. The
//! locks are released when the commit returns (the descriptors close), and
//! by the kernel if the process dies.

use std::fs::File;
use std::os::unix::fs::MetadataExt;
use std::path::Path;

/// Exclusive locks on folders, released on drop.
pub(super) struct FolderLocks {
    _held: Vec<File>,
}

/// Locks every folder in `folders` (module doc), waiting for other
/// processes' commits into them to end.
pub(super) fn lock_folders<'a>(folders: impl IntoIterator<Item = &'a Path>) -> FolderLocks {
    let mut opened: Vec<((u64, u64), File)> = folders
        .into_iter()
        .filter_map(|d| {
            let f = File::open(d).ok()?;
            let m = f.metadata().ok()?;
            Some(((m.dev(), m.ino()), f))
        })
        .collect();
    opened.sort_by_key(|(id, _)| *id);
    opened.dedup_by_key(|(id, _)| *id);
    let held = opened
        .into_iter()
        .filter_map(|(_, f)| lock(&f).then_some(f))
        .collect();
    FolderLocks { _held: held }
}

/// An exclusive lock on `f` (`File::lock`: `flock(LOCK_EX)` on Linux),
/// retried when a signal interrupts the wait.
fn lock(f: &File) -> bool {
    loop {
        match f.lock() {
            Ok(()) => return true,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(_) => return false,
        }
    }
}
