//! The options of the parameter studies: `beatlab sweep` (one parameter)
//! and `beatlab map` (two parameters, a quantity per cell). Every option
//! states its unit.

use super::{choice, ModelArgs};
use clap::Args;

/// `beatlab sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub model: ModelArgs,

    /// The parameter and its range, NAME=START:STOP:COUNT: COUNT ≥ 2 values
    /// from START to STOP, each in SI or with a unit (e.g. --param
    /// c1=500:8000:100 or --param "c3=1 N/cm:1000 N/cm:200"). At most 1000000
    /// points (100000 with --json or the sparse path).
    #[arg(long, value_name = "NAME=START:STOP:COUNT")]
    pub param: String,

    /// Space the values logarithmically (START and STOP must be > 0).
    #[arg(long)]
    pub log: bool,

    /// Also write the table to this CSV file: the value (SI), ω_i (rad/s),
    /// f_i (Hz), T_b (s, "inf" when degenerate) and the degenerate flag,
    /// streamed as it is computed (then the text shows the first and last
    /// rows of a sweep of more than 1000 points).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<std::path::PathBuf>,

    /// The unit of the modes' frequencies: the text's columns (`f1 (rpm)`,
    /// `ω1 (rad/s)` by default) and the CSV's frequency columns
    /// (`frequency1_rpm`, `damped_frequency1_rpm`; hz and rad/s keep
    /// `frequency1_hz`, the ω columns are always rad/s); the JSON adds
    /// `frequency_rpm` (or `_cpm`) to every mode.
    #[arg(long, value_parser = choice::<FrequencyUnitArg>(), value_name = "UNIT")]
    pub units: Option<FrequencyUnitArg>,

    /// Print one JSON object instead of text:
    /// {parameter, unit, values, points: [{value, modes, beat_period_s, degenerate}], veering, crossings}
    /// (or, with --layout columns, one array per mode).
    #[arg(long)]
    pub json: bool,

    /// The JSON's layout: `points` (default: one object per point with
    /// every mode's fields, at most 100000 points) or `columns` (one array
    /// per mode over the values — {values, omega_rad_s: [[mode 1 …], …],
    /// frequency_hz, beat_period_s, degenerate, veering, crossings} — by the
    /// CSV's kernels, no shapes, up to 1000000 points; dense path only).
    #[arg(long, requires = "json", value_parser = choice::<SweepLayoutArg>(), value_name = "LAYOUT")]
    pub layout: Option<SweepLayoutArg>,

    /// Leave the shape vectors (`shape_unit`, `shape_mass_normalized`,
    /// `amplitude_ratios`) out of the JSON's modes, as `modes --no-shapes`
    /// does; the veering is still found from the shapes. The text and the
    /// CSV have no shapes.
    #[arg(long, requires = "json")]
    pub no_shapes: bool,

    /// Use the sparse path of `modes --sparse` at every point (the --count
    /// lowest modes, one symbolic factorisation for the whole sweep); chosen
    /// automatically for models with more than 5000 coordinates.
    #[arg(long)]
    pub sparse: bool,

    /// The number of lowest modes per point on the sparse path (required there).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub count: Option<usize>,

    /// No progress bar (it is shown on stderr only when stderr is a terminal
    /// and the run takes more than about a second).
    #[arg(long)]
    pub quiet: bool,
}

/// What `beatlab map` computes in each cell: the library's list
/// ([`beatlab::facade::Quantity`]).
pub type QuantityArg = beatlab::facade::Quantity;

/// `--layout`: the library's layouts of a sweep's JSON
/// ([`beatlab::facade::SweepLayout`]).
pub type SweepLayoutArg = beatlab::facade::SweepLayout;

/// `--units`: the library's output units of frequency
/// ([`beatlab::facade::FrequencyUnit`]).
pub type FrequencyUnitArg = beatlab::facade::FrequencyUnit;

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
    #[arg(long, value_parser = choice::<QuantityArg>(), default_value_t = QuantityArg::BeatPeriod)]
    pub quantity: QuantityArg,

    /// The unit of a frequency quantity (omega1, omega2, separation,
    /// frequency1, frequency2, beat-frequency), in every value, the summary
    /// and the CSV column (`omega1_rpm`); default the quantity's own (rad/s
    /// for omega*, separation; Hz for frequency*, beat-frequency).
    #[arg(long, value_parser = choice::<FrequencyUnitArg>(), value_name = "UNIT")]
    pub units: Option<FrequencyUnitArg>,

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
