//! Command-line definitions (clap). Every option states its unit.

use clap::{Args, Parser, Subcommand};

mod choice;
mod explore;
mod identify;
mod response;
mod study;
mod tune;

pub use choice::choice;
pub use explore::ExploreArgs;
pub use identify::IdentifyArgs;

pub use response::{FrfArgs, FrfKindArg, MethodArg, SimulateArgs};
pub use study::{FrequencyUnitArg, LogAxes, MapArgs, MapFile, SweepArgs};
pub use tune::TuneArgs;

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
    /// Response in time (free, forced, base-excited or nonlinear): x(t),
    /// v(t), a(t), energies, FFT spectra and peaks.
    ///
    /// Writes response.csv (t,x…,v…,a…,T,U,E), spectrum.csv (f and one
    /// amplitude column per coordinate) and summary.json to --out; --json
    /// also prints the summary. Files are written to temporary names and
    /// renamed, so a failed run leaves no partial file.
    Simulate(SimulateArgs),

    /// Frequency response functions: receptance, mobility, accelerance or
    /// transmissibility over a frequency grid.
    ///
    /// --input is a coordinate (a unit harmonic force or moment on it) or
    /// one of the model's inputs (a unit harmonic base motion). Writes
    /// DIR/frf.csv (f_hz, then <output>_re,_im,_abs,_phase_deg per output)
    /// and DIR/summary.json (peaks with half-power bandwidth and damping
    /// estimate, and the minima: antiresonances where the undamped H has a
    /// zero, else minima between peaks; all refined off the grid); --json
    /// also prints the summary. Exact at every frequency (no modal
    /// truncation), damped or undamped.
    Frf(FrfArgs),

    /// Sweep one parameter: the modal result at every value of a range.
    ///
    /// For each value: ω (rad/s), f (Hz), shapes and T_b (s), modes in
    /// ascending order. Reports where neighbouring modes veer (their shapes
    /// exchange, measured by the modal assurance criterion) and where their
    /// frequencies truly cross.
    Sweep(SweepArgs),

    /// Map the beat period (or ω1, ω2, ω2 − ω1) over two parameters.
    ///
    /// Writes DIR/map.npy (float64, shape (ny, nx), row i = y[i]), DIR/map.csv
    /// (long format: x, y, value) and DIR/summary.json (axes, min, max and
    /// where, and every coalescence point ω1 = ω2, located by solving).
    /// Degenerate cells (ω1 = ω2) hold inf in map.npy and "inf" in map.csv.
    Map(MapArgs),

    /// The paper's whole study on its system: figures, report and data.
    ///
    /// Writes to --out: report.md, report.html (self-contained), figure.png
    /// and .svg (the ten panels of Fig. 2), beat_period_map.png/.svg,
    /// parameter_sweeps.png/.svg, panels/ (each panel alone), results.json
    /// (model, paper_numbers, claims, modes, simulation, integrators,
    /// pure_modes, sweeps, map) and data/
    /// (CSV and NPY behind every figure). Existing files are replaced only
    /// when the whole run succeeds.
    Paper(PaperArgs),

    /// Draw one panel for any model: of Fig. 2 (1–10 or its name), the
    /// beat-period map, the parameter sweeps, or an FRF (frf: Bode, nyquist).
    Plot(PlotArgs),

    /// Design: solve parameters for targets (beat period, frequencies,
    /// ratios, separations, bands kept free), tune an absorber to the H∞ or
    /// H2 optimum, or propagate tolerances.
    ///
    /// A target that cannot be met within the bounds is reported (the
    /// closest point, its residual, the active bounds) with exit status 1.
    Tune(TuneArgs),

    /// The interactive explorer in the browser: sliders for every
    /// parameter, the live modal table, the animation, the time history and
    /// its beat envelope, the T_b map, sweeps and FRFs, served on
    /// http://127.0.0.1:PORT/ until Ctrl-C.
    Explore(ExploreArgs),

    /// Identify modes from a measurement: time records (ERA, covariance
    /// SSI) or measured FRFs (LSCF with LSFD residues).
    ///
    /// Prints the physical modes (f, f_d, ζ, MPC, σ, the orders where each
    /// is stable) and the beat period from the poles and from the Hilbert
    /// envelope; with --model the comparison (frequencies, T_b, MAC) and
    /// with --vary the updated parameters with 95 % confidence intervals.
    /// --out DIR writes the stabilisation diagram (figure and CSV), the
    /// FRF fit, the comparison and summary.json.
    Identify(IdentifyArgs),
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

/// The time grid of a free-response record.
#[derive(Debug, Args, Clone)]
pub struct RecordArgs {
    /// Duration, s unless a unit is given (e.g. "10", "500 ms"); default 10 s,
    /// or four beat periods of modes 1–2 when longer (at most 200 s).
    #[arg(long, value_name = "TIME", allow_hyphen_values = true)]
    pub duration: Option<String>,

    /// Output time step (and the step of verlet/newmark), s unless a unit is
    /// given (e.g. "1 ms"); default 1 ms.
    #[arg(long, value_name = "TIME", allow_hyphen_values = true)]
    pub dt: Option<String>,
}

/// `beatlab modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub model: ModelArgs,

    /// Also print the linearised equations of motion M x'' + K x = 0 row by
    /// row, symbolically and with the numbers (the paper's Eq. 6), with the
    /// term C x' of a damped model and the inputs' terms on the right.
    #[arg(long)]
    pub equations: bool,

    /// Report only the N lowest modes (all by default; required with --sparse).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub count: Option<usize>,

    /// Sparse path: the N modes at or above this frequency (e.g. "50 Hz").
    #[arg(
        long,
        value_name = "HZ",
        requires = "count",
        allow_hyphen_values = true
    )]
    pub above: Option<String>,

    /// Leave the shape vectors out of the JSON and the text.
    #[arg(long)]
    pub no_shapes: bool,

    /// Write the mass-normalised shapes to FILE.npy (float64, n × count,
    /// column j = mode j).
    #[arg(long, value_name = "FILE.npy")]
    pub shapes_out: Option<std::path::PathBuf>,

    /// Write M and K to DIR/mass_matrix.npy and DIR/stiffness_matrix.npy
    /// (float64, n × n, C order; DIR created if missing), which the JSON
    /// then names instead of holding them. Without it the JSON has M and K
    /// as rows only up to 50 coordinates, and says so above (dense path
    /// only).
    #[arg(long, value_name = "DIR")]
    pub matrices: Option<std::path::PathBuf>,

    /// Print every mode, shape and beat of a model above 50 coordinates
    /// (the text otherwise lists the 10 lowest and 5 highest modes, the
    /// beats among them and every self-check).
    #[arg(long)]
    pub all: bool,

    /// Use the sparse path (shift-invert Lanczos on a sparse Cholesky
    /// factor) for the --count lowest modes; chosen automatically for models
    /// with more than 5000 coordinates.
    #[arg(long)]
    pub sparse: bool,

    /// Frequencies also in this unit: rpm or cpm replace the text's f (Hz)
    /// and f_d (Hz) columns (`f (rpm)`) and add `frequency_rpm` to every
    /// mode of the JSON; hz and rad/s are there already (f, ω), so they
    /// change nothing.
    #[arg(long, value_parser = choice::<FrequencyUnitArg>(), value_name = "UNIT")]
    pub units: Option<FrequencyUnitArg>,

    /// Exact sensitivities of every reported mode (λ, ω, f, normalised
    /// p/f·∂f/∂p) and of T_b to these parameters (comma-separated model
    /// parameter names, e.g. c1,c3; `all` for every parameter): a table per
    /// parameter after the modes, a `sensitivities` object in the JSON.
    #[arg(long, value_name = "P1,P2,...", value_delimiter = ',')]
    pub sensitivity: Vec<String>,

    /// Also write the sensitivities to FILE.csv, one row per parameter,
    /// quantity and mode (columns in docs/GUIDE.md); needs --sensitivity.
    #[arg(long, value_name = "FILE.csv", requires = "sensitivity")]
    pub sensitivity_csv: Option<std::path::PathBuf>,

    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `beatlab paper`.
#[derive(Debug, Args)]
pub struct PaperArgs {
    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/paper")]
    pub out: std::path::PathBuf,
}

/// `beatlab plot`.
#[derive(Debug, Args)]
pub struct PlotArgs {
    /// The panel: 1–10 (as in the paper's Fig. 2) or displacement, frequencies,
    /// ratios, phase-portrait, orbit, energy, spectrum, frequency-errors,
    /// mode-shapes, velocity-acceleration, beat-period-map, parameter-sweeps;
    /// or frf (Bode magnitude and phase) and nyquist, which take --input,
    /// --output, --freq, --log and --kind as `beatlab frf` does.
    #[arg(value_name = "PANEL")]
    pub panel: String,

    /// For frf and nyquist: the excitation (a coordinate or an input).
    #[arg(long, value_name = "NAME")]
    pub input: Option<String>,

    /// For frf and nyquist: output coordinates (default: the input's own
    /// coordinate; for a base input, every coordinate).
    #[arg(long = "output", value_name = "NAME", num_args = 1..)]
    pub outputs: Vec<String>,

    /// For frf and nyquist: START:STOP:COUNT, Hz unless a unit is given (e.g. "1 rad/s:60 rad/s:500").
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true)]
    pub freq: Option<String>,

    /// For frf and nyquist: logarithmic frequency spacing.
    #[arg(long)]
    pub log: bool,

    /// For frf and nyquist: receptance, mobility or accelerance.
    #[arg(long, value_parser = choice::<FrfKindArg>(), default_value_t = FrfKindArg::Receptance)]
    pub kind: FrfKindArg,

    #[command(flatten)]
    pub model: ModelArgs,

    /// For panels 2 and 3 and parameter-sweeps: the swept parameter,
    /// NAME=START:STOP:COUNT (log-spaced; units allowed). Default for models
    /// with a parameter c3: "c3=100:1e6:241".
    #[arg(long, value_name = "NAME=START:STOP:COUNT")]
    pub param: Option<String>,

    /// For beat-period-map: the x axis, NAME=START:STOP:COUNT (log-spaced).
    /// Default for models with c1 and c2: "c1=100:1e4:400".
    #[arg(long = "x", value_name = "NAME=START:STOP:COUNT")]
    pub x: Option<String>,

    /// For beat-period-map: the y axis. Default: "c2=100:1e4:400".
    #[arg(long = "y", value_name = "NAME=START:STOP:COUNT")]
    pub y: Option<String>,

    /// Initial displacement for time-domain panels, m; default 0.01 m on the
    /// first coordinate, 0 elsewhere.
    #[arg(long, value_name = "X1,X2,...", allow_hyphen_values = true)]
    pub x0: Option<String>,

    #[command(flatten)]
    pub record: RecordArgs,

    /// Output file; the extension chooses the format (.png or .svg).
    #[arg(long, value_name = "FILE.png|FILE.svg", default_value = "out/plot.png")]
    pub out: std::path::PathBuf,
}
