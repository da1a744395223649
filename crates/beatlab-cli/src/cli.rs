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

    /// Frequency response functions: receptance, mobility, accelerance or
    /// transmissibility over a frequency grid.
    ///
    /// --input is a coordinate (a unit harmonic force or moment on it) or
    /// one of the model's inputs (a unit harmonic base motion). Writes
    /// DIR/frf.csv (f_hz, then <output>_re,_im,_abs,_phase_deg per output)
    /// and DIR/summary.json (peaks with half-power bandwidth and damping
    /// estimate, antiresonances, all refined off the grid); --json also
    /// prints the summary. Exact at every frequency (no modal truncation).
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

    /// Draw one panel of Fig. 2 (1–10 or its name), the beat-period map or the
    /// parameter sweeps, for any model.
    Plot(PlotArgs),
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
    /// Duration, s unless a unit is given (e.g. "10", "500 ms").
    #[arg(
        long,
        value_name = "TIME",
        default_value = "10",
        allow_hyphen_values = true
    )]
    pub duration: String,

    /// Output time step (and the step of verlet/newmark), s unless a unit is
    /// given (e.g. "1 ms").
    #[arg(
        long,
        value_name = "TIME",
        default_value = "0.001",
        allow_hyphen_values = true
    )]
    pub dt: String,
}

/// `beatlab modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub model: ModelArgs,

    /// Also print the linearised equations of motion M x'' + K x = 0 row by
    /// row, symbolically and with the numbers (the paper's Eq. 6).
    #[arg(long)]
    pub equations: bool,

    /// Report only the N lowest modes (all by default; required with --sparse).
    #[arg(long, value_name = "N")]
    pub count: Option<usize>,

    /// Sparse path: the N modes at or above this frequency (e.g. "50 Hz").
    #[arg(long, value_name = "HZ", requires = "count")]
    pub above: Option<String>,

    /// Leave the shape vectors out of the JSON and the text.
    #[arg(long)]
    pub no_shapes: bool,

    /// Write the mass-normalised shapes to FILE.npy (float64, n × count,
    /// column j = mode j).
    #[arg(long, value_name = "FILE.npy")]
    pub shapes_out: Option<std::path::PathBuf>,

    /// Use the sparse path (shift-invert Lanczos on a sparse Cholesky
    /// factor) for the --count lowest modes; chosen automatically for models
    /// with more than 5000 coordinates.
    #[arg(long)]
    pub sparse: bool,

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

impl MethodArg {
    /// The name as written on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Verlet => "verlet",
            Self::Newmark => "newmark",
            Self::Rk45 => "rk45",
        }
    }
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

    #[command(flatten)]
    pub record: RecordArgs,

    /// Integration method [default: exact; rk45 with --nonlinear, --force or --base].
    #[arg(long, value_enum)]
    pub method: Option<MethodArg>,

    /// Integrate the full nonlinear Lagrange equations of a model written as
    /// energies (kinetic, potential) with rk45, instead of the linearised
    /// ones; x is the displacement from the equilibrium and may be large.
    #[arg(long)]
    pub nonlinear: bool,

    /// A force on a coordinate, COORD=EXPR with EXPR an expression of t (s)
    /// and the parameters, in N (or N·m), e.g. "x1=10*sin(2*pi*3*t)".
    /// Repeatable; forced runs default to rk45.
    #[arg(long = "force", value_name = "COORD=EXPR", allow_hyphen_values = true)]
    pub forces: Vec<String>,

    /// A prescribed motion of one of the model's inputs, INPUT=EXPR in m (or
    /// rad), e.g. "road=0.01*sin(2*pi*t)"; its velocity and acceleration are
    /// the exact derivatives. Repeatable.
    #[arg(long = "base", value_name = "INPUT=EXPR", allow_hyphen_values = true)]
    pub bases: Vec<String>,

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

/// The kind of frequency response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FrfKindArg {
    /// Displacement per force, m/N (per base displacement: m/m).
    Receptance,
    /// Velocity per force, m/(N·s).
    Mobility,
    /// Acceleration per force, m/(N·s²).
    Accelerance,
}

/// `beatlab frf`.
#[derive(Debug, Args)]
pub struct FrfArgs {
    #[command(flatten)]
    pub model: ModelArgs,

    /// The excitation: a coordinate (unit force) or an input name (unit base motion).
    #[arg(long, value_name = "NAME")]
    pub input: String,

    /// Output coordinates (repeatable, or several after one --output).
    #[arg(long = "output", value_name = "NAME", required = true, num_args = 1..)]
    pub outputs: Vec<String>,

    /// Frequencies START:STOP:COUNT, Hz unless a unit is given (e.g. "0.1:50:2000").
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true)]
    pub freq: String,

    /// Logarithmic spacing (START > 0).
    #[arg(long)]
    pub log: bool,

    /// What H is.
    #[arg(long, value_enum, default_value_t = FrfKindArg::Receptance)]
    pub kind: FrfKindArg,

    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/frf")]
    pub out: std::path::PathBuf,

    /// Also print summary.json on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `beatlab sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub model: ModelArgs,

    /// The parameter and its range, NAME=START:STOP:COUNT: COUNT ≥ 2 values
    /// from START to STOP, each in SI or with a unit (e.g. --param
    /// c1=500:8000:100 or --param "c3=1 N/cm:1000 N/cm:200"). At most 100000 points.
    #[arg(long, value_name = "NAME=START:STOP:COUNT")]
    pub param: String,

    /// Space the values logarithmically (START and STOP must be > 0).
    #[arg(long)]
    pub log: bool,

    /// Also write the table to this CSV file: the value (SI), ω_i (rad/s),
    /// f_i (Hz), T_b (s, "inf" when degenerate) and the degenerate flag.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<std::path::PathBuf>,

    /// Print one JSON object instead of text:
    /// {parameter, unit, values, points: [{value, modes, beat_period_s, degenerate}], veering, crossings}.
    #[arg(long)]
    pub json: bool,

    /// Use the sparse path of `modes --sparse` at every point (the --count
    /// lowest modes, one symbolic factorisation for the whole sweep); chosen
    /// automatically for models with more than 5000 coordinates.
    #[arg(long)]
    pub sparse: bool,

    /// The number of lowest modes per point on the sparse path (required there).
    #[arg(long, value_name = "N")]
    pub count: Option<usize>,
}

/// What `beatlab map` computes in each cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum QuantityArg {
    /// T_b = 2π/|ω2 − ω1| in s (inf where ω1 = ω2).
    BeatPeriod,
    /// ω1, the lowest angular frequency, in rad/s.
    Omega1,
    /// ω2, the second angular frequency, in rad/s.
    Omega2,
    /// ω2 − ω1 in rad/s (0 where ω1 = ω2).
    Separation,
    /// ζ1, the damping ratio of damped mode 1 (damped models).
    Zeta1,
    /// ζ2, the damping ratio of damped mode 2 (damped models).
    Zeta2,
    /// 2π/|ωd2 − ωd1| of the damped modes in s (damped models; inf where they coincide).
    DampedBeatPeriod,
}

/// The data files of `beatlab map`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MapFile {
    /// map.npy: float64, shape (ny, nx).
    Npy,
    /// map.csv: long format x,y,value.
    Csv,
}

/// Which map axes are log-spaced.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LogAxes {
    /// Only x.
    X,
    /// Only y.
    Y,
    /// Both axes.
    Both,
}

/// `beatlab map`.
#[derive(Debug, Args)]
pub struct MapArgs {
    #[command(flatten)]
    pub model: ModelArgs,

    /// The parameter along x (columns of the map), NAME=START:STOP:COUNT,
    /// START and STOP in SI or with a unit (e.g. --x c1=100:8000:400 or
    /// --x "c1=1 N/cm:80 N/cm:400"). nx·ny is at most 1e8.
    #[arg(long = "x", value_name = "NAME=START:STOP:COUNT")]
    pub x: String,

    /// The parameter along y (rows of the map: row i is y[i]), like --x.
    #[arg(long = "y", value_name = "NAME=START:STOP:COUNT")]
    pub y: String,

    /// The quantity in each cell.
    #[arg(long, value_enum, default_value = "beat-period")]
    pub quantity: QuantityArg,

    /// The data files to write besides summary.json, comma separated
    /// (map.csv has one line per cell, about 55 bytes each: skip it for
    /// huge maps). A data file of an earlier run that is not written again
    /// is removed, so that DIR never mixes two runs.
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        value_name = "FILES",
        default_value = "npy,csv"
    )]
    pub files: Vec<MapFile>,

    /// Space the values of these axes logarithmically (their START and STOP
    /// must be > 0); the others are linear.
    #[arg(long, value_enum, value_name = "AXES")]
    pub log: Option<LogAxes>,

    /// The folder for map.npy, map.csv and summary.json (created if needed;
    /// files are replaced only when the whole run succeeds).
    #[arg(long, value_name = "DIR", default_value = "out/map")]
    pub out: std::path::PathBuf,

    /// No progress bar (it is shown on stderr only when stderr is a terminal
    /// and the run takes more than about a second).
    #[arg(long)]
    pub quiet: bool,

    /// Print summary.json on stdout instead of the text summary.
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

    /// For frf and nyquist: output coordinates (default: the input's, for a force).
    #[arg(long = "output", value_name = "NAME", num_args = 1..)]
    pub outputs: Vec<String>,

    /// For frf and nyquist: START:STOP:COUNT in Hz.
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true)]
    pub freq: Option<String>,

    /// For frf and nyquist: logarithmic frequency spacing.
    #[arg(long)]
    pub log: bool,

    /// For frf and nyquist: receptance, mobility or accelerance.
    #[arg(long, value_enum, default_value_t = FrfKindArg::Receptance)]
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
