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
