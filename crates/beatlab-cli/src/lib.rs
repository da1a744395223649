//! The `beatlab` command: a thin layer over the `beatlab` library.
//!
//! All of the command is this library (`beatlab_cli`); the binary
//! (`src/main.rs`) only calls [`main`], so the command's code is compiled once
//! and linked by both the binary and the integration tests (issue 27: a
//! binary's unit-test harness compiled the whole CLI a second time). The
//! library has no stable API: it is the binary's, and its tests'
//! (`tests/unit/`, through the hidden `__internals` module).
//!
//! [`main`] calls `run`, and maps every outcome to its exit status in one
//! place: 0 when done, 1 when a run printed its result but the result is a
//! failure the user asked to hear of ([`Outcome::Unmet`]: a design target
//! not met within its bounds), 2 for every error (one message on stderr;
//! nothing is printed on stdout).
//! SIGINT and SIGTERM remove the run's temporaries and exit with 130 and 143
//! ([`output::install_signal_cleanup`]).

#![deny(clippy::undocumented_unsafe_blocks)]

mod cli;
mod commands;
mod export;
mod figures;
mod format;
mod output;

// Not a stable API: the items the crate's own tests (tests/unit/) reach;
// see `internals.rs`.
#[doc(hidden)]
#[path = "internals.rs"]
pub mod __internals;

use std::process::ExitCode;

/// How a run that did not fail with an error ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Everything asked for was computed and written (exit status 0).
    Done,
    /// The result was printed and written, but it says the goal was not
    /// reached (an unmet design target): exit status 1.
    Unmet,
}

/// Runs the command on the process's arguments and returns its exit status
/// (the binary's whole `main`).
pub fn main() -> ExitCode {
    match run() {
        Ok(Outcome::Done) => ExitCode::SUCCESS,
        Ok(Outcome::Unmet) => ExitCode::from(1),
        Err(err) => {
            eprintln!("beatlab: error: {err:#}");
            ExitCode::from(2)
        }
    }
}

fn run() -> anyhow::Result<Outcome> {
    use anyhow::Context;
    use clap::Parser;
    output::install_signal_cleanup().context("cannot install the signal handlers")?;
    let cli = match cli::Cli::try_parse() {
        Ok(c) => c,
        // A usage error is one line, as every other error (exit status 2).
        Err(e) if e.use_stderr() => anyhow::bail!("{}", clap_one_line(&e)),
        Err(e) => {
            // --help and --version print to stdout and succeed.
            let _ = e.print();
            std::process::exit(0);
        }
    };
    commands::dispatch(cli)
}

/// clap's message on one line: its `error: ` prefix dropped, and
/// everything from the usage on, the other lines (possible values,
/// tips) joined with `; `.
fn clap_one_line(e: &clap::Error) -> String {
    use clap::CommandFactory;
    if e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
        let commands: Vec<String> = cli::Cli::command()
            .get_subcommands()
            .map(|c| c.get_name().to_string())
            .collect();
        return format!(
            "give a command: {} (beatlab --help says more)",
            commands.join(", ")
        );
    }
    let text = e.render().to_string();
    let parts: Vec<&str> = text
        .lines()
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .map(|l| l.strip_prefix("error: ").unwrap_or(l))
        .collect();
    if parts.is_empty() {
        format!("{:?}", e.kind())
    } else {
        parts.join("; ")
    }
}
