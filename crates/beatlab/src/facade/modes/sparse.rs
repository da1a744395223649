//! The sparse solve of [`super::ModalResult`]: the lowest modes of a large
//! model ([`crate::sparse::lowest_modes`]), a partial spectrum.
//!
//! Units: eigenvalues λ = ω² in rad²/s², ω in rad/s, f in Hz, periods in s,
//! shapes mass-normalised (φᵀMφ = 1, 1/√kg for translational coordinates;
//! no `shape_unit` or `amplitude_ratios`).
//! The beat period is that of the two lowest reported modes, with the rules
//! of [`BeatPeriod`] (T_b = 2π/|ω₂ − ω₁|, null when degenerate).
//!
//! The shift σ: 0 when K is positive definite, or, with a diagonal M whose
//! Gershgorin bound λ₁ ≥ g = min_j (K_jj − Σ_{i≠j}|K_ij|)/M_jj is positive
//! (every coordinate grounded more strongly than it is coupled, e.g. a chain
//! on an elastic foundation), σ = (1 − 10⁻³)·g: K − σM stays strictly
//! diagonally dominant, hence positive definite, and the lowest eigenvalues,
//! clustered far above 0, are well separated relative to λ − σ (with σ = 0
//! their θ = 1/λ can differ by parts in 10⁶ and the Lanczos would not
//! converge). When K − 0·M has no Cholesky
//! factor (rigid-body modes) σ = −|σ| with |σ| within a factor of 10 of the
//! lowest elastic eigenvalue, found by Sturm counts (`shift.rs`), or, with
//! `above_hz` = f > 0, σ = (2πf)² and the modes at or above it (moved down
//! by a relative 10⁻⁶ when σ is numerically an eigenvalue, `shift.rs`).
//! `above_hz` = 0 asks for the lowest modes (every eigenvalue is ≥ 0).
//!
//! The sparse path solves K φ = λ M φ: a damped model is refused
//! ([`SparseError::Damped`]); `solver.rs` is the rule that sends
//! such a model, or a count of at least n/3, to the dense solver instead
//! when [`super::SolverChoice::PreferSparse`] asks.
//!
//! # Errors
//! [`SparseError::Damped`], [`SparseError::NoModesAbove`] (σ above
//! the whole spectrum, with the highest eigenvalue), those of
//! [`Model::assemble_sparse`] and [`crate::sparse::lowest_modes`].

use super::shift::{highest_eigenvalue, lowest_shift, rigid_body_shift, ABOVE_SHIFT_NUDGE};
use super::{ModalResult, ModalSolution, Mode, Shapes, SparseSolution};
use crate::error::{Result, SparseError};
use crate::modal::BeatPeriod;
use crate::model::Model;
use crate::sparse::{lowest_modes_reusing, FactorKind, Shift, SparseSym, SymbolicFactor};
use std::f64::consts::PI;

/// The `count` lowest modes of `model` (those above `above_hz` when given),
/// spending the model: its file matrices become M and K without a copy
/// ([`Model::take_sparse`]); the result of [`from_pencil`] for the
/// assembled pencil.
///
/// # Errors
/// See the module documentation.
pub(super) fn from_model(
    mut model: Model,
    count: usize,
    above_hz: Option<f64>,
    shapes: Shapes,
) -> Result<ModalResult> {
    let (m, k) = model.take_sparse()?;
    let mut cache = SymbolicCache::default();
    Ok(from_pencil(&model, &m, &k, count, above_hz, shapes, &mut cache)?.into_result(&model))
}

/// The modes of one sparse solve, before they become a [`ModalResult`].
pub(crate) struct PartialSpectrum {
    /// The modes, ascending, numbered in the whole spectrum.
    pub modes: Vec<Mode>,
    /// T_b of the two lowest, s.
    pub beat_period_s: Option<f64>,
    /// Whether their frequencies coincide.
    pub degenerate: bool,
    /// How they were found.
    pub solution: SparseSolution,
}

impl PartialSpectrum {
    /// The result for `model` (its name, coordinates and parameters).
    pub(crate) fn into_result(self, model: &Model) -> ModalResult {
        ModalResult {
            model: model.name().to_string(),
            coordinates: model.coordinates().to_vec(),
            coordinate_kinds: model.coordinate_kinds(),
            parameters: model.parameters().to_vec(),
            modes: self.modes,
            beat_period_s: self.beat_period_s,
            degenerate: self.degenerate,
            solution: ModalSolution::Sparse(Box::new(self.solution)),
        }
    }
}

/// The `count` lowest modes of the pencil (M, K), assembled from `model` at
/// some parameter values, reusing `cache`'s ordering and symbolic
/// factorisation when the pattern is the same (a sweep).
///
/// # Errors
/// See the module documentation.
pub(crate) fn from_pencil(
    model: &Model,
    m: &SparseSym,
    k: &SparseSym,
    count: usize,
    above_hz: Option<f64>,
    shapes: Shapes,
    cache: &mut SymbolicCache,
) -> Result<PartialSpectrum> {
    refuse_damping(model)?;
    if let Some(f) = above_hz.filter(|f| !(f.is_finite() && *f >= 0.0)) {
        return Err(SparseError::ModeRequest {
            count,
            dim: m.dim(),
            shift: Shift::above_hz(f).value(),
            reason: "the frequency above which to look must be finite and ≥ 0 Hz",
        }
        .into());
    }
    let (shift, r) = match above_hz {
        Some(f) if f > 0.0 => cache.modes_above(m, k, count, Shift::above_hz(f).value())?,
        // Every eigenvalue is ≥ 0: the modes at or above 0 Hz are the
        // lowest ones, rigid-body modes included (K − 0·M is singular
        // then, and the lowest path shifts below 0).
        _ => cache.lowest(m, k, count)?,
    };
    let modes: Vec<Mode> = (0..r.eigenvalues.len())
        .map(|i| {
            let lambda = r.eigenvalues[i];
            let w = lambda.max(0.0).sqrt();
            Mode {
                index: r.modes_below_shift + i + 1,
                eigenvalue: lambda,
                omega_rad_s: w,
                frequency_hz: w / (2.0 * PI),
                period_s: (!r.rigid_body[i]).then(|| 2.0 * PI / w),
                rigid_body: r.rigid_body[i],
                shape_unit: Vec::new(),
                shape_mass_normalized: match shapes {
                    Shapes::Include | Shapes::MassNormalized => r.vector(i).to_vec(),
                    Shapes::Omit => Vec::new(),
                },
                amplitude_ratios: Vec::new(),
            }
        })
        .collect();
    let beat = (modes.len() >= 2).then(|| {
        BeatPeriod::from_eigenvalues(
            [modes[0].index, modes[1].index],
            modes[0].eigenvalue,
            modes[1].eigenvalue,
        )
    });
    Ok(PartialSpectrum {
        beat_period_s: beat.as_ref().and_then(|b| b.beat_period_s),
        degenerate: beat.is_some_and(|b| b.degenerate),
        modes,
        solution: SparseSolution {
            shift_rad2_s2: shift.value(),
            mass_nnz: m.nnz(),
            stiffness_nnz: k.nnz(),
            factor_nnz: r.factor_nnz,
            iterations: r.iterations,
            restarts: r.restarts,
            reorthogonalized_steps: r.reorthogonalized_steps,
            checks: r.checks,
        },
    })
}

/// [`SparseError::Damped`] for a model with any damping: the sparse
/// path solves K φ = λ M φ and would silently report undamped modes.
pub(crate) fn refuse_damping(model: &Model) -> Result<()> {
    let keys = model.damping_keys();
    if keys.is_empty() {
        return Ok(());
    }
    Err(SparseError::Damped {
        model: model.name().to_string(),
        keys: keys.join(", "),
        dof: model.dof(),
        limit: crate::model::MAX_DENSE_DOF,
    }
    .into())
}

/// The ordering and symbolic factorisation of the last pencil's pattern,
/// kept for the next one: the points of a sweep share the pattern of M and
/// K (elements and file matrices store their entries whatever the values),
/// so the AMD ordering and the elimination tree are made once. A pencil of
/// another pattern (an expression matrix whose entry became 0) gets a new
/// one; [`SymbolicCache::made`] counts them.
#[derive(Debug, Default)]
pub struct SymbolicCache {
    symbolic: Option<SymbolicFactor>,
    made: usize,
}

impl SymbolicCache {
    /// Symbolic factorisations made so far.
    pub fn made(&self) -> usize {
        self.made
    }

    /// ν(τ), the number of eigenvalues below τ (the negative pivots of
    /// K − τM), with the kept symbolic factorisation (made if there is
    /// none); `None` if K − τM has no LDLᵀ factor or another pattern than
    /// the kept one.
    fn below(&mut self, m: &SparseSym, k: &SparseSym, tau: f64) -> Option<usize> {
        if self.symbolic.is_none() {
            self.symbolic = Some(SymbolicFactor::for_pencil(k, m).ok()?);
            self.made += 1;
        }
        let symbolic = self.symbolic.as_ref()?;
        let factor = symbolic.factor_shifted(k, m, tau, FactorKind::Ldlt).ok()?;
        Some(factor.negative_pivots())
    }

    /// The `count` lowest modes: σ = [`lowest_shift`], or, when K − σM has
    /// no Cholesky factor (rigid-body modes), σ = [`rigid_body_shift`] < 0.
    fn lowest(
        &mut self,
        m: &SparseSym,
        k: &SparseSym,
        count: usize,
    ) -> Result<(Shift, crate::sparse::LowestModes)> {
        let lowest = lowest_shift(m, k);
        match self.lowest_modes(m, k, count, lowest) {
            Ok(r) => Ok((lowest, r)),
            Err(crate::Error::Sparse(SparseError::NotPositiveDefinite { .. })) => {
                let s = Shift::Below(rigid_body_shift(m, k, |tau| self.below(m, k, tau)));
                Ok((s, self.lowest_modes(m, k, count, s)?))
            }
            Err(e) => Err(e),
        }
    }

    /// The `count` modes at or above σ > 0 (`shift.rs`'s doc): at σ, and if
    /// that fails (σ numerically an eigenvalue: a zero or tiny pivot of the
    /// unpivoted LDLᵀ, an unreliable inertia), once more at
    /// σ·(1 − [`ABOVE_SHIFT_NUDGE`]); when no eigenvalue lies above σ,
    /// [`SparseError::NoModesAbove`] with the highest one.
    fn modes_above(
        &mut self,
        m: &SparseSym,
        k: &SparseSym,
        count: usize,
        sigma: f64,
    ) -> Result<(Shift, crate::sparse::LowestModes)> {
        let first = Shift::Above(sigma);
        let error = match self.lowest_modes(m, k, count, first) {
            Ok(r) => return Ok((first, r)),
            // Any numeric failure at σ (a zero pivot, an eigensolver of T that
            // does not converge) is retried at the nudged shift.
            Err(e @ (crate::Error::Numeric(_) | crate::Error::Sparse(_))) => e,
            Err(e) => return Err(e),
        };
        if matches!(
            error,
            crate::Error::Sparse(SparseError::PatternMismatch { .. })
        ) {
            return Err(error);
        }
        let moved = Shift::Above(sigma * (1.0 - ABOVE_SHIFT_NUDGE));
        match self.lowest_modes(m, k, count, moved) {
            Ok(r) => Ok((moved, r)),
            Err(crate::Error::Sparse(SparseError::TooFewModesAbove {
                available: 0, dim, ..
            })) => Err(SparseError::NoModesAbove {
                shift: sigma,
                dim,
                highest_rad2_s2: highest_eigenvalue(m, k, moved.value(), |tau| {
                    self.below(m, k, tau)
                }),
            }
            .into()),
            Err(e) => Err(e),
        }
    }

    /// [`lowest_modes_reusing`] with the kept factorisation, or a new one
    /// when the pattern differs.
    fn lowest_modes(
        &mut self,
        m: &SparseSym,
        k: &SparseSym,
        count: usize,
        shift: Shift,
    ) -> Result<crate::sparse::LowestModes> {
        if let Some(s) = &self.symbolic {
            match lowest_modes_reusing(s, m, k, count, shift) {
                Err(crate::Error::Sparse(SparseError::PatternMismatch { .. })) => {}
                other => return other,
            }
        }
        // The plan of the union pattern of K and M (the values are not read).
        let symbolic = SymbolicFactor::for_pencil(k, m)?;
        self.made += 1;
        let r = lowest_modes_reusing(&symbolic, m, k, count, shift);
        self.symbolic = Some(symbolic);
        r
    }
}
