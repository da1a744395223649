//! Phase unwrapping for phase plots (the Bode plot's lower panel).
//!
//! A phase computed as `atan2(Im, Re)` lies in (−180°, 180°] and jumps by
//! about 360° wherever the true phase crosses ±180°, which draws as a
//! vertical line across the panel. [`unwrap_degrees`] removes the jumps.
//!
//! Jump rule: the first value is kept; each later value is shifted by the
//! whole multiple of 360° that brings it within 180° of the previous
//! *unwrapped* value (|uᵢ − uᵢ₋₁| ≤ 180°, ties kept as they are, i.e. a step
//! of exactly ±180° — the phase flip at an undamped resonance — is not
//! shifted). So a step of more than 180° between neighbours is read as a
//! wrap, never as a real change: the sampling must be fine enough that the
//! true phase changes by less than 180° between points. Non-finite values
//! are passed through and do not break the chain (the next finite value is
//! unwrapped against the last finite one).
//!
//! An undamped FRF is real: its `atan2` phase is 0° or 180° and flips at
//! every resonance and antiresonance, which no unwrapping can orient.
//! [`undamped_limit_degrees`] draws it as the limit ζ → 0⁺ of light
//! damping: each pole passed takes −180° (a resonance lags), each zero
//! +180° (an antiresonance leads back), starting from 0° where H > 0 and
//! −180° where H < 0. A sign change between two samples is a pole when
//! |H| grows towards it from both sides (the product of the two flanking
//! magnitudes exceeds that of the samples one further out), a zero
//! otherwise; the grid must resolve the two (no pole and zero between the
//! same two samples, which would cancel).

/// The phase sequence `deg` (degrees) made continuous by the jump rule of
/// the module doc.
pub fn unwrap_degrees(deg: &[f64]) -> Vec<f64> {
    let mut prev: Option<f64> = None;
    deg.iter()
        .map(|&p| {
            if !p.is_finite() {
                return p;
            }
            let u = match prev {
                None => p,
                Some(q) => {
                    let d = p - q;
                    if d.abs() <= 180.0 {
                        p
                    } else {
                        p - 360.0 * (d / 360.0).round()
                    }
                }
            };
            prev = Some(u);
            u
        })
        .collect()
}

/// The phase (degrees) of a real FRF `h` in the ζ → 0⁺ limit of the module
/// doc: 0° or −180° at the first finite non-zero sample, −180° more at
/// each pole passed and +180° at each zero. Non-finite samples are NaN in
/// the result and do not break the chain; exact zeros keep the phase
/// before them (0° before any non-zero sample).
pub fn undamped_limit_degrees(h: &[f64]) -> Vec<f64> {
    // The samples that carry a sign: finite and non-zero.
    let signed: Vec<usize> = (0..h.len())
        .filter(|&i| h[i].is_finite() && h[i] != 0.0)
        .collect();
    let mag = |k: usize| h[signed[k]].abs();
    let mut at = vec![f64::NAN; h.len()];
    let mut phase = 0.0;
    for (k, &i) in signed.iter().enumerate() {
        if k == 0 {
            phase = if h[i] > 0.0 { 0.0 } else { -180.0 };
        } else if h[i].signum() != h[signed[k - 1]].signum() {
            // The flanking pair against the samples one further out (or
            // the flanking sample itself at an end of the grid).
            let near = mag(k - 1) * mag(k);
            let far = mag(k.saturating_sub(2)) * mag((k + 1).min(signed.len() - 1));
            phase += if near > far { -180.0 } else { 180.0 };
        }
        at[i] = phase;
    }
    // Exact zeros: the phase before them.
    let mut last = 0.0;
    for (i, p) in at.iter_mut().enumerate() {
        if h[i].is_finite() && h[i] == 0.0 {
            *p = last;
        } else if p.is_finite() {
            last = *p;
        }
    }
    at
}
