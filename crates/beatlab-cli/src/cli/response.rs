//! The options of the commands on a response in time or frequency:
//! `beatlab simulate` (integration method, spectrum window) and `beatlab frf`.
//! Every option states its unit.

use super::{choice, FrequencyUnitArg, ModelArgs, RecordArgs};
use clap::Args;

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

/// Spectral windows: the library's list ([`beatlab::facade::Window`]).
pub type WindowArg = beatlab::facade::Window;

/// `beatlab simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub model: ModelArgs,

    /// Initial displacement, one component per coordinate, comma separated;
    /// m (or rad) unless a unit is given, e.g. "1 cm,0". Default: 0.01 m
    /// (or rad) on the first coordinate, 0 on the others, for any number of
    /// coordinates.
    #[arg(long, value_name = "X1,X2,...", allow_hyphen_values = true)]
    pub x0: Option<String>,

    /// Initial velocity, m/s (or rad/s) unless a unit is given; default zero.
    #[arg(
        long,
        value_name = "V1,V2,...",
        allow_hyphen_values = true,
        conflicts_with = "mode"
    )]
    pub v0: Option<String>,

    /// Start from mode N's shape (1-based) scaled so that its largest
    /// component equals the largest |x0| component (0.01 m, or rad, without
    /// --x0): pure single-frequency motion.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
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

    /// The most steps rk45 may attempt (accepted and rejected); default
    /// 10000000. A run that cannot finish within it is refused, before it
    /// starts when its frequencies show that.
    #[arg(long, value_name = "N")]
    pub max_steps: Option<usize>,

    /// No progress bar (otherwise drawn on stderr, when it is a terminal,
    /// for rk45 runs lasting over a second).
    #[arg(long)]
    pub quiet: bool,

    /// Window applied before the FFT.
    #[arg(long, value_parser = choice::<WindowArg>(), default_value_t = WindowArg::Hann)]
    pub window: WindowArg,

    /// Also write a measurement-like record of these coordinates, comma
    /// separated: measurement.csv (`t` and one column per sensor),
    /// measurement.npy (samples × sensors) and measurement.json (the noise
    /// levels). Default with --sensor-kind or --noise-snr-db alone: every
    /// coordinate.
    #[arg(long, value_name = "Q1,Q2,...", value_delimiter = ',')]
    pub sensors: Option<Vec<String>>,

    /// What the sensors measure: channels x1…, v1… or a1… [default: displacement].
    #[arg(long, value_parser = choice::<SensorKindArg>(), value_name = "KIND")]
    pub sensor_kind: Option<SensorKindArg>,

    /// White Gaussian noise on every sensor channel at this signal-to-noise
    /// ratio, dB, defined on the channel's RMS over the record (40: a noise
    /// RMS of 1 % of the signal's) [default: no noise].
    #[arg(long, value_name = "DB", allow_hyphen_values = true)]
    pub noise_snr_db: Option<f64>,

    /// The noise's seed: the same seed gives the same noise [default: 0].
    #[arg(long, value_name = "N", requires = "noise_snr_db")]
    pub seed: Option<u64>,

    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/simulate")]
    pub out: std::path::PathBuf,

    /// The unit of the spectrum's frequencies: spectrum.csv's first column
    /// (`f_rpm`; `f` without --units) and the text's spectral peaks
    /// (default Hz; summary.json keeps its `_hz` fields).
    #[arg(long, value_parser = choice::<FrequencyUnitArg>(), value_name = "UNIT")]
    pub units: Option<FrequencyUnitArg>,

    /// Also print summary.json on stdout.
    #[arg(long)]
    pub json: bool,
}

/// What a sensor measures: the library's list ([`beatlab::facade::SensorKind`]).
pub type SensorKindArg = beatlab::facade::SensorKind;

/// The kind of frequency response: the library's list ([`beatlab::facade::FrfKind`]).
pub type FrfKindArg = beatlab::facade::FrfKind;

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
    #[arg(long, value_parser = choice::<FrfKindArg>(), default_value_t = FrfKindArg::Receptance)]
    pub kind: FrfKindArg,

    /// The unit of the frequencies reported: the CSV's first column
    /// (`f_rpm`) and the grid, peaks and bandwidths of the text (default Hz;
    /// summary.json keeps its `_hz` fields).
    #[arg(long, value_parser = choice::<FrequencyUnitArg>(), value_name = "UNIT")]
    pub units: Option<FrequencyUnitArg>,

    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/frf")]
    pub out: std::path::PathBuf,

    /// Also print summary.json on stdout.
    #[arg(long)]
    pub json: bool,
}
