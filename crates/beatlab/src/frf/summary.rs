//! The summary of an FRF run (`summary.json` of `beatlab frf`): what was
//! computed, how, and the refined peaks and antiresonances of every output.

use super::extrema::{antiresonances, peaks};
use super::{Excitation, Frf, FrfExtremum, FrfKind, FrfPath, FrfPeak};
use crate::damping::DampingClass;
use crate::grid::Spacing;
use crate::linalg::Complex64 as c64;
use serde::Serialize;

/// The frequency grid, Hz.
#[derive(Debug, Clone, Serialize)]
pub struct FrequencyGrid {
    /// First frequency, Hz.
    pub start_hz: f64,
    /// Last frequency, Hz.
    pub stop_hz: f64,
    /// Number of frequencies.
    pub count: usize,
    /// `linear` or `log`.
    pub spacing: Spacing,
}

/// `summary.json` of `beatlab frf`.
#[derive(Debug, Clone, Serialize)]
pub struct FrfSummary {
    /// Model name.
    pub model: String,
    /// The input: a coordinate (force) or an input name (base motion).
    pub input: String,
    /// `force` or `base`.
    pub input_kind: &'static str,
    /// The output coordinates.
    pub outputs: Vec<String>,
    /// `receptance`, `mobility` or `accelerance`.
    pub kind: FrfKind,
    /// The unit of H (translational coordinates; read rad and N·m for angles).
    pub unit: &'static str,
    /// `none`, `classical` or `non-classical`.
    pub damping: DampingClass,
    /// `modal` (all modes, exact for classical damping) or `direct`.
    pub path: FrfPath,
    /// The grid.
    pub frequencies: FrequencyGrid,
    /// Refined resonance peaks of every output.
    pub peaks: Vec<FrfPeak>,
    /// Refined antiresonances of every output.
    pub antiresonances: Vec<FrfExtremum>,
}

/// The unit of H for an excitation and kind.
pub fn unit(excitation: Excitation, kind: FrfKind) -> &'static str {
    match (excitation, kind) {
        (Excitation::Force(_), FrfKind::Receptance) => "m/N",
        (Excitation::Force(_), FrfKind::Mobility) => "m/(N·s)",
        (Excitation::Force(_), FrfKind::Accelerance) => "m/(N·s²)",
        (Excitation::Base(_), FrfKind::Receptance) => "m/m",
        (Excitation::Base(_), FrfKind::Mobility) => "1/s",
        (Excitation::Base(_), FrfKind::Accelerance) => "1/s²",
    }
}

/// The names and grid of a run.
#[derive(Debug, Clone)]
pub struct FrfNames<'a> {
    /// Model name.
    pub model: &'a str,
    /// Input name.
    pub input: &'a str,
    /// Output coordinate names.
    pub outputs: &'a [String],
    /// The excitation.
    pub excitation: Excitation,
    /// Grid spacing.
    pub spacing: Spacing,
}

impl FrfSummary {
    /// The summary of `values` (per output, at `freqs`) of `frf`.
    pub fn new(
        frf: &Frf,
        names: &FrfNames<'_>,
        damping: DampingClass,
        freqs: &[f64],
        values: &[Vec<c64>],
    ) -> Self {
        let mut all_peaks = Vec::new();
        let mut all_anti = Vec::new();
        for (j, (name, h)) in names.outputs.iter().zip(values).enumerate() {
            let mags: Vec<f64> = h.iter().map(|z| z.norm()).collect();
            all_peaks.extend(peaks(frf, j, name, freqs, &mags));
            all_anti.extend(antiresonances(frf, j, name, freqs, &mags));
        }
        Self {
            model: names.model.to_string(),
            input: names.input.to_string(),
            input_kind: match names.excitation {
                Excitation::Force(_) => "force",
                Excitation::Base(_) => "base",
            },
            outputs: names.outputs.to_vec(),
            kind: frf.kind(),
            unit: unit(names.excitation, frf.kind()),
            damping,
            path: frf.path(),
            frequencies: FrequencyGrid {
                start_hz: freqs[0],
                stop_hz: freqs[freqs.len() - 1],
                count: freqs.len(),
                spacing: names.spacing,
            },
            peaks: all_peaks,
            antiresonances: all_anti,
        }
    }
}
