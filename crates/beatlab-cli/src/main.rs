//! The `beatlab` command: a thin layer over the `beatlab` library.
//!
//! `main` calls [`run`], and maps every error to one message on stderr and
//! exit status 2 in one place. Nothing is printed on stdout on failure.
//! SIGINT and SIGTERM remove the run's temporaries and exit with 130 and 143
//! ([`output::install_signal_cleanup`]).

mod cli;
mod commands;
mod figures;
mod format;
mod output;
mod report;

use std::process::ExitCode;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("beatlab: error: {err:#}");
            ExitCode::from(2)
        }
    }
}

fn run() -> anyhow::Result<()> {
    use anyhow::Context;
    use clap::Parser;
    output::install_signal_cleanup().context("cannot install the signal handlers")?;
    let cli = match cli::Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            // --help and --version print to stdout and succeed; usage errors exit 2.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            std::process::exit(code);
        }
    };
    commands::dispatch(cli)
}
