//! Solving a row assembled by [`super::rows::RowPlan::fill`]: the n = 2
//! closed form, the general path (Jacobi on C = L⁻¹KL⁻ᵀ assembled directly
//! when M is constant, else a Cholesky reduction per cell) and, for n = 3
//! with M constant, the 3 × 3 closed form over the whole row with Jacobi for
//! the cells it declines. Each returns true when a cell failed a check (a
//! zero or negative eigenvalue, NaN, a Jacobi that did not converge, an
//! intermediate out of range): the caller then recomputes the row cell by
//! cell, which reports the error exactly. The cell rules are those of
//! `study::cell` and `crate::rules`, as in the per-cell path.

use super::pencil::{self, Pencil};
use super::rows::{RowBuf, RowPlan};
use crate::linalg::small::jacobi_eigenvalues;
use crate::rules::zero_eigenvalue_tolerance;
use crate::study::cell::{cell_value, Quantity};
use crate::study::kernels::{cells, sym3};

impl RowPlan<'_> {
    /// The n = 2 closed form over the row; true if a cell failed a check.
    pub(crate) fn closed_form_row(
        &self,
        q: Quantity,
        mass_min: Option<f64>,
        b: &RowBuf,
        values: &mut [f64],
        gaps: &mut [f64],
    ) -> bool {
        let nx = values.len();
        let m = [0, 1, 2].map(|p| &b.m[p * nx..(p + 1) * nx]);
        let k = [0, 1, 2].map(|p| &b.k[p * nx..(p + 1) * nx]);
        cells::closed_form_row(q, mass_min, m, k, values, gaps)
    }

    /// The general path over the row; true if a cell failed a check.
    pub(crate) fn general_row(
        &self,
        q: Quantity,
        pencil: &mut Pencil,
        mass_min: Option<f64>,
        b: &mut RowBuf,
        values: &mut [f64],
        gaps: &mut [f64],
    ) -> bool {
        let (n, nx) = (self.n, values.len());
        // C (and ‖K‖²_F) were assembled by `fill`: M is constant, L⁻¹ known.
        let reduced = mass_min.is_some() && self.c0.is_some();
        if let (Some(mass_min), true, 3) = (mass_min, reduced, n) {
            return self.three_dof_row(q, mass_min, b, values, gaps);
        }
        let (mfull, kfull) = b.full.split_at_mut(n * n);
        for j in 0..nx {
            let ev = &mut b.ev;
            let ok = if let (Some(mass_min), true) = (mass_min, reduced) {
                let norm2 = b.knorm2[j];
                for (p, &(r, s)) in self.pairs.iter().enumerate() {
                    let c = b.c[p * nx + j];
                    kfull[r * n + s] = c;
                    kfull[s * n + r] = c;
                }
                let tol = zero_eigenvalue_tolerance(n, norm2.sqrt(), mass_min);
                jacobi_eigenvalues(kfull, n, ev).is_ok()
                    && pencil::clean_eigenvalues(ev, tol).is_ok()
            } else {
                for (p, &(r, s)) in self.pairs.iter().enumerate() {
                    for (full, src) in [(&mut *mfull, &b.m), (&mut *kfull, &b.k)] {
                        full[r * n + s] = src[p * nx + j];
                        full[s * n + r] = src[p * nx + j];
                    }
                }
                (self.mass_constant || pencil.set_mass(mfull).is_ok())
                    && pencil.eigenvalues(kfull, ev).is_ok()
            };
            if !ok {
                return true;
            }
            (values[j], gaps[j]) = cell_value(q, [ev[0], ev[1]]);
        }
        false
    }

    /// The general path for n = 3 with M constant (C = L⁻¹KL⁻ᵀ assembled):
    /// the closed form of `kernels::sym3` over the whole row, Jacobi for the
    /// cells it declines, then the cell rules, all but Jacobi vectorised.
    /// True if a cell failed a check.
    fn three_dof_row(
        &self,
        q: Quantity,
        mass_min: f64,
        b: &mut RowBuf,
        values: &mut [f64],
        gaps: &mut [f64],
    ) -> bool {
        let nx = values.len();
        let c: [&[f64]; 6] = std::array::from_fn(|p| &b.c[p * nx..(p + 1) * nx]);
        let [e0, e1, e2] = &mut b.ev3;
        let (e0, e1, e2) = (&mut e0[..nx], &mut e1[..nx], &mut e2[..nx]);
        sym3::eigenvalues_row(c, [&mut *e0, &mut *e1, &mut *e2], &mut b.ok3[..nx]);
        let full = &mut b.full[..9];
        for j in (0..nx).filter(|&j| !b.ok3[j]) {
            for (p, &(r, s)) in self.pairs.iter().enumerate() {
                (full[r * 3 + s], full[s * 3 + r]) = (c[p][j], c[p][j]);
            }
            if jacobi_eigenvalues(full, 3, &mut b.ev).is_err() {
                return true;
            }
            (e0[j], e1[j], e2[j]) = (b.ev[0], b.ev[1], b.ev[2]);
        }
        cells::three_dof_row(
            q,
            mass_min,
            &b.knorm2[..nx],
            [&*e0, &*e1, &*e2],
            values,
            gaps,
        )
    }
}
