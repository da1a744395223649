//! The measured beat period and energy exchange: from the identified poles
//! and, independently, from the Hilbert envelope of the record.
//!
//! OWNER: helper `update` (issue 30 item 4).
//!
//! **From the poles** ([`PoleBeat`]): the rule the library applies to a
//! damped model ([`crate::damping::DampedAnalysis::beat_period_s`]) applied
//! to the two lowest identified modes (by damped frequency f_d = Im λ/2π,
//! which is what a record beats at):
//!
//! ```text
//! T_b = 1/|f_d2 − f_d1|  (s),   σ(T_b) = T_b²·√(σ₁² + σ₂²)   (first order, independent σ_i)
//! ```
//!
//! with the degenerate-pair rule of [`crate::modal::is_degenerate`] (no
//! T_b for coincident frequencies); σ_i is the mode's frequency uncertainty
//! ([`crate::identify::Uncertainty::frequency_hz`], of |λ|/2π, taken for
//! f_d: they differ by a factor √(1 − ζ²) ≥ 0.9987 for ζ ≤ 5 %).
//!
//! **From the envelope** ([`EnvelopeBeat`], `envelope.rs`): each channel's
//! analytic signal x + i·H[x] (FFT: H multiplies bin k by −i for 0 < k <
//! N/2, zeroes bins 0 and N/2), its envelope a = |x + iH[x]|, and the
//! envelope's spectrum peak (Hann window, sub-bin refinement of
//! [`crate::spectrum::peaks`]) at f_e = |f₂ − f₁|: T_b = 1/f_e. Resolution:
//! one bin, Δf = 1/T_rec of the record's duration T_rec, so δT_b = T_b²·Δf
//! (the refined peak is usually far better; the bin is the bound stated).
//! It needs two beats in the record (f_e ≥ 2Δf): a shorter record has no
//! envelope T_b (the poles resolve it; a plain spectrum cannot).
//!
//! **Energy exchange** ([`Exchange`], `exchange.rs`): the `transfer` target
//! of `beatlab tune` ([`crate::design::targets::transfer`]) read from the
//! record: for a source channel s (its envelope's largest value a_s(t₀)
//! inside the trusted interval, one T_b from either end of the record) and
//! a target channel t,
//!
//! ```text
//! τ(s→t) = max_{t₀ ≤ t ≤ t₀ + T_b} a_t(t)² / (D·a_s(t₀)²),   D = M_ss (M⁻¹)_tt
//! ```
//!
//! For a release of s (x(0) = a e_s, ẋ(0) = 0) of an undamped system, x_t's
//! analytic signal is exactly a·z(t) of the transfer target (all ω_i > 0),
//! so τ is the target's value. Without a model there is no D and no energy:
//! the report gives the ratio of squared envelopes (D = 1, named
//! `squared_envelope_ratio`: 6.4 when the target moves 2.5 times more than
//! the source, not a fraction) and, bounded in [0, 1] by construction, the
//! source's drop 1 − min a_s²/a_s(t₀)² over the beat (`exchange.rs`);
//! [`crate::facade::Study::compare`] gives τ with D from the model's mass
//! matrix ([`crate::design::targets::transfer_denominator`]).

mod envelope;
mod exchange;

pub use envelope::{
    analytic_envelope, analytic_envelopes, envelope_beat, ChannelEnvelope, EnvelopeBeat,
    EnvelopeState,
};
pub use exchange::{exchange, Exchange, ExchangeEntry, ExchangeState};

use super::record::TimeRecord;
use super::IdentifiedMode;
use crate::modal::{is_degenerate, omega_difference};
use serde::Serialize;
use std::f64::consts::TAU;

/// The beat period from the two lowest identified modes (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PoleBeat {
    /// The two modes, 1-based in the identified list.
    pub modes: [usize; 2],
    /// |f_d2 − f_d1|, Hz.
    pub frequency_difference_hz: f64,
    /// T_b = 1/|f_d2 − f_d1|, s; `None` for coincident frequencies.
    pub beat_period_s: Option<f64>,
    /// σ(T_b) = T_b²·√(σ₁² + σ₂²), s; `None` with `beat_period_s`.
    pub beat_period_sigma_s: Option<f64>,
}

/// Whether the envelope's T_b agrees with the poles' within the stated
/// resolutions (|ΔT_b| ≤ δT_b(envelope) + 3σ(poles)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Agreement {
    /// Within.
    Within,
    /// Outside: the record's modulation is not (only) the two lowest modes'.
    Outside,
    /// One of the two has no T_b.
    NotCompared,
}

/// The beats of a time record with at least two channels and two modes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BeatReport {
    /// T_b from the poles.
    pub poles: PoleBeat,
    /// T_b from the Hilbert envelopes.
    pub envelope: EnvelopeBeat,
    /// The poles' T_b against the envelope's.
    pub agreement: Agreement,
    /// The exchange between channels without a model: squared envelope
    /// ratios (D = 1, not energy fractions) and the sources' drops.
    pub exchange: Exchange,
}

/// T_b of the two lowest of `modes` (module doc); `None` for fewer than two.
pub fn pole_beat(modes: &[IdentifiedMode]) -> Option<PoleBeat> {
    let mut order: Vec<usize> = (0..modes.len()).collect();
    order.sort_by(|&a, &b| {
        modes[a]
            .damped_frequency_hz
            .total_cmp(&modes[b].damped_frequency_hz)
    });
    let [a, b, ..] = order[..] else {
        return None;
    };
    let (wa, wb) = (
        TAU * modes[a].damped_frequency_hz,
        TAU * modes[b].damped_frequency_hz,
    );
    let diff = omega_difference(wa * wa, wb * wb);
    let degenerate = is_degenerate(diff, wa, wb);
    let tb = (!degenerate).then(|| TAU / diff);
    let sigma = modes[a]
        .uncertainty
        .frequency_hz
        .hypot(modes[b].uncertainty.frequency_hz);
    Some(PoleBeat {
        modes: [a + 1, b + 1],
        frequency_difference_hz: diff / TAU,
        beat_period_s: tb,
        beat_period_sigma_s: tb.map(|t| t * t * sigma),
    })
}

/// The agreement rule of [`Agreement`].
pub fn agreement(poles: &PoleBeat, envelope: &EnvelopeBeat) -> Agreement {
    match (
        poles.beat_period_s,
        envelope.beat_period_s,
        envelope.beat_period_resolution_s,
    ) {
        (Some(p), Some(e), Some(r)) => {
            let sigma = poles.beat_period_sigma_s.unwrap_or(0.0);
            if (p - e).abs() <= r + 3.0 * sigma {
                Agreement::Within
            } else {
                Agreement::Outside
            }
        }
        _ => Agreement::NotCompared,
    }
}

/// The beat report of `record` and its identified `modes` (module doc);
/// `None` for fewer than two channels or two modes.
pub fn beat_report(record: &TimeRecord, modes: &[IdentifiedMode]) -> Option<BeatReport> {
    if record.channels.len() < 2 {
        return None;
    }
    let poles = pole_beat(modes)?;
    let envelopes = channel_envelopes(record);
    let envelope = envelope_beat(&record.channels, &envelopes, record.rate_hz);
    let channels = record.channels.len();
    let unit = vec![vec![1.0; channels]; channels];
    let exchange = exchange(
        &record.channels,
        &envelopes,
        record.rate_hz,
        poles.beat_period_s,
        &unit,
    );
    Some(BeatReport {
        agreement: agreement(&poles, &envelope),
        poles,
        envelope,
        exchange,
    })
}

/// Each channel's Hilbert envelope, of the values as recorded: about the
/// equilibrium, no mean removed (the mean of a finite record of
/// oscillations is leakage, not an offset: removing it biases the paper's
/// τ(x1→x2) by 2e-3, against 8e-6 without).
pub fn channel_envelopes(record: &TimeRecord) -> Vec<Vec<f64>> {
    let c = record.channels.len();
    let n = record.samples();
    let signals: Vec<Vec<f64>> = (0..c)
        .map(|j| (0..n).map(|k| record.data[k * c + j]).collect())
        .collect();
    analytic_envelopes(&signals)
}
