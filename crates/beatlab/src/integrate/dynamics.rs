//! The right-hand side of M ẍ + C ẋ + K x = f(t).
//!
//! ẍ = M⁻¹(f(t) − C ẋ − K x). M⁻¹K, M⁻¹C and M⁻¹ are formed once from the
//! Cholesky factor of M, so one evaluation costs O(n²) multiply-adds.
//! Units: M kg, C N·s/m, K N/m, f N (or the rotational equivalents).

use super::SecondOrder;
use crate::error::{ModelError, NumericError, Result};
use crate::linalg::{dot, Cholesky, Matrix};
use crate::model::System;

/// A forcing function f(t) writing the generalised forces (N) into the slice.
pub type Forcing<'a> = Box<dyn Fn(f64, &mut [f64]) + Send + Sync + 'a>;

/// M, C, K and f(t) of a linear second-order system.
pub struct LinearDynamics<'a> {
    pub(crate) mass: Matrix,
    pub(crate) damping: Option<Matrix>,
    pub(crate) stiffness: Matrix,
    forcing: Option<Forcing<'a>>,
    pub(crate) mass_factor: Cholesky,
    minv_k: Matrix,
    minv_c: Option<Matrix>,
}

impl std::fmt::Debug for LinearDynamics<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LinearDynamics")
            .field("dof", &self.dof())
            .field("damped", &self.damping.is_some())
            .field("forced", &self.forcing.is_some())
            .finish()
    }
}

impl<'a> LinearDynamics<'a> {
    /// Undamped, unforced dynamics of an assembled system (C = 0, f = 0).
    ///
    /// # Errors
    /// [`NumericError::MassNotPositiveDefinite`] (cannot happen for a validated [`System`]).
    pub fn new(system: &System) -> Result<Self> {
        let mass_factor =
            Cholesky::new(&system.mass_matrix).ok_or(NumericError::MassNotPositiveDefinite {
                min_eigenvalue: f64::NAN,
            })?;
        let minv_k = mass_factor.solve_matrix(&system.stiffness_matrix);
        Ok(Self {
            mass: system.mass_matrix.clone(),
            damping: None,
            stiffness: system.stiffness_matrix.clone(),
            forcing: None,
            mass_factor,
            minv_k,
            minv_c: None,
        })
    }

    /// Adds a viscous damping matrix C (N·s/m), symmetric of size n.
    ///
    /// # Errors
    /// [`ModelError::WrongLength`] for a wrong size.
    pub fn with_damping(mut self, c: Matrix) -> Result<Self> {
        if c.dim() != self.dof() {
            return Err(ModelError::WrongLength {
                field: "damping matrix".into(),
                what: "rows",
                found: c.dim(),
                expected: self.dof(),
            }
            .into());
        }
        self.minv_c = Some(self.mass_factor.solve_matrix(&c));
        self.damping = Some(c);
        Ok(self)
    }

    /// Adds a forcing f(t) (N).
    pub fn with_forcing(mut self, f: Forcing<'a>) -> Self {
        self.forcing = Some(f);
        self
    }

    /// Number of coordinates.
    pub fn dof(&self) -> usize {
        self.mass.dim()
    }

    /// Writes f(t) into `out` (zeros when unforced).
    pub(crate) fn force(&self, t: f64, out: &mut [f64]) {
        out.fill(0.0);
        if let Some(f) = &self.forcing {
            f(t, out);
        }
    }

    /// Whether f(t) is present.
    pub(crate) fn forced(&self) -> bool {
        self.forcing.is_some()
    }

    /// The right-hand side for the integrators, with its scratch space.
    pub(crate) fn rhs(&self) -> LinearRhs<'_, 'a> {
        LinearRhs {
            d: self,
            scratch: vec![0.0; self.dof()],
        }
    }

    /// ẍ = M⁻¹(f − Cv − Kx) into `out`; `scratch` has length n.
    pub(crate) fn acceleration(
        &self,
        t: f64,
        x: &[f64],
        v: &[f64],
        out: &mut [f64],
        scratch: &mut [f64],
    ) {
        let n = self.dof();
        if self.forced() {
            self.force(t, scratch);
            self.mass_factor.solve_in_place(scratch);
        } else {
            scratch.fill(0.0);
        }
        for i in 0..n {
            let mut ai = scratch[i] - dot(self.minv_k.row(i), x);
            if let Some(mc) = &self.minv_c {
                ai -= dot(mc.row(i), v);
            }
            out[i] = ai;
        }
    }
}

/// [`LinearDynamics`] as a [`SecondOrder`] system.
pub(crate) struct LinearRhs<'d, 'a> {
    d: &'d LinearDynamics<'a>,
    scratch: Vec<f64>,
}

impl SecondOrder for LinearRhs<'_, '_> {
    fn dof(&self) -> usize {
        self.d.dof()
    }

    fn acceleration(&mut self, t: f64, x: &[f64], v: &[f64], out: &mut [f64]) -> Result<()> {
        self.d.acceleration(t, x, v, out, &mut self.scratch);
        Ok(())
    }
}

impl SecondOrder for crate::lagrange::NonlinearDynamics {
    fn dof(&self) -> usize {
        crate::lagrange::NonlinearDynamics::dof(self)
    }

    fn acceleration(&mut self, t: f64, x: &[f64], v: &[f64], out: &mut [f64]) -> Result<()> {
        crate::lagrange::NonlinearDynamics::acceleration(self, t, x, v, out)
    }

    // `integrate_nonlinear` evaluates them afterwards, in parallel.
    const ACCELERATION_AT_SAMPLES: bool = false;
}
