//! A run of the full nonlinear Lagrange equations of a model written as
//! energies ([`crate::lagrange`]): x is the displacement from the
//! equilibrium q*, E = T(q, q̇) + U(q) − U(q*), and the summary reports how
//! far the motion departs from the exact solution of the linearised
//! equations instead of an error against it.

use super::{check_finite, NonlinearSummary, Run, Simulation, SimulationSpec};
use crate::error::{ModelError, Result};
use crate::integrate::budget::Equations;
use crate::integrate::{integrate_nonlinear, simulate, Method};
use crate::lagrange::NamedPoint;
use crate::lagrange::NonlinearDynamics;
use crate::modal::ModalAnalysis;
use crate::model::{Model, System};
use crate::response::{EnergyHistory, Trajectory};
use rayon::prelude::*;

impl Simulation {
    /// Integrates the nonlinear equations of `model` (whose linearisation
    /// is `system`, with modal analysis `modal`) as `spec` says; only
    /// [`Method::Rk45`] applies.
    ///
    /// # Errors
    /// [`ModelError::OutOfRange`] (field `nonlinear`) for a model without
    /// energy expressions, or (field `method`) for a method other than rk45;
    /// the equilibrium's and the integrator's errors.
    pub fn run_nonlinear(
        model: &Model,
        system: &System,
        modal: &ModalAnalysis,
        spec: &SimulationSpec,
    ) -> Result<Self> {
        let Some(energies) = model.energies() else {
            return Err(ModelError::OutOfRange {
                field: "nonlinear".into(),
                value: format!("model {}", model.name()),
                allowed: "a model with kinetic or potential energy expressions; a model of elements and matrices alone is linear, and its linear run is exact".into(),
            }
            .into());
        };
        // The initial conditions' checks (lengths, finite values), as for linear runs.
        let free = crate::response::FreeResponse::new(system, modal, &spec.x0, &spec.v0)?;
        let params = model.parameter_values();
        let (m_el, k_el) = model.assemble_elements(&params)?;
        let q_star = energies.equilibrium(&params, k_el.as_slice())?;
        let spec_d = model.damping_spec();
        if spec_d.rayleigh.is_some() || spec_d.modal.is_some() || spec_d.loss_factor.is_some() {
            return Err(ModelError::OutOfRange {
                field: "nonlinear".into(),
                value: format!("model {}", model.name()),
                allowed: "rayleigh, modal_damping and loss_factor are defined by the linearised modes; for --nonlinear give [[damper]]s, a damping_matrix or a dissipation function".into(),
            }
            .into());
        }
        let c_el = model.assemble_viscous_elements(&params)?;
        if c_el.as_slice().iter().all(|c| *c == 0.0) && energies.dissipation().is_none() {
            super::work::check_free(spec, modal, &free, Equations::Nonlinear)?;
        }
        let mut d = energies.dynamics(
            &params,
            &q_star,
            [m_el.as_slice(), k_el.as_slice(), c_el.as_slice()],
        );
        let (traj, stats) =
            integrate_nonlinear(&mut d, spec.method, &spec.x0, &spec.v0, spec.grid)?;
        check_finite(&traj, spec.method.name())?;
        let (kinetic, potential) = sample_energies(&d, &traj);
        let energy = EnergyHistory::from_parts(kinetic, potential);
        let (linear, _) = simulate(system, modal, Method::Exact, &spec.x0, &spec.v0, spec.grid)?;
        let deviation = traj.max_relative_error(&linear);
        let run = Run {
            trajectory: traj,
            energy,
            stats,
            max_error_vs_exact: None,
            nonlinear: Some(NonlinearSummary {
                equations: "nonlinear",
                equilibrium: NamedPoint::new(system.coordinates.as_slice(), &q_star),
                max_deviation_from_linear: deviation,
            }),
            work: None,
            lines: super::SpectralLines::undamped(modal),
            work_history: None,
        };
        Self::finish(model.name(), system, modal, spec, run)
    }
}

/// T and U − U(q*) of every sample, in parallel pieces (one copy of the
/// dynamics each).
fn sample_energies(d: &NonlinearDynamics, traj: &Trajectory) -> (Vec<f64>, Vec<f64>) {
    const PIECE: usize = 2048;
    let n = d.dof();
    let samples = traj.grid.samples;
    let pieces: Vec<(Vec<f64>, Vec<f64>)> = (0..samples.div_ceil(PIECE))
        .into_par_iter()
        .map(|c| {
            let mut d = d.clone();
            let (mut x, mut v) = (vec![0.0; n], vec![0.0; n]);
            let range = c * PIECE..((c + 1) * PIECE).min(samples);
            let (mut t, mut u) = (
                Vec::with_capacity(range.len()),
                Vec::with_capacity(range.len()),
            );
            for k in range {
                for j in 0..n {
                    x[j] = traj.x(j)[k];
                    v[j] = traj.v(j)[k];
                }
                let (tk, uk) = d.energies(&x, &v);
                t.push(tk);
                u.push(uk);
            }
            (t, u)
        })
        .collect();
    let (mut kinetic, mut potential) = (Vec::with_capacity(samples), Vec::with_capacity(samples));
    for (t, u) in pieces {
        kinetic.extend(t);
        potential.extend(u);
    }
    (kinetic, potential)
}
