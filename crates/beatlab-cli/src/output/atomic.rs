//! [`AtomicFile`]: one output being written, under a hidden temporary name in
//! the folder of the file it will replace, or straight into a FIFO or device.

use super::live;
use super::target::{folder_of, resolve, Target};
use anyhow::{Context, Result};
use std::io::BufWriter;
use std::path::{Path, PathBuf};

/// `.NAME.KIND-PID` next to `path`: the hidden name of a temporary (`tmp`)
/// or of the hard link to the previous file kept during a commit (`old`).
pub fn hidden_name(path: &Path, kind: &str) -> PathBuf {
    let name = path
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{kind}-{}", std::process::id()))
}

/// A file written under a temporary name and renamed over its target by
/// [`commit_all`](super::commit_all); dropped uncommitted, the temporary is
/// removed (and the folders the run created, once empty). For a FIFO or a
/// device the bytes go straight in and there is no temporary.
pub struct AtomicFile {
    /// The path as given (named in messages).
    pub(super) path: PathBuf,
    /// The regular file to replace (the end of the symlink chain), or the
    /// path itself when written directly.
    pub real: PathBuf,
    /// The temporary next to `real`; `None` when written directly.
    pub tmp: Option<PathBuf>,
    pub(super) writer: Option<BufWriter<std::fs::File>>,
}

impl AtomicFile {
    /// Creates the folder of `path` if missing (recorded, so that a failed
    /// run removes it again), resolves what `path` names and opens the
    /// temporary (or the FIFO or device).
    pub fn create(path: &Path) -> Result<Self> {
        let mut live = live::lock();
        let result = Self::create_locked(&mut live, path);
        if result.is_err() {
            live.prune_folders();
        }
        result
    }

    fn create_locked(live: &mut live::Live, path: &Path) -> Result<Self> {
        let dir = folder_of(path);
        live.create_folders(dir).with_context(|| {
            format!(
                "cannot write {}: cannot create folder {}",
                path.display(),
                dir.display()
            )
        })?;
        let (real, tmp, file) = match resolve(path)? {
            Target::Direct(file) => (path.to_path_buf(), None, file),
            Target::Replace(real) => {
                live.sweep_once(folder_of(&real));
                let tmp = hidden_name(&real, "tmp");
                let file = std::fs::OpenOptions::new()
                    .write(true)
                    .create(true)
                    .truncate(true)
                    .open(&tmp)
                    .with_context(|| {
                        format!(
                            "cannot write {}: cannot create a temporary in {}",
                            path.display(),
                            folder_of(&real).display()
                        )
                    })?;
                live.add_temp(tmp.clone());
                (real, Some(tmp), file)
            }
        };
        Ok(Self {
            path: path.to_path_buf(),
            real,
            tmp,
            writer: Some(BufWriter::with_capacity(1 << 20, file)),
        })
    }

    /// The writer.
    pub fn writer(&mut self) -> &mut BufWriter<std::fs::File> {
        self.writer.as_mut().expect("writer present until commit")
    }

    /// Flushes what is buffered and asks the kernel to start writing the
    /// temporary's dirty pages to the disk now, without waiting (Linux
    /// `sync_file_range(SYNC_FILE_RANGE_WRITE)`), so that the fsync of
    /// [`commit_all`](super::commit_all) — which still runs, and is what the
    /// atomic replace relies on — waits only for what was written since.
    /// Called between pieces of a long output, it overlaps the disk with
    /// the computing. A no-op for a FIFO or device, and off Linux.
    ///
    /// # Errors
    /// The flush's [`std::io::Error`]; the writeback request's own failure
    /// is ignored (the fsync at the commit reports any write error).
    pub fn start_writeback(&mut self) -> std::io::Result<()> {
        use std::io::Write;
        let w = self.writer();
        w.flush()?;
        if self.tmp.is_some() {
            start_writeback(self.writer().get_ref());
        }
        Ok(())
    }

    /// Flushes and fsyncs what was written so far, when its writer knows
    /// the file is complete but the run has more to do before its commit:
    /// the wait for the disk then overlaps that work. The commit still
    /// flushes and fsyncs (cheap when nothing was written since). A no-op
    /// for a FIFO or device.
    ///
    /// # Errors
    /// The flush's or the fsync's [`std::io::Error`].
    pub fn sync_written(&mut self) -> std::io::Result<()> {
        use std::io::Write;
        self.writer().flush()?;
        if self.tmp.is_some() {
            self.writer().get_ref().sync_all()?;
        }
        Ok(())
    }

    /// The path as given.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// `sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE)`: start the writeback
/// of every dirty page of `file`, not waiting for it.
#[cfg(target_os = "linux")]
fn start_writeback(file: &std::fs::File) {
    use std::os::fd::AsRawFd;
    // SAFETY: sync_file_range only reads the descriptor, which `file` keeps
    // open for the call, and takes no pointers; a failure is an error code.
    let _ = unsafe { libc::sync_file_range(file.as_raw_fd(), 0, 0, libc::SYNC_FILE_RANGE_WRITE) };
}

#[cfg(not(target_os = "linux"))]
fn start_writeback(_file: &std::fs::File) {}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if let Some(w) = self.writer.take() {
            drop(w.into_parts());
            if let Some(tmp) = &self.tmp {
                let mut live = live::lock();
                live.remove_temp(tmp);
                live.prune_folders();
            }
        }
    }
}
