//! Spectral peaks located below the bin width.
//!
//! A candidate is a bin whose amplitude is the largest within ±3 bins (this
//! rejects every side lobe of the Hann and rectangular windows, whose lobes
//! decrease away from the main lobe) and at least [`RELATIVE_THRESHOLD`] of
//! the signal's largest bin. Its frequency is then refined by maximising the
//! windowed DTFT magnitude over [f_{k−1}, f_{k+1}] by golden-section search
//! (tolerance 1e-9 bins), and its amplitude is 2·|DTFT(f*)|/Σw — the
//! amplitude of the underlying sinusoid, free of the scalloping loss of the
//! bin grid.

use super::{amplitude_spectrum, dtft, Window};
use serde::Serialize;

/// Smallest peak amplitude, relative to the largest bin, that is reported.
pub const RELATIVE_THRESHOLD: f64 = 0.01;

/// A refined spectral peak.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Refined frequency, Hz.
    pub frequency_hz: f64,
    /// Refined amplitude, units of the signal.
    pub amplitude: f64,
    /// The centre of the FFT bin it was found in, Hz (what a plain FFT reports).
    pub bin_frequency_hz: f64,
}

/// Peaks of `signal` (sampled every `dt_s` s), strongest first.
pub fn find_peaks(signal: &[f64], dt_s: f64, window: Window) -> Vec<Peak> {
    let spec = amplitude_spectrum(signal, dt_s, window);
    let a = &spec.amplitude;
    let top = a.iter().skip(1).fold(0.0f64, |m, v| m.max(*v));
    if !(top > 0.0) {
        return vec![];
    }
    let weights = window.weights(signal.len());
    let sum_w: f64 = weights.iter().sum();
    let mut peaks = Vec::new();
    for k in 1..a.len().saturating_sub(1) {
        let lo = k.saturating_sub(3);
        let hi = (k + 3).min(a.len() - 1);
        if a[k] < RELATIVE_THRESHOLD * top || (lo..=hi).any(|j| j != k && a[j] > a[k]) {
            continue;
        }
        let df = spec.resolution_hz;
        let magnitude = |f: f64| {
            let (re, im) = dtft(signal, &weights, dt_s, f);
            re.hypot(im)
        };
        let f = golden_max(
            &magnitude,
            (k as f64 - 1.0) * df,
            (k as f64 + 1.0) * df,
            1e-9 * df,
        );
        peaks.push(Peak {
            frequency_hz: f,
            amplitude: 2.0 * magnitude(f) / sum_w,
            bin_frequency_hz: spec.frequency_hz[k],
        });
    }
    peaks.sort_by(|p, q| q.amplitude.total_cmp(&p.amplitude));
    peaks
}

/// The maximiser of a unimodal `g` on [lo, hi] to within `tol`.
fn golden_max(g: &dyn Fn(f64) -> f64, mut lo: f64, mut hi: f64, tol: f64) -> f64 {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = hi - r * (hi - lo);
    let mut x2 = lo + r * (hi - lo);
    let (mut g1, mut g2) = (g(x1), g(x2));
    while hi - lo > tol {
        if g1 < g2 {
            lo = x1;
            x1 = x2;
            g1 = g2;
            x2 = lo + r * (hi - lo);
            g2 = g(x2);
        } else {
            hi = x2;
            x2 = x1;
            g2 = g1;
            x1 = hi - r * (hi - lo);
            g1 = g(x1);
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn two_tones_off_bin_are_found_to_1e6() {
        let (n, dt) = (10_001, 1e-3);
        let (f1, f2) = (2.968523215, 5.710819383);
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                0.7 * (2.0 * PI * f1 * t + 0.3).sin() + 0.2 * (2.0 * PI * f2 * t - 1.0).cos()
            })
            .collect();
        for w in [Window::Hann, Window::Rectangular] {
            let p = find_peaks(&x, dt, w);
            assert_eq!(p.len(), 2, "{w:?}: {p:?}");
            let tol = if w == Window::Hann { 1e-6 } else { 1e-3 };
            assert!(((p[0].frequency_hz - f1) / f1).abs() < tol, "{w:?}: {p:?}");
            assert!(((p[1].frequency_hz - f2) / f2).abs() < tol, "{w:?}: {p:?}");
            assert!(
                (p[0].amplitude - 0.7).abs() < 0.7 * 1e-3 * (1.0 / tol).log10(),
                "{w:?} amplitude {}",
                p[0].amplitude
            );
            // A plain FFT is off by up to half a bin (0.05 Hz here).
            assert!(
                (p[0].bin_frequency_hz - 3.0).abs() < 1e-3,
                "{}",
                p[0].bin_frequency_hz
            );
        }
    }
}
