//! Assembly of M and K from a model's elements and direct matrices at
//! given parameter values, with the checks that each value is finite and
//! each inertia positive and spring non-negative.
//!
//! The checks and the names their messages give (`[[spring]] s2: value`,
//! `[[spring]] s2: stretch.x1`, `stiffness_matrix[1][2]`) are defined here
//! once, for the dense and sparse assemblies and for the sweeps' parametric
//! one ([`element_value`], [`Model::coefficient`], [`finite_or`]); a name is
//! formatted only when a check fails, so the loops over the elements of a
//! large model format nothing.

use super::{kind_section, map_key, matrix_key, ElementKind, MatrixRole, Model, System};
use crate::error::{ModelError, Result};

impl Model {
    /// Assembles and validates M and K at the current parameter values.
    ///
    /// # Errors
    /// See [`System::new`], plus non-positive inertia, negative springs and
    /// non-finite values, each naming the element.
    pub fn assemble(&self) -> Result<System> {
        let params = self.parameter_values();
        let (mut m, mut k) = self.assemble_elements(&params)?;
        let q = match &self.energies {
            Some(e) => {
                let q = e.equilibrium(&params, k.as_slice())?;
                e.add_linearised(&params, &q, m.as_mut_slice(), k.as_mut_slice());
                Some(q)
            }
            None => None,
        };
        System::new(self.coordinates.to_vec(), m, k)
            .map_err(|e| self.explain_unstable(e, q.as_deref()))
    }

    /// Assembles M and K for the given parameter values (indexed as
    /// [`Model::parameters`]) without the definiteness checks of [`System::new`]:
    /// the fast path of sweeps, whose modal solve checks the eigenvalues itself.
    /// Energy expressions are linearised about their equilibrium at `params`
    /// (re-solved when it is solved).
    ///
    /// # Errors
    /// Non-finite values, non-positive inertia, negative springs; the
    /// equilibrium's errors.
    pub fn assemble_with(
        &self,
        params: &[f64],
    ) -> Result<(crate::linalg::Matrix, crate::linalg::Matrix)> {
        let (mut m, mut k) = self.assemble_elements(params)?;
        if let Some(e) = &self.energies {
            let q = e.equilibrium(params, k.as_slice())?;
            e.add_linearised(params, &q, m.as_mut_slice(), k.as_mut_slice());
        }
        Ok((m, k))
    }

    /// M_el and K_el of the elements and direct matrices alone.
    ///
    /// # Errors
    /// As [`Model::assemble_with`], without the equilibrium's.
    pub(crate) fn assemble_elements(
        &self,
        params: &[f64],
    ) -> Result<(crate::linalg::Matrix, crate::linalg::Matrix)> {
        self.check_dense("assembling M and K")?;
        let n = self.dof();
        let mut m = crate::linalg::Matrix::zeros(n);
        let mut k = crate::linalg::Matrix::zeros(n);
        self.add_file_matrix(MatrixRole::Mass, &mut m);
        self.add_file_matrix(MatrixRole::Stiffness, &mut k);
        for (kind, rows) in [
            (ElementKind::Inertia, &self.mass_matrix),
            (ElementKind::Spring, &self.stiffness_matrix),
        ] {
            let Some(rows) = rows else { continue };
            let target = if kind == ElementKind::Inertia {
                &mut m
            } else {
                &mut k
            };
            for (i, row) in rows.iter().enumerate() {
                for (j, e) in row.iter().enumerate() {
                    let v = finite_or(e.eval(params), || entry_field(kind, i, j))?;
                    target[(i, j)] += v;
                }
            }
        }
        let mut g = Vec::with_capacity(n);
        for el in &self.elements {
            let value = element_value(el, params)?;
            g.clear();
            for (idx, coef) in &el.map {
                g.push((*idx, self.coefficient(el, *idx, coef.eval(params))?));
            }
            let target = if el.kind == ElementKind::Inertia {
                &mut m
            } else {
                &mut k
            };
            target.add_rank_one(value, &g);
        }
        Ok((m, k))
    }

    /// Coefficient `v` of coordinate `idx` in `el`'s map, checked finite
    /// (the message names `[[spring]] label: stretch.x2`).
    pub(crate) fn coefficient(&self, el: &super::Element, idx: usize, v: f64) -> Result<f64> {
        finite_or(v, || {
            format!(
                "{}: {}.{}",
                section(el),
                map_key(el.kind),
                self.coordinates[idx]
            )
        })
    }
}

/// How messages name an element: `[[inertia]] label`, `[[spring]] label`.
pub(crate) fn section(el: &super::Element) -> String {
    format!("{} {}", kind_section(el.kind), el.label)
}

/// An element's value at `params`, checked: finite, inertia > 0, spring ≥ 0
/// (its name is formatted only for a message).
pub(crate) fn element_value(el: &super::Element, params: &[f64]) -> Result<f64> {
    let value = finite_or(el.value.eval(params), || format!("{}: value", section(el)))?;
    match el.kind {
        ElementKind::Inertia if value <= 0.0 => Err(ModelError::NonPositiveInertia {
            element: section(el),
            value,
        }
        .into()),
        ElementKind::Spring if value < 0.0 => Err(ModelError::NegativeStiffness {
            element: section(el),
            value,
        }
        .into()),
        _ => Ok(value),
    }
}

/// How messages name entry (i, j) of a direct matrix: `stiffness_matrix[2][3]`
/// (1-based).
pub(crate) fn entry_field(kind: ElementKind, i: usize, j: usize) -> String {
    format!("{}[{}][{}]", matrix_key(kind), i + 1, j + 1)
}

/// v, or [`ModelError::NonFinite`] naming `field`.
pub(super) fn finite(field: &str, v: f64) -> Result<f64> {
    finite_or(v, || field.to_string())
}

/// [`finite`] with the field's name made only when v is not finite: the
/// loops over every element of a large model format nothing.
pub(crate) fn finite_or(v: f64, field: impl FnOnce() -> String) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ModelError::NonFinite {
            field: field(),
            value: v,
        }
        .into())
    }
}
