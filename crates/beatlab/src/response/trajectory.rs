//! Sampled motion on a uniform time grid tₖ = k·Δt, k = 0 … N−1.
//!
//! Displacements x (m or rad), velocities v (m/s or rad/s) and accelerations
//! a (m/s² or rad/s²) are stored sample-major: coordinate j of sample k is at
//! `k·n + j`. Energies follow from the system matrices:
//! T = ½ vᵀ M v, U = ½ xᵀ K x, E = T + U (J).

use crate::error::{Error, Result};
use crate::linalg::{dot, Matrix};
use serde::Serialize;

/// The largest number of samples × coordinates a trajectory may hold
/// (each value is stored three times, 8 bytes each: 1.2 GB at the cap).
pub const MAX_VALUES: usize = 50_000_000;

/// A uniform time grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeGrid {
    /// Step Δt, s.
    pub dt_s: f64,
    /// Number of samples N (t = 0 … (N−1)·Δt).
    pub samples: usize,
}

impl TimeGrid {
    /// The grid 0, Δt, …, up to and including `duration_s` (within 1e-9·Δt).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] if Δt ≤ 0, duration ≤ 0, either is non-finite,
    /// or N·n exceeds [`MAX_VALUES`] for `dof` coordinates.
    pub fn new(duration_s: f64, dt_s: f64, dof: usize) -> Result<Self> {
        let bad = |field: &str, v: f64, allowed: &str| Error::OutOfRange {
            field: field.into(),
            value: format!("{v}"),
            allowed: allowed.into(),
        };
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(bad("dt", dt_s, "a finite time step > 0 s"));
        }
        if !(duration_s.is_finite() && duration_s > 0.0) {
            return Err(bad("duration", duration_s, "a finite duration > 0 s"));
        }
        let steps = (duration_s / dt_s + 1e-9).floor();
        if steps < 1.0 {
            return Err(bad(
                "duration",
                duration_s,
                &format!("at least one step dt = {dt_s} s"),
            ));
        }
        let cap = MAX_VALUES / dof.max(1);
        if steps + 1.0 > cap as f64 {
            return Err(Error::OutOfRange {
                field: "duration/dt".into(),
                value: format!("{} samples", steps + 1.0),
                allowed: format!("at most {cap} samples for {dof} coordinates ({MAX_VALUES} values); lengthen dt or shorten duration"),
            });
        }
        Ok(Self {
            dt_s,
            samples: steps as usize + 1,
        })
    }

    /// tₖ = k·Δt, s.
    pub fn time(&self, k: usize) -> f64 {
        k as f64 * self.dt_s
    }
}

/// x, v, a at every sample of a [`TimeGrid`].
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// The grid.
    pub grid: TimeGrid,
    /// Number of coordinates n.
    pub dof: usize,
    /// Displacements, sample-major.
    pub x: Vec<f64>,
    /// Velocities, sample-major.
    pub v: Vec<f64>,
    /// Accelerations, sample-major.
    pub a: Vec<f64>,
}

impl Trajectory {
    /// A zero trajectory for `dof` coordinates on `grid`.
    pub fn zeros(grid: TimeGrid, dof: usize) -> Self {
        let len = grid.samples * dof;
        Self {
            grid,
            dof,
            x: vec![0.0; len],
            v: vec![0.0; len],
            a: vec![0.0; len],
        }
    }

    /// Coordinate j's displacement history.
    pub fn x_of(&self, j: usize) -> Vec<f64> {
        self.x.iter().skip(j).step_by(self.dof).copied().collect()
    }

    /// Coordinate j's velocity history.
    pub fn v_of(&self, j: usize) -> Vec<f64> {
        self.v.iter().skip(j).step_by(self.dof).copied().collect()
    }

    /// Coordinate j's acceleration history.
    pub fn a_of(&self, j: usize) -> Vec<f64> {
        self.a.iter().skip(j).step_by(self.dof).copied().collect()
    }

    /// Largest |x| over all samples and coordinates, m.
    pub fn max_abs_x(&self) -> f64 {
        self.x.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// max |x − x_ref| / max |x_ref| over all samples and coordinates.
    ///
    /// # Panics
    /// If the trajectories have different shapes.
    pub fn max_relative_error(&self, reference: &Trajectory) -> f64 {
        assert_eq!(
            self.x.len(),
            reference.x.len(),
            "trajectories differ in shape"
        );
        let err = self
            .x
            .iter()
            .zip(&reference.x)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let scale = reference.max_abs_x();
        if scale > 0.0 {
            err / scale
        } else {
            err
        }
    }
}

/// T(t), U(t), E(t) and the energy drift of a trajectory.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnergyHistory {
    /// Kinetic energy ½vᵀMv per sample, J.
    #[serde(skip)]
    pub kinetic_j: Vec<f64>,
    /// Potential energy ½xᵀKx per sample, J.
    #[serde(skip)]
    pub potential_j: Vec<f64>,
    /// E = T + U at t = 0, J.
    pub initial_j: f64,
    /// max |E − E₀| / E₀ (0 when E₀ = 0).
    pub max_relative_drift: f64,
}

impl EnergyHistory {
    /// Energies of `traj` for mass matrix `m` and stiffness matrix `k`.
    pub fn new(traj: &Trajectory, m: &Matrix, k: &Matrix) -> Self {
        let n = traj.dof;
        let mut kinetic = Vec::with_capacity(traj.grid.samples);
        let mut potential = Vec::with_capacity(traj.grid.samples);
        let mut tmp = vec![0.0; n];
        for s in 0..traj.grid.samples {
            let (x, v) = (&traj.x[s * n..(s + 1) * n], &traj.v[s * n..(s + 1) * n]);
            kinetic.push(0.5 * quad(m, v, &mut tmp));
            potential.push(0.5 * quad(k, x, &mut tmp));
        }
        let e0 =
            kinetic.first().copied().unwrap_or(0.0) + potential.first().copied().unwrap_or(0.0);
        let drift = kinetic
            .iter()
            .zip(&potential)
            .fold(0.0f64, |d, (t, u)| d.max((t + u - e0).abs()));
        let max_relative_drift = if e0 > 0.0 { drift / e0 } else { drift };
        Self {
            kinetic_j: kinetic,
            potential_j: potential,
            initial_j: e0,
            max_relative_drift,
        }
    }

    /// E = T + U per sample, J.
    pub fn total_j(&self) -> Vec<f64> {
        self.kinetic_j
            .iter()
            .zip(&self.potential_j)
            .map(|(t, u)| t + u)
            .collect()
    }
}

/// zᵀ A z using `tmp` as scratch.
fn quad(a: &Matrix, z: &[f64], tmp: &mut [f64]) -> f64 {
    for (i, t) in tmp.iter_mut().enumerate() {
        *t = dot(a.row(i), z);
    }
    dot(z, tmp)
}
