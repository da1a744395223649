//! The quantities of a tolerance study at a list of parameter vectors, by
//! the map engine's allocation-free kernels: the fast path for the many
//! points of a Monte Carlo run and of a worst-case search.
//!
//! At a point p (the toleranced parameters; the others at the model's
//! values) the quantities are
//!
//! ```text
//! f_i = √λ_i / 2π   (Hz, i = 1…n, ascending)      T_b = 2π/(ω₂ − ω₁)   (s, n ≥ 2; +∞ when degenerate)
//! ```
//!
//! with λ_i the eigenvalues of K(p) φ = λ M(p) φ. Assembly: the map engine's
//! [`Parametric`] with the toleranced parameters free (the static part of M
//! and K summed once; only their terms evaluated per point). Eigenvalues:
//! n = 2 the closed form of the characteristic polynomial (the formula
//! `modes` cross-checks its solver with); n ≥ 3 the [`Pencil`] (Cholesky
//! reduction, the 3 × 3 closed form, Jacobi or faer), M factored once when
//! no toleranced parameter enters it. Self-checks per point, those of a map
//! cell (`crate::rules`): M positive definite with κ(M) ≤ 1e12, no
//! eigenvalue below −τ₀ or NaN, |λ| ≤ τ₀ a rigid-body zero. T_b's degenerate
//! rule is [`crate::modal::is_degenerate`]; Δω by
//! [`crate::modal::omega_difference`] (no cancellation).
//!
//! # Errors
//! The assembly's and the checks' errors, wrapped in [`crate::Error::AtPoint`]
//! naming the parameter values. Models with file matrices too large for the
//! dense path are refused by [`Parametric::new`].

use super::spec::ResolvedTolerance;
use crate::error::{Error, Result, Shown};
use crate::modal::{is_degenerate, omega_difference};
use crate::model::Model;
use crate::study::engine::assembly::{Parametric, Scratch};
use crate::study::engine::pencil::{self, Pencil};
use std::f64::consts::PI;

/// The prepared solver of a tolerance study's points.
#[derive(Debug, Clone)]
pub struct PointEngine<'m> {
    sys: Parametric<'m>,
    names: Vec<String>,
    units: Vec<String>,
    /// M factored (and checked) once when no toleranced parameter enters it.
    pencil: Option<Pencil>,
    /// λ_min(M) when M is constant and n = 2.
    mass_min: Option<f64>,
}

/// Per-thread buffers of [`PointEngine`].
#[derive(Debug, Clone)]
pub struct PointWorkspace {
    scratch: Scratch,
    m: Vec<f64>,
    k: Vec<f64>,
    ev: Vec<f64>,
    pencil: Pencil,
}

impl<'m> PointEngine<'m> {
    /// Prepares the points of `model` with the parameters of `tolerances` free.
    ///
    /// # Errors
    /// The model's errors for its static part; those of a constant M, at
    /// the nominal point.
    pub fn new(model: &'m Model, tolerances: &[ResolvedTolerance]) -> Result<Self> {
        let index: Vec<usize> = tolerances.iter().map(|t| t.index).collect();
        let sys = Parametric::new(model, &index)?;
        let mut e = Self {
            sys,
            names: tolerances.iter().map(|t| t.parameter.clone()).collect(),
            units: tolerances.iter().map(|t| t.unit.clone()).collect(),
            pencil: None,
            mass_min: None,
        };
        if e.sys.mass_constant() {
            let nominal: Vec<f64> = tolerances.iter().map(|t| t.nominal_si).collect();
            let n = e.dof();
            let mut ws = e.workspace();
            let mut prepare = || -> Result<()> {
                e.sys
                    .assemble(&nominal, &mut ws.scratch, &mut ws.m, &mut ws.k)?;
                let mut p = Pencil::new(n);
                p.set_mass(&ws.m)?;
                if n == 2 {
                    e.mass_min = Some(pencil::check_mass_2x2(&ws.m)?);
                }
                e.pencil = Some(p);
                Ok(())
            };
            prepare().map_err(|err| e.at_point(&nominal, err))?;
        }
        Ok(e)
    }

    /// Degrees of freedom n.
    pub fn dof(&self) -> usize {
        self.sys.dof()
    }

    /// The assembly (for the batched path, `batch.rs`).
    pub(crate) fn parametric(&self) -> &Parametric<'m> {
        &self.sys
    }

    /// λ_min(M) when M is constant, checked, and n = 2.
    pub(crate) fn mass_min_2x2(&self) -> Option<f64> {
        self.mass_min
    }

    /// Quantities per point: n frequencies, and T_b when n ≥ 2.
    pub fn quantities(&self) -> usize {
        let n = self.dof();
        n + usize::from(n >= 2)
    }

    /// Fresh per-thread buffers.
    pub fn workspace(&self) -> PointWorkspace {
        let n = self.dof();
        PointWorkspace {
            scratch: self.sys.scratch(),
            m: vec![0.0; n * n],
            k: vec![0.0; n * n],
            ev: vec![0.0; n],
            pencil: self.pencil.clone().unwrap_or_else(|| Pencil::new(n)),
        }
    }

    /// The n eigenvalues λ_i (rad²/s², ascending) at `at` (SI, one per
    /// toleranced parameter), left in the workspace and returned.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn eigenvalues<'w>(&self, at: &[f64], ws: &'w mut PointWorkspace) -> Result<&'w [f64]> {
        self.solve(at, ws).map_err(|e| self.at_point(at, e))?;
        Ok(&ws.ev)
    }

    fn solve(&self, at: &[f64], ws: &mut PointWorkspace) -> Result<()> {
        self.sys
            .assemble(at, &mut ws.scratch, &mut ws.m, &mut ws.k)?;
        if self.dof() == 2 {
            ws.ev
                .copy_from_slice(&pencil::closed_form(&ws.m, &ws.k, self.mass_min)?);
            return Ok(());
        }
        if self.pencil.is_none() {
            ws.pencil.set_mass(&ws.m)?;
        }
        ws.pencil.eigenvalues(&ws.k, &mut ws.ev)
    }

    /// The quantities (f_1 … f_n in Hz, then T_b in s when n ≥ 2; +∞ when
    /// degenerate) at `at`, into `out` (length [`PointEngine::quantities`]).
    ///
    /// # Errors
    /// See the module documentation.
    pub fn evaluate(&self, at: &[f64], ws: &mut PointWorkspace, out: &mut [f64]) -> Result<()> {
        let ev = self.eigenvalues(at, ws)?;
        quantities_of(ev, out);
        Ok(())
    }

    /// `e` as the error at the point `at`.
    pub(crate) fn at_point(&self, at: &[f64], e: Error) -> Error {
        let point = self
            .names
            .iter()
            .zip(&self.units)
            .zip(at)
            .map(|((n, u), v)| format!("{n} = {} {u}", Shown(*v)))
            .collect::<Vec<_>>()
            .join(", ");
        Error::AtPoint {
            point,
            cause: Box::new(e),
        }
    }
}

/// f_i = √λ_i/2π (Hz) and T_b = 2π/(ω₂ − ω₁) (s, +∞ when degenerate) of
/// ascending eigenvalues `ev`, into `out`.
#[inline]
pub fn quantities_of(ev: &[f64], out: &mut [f64]) {
    for (o, l) in out.iter_mut().zip(ev) {
        *o = l.sqrt() / (2.0 * PI);
    }
    if ev.len() >= 2 {
        out[ev.len()] = beat_period_s(ev[0], ev[1]);
    }
}

/// T_b of eigenvalues k²₁ ≤ k²₂ (s), +∞ when the pair is degenerate.
#[inline]
pub fn beat_period_s(k2_lo: f64, k2_hi: f64) -> f64 {
    let diff = omega_difference(k2_lo, k2_hi);
    if is_degenerate(diff, k2_lo.sqrt(), k2_hi.sqrt()) {
        f64::INFINITY
    } else {
        2.0 * PI / diff
    }
}
