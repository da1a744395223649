//! The map engine: the per-cell solver of a two-parameter study and its
//! plan, shared by the grid (rows in parallel chunks) and the coalescence
//! search.
//!
//! An [`Engine`] is prepared once per map:
//!
//! - [`assembly`]: M and K as functions of the two swept parameters, with
//!   the loop-invariant part summed once (every model works);
//! - [`pencil`]: the eigenvalues of K φ = λ M φ at a cell without
//!   allocating — Cholesky reduction C = L⁻¹KL⁻ᵀ and Jacobi (or faer past
//!   `JACOBI_MAX_DOF`), the 3 × 3 closed form for n = 3, and the closed form
//!   of the characteristic polynomial for n = 2 ([`MapPath::ClosedForm2Dof`],
//!   picked automatically);
//! - [`rows`]: the row-wise plan — elements tabulated per column or per
//!   row, the upper entries of M, K (and C when M is constant) built for a
//!   whole row as arrays, then solved by the row kernels of
//!   `super::kernels`. Any cell that fails a check sends the row back to the
//!   per-cell path, which reports the error exactly;
//! - [`damped`]: the cells of damped quantities (ζ₁, ζ₂, damped T_b), which
//!   take the full damped modal analysis per cell on top of the undamped
//!   row (whose gap they keep).
//!
//! Every cell applies the rules of [`super::cell`] and `crate::rules`.
//! Units: parameters SI, eigenvalues λ = k² = ω² in rad²/s².

pub(crate) mod assembly;
mod damped;
pub(crate) mod pencil;
mod row_solve;
pub(crate) mod rows;

use self::assembly::{Parametric, Scratch};
use self::pencil::Pencil;
use self::rows::{RowBuf, RowPlan};
use super::cell::{cell_value, Quantity};
use super::range::ParamRange;
use crate::error::{Error, Result};
use crate::model::Model;
use crate::units::{AngleCount, FrequencyUnit};
use serde::Serialize;

/// How the cells are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MapPath {
    /// Closed form of A k⁴ − B k² + C = 0 (n = 2 only).
    #[serde(rename = "closed-form-2dof")]
    ClosedForm2Dof,
    /// Cholesky reduction and a symmetric eigensolver (any n ≥ 2).
    General,
}

/// The prepared solver of one map.
#[derive(Debug, Clone)]
pub(crate) struct Engine<'m> {
    pub(crate) sys: Parametric<'m>,
    pub(crate) x: ParamRange,
    pub(crate) y: ParamRange,
    pub(crate) xs: Vec<f64>,
    pub(crate) ys: Vec<f64>,
    pub(crate) quantity: Quantity,
    /// The unit of a frequency quantity's cells (`None` for the others).
    pub(crate) unit: Option<FrequencyUnit>,
    pub(crate) path: MapPath,
    /// M factored once when it does not depend on x or y.
    pencil: Option<Pencil>,
    /// λ_min(M) when M is constant and n = 2.
    mass_min: Option<f64>,
    /// The row-wise plan, when the model can be tabulated.
    plan: Option<RowPlan<'m>>,
}

/// Per-thread buffers of the per-cell path.
pub(crate) struct Workspace {
    pub(crate) scratch: Scratch,
    pub(crate) m: Vec<f64>,
    pub(crate) k: Vec<f64>,
    ev: Vec<f64>,
    pencil: Pencil,
}

impl<'m> Engine<'m> {
    /// Prepares the engine of `quantity` over `x` × `y` (validated by the caller).
    ///
    /// # Errors
    /// The model's errors for the parts that do not depend on x and y, and
    /// those of M when it is constant.
    pub(crate) fn new(
        model: &'m Model,
        x: ParamRange,
        y: ParamRange,
        quantity: Quantity,
    ) -> Result<Self> {
        let sys = Parametric::new(model, &[x.index(), y.index()])?;
        let mut e = Self {
            sys,
            xs: x.values(),
            ys: y.values(),
            x,
            y,
            quantity,
            unit: quantity.frequency_unit(),
            path: MapPath::General,
            pencil: None,
            mass_min: None,
            plan: None,
        };
        if e.sys.mass_constant() {
            let n = e.sys.dof();
            let mut ws = e.workspace();
            e.sys
                .assemble(&[e.xs[0], e.ys[0]], &mut ws.scratch, &mut ws.m, &mut ws.k)?;
            let mut pencil = Pencil::new(n);
            pencil.set_mass(&ws.m)?;
            e.pencil = Some(pencil);
            if n == 2 {
                e.mass_min = Some(pencil::check_mass_2x2(&ws.m)?);
            }
        }
        let linv = e.pencil.as_ref().map(Pencil::cholesky_inverse);
        let plan = RowPlan::new(&e.sys, &e.xs, &e.ys, linv.as_deref(), &|x, y| {
            e.point_name(x, y)
        })?;
        e.plan = plan;
        let path = if model.dof() == 2 {
            MapPath::ClosedForm2Dof
        } else {
            MapPath::General
        };
        Ok(e.with_path(path))
    }

    /// Forces a path; [`MapPath::ClosedForm2Dof`] is ignored unless n = 2.
    pub(crate) fn with_path(mut self, path: MapPath) -> Self {
        self.path = if self.sys.dof() == 2 {
            path
        } else {
            MapPath::General
        };
        self
    }

    /// `x = …, y = …` for messages (either may be absent).
    pub(crate) fn point_name(&self, x: Option<f64>, y: Option<f64>) -> String {
        let mut parts = Vec::new();
        if let Some(x) = x {
            parts.push(format!(
                "{} = {} {}",
                self.x.parameter(),
                crate::error::Shown(x),
                self.x.unit()
            ));
        }
        if let Some(y) = y {
            parts.push(format!(
                "{} = {} {}",
                self.y.parameter(),
                crate::error::Shown(y),
                self.y.unit()
            ));
        }
        parts.join(", ")
    }

    /// Fresh per-thread buffers.
    pub(crate) fn workspace(&self) -> Workspace {
        let n = self.sys.dof();
        Workspace {
            scratch: self.sys.scratch(),
            m: vec![0.0; n * n],
            k: vec![0.0; n * n],
            ev: vec![0.0; n],
            pencil: self.pencil.clone().unwrap_or_else(|| Pencil::new(n)),
        }
    }

    /// Fresh row buffers, when the model has a row-wise plan.
    pub(crate) fn row_buffer(&self) -> Option<RowBuf> {
        self.plan
            .as_ref()
            .map(|p| p.buffer(&self.sys, self.xs.len()))
    }

    /// The two lowest eigenvalues k²₁ ≤ k²₂ (rad²/s²) at (x, y).
    ///
    /// # Errors
    /// Any error at the cell, wrapped in [`Error::AtPoint`].
    pub(crate) fn eigenvalues_at(&self, x: f64, y: f64, ws: &mut Workspace) -> Result<[f64; 2]> {
        let run = |ws: &mut Workspace| -> Result<[f64; 2]> {
            self.sys
                .assemble(&[x, y], &mut ws.scratch, &mut ws.m, &mut ws.k)?;
            match self.path {
                MapPath::ClosedForm2Dof => pencil::closed_form(&ws.m, &ws.k, self.mass_min),
                MapPath::General => {
                    if self.pencil.is_none() {
                        ws.pencil.set_mass(&ws.m)?;
                    }
                    ws.pencil.eigenvalues(&ws.k, &mut ws.ev)?;
                    Ok([ws.ev[0], ws.ev[1]])
                }
            }
        };
        run(ws).map_err(|e| self.at_point(x, y, e))
    }

    /// `e` as the error at cell (x, y).
    fn at_point(&self, x: f64, y: f64, e: Error) -> Error {
        Error::AtPoint {
            point: self.point_name(Some(x), Some(y)),
            cause: Box::new(e),
        }
    }

    /// Computes row `i` into `vrow` (values) and `grow` (squared relative
    /// gaps): row-wise when there is a plan and every cell passes its
    /// checks, else cell by cell (which reports any error exactly).
    ///
    /// # Errors
    /// Any error at a cell, wrapped in [`Error::AtPoint`].
    pub(crate) fn row(
        &self,
        i: usize,
        vrow: &mut [f64],
        grow: &mut [f64],
        ws: &mut Workspace,
        rb: &mut Option<RowBuf>,
    ) -> Result<()> {
        let y = self.ys[i];
        self.undamped_row(i, vrow, grow, ws, rb)?;
        // The kernels give ω in rad/s: other units are converted once here.
        if let Some(unit) = self.unit.filter(|&u| u != FrequencyUnit::RadPerS) {
            for v in vrow.iter_mut() {
                *v = unit.convert(*v, AngleCount::Radians);
            }
        }
        if self.quantity.is_damped() {
            let mut params = self.sys.base.clone();
            params[self.sys.swept[1]] = y;
            for (j, &x) in self.xs.iter().enumerate() {
                params[self.sys.swept[0]] = x;
                vrow[j] = damped::damped_value(self.sys.model(), &params, self.quantity)
                    .map_err(|e| self.at_point(x, y, e))?;
            }
        }
        Ok(())
    }

    /// [`Engine::row`] of the undamped kernels (`Quantity::kernel`).
    fn undamped_row(
        &self,
        i: usize,
        vrow: &mut [f64],
        grow: &mut [f64],
        ws: &mut Workspace,
        rb: &mut Option<RowBuf>,
    ) -> Result<()> {
        let y = self.ys[i];
        let kernel = self.quantity.kernel();
        if let (Some(plan), Some(rb)) = (&self.plan, rb.as_mut()) {
            let reduced = self.path == MapPath::General;
            let point = |x, y| self.point_name(x, y);
            plan.fill(i, y, &self.xs, rb, reduced, &point)?;
            let bad = match self.path {
                MapPath::ClosedForm2Dof => {
                    plan.closed_form_row(kernel, self.mass_min, rb, vrow, grow)
                }
                MapPath::General => {
                    let mass_min = self.pencil.as_ref().map(Pencil::mass_min);
                    plan.general_row(kernel, &mut ws.pencil, mass_min, rb, vrow, grow)
                }
            };
            if !bad {
                return Ok(());
            }
        }
        for (j, &x) in self.xs.iter().enumerate() {
            (vrow[j], grow[j]) = cell_value(kernel, self.eigenvalues_at(x, y, ws)?);
        }
        Ok(())
    }
}
