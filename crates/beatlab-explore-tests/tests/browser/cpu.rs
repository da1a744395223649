//! CPU time of processes from `/proc` (Linux; nothing elsewhere): the
//! server's and each kind of Chromium process's, so that the latency tests
//! can say how much of a move is work and how much is waiting for a core
//! on a loaded machine.

use std::collections::BTreeMap;

/// Clock ticks per second (`sysconf(_SC_CLK_TCK)`).
fn ticks_per_s() -> f64 {
    // SAFETY: sysconf reads a constant of the system; no memory is touched.
    unsafe { libc::sysconf(libc::_SC_CLK_TCK) as f64 }
}

/// The fields of `/proc/PID/stat` after the command's `) `: state is
/// `[0]`, ppid `[1]`, pgrp `[2]`, utime `[11]`, stime `[12]`.
fn stat(pid: &str) -> Option<Vec<String>> {
    let text = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    Some(
        text.rsplit_once(") ")?
            .1
            .split(' ')
            .map(str::to_string)
            .collect(),
    )
}

fn used_ms(fields: &[String]) -> Option<f64> {
    let ticks = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    let per_s = ticks_per_s();
    (per_s > 0.0).then(|| ticks * 1e3 / per_s)
}

/// The CPU time (user + system) process `pid` has used, ms.
pub fn cpu_ms(pid: u32) -> Option<f64> {
    used_ms(&stat(&pid.to_string())?)
}

/// The CPU time used by the processes of process group `group`, ms, summed
/// by kind: Chromium's `--type=` (`renderer`, `gpu-process`, `zygote`), a
/// utility process by its service (`network`, `storage`, …), else
/// `browser`.
pub fn group_cpu_ms(group: u32) -> BTreeMap<String, f64> {
    let mut by = BTreeMap::new();
    let Ok(dir) = std::fs::read_dir("/proc") else {
        return by;
    };
    for entry in dir.flatten() {
        let pid = entry.file_name().to_string_lossy().into_owned();
        if !pid.bytes().all(|b| b.is_ascii_digit()) {
            continue;
        }
        let Some(fields) = stat(&pid) else { continue };
        if fields.get(2).map(String::as_str) != Some(group.to_string().as_str()) {
            continue;
        }
        let cmdline = std::fs::read(format!("/proc/{pid}/cmdline")).unwrap_or_default();
        let args: Vec<String> = cmdline
            // (Chromium's children rewrite their command line: one string,
            // the arguments separated by spaces.)
            .split(|b| *b == 0 || *b == b' ')
            .map(|a| String::from_utf8_lossy(a).into_owned())
            .collect();
        let value = |key: &str| {
            args.iter()
                .find_map(|a| a.strip_prefix(key).map(str::to_string))
        };
        let kind = match value("--type=").as_deref() {
            Some("utility") => value("--utility-sub-type=")
                .and_then(|s| s.split('.').next().map(str::to_string))
                .unwrap_or_else(|| "utility".into()),
            Some(t) => t.to_string(),
            None => "browser".into(),
        };
        if let Some(ms) = used_ms(&fields) {
            *by.entry(kind).or_insert(0.0) += ms;
        }
    }
    by
}
