//! Solves with a [`Factor`]: x ← A⁻¹x for A = K − σM, in place.
//!
//! ```text
//! P A Pᵀ = L Lᵀ:    y = P x;  L z = y;  Lᵀ w = z;  x = Pᵀ w
//! P A Pᵀ = L D Lᵀ:  y = P x;  L z = y (unit L);  z ← D⁻¹z;  Lᵀ w = z;  x = Pᵀ w
//! ```
//!
//! A band factor (`band.rs`) is solved by its own sweeps. A simplicial
//! faer factor (faer's choice for sparse L: trees, small meshes) is solved
//! here with two sweeps over faer's storage of L (column j at
//! col_ptr[j]..col_ptr[j+1], diagonal entry first) and the reciprocals of
//! its pivots, computed once per factorisation, so that the sweeps'
//! critical path has a multiplication and no division; P is applied through
//! a workspace kept in the factor (no allocation per solve). A supernodal
//! factor is solved by faer (dense blocks, BLAS-3), also with the kept
//! workspace for one vector. Several right-hand sides of a band or
//! simplicial factor are solved in parallel, one per task. Units: x in the
//! units of the right-hand side divided by N/m.
//!
//! The solves are backward stable with the factorisation (|ΔA| ≤ c·ε|L||Lᵀ|
//! componentwise for LLᵀ); the Lanczos and the checks account for their
//! error (`checks.rs`).
//!
//! # Panics
//! A right-hand side of the wrong length.

use super::band::Band;
use super::factor::{Factor, Numeric, Plan};
use super::faer_factor::{par, FaerNumeric, Scratch};
use super::FactorKind;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::cholesky::{LdltRef, LltRef, SymbolicCholesky, SymbolicCholeskyRaw};
use faer::{Conj, MatMut};
use rayon::prelude::*;

impl Factor {
    /// x ← A⁻¹x (no allocation).
    ///
    /// # Panics
    /// If x is not of length n.
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let (sym, f) = match self.faer() {
            Ok(parts) => parts,
            Err(band) => return band.solve(x),
        };
        let mut scratch = f.scratch.lock().unwrap_or_else(|e| e.into_inner());
        let Scratch { mem, perm } = &mut *scratch;
        match self.simplicial(sym, f) {
            Some(simplicial) => simplicial.solve(x, perm),
            None => self.solve_faer(
                sym,
                &f.values,
                MatMut::from_column_major_slice_mut(x, self.dim(), 1),
                MemStack::new(mem),
            ),
        }
    }

    /// X ← A⁻¹X for the `ncols` columns of X (column-major, n·ncols).
    ///
    /// # Panics
    /// If x is not of length n·ncols.
    pub fn solve_columns_in_place(&self, x: &mut [f64], ncols: usize) {
        let n = self.dim().max(1);
        let (sym, f) = match self.faer() {
            Ok(parts) => parts,
            Err(band) => {
                x.par_chunks_mut(n).take(ncols).for_each(|c| band.solve(c));
                return;
            }
        };
        if let Some(simplicial) = self.simplicial(sym, f) {
            // The columns are independent: one per rayon task, each with
            // its own permutation workspace.
            x.par_chunks_mut(n).take(ncols).for_each(|c| {
                let mut perm = vec![0.0; if sym.perm().is_some() { n } else { 0 }];
                simplicial.solve(c, &mut perm);
            });
            return;
        }
        let mut mem = MemBuffer::new(sym.solve_in_place_scratch::<f64>(ncols, par()));
        self.solve_faer(
            sym,
            &f.values,
            MatMut::from_column_major_slice_mut(x, self.dim(), ncols),
            MemStack::new(&mut mem),
        );
    }

    /// faer's symbolic factorisation and values, or the band factor.
    fn faer(&self) -> Result<(&SymbolicCholesky<usize>, &FaerNumeric), &Band> {
        match (&self.symbolic.plan, &self.numeric) {
            (_, Numeric::Band(band)) => Err(band),
            (Plan::Faer { inner, .. }, Numeric::Faer(f)) => Ok((inner, f)),
            _ => unreachable!("a faer factor has a faer plan"),
        }
    }

    /// The simplicial view of a faer factor (`None` for a supernodal one).
    fn simplicial<'a>(
        &self,
        sym: &'a SymbolicCholesky<usize>,
        f: &'a FaerNumeric,
    ) -> Option<Simplicial<'a>> {
        match sym.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => Some(Simplicial {
                sym,
                col_ptr: s.col_ptr(),
                row_idx: s.row_idx(),
                values: &f.values,
                inverse_pivots: &f.inverse_pivots,
                kind: self.kind,
            }),
            SymbolicCholeskyRaw::Supernodal(_) => None,
        }
    }

    fn solve_faer(
        &self,
        sym: &SymbolicCholesky<usize>,
        values: &[f64],
        rhs: MatMut<'_, f64>,
        stack: &mut MemStack,
    ) {
        match self.kind {
            FactorKind::Llt => {
                LltRef::new(sym, values).solve_in_place_with_conj(Conj::No, rhs, par(), stack)
            }
            FactorKind::Ldlt => {
                LdltRef::new(sym, values).solve_in_place_with_conj(Conj::No, rhs, par(), stack)
            }
        }
    }
}

/// A simplicial faer factor as [`simplicial_solve`] reads it.
struct Simplicial<'a> {
    sym: &'a SymbolicCholesky<usize>,
    col_ptr: &'a [usize],
    row_idx: &'a [usize],
    values: &'a [f64],
    inverse_pivots: &'a [f64],
    kind: FactorKind,
}

impl Simplicial<'_> {
    /// x ← Pᵀ·(LLᵀ or LDLᵀ)⁻¹·P·x through the workspace `perm` (length n
    /// when faer ordered the matrix, unused otherwise).
    fn solve(&self, x: &mut [f64], perm: &mut [f64]) {
        let sweeps = |y: &mut [f64]| {
            simplicial_solve(
                self.col_ptr,
                self.row_idx,
                self.values,
                self.inverse_pivots,
                self.kind,
                y,
            )
        };
        match self.sym.perm() {
            Some(p) => {
                let (fwd, inv) = p.arrays();
                perm.iter_mut().zip(fwd).for_each(|(y, &f)| *y = x[f]);
                sweeps(perm);
                x.iter_mut().zip(inv).for_each(|(xi, &i)| *xi = perm[i]);
            }
            None => sweeps(x),
        }
    }
}

/// x ← (LLᵀ)⁻¹x or (LDLᵀ)⁻¹x for a simplicial factor in faer's layout:
/// column j of L at col_ptr[j]..col_ptr[j+1], its diagonal entry first
/// (l_jj for LLᵀ, d_j for LDLᵀ with unit L). Two sweeps over L.
/// `inv` holds 1/l_jj (LLᵀ) or 1/d_j (LDLᵀ): a multiplication, not a
/// division, on the sweeps' critical path.
fn simplicial_solve(
    col_ptr: &[usize],
    row_idx: &[usize],
    l: &[f64],
    inv: &[f64],
    kind: FactorKind,
    x: &mut [f64],
) {
    let n = x.len();
    let llt = kind == FactorKind::Llt;
    // The update of row j + 1 by column j (the subdiagonal: every chain,
    // band or natural order has one) is carried in a register, not through
    // memory, so consecutive columns do not wait on a store and a load.
    let mut carry = 0.0;
    for j in 0..n {
        let b = x[j] - carry;
        let xj = if llt { b * inv[j] } else { b };
        x[j] = xj;
        carry = 0.0;
        for p in col_ptr[j] + 1..col_ptr[j + 1] {
            let (i, v) = (row_idx[p], l[p] * xj);
            if i == j + 1 {
                carry += v;
            } else {
                x[i] -= v;
            }
        }
    }
    if !llt {
        x.iter_mut().zip(inv).for_each(|(xj, d)| *xj *= d);
    }
    let mut next = 0.0;
    for j in (0..n).rev() {
        let mut s = x[j];
        for p in col_ptr[j] + 1..col_ptr[j + 1] {
            let i = row_idx[p];
            s -= l[p] * if i == j + 1 { next } else { x[i] };
        }
        next = if llt { s * inv[j] } else { s };
        x[j] = next;
    }
}
