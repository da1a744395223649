//! What an output path names, decided before anything is written: a regular
//! file (or nothing yet) to replace atomically, reached through any chain of
//! symbolic links; or a FIFO, a device or one of this process's own file
//! descriptors (`/dev/stdout`, `/dev/fd/N`, `/proc/self/fd/N`), written
//! straight into.

use anyhow::{bail, Context, Result};
use std::fs::File;
use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};

/// Where the bytes for an output path go.
pub enum Target {
    /// Replace (or create) the regular file at this path, the end of the
    /// symlink chain: the links stay, the file they lead to is replaced.
    Replace(PathBuf),
    /// Write straight into this open file (FIFO, device, own descriptor).
    Direct(File),
}

/// Symbolic links followed at most (Linux's own limit).
const MAX_LINKS: usize = 40;

/// Resolves `path` (whose folder exists) to its [`Target`].
pub fn resolve(path: &Path) -> Result<Target> {
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        if let Some(fd) = own_descriptor(&p) {
            return duplicate(fd).with_context(|| format!("cannot write {}", path.display()));
        }
        let meta = match std::fs::symlink_metadata(&p) {
            Ok(m) => m,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                if p != path {
                    let dir = folder_of(&p);
                    if !dir.is_dir() {
                        bail!(
                            "cannot write {}: it is a symbolic link to {}, whose folder {} does not exist",
                            path.display(),
                            p.display(),
                            dir.display()
                        );
                    }
                }
                return Ok(Target::Replace(p));
            }
            Err(e) => return Err(e).with_context(|| format!("cannot write {}", path.display())),
        };
        let kind = meta.file_type();
        if kind.is_symlink() {
            let link = std::fs::read_link(&p).with_context(|| {
                format!("cannot write {}: cannot read the link", path.display())
            })?;
            p = if link.is_absolute() {
                link
            } else {
                folder_of(&p).join(link)
            };
        } else if kind.is_dir() {
            bail!(
                "cannot write {}: a folder of that name is in the way",
                path.display()
            );
        } else if kind.is_file() {
            return Ok(Target::Replace(p));
        } else if kind.is_fifo() || kind.is_char_device() || kind.is_block_device() {
            // Opening a FIFO waits for its reader, as a shell redirection does.
            let file = std::fs::OpenOptions::new()
                .write(true)
                .open(&p)
                .with_context(|| format!("cannot write {}", path.display()))?;
            return Ok(Target::Direct(file));
        } else {
            bail!(
                "cannot write {}: not a regular file, FIFO or device",
                path.display()
            );
        }
    }
    bail!(
        "cannot write {}: more than {MAX_LINKS} symbolic links",
        path.display()
    )
}

/// The folder holding `path` (`.` for a bare name).
pub fn folder_of(path: &Path) -> &Path {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

/// N when `path` is `/dev/fd/N`, `/proc/self/fd/N` or `/proc/thread-self/fd/N`.
fn own_descriptor(path: &Path) -> Option<i32> {
    let s = path.to_str()?;
    ["/dev/fd/", "/proc/self/fd/", "/proc/thread-self/fd/"]
        .iter()
        .find_map(|prefix| s.strip_prefix(prefix))
        .and_then(|n| n.parse().ok())
}

/// A new descriptor for this process's descriptor `fd`, sharing its file
/// offset (so `--out /dev/stdout` into a file redirection appends where
/// stdout stands rather than overwriting from the start).
fn duplicate(fd: i32) -> Result<Target> {
    use std::os::fd::FromRawFd;
    // SAFETY: fcntl(F_DUPFD_CLOEXEC) only reads `fd`, fails with EBADF if it
    // is not open, and on success returns a new descriptor owned by no one
    // else, which the File then owns.
    let new = unsafe { libc::fcntl(fd, libc::F_DUPFD_CLOEXEC, 0) };
    if new < 0 {
        return Err(std::io::Error::last_os_error().into());
    }
    // SAFETY: `new` is a descriptor just returned by fcntl, open and owned by
    // no one else: the File takes sole ownership of it.
    Ok(Target::Direct(unsafe { File::from_raw_fd(new) }))
}
