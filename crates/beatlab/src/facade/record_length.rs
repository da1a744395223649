//! The default duration of a time record: long enough for the model's
//! slowest beat, short enough to stay small.
//!
//! ```text
//! T = ⌈4·T_b⌉ s,  T_b = 2π/(ω₂ − ω₁) of the two lowest modes,
//! clamped to DEFAULT_DURATION_S ≤ T ≤ min(MAX_DEFAULT_DURATION_S, 1000 s / n)
//! ```
//!
//! Four beat periods because the spectrum's bins are 1/T apart and
//! f₂ − f₁ = 1/T_b: T = 4·T_b puts four bins between the two lines, which
//! the FFT then separates (a 10 s record of the coupled pendulums,
//! T_b = 8.8 s, merged them into one peak 7–11 % off), and the figures show
//! the first 4·T_b. Without a beat — one mode, a rigid-body mode among the
//! two lowest, or coincident frequencies — T is [`DEFAULT_DURATION_S`]
//! (10 s). The upper bounds keep a default run bounded: 200 s, and 10⁶
//! coordinate-samples at the default step of 1 ms (10 s for 100
//! coordinates). A front end that is given a duration uses it as given.

use super::Study;
use crate::error::Result;
use crate::modal::ModalAnalysis;

/// The default duration T of a record without a beat, s (the least the
/// model's default is).
pub const DEFAULT_DURATION_S: f64 = 10.0;

/// The default sample step Δt of a record, s.
pub const DEFAULT_DT_S: f64 = 1e-3;

/// The longest default duration, s.
pub const MAX_DEFAULT_DURATION_S: f64 = 200.0;

/// The default coordinate-samples of a record (n · T/Δt at the default
/// Δt).
const DEFAULT_SAMPLE_BUDGET: f64 = 1e6;

/// The default duration (module doc) of a model of `n` coordinates whose
/// two lowest modes beat with period `beat_period_s` (`None`: no beat).
pub fn default_duration_s(n: usize, beat_period_s: Option<f64>) -> f64 {
    let cap = (DEFAULT_SAMPLE_BUDGET * DEFAULT_DT_S / n.max(1) as f64).min(MAX_DEFAULT_DURATION_S);
    match beat_period_s.filter(|t| t.is_finite() && *t > 0.0) {
        Some(tb) => (4.0 * tb).ceil().min(cap).max(DEFAULT_DURATION_S),
        None => DEFAULT_DURATION_S,
    }
}

/// The beat period of the two lowest modes of `modal` when both vibrate
/// (no rigid-body mode among them), s.
pub(crate) fn vibrating_beat_s(modal: &ModalAnalysis) -> Option<f64> {
    let both = modal.modes.len() >= 2 && modal.modes[..2].iter().all(|m| !m.rigid_body);
    both.then(|| modal.beat_period_s()).flatten()
}

/// The default duration of `modal`'s model (module doc), s.
pub(crate) fn default_duration_of(modal: &ModalAnalysis) -> f64 {
    default_duration_s(modal.modes.len(), vibrating_beat_s(modal))
}

impl Study {
    /// The default duration of a record of this model (module doc), s:
    /// what `simulate` and `plot` use when no duration is given.
    ///
    /// # Errors
    /// The model's assembly and modal errors.
    pub fn default_duration_s(&self) -> Result<f64> {
        let system = self.model().assemble()?;
        Ok(default_duration_of(&ModalAnalysis::new(&system)?))
    }
}
