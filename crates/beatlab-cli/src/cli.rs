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
    /// Free response in time: x(t), v(t), a(t), energies, FFT spectra and peaks.
    ///
    /// Writes response.csv (t,x…,v…,a…,T,U,E), spectrum.csv (f and one
    /// amplitude column per coordinate) and summary.json to --out; --json
    /// also prints the summary. Files are written to temporary names and
    /// renamed, so a failed run leaves no partial file.
    Simulate(SimulateArgs),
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

/// Time-integration methods.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodArg {
    /// Modal superposition, exact (the reference).
    Exact,
    /// Velocity Verlet, symplectic, 2nd order, step = --dt.
    Verlet,
    /// Newmark average acceleration, unconditionally stable, 2nd order, step = --dt.
    Newmark,
    /// Dormand–Prince 5(4), adaptive (--rtol, --atol), dense output at --dt.
    Rk45,
}

/// Spectral windows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum WindowArg {
    /// Periodic Hann window.
    Hann,
    /// Rectangular (no window).
    Rect,
}

/// `beatlab simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub model: ModelArgs,

    /// Initial displacement, one component per coordinate, comma separated;
    /// m (or rad) unless a unit is given, e.g. "1 cm,0".
    #[arg(
        long,
        value_name = "X1,X2,...",
        default_value = "0.01,0",
        allow_hyphen_values = true
    )]
    pub x0: String,

    /// Initial velocity, m/s (or rad/s) unless a unit is given; default zero.
    #[arg(
        long,
        value_name = "V1,V2,...",
        allow_hyphen_values = true,
        conflicts_with = "mode"
    )]
    pub v0: Option<String>,

    /// Start from mode N's shape (1-based) scaled so that its largest
    /// component equals the largest |x0| component: pure single-frequency motion.
    #[arg(long, value_name = "N")]
    pub mode: Option<usize>,

    /// Duration, s unless a unit is given (e.g. "10", "500 ms").
    #[arg(
        long,
        value_name = "TIME",
        default_value = "10",
        allow_hyphen_values = true
    )]
    pub duration: String,

    /// Output time step (and step of verlet/newmark), s unless a unit is given (e.g. "1 ms").
    #[arg(
        long,
        value_name = "TIME",
        default_value = "0.001",
        allow_hyphen_values = true
    )]
    pub dt: String,

    /// Integration method.
    #[arg(long, value_enum, default_value_t = MethodArg::Exact)]
    pub method: MethodArg,

    /// Relative tolerance of rk45 (0 < R < 1); default 1e-10.
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    pub rtol: Option<f64>,

    /// Absolute tolerance of rk45, m and m/s (≥ 0); default 1e-13.
    #[arg(long, value_name = "A", allow_hyphen_values = true)]
    pub atol: Option<f64>,

    /// Window applied before the FFT.
    #[arg(long, value_enum, default_value_t = WindowArg::Hann)]
    pub window: WindowArg,

    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/simulate")]
    pub out: std::path::PathBuf,

    /// Also print summary.json on stdout.
    #[arg(long)]
    pub json: bool,
}
