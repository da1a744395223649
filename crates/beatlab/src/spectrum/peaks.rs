//! Spectral peaks located below the bin width.
//!
//! A candidate is a bin whose amplitude is the largest within ±3 bins (this
//! rejects every side lobe of the Hann and rectangular windows, whose lobes
//! decrease away from the main lobe) and at least [`RELATIVE_THRESHOLD`] of
//! the signal's largest bin. Its frequency is then refined by maximising the
//! windowed DTFT power P = |X(f)|² by Newton's method on P′ = 0 (started from
//! a parabola through the log amplitudes of the three bins; golden-section
//! search on [f_{k−1}, f_{k+1}] as a fallback), and its amplitude is 2·|DTFT(f*)|/Σw — the
//! amplitude of the underlying sinusoid, free of the scalloping loss of the
//! bin grid.

use super::{dtft, AmplitudeSpectrum, Analyzer, Window};
use rayon::prelude::*;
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
    let an = Analyzer::new(signal.len(), dt_s, window);
    peaks_in(&an, signal, &an.spectrum(signal), usize::MAX)
}

/// The strongest peak only (refining just one candidate).
pub fn strongest_peak(signal: &[f64], dt_s: f64, window: Window) -> Option<Peak> {
    let an = Analyzer::new(signal.len(), dt_s, window);
    peaks_in(&an, signal, &an.spectrum(signal), 1)
        .into_iter()
        .next()
}

/// The `limit` strongest peaks of `signal`, whose spectrum `spec` was
/// computed by `an`.
pub fn peaks_in(
    an: &Analyzer,
    signal: &[f64],
    spec: &AmplitudeSpectrum,
    limit: usize,
) -> Vec<Peak> {
    peaks_from(an, signal, spec, 1, limit)
}

/// As [`peaks_in`], with candidates only at bins ≥ `first_bin` (≥ 1): the
/// `limit` candidates of largest bin amplitude are refined, so the cost is
/// `limit` passes over the record however many local maxima a noisy
/// spectrum has (a refinement's scalloping gain is ≤ 1.42 dB for Hann, so
/// a few candidates hold the strongest refined peak).
pub fn peaks_from(
    an: &Analyzer,
    signal: &[f64],
    spec: &AmplitudeSpectrum,
    first_bin: usize,
    limit: usize,
) -> Vec<Peak> {
    let a = &spec.amplitude;
    let top = a.iter().skip(1).fold(0.0f64, |m, v| m.max(*v));
    if !(top > 0.0) {
        return vec![];
    }
    let mut candidates: Vec<usize> = (first_bin.max(1)..a.len().saturating_sub(1))
        .filter(|&k| {
            let (lo, hi) = (k.saturating_sub(3), (k + 3).min(a.len() - 1));
            a[k] >= RELATIVE_THRESHOLD * top && !(lo..=hi).any(|j| j != k && a[j] > a[k])
        })
        .collect();
    candidates.sort_by(|&p, &q| a[q].total_cmp(&a[p]));
    candidates.truncate(limit);
    let (weights, sum_w) = an.weights();
    let dt_s = an.dt_s();
    let df = spec.resolution_hz;
    // Each refinement passes over the whole record several times: in parallel.
    let mut peaks: Vec<Peak> = candidates
        .into_par_iter()
        .map(|k| {
            let f = refine(signal, weights, dt_s, k, a, df);
            let (re, im) = dtft(signal, weights, dt_s, f);
            Peak {
                frequency_hz: f,
                amplitude: 2.0 * re.hypot(im) / sum_w,
                bin_frequency_hz: spec.frequency_hz[k],
            }
        })
        .collect();
    peaks.sort_by(|p, q| q.amplitude.total_cmp(&p.amplitude));
    peaks
}

/// Maximises P(f) = |X(f)|² near bin k: a parabola through the log
/// amplitudes of bins k−1, k, k+1 gives the start; Newton steps on P′ = 0
/// (with P′, P″ from one pass over the samples) converge quadratically.
/// Falls back to golden-section search on [f_{k−1}, f_{k+1}] if Newton
/// leaves that interval or P″ ≥ 0.
fn refine(signal: &[f64], w: &[f64], dt_s: f64, k: usize, a: &[f64], df: f64) -> f64 {
    let (lo, hi) = ((k as f64 - 1.0) * df, (k as f64 + 1.0) * df);
    let (l, c, r) = (
        a[k - 1].max(1e-300).ln(),
        a[k].ln(),
        a[k + 1].max(1e-300).ln(),
    );
    let denom = l - 2.0 * c + r;
    let mut f = k as f64 * df
        + if denom < 0.0 {
            0.5 * (l - r) / denom * df
        } else {
            0.0
        };
    let mut prev = f64::INFINITY;
    for _ in 0..12 {
        let (d1, d2) = power_derivatives(signal, w, dt_s, f);
        if !(d2 < 0.0) {
            break;
        }
        let step = -d1 / d2;
        // Converged: the step is negligible, or no longer shrinking (rounding
        // noise in P′ sets the floor, ~1e-9 bins for 10⁵ samples).
        if step.abs() <= 1e-12 * df || (step.abs() <= 1e-6 * df && step.abs() > 0.5 * prev) {
            return f;
        }
        f += step;
        if !(lo..=hi).contains(&f) {
            break;
        }
        prev = step.abs();
    }
    let magnitude = |f: f64| {
        let (re, im) = dtft(signal, w, dt_s, f);
        re.hypot(im)
    };
    golden_max(&magnitude, lo, hi, 1e-9 * df)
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

/// P′(f) and P″(f) of P = |X|², X(f) = Σ wₙxₙe^{−iθn}, θ = 2πfΔt.
fn power_derivatives(signal: &[f64], w: &[f64], dt_s: f64, f: f64) -> (f64, f64) {
    let theta = -2.0 * std::f64::consts::PI * f * dt_s;
    // Σ u e^{−iθn}, Σ n·u e^{−iθn}, Σ n²·u e^{−iθn} with u = w·x.
    let [x0, x1, x2] = super::moments::<3>(signal, w, theta);
    // dX/df = −i·g·X1, d²X/df² = −g²·X2 with g = 2πΔt.
    let g = 2.0 * std::f64::consts::PI * dt_s;
    let dx = (g * x1.1, -g * x1.0);
    let ddx = (-g * g * x2.0, -g * g * x2.1);
    let p1 = 2.0 * (x0.0 * dx.0 + x0.1 * dx.1);
    let p2 = 2.0 * (dx.0 * dx.0 + dx.1 * dx.1 + x0.0 * ddx.0 + x0.1 * ddx.1);
    (p1, p2)
}
