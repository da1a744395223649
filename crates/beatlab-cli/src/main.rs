//! The `beatlab` command: a thin layer over the `beatlab` library.
//!
//! `main` calls [`run`], and maps every error to one message on stderr and
//! exit status 2 in one place. Nothing is printed on stdout on failure.
//! SIGINT and SIGTERM remove the run's temporaries and exit with 130 and 143
//! ([`output::install_signal_cleanup`]).

#![deny(clippy::undocumented_unsafe_blocks)]

mod cli;
mod commands;
mod export;
mod figures;
mod format;
mod output;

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
