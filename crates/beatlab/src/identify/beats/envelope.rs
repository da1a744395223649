//! The Hilbert envelope of a channel and the beat period read from its
//! spectrum (the module doc of [`super`] states the rule and resolution).
//!
//! ```text
//! X_k = Σ_n x_n e^{−2πikn/N}             (realfft, r2c)
//! Y_k = −i X_k (0 < k < N/2),  Y_0 = Y_{N/2} = 0     y = H[x] = c2r(Y)/N
//! a_n = √(x_n² + y_n²)                      the envelope, units of x
//! ```
//!
//! The FFT treats the record as periodic: near its two ends the envelope
//! rings (the jump x_{N−1} → x_0), so the energy exchange trusts only the
//! interval one beat period from either end (`exchange.rs`); the envelope
//! spectrum's Hann window suppresses the ends.
//!
//! Before the spectrum the envelope's decay is subtracted: ln a ≈ α + βt
//! fitted by least squares weighted by a² (the beat's nodes, where ln a is
//! ill-defined, weigh nothing), a − e^{α+βt}, then the mean removed
//! (subtracted, not divided: dividing would amplify the noise of a record
//! that decays into it by e^{−βT}). The spectrum's
//! candidates are those of [`crate::spectrum::peaks::peaks_in`]; the
//! strongest at f ≥ 2Δf is the beat (f_e), its T_b = 1/f_e, and the
//! channel whose line is the strongest against its mean envelope
//! (`modulation`) gives the record's T_b.

use crate::spectrum::peaks::peaks_from;
use crate::spectrum::{Analyzer, Window};
use rayon::prelude::*;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use serde::Serialize;

/// The envelope spectrum's candidate lines refined per channel: the
/// strongest bin only (a refinement gains at most the Hann window's
/// 1.42 dB scalloping loss, so a weaker bin's line is not the strongest
/// unless the two are within 1.42 dB; each refinement is up to 12 passes
/// over the record).
const ENVELOPE_CANDIDATES: usize = 1;

/// Below this magnitude a signal's squares (and the Hilbert transform's,
/// at most ≈ ln N times larger) cannot overflow.
const SQUARES_SAFE: f64 = 1e150;

/// Whether a channel's envelope gives a T_b.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum EnvelopeState {
    /// The envelope's spectrum has its beat line at f ≥ 2Δf.
    Resolved,
    /// No line at f ≥ 2Δf: the record holds fewer than two beats (or the
    /// channel is not modulated).
    ShorterThanTwoBeats,
    /// The channel is constant (zero envelope).
    Silent,
}

/// One channel's envelope beat.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelEnvelope {
    /// The channel.
    pub channel: String,
    /// Resolved or why not.
    pub state: EnvelopeState,
    /// f_e, the envelope's beat line, Hz.
    pub envelope_frequency_hz: Option<f64>,
    /// 1/f_e, s.
    pub beat_period_s: Option<f64>,
    /// The line's amplitude over the envelope's mean (dimensionless): how
    /// strongly the channel beats.
    pub modulation: f64,
}

/// The record's envelope beat.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnvelopeBeat {
    /// Per channel, in the record's order.
    pub channels: Vec<ChannelEnvelope>,
    /// The channel used (largest `modulation` among the resolved), 0-based.
    pub channel: Option<usize>,
    /// Its T_b, s.
    pub beat_period_s: Option<f64>,
    /// Δf = 1/T_rec of the envelope spectrum, Hz (T_rec = N/f_s).
    pub frequency_resolution_hz: f64,
    /// δT_b = T_b²·Δf, s; `None` without a T_b.
    pub beat_period_resolution_s: Option<f64>,
}

/// The Hilbert envelope |x + iH[x]| of `x` (module doc); empty for empty x.
pub fn analytic_envelope(x: &[f64]) -> Vec<f64> {
    analytic_envelopes(&[x.to_vec()]).pop().unwrap_or_default()
}

/// The Hilbert envelopes of several signals (a record's channels): the FFT
/// plans made once per length (their twiddle factors cost as much as a
/// transform), the channels in parallel; each as [`analytic_envelope`].
pub fn analytic_envelopes(signals: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut planner = RealFftPlanner::<f64>::new();
    let plans: Vec<_> = signals
        .iter()
        .map(|x| {
            let n = x.len().max(2);
            (planner.plan_fft_forward(n), planner.plan_fft_inverse(n))
        })
        .collect();
    signals
        .par_iter()
        .zip(&plans)
        .map(|(x, (forward, inverse))| envelope_with(forward.as_ref(), inverse.as_ref(), x))
        .collect()
}

fn envelope_with(
    forward: &dyn RealToComplex<f64>,
    inverse: &dyn ComplexToReal<f64>,
    x: &[f64],
) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return x.iter().map(|v| v.abs()).collect();
    }
    let mut input = x.to_vec();
    let mut spectrum = forward.make_output_vec();
    forward
        .process(&mut input, &mut spectrum)
        .expect("buffer sizes come from the plan");
    let last = spectrum.len() - 1;
    for (k, z) in spectrum.iter_mut().enumerate() {
        if k == 0 || (n.is_multiple_of(2) && k == last) {
            *z = realfft::num_complex::Complex::new(0.0, 0.0);
        } else {
            // −i·(re + i·im) = im − i·re
            *z = realfft::num_complex::Complex::new(z.im, -z.re);
        }
    }
    let mut hilbert = inverse.make_output_vec();
    inverse
        .process(&mut spectrum, &mut hilbert)
        .expect("buffer sizes come from the plan");
    let scale = 1.0 / n as f64;
    // √(a² + b²) directly (libm's hypot was 12 % of identifying a 10⁶ × 8
    // record) unless the squares could overflow.
    let top = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if top < SQUARES_SAFE {
        x.iter()
            .zip(&hilbert)
            .map(|(a, b)| (a * a + (b * scale) * (b * scale)).sqrt())
            .collect()
    } else {
        x.iter()
            .zip(&hilbert)
            .map(|(a, b)| a.hypot(b * scale))
            .collect()
    }
}

/// The envelope less its fitted decay, mean removed (module doc), and
/// the decay's mean (the modulation's scale); `None` for a zero envelope.
fn detrended(a: &[f64], dt_s: f64) -> Option<(Vec<f64>, f64)> {
    let top = a.iter().fold(0.0_f64, |m, v| m.max(*v));
    if !(top > 0.0) {
        return None;
    }
    // Weighted least squares of ln a on t, weights (a/top)².
    let (mut s0, mut s1, mut s2, mut r0, mut r1) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (k, &v) in a.iter().enumerate() {
        if v <= 0.0 {
            continue;
        }
        let w = (v / top).powi(2);
        let t = k as f64 * dt_s;
        let l = (v / top).ln();
        s0 += w;
        s1 += w * t;
        s2 += w * t * t;
        r0 += w * l;
        r1 += w * t * l;
    }
    let det = s0 * s2 - s1 * s1;
    let beta = if det > 0.0 {
        (s0 * r1 - s1 * r0) / det
    } else {
        0.0
    };
    let alpha = if s0 > 0.0 { (r0 - beta * s1) / s0 } else { 0.0 };
    let flat: Vec<f64> = a
        .iter()
        .enumerate()
        .map(|(k, &v)| v - top * (alpha + beta * k as f64 * dt_s).exp())
        .collect();
    let len = flat.len() as f64;
    let mean = flat.iter().sum::<f64>() / len;
    let scale = a.iter().sum::<f64>() / len;
    Some((flat.iter().map(|v| v - mean).collect(), scale))
}

/// One channel's envelope beat (module doc).
fn channel_beat(name: &str, a: &[f64], an: &Analyzer) -> ChannelEnvelope {
    let silent = ChannelEnvelope {
        channel: name.to_string(),
        state: EnvelopeState::Silent,
        envelope_frequency_hz: None,
        beat_period_s: None,
        modulation: 0.0,
    };
    let Some((flat, mean)) = detrended(a, an.dt_s()) else {
        return silent;
    };
    let spec = an.spectrum(&flat);
    // Bins k ≥ 2 (f ≥ 2Δf); the strongest refined, however noisy the
    // envelope's spectrum.
    let line = peaks_from(an, &flat, &spec, 2, ENVELOPE_CANDIDATES)
        .into_iter()
        .next();
    match line {
        Some(p) => ChannelEnvelope {
            channel: name.to_string(),
            state: EnvelopeState::Resolved,
            envelope_frequency_hz: Some(p.frequency_hz),
            beat_period_s: Some(1.0 / p.frequency_hz),
            modulation: p.amplitude / mean,
        },
        None => ChannelEnvelope {
            state: EnvelopeState::ShorterThanTwoBeats,
            ..silent
        },
    }
}

/// The envelope beat of the channels' `envelopes` sampled at `rate_hz`.
pub fn envelope_beat(channels: &[String], envelopes: &[Vec<f64>], rate_hz: f64) -> EnvelopeBeat {
    let n = envelopes.first().map_or(0, Vec::len);
    let dt = 1.0 / rate_hz;
    let an = Analyzer::new(n, dt, Window::Hann);
    let per: Vec<ChannelEnvelope> = channels
        .iter()
        .zip(envelopes)
        .map(|(c, a)| channel_beat(c, a, &an))
        .collect();
    let channel = per
        .iter()
        .enumerate()
        .filter(|(_, c)| c.state == EnvelopeState::Resolved)
        .max_by(|a, b| a.1.modulation.total_cmp(&b.1.modulation))
        .map(|(j, _)| j);
    let df = 1.0 / (n as f64 * dt);
    let tb = channel.and_then(|j| per[j].beat_period_s);
    EnvelopeBeat {
        channels: per,
        channel,
        beat_period_s: tb,
        frequency_resolution_hz: df,
        beat_period_resolution_s: tb.map(|t| t * t * df),
    }
}
