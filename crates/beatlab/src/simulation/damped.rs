//! A run of a damped and/or forced linear system
//! M q̈ + C q̇ + K q = f(t): `exact` is the damped free response (complex
//! modal superposition, [`DampedFreeResponse`]); loads need a numerical
//! method (rk45 by default in the CLI). The summary adds the work of the
//! damping and of the loads and the power balance E(t) − E(0) = W_in − W_d
//! ([`super::balance`], an identity checked to 1e-10 for `exact`); spectral
//! peaks are matched to the damped frequencies and to the forcing lines
//! ([`super::lines`]).

use super::balance::{self, Between, POWER_BALANCE_EXACT_TOLERANCE};
use super::{check_finite, Run, Simulation, SimulationSpec, SpectralLines, WorkSummary};
use crate::damping::{DampedAnalysis, Damping, DampingClass};
use crate::error::{ModelError, NumericError, Result};
use crate::integrate::{integrate, LinearDynamics, Method, RunStats};
use crate::loads::Loads;
use crate::modal::ModalAnalysis;
use crate::model::System;
use crate::response::{DampedFreeResponse, EnergyHistory, Trajectory};

impl Simulation {
    /// Runs `spec` on `system` with `damping` and `loads`.
    ///
    /// # Errors
    /// A loss factor (frequency domain only); [`Method::Exact`] with loads;
    /// the integrators' and the free response's errors.
    pub fn run_damped(
        model_name: &str,
        system: &System,
        modal: &ModalAnalysis,
        damping: &Damping,
        loads: &Loads,
        spec: &SimulationSpec,
    ) -> Result<Self> {
        let forced = !loads.is_empty();
        if forced && spec.method == Method::Exact {
            return Err(ModelError::OutOfRange {
                field: "method".into(),
                value: "exact".into(),
                allowed: "exact is the free response only; forced runs use rk45, verlet or newmark"
                    .into(),
            }
            .into());
        }
        let free = if forced {
            None
        } else {
            Some(DampedFreeResponse::new(
                system, modal, damping, &spec.x0, &spec.v0,
            ))
        };
        if damping.loss_factor > 0.0 {
            // The same refusal, with its reason, for forced runs.
            DampedFreeResponse::new(system, modal, damping, &spec.x0, &spec.v0)?;
        }
        let free = match free {
            Some(Err(e)) if spec.method == Method::Exact => return Err(e),
            Some(Ok(f)) => Some(f),
            _ => None,
        };
        let (traj, stats) = if spec.method == Method::Exact {
            let free = free
                .as_ref()
                .expect("unforced exact runs have their response");
            (
                free.sample(spec.grid),
                RunStats {
                    steps: 0,
                    rejected_steps: 0,
                    evaluations: 0,
                    linear_solves: 0,
                },
            )
        } else {
            crate::response::FreeResponse::new(system, modal, &spec.x0, &spec.v0)?;
            let mut d = LinearDynamics::new(system)?;
            if let Some(c) = &damping.matrix {
                d = d.with_damping(c.clone())?;
            }
            if forced {
                d = d.with_forcing(Box::new(|t, out| loads.eval(t, out)));
            }
            integrate(&d, spec.method, &spec.x0, &spec.v0, spec.grid)?
        };
        check_finite(&traj, spec.method.name())?;
        let max_error_vs_exact = match (spec.method, &free) {
            (Method::Exact, _) => Some(0.0),
            (_, Some(f)) => Some(traj.max_relative_error(&f.sample(spec.grid))),
            _ => None,
        };
        let energy = EnergyHistory::new(&traj, &system.mass_matrix, &system.stiffness_matrix);
        let damped = match damping.class {
            DampingClass::None => None,
            _ => Some(DampedAnalysis::new(system, modal, damping)?),
        };
        let between = match (&free, spec.method) {
            (Some(f), Method::Exact) => {
                // The fastest rate of the response: max |λ| (both poles of
                // an overdamped mode), or the undamped ω_max.
                let rate = damped.as_ref().map_or(0.0, |d| {
                    d.modes.iter().fold(0.0f64, |r, m| {
                        let poles = m.real_poles.map_or(0.0, |[a, b]| a.abs().max(b.abs()));
                        r.max(m.natural_omega_rad_s).max(poles)
                    })
                });
                let rate = modal.modes.iter().fold(rate, |r, m| r.max(m.omega_rad_s));
                Between::Exact(f, rate)
            }
            _ => Between::Hermite,
        };
        let (wd, win) = balance::cumulative_work(damping, loads, &traj, &between);
        let total = energy.total_j();
        let balance_error = balance::balance_error(&total, &wd, &win);
        let exact = matches!(between, Between::Exact(..));
        if exact && !(balance_error <= POWER_BALANCE_EXACT_TOLERANCE) {
            return Err(NumericError::SelfCheckFailed {
                check: "power balance max|E(t) − E(0) + ∫q̇ᵀCq̇ dt| (relative) of the exact damped response",
                value: balance_error,
                tolerance: POWER_BALANCE_EXACT_TOLERANCE,
            }
            .into());
        }
        let (d_end, i_end) = (wd[wd.len() - 1], win[win.len() - 1]);
        let supplied = total[0] + i_end;
        let work = WorkSummary {
            dissipated_energy_j: d_end,
            input_energy_j: i_end,
            energy_change_j: total[total.len() - 1] - total[0],
            dissipated_fraction: (supplied > 0.0).then(|| d_end / supplied),
            power_balance_relative_error: balance_error,
            power_balance_tolerance: exact.then_some(POWER_BALANCE_EXACT_TOLERANCE),
        };
        let forcing = if forced {
            forcing_lines(loads, &traj, spec)
        } else {
            Vec::new()
        };
        let lines = match &damped {
            Some(d) => SpectralLines::damped(d, forcing),
            None => SpectralLines {
                forcing_hz: forcing,
                ..SpectralLines::undamped(modal)
            },
        };
        let run = Run {
            trajectory: traj,
            energy,
            stats,
            max_error_vs_exact,
            nonlinear: None,
            work: Some(work),
            lines,
            work_history: Some(super::WorkHistory {
                dissipated_j: wd,
                input_j: win,
            }),
        };
        Self::finish(model_name, system, modal, spec, run)
    }
}

/// The forcing lines: the peaks of the spectra of the load components
/// f_j(t) on the record's grid and window ([`super::lines`]).
fn forcing_lines(loads: &Loads, tr: &Trajectory, spec: &SimulationSpec) -> Vec<f64> {
    let n = tr.dof();
    let len = super::spectral_length(spec.grid.samples);
    let mut f = vec![0.0; n];
    let mut columns = vec![Vec::with_capacity(len); n];
    for k in 0..len {
        loads.eval(spec.grid.time(k), &mut f);
        for (c, v) in columns.iter_mut().zip(&f) {
            c.push(*v);
        }
    }
    let an = crate::spectrum::Analyzer::new(len, spec.grid.dt_s, spec.window);
    let mut peaks = Vec::new();
    let mut resolution = f64::INFINITY;
    for c in &columns {
        let s = an.spectrum(c);
        resolution = resolution.min(s.resolution_hz);
        peaks.extend(crate::spectrum::peaks::peaks_in(&an, c, &s, usize::MAX));
    }
    super::lines::forcing_lines(peaks, resolution)
}
