//! A run of a damped and/or forced linear system
//! M q̈ + C q̇ + K q = f(t): `exact` is the damped free response (complex
//! modal superposition, [`DampedFreeResponse`]); loads need a numerical
//! method (rk45 by default in the CLI). The summary adds the work of the
//! damping and of the loads, and how well E(T) − E(0) = W_in − W_d holds.

use super::{check_finite, Run, Simulation, SimulationSpec, WorkSummary};
use crate::damping::Damping;
use crate::error::{ModelError, Result};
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
        let work = Some(work(system, damping, loads, &traj, &energy));
        let run = Run {
            trajectory: traj,
            energy,
            stats,
            max_error_vs_exact,
            nonlinear: None,
            work,
        };
        Self::finish(model_name, system, modal, spec, run)
    }
}

/// W_d, W_in by the trapezoidal rule and the balance.
fn work(
    system: &System,
    damping: &Damping,
    loads: &Loads,
    tr: &Trajectory,
    e: &EnergyHistory,
) -> WorkSummary {
    let n = system.dof();
    let samples = tr.grid.samples;
    let (mut v, mut f) = (vec![0.0; n], vec![0.0; n]);
    let mut power = |k: usize| -> (f64, f64) {
        for j in 0..n {
            v[j] = tr.v(j)[k];
        }
        let pd = damping
            .matrix
            .as_ref()
            .map_or(0.0, |c| crate::linalg::dot(&v, &c.mul_vec(&v)));
        loads.eval(tr.grid.time(k), &mut f);
        (pd, crate::linalg::dot(&f, &v))
    };
    let (mut wd, mut win) = (0.0, 0.0);
    let mut prev = power(0);
    for k in 1..samples {
        let now = power(k);
        let h = tr.grid.time(k) - tr.grid.time(k - 1);
        wd += 0.5 * h * (prev.0 + now.0);
        win += 0.5 * h * (prev.1 + now.1);
        prev = now;
    }
    let total = e.total_j();
    let change = total[samples - 1] - total[0];
    let scale = total
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(win.abs())
        .max(wd)
        .max(f64::MIN_POSITIVE);
    WorkSummary {
        dissipated_j: wd,
        input_j: win,
        energy_change_j: change,
        balance_relative_error: (change - win + wd).abs() / scale,
    }
}
