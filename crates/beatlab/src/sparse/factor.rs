//! Sparse symmetric factorisations of A = K − σM (rad²/s²·kg = N/m), with
//! faer's sparse Cholesky module and a fill-reducing ordering computed once.
//!
//! ```text
//! P A Pᵀ = L Lᵀ    (FactorKind::Llt:  A positive definite, σ below the spectrum)
//! P A Pᵀ = L D Lᵀ  (FactorKind::Ldlt: A indefinite, σ inside the spectrum)
//! ν(σ) = #{d_i < 0} = #{eigenvalues of (K, M) below σ}   (Sylvester, M > 0)
//! ```
//!
//! P is faer's approximate minimum degree ordering (AMD), or the identity
//! when the natural order already eliminates A without any fill (a perfect
//! elimination ordering, e.g. a chain numbered along its length: no ordering
//! can do better, and solves then need no permutation), computed by
//! [`SymbolicFactor::new`] together with the elimination tree, the pattern
//! of L and the choice simplicial/supernodal. All of that depends on the
//! pattern only, so a [`SymbolicFactor`] is computed once per pattern and
//! refactorised numerically ([`SymbolicFactor::factor`]) for every shift of
//! one pencil, or every point of a sweep whose matrices keep their pattern
//! (build K − σM with [`SparseSym::combine`], which keeps the union pattern
//! for every σ). It is cheap to clone (reference counted) and `Send + Sync`.
//!
//! **LLᵀ** is backward stable: the computed L̂ satisfies L̂L̂ᵀ = PAPᵀ + E,
//! |E| ≤ c·ε·|L̂||L̂ᵀ|. It fails exactly when A is not (numerically) positive
//! definite, i.e. σ lies above an eigenvalue of (K, M) or K itself is
//! indefinite: that is an error, never a fallback.
//!
//! **LDLᵀ** is faer's sparse LDLᵀ *without pivoting* (faer's sparse module
//! offers LLᵀ, unpivoted LDLᵀ, an LBLᵀ that pivots only inside supernodes,
//! LU and QR). It keeps the symmetric pattern and the symbolic factorisation
//! of LLᵀ, and its inertia is the Sturm count ν(σ) above. Without pivoting it
//! is not backward stable in general (a tiny pivot makes L grow); an exactly
//! zero pivot is an error (σ is numerically an eigenvalue: move it), and a
//! large growth shows in the residual checks of [`super::checks`], which
//! refuse the result. For shifts inside the spectrum that is the price of a
//! symmetric solver that reports the inertia; sparse LU (stable, no inertia)
//! would need its own symbolic analysis of a nonsymmetric pattern.
//!
//! Solves are in place, x ← A⁻¹x, one vector ([`Factor::solve_in_place`],
//! no allocation: the workspace is kept in the factor) or a block of
//! columns ([`Factor::solve_columns_in_place`], column-major).
//!
//! # Errors
//! [`NumericError::SparseNotPositiveDefinite`] (LLᵀ: a non-positive pivot,
//! with its coordinate), [`NumericError::SparseZeroPivot`] (LDLᵀ),
//! [`NumericError::SparsePatternMismatch`] (values of another pattern),
//! [`NumericError::SparseFactorization`] (faer: out of memory, index overflow).

use super::SparseSym;
use crate::error::NumericError;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, supernodal::SupernodalLdltRef, SymbolicCholesky,
    SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::SymbolicSparseColMatRef;
use faer::{Par, Side};
use std::sync::{Arc, Mutex};

/// Which factorisation of A.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FactorKind {
    /// P A Pᵀ = LLᵀ; A must be positive definite.
    Llt,
    /// P A Pᵀ = LDLᵀ without pivoting; A symmetric, possibly indefinite.
    Ldlt,
}

/// The ordering and symbolic Cholesky factorisation of one pattern.
#[derive(Debug, Clone)]
pub struct SymbolicFactor {
    pub(super) inner: Arc<SymbolicCholesky<usize>>,
    pattern: Arc<(Vec<usize>, Vec<usize>)>,
}

/// A numeric factorisation of one matrix of a [`SymbolicFactor`]'s pattern.
pub struct Factor {
    pub(super) symbolic: SymbolicFactor,
    pub(super) values: Vec<f64>,
    pub(super) kind: FactorKind,
    negative_pivots: usize,
    /// 1/l_jj or 1/d_j of a simplicial factor (empty for supernodal).
    pub(super) inverse_pivots: Vec<f64>,
    /// Whether L is simplicial and bidiagonal (`solve.rs`).
    pub(super) bidiagonal: bool,
    pub(super) scratch: Mutex<Scratch>,
}

/// Solve workspace: faer's (supernodal) and a permuted copy (simplicial).
pub(super) struct Scratch {
    pub mem: MemBuffer,
    pub perm: Vec<f64>,
}

/// faer is built without its `rayon` feature here: its kernels run
/// sequentially (the Lanczos kernels are parallel themselves).
pub(super) fn par() -> Par {
    Par::Seq
}

fn faer_failure(e: impl std::fmt::Debug) -> NumericError {
    NumericError::SparseFactorization {
        reason: format!("{e:?}"),
    }
}

impl SymbolicFactor {
    /// The ordering and symbolic factorisation of the pattern of `a` (its
    /// values are not read). faer analyses the full pattern here and the
    /// lower triangle in the numeric factorisations (with no ordering it
    /// reads the upper part of what it is given, so it is given both).
    ///
    /// # Errors
    /// [`NumericError::SparseFactorization`] if faer runs out of memory.
    pub fn new(a: &SparseSym) -> Result<Self, NumericError> {
        let ordering = if fill_free(a) {
            SymmetricOrdering::Identity
        } else {
            SymmetricOrdering::Amd
        };
        let (col_ptr, row_idx, _) = a.parts();
        let inner = factorize_symbolic_cholesky(
            SymbolicSparseColMatRef::new_checked(a.dim(), a.dim(), col_ptr, None, row_idx),
            Side::Lower,
            ordering,
            Default::default(),
        )
        .map_err(faer_failure)?;
        Ok(Self {
            inner: Arc::new(inner),
            pattern: Arc::new((col_ptr.to_vec(), row_idx.to_vec())),
        })
    }

    /// The dimension n.
    pub fn dim(&self) -> usize {
        self.inner.nrows()
    }

    /// Stored entries of the factor L (supernodal storage included).
    pub fn factor_nnz(&self) -> usize {
        self.inner.len_val()
    }

    /// The numeric factorisation of `a`, which must have this pattern.
    ///
    /// # Errors
    /// See the module doc; the errors name no shift (see
    /// [`SymbolicFactor::factor_shifted`]).
    pub fn factor(&self, a: &SparseSym, kind: FactorKind) -> Result<Factor, NumericError> {
        let (col_ptr, row_idx, _) = a.parts();
        if col_ptr != self.pattern.0.as_slice() || row_idx != self.pattern.1.as_slice() {
            return Err(NumericError::SparsePatternMismatch {
                nnz: a.nnz(),
                expected: self.pattern.1.len(),
            });
        }
        let sym = &*self.inner;
        let lower = a.to_faer_lower();
        let mut values = vec![0.0; sym.len_val()];
        // faer's simplicial kernels report the failing pivot 1-based, its
        // supernodal ones 0-based.
        let coordinate = |index: usize| {
            let index = match sym.raw() {
                SymbolicCholeskyRaw::Simplicial(_) => index.saturating_sub(1),
                SymbolicCholeskyRaw::Supernodal(_) => index,
            }
            .min(sym.nrows().saturating_sub(1));
            sym.perm().map_or(index, |p| p.arrays().0[index])
        };
        let mut negative_pivots = 0;
        match kind {
            FactorKind::Llt => {
                let req = sym.factorize_numeric_llt_scratch::<f64>(par(), Default::default());
                let mut mem = MemBuffer::try_new(req).map_err(faer_failure)?;
                sym.factorize_numeric_llt(
                    &mut values,
                    lower.as_ref(),
                    Side::Lower,
                    LltRegularization::default(),
                    par(),
                    MemStack::new(&mut mem),
                    Default::default(),
                )
                .map_err(|e| match e {
                    faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index } => {
                        NumericError::SparseNotPositiveDefinite {
                            matrix: "the matrix",
                            shift: None,
                            coordinate: coordinate(index),
                        }
                    }
                })?;
            }
            FactorKind::Ldlt => {
                let req = sym.factorize_numeric_ldlt_scratch::<f64>(par(), Default::default());
                let mut mem = MemBuffer::try_new(req).map_err(faer_failure)?;
                sym.factorize_numeric_ldlt(
                    &mut values,
                    lower.as_ref(),
                    Side::Lower,
                    LdltRegularization::default(),
                    par(),
                    MemStack::new(&mut mem),
                    Default::default(),
                )
                .map_err(|e| match e {
                    faer::linalg::cholesky::ldlt::factor::LdltError::ZeroPivot { index } => {
                        NumericError::SparseZeroPivot {
                            shift: None,
                            coordinate: coordinate(index),
                        }
                    }
                })?;
                negative_pivots = pivots(sym, &values).filter(|d| !(*d > 0.0)).count();
            }
        }
        let req = sym.solve_in_place_scratch::<f64>(1, par());
        let mem = MemBuffer::try_new(req).map_err(faer_failure)?;
        let scratch = Mutex::new(Scratch {
            mem,
            perm: vec![0.0; sym.nrows()],
        });
        let inverse_pivots = match sym.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => s.col_ptr()[..s.nrows()]
                .iter()
                .map(|&p| 1.0 / values[p])
                .collect(),
            SymbolicCholeskyRaw::Supernodal(_) => Vec::new(),
        };
        let bidiagonal = match sym.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => is_bidiagonal(s.col_ptr(), s.row_idx()),
            SymbolicCholeskyRaw::Supernodal(_) => false,
        };
        Ok(Factor {
            symbolic: self.clone(),
            values,
            kind,
            negative_pivots,
            inverse_pivots,
            bidiagonal,
            scratch,
        })
    }

    /// The factorisation of K − σM (built on the union pattern of K and M,
    /// which must be this factor's pattern); errors name σ.
    ///
    /// # Errors
    /// As [`SymbolicFactor::factor`], with the shift.
    pub fn factor_shifted(
        &self,
        stiffness: &SparseSym,
        mass: &SparseSym,
        shift: f64,
        kind: FactorKind,
    ) -> Result<Factor, NumericError> {
        let a = SparseSym::combine(1.0, stiffness, -shift, mass);
        self.factor(&a, kind).map_err(|e| match e {
            NumericError::SparseNotPositiveDefinite { coordinate, .. } => {
                NumericError::SparseNotPositiveDefinite {
                    matrix: "K − σM",
                    shift: Some(shift),
                    coordinate,
                }
            }
            NumericError::SparseZeroPivot { coordinate, .. } => NumericError::SparseZeroPivot {
                shift: Some(shift),
                coordinate,
            },
            other => other,
        })
    }
}

/// Whether the natural order eliminates `a` without fill (a perfect
/// elimination ordering: banded-by-one chains, trees numbered leaves first):
/// for every j with later neighbours N⁺(j) and p = min N⁺(j),
/// N⁺(j) \ {p} ⊆ N⁺(p) (Tarjan & Yannakakis 1984). O(nnz).
pub(super) fn fill_free(a: &SparseSym) -> bool {
    let later = |j: usize| {
        let (rows, _) = a.col(j);
        &rows[rows.partition_point(|&i| i <= j)..]
    };
    (0..a.dim()).all(|j| {
        let nj = later(j);
        let Some((&p, rest)) = nj.split_first() else {
            return true;
        };
        let np = later(p);
        let mut q = 0;
        rest.iter().all(|r| {
            while q < np.len() && np[q] < *r {
                q += 1;
            }
            q < np.len() && np[q] == *r
        })
    })
}

/// Whether a simplicial pattern of L is bidiagonal: column j holds rows j
/// and j + 1 only, at 2j and 2j + 1 (`solve.rs` then sweeps without it).
pub(super) fn is_bidiagonal(col_ptr: &[usize], row_idx: &[usize]) -> bool {
    let n = col_ptr.len().saturating_sub(1);
    (0..n).all(|j| {
        let want = if j + 1 < n { 2 } else { 1 };
        col_ptr[j] == 2 * j
            && col_ptr[j + 1] - col_ptr[j] == want
            && row_idx[col_ptr[j]] == j
            && (want == 1 || row_idx[col_ptr[j] + 1] == j + 1)
    })
}

/// The pivots d_i of an LDLᵀ factor (the diagonal of D), in factor order.
fn pivots<'a>(
    sym: &'a SymbolicCholesky<usize>,
    values: &'a [f64],
) -> Box<dyn Iterator<Item = f64> + 'a> {
    match sym.raw() {
        SymbolicCholeskyRaw::Simplicial(s) => {
            // Columns of L are stored with their diagonal entry first.
            let col_ptr = s.col_ptr();
            Box::new((0..s.nrows()).map(move |j| values[col_ptr[j]]))
        }
        SymbolicCholeskyRaw::Supernodal(s) => {
            let ld = SupernodalLdltRef::new(s, values);
            Box::new((0..s.n_supernodes()).flat_map(move |k| {
                let m = ld.supernode(k).val();
                (0..m.ncols()).map(move |i| m[(i, i)])
            }))
        }
    }
}

impl std::fmt::Debug for Factor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Factor")
            .field("kind", &self.kind)
            .field("dim", &self.dim())
            .field("nnz", &self.values.len())
            .field("negative_pivots", &self.negative_pivots)
            .finish_non_exhaustive()
    }
}

impl Factor {
    /// The kind of factorisation.
    pub fn kind(&self) -> FactorKind {
        self.kind
    }

    /// The dimension n.
    pub fn dim(&self) -> usize {
        self.symbolic.dim()
    }

    /// The symbolic factorisation this factor was computed with.
    pub fn symbolic(&self) -> &SymbolicFactor {
        &self.symbolic
    }

    /// Stored entries of L.
    pub fn nnz(&self) -> usize {
        self.values.len()
    }

    /// For LDLᵀ the number of pivots d_i ≤ 0 (the Sturm count ν(σ) of
    /// K − σM); 0 for LLᵀ.
    pub fn negative_pivots(&self) -> usize {
        self.negative_pivots
    }
}
