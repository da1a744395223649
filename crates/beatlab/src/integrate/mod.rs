//! Numerical time integration of M ẍ + C ẋ + K x = f(t).
//!
//! Integrators are written for the general linear second-order system
//! ([`LinearDynamics`]): damping C and forcing f(t) default to zero, so the
//! paper's undamped free vibration is the special case, not the shape of the
//! code. All methods sample onto a uniform [`TimeGrid`] and return a
//! [`Trajectory`] (x in m, v in m/s, a in m/s²).
//!
//! | method | order | character |
//! |---|---|---|
//! | [`Method::Exact`] | — | modal superposition (undamped, unforced only): the reference |
//! | [`Method::Verlet`] | 2 | velocity Verlet, symplectic: energy error bounded, O(Δt²) |
//! | [`Method::Newmark`] | 2 | Newmark average acceleration (β = ¼, γ = ½), unconditionally stable, conserves E of undamped systems |
//! | [`Method::Rk45`] | 5 (4) | Dormand–Prince 5(4) with adaptive steps (as scipy's RK45) or fixed steps |
//!
//! [`integrate_nonlinear`] runs RK45 on the full Lagrange equations of a
//! model written as energies (M(q) q̈ = f(q, q̇)).
//!
//! Work: verlet and newmark take exactly N − 1 steps (bounded by the
//! trajectory's sample cap); RK45 attempts at most `max_steps` steps
//! ([`budget`]: refused up front from an estimate where the frequencies are
//! known, else when the count is reached).

pub mod budget;
mod dynamics;
mod newmark;
mod rk45;
mod tableau;
mod verlet;

pub use budget::{Progress, DEFAULT_MAX_STEPS};
pub use dynamics::LinearDynamics;
pub use rk45::{Rk45Options, Rk45Stats, StepControl};

use crate::error::{ModelError, Result};
use crate::modal::ModalAnalysis;
use crate::model::System;
use crate::response::{FreeResponse, TimeGrid, Trajectory};

/// A time-integration method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Exact modal superposition.
    Exact,
    /// Velocity Verlet with step Δt of the grid.
    Verlet,
    /// Newmark average acceleration with step Δt of the grid.
    Newmark,
    /// Dormand–Prince 5(4).
    Rk45(Rk45Options),
}

impl Method {
    /// The method's name as used on the command line.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Verlet => "verlet",
            Self::Newmark => "newmark",
            Self::Rk45(_) => "rk45",
        }
    }
}

/// A second-order system q̈ = a(t, x, v), as the integrators see it.
pub(crate) trait SecondOrder {
    /// Number of coordinates.
    fn dof(&self) -> usize;
    /// a(t, x, v) into `out`.
    fn acceleration(&mut self, t: f64, x: &[f64], v: &[f64], out: &mut [f64]) -> Result<()>;
    /// Whether the integrator evaluates a at every output sample (else it
    /// leaves them 0 and the caller fills them, e.g. in parallel).
    const ACCELERATION_AT_SAMPLES: bool = true;
}

/// What an integration run reports besides the trajectory.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RunStats {
    /// Steps taken (accepted steps for rk45).
    pub steps: usize,
    /// Rejected steps (rk45 only).
    pub rejected_steps: usize,
    /// Evaluations of the acceleration M⁻¹(f − C v − K x) made by the
    /// integration itself (the accelerations written at the output samples
    /// are not counted): 1 + steps for verlet, 1 (the initial acceleration)
    /// for newmark, 6 per attempted step + 2 (initial slope and step-size
    /// selection) for adaptive rk45 (as scipy counts nfev) and 6 per step + 1
    /// for fixed-step rk45, 0 for exact.
    pub evaluations: usize,
    /// Solves with the factored effective stiffness (newmark: one per step).
    pub linear_solves: usize,
}

/// Integrates the undamped free vibration of `system` from x₀ (m), v₀ (m/s).
///
/// # Errors
/// [`ModelError::WrongLength`]/[`ModelError::NonFinite`] for bad initial conditions;
/// modal-analysis errors for [`Method::Exact`]; [`ModelError::OutOfRange`] for bad
/// RK tolerances.
pub fn simulate(
    system: &System,
    modal: &ModalAnalysis,
    method: Method,
    x0: &[f64],
    v0: &[f64],
    grid: TimeGrid,
) -> Result<(Trajectory, RunStats)> {
    let response = FreeResponse::new(system, modal, x0, v0)?;
    match method {
        Method::Exact => {
            let stats = RunStats {
                steps: 0,
                rejected_steps: 0,
                evaluations: 0,
                linear_solves: 0,
            };
            Ok((response.sample(grid), stats))
        }
        _ => {
            let dyn_ = LinearDynamics::new(system)?;
            integrate(&dyn_, method, x0, v0, grid)
        }
    }
}

/// Integrates the full nonlinear equations of a model written as energies
/// ([`crate::lagrange::NonlinearDynamics`]) with adaptive or fixed-step RK45;
/// x₀ and the trajectory are displacements from the equilibrium.
///
/// # Errors
/// [`ModelError::OutOfRange`] for any method but [`Method::Rk45`] (exact
/// modal superposition solves only the linearised equations; verlet and
/// newmark here assume a constant M) or bad RK options;
/// [`crate::error::NumericError::Integration`] if M(q) stops being positive
/// definite or a force is not finite.
pub fn integrate_nonlinear(
    dynamics: &mut crate::lagrange::NonlinearDynamics,
    method: Method,
    x0: &[f64],
    v0: &[f64],
    grid: TimeGrid,
) -> Result<(Trajectory, RunStats)> {
    match method {
        Method::Rk45(opts) => {
            let (mut tr, stats) = rk45::run_system(dynamics, x0, v0, grid, opts)?;
            sample_accelerations(dynamics, &mut tr)?;
            Ok((tr, stats))
        }
        other => Err(ModelError::OutOfRange {
            field: "method".into(),
            value: other.name().into(),
            allowed: "rk45 for the nonlinear equations (exact solves only the linearised ones; verlet and newmark assume a constant mass matrix)".into(),
        }
        .into()),
    }
}

/// Fills the accelerations of every sample from its x and v, in parallel
/// pieces of [`SAMPLE_PIECE`] samples (one copy of the dynamics each).
fn sample_accelerations(
    dynamics: &crate::lagrange::NonlinearDynamics,
    tr: &mut Trajectory,
) -> Result<()> {
    use rayon::prelude::*;
    let n = dynamics.dof();
    let dt = tr.grid.dt_s;
    tr.pieces_mut(SAMPLE_PIECE)
        .into_par_iter()
        .enumerate()
        .try_for_each(|(c, mut piece)| {
            let mut d = dynamics.clone();
            let (mut x, mut v, mut a) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            for k in 0..piece[0].len() {
                for j in 0..n {
                    x[j] = piece[j][k];
                    v[j] = piece[n + j][k];
                }
                let t = (c * SAMPLE_PIECE + k) as f64 * dt;
                d.acceleration(t, &x, &v, &mut a)?;
                for j in 0..n {
                    piece[2 * n + j][k] = a[j];
                }
            }
            Ok(())
        })
}

/// Samples per parallel piece of [`sample_accelerations`].
const SAMPLE_PIECE: usize = 2048;

/// Integrates `dynamics` numerically (any method but [`Method::Exact`]).
///
/// # Errors
/// [`ModelError::OutOfRange`] if `method` is [`Method::Exact`] (which needs a
/// modal solution: use [`simulate`]) or the RK options are invalid.
pub fn integrate(
    dynamics: &LinearDynamics,
    method: Method,
    x0: &[f64],
    v0: &[f64],
    grid: TimeGrid,
) -> Result<(Trajectory, RunStats)> {
    match method {
        Method::Exact => Err(ModelError::OutOfRange {
            field: "method".into(),
            value: "exact".into(),
            allowed: "verlet, newmark or rk45 for numerical integration".into(),
        }
        .into()),
        Method::Verlet => verlet::run(dynamics, x0, v0, grid),
        Method::Newmark => newmark::run(dynamics, x0, v0, grid),
        Method::Rk45(opts) => rk45::run(dynamics, x0, v0, grid, opts),
    }
}
