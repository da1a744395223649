//! What each spectral peak of a run is: a natural line of a mode, or a
//! forcing line, and the analytic frequency it is compared with.
//!
//! - Natural lines: the undamped f_i of an undamped run; for a damped run the
//!   damped frequencies f_d,i = Im λ_i/2π of the oscillatory damped modes
//!   ([`crate::damping::DampedAnalysis`]): a free decay e^{−σt}sin(ω_d t)
//!   peaks at ω_d, not at the undamped ω (2 % apart at ζ = 0.2).
//! - Forcing lines: the peaks of the spectra of the loads f(t) themselves
//!   (forces and the equivalent forces of base motions, sampled on the
//!   record's grid and analysed with the record's window), so any periodic
//!   forcing expression is recognised without parsing it.
//!
//! A response peak is matched to the nearest line of either kind (a tie
//! goes to the forcing line: a forced resonance is driven at the forcing
//! frequency) and reported with |f − f_line|/f_line.

use crate::damping::DampedAnalysis;
use crate::modal::ModalAnalysis;
use crate::spectrum::peaks::Peak;
use serde::Serialize;

/// The kind of a spectral line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LineKind {
    /// An undamped natural frequency f_i.
    UndampedMode,
    /// A damped natural frequency f_d,i = Im λ_i/2π.
    DampedMode,
    /// A frequency of the forcing.
    Forcing,
}

/// One natural line: a mode and its frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeLine {
    /// Mode index (1-based; of the numbered damped modes for damped runs).
    pub mode: usize,
    /// f_i or f_d,i, Hz.
    pub frequency_hz: f64,
}

/// The lines the peaks of a run are compared with.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpectralLines {
    /// `undamped-mode` or `damped-mode`: what `natural` holds.
    pub natural_kind: LineKind,
    /// The natural lines (oscillatory modes only), ascending.
    pub natural: Vec<ModeLine>,
    /// The forcing lines, Hz, ascending (empty for a free vibration).
    pub forcing_hz: Vec<f64>,
    /// Whether the model has a rigid-body mode, whose drift and offset
    /// show as low-frequency content that is no line ([`Self::is_rigid_body_content`]).
    /// Not serialised.
    #[serde(skip)]
    pub rigid_body: bool,
}

/// One spectral peak matched to a line.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MatchedPeak {
    /// Coordinate name.
    pub coordinate: String,
    /// Refined frequency, Hz.
    pub frequency_hz: f64,
    /// Amplitude, units of the coordinate (m).
    pub amplitude: f64,
    /// Centre of the FFT bin (the plain-FFT estimate), Hz.
    pub bin_frequency_hz: f64,
    /// What the peak is: `undamped-mode`, `damped-mode` or `forcing`.
    pub line: LineKind,
    /// The frequency of that line (f_i, f_d,i or the forcing frequency), Hz.
    pub analytic_hz: f64,
    /// The mode of a natural line; null for a forcing line.
    pub mode: Option<usize>,
    /// |f − f_line| / f_line.
    pub relative_error: f64,
    /// |f_bin − f_line| / f_line (what an unrefined FFT would give).
    pub bin_relative_error: f64,
}

/// The forcing lines from the peaks of the loads' spectra: sorted, with
/// peaks of several components closer than `resolution_hz` merged.
pub fn forcing_lines(peaks: impl IntoIterator<Item = Peak>, resolution_hz: f64) -> Vec<f64> {
    let mut f: Vec<f64> = peaks.into_iter().map(|p| p.frequency_hz).collect();
    f.sort_by(f64::total_cmp);
    let mut out: Vec<f64> = Vec::with_capacity(f.len());
    for v in f {
        if out.last().is_none_or(|&last| v - last > resolution_hz) {
            out.push(v);
        }
    }
    out
}

impl SpectralLines {
    /// The undamped natural frequencies f_i of the vibrating modes, no forcing.
    pub fn undamped(modal: &ModalAnalysis) -> Self {
        Self {
            natural_kind: LineKind::UndampedMode,
            natural: modal
                .modes
                .iter()
                .filter(|m| !m.rigid_body)
                .map(|m| ModeLine {
                    mode: m.index,
                    frequency_hz: m.frequency_hz,
                })
                .collect(),
            forcing_hz: Vec::new(),
            rigid_body: modal.modes.iter().any(|m| m.rigid_body),
        }
    }

    /// Whether `p` is the rigid-body motion's content (the line at 0 Hz a
    /// rigid-body mode makes): the model has one, and `p` is nearer 0 Hz
    /// than every natural and forcing line. Such a peak is no mode's:
    /// matched to the lowest elastic line it read as that mode at 100 %
    /// error (free-pair's x2).
    pub fn is_rigid_body_content(&self, p: &Peak) -> bool {
        let f = p.frequency_hz;
        self.rigid_body
            && self.natural.iter().all(|m| f < 0.5 * m.frequency_hz)
            && self.forcing_hz.iter().all(|&g| f < 0.5 * g)
    }

    /// The damped frequencies f_d,i of the oscillatory numbered damped
    /// modes, and the forcing lines `forcing_hz`.
    pub fn damped(damped: &DampedAnalysis, forcing_hz: Vec<f64>) -> Self {
        Self {
            natural_kind: LineKind::DampedMode,
            natural: damped
                .numbered()
                .enumerate()
                .filter(|(_, m)| m.damped_omega_rad_s > 0.0)
                .map(|(i, m)| ModeLine {
                    mode: i + 1,
                    frequency_hz: m.damped_frequency_hz,
                })
                .collect(),
            forcing_hz,
            rigid_body: damped.modes.iter().any(|m| m.natural_omega_rad_s == 0.0),
        }
    }

    /// `p` (a peak of `coordinate`) matched to the nearest line.
    pub fn classify(&self, coordinate: &str, p: Peak) -> MatchedPeak {
        let dist = |f: f64| (f - p.frequency_hz).abs();
        let natural = self
            .natural
            .iter()
            .min_by(|a, b| dist(a.frequency_hz).total_cmp(&dist(b.frequency_hz)));
        let forcing = self
            .forcing_hz
            .iter()
            .copied()
            .min_by(|a, b| dist(*a).total_cmp(&dist(*b)));
        let (line, f, mode) = match (natural, forcing) {
            (Some(m), Some(g)) if dist(m.frequency_hz) < dist(g) => {
                (self.natural_kind, m.frequency_hz, Some(m.mode))
            }
            (_, Some(g)) => (LineKind::Forcing, g, None),
            (Some(m), None) => (self.natural_kind, m.frequency_hz, Some(m.mode)),
            (None, None) => (self.natural_kind, f64::NAN, None),
        };
        MatchedPeak {
            coordinate: coordinate.to_string(),
            frequency_hz: p.frequency_hz,
            amplitude: p.amplitude,
            bin_frequency_hz: p.bin_frequency_hz,
            line,
            analytic_hz: f,
            mode,
            relative_error: ((p.frequency_hz - f) / f).abs(),
            bin_relative_error: ((p.bin_frequency_hz - f) / f).abs(),
        }
    }
}
