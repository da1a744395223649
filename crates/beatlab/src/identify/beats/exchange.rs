//! The energy exchange between channels, read from their Hilbert envelopes
//! (the rule in the module doc of [`super`]).
//!
//! Samples: w = ⌈T_b·f_s⌉ per beat. The trusted interval is [w, N − w)
//! (one beat from either end, where the FFT envelope rings); t₀ is the
//! largest sample of a_s² in [w, N − 2w], and τ's maximum is over the
//! samples t₀ … t₀ + w. Each of the two maxima is refined by the parabola
//! through the largest sample of a² and its two neighbours (an error
//! O((2πf·Δt)⁴) for a line of frequency f, against O((2πf·Δt)²) for the
//! bare sample). A record shorter than 3w samples has no exchange.
//!
//! Two numbers per pair, because without a model the first is no fraction:
//!
//! - `squared_envelope_ratio` = max a_t²/(D·a_s(t₀)²): with the model's D
//!   ([`crate::facade::Study::compare`] divides by it) the energy fraction τ
//!   of the `transfer` target (≤ 1 for a release of s); without one
//!   ([`super::beat_report`], D = 1) a ratio of squared amplitudes in the
//!   channels' own units — 6.4 when the target moves 2.5 times more than
//!   the source, or any number for channels in different units;
//! - `source_drop` = 1 − min_{t₀ ≤ t ≤ t₀ + T_b} a_s(t)²/a_s(t₀)², in [0, 1]
//!   by construction (t₀ is in the window, so the minimum is at most the
//!   peak): the share of the source's squared envelope that leaves it
//!   within one beat. Model-free and unit-free; it counts the decay over
//!   that beat as well (1 − e^{−2ζωT_b} for one mode alone).

use serde::Serialize;

/// τ(s→t) of one pair of channels.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExchangeEntry {
    /// The source channel s.
    pub source: String,
    /// The target channel t.
    pub target: String,
    /// max a_t²/(D a_s(t₀)²) (module doc): with D = 1 (no model) a ratio of
    /// squared envelopes, not an energy fraction; τ with the model's D.
    pub squared_envelope_ratio: f64,
    /// 1 − min a_s²/a_s(t₀)² over the beat after t₀, in [0, 1] (module doc).
    pub source_drop: f64,
    /// t₀, s from the record's start.
    pub start_s: f64,
    /// Where the maximum is reached, s after t₀.
    pub time_s: f64,
}

/// Whether the exchange could be read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ExchangeState {
    /// Read for every ordered pair of channels.
    Measured,
    /// The record holds fewer than three beat periods.
    TooShort,
    /// No beat period (fewer than two distinct modes).
    NoBeat,
}

/// The energy exchange of a record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Exchange {
    /// Measured or why not.
    pub state: ExchangeState,
    /// T_b used for the window, s.
    pub beat_period_s: Option<f64>,
    /// Every ordered pair s ≠ t.
    pub pairs: Vec<ExchangeEntry>,
    /// The pair of the largest `squared_envelope_ratio`.
    pub largest: Option<ExchangeEntry>,
}

/// The largest of `v[range]` refined by the parabola through it and its
/// neighbours: (index + offset in samples, value).
fn refined_max(v: &[f64], lo: usize, hi: usize) -> (f64, f64) {
    let k = (lo..hi)
        .max_by(|&a, &b| v[a].total_cmp(&v[b]))
        .expect("a non-empty range");
    if k == 0 || k + 1 >= v.len() {
        return (k as f64, v[k]);
    }
    let (l, c, r) = (v[k - 1], v[k], v[k + 1]);
    let denom = l - 2.0 * c + r;
    if denom < 0.0 {
        let d = 0.5 * (l - r) / denom;
        (k as f64 + d, c - 0.25 * (l - r) * d)
    } else {
        (k as f64, c)
    }
}

/// τ of every ordered pair of `channels` (module doc) with `denominator[s][t]` = D.
pub fn exchange(
    channels: &[String],
    envelopes: &[Vec<f64>],
    rate_hz: f64,
    beat_period_s: Option<f64>,
    denominator: &[Vec<f64>],
) -> Exchange {
    let empty = |state| Exchange {
        state,
        beat_period_s,
        pairs: Vec::new(),
        largest: None,
    };
    let Some(tb) = beat_period_s else {
        return empty(ExchangeState::NoBeat);
    };
    let n = envelopes.first().map_or(0, Vec::len);
    let w = (tb * rate_hz).ceil() as usize;
    if w == 0 || n < 3 * w + 1 {
        return empty(ExchangeState::TooShort);
    }
    let squared: Vec<Vec<f64>> = envelopes
        .iter()
        .map(|a| a.iter().map(|v| v * v).collect())
        .collect();
    let dt = 1.0 / rate_hz;
    let mut pairs = Vec::new();
    for s in 0..channels.len() {
        let (k0, peak) = refined_max(&squared[s], w, n - 2 * w + 1);
        let start = k0.round() as usize;
        let low = squared[s][start..=start + w]
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let source_drop = match peak > 0.0 {
            true => 1.0 - low / peak,
            false => 0.0,
        };
        for t in (0..channels.len()).filter(|&t| t != s) {
            let (kt, top) = refined_max(&squared[t], start, start + w + 1);
            pairs.push(ExchangeEntry {
                source: channels[s].clone(),
                target: channels[t].clone(),
                squared_envelope_ratio: top / (denominator[s][t] * peak),
                source_drop,
                start_s: k0 * dt,
                time_s: (kt - k0) * dt,
            });
        }
    }
    let largest = pairs
        .iter()
        .max_by(|a, b| {
            a.squared_envelope_ratio
                .total_cmp(&b.squared_envelope_ratio)
        })
        .cloned();
    Exchange {
        state: ExchangeState::Measured,
        beat_period_s,
        pairs,
        largest,
    }
}
