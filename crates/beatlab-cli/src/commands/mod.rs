//! One module per subcommand.

mod csv_pipe;
mod equations;
mod explore;
pub mod frf;
mod identify;
mod map;
pub(crate) mod modes;
mod paper;
mod plot;
mod progress;
mod simulate;
mod sweep;
mod tune;

use crate::cli::{Cli, Command, ModelArgs, RecordArgs};
use crate::Outcome;
use anyhow::Context;
use beatlab::error::ModelError;
use beatlab::facade::{
    parse_quantity, Dimension, Model, ParamRange, RecordDefaults, Spacing, TimeGrid, DEFAULT_DT_S,
};

/// Runs the chosen subcommand.
pub fn dispatch(cli: Cli) -> anyhow::Result<Outcome> {
    let done = |r: anyhow::Result<()>| r.map(|()| Outcome::Done);
    match cli.command {
        Command::Modes(a) => done(modes::run(&a)),
        Command::Simulate(a) => done(simulate::run(&a)),
        Command::Frf(a) => done(frf::run(&a)),
        Command::Sweep(a) => done(sweep::run(&a)),
        Command::Map(a) => done(map::run(&a)),
        Command::Paper(a) => done(paper::run(&a)),
        Command::Plot(a) => done(plot::run(&a)),
        Command::Tune(a) => tune::run(&a),
        Command::Explore(a) => done(explore::run(&a)),
        Command::Identify(a) => done(identify::run(&a)),
    }
}

/// The study of `--model` with the `--set` overrides applied in order
/// (errors of an override name the option).
pub fn load_study(args: &ModelArgs) -> anyhow::Result<beatlab::Study> {
    let mut study = beatlab::Study::load(&args.model)?;
    for s in &args.set {
        study.set(s).context("--set")?;
    }
    Ok(study)
}

/// Parses the range `text` given with the option `flag` (errors name the option).
pub fn parse_range(
    flag: &str,
    text: &str,
    spacing: Spacing,
    model: &Model,
) -> anyhow::Result<ParamRange> {
    ParamRange::parse(text, spacing, model).with_context(|| flag.to_string())
}

/// `--duration` and `--dt` in s, each the default when not given (the
/// model's [`RecordDefaults::duration_s`]: at least 10 s, four beat
/// periods when longer; [`DEFAULT_DT_S`]), checked as a grid for `n`
/// coordinates. A refused default is called one (`--dt = 0.001 (the
/// default) is out of range: …`, `… no longer than the duration 10 s (the
/// default --duration)`), never quoted as if typed.
pub fn record(args: &RecordArgs, defaults: RecordDefaults) -> anyhow::Result<(f64, f64)> {
    let n = defaults.dof;
    let read = |flag: &str, given: &Option<String>, default: f64| match given {
        Some(text) => Ok(parse_quantity(flag, text, Some(Dimension::TIME))?.si),
        None => Ok::<f64, anyhow::Error>(default),
    };
    let duration = read("--duration", &args.duration, defaults.duration_s)?;
    let dt = read("--dt", &args.dt, DEFAULT_DT_S)?;
    TimeGrid::new(duration, dt, n).map_err(|e| match e {
        beatlab::Error::Model(ModelError::OutOfRange {
            field,
            value,
            allowed,
        }) => {
            let defaulted = match field.as_str() {
                "duration" => args.duration.is_none(),
                "dt" => args.dt.is_none(),
                _ => false,
            };
            let value = if defaulted {
                format!("{value} (the default)")
            } else {
                value
            };
            // "a step no longer than the duration 10 s": name a default one.
            let allowed =
                if field == "dt" && args.duration.is_none() && allowed.contains("duration") {
                    format!("{allowed} (the default --duration)")
                } else {
                    allowed
                };
            flagged(
                ModelError::OutOfRange {
                    field,
                    value,
                    allowed,
                }
                .into(),
            )
        }
        e => e,
    })?;
    Ok((duration, dt))
}

/// A library error about a value the user gave as flag `--F`, where `F` is
/// the field the library names (`rtol`, `atol`, `mode`, `duration`, `dt`,
/// `x0`, `v0`; `duration/dt` names both): the message names
/// the flag (`--rtol = 2 is out of range: 0 < rtol < 1`). Other errors pass
/// unchanged.
pub fn flagged(e: beatlab::Error) -> beatlab::Error {
    match e {
        beatlab::Error::Model(ModelError::OutOfRange {
            field,
            value,
            allowed,
        }) => ModelError::OutOfRange {
            // `duration/dt` names two options.
            field: field
                .split('/')
                .map(|f| format!("--{f}"))
                .collect::<Vec<_>>()
                .join("/"),
            value,
            allowed,
        }
        .into(),
        e => e,
    }
}

/// Writes `--out` (atomically) with `csv`, then prints the JSON of `value`
/// or the text of `render` (`sweep` on the dense and the sparse path).
pub(super) fn emit_sweep<T: serde::Serialize>(
    args: &crate::cli::SweepArgs,
    value: &T,
    csv: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
    render: impl FnOnce() -> String,
) -> anyhow::Result<()> {
    if let Some(path) = &args.out {
        crate::output::write_atomic_with(path, |w| Ok(csv(w)?))?;
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(value)?);
    } else {
        print!("{}", render());
        if let Some(path) = &args.out {
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}
