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
