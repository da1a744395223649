//! Writing output files: never a partial file, never a lost previous one.
//!
//! - A regular file (or a path where nothing is yet) is written to a hidden
//!   temporary `.NAME.tmp-PID` in the folder of its target; at the commit the
//!   temporary is flushed and fsynced, renamed over the target (an atomic
//!   replace: the target is at every instant its old or its new version),
//!   and the folder is fsynced so the rename itself survives a crash. The
//!   fsyncs cost time on large files; they are what makes "old or new, whole"
//!   hold after a power loss as well as after a kill.
//! - A symbolic link is followed (through any chain): the link stays and the
//!   file it leads to is replaced, with the temporary in that file's folder.
//! - A FIFO, a character or block device, or this process's own descriptor
//!   (`/dev/stdout`, `/dev/fd/N`) is written straight into: no temporary, no
//!   rename, no fsync. A failed run may have written part of its output there.
//! - The files of one run are committed together by [`commit_all`] (see
//!   [`commit`] for what it guarantees); commits of different processes into
//!   one folder take turns ([`lock`]), so a folder never mixes two runs.
//! - Hidden files left by a killed run (its PID gone) are removed by the
//!   next run that writes into their folder ([`stale`]).
//! - Folders are created when the first file in them is created, recorded,
//!   and removed again (when empty) if the run fails or is interrupted.
//! - On SIGINT and SIGTERM every temporary and created folder is removed and
//!   the process exits with 130 and 143 ([`live`]).

pub(crate) mod atomic;
pub(crate) mod commit;
mod live;
mod lock;
pub(crate) mod stale;
mod target;

pub use atomic::AtomicFile;
pub use commit::commit_all;
pub use live::{install_signal_cleanup, on_signal};

use anyhow::Result;
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic_with(path, |w| w.write_all(bytes).map_err(Into::into))
}

/// Calls `fill` with a buffered writer on the temporary for `path` (or on
/// the FIFO or device), then commits it with [`commit_all`]. On any error
/// the temporary is removed and the previous file is kept.
pub fn write_atomic_with(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> Result<()>,
) -> Result<()> {
    let mut file = AtomicFile::create(path)?;
    fill(file.writer())?;
    commit_all(vec![file])
}
