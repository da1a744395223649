//! Sampled motion on a uniform time grid tₖ = k·Δt, k = 0 … N−1.
//!
//! Displacements x (m or rad), velocities v (m/s or rad/s) and accelerations
//! a (m/s² or rad/s²) are stored coordinate-major: coordinate j of sample k
//! is at `j·N + k`. Energies follow from the system matrices:
//! T = ½ vᵀ M v, U = ½ xᵀ K x, E = T + U (J), and the energy at each
//! coordinate ([`coordinate_energies`])
//! E_i = ½ v_i (M v)_i + ½ x_i (K x)_i, each coupling term shared equally
//! between its two coordinates, so that Σ_i E_i = E exactly (in exact
//! arithmetic; to a few ε·n·max_i |terms| in floating point).

use crate::error::{Error, ModelError, Result};
use crate::linalg::Matrix;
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
    /// [`ModelError::OutOfRange`] if Δt ≤ 0, duration ≤ 0, either is non-finite,
    /// or N·n exceeds [`MAX_VALUES`] for `dof` coordinates.
    pub fn new(duration_s: f64, dt_s: f64, dof: usize) -> Result<Self> {
        let bad = |field: &str, v: f64, allowed: &str| -> Error {
            ModelError::OutOfRange {
                field: field.into(),
                value: crate::error::fmt_value(v),
                allowed: allowed.into(),
            }
            .into()
        };
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(bad("dt", dt_s, "a finite time step > 0 s"));
        }
        if !(duration_s.is_finite() && duration_s > 0.0) {
            return Err(bad("duration", duration_s, "a finite duration > 0 s"));
        }
        let steps = (duration_s / dt_s + 1e-9).floor();
        if steps < 1.0 {
            return Err(ModelError::OutOfRange {
                field: "dt".into(),
                value: crate::error::fmt_value(dt_s),
                allowed: format!(
                    "a step no longer than the duration {} s",
                    crate::error::Shown(duration_s)
                ),
            }
            .into());
        }
        let cap = MAX_VALUES / dof.max(1);
        if steps + 1.0 > cap as f64 {
            return Err(ModelError::OutOfRange {
                field: "duration/dt".into(),
                value: format!("{} samples", steps + 1.0),
                allowed: format!("at most {cap} samples for {dof} coordinates ({MAX_VALUES} values); lengthen dt or shorten duration"),
            }.into());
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

/// x, v, a at every sample of a [`TimeGrid`], stored coordinate-major: the
/// history of coordinate j is one contiguous slice ([`Trajectory::x`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// The grid.
    pub grid: TimeGrid,
    dof: usize,
    x: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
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

    /// Number of coordinates n.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Displacement history of coordinate j (m or rad).
    pub fn x(&self, j: usize) -> &[f64] {
        let n = self.grid.samples;
        &self.x[j * n..(j + 1) * n]
    }

    /// Velocity history of coordinate j (m/s or rad/s).
    pub fn v(&self, j: usize) -> &[f64] {
        let n = self.grid.samples;
        &self.v[j * n..(j + 1) * n]
    }

    /// Acceleration history of coordinate j (m/s² or rad/s²).
    pub fn a(&self, j: usize) -> &[f64] {
        let n = self.grid.samples;
        &self.a[j * n..(j + 1) * n]
    }

    /// The histories (x, v, a), each n × N row-major (row j = coordinate j,
    /// [`Trajectory::x`]), handed over without a copy.
    pub fn into_histories(self) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        (self.x, self.v, self.a)
    }

    /// The displacement, velocity and acceleration histories, coordinate-major
    /// (module doc), borrowed.
    pub fn histories(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.x, &self.v, &self.a)
    }

    /// Mutable histories (x, v, a) of coordinate j.
    pub fn columns_mut(&mut self, j: usize) -> (&mut [f64], &mut [f64], &mut [f64]) {
        let n = self.grid.samples;
        let r = j * n..(j + 1) * n;
        (
            &mut self.x[r.clone()],
            &mut self.v[r.clone()],
            &mut self.a[r],
        )
    }

    /// The histories cut into pieces of `len` samples (the last may be
    /// shorter), for filling in parallel: piece c holds the 3n slices
    /// x₁ … xₙ, v₁ … vₙ, a₁ … aₙ over samples c·len … .
    ///
    /// # Panics
    /// If `len` is 0.
    pub fn pieces_mut(&mut self, len: usize) -> Vec<Vec<&mut [f64]>> {
        assert!(len > 0, "pieces of 0 samples");
        let n = self.grid.samples;
        let mut pieces: Vec<Vec<&mut [f64]>> = (0..n.div_ceil(len))
            .map(|_| Vec::with_capacity(3 * self.dof))
            .collect();
        for buf in [&mut self.x, &mut self.v, &mut self.a] {
            for column in buf.chunks_mut(n.max(1)) {
                for (piece, part) in pieces.iter_mut().zip(column.chunks_mut(len)) {
                    piece.push(part);
                }
            }
        }
        pieces
    }

    /// Stores the state of sample k.
    pub fn set(&mut self, k: usize, x: &[f64], v: &[f64], a: &[f64]) {
        let n = self.grid.samples;
        for j in 0..self.dof {
            self.x[j * n + k] = x[j];
            self.v[j * n + k] = v[j];
            self.a[j * n + k] = a[j];
        }
    }

    /// Whether every stored value is finite.
    pub fn is_finite(&self) -> bool {
        [&self.x, &self.v, &self.a]
            .iter()
            .all(|c| c.iter().all(|v| v.is_finite()))
    }

    /// Largest |x| over all samples and coordinates.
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
        let kinetic = quadratic_history(m, |j| traj.v(j), traj.grid.samples);
        let potential = quadratic_history(k, |j| traj.x(j), traj.grid.samples);
        Self::from_parts(kinetic, potential)
    }

    /// From T and U per sample (J), e.g. of the nonlinear equations.
    pub fn from_parts(kinetic: Vec<f64>, potential: Vec<f64>) -> Self {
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

/// E_i(t) = ½ v_i (M v)_i + ½ x_i (K x)_i of every coordinate i of `traj`
/// (module doc), J: one history per coordinate, `traj`'s samples each
/// ([`coordinate_energies_of`] of its x and v).
///
/// # Errors
/// As [`coordinate_energies_of`] (an interruption).
///
/// # Panics
/// If `m` or `k` is not n × n for `traj`'s n coordinates.
pub fn coordinate_energies(traj: &Trajectory, m: &Matrix, k: &Matrix) -> Result<Vec<Vec<f64>>> {
    let (x, v, _) = traj.histories();
    coordinate_energies_of(x, v, traj.grid.samples, m, k)
}

/// Coordinates from which [`coordinate_energies_of`] computes its rows in
/// parallel: each row costs O(n·N) for a dense M and K, so a few coordinates
/// are cheaper on one thread than handed to the pool.
const PARALLEL_FROM_DOF: usize = 16;

/// E_i(t) = ½ v_i (M v)_i + ½ x_i (K x)_i (module doc), J, of the
/// coordinate-major histories `x` and `v` (coordinate j of sample k at
/// `j·samples + k`): one history per coordinate, `samples` each. Where a
/// coordinate's coupling terms outweigh its own (strong coupling, a
/// stiffness against the ground much smaller than to a neighbour) E_i can
/// dip below zero for a moment; the sum is the total energy. Each row sums
/// the terms of M, then those of K, in column order (the same bits on any
/// number of threads); a zero entry of M or K costs nothing, so a chain's
/// rows are O(N) each and a dense model's O(n·N).
///
/// # Errors
/// [`Error::Interrupted`] when [`crate::interrupt::request`] stops it
/// (checked once a coordinate, rows from [`PARALLEL_FROM_DOF`] on in
/// parallel).
///
/// # Panics
/// If `m` or `k` is not n × n, or `x` or `v` not n·`samples` long.
pub fn coordinate_energies_of(
    x: &[f64],
    v: &[f64],
    samples: usize,
    m: &Matrix,
    k: &Matrix,
) -> Result<Vec<Vec<f64>>> {
    use rayon::prelude::*;
    let n = m.dim();
    assert!(
        k.dim() == n && x.len() == n * samples && v.len() == n * samples,
        "coordinate_energies_of: M {n} × {n}, K {0} × {0}, x {1} and v {2} values for {samples} samples",
        k.dim(),
        x.len(),
        v.len()
    );
    fn history(z: &[f64], j: usize, samples: usize) -> &[f64] {
        &z[j * samples..(j + 1) * samples]
    }
    let row = |i: usize| -> Result<Vec<f64>> {
        crate::interrupt::check()?;
        let mut e = vec![0.0; samples];
        for (a, z) in [(m, v), (k, x)] {
            for j in 0..n {
                let w = 0.5 * a[(i, j)];
                if w == 0.0 {
                    continue;
                }
                for ((o, p), q) in e
                    .iter_mut()
                    .zip(history(z, i, samples))
                    .zip(history(z, j, samples))
                {
                    *o += w * p * q;
                }
            }
        }
        Ok(e)
    };
    if n >= PARALLEL_FROM_DOF {
        (0..n).into_par_iter().map(row).collect()
    } else {
        (0..n).map(row).collect()
    }
}

/// ½ z(t)ᵀ A z(t) for every sample, with z's histories given per coordinate.
fn quadratic_history<'a>(a: &Matrix, z: impl Fn(usize) -> &'a [f64], samples: usize) -> Vec<f64> {
    let n = a.dim();
    let mut out = vec![0.0; samples];
    for i in 0..n {
        for j in i..n {
            let w = if i == j { 0.5 * a[(i, i)] } else { a[(i, j)] };
            if w == 0.0 {
                continue;
            }
            let (zi, zj) = (z(i), z(j));
            for ((o, p), q) in out.iter_mut().zip(zi).zip(zj) {
                *o += w * p * q;
            }
        }
    }
    out
}
