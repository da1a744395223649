//! Finding, starting and killing headless Chromium, and the DevTools pipe:
//! Chromium reads commands from its fd 3 and writes answers and events to its
//! fd 4, each message a JSON text ended by one NUL byte
//! (`--remote-debugging-pipe`).
//!
//! The browser runs in its own process group with a fresh profile directory
//! (removed on drop); dropping [`Chromium`] kills the group (the browser, its
//! renderers and its GPU/utility processes) with SIGKILL and reaps it.

use std::io::{BufRead, BufReader, PipeWriter, Write};
use std::os::fd::AsRawFd;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::time::Instant;

use serde_json::Value;

/// The browser window's size in CSS pixels (the screenshot's size).
pub const WINDOW: (u32, u32) = (1280, 900);

/// Whether `BEATLAB_BROWSER_TESTS=required`: a missing Chromium fails the
/// browser tests instead of skipping them.
pub fn required() -> bool {
    std::env::var("BEATLAB_BROWSER_TESTS").is_ok_and(|v| v == "required")
}

/// The Chromium to run: `BEATLAB_CHROMIUM` if set, else `/usr/bin/chromium`
/// (Debian's package), else `chromium` or `chromium-browser` on `PATH`.
///
/// # Errors
/// A sentence saying what was looked for, when none exists.
pub fn locate() -> Result<PathBuf, String> {
    if let Some(path) = std::env::var_os("BEATLAB_CHROMIUM") {
        let path = PathBuf::from(path);
        return if path.is_file() {
            Ok(path)
        } else {
            Err(format!("BEATLAB_CHROMIUM={} is not a file", path.display()))
        };
    }
    let debian = Path::new("/usr/bin/chromium");
    if debian.is_file() {
        return Ok(debian.to_path_buf());
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    for dir in std::env::split_paths(&path) {
        for name in ["chromium", "chromium-browser"] {
            if dir.join(name).is_file() {
                return Ok(dir.join(name));
            }
        }
    }
    Err(
        "no Chromium: neither /usr/bin/chromium nor chromium on PATH \
         (Debian: apt-get install chromium; or set BEATLAB_CHROMIUM)"
            .to_string(),
    )
}

/// A running headless Chromium and its DevTools pipe.
pub struct Chromium {
    child: Child,
    to_browser: PipeWriter,
    from_browser: Receiver<Value>,
    profile: tempfile::TempDir,
}

impl Chromium {
    /// Starts `path` headless with a fresh profile, a [`WINDOW`]-sized
    /// window and the DevTools pipe; as root, without the sandbox (which
    /// Chromium refuses to run as root).
    ///
    /// # Errors
    /// When the pipes or the process cannot be made.
    pub fn launch(path: &Path) -> std::io::Result<Self> {
        let profile = tempfile::Builder::new()
            .prefix("beatlab-chromium-")
            .tempdir()?;
        let (child_reads, to_browser) = std::io::pipe()?;
        let (from_child, child_writes) = std::io::pipe()?;
        let log = std::fs::File::create(profile.path().join("chromium.log"))?;
        let mut command = Command::new(path);
        command
            .args([
                "--headless",
                "--disable-gpu",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--disable-extensions",
                "--disable-default-apps",
                "--disable-dev-shm-usage",
                "--no-first-run",
                "--no-default-browser-check",
                "--mute-audio",
                "--hide-scrollbars",
                "--remote-debugging-pipe",
            ])
            .arg(format!("--window-size={},{}", WINDOW.0, WINDOW.1))
            .arg(format!("--user-data-dir={}", profile.path().display()))
            .arg("about:blank")
            // Chromium's singleton socket goes in a fresh folder of TMPDIR,
            // which a killed browser leaves behind: inside the profile, it
            // is removed with it.
            .env("TMPDIR", profile.path())
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(log)
            .process_group(0);
        // SAFETY: geteuid has no preconditions.
        if unsafe { libc::geteuid() } == 0 {
            command.arg("--no-sandbox");
        }
        let (read_fd, write_fd) = (child_reads.as_raw_fd(), child_writes.as_raw_fd());
        // SAFETY: between fork and exec only async-signal-safe calls
        // (fcntl, dup2, close) on descriptors this process owns. The pipes'
        // own descriptors are close-on-exec; their copies on 3 and 4 are not.
        unsafe {
            command.pre_exec(move || {
                let read_copy = libc::fcntl(read_fd, libc::F_DUPFD, 10);
                let write_copy = libc::fcntl(write_fd, libc::F_DUPFD, 10);
                if read_copy < 0
                    || write_copy < 0
                    || libc::dup2(read_copy, 3) < 0
                    || libc::dup2(write_copy, 4) < 0
                {
                    return Err(std::io::Error::last_os_error());
                }
                libc::close(read_copy);
                libc::close(write_copy);
                Ok(())
            });
        }
        let child = command.spawn()?;
        drop((child_reads, child_writes));
        let (sender, from_browser) = mpsc::channel();
        std::thread::spawn(move || {
            let mut reader = BufReader::new(from_child);
            let mut message = Vec::new();
            loop {
                message.clear();
                match reader.read_until(0, &mut message) {
                    Ok(0) | Err(_) => return,
                    Ok(_) => {}
                }
                if message.last() == Some(&0) {
                    message.pop();
                }
                let Ok(value) = serde_json::from_slice::<Value>(&message) else {
                    continue;
                };
                if sender.send(value).is_err() {
                    return;
                }
            }
        });
        Ok(Self {
            child,
            to_browser,
            from_browser,
            profile,
        })
    }

    /// Sends one message.
    ///
    /// # Errors
    /// When the browser has closed its end of the pipe.
    pub fn send(&mut self, message: &Value) -> std::io::Result<()> {
        let mut bytes = serde_json::to_vec(message).expect("a JSON value serialises");
        bytes.push(0);
        self.to_browser.write_all(&bytes)
    }

    /// The next message, waiting until `deadline` at most.
    ///
    /// # Errors
    /// "timed out", or, when the browser has exited, what its log ends with.
    pub fn receive(&mut self, deadline: Instant) -> Result<Value, String> {
        let wait = deadline.saturating_duration_since(Instant::now());
        match self.from_browser.recv_timeout(wait) {
            Ok(value) => Ok(value),
            Err(RecvTimeoutError::Timeout) => Err("timed out".to_string()),
            Err(RecvTimeoutError::Disconnected) => Err(format!(
                "the browser closed its pipe (exit: {:?}); its log ends:\n{}",
                self.child.try_wait().ok().flatten(),
                self.log_tail()
            )),
        }
    }

    /// The next message if one has arrived.
    pub fn try_receive(&mut self) -> Option<Value> {
        self.from_browser.try_recv().ok()
    }

    /// The last 2 000 bytes of the browser's stderr, for failure messages.
    pub fn log_tail(&self) -> String {
        let log = std::fs::read(self.profile.path().join("chromium.log")).unwrap_or_default();
        String::from_utf8_lossy(&log[log.len().saturating_sub(2000)..]).into_owned()
    }

    /// The CPU time its processes have used, ms, by kind (renderer,
    /// gpu-process, network, browser, …; [`super::cpu::group_cpu_ms`]).
    pub fn cpu_ms(&self) -> std::collections::BTreeMap<String, f64> {
        super::cpu::group_cpu_ms(self.child.id())
    }

    /// The profile directory (fresh, removed on drop).
    pub fn profile(&self) -> &Path {
        self.profile.path()
    }
}

impl Drop for Chromium {
    fn drop(&mut self) {
        let group = self.child.id() as libc::pid_t;
        // SAFETY: kill has no memory preconditions; the group is the one
        // `process_group(0)` made for this child.
        unsafe {
            libc::kill(-group, libc::SIGKILL);
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
