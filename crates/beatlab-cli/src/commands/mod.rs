//! One module per subcommand.

mod map;
mod modes;
mod paper;
mod plot;
mod simulate;
mod sweep;

use crate::cli::{Cli, Command, ModelArgs};
use beatlab::model::Model;

/// Runs the chosen subcommand.
pub fn dispatch(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Modes(a) => modes::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Map(a) => map::run(&a),
        Command::Paper(a) => paper::run(&a),
        Command::Plot(a) => plot::run(&a),
    }
}

/// Loads the model and applies `--set` overrides in order.
pub fn load_model(args: &ModelArgs) -> beatlab::Result<Model> {
    let mut model = Model::load(&args.model)?;
    for s in &args.set {
        model.apply_override(s)?;
    }
    Ok(model)
}

/// A library error about a value the user gave as flag `--F`, where `F` is
/// the field the library names (`rtol`, `atol`, `mode`): the message names
/// the flag (`--rtol = 2 is out of range: 0 < rtol < 1`). Other errors pass
/// unchanged.
pub fn flagged(e: beatlab::Error) -> beatlab::Error {
    match e {
        beatlab::Error::OutOfRange {
            field,
            value,
            allowed,
        } => beatlab::Error::OutOfRange {
            field: format!("--{field}"),
            value,
            allowed,
        },
        e => e,
    }
}
