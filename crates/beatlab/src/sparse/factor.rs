//! Sparse symmetric factorisations of A = K − σM (rad²/s²·kg = N/m): a band
//! LDLᵀ for narrow bands (`band.rs`), otherwise faer's sparse Cholesky
//! module with a fill-reducing ordering computed once.
//!
//! ```text
//! P A Pᵀ = L Lᵀ    (FactorKind::Llt:  A positive definite, σ below the spectrum)
//! P A Pᵀ = L D Lᵀ  (FactorKind::Ldlt: A indefinite, σ inside the spectrum)
//! ν(σ) = #{d_i < 0} = #{eigenvalues of (K, M) below σ}   (Sylvester, M > 0)
//! ```
//!
//! **Plan** ([`SymbolicFactor::new`], or [`SymbolicFactor::for_pencil`] from
//! K and M without forming their union): when every entry lies within a band
//! |i − j| ≤ b that is at least half full (n·(b + 1) ≤ 2·nnz(tril A)), A is
//! factored as a band in the natural order (P = I, no symbolic analysis,
//! `band.rs`: always LDLᵀ, the LLᵀ kind then refusing d_j ≤ 0). Otherwise:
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
//! **LDLᵀ** is the band's or faer's sparse LDLᵀ *without pivoting* (faer's sparse module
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
//! [`SparseError::NotPositiveDefinite`] (LLᵀ: a non-positive pivot,
//! with its coordinate), [`SparseError::ZeroPivot`] (LDLᵀ),
//! [`SparseError::PatternMismatch`] (values of another pattern, or
//! entries outside the band),
//! [`SparseError::Factorization`] (faer: out of memory, index overflow).

use super::band::{band_worth_it, bandwidth, half_full, Band};
use super::faer_factor::{factor_faer, faer_failure, fill_free, FaerNumeric};
use super::{FactorKind, SparseSym};
use crate::error::SparseError;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::SymbolicSparseColMatRef;
use faer::Side;
use std::sync::Arc;

/// The ordering and symbolic Cholesky factorisation of one pattern.
#[derive(Debug, Clone)]
pub struct SymbolicFactor {
    pub(super) plan: Plan,
}

/// How a pattern is factored: faer's sparse Cholesky (AMD or natural
/// order), or a band LDLᵀ in the natural order (`band.rs`).
#[derive(Debug, Clone)]
pub(super) enum Plan {
    Faer {
        inner: Arc<SymbolicCholesky<usize>>,
        pattern: Arc<(Vec<usize>, Vec<usize>)>,
    },
    Band {
        n: usize,
        bandwidth: usize,
    },
}

/// A numeric factorisation of one matrix of a [`SymbolicFactor`]'s pattern.
pub struct Factor {
    pub(super) symbolic: SymbolicFactor,
    pub(super) kind: FactorKind,
    negative_pivots: usize,
    pub(super) numeric: Numeric,
}

/// The factor's values, by plan.
pub(super) enum Numeric {
    Faer(FaerNumeric),
    Band(Band),
}

impl SymbolicFactor {
    /// The ordering and symbolic factorisation of the pattern of `a` (its
    /// values are not read): a band LDLᵀ when the band is at least half
    /// full (`band.rs`), else faer's. faer analyses the full pattern here
    /// and the lower triangle in the numeric factorisations (with no
    /// ordering it reads the upper part of what it is given, so it is given
    /// both).
    ///
    /// # Errors
    /// [`SparseError::Factorization`] if faer runs out of memory.
    pub fn new(a: &SparseSym) -> Result<Self, SparseError> {
        if let Some(bandwidth) = band_worth_it(a) {
            return Ok(Self {
                plan: Plan::Band {
                    n: a.dim(),
                    bandwidth,
                },
            });
        }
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
            plan: Plan::Faer {
                inner: Arc::new(inner),
                pattern: Arc::new((col_ptr.to_vec(), row_idx.to_vec())),
            },
        })
    }

    /// The symbolic factorisation for the pencils K − σM (every σ): that of
    /// the union pattern of K and M, without forming it when K and M lie in
    /// a band that is at least half full whatever their union (b the larger
    /// bandwidth, the union at least as full as the fuller of the two).
    ///
    /// # Errors
    /// As [`SymbolicFactor::new`]; [`SparseError::DimensionMismatch`].
    pub fn for_pencil(stiffness: &SparseSym, mass: &SparseSym) -> Result<Self, SparseError> {
        super::check_dimensions(mass, stiffness)?;
        let n = stiffness.dim();
        let bandwidth = bandwidth(stiffness).max(bandwidth(mass));
        if half_full(n, bandwidth, stiffness.nnz().max(mass.nnz())) {
            return Ok(Self {
                plan: Plan::Band { n, bandwidth },
            });
        }
        Self::new(&SparseSym::combine(1.0, stiffness, 1.0, mass))
    }

    /// The dimension n.
    pub fn dim(&self) -> usize {
        match &self.plan {
            Plan::Faer { inner, .. } => inner.nrows(),
            Plan::Band { n, .. } => *n,
        }
    }

    /// Stored entries of the factor L (supernodal storage included; for a
    /// band, D and the band of L).
    pub fn factor_nnz(&self) -> usize {
        match &self.plan {
            Plan::Faer { inner, .. } => inner.len_val(),
            Plan::Band { n, bandwidth } => n * (bandwidth + 1) - bandwidth * (bandwidth + 1) / 2,
        }
    }

    /// Whether faer chose its supernodal (dense-block) factorisation.
    pub fn is_supernodal(&self) -> bool {
        matches!(&self.plan, Plan::Faer { inner, .. }
            if matches!(inner.raw(), SymbolicCholeskyRaw::Supernodal(_)))
    }

    /// The numeric factorisation of `a`, which must have this pattern (for
    /// a band: entries within the band).
    ///
    /// # Errors
    /// See the module doc; the errors name no shift (see
    /// [`SymbolicFactor::factor_shifted`]).
    pub fn factor(&self, a: &SparseSym, kind: FactorKind) -> Result<Factor, SparseError> {
        match &self.plan {
            Plan::Band { .. } => self.factor_band(1.0, a, 0.0, a, kind),
            Plan::Faer { inner, pattern } => {
                let (col_ptr, row_idx, _) = a.parts();
                if col_ptr != pattern.0.as_slice() || row_idx != pattern.1.as_slice() {
                    return Err(SparseError::PatternMismatch {
                        nnz: a.nnz(),
                        expected: pattern.1.len(),
                    });
                }
                let (numeric, negative_pivots) = factor_faer(inner, a, kind)?;
                let numeric = Numeric::Faer(numeric);
                Ok(Factor {
                    symbolic: self.clone(),
                    kind,
                    negative_pivots,
                    numeric,
                })
            }
        }
    }

    /// The band factor of α·K + β·M, built without an intermediate matrix.
    fn factor_band(
        &self,
        alpha: f64,
        k: &SparseSym,
        beta: f64,
        m: &SparseSym,
        kind: FactorKind,
    ) -> Result<Factor, SparseError> {
        let Plan::Band { n, bandwidth } = self.plan else {
            unreachable!("a band plan")
        };
        let mismatch = || SparseError::PatternMismatch {
            nnz: k.nnz().max(m.nnz()),
            expected: n * (2 * bandwidth + 1),
        };
        if k.dim() != n || m.dim() != n {
            return Err(mismatch());
        }
        let values = Band::values(alpha, k, beta, m, bandwidth).ok_or_else(mismatch)?;
        let band = Band::factor(n, bandwidth, values, kind)?;
        Ok(Factor {
            symbolic: self.clone(),
            kind,
            negative_pivots: band.negative_pivots(),
            numeric: Numeric::Band(band),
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
    ) -> Result<Factor, SparseError> {
        let factored = match &self.plan {
            Plan::Band { .. } => self.factor_band(1.0, stiffness, -shift, mass, kind),
            Plan::Faer { .. } => {
                self.factor(&SparseSym::combine(1.0, stiffness, -shift, mass), kind)
            }
        };
        factored.map_err(|e| match e {
            SparseError::NotPositiveDefinite { coordinate, .. } => {
                SparseError::NotPositiveDefinite {
                    matrix: "K − σM",
                    shift: Some(shift),
                    coordinate,
                }
            }
            SparseError::ZeroPivot { coordinate, .. } => SparseError::ZeroPivot {
                shift: Some(shift),
                coordinate,
            },
            other => other,
        })
    }
}

impl std::fmt::Debug for Factor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Factor")
            .field("kind", &self.kind)
            .field("dim", &self.dim())
            .field("nnz", &self.nnz())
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

    /// Stored entries of L (for a band, D and the band of L).
    pub fn nnz(&self) -> usize {
        match &self.numeric {
            Numeric::Faer(f) => f.values.len(),
            Numeric::Band(band) => band.nnz(),
        }
    }

    /// For LDLᵀ the number of pivots d_i ≤ 0 (the Sturm count ν(σ) of
    /// K − σM); 0 for LLᵀ.
    pub fn negative_pivots(&self) -> usize {
        self.negative_pivots
    }
}
