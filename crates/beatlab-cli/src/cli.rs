//! Command-line definitions (clap). Every option states its unit.

use clap::{Args, Parser, Subcommand};

/// Vibration analysis of coupled lumped-parameter oscillators.
///
/// Models are TOML files or presets (paper, chain, pendulums, free-pair).
/// All values are SI unless a unit is written ("20 N/cm", "5 ms", "1 cm").
/// Errors go to stderr with exit status 2.
#[derive(Debug, Parser)]
#[command(name = "beatlab", version, about, long_about = None, propagate_version = true)]
pub struct Cli {
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Natural frequencies, mode shapes, amplitude ratios and beat period.
    ///
    /// Prints the derivation as in the paper: inertia and stiffness
    /// coefficients a_ij (kg) and c_ij (N/m), M, K, the characteristic
    /// polynomial A k⁴ − B k² + C (n = 2), eigenvalues k² (rad²/s²), ω (rad/s),
    /// f (Hz), periods (s), shapes, ratios r_i, T_b (s) and the self-checks.
    Modes(ModesArgs),
}

/// Which model, and parameter overrides.
#[derive(Debug, Args, Clone)]
pub struct ModelArgs {
    /// A model file (.toml) or a preset: paper, chain, pendulums, free-pair.
    #[arg(value_name = "MODEL", default_value = "paper")]
    pub model: String,

    /// Override a parameter: NAME=VALUE, VALUE in SI or with a unit
    /// (e.g. --set c1=2500 or --set "c1=25 N/cm"). Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

/// `beatlab modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub model: ModelArgs,

    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}
