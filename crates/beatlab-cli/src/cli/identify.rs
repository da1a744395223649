//! The options of `beatlab identify`: the record and how it is read, the
//! method and its orders, and the model it is compared with and updated.
//! Every option states its unit and its default.

use super::{choice, FrfKindArg};
use clap::Args;

/// The identification methods: the library's list ([`beatlab::facade::Method`]).
pub type IdentifyMethodArg = beatlab::facade::Method;

/// `beatlab identify`.
#[derive(Debug, Args)]
pub struct IdentifyArgs {
    /// The measurement: a time record (CSV with a time column `t`, or
    /// columns of samples with --rate; `.npy` of shape (samples, channels)
    /// with --rate) or measured FRFs (CSV with `f_hz` and per output
    /// `NAME_re,NAME_im` or `NAME_abs,NAME_phase_deg`).
    #[arg(value_name = "RECORD")]
    pub record: std::path::PathBuf,

    /// The sampling rate of a record without a `t` column, Hz unless a unit
    /// is given (e.g. "2048", "2 kHz"); required for `.npy`.
    #[arg(long, value_name = "HZ", allow_hyphen_values = true)]
    pub rate: Option<String>,

    /// The unit of every channel whose header gives none (all of a `.npy`'s),
    /// a length, velocity or acceleration (e.g. "mm", "m/s^2"); default SI
    /// (m, m/s, m/s²). A header names a column's own unit in brackets:
    /// `x1 [mm]`. For time records only.
    #[arg(long, value_name = "UNIT")]
    pub units: Option<String>,

    /// Read channels that look clipped (a run of equal samples at their
    /// extreme), e.g. a coarsely quantised, heavily oversampled record;
    /// by default they are refused.
    #[arg(long)]
    pub allow_clipped: bool,

    /// What measured FRFs are (displacement, velocity or acceleration per
    /// force); default receptance. Ignored for time records.
    #[arg(long, value_parser = choice::<FrfKindArg>(), value_name = "KIND")]
    pub kind: Option<FrfKindArg>,

    /// The method [default: era for a time record, lscf for FRFs].
    #[arg(long, value_parser = choice::<IdentifyMethodArg>(), value_name = "METHOD")]
    pub method: Option<IdentifyMethodArg>,

    /// The model orders of the stabilisation diagram, MIN:MAX:STEP (even
    /// numbers; default 2:40:2).
    #[arg(long, value_name = "MIN:MAX:STEP")]
    pub orders: Option<String>,

    /// Keep only the poles in this band, LO:HI, Hz unless a unit is given
    /// (e.g. "1:20", "60 rpm:10 Hz"); LSCF fits only the lines in it.
    /// Default: the whole record (0 to half the rate, or the FRF's lines).
    #[arg(long, value_name = "LO:HI", allow_hyphen_values = true)]
    pub band: Option<String>,

    /// Compare the identified modes with this model (a .toml file or a
    /// preset): its frequencies, T_b and the MAC matrix, by channel name.
    #[arg(long, value_name = "MODEL")]
    pub model: Option<String>,

    /// Override a parameter of --model: NAME=VALUE, VALUE in SI or with a
    /// unit (e.g. --set "c1=25 N/cm"). Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE", requires = "model")]
    pub set: Vec<String>,

    /// Which coordinate of --model each channel measures, CHANNEL=COORD,
    /// comma separated (e.g. "acc1=x1,acc2=x2"); channels not listed are
    /// left out. Default: a channel named as a coordinate is that coordinate.
    #[arg(
        long,
        value_name = "CH=COORD,...",
        value_delimiter = ',',
        requires = "model"
    )]
    pub channel_map: Vec<String>,

    /// Update --model: a parameter to fit to the identified modes and its
    /// bounds, NAME=LO:HI, each in SI or with a unit (e.g. --vary
    /// c3=100:20000). Repeatable. Prints the updated values with their
    /// confidence intervals.
    #[arg(long = "vary", value_name = "NAME=LO:HI", requires = "model")]
    pub vary: Vec<String>,

    /// Write the updated model to this TOML file (needs --vary).
    #[arg(long, value_name = "FILE.toml", requires = "vary")]
    pub write_model: Option<std::path::PathBuf>,

    /// Output folder (created if missing): stabilisation.png/.svg,
    /// stabilisation.csv, modes.csv, summary.json; frf-fit.png/.svg for
    /// LSCF; comparison.png/.svg with --model. Nothing is written unless the
    /// whole run succeeds.
    #[arg(long, value_name = "DIR")]
    pub out: Option<std::path::PathBuf>,

    /// Print one JSON object (the result, as summary.json) instead of text.
    #[arg(long)]
    pub json: bool,
}
