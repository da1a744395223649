//! [`Measurement::spectrum`]: what the stabilisation diagram is drawn over —
//! the one-sided amplitude spectrum of each channel of a time record
//! (periodic Hann window, [`crate::spectrum`]'s scaling: a sinusoid of
//! amplitude a on a bin reads a, in the record's units; Δf = f_s/N) or the
//! magnitude |H| of each measured FRF (its kind's SI unit, m/N for a
//! receptance).
//!
//! OWNER: `cli` (issue 30: the figures of `beatlab identify`).

use super::Measurement;
use crate::frf::FrfKind;
use crate::spectrum::{Analyzer, Window};

/// What a [`MeasuredSpectrum`] holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpectrumOf {
    /// Hann-windowed one-sided amplitude spectra, units of the record.
    Amplitude,
    /// |H| of measured FRFs of this kind (m/N, m/(N·s), m/(N·s²)).
    FrfMagnitude(FrfKind),
}

/// A magnitude per channel on one frequency axis.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredSpectrum {
    /// The frequency lines, Hz, ascending.
    pub frequencies_hz: Vec<f64>,
    /// The channel (output) names.
    pub channels: Vec<String>,
    /// `magnitude[j][k]`: channel j at `frequencies_hz[k]`.
    pub magnitude: Vec<Vec<f64>>,
    /// Amplitude spectra or FRF magnitudes.
    pub of: SpectrumOf,
}

/// The SI unit of a measured FRF of `kind` (one force input): m/N,
/// m/(N·s), m/(N·s²).
pub fn measured_frf_unit(kind: FrfKind) -> &'static str {
    crate::frf::unit(crate::frf::Excitation::Force(0), kind)
}

impl MeasuredSpectrum {
    /// The unit of the magnitudes: the FRF kind's SI unit, or `None` for a
    /// time record (its own units).
    pub fn unit(&self) -> Option<&'static str> {
        match self.of {
            SpectrumOf::Amplitude => None,
            SpectrumOf::FrfMagnitude(kind) => {
                Some(crate::frf::unit(crate::frf::Excitation::Force(0), kind))
            }
        }
    }
}

impl Measurement {
    /// The spectrum of each channel (see the module documentation).
    pub fn spectrum(&self) -> MeasuredSpectrum {
        match self {
            Measurement::Time(r) => {
                let (n, c) = (r.samples(), r.channels.len());
                let analyzer = Analyzer::new(n, 1.0 / r.rate_hz, Window::Hann);
                let mut frequencies_hz = Vec::new();
                let magnitude = (0..c)
                    .map(|j| {
                        let x: Vec<f64> = (0..n).map(|k| r.data[k * c + j]).collect();
                        let s = analyzer.spectrum(&x);
                        frequencies_hz = s.frequency_hz;
                        s.amplitude
                    })
                    .collect();
                MeasuredSpectrum {
                    frequencies_hz,
                    channels: r.channels.clone(),
                    magnitude,
                    of: SpectrumOf::Amplitude,
                }
            }
            Measurement::Frf(r) => {
                let c = r.outputs.len();
                let magnitude = (0..c)
                    .map(|j| {
                        (0..r.frequencies_hz.len())
                            .map(|k| r.values[k * c + j].norm())
                            .collect()
                    })
                    .collect();
                MeasuredSpectrum {
                    frequencies_hz: r.frequencies_hz.clone(),
                    channels: r.outputs.clone(),
                    magnitude,
                    of: SpectrumOf::FrfMagnitude(r.kind),
                }
            }
        }
    }
}
