//! The RK45 work bound decided before a run ([`crate::integrate::budget`]):
//! for a free vibration the frequencies and amplitudes are known, so a run
//! that cannot finish within `max_steps` is refused at once.
//!
//! - Linear, undamped, unforced: the mode of largest amplitude Aᵣ (along its
//!   unit shape), ω = ωᵣ, A = min(1, ωᵣ)·|Aᵣ|·max|φᵣⱼ| (the smaller of its
//!   largest displacement and velocity component, for atol).
//! - Nonlinear, without dissipation: ω the lowest linearised frequency,
//!   A = min(max|x₀ⱼ|, max|v₀ⱼ|/ω) where non-zero (else the larger).
//! - Damped or forced runs: no estimate (damping lets the motion decay
//!   below atol, a slow load can drive it without its natural
//!   frequencies); the count during the run bounds them.

use super::SimulationSpec;
use crate::error::Result;
use crate::integrate::budget::{check, Equations, Motion};
use crate::integrate::{Method, StepControl};
use crate::modal::ModalAnalysis;
use crate::response::FreeResponse;

/// Refuses a free run that needs more RK45 steps than allowed.
pub(super) fn check_free(
    spec: &SimulationSpec,
    modal: &ModalAnalysis,
    free: &FreeResponse,
    equations: Equations,
) -> Result<()> {
    let Method::Rk45(opts) = spec.method else {
        return Ok(());
    };
    let StepControl::Adaptive { rtol, atol } = opts.control else {
        return Ok(()); // fixed steps are counted exactly by the integrator
    };
    let motion = match equations {
        Equations::Linear => {
            let dominant = free
                .terms()
                .iter()
                .filter(|t| !t.rigid_body && t.amplitude_m != 0.0)
                .max_by(|a, b| a.amplitude_m.abs().total_cmp(&b.amplitude_m.abs()));
            let Some(t) = dominant else {
                return Ok(());
            };
            let top = modal.modes[t.mode - 1]
                .shape_unit
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs()));
            Motion {
                omega_rad_s: t.omega_rad_s,
                amplitude: Some(t.amplitude_m.abs() * top * t.omega_rad_s.min(1.0)),
                equations,
            }
        }
        Equations::Nonlinear => {
            let Some(omega) = modal
                .modes
                .iter()
                .find(|m| !m.rigid_body)
                .map(|m| m.omega_rad_s)
            else {
                return Ok(());
            };
            let largest = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let (x, v) = (largest(&spec.x0), largest(&spec.v0) / omega);
            let amplitude = match (x > 0.0, v > 0.0) {
                (true, true) => x.min(v),
                _ => x.max(v),
            };
            if amplitude == 0.0 {
                return Ok(()); // at rest: nothing moves
            }
            Motion {
                omega_rad_s: omega,
                amplitude: Some(amplitude),
                equations,
            }
        }
    };
    let duration = spec.grid.time(spec.grid.samples - 1);
    check(&motion, duration, rtol, atol, opts.max_steps)
}
