//! The `beatlab` binary under test: `beatlab explore … --port 0` as a child
//! process (its URL read from its first line of stdout, killed on drop), and
//! `beatlab modes … --json`, the library's own answer the page is compared
//! with.
//!
//! beatlab-explore cannot depend on beatlab-cli (the CLI depends on it), so
//! the binary is found beside this test binary: `target/<profile>/beatlab`
//! (the test binary is `target/<profile>/deps/all-…`; this follows
//! `CARGO_TARGET_DIR`), or `BEATLAB_BIN`. `cargo test --workspace` builds it
//! before running any test; `cargo test -p beatlab-explore-tests` does not, and
//! then these tests fail saying so — a test never builds.

use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, SystemTime};

use super::cdp::Page;

/// How long `beatlab explore` may take to print its URL.
const START_TIMEOUT: Duration = Duration::from_secs(30);

/// The `beatlab` binary: `BEATLAB_BIN`, else the one beside the test binary.
///
/// # Panics
/// When it does not exist, or is older than a source file of the explorer
/// or the CLI (a stale binary would test old code), saying how to build it.
pub fn binary() -> PathBuf {
    if let Some(bin) = std::env::var_os("BEATLAB_BIN") {
        return PathBuf::from(bin);
    }
    let test = std::env::current_exe().expect("the test binary's path");
    let profile = test
        .parent()
        .and_then(Path::parent)
        .expect("the test binary is in target/<profile>/deps");
    let bin = profile.join("beatlab");
    let built = std::fs::metadata(&bin)
        .and_then(|m| m.modified())
        .unwrap_or_else(|_| {
            panic!(
                "{} does not exist: build it first (`cargo build --release -p beatlab-cli`, \
                 or run `cargo test --release --workspace`, which builds it), or set BEATLAB_BIN",
                bin.display()
            )
        });
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    for dir in ["beatlab-explore/src", "beatlab-cli/src"] {
        if let Some((newer, _)) = newest(&crates.join(dir)).filter(|(_, t)| *t > built) {
            panic!(
                "{} is older than {}: rebuild it (`cargo build --release -p beatlab-cli`)",
                bin.display(),
                newer.display()
            );
        }
    }
    bin
}

/// The most recently modified file under `dir`.
fn newest(dir: &Path) -> Option<(PathBuf, SystemTime)> {
    let mut best: Option<(PathBuf, SystemTime)> = None;
    for entry in std::fs::read_dir(dir).ok()?.flatten() {
        let path = entry.path();
        let found = if path.is_dir() {
            newest(&path)
        } else {
            entry
                .metadata()
                .and_then(|m| m.modified())
                .ok()
                .map(|t| (path, t))
        };
        if let Some((path, time)) = found {
            if best.as_ref().is_none_or(|(_, t)| time > *t) {
                best = Some((path, time));
            }
        }
    }
    best
}

/// A running `beatlab explore`.
pub struct Explorer {
    child: Child,
    /// The URL it printed (with its `?token=` if any).
    pub url: String,
}

impl Explorer {
    /// Starts `beatlab explore ARGS --port 0` and reads its URL: the first
    /// `http://` word of its first line of stdout.
    ///
    /// # Panics
    /// When it does not start, exits, or prints no URL within 30 s (with
    /// its stderr).
    pub fn start(args: &[&str]) -> Self {
        let mut child = Command::new(binary())
            .arg("explore")
            .args(args)
            .args(["--port", "0"])
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("beatlab explore starts");
        let stdout = child.stdout.take().expect("piped stdout");
        let (sender, receiver) = mpsc::channel();
        std::thread::spawn(move || {
            let mut lines = BufReader::new(stdout).lines();
            let _ = sender.send(lines.next());
            // Keep reading so the server never blocks on a full pipe.
            for _ in lines {}
        });
        let first = receiver.recv_timeout(START_TIMEOUT);
        let url = first.ok().flatten().and_then(Result::ok).and_then(|line| {
            line.split_whitespace()
                .find(|w| w.starts_with("http://"))
                .map(str::to_string)
        });
        let Some(url) = url else {
            let _ = child.kill();
            let mut stderr = String::new();
            if let Some(mut e) = child.stderr.take() {
                let _ = e.read_to_string(&mut stderr);
            }
            panic!("beatlab explore {args:?} printed no URL on its first line; stderr:\n{stderr}");
        };
        Self { child, url }
    }
}

impl Explorer {
    /// The CPU time (user + system) the server has used so far, in ms, from
    /// `/proc/PID/stat` (Linux; `None` elsewhere).
    pub fn cpu_ms(&self) -> Option<f64> {
        super::cpu::cpu_ms(self.child.id())
    }
}

impl Drop for Explorer {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The stdout of `beatlab ARGS` (which must succeed).
///
/// # Panics
/// When it fails, with its stderr.
pub fn beatlab(args: &[&str]) -> String {
    let output = Command::new(binary())
        .args(args)
        .output()
        .expect("beatlab runs");
    assert!(
        output.status.success(),
        "beatlab {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).expect("UTF-8 output")
}

/// `beatlab modes MODEL --set NAME=VALUE… --json`.
pub fn modes_json(model: &str, set: &[(String, String)]) -> String {
    let sets: Vec<String> = set.iter().map(|(n, v)| format!("{n}={v}")).collect();
    let mut args = vec!["modes", model];
    for s in &sets {
        args.extend(["--set", s]);
    }
    args.push("--json");
    beatlab(&args)
}

/// The text of the number `"frequency_hz"` of mode 1 in the JSON text of
/// `modes --json`, exactly as printed.
///
/// # Panics
/// When the text has no `"modes"` array with a `frequency_hz`, or when the
/// text read does not parse to the value serde_json reads there.
pub fn f1_text(modes_json: &str) -> String {
    // The top-level key of the pretty JSON (indented by two spaces), not the
    // `modes` of a beat-period pair.
    let modes = modes_json
        .find("\n  \"modes\": [")
        .expect("a top-level \"modes\" key");
    let key = "\"frequency_hz\":";
    let at = modes + modes_json[modes..].find(key).expect("a frequency_hz") + key.len();
    let text: String = modes_json[at..]
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || "+-.eE".contains(*c))
        .collect();
    // serde_json (without `float_roundtrip`) may read the last bit
    // differently from `str::parse`, which rounds correctly.
    let parsed: serde_json::Value = serde_json::from_str(modes_json).expect("JSON");
    let (read, json) = (
        text.parse::<f64>().expect("a number"),
        parsed["modes"][0]["frequency_hz"]
            .as_f64()
            .expect("mode 1's frequency_hz"),
    );
    assert!(
        (read - json).abs() <= 4.0 * f64::EPSILON * json.abs(),
        "the text {text} read as f1 is not mode 1's frequency_hz {json}"
    );
    text
}

/// How long the page may take to load and draw every figure (generous:
/// the machine is shared; a 100-DOF model's first answers take longest).
pub const READY: Duration = Duration::from_secs(120);

/// The page of a fresh `beatlab explore ARGS` in a fresh Chromium, loaded,
/// its every figure drawn (`body[data-state=ready]`); `None` when the
/// browser tests are skipped.
///
/// # Panics
/// When the server or the page fails, with the page's problems.
pub fn open(test: &str, args: &[&str]) -> Option<(Explorer, Page)> {
    let mut page = super::page(test)?;
    let explorer = Explorer::start(args);
    page.goto(&explorer.url, READY)
        .unwrap_or_else(|e| panic!("{test}: {e}"));
    wait_ready(&mut page, test);
    Some((explorer, page))
}

/// Waits for `body[data-state=ready]`.
///
/// # Panics
/// After [`READY`], or when the page says "error", with `#check-status`
/// and the page's problems.
pub fn wait_ready(page: &mut Page, test: &str) {
    let state = page
        .wait_until(
            "['ready', 'error'].includes(document.body.dataset.state) && document.body.dataset.state",
            READY,
            "body[data-state] ready",
        )
        .unwrap_or_else(|e| panic!("{test}: {e}"));
    if state != "ready" {
        let why = page.eval("document.querySelector('#check-status').textContent");
        panic!(
            "{test}: the page says {state}: {why:?}; problems: {:?}",
            page.problems()
        );
    }
}

/// The `data-value` of the modal table's f1 cell.
pub fn page_f1(page: &mut Page) -> String {
    let f1 = page
        .attribute(
            r#"td[data-field=frequency_hz][data-mode="1"]"#,
            "data-value",
        )
        .expect("the table is readable");
    f1.as_str()
        .unwrap_or_else(|| panic!("no f1 cell with a data-value ({f1})"))
        .to_string()
}

/// The `set` of the last request to `route` (e.g. `/api/modes`) sent after
/// the first `from` events, as (name, value) pairs.
///
/// # Panics
/// When no such request was sent or its body has no `set` object.
pub fn last_set(page: &mut Page, from: usize, route: &str) -> Vec<(String, String)> {
    let requests = page.requests(from);
    let (_, url, body) = requests
        .iter()
        .rev()
        .find(|(method, url, _)| {
            method == "POST" && url.split('?').next().unwrap_or(url).ends_with(route)
        })
        .unwrap_or_else(|| panic!("no POST {route} among {requests:?}"));
    let body: serde_json::Value = serde_json::from_str(body.as_deref().unwrap_or("null"))
        .unwrap_or_else(|e| panic!("the body of POST {url} is not JSON: {e}"));
    body["set"]
        .as_object()
        .unwrap_or_else(|| panic!("POST {url}: no \"set\" object in {body}"))
        .iter()
        .map(|(name, value)| {
            let text = value
                .as_str()
                .map_or_else(|| value.to_string(), str::to_string);
            (name.clone(), text)
        })
        .collect()
}

/// The problems of the page other than the given routes' HTTP errors (an
/// answer such as 422 with the library's message is how the API says a
/// model fails its checks; Chromium logs each as a network error too).
pub fn problems_except(page: &mut Page, routes: &[&str]) -> Vec<String> {
    page.problems()
        .into_iter()
        .filter(|p| {
            let http = p.starts_with("HTTP ") || p.starts_with("log: Failed to load resource");
            !(http && routes.iter().any(|r| p.contains(r)))
        })
        .collect()
}

/// Waits until the page is ready with an f1 other than `before`, and
/// returns it.
///
/// # Panics
/// After [`READY`].
pub fn wait_f1_change(page: &mut Page, test: &str, before: &str) -> String {
    let f1 = page
        .wait_until(
            &format!(
                "document.body.dataset.state === 'ready' && (v => v !== {} && v)(document.querySelector(\
                 'td[data-field=frequency_hz][data-mode=\"1\"]')?.dataset.value)",
                serde_json::json!(before)
            ),
            READY,
            "f1 to change",
        )
        .unwrap_or_else(|e| panic!("{test}: {e}"));
    f1.as_str().unwrap_or_default().to_string()
}

/// The page's problems other than answers `501 Not Implemented`: the
/// server's word for a route not built yet. Tests whose subject is not that
/// route use it; the clean-load test does not.
pub fn problems_but_unbuilt(page: &mut Page) -> Vec<String> {
    problems_but(page, &[501])
}

/// The page's problems but answers of the given statuses (e.g. 503, the
/// busy answer the page retries).
pub fn problems_but(page: &mut Page, statuses: &[u16]) -> Vec<String> {
    let skip = |p: &str| {
        statuses
            .iter()
            .any(|s| p.starts_with(&format!("HTTP {s}:")) || p.contains(&format!("status of {s}")))
    };
    page.problems().into_iter().filter(|p| !skip(p)).collect()
}
