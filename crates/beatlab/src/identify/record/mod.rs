//! Measured records: time records and FRFs, their readers and their checks.
//!
//! OWNER: helper `io` (issue 30 item 1) — readers for CSV (`t` column or a
//! rate), `.npy` (samples × channels) and FRF CSV (`f_hz` and per output
//! `NAME_re,NAME_im` or `NAME_abs,NAME_phase_deg`), with the checks for
//! non-uniform sampling, NaNs, clipped samples and too-short records.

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
}

/// Measured FRFs of one input: `frequencies_hz.len()` rows of `outputs` values.
#[derive(Debug, Clone, PartialEq)]
pub struct FrfRecord {
    /// The frequency lines, Hz, strictly increasing, > 0.
    pub frequencies_hz: Vec<f64>,
    /// The output names, one per column.
    pub outputs: Vec<String>,
    /// What the values are (displacement, velocity or acceleration per force).
    pub kind: FrfKind,
    /// The values, row-major: `values[k * outputs.len() + j]` is output j at
    /// `frequencies_hz[k]`, SI.
    pub values: Vec<Complex64>,
}
