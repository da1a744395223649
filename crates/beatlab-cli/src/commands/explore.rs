//! `beatlab explore`: args → [`beatlab_explore::ExploreOptions`] → a bound
//! [`beatlab_explore::Server`] → its URL as the first line of stdout
//! (flushed: a script or test reads the port of `--port 0` from it) →
//! serve until SIGINT/SIGTERM, which stop the server (exit status 0)
//! instead of the usual 130/143 ([`crate::output::on_signal`]).
//!
//! `--open` starts the system's browser on the URL (`xdg-open`, `open` on
//! macOS); when there is none the server says so on stderr and serves on.

use crate::cli::ExploreArgs;
use std::io::Write as _;

/// Serves the explorer until interrupted.
///
/// # Errors
/// The model's or an override's (the library's message), an address that
/// cannot be listened on.
pub fn run(args: &ExploreArgs) -> anyhow::Result<()> {
    let defaults = beatlab_explore::ExploreOptions::default();
    let options = beatlab_explore::ExploreOptions {
        model: args.model.model.clone(),
        set: args.model.set.clone(),
        bind: args.bind.unwrap_or(defaults.bind),
        port: args.port,
        ..defaults
    };
    let server = beatlab_explore::Server::bind(&options)?;
    let url = server.url();
    let mut out = std::io::stdout().lock();
    writeln!(out, "{url}")?;
    out.flush()?;
    drop(out);
    eprintln!(
        "beatlab explore: serving model {} on {}; Ctrl-C stops",
        options.model,
        server.addr()
    );
    let stopper = server.stopper();
    crate::output::on_signal(move || stopper.stop());
    if args.open {
        open_browser(&url);
    }
    server.run();
    eprintln!("beatlab explore: stopped");
    Ok(())
}

/// Starts the system's browser on `url`; a missing opener is a warning.
fn open_browser(url: &str) {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else {
        "xdg-open"
    };
    let child = std::process::Command::new(opener)
        .arg(url)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn();
    match child {
        // Reaped by a thread, so that it leaves no zombie behind.
        Ok(mut c) => {
            let _ = std::thread::Builder::new()
                .name("browser".into())
                .spawn(move || c.wait());
        }
        Err(e) => {
            eprintln!("beatlab explore: warning: cannot start {opener} ({e}): open {url} yourself")
        }
    }
}
