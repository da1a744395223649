//! The registry of what a run has put on disk and not yet committed: its
//! temporaries and the folders it created. [`AtomicFile`](super::AtomicFile)
//! registers and unregisters them under one lock, `commit_all` holds that
//! lock for the whole commit, and on SIGINT or SIGTERM a handler thread takes
//! the lock, removes every temporary and every folder the run created (when
//! empty) and exits with 128 + the signal (130, 143). A signal arriving in
//! the middle of a commit therefore waits for the commit to finish or roll
//! back: the targets are never left half replaced by a signal.

use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// Temporaries alive and folders created by this run, in creation order.
pub struct Live {
    temps: Vec<PathBuf>,
    folders: Vec<PathBuf>,
    /// Folders already cleared of dead runs' temporaries.
    swept: Vec<PathBuf>,
}

static LIVE: Mutex<Live> = Mutex::new(Live {
    temps: Vec::new(),
    folders: Vec::new(),
    swept: Vec::new(),
});

/// The registry, locked (a panic elsewhere does not disable the cleanup).
pub fn lock() -> MutexGuard<'static, Live> {
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

impl Live {
    /// Records a temporary just created.
    pub fn add_temp(&mut self, tmp: PathBuf) {
        self.temps.push(tmp);
    }

    /// Removes the temporary `tmp` from disk and from the registry.
    pub fn remove_temp(&mut self, tmp: &Path) {
        let _ = std::fs::remove_file(tmp);
        self.forget_temp(tmp);
    }

    /// Removes dead runs' temporaries from `dir`, once per run
    /// ([`super::stale`]).
    pub fn sweep_once(&mut self, dir: &Path) {
        if !self.swept.iter().any(|d| d == dir) {
            super::stale::remove_stale(dir);
            self.swept.push(dir.to_path_buf());
        }
    }

    /// Forgets `tmp` (renamed into place).
    pub fn forget_temp(&mut self, tmp: &Path) {
        self.temps.retain(|t| t != tmp);
    }

    /// Creates `dir` and its missing ancestors, recording each folder made.
    pub fn create_folders(&mut self, dir: &Path) -> std::io::Result<()> {
        let mut missing = Vec::new();
        let mut d = dir;
        loop {
            match std::fs::metadata(d) {
                Ok(m) if m.is_dir() => break,
                Ok(_) => {
                    return Err(std::io::Error::new(
                        std::io::ErrorKind::AlreadyExists,
                        format!("{} exists and is not a folder", d.display()),
                    ))
                }
                Err(_) => missing.push(d.to_path_buf()),
            }
            match d.parent().filter(|p| !p.as_os_str().is_empty()) {
                Some(p) => d = p,
                None => break,
            }
        }
        for m in missing.into_iter().rev() {
            match std::fs::create_dir(&m) {
                Ok(()) => self.folders.push(m),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && m.is_dir() => {}
                Err(e) => return Err(e),
            }
        }
        Ok(())
    }

    /// The folders this run created, newest first (each must be fsynced in
    /// its parent once files are committed into it).
    pub fn created_folders(&self) -> impl Iterator<Item = &Path> {
        self.folders.iter().rev().map(PathBuf::as_path)
    }

    /// Removes the created folders that are empty, newest first; the others
    /// still hold a live temporary and are removed with the last one.
    pub fn prune_folders(&mut self) {
        let mut kept = Vec::new();
        for f in self.folders.drain(..).rev() {
            if std::fs::remove_dir(&f).is_err() && f.is_dir() {
                kept.push(f);
            }
        }
        kept.reverse();
        self.folders = kept;
    }

    /// After a successful commit the created folders that hold the
    /// committed `files` are no longer this run's to remove.
    pub fn keep_folders_of(&mut self, files: &[&Path]) {
        self.folders
            .retain(|f| !files.iter().any(|p| p.starts_with(f)));
    }

    /// Removes every temporary and every empty created folder.
    fn clean_all(&mut self) {
        for t in std::mem::take(&mut self.temps) {
            let _ = std::fs::remove_file(t);
        }
        self.prune_folders();
    }
}

/// Starts the thread that cleans up on SIGINT and SIGTERM and exits with
/// status 128 + signal. SIGPIPE gets its default action back (Rust ignores
/// it): when the reader of stdout or of a FIFO goes away (`| head`), the run
/// ends silently with status 141, as any Unix filter does, rather than with
/// an error. (Temporaries of a run whose other output is such a pipe can then
/// stay behind; no command prints on stdout while it has temporaries.)
pub fn install_signal_cleanup() -> std::io::Result<()> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    // SAFETY: setting a signal's disposition to SIG_DFL runs no code of ours.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM])?;
    std::thread::Builder::new()
        .name("signal-cleanup".into())
        .spawn(move || {
            for sig in signals.forever() {
                // Held until exit: no temporary is created or committed after.
                let mut live = lock();
                live.clean_all();
                let stop = ON_SIGNAL.lock().ok().and_then(|mut s| s.take());
                match stop {
                    // A server's stop: it returns and the run ends with 0;
                    // a second signal exits at once.
                    Some(stop) => {
                        drop(live);
                        stop();
                    }
                    None => std::process::exit(128 + sig),
                }
            }
        })?;
    Ok(())
}

/// What the first SIGINT or SIGTERM does instead of exiting
/// ([`on_signal`]).
type Stop = Box<dyn FnOnce() + Send>;
static ON_SIGNAL: Mutex<Option<Stop>> = Mutex::new(None);

/// Makes the first SIGINT or SIGTERM call `stop` (after the cleanup)
/// instead of exiting with 128 + signal: a command that serves until
/// interrupted (`explore`) stops cleanly and exits with 0. A second signal
/// exits as usual.
pub fn on_signal(stop: impl FnOnce() + Send + 'static) {
    if let Ok(mut slot) = ON_SIGNAL.lock() {
        *slot = Some(Box::new(stop));
    }
}
