//! The browser tests' harness: headless Chromium driven over the DevTools
//! protocol (CDP), the `beatlab explore` server under test, and the checks
//! on what the browser produced (screenshots, downloads).
//!
//! # The client, and why it is hand-written
//!
//! CDP is JSON messages: commands `{"id", "method", "params", "sessionId"}`,
//! answered by `{"id", "result"}` or `{"id", "error"}`, and events
//! `{"method", "params", "sessionId"}`. Chromium offers it over a WebSocket
//! (`--remote-debugging-port`, the port in `DevToolsActivePort`) or over two
//! pipes (`--remote-debugging-pipe`: it reads commands from fd 3 and writes to
//! fd 4, each message ended by a NUL byte — Puppeteer's default transport).
//! This client uses the pipes: no port, no WebSocket, no new dependency
//! (`libc`, already built for the CLI, maps the two descriptors), and Chromium
//! exits by itself when the test process dies (its end of the pipe closes).
//!
//! What the crates would cost the README's test command (issue 27's build
//! time), each built alone in release mode from a fresh target directory on
//! this 2-core machine (CPU time user + sys, `/usr/bin/time`; the machine
//! was loaded, so compare CPU, not wall):
//!
//! | client | CPU | crates built |
//! |---|---|---|
//! | `tungstenite` 0.30 (sync WebSocket, for a client of our own) | 24.7 + 3.5 s | 27 |
//! | `chromiumoxide` 0.9 (tokio, reqwest, generated CDP types) | 401.1 + 26.3 s (peak 2.6 GB: `chromiumoxide_cdp` alone took 21 min of wall time, niced) | 113 |
//! | `headless_chrome` 1.0 (generated CDP types, ureq with rustls and aws-lc, zip) | 382.2 + 38.9 s (peak 2.6 GB) | 128 |
//! | these pipes (`libc`, `serde_json`, `base64`, `png`, `tempfile`: all already built by the workspace) | 0 s | 0 |
//!
//! The generated CDP types of the two crates are what costs; these tests use
//! about twenty methods and five events, which [`cdp`] names as strings.
//!
//! # What the harness collects
//!
//! Every event of the page is kept. [`cdp::Page::problems`] turns them into
//! the list a clean page must leave empty: `console.error`/`console.assert`
//! (`Runtime.consoleAPICalled`), uncaught exceptions and rejected promises
//! (`Runtime.exceptionThrown`), browser log errors such as CSP violations
//! (`Log.entryAdded` at level `error`), requests that failed
//! (`Network.loadingFailed`, except the ones the page cancelled itself:
//! aborting a stale request is the page coalescing a drag, not a failure)
//! and responses with status ≥ 400 (`Network.responseReceived`).
//!
//! Every wait has a deadline ([`cdp::COMMAND_TIMEOUT`] for a command, an
//! explicit one for conditions): a hung browser fails its test in bounded
//! time, and [`chromium::Chromium`] kills the browser's process group on drop.
//!
//! # Skipping
//!
//! Without Chromium (`BEATLAB_CHROMIUM`, else `/usr/bin/chromium`, else
//! `chromium` on `PATH`) the browser tests print a notice and pass, unless
//! `BEATLAB_BROWSER_TESTS=required` (as `.ci/run` sets), then they fail.

pub mod cdp;
pub mod chromium;
pub mod cpu;
pub mod explorer;
pub mod fixture;
pub mod image;
pub mod input;
pub mod problems;

use std::io::Write;

/// Prints `message` on the terminal even while the test harness captures
/// the output of passing tests (which captures `print!`, not writes to the
/// stderr handle): the skip notices and the measured latencies.
pub fn notice(message: &str) {
    let _ = writeln!(std::io::stderr(), "{message}");
}

/// A new page in a new headless Chromium, or `None` (after a printed notice)
/// when Chromium is absent and the browser tests are not required.
///
/// # Panics
/// When Chromium is absent and `BEATLAB_BROWSER_TESTS=required`, or when it
/// is present but does not start or answer.
pub fn page(test: &str) -> Option<cdp::Page> {
    let path = match chromium::locate() {
        Ok(path) => path,
        Err(why) => {
            assert!(
                !chromium::required(),
                "{test}: BEATLAB_BROWSER_TESTS=required but {why}"
            );
            notice(&format!(
                "{test}: skipped: {why} (set BEATLAB_BROWSER_TESTS=required to fail instead)"
            ));
            return None;
        }
    };
    let browser = chromium::Chromium::launch(&path)
        .unwrap_or_else(|e| panic!("{test}: {} did not start: {e}", path.display()));
    Some(cdp::Page::open(browser).unwrap_or_else(|e| panic!("{test}: no page: {e}")))
}
