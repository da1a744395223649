//! Peaks and antiresonances of |H(f)|, located off the grid.
//!
//! A peak is an interior grid point whose |H| exceeds its left neighbour's
//! and is at least its right one's; it is refined by golden-section search
//! for the maximum of the exact |H| on the interval between its neighbours
//! (80 iterations: the bracket shrinks by 0.618⁸⁰ ≈ 2·10⁻¹⁷, to rounding).
//! Its half-power points f₁ < f_p < f₂ are where |H| = |H(f_p)|/√2, found by
//! walking the grid outwards and bisecting; the bandwidth is f₂ − f₁ and the
//! damping estimate ζ ≈ (f₂ − f₁)/(2f_p) (exact for a light, isolated SDOF
//! peak). A half-power point off the grid, or behind a higher neighbour, is
//! null. Minima are refined the same way (undamped: only minima that are
//! zeros of H, below 1e-6 of their grid neighbours; a minimum between two
//! poles that stays away from zero is not one); a damped minimum is an
//! antiresonance when the undamped H has a zero between the same two
//! peaks, else a minimum between peaks ([`MinimumKind`], [`super::zeros`]). An undamped system
//! has its peaks at the natural frequencies, of infinite height (null in
//! JSON), with zero bandwidth and ζ = 0.

use super::Frf;
use crate::linalg::Complex64 as c64;
use serde::Serialize;

/// A resonance peak of one output.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrfPeak {
    /// The output coordinate.
    pub output: String,
    /// The refined peak frequency, Hz.
    pub frequency_hz: f64,
    /// |H| there (∞, null in JSON, for an undamped resonance).
    pub magnitude: f64,
    /// f₂ − f₁ between the half-power points, Hz; null if one is off the grid.
    pub half_power_bandwidth_hz: Option<f64>,
    /// (f₂ − f₁)/(2·f_p); null with the bandwidth, and null where the
    /// half-power points are not those of an isolated mode
    /// ([`isolated_mode`]: a nearby zero or mode makes them lopsided, and
    /// the estimate would be several times the true ζ).
    pub damping_ratio_estimate: Option<f64>,
}

/// Whether half-power points `f1 < fp < f2` can be an isolated mode's:
/// |(f₂ − f_p) − (f_p − f₁)| ≤ (f₂ − f₁)/3. A single-DOF receptance's are
/// lopsided by about ζ·(f₂ − f₁) (5 % at ζ = 0.1, 20 % at ζ = 0.3), so
/// this admits an isolated mode up to ζ = 0.373, where (f₂ − f₁)/(2f_p)
/// already overstates ζ by 61 % (above ζ = 0.383 there is no lower
/// half-power point at all); the paper's damped driving
/// point x2 → x2 at 2.93 Hz, an antiresonance 0.12 Hz above it, is refused
/// (its half-power points give ζ ≈ 0.088 where the mode's ζ is 0.02).
pub fn isolated_mode(f1: f64, fp: f64, f2: f64) -> bool {
    ((f2 - fp) - (fp - f1)).abs() <= (f2 - f1) / 3.0
}

/// What a minimum of |H| is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MinimumKind {
    /// A zero of the undamped H lies between the same two peaks: an
    /// antiresonance (every minimum of an undamped H is one).
    Antiresonance,
    /// The undamped H has no zero between these peaks: |H| only dips where
    /// the two modes' contributions cancel in part.
    MinimumBetweenPeaks,
}

/// A minimum of |H| of one output: an antiresonance or a minimum between
/// peaks (`antiresonances` in `summary.json` lists both, each with its
/// `kind`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrfExtremum {
    /// The output coordinate.
    pub output: String,
    /// The refined frequency, Hz.
    pub frequency_hz: f64,
    /// |H| there.
    pub magnitude: f64,
    /// `antiresonance` or `minimum-between-peaks`, by the undamped zeros
    /// ([`super::zeros`]).
    pub kind: MinimumKind,
    /// The undamped antiresonance between the same peaks, Hz; null for a
    /// minimum between peaks.
    pub undamped_zero_hz: Option<f64>,
}

const GOLDEN_ITERATIONS: usize = 80;

/// Undamped: a refined minimum below this fraction of its grid neighbours
/// is a zero of H (an antiresonance).
const UNDAMPED_ZERO: f64 = 1e-6;

/// |H| of output `j` at `f`.
fn magnitude(frf: &Frf, j: usize, f: f64, buf: &mut [c64]) -> f64 {
    frf.eval(f, buf);
    buf[j].norm()
}

/// The f in [a, b] that maximises (`sign` = 1) or minimises (−1) |H_j|.
fn golden(frf: &Frf, j: usize, mut a: f64, mut b: f64, sign: f64, buf: &mut [c64]) -> f64 {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let mut x1 = b - r * (b - a);
    let mut x2 = a + r * (b - a);
    let mut g1 = sign * magnitude(frf, j, x1, buf);
    let mut g2 = sign * magnitude(frf, j, x2, buf);
    for _ in 0..GOLDEN_ITERATIONS {
        if g1 >= g2 {
            b = x2;
            x2 = x1;
            g2 = g1;
            x1 = b - r * (b - a);
            g1 = sign * magnitude(frf, j, x1, buf);
        } else {
            a = x1;
            x1 = x2;
            g1 = g2;
            x2 = a + r * (b - a);
            g2 = sign * magnitude(frf, j, x2, buf);
        }
        if b - a <= 4.0 * f64::EPSILON * (a.abs() + b.abs()) {
            break;
        }
    }
    0.5 * (a + b)
}

/// The f in [a, b] where |H_j| crosses `level` (|H(a)| and |H(b)| on opposite sides).
fn crossing(frf: &Frf, j: usize, mut a: f64, mut b: f64, level: f64, buf: &mut [c64]) -> f64 {
    let above_a = magnitude(frf, j, a, buf) > level;
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        if mid <= a || mid >= b {
            break;
        }
        if (magnitude(frf, j, mid, buf) > level) == above_a {
            a = mid;
        } else {
            b = mid;
        }
    }
    0.5 * (a + b)
}

/// Peaks of output `j` (index into the outputs, named `name`) on the grid
/// `freqs` with magnitudes `mags`.
pub fn peaks(frf: &Frf, j: usize, name: &str, freqs: &[f64], mags: &[f64]) -> Vec<FrfPeak> {
    let (lo, hi) = (
        freqs[0].min(freqs[freqs.len() - 1]),
        freqs[0].max(freqs[freqs.len() - 1]),
    );
    if frf.undamped() {
        return frf
            .undamped_peaks(j)
            .into_iter()
            .filter(|f| *f > lo && *f < hi)
            .map(|f| FrfPeak {
                output: name.to_string(),
                frequency_hz: f,
                magnitude: f64::INFINITY,
                half_power_bandwidth_hz: Some(0.0),
                damping_ratio_estimate: Some(0.0),
            })
            .collect();
    }
    let mut buf = vec![c64::new(0.0, 0.0); frf.outputs()];
    let mut out = Vec::new();
    for k in 1..mags.len().saturating_sub(1) {
        if !(mags[k] > mags[k - 1] && mags[k] >= mags[k + 1]) {
            continue;
        }
        let fp = golden(frf, j, freqs[k - 1], freqs[k + 1], 1.0, &mut buf);
        let peak = magnitude(frf, j, fp, &mut buf);
        let level = peak / std::f64::consts::SQRT_2;
        let side = |dir: isize, buf: &mut [c64]| -> Option<f64> {
            let mut i = k as isize;
            loop {
                let next = i + dir;
                if next < 0 || next as usize >= mags.len() {
                    return None;
                }
                let m = mags[next as usize];
                if m > peak {
                    return None;
                }
                if m < level {
                    let (a, b) = (freqs[i as usize], freqs[next as usize]);
                    let a = if i as usize == k { fp } else { a };
                    return Some(crossing(frf, j, a.min(b), a.max(b), level, buf));
                }
                i = next;
            }
        };
        let (f1, f2) = (side(-1, &mut buf), side(1, &mut buf));
        let bandwidth = f1.zip(f2).map(|(a, b)| b - a);
        let isolated = f1.zip(f2).is_some_and(|(a, b)| isolated_mode(a, fp, b));
        out.push(FrfPeak {
            output: name.to_string(),
            frequency_hz: fp,
            magnitude: peak,
            half_power_bandwidth_hz: bandwidth,
            damping_ratio_estimate: bandwidth.filter(|_| isolated).map(|b| b / (2.0 * fp)),
        });
    }
    out
}

/// Antiresonances (interior minima) of output `j`, refined.
pub fn antiresonances(
    frf: &Frf,
    j: usize,
    name: &str,
    freqs: &[f64],
    mags: &[f64],
) -> Vec<FrfExtremum> {
    let mut buf = vec![c64::new(0.0, 0.0); frf.outputs()];
    let mut out = Vec::new();
    for k in 1..mags.len().saturating_sub(1) {
        if !(mags[k] < mags[k - 1] && mags[k] <= mags[k + 1]) {
            continue;
        }
        let f = golden(frf, j, freqs[k - 1], freqs[k + 1], -1.0, &mut buf);
        let m = magnitude(frf, j, f, &mut buf);
        // Undamped, an antiresonance is a zero of H; a minimum between two
        // poles that stays away from zero is not one.
        if frf.undamped() && !(m <= UNDAMPED_ZERO * mags[k - 1].min(mags[k + 1])) {
            continue;
        }
        // Undamped, the minimum is the zero itself; damped, the undamped
        // zero between the same peaks decides.
        let zero = if frf.undamped() {
            Some(f)
        } else {
            frf.undamped_zero_near(j, f)
        };
        out.push(FrfExtremum {
            output: name.to_string(),
            frequency_hz: f,
            magnitude: m,
            kind: match zero {
                Some(_) => MinimumKind::Antiresonance,
                None => MinimumKind::MinimumBetweenPeaks,
            },
            undamped_zero_hz: zero,
        });
    }
    out
}
