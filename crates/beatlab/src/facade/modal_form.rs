//! A free vibration as a sum of modes (Eq. 13): x(t) = Σᵢ Aᵢψᵢ sin(ωᵢt +
//! βᵢ) on the unit shapes ψᵢ — its start from given modal amplitudes and
//! phases ([`modal_start`], the explorer's mode controls), and the beat
//! envelope of each coordinate of a run in two modes ([`beat_envelopes`],
//! `beatlab plot`'s panel 1 and the explorer's history).
//!
//! Start: x₀ = Σᵢ Aᵢψᵢ sin βᵢ, v₀ = Σᵢ Aᵢψᵢωᵢ cos βᵢ (the amplitudes and
//! phases that the run's `summary.modal` reports back).
//!
//! Undamped: x_j = Σᵢ Aᵢψᵢⱼ sin(ωᵢt + βᵢ), whose envelope is
//! e_j(t) = √(a² + b² + 2ab·cos((ω₂ − ω₁)t + β₂ − β₁)), a = A₁ψ₁ⱼ,
//! b = A₂ψ₂ⱼ ([`beat_envelope`]). Classical damping (both modes
//! underdamped): each term is e^{−σᵢt}[aᵢ cos ω_dᵢt + (bᵢωᵢ + σaᵢ)/ω_dᵢ
//! sin ω_dᵢt] with aᵢ = Aᵢψᵢⱼ sin βᵢ, bᵢ = Aᵢψᵢⱼ cos βᵢ, of amplitude
//! rᵢe^{−σᵢt} and phase θᵢ, and e_j(t) = √(p² + q² + 2pq·cos((ω_d2 −
//! ω_d1)t + θ₂ − θ₁)), p = r₁e^{−σ₁t}, q = r₂e^{−σ₂t}. |x_j(t)| ≤ e_j(t).

use super::{DampingClass, ModalResult};
use crate::error::{ModelError, Result};
use crate::simulation::{beat_envelope, Simulation};

/// (x₀, v₀) of the free vibration with modal amplitudes `amplitudes` (m or
/// rad, along the unit shapes) and phases `phases_rad` (module doc).
///
/// # Errors
/// [`ModelError::OutOfRange`] (field `amplitudes` or `phases_rad`) for a
/// count other than the number of modes, a non-finite value, or a result
/// without unit shapes (a sparse solve).
pub fn modal_start(
    modes: &ModalResult,
    amplitudes: &[f64],
    phases_rad: &[f64],
) -> Result<(Vec<f64>, Vec<f64>)> {
    let count = modes.modes.len();
    for (field, values) in [("amplitudes", amplitudes), ("phases_rad", phases_rad)] {
        let bad = |value: String, allowed: String| ModelError::OutOfRange {
            field: field.into(),
            value,
            allowed,
        };
        if values.len() != count {
            return Err(bad(
                format!("{} values", values.len()),
                format!("one per mode ({count})"),
            )
            .into());
        }
        if let Some(v) = values.iter().find(|v| !v.is_finite()) {
            return Err(bad(v.to_string(), "finite numbers".into()).into());
        }
    }
    let n = modes.coordinates.len();
    if modes.modes.iter().any(|m| m.shape_unit.len() != n) {
        return Err(ModelError::OutOfRange {
            field: "amplitudes".into(),
            value: format!("{count} modes without unit shapes"),
            allowed: "the modes of a dense solve".into(),
        }
        .into());
    }
    let (mut x0, mut v0) = (vec![0.0; n], vec![0.0; n]);
    for ((m, a), b) in modes.modes.iter().zip(amplitudes).zip(phases_rad) {
        for j in 0..n {
            x0[j] += a * m.shape_unit[j] * b.sin();
            v0[j] += a * m.shape_unit[j] * m.omega_rad_s * b.cos();
        }
    }
    Ok((x0, v0))
}

/// The envelope of every coordinate at `times` (s), one vector per
/// coordinate; `None` unless the model has exactly two modes, both
/// vibrating, undamped or classically damped and underdamped (module doc).
pub fn beat_envelopes(
    modes: &ModalResult,
    sim: &Simulation,
    times: &[f64],
) -> Option<Vec<Vec<f64>>> {
    let two_vibrating = modes.modes.len() == 2 && modes.modes.iter().all(|m| !m.rigid_body);
    if !two_vibrating {
        return None;
    }
    let rates = envelope_rates(modes)?;
    let m = &sim.summary.modal;
    let n = modes.coordinates.len();
    let envelope = |j: usize| -> Vec<f64> {
        let terms = [0, 1].map(|i| {
            let amp = m.amplitudes[i] * modes.modes[i].shape_unit[j];
            let beta = m.phases_rad[i].unwrap_or(0.0);
            let (a, b) = (amp * beta.sin(), amp * beta.cos());
            let (sigma, wd) = rates[i];
            let w = modes.modes[i].omega_rad_s;
            let s = (b * w + sigma * a) / wd;
            (a.hypot(s), a.atan2(s), sigma, wd)
        });
        let [(r1, b1, s1, w1), (r2, b2, s2, w2)] = terms;
        if s1 == 0.0 && s2 == 0.0 {
            // Undamped: Eq. (13)'s envelope as the paper draws it.
            let a = m.amplitudes[0] * modes.modes[0].shape_unit[j];
            let b = m.amplitudes[1] * modes.modes[1].shape_unit[j];
            let phases = [0, 1].map(|i| m.phases_rad[i].unwrap_or(0.0));
            let w = [modes.modes[0].omega_rad_s, modes.modes[1].omega_rad_s];
            beat_envelope([a, b], w, phases, times)
        } else {
            times
                .iter()
                .map(|&t| {
                    let (p, q) = (r1 * (-s1 * t).exp(), r2 * (-s2 * t).exp());
                    (p * p + q * q + 2.0 * p * q * ((w2 - w1) * t + b2 - b1).cos())
                        .max(0.0)
                        .sqrt()
                })
                .collect()
        }
    };
    Some((0..n).map(envelope).collect())
}

/// (σᵢ, ω_d,i) of the two modes: (0, ωᵢ) undamped; the damped decay rate
/// and frequency for classical damping with both modes underdamped; `None`
/// otherwise (complex modes: no two-term envelope).
fn envelope_rates(modes: &ModalResult) -> Option<[(f64, f64); 2]> {
    match modes.dense().and_then(|d| d.damped.as_ref()) {
        Some(d) if d.class == DampingClass::NonClassical => None,
        Some(d) if d.class == DampingClass::Classical => {
            let dm: Vec<_> = d.numbered().take(2).collect();
            if dm.len() < 2 || dm.iter().any(|m| !(m.damped_omega_rad_s > 0.0)) {
                return None;
            }
            Some([0, 1].map(|i| (-dm[i].eigenvalue_complex[0], dm[i].damped_omega_rad_s)))
        }
        _ => Some([0, 1].map(|i| (0.0, modes.modes[i].omega_rad_s))),
    }
}
