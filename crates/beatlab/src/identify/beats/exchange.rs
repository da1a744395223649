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

use serde::Serialize;

/// τ(s→t) of one pair of channels.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExchangeEntry {
    /// The source channel s.
    pub source: String,
    /// The target channel t.
    pub target: String,
    /// τ = max a_t²/(D a_s(t₀)²), dimensionless (≤ 1 for a release of s
    /// with the model's D).
    pub fraction: f64,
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
    /// The largest τ of `pairs`.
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
        for t in (0..channels.len()).filter(|&t| t != s) {
            let (kt, top) = refined_max(&squared[t], start, start + w + 1);
            pairs.push(ExchangeEntry {
                source: channels[s].clone(),
                target: channels[t].clone(),
                fraction: top / (denominator[s][t] * peak),
                start_s: k0 * dt,
                time_s: (kt - k0) * dt,
            });
        }
    }
    let largest = pairs
        .iter()
        .max_by(|a, b| a.fraction.total_cmp(&b.fraction))
        .cloned();
    Exchange {
        state: ExchangeState::Measured,
        beat_period_s,
        pairs,
        largest,
    }
}
