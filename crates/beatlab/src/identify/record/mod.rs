//! Measured records: time records and FRFs, their readers and their checks.
//!
//! OWNER: helper `io` (issue 30 item 1).
//!
//! # Formats
//!
//! - **Time record, CSV** ([`time`]): a header line of column names, then one
//!   row per sample. A time column (`t`, `time`, `t_s`, `time [ms]`, …:
//!   [`header::time_column`]) gives the times; without one the rate must be
//!   given. Every other column is a channel, named by its header.
//! - **Time record, `.npy`** ([`time`]): a float64 array of shape
//!   (samples, channels) or (samples,), C or Fortran order; the rate must be
//!   given; the channels are named `ch1`, `ch2`, ….
//! - **FRF, CSV** ([`frf`]): a frequency column `f_hz` (or `f_rad_s`,
//!   `f_rpm`, `f_cpm`: the [`crate::units::FrequencyUnit`] suffixes), and per
//!   output either `NAME_re,NAME_im` or `NAME_abs,NAME_phase_deg` (when both
//!   pairs are present, as `beatlab frf` writes them, re/im is read and
//!   abs/phase ignored). Values in SI: m/N, m/(N·s) or m/(N·s²) by the
//!   kind, or in the unit a value column names (`x1_re [mm/N]`, converted).
//!
//! In a CSV, cells are separated by `,` and trimmed of blanks; a header
//! name may be in double quotes; empty lines and lines starting with `#`
//! are skipped (before and after the header).
//!
//! **Units** ([`header`]): a header name may end with its unit in square
//! brackets, `x1 [mm]`, `a1 [m/s^2]`, `t [ms]`, any unit of
//! [`crate::units`] of a length, velocity or acceleration (or of an
//! angle, angular velocity or angular acceleration: `rad`, `deg/s`); the
//! samples are converted into SI. A name without a unit is SI, or in the
//! unit given for every channel by the reading options.
//!
//! # Checks (each a named [`crate::error::IdentifyError`])
//!
//! - empty file, ragged rows, duplicate, missing or unknown columns, cells
//!   that are not numbers, NaN or infinite values;
//! - **uniform sampling**: every t_k within [`SAMPLING_TOLERANCE`] sample
//!   periods of t₀ + k·Δt, with Δt = (t_last − t₀)/(N − 1) (or 1/rate when
//!   a rate is given as well): a relative rule, the same at any rate;
//! - **clipping**: a run of [`CLIP_RUN`] or more consecutive samples equal to
//!   the channel's largest (or smallest) value, when that value is not 0 and
//!   the samples pile up there (not the quantisation of a smooth peak:
//!   [`CLIP_PILE_UP`], [`CLIP_CODES`]); counts of the channel's own values,
//!   so a scale-free rule ([`ClipCheck::Allow`] skips it);
//! - **too short**: fewer samples than [`TimeRecord::minimum_samples`] for
//!   the orders asked ([`TimeRecord::check_orders`]), fewer lines than
//!   [`FrfRecord::minimum_lines`] ([`FrfRecord::check_orders`]);
//! - FRF frequencies ≥ 0 and strictly increasing.

pub mod checks;
pub mod frf;
pub mod header;
pub mod table;
pub mod time;

pub use checks::{ClipCheck, CLIP_CODES, CLIP_PILE_UP, CLIP_RUN, SAMPLING_TOLERANCE};

use crate::frf::FrfKind;
use crate::linalg::Complex64;

/// A uniformly sampled time record: `samples` rows of `channels` values.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeRecord {
    /// The sampling rate, Hz (> 0).
    pub rate_hz: f64,
    /// The channel names, one per column.
    pub channels: Vec<String>,
    /// The samples, row-major: `data[k * channels.len() + j]` is channel j at
    /// t = k / rate_hz. SI units (m, m/s or m/s² as the record says).
    pub data: Vec<f64>,
}

impl TimeRecord {
    /// The number of samples (rows).
    pub fn samples(&self) -> usize {
        self.data
            .len()
            .checked_div(self.channels.len())
            .unwrap_or(0)
    }

    /// Channel `j`'s samples (a strided copy).
    pub fn channel(&self, j: usize) -> Vec<f64> {
        let p = self.channels.len();
        self.data.iter().skip(j).step_by(p).copied().collect()
    }
}

/// Measured FRFs of one input: `frequencies_hz.len()` rows of `outputs` values.
#[derive(Debug, Clone, PartialEq)]
pub struct FrfRecord {
    /// The frequency lines, Hz, strictly increasing, ≥ 0.
    pub frequencies_hz: Vec<f64>,
    /// The output names, one per column.
    pub outputs: Vec<String>,
    /// What the values are (displacement, velocity or acceleration per force).
    pub kind: FrfKind,
    /// The values, row-major: `values[k * outputs.len() + j]` is output j at
    /// `frequencies_hz[k]`, SI.
    pub values: Vec<Complex64>,
}

impl FrfRecord {
    /// The unit of the values for a force input: m/N, m/(N·s) or m/(N·s²)
    /// by the kind ([`crate::frf::unit`]).
    pub fn unit(&self) -> &'static str {
        crate::frf::unit(crate::frf::Excitation::Force(0), self.kind)
    }
}
