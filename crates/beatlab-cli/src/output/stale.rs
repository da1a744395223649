//! Temporaries left by runs that were killed (SIGKILL, a crash, a power
//! loss): removed by the next run that writes into their folder.
//!
//! A run's hidden files are `.NAME.tmp-PID` (an output being written) and
//! `.NAME.old-PID` (the previous version kept during a commit), PID its
//! process id ([`hidden_name`](super::atomic::hidden_name)). Before the
//! first file of a run is created in a folder, every entry of that folder
//! whose name has exactly this form (PID in decimal without leading zeros,
//! not this process's) and which is a regular file is removed when its
//! process is gone:
//!
//! - no process has that PID (`kill(PID, 0)` fails with `ESRCH`); or
//! - the process with that PID started after the file was last modified
//!   (by more than [`START_SLACK_S`]: `/proc/PID/stat` gives the start in
//!   clock ticks after boot, `/proc/stat` the boot time in whole seconds), so
//!   the PID was reused and the file is not that process's.
//!
//! A temporary of a live run (into the same folder at the same time) is
//! left alone. Failures to look or to remove are ignored: the cleanup never
//! stops a run.

use std::path::Path;
use std::time::{Duration, SystemTime};

/// The uncertainty of a process's start time from `/proc` (the boot time
/// is in whole seconds).
pub const START_SLACK_S: u64 = 2;

/// The PID of a run's hidden file `name`, if `name` is `.NAME.tmp-PID` or
/// `.NAME.old-PID` exactly.
pub fn owner(name: &str) -> Option<u32> {
    let rest = name.strip_prefix('.')?;
    let (head, pid) = rest.rsplit_once('-')?;
    let base = head
        .strip_suffix(".tmp")
        .or_else(|| head.strip_suffix(".old"))?;
    let leading_zero = pid.len() > 1 && pid.starts_with('0');
    let valid = !base.is_empty()
        && !pid.is_empty()
        && pid.bytes().all(|b| b.is_ascii_digit())
        && !leading_zero;
    valid.then(|| pid.parse().ok()).flatten()
}

/// Removes the hidden files of dead runs from `dir` (module doc).
pub(super) fn remove_stale(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let me = std::process::id();
    for e in entries.flatten() {
        let name = e.file_name();
        let Some(pid) = name.to_str().and_then(owner) else {
            continue;
        };
        if pid == me {
            continue;
        }
        let Ok(meta) = std::fs::symlink_metadata(e.path()) else {
            continue;
        };
        if meta.is_file() && !written_by_live(pid, meta.modified().ok()) {
            let _ = std::fs::remove_file(e.path());
        }
    }
}

/// Whether a live process `pid` may have written a file last modified at
/// `modified`.
pub fn written_by_live(pid: u32, modified: Option<SystemTime>) -> bool {
    let Ok(raw) = i32::try_from(pid) else {
        return false;
    };
    if raw <= 0 {
        return false;
    }
    // SAFETY: signal 0 only checks that the process exists; nothing is sent.
    let alive = unsafe { libc::kill(raw, 0) } == 0
        || std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH);
    if !alive {
        return false;
    }
    match (modified, started(pid)) {
        (Some(m), Some(s)) => m + Duration::from_secs(START_SLACK_S) >= s,
        _ => true,
    }
}

/// When process `pid` started, from `/proc` (Linux); `None` elsewhere or if
/// it cannot be read.
pub fn started(pid: u32) -> Option<SystemTime> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // Field 22 (starttime); fields 3 on follow the `)` that ends the name.
    let after = &stat[stat.rfind(')')? + 1..];
    let ticks: u64 = after.split_whitespace().nth(19)?.parse().ok()?;
    let boot: u64 = std::fs::read_to_string("/proc/stat")
        .ok()?
        .lines()
        .find_map(|l| l.strip_prefix("btime "))?
        .trim()
        .parse()
        .ok()?;
    // SAFETY: sysconf only reads a configuration value.
    let hz = u64::try_from(unsafe { libc::sysconf(libc::_SC_CLK_TCK) })
        .ok()
        .filter(|&h| h > 0)?;
    let since_boot =
        Duration::from_secs(ticks / hz) + Duration::from_nanos((ticks % hz) * 1_000_000_000 / hz);
    Some(SystemTime::UNIX_EPOCH + Duration::from_secs(boot) + since_boot)
}
