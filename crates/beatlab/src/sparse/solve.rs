//! Solves with a [`Factor`]: x ← A⁻¹x for A = K − σM, in place.
//!
//! ```text
//! P A Pᵀ = L Lᵀ:    y = P x;  L z = y;  Lᵀ w = z;  x = Pᵀ w
//! P A Pᵀ = L D Lᵀ:  y = P x;  L z = y (unit L);  z ← D⁻¹z;  Lᵀ w = z;  x = Pᵀ w
//! ```
//!
//! A simplicial factor (faer's choice for sparse L: chains, trees, small
//! meshes) is solved here with two sweeps over faer's storage of L (a
//! bidiagonal L, a chain in natural order, without reading its index
//! arrays: [`bidiagonal_solve`]; column j
//! at col_ptr[j]..col_ptr[j+1], diagonal entry first) and the reciprocals of
//! its pivots, computed once per factorisation, so that the sweeps'
//! critical path has a multiplication and no division; P is applied through
//! a workspace kept in the factor (no allocation per solve). A supernodal
//! factor is solved by faer (dense blocks, BLAS-3), also with the kept
//! workspace for one vector. Several right-hand sides of a simplicial
//! factor are solved in parallel, one per task. Units: x in the units of
//! the right-hand side divided by N/m.
//!
//! The solves are backward stable with the factorisation (|ΔA| ≤ c·ε|L||Lᵀ|
//! componentwise for LLᵀ); the Lanczos and the checks account for their
//! error (`checks.rs`).
//!
//! # Panics
//! A right-hand side of the wrong length.

use super::factor::{par, Factor, FactorKind, Scratch};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::cholesky::{LdltRef, LltRef, SymbolicCholeskyRaw};
use faer::{Conj, MatMut};
use rayon::prelude::*;

impl Factor {
    /// x ← A⁻¹x (no allocation).
    ///
    /// # Panics
    /// If x is not of length n.
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let mut scratch = self.scratch.lock().unwrap_or_else(|e| e.into_inner());
        let Scratch { mem, perm } = &mut *scratch;
        match self.symbolic.inner.raw() {
            SymbolicCholeskyRaw::Simplicial(_) => self.solve_simplicial(x, perm),
            SymbolicCholeskyRaw::Supernodal(_) => self.solve(
                MatMut::from_column_major_slice_mut(x, self.dim(), 1),
                MemStack::new(mem),
            ),
        }
    }

    /// x ← A⁻¹x for a simplicial factor, `perm` (length n) the workspace
    /// of the permutation.
    fn solve_simplicial(&self, x: &mut [f64], perm: &mut [f64]) {
        let SymbolicCholeskyRaw::Simplicial(s) = self.symbolic.inner.raw() else {
            unreachable!("a simplicial factor")
        };
        let sweeps = |y: &mut [f64]| {
            if self.bidiagonal {
                bidiagonal_solve(&self.values, &self.inverse_pivots, self.kind, y)
            } else {
                simplicial_solve(
                    s.col_ptr(),
                    s.row_idx(),
                    &self.values,
                    &self.inverse_pivots,
                    self.kind,
                    y,
                )
            }
        };
        match self.symbolic.inner.perm() {
            Some(p) => {
                let (fwd, inv) = p.arrays();
                perm.iter_mut().zip(fwd).for_each(|(y, &f)| *y = x[f]);
                sweeps(perm);
                x.iter_mut().zip(inv).for_each(|(xi, &i)| *xi = perm[i]);
            }
            None => sweeps(x),
        }
    }

    /// X ← A⁻¹X for the `ncols` columns of X (column-major, n·ncols).
    ///
    /// # Panics
    /// If x is not of length n·ncols.
    pub fn solve_columns_in_place(&self, x: &mut [f64], ncols: usize) {
        if let SymbolicCholeskyRaw::Simplicial(_) = self.symbolic.inner.raw() {
            // The columns are independent: one per rayon task, each with
            // its own permutation workspace.
            let n = self.dim().max(1);
            let permuted = self.symbolic.inner.perm().is_some();
            x.par_chunks_mut(n).take(ncols).for_each(|c| {
                let mut perm = vec![0.0; if permuted { n } else { 0 }];
                self.solve_simplicial(c, &mut perm);
            });
            return;
        }
        let mut mem = MemBuffer::new(
            self.symbolic
                .inner
                .solve_in_place_scratch::<f64>(ncols, par()),
        );
        self.solve(
            MatMut::from_column_major_slice_mut(x, self.dim(), ncols),
            MemStack::new(&mut mem),
        );
    }

    fn solve(&self, rhs: MatMut<'_, f64>, stack: &mut MemStack) {
        let sym = &*self.symbolic.inner;
        match self.kind {
            FactorKind::Llt => {
                LltRef::new(sym, &self.values).solve_in_place_with_conj(Conj::No, rhs, par(), stack)
            }
            FactorKind::Ldlt => LdltRef::new(sym, &self.values).solve_in_place_with_conj(
                Conj::No,
                rhs,
                par(),
                stack,
            ),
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

/// [`simplicial_solve`] for a bidiagonal L (column j holds l_jj and
/// l_{j+1,j} only, at 2j and 2j + 1: a chain or any band-by-one matrix in
/// natural order): the same operations in the same order, without the
/// index arrays, so that each sweep is one recurrence over contiguous data.
pub(super) fn bidiagonal_solve(l: &[f64], inv: &[f64], kind: FactorKind, x: &mut [f64]) {
    let llt = kind == FactorKind::Llt;
    let sub = |j: usize| l.get(2 * j + 1).copied().unwrap_or(0.0);
    let mut carry = 0.0;
    for (j, (xj, &d)) in x.iter_mut().zip(inv).enumerate() {
        let b = *xj - carry;
        let y = if llt { b * d } else { b };
        *xj = y;
        carry = sub(j) * y;
    }
    if !llt {
        x.iter_mut().zip(inv).for_each(|(xj, d)| *xj *= d);
    }
    let mut next = 0.0;
    for (j, (xj, &d)) in x.iter_mut().zip(inv).enumerate().rev() {
        let s = *xj - sub(j) * next;
        next = if llt { s * d } else { s };
        *xj = next;
    }
}

#[cfg(test)]
mod tests {
    use super::super::factor::is_bidiagonal;
    use super::*;

    #[test]
    fn bidiagonal_sweeps_are_the_general_ones() {
        let n = 50;
        let col_ptr: Vec<usize> = (0..=n).map(|j| (2 * j).min(2 * n - 1)).collect();
        let row_idx: Vec<usize> = (0..2 * n - 1).map(|p| p / 2 + p % 2).collect();
        assert!(is_bidiagonal(&col_ptr, &row_idx));
        assert!(!is_bidiagonal(&col_ptr[..n], &row_idx));
        let l: Vec<f64> = (0..2 * n - 1)
            .map(|p| {
                if p % 2 == 0 {
                    2.0 + (p % 7) as f64
                } else {
                    -0.3 * (p % 5) as f64
                }
            })
            .collect();
        let inv: Vec<f64> = col_ptr[..n].iter().map(|&p| 1.0 / l[p]).collect();
        for kind in [FactorKind::Llt, FactorKind::Ldlt] {
            let mut a: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
            let mut b = a.clone();
            simplicial_solve(&col_ptr, &row_idx, &l, &inv, kind, &mut a);
            bidiagonal_solve(&l, &inv, kind, &mut b);
            assert_eq!(a, b);
        }
    }
}
