//! [`Study::modes`]: the natural modes of a model as one [`ModalResult`],
//! whichever eigensolver ran.
//!
//! Units: eigenvalues k² = ω² in rad²/s², ω in rad/s, f in Hz, periods and
//! beat periods in s, shapes mass-normalised (φᵀMφ = 1, 1/√kg for
//! translational coordinates), M in kg, K in N/m.
//!
//! Two solvers, chosen by [`SolverChoice`] and the rule of `solver.rs`
//! ([`Solver::choose`]):
//!
//! - dense (`dense.rs`, [`crate::modal`] and [`crate::damping`]): every mode
//!   of K φ = k² M φ (the damped modes too), with M, K, the characteristic
//!   polynomial for n = 2, the beats of every adjacent pair and the
//!   self-checks; at most [`MAX_DENSE_DOF`] coordinates;
//! - sparse (`sparse.rs`, shift-invert Lanczos of [`crate::sparse`]): a
//!   partial spectrum, the `count` lowest modes (or those at or above
//!   `above_hz`), numbered in the whole spectrum by the Sturm count, with the
//!   shift σ (`shift.rs`), the nonzeros and the solver's work stated; no
//!   damping.
//!
//! Both give one [`ModalResult`]: the common data (model, coordinates,
//! parameters, modes, the beat period of the two lowest reported modes) and
//! a [`ModalSolution`] with what only that solver has. Its JSON is the
//! `modes --json` of the solver that ran (`json.rs`).
//!
//! # Errors
//! [`ModelError::OutOfRange`] for a `count` of 0 or above n (field `count`),
//! or for `above_hz` with the dense solver (field `above_hz`); a sparse
//! solve without a `count` ([`SparseError::ModeRequest`]); and the
//! errors of each solver: assembly, validation, self-checks,
//! [`SparseError::Damped`], [`SparseError::NoModesAbove`].

use super::Study;
use crate::error::{ModelError, Result, SparseError};
use std::sync::Arc;

// The types of a result's fields, for front ends that name them.
pub use crate::damping::{DampedAnalysis, DampedMode, DampingClass};
pub use crate::lagrange::NamedPoint;
pub use crate::linalg::Matrix;
pub use crate::modal::{BeatPeriod, CharacteristicPolynomial, Mode, SelfChecks};
pub use crate::model::InputCoupling;
pub use crate::model::{CoordinateKind, Parameter, MAX_DENSE_DOF};
/// The writer of the shapes file (`--shapes-out`, an n × count `.npy`).
pub use crate::sparse::SparseChecks;
pub use solver::{DenseReason, Solver, DENSE_COUNT_DIVISOR};
pub(crate) use sparse::{from_pencil, refuse_damping, SymbolicCache};

mod dense;
mod json;
pub(crate) mod shift;
mod solver;
mod sparse;

pub(crate) use json::{frequency_field, DenseModes, SparseModes};
pub use json::{is_small_model, Matrices, ModesJson, SMALL_MODEL_MAX_DOF};

/// Whether a result carries the mode shape vectors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Shapes {
    /// Every shape (the default).
    #[default]
    Include,
    /// No shape vectors (`--no-shapes`): the JSON of a mode then has no
    /// `shape_unit`, `shape_mass_normalized` or `amplitude_ratios`.
    Omit,
    /// Only the mass-normalised shapes, for a file of them (`--shapes-out`
    /// with `--no-shapes`): no `shape_unit` or `amplitude_ratios`, which
    /// for n = 3000 are 3 · 72 MB not kept.
    MassNormalized,
}

/// Which eigensolver [`Study::modes`] and [`Study::sweep`] run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SolverChoice {
    /// By size (the default): dense for at most [`MAX_DENSE_DOF`]
    /// coordinates, sparse above.
    #[default]
    Auto,
    /// The dense solver (every mode; refused past [`MAX_DENSE_DOF`]).
    Dense,
    /// The sparse solver, unless the rule of [`Solver::choose`] sends the
    /// request to the dense one (a damped model within the dense limit: its
    /// damped modes; for modes also `count` ≥ n/[`DENSE_COUNT_DIVISOR`]
    /// without `above_hz`), which the result states with its
    /// [`DenseReason`] (`modes --sparse`).
    PreferSparse,
    /// The sparse solver whatever the count (a damped model is refused).
    Sparse,
}

/// What [`Study::modes`] computes; every field has a default.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ModesOptions {
    /// The lowest `count` modes (1 ≤ count ≤ n; required by the sparse
    /// solver). Default `None`: every mode (dense).
    pub count: Option<usize>,
    /// The modes at or above this frequency, Hz (≥ 0; sparse solver only).
    /// Default `None`: the lowest modes.
    pub above_hz: Option<f64>,
    /// Default [`Shapes::Include`].
    pub shapes: Shapes,
    /// Default [`SolverChoice::Auto`].
    pub solver: SolverChoice,
}

/// The result of [`Study::modes`], from either solver.
#[derive(Debug, Clone)]
pub struct ModalResult {
    /// Model name.
    pub model: String,
    /// Coordinate names (n of them).
    pub coordinates: Vec<String>,
    /// What each coordinate measures, when any is an angle (`None`: all
    /// lengths); `coordinate_units` in the JSON, absent when `None`.
    pub coordinate_kinds: Option<Vec<CoordinateKind>>,
    /// Parameters by name, SI values.
    pub parameters: Vec<Parameter>,
    /// The modes, ascending, numbered in the whole spectrum (from ν(σ) + 1
    /// with `above_hz`). A sparse solve's modes have no `shape_unit` or
    /// `amplitude_ratios`.
    pub modes: Vec<Mode>,
    /// T_b of the two lowest reported modes, s (of the damped frequencies
    /// for a damped model); null when degenerate or fewer than two.
    pub beat_period_s: Option<f64>,
    /// Whether the two lowest reported frequencies coincide.
    pub degenerate: bool,
    /// What the solver that ran adds.
    pub solution: ModalSolution,
}

/// The solver that produced a [`ModalResult`] and what only it has.
#[derive(Debug, Clone)]
pub enum ModalSolution {
    /// Every mode, by the dense solver.
    Dense(Box<DenseSolution>),
    /// A partial spectrum, by shift-invert Lanczos.
    Sparse(Box<SparseSolution>),
}

/// The dense solver's part of a [`ModalResult`].
#[derive(Debug, Clone)]
pub struct DenseSolution {
    /// Why the dense solver ran where [`SolverChoice::PreferSparse`] asked
    /// for the sparse one (`path: "dense"` and `path_reason` in the JSON).
    pub chosen: Option<DenseReason>,
    /// M (kg, kg·m²).
    pub mass_matrix: Matrix,
    /// K (N/m, N·m/rad).
    pub stiffness_matrix: Matrix,
    /// C (N·s/m, N·m·s/rad) of a viscously damped model, else `None`.
    pub damping_matrix: Option<Matrix>,
    /// η of the hysteretic damping K(1 + iη); 0 without it.
    pub loss_factor: f64,
    /// How the model's prescribed motions u enter, the generalised force
    /// −(M_u ü + C_u u̇ + K_u u); `None` without inputs.
    pub input_coupling: Option<InputCoupling>,
    /// A, B, C and roots for n = 2, else null.
    pub characteristic_polynomial: Option<CharacteristicPolynomial>,
    /// Beats of every adjacent pair of the reported modes.
    pub beat_periods: Vec<BeatPeriod>,
    /// The self-checks of the whole analysis, which every mode passed.
    pub checks: SelfChecks,
    /// `none`, `classical` or `non-classical`.
    pub damping: DampingClass,
    /// The damped modes (absent for an undamped model).
    pub damped: Option<DampedAnalysis>,
    /// The equilibrium q* a model written as energies is linearised about.
    pub equilibrium: Option<NamedPoint>,
}

/// The sparse solver's part of a [`ModalResult`]: how the partial spectrum
/// was found.
#[derive(Debug, Clone)]
pub struct SparseSolution {
    /// σ, rad²/s².
    pub shift_rad2_s2: f64,
    /// Stored entries of M.
    pub mass_nnz: usize,
    /// Stored entries of K.
    pub stiffness_nnz: usize,
    /// Stored entries of the Cholesky factor of K − σM.
    pub factor_nnz: usize,
    /// Solves with K − σM.
    pub iterations: usize,
    /// Thick restarts.
    pub restarts: usize,
    /// Lanczos steps that reorthogonalised against the whole basis.
    pub reorthogonalized_steps: usize,
    /// The checks every mode passed (`relative_bounds[i]` is mode i's b_i).
    pub checks: SparseChecks,
}

/// The `path` of a sparse solve in the JSON.
pub(crate) const SPARSE_PATH: &str = "sparse-shift-invert-lanczos";

impl ModalResult {
    /// n.
    pub fn degrees_of_freedom(&self) -> usize {
        self.coordinates.len()
    }

    /// What coordinate `i` measures (a length unless the model lists it
    /// among its `angles`).
    pub fn coordinate_kind(&self, i: usize) -> CoordinateKind {
        self.coordinate_kinds
            .as_ref()
            .map_or(CoordinateKind::Length, |k| k[i])
    }

    /// Each coordinate's unit (`m`, `rad`) when any is an angle, else
    /// `None` (the JSON's `coordinate_units`, absent then).
    pub fn coordinate_units(&self) -> Option<Vec<&'static str>> {
        self.coordinate_kinds
            .as_ref()
            .map(|k| k.iter().map(|k| k.unit()).collect())
    }

    /// The modes, ascending.
    pub fn modes(&self) -> &[Mode] {
        &self.modes
    }

    /// The dense solver's part, if it ran.
    pub fn dense(&self) -> Option<&DenseSolution> {
        match &self.solution {
            ModalSolution::Dense(d) => Some(d),
            ModalSolution::Sparse(_) => None,
        }
    }

    /// The sparse solver's part, if it ran.
    pub fn sparse(&self) -> Option<&SparseSolution> {
        match &self.solution {
            ModalSolution::Sparse(s) => Some(s),
            ModalSolution::Dense(_) => None,
        }
    }

    /// `"dense"` or `"sparse"`.
    pub fn path(&self) -> &'static str {
        match self.solution {
            ModalSolution::Dense(_) => "dense",
            ModalSolution::Sparse(_) => "sparse",
        }
    }

    /// Keeps the lowest `count` modes (all of them when `None` or ≥ the
    /// number reported) and the beats among them; with [`Shapes::Omit`]
    /// drops their shape vectors ([`Shapes::MassNormalized`]: all but the
    /// mass-normalised ones). The checks (and a sparse solve's per-mode
    /// bounds) stay those of the whole analysis, which every mode passed.
    pub fn select(mut self, count: Option<usize>, shapes: Shapes) -> Self {
        if let Some(c) = count {
            self.modes.truncate(c);
            if let ModalSolution::Dense(d) = &mut self.solution {
                d.beat_periods.retain(|b| b.modes[1] <= c);
            }
        }
        keep_shapes(&mut self.modes, shapes);
        self
    }
}

/// Drops the shape vectors of `modes` that `shapes` leaves out (the one
/// rule of [`ModesReport::select`] and [`super::SweepResult::with_shapes`]):
/// [`Shapes::Omit`] all three, [`Shapes::MassNormalized`] all but
/// `shape_mass_normalized`. Empty vectors are not serialised.
pub(crate) fn keep_shapes(modes: &mut [Mode], shapes: Shapes) {
    if shapes == Shapes::Include {
        return;
    }
    for m in modes {
        m.shape_unit = Vec::new();
        m.amplitude_ratios = Vec::new();
        if shapes == Shapes::Omit {
            m.shape_mass_normalized = Vec::new();
        }
    }
}

/// The solver [`Study::modes`] runs for `o` on `model`: [`Solver::choose`]
/// for [`SolverChoice::PreferSparse`] and for [`SolverChoice::Auto`] past
/// [`MAX_DENSE_DOF`]; `Dense(None)`: the dense solver as asked.
fn plan(model: &crate::model::Model, o: &ModesOptions) -> Solver {
    let large = model.dof() > MAX_DENSE_DOF;
    match (o.solver, o.count, o.above_hz) {
        (SolverChoice::Dense, ..) => Solver::Dense(None),
        (SolverChoice::Auto, ..) if !large => Solver::Dense(None),
        (SolverChoice::Sparse, ..) => Solver::Sparse,
        (_, Some(count), None) => Solver::choose(model, count, None),
        _ => Solver::Sparse,
    }
}

impl Study {
    /// The natural modes (module doc): the dense or the sparse solver by
    /// `o.solver`, the count and the shapes of `o`.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn modes(&self, o: &ModesOptions) -> Result<ModalResult> {
        let model = self.model();
        match self.checked_solver(o)? {
            Solver::Dense(chosen) => dense::modes(model, o.count, o.shapes, chosen),
            Solver::Sparse => {
                let count = sparse_count(model, o)?;
                let (m, k) = model.assemble_sparse()?;
                let mut cache = SymbolicCache::default();
                sparse::from_pencil(model, &m, &k, count, o.above_hz, o.shapes, &mut cache)
                    .map(|p| p.into_result(model))
            }
        }
    }

    /// [`Study::modes`], spending the study: when no other clone shares its
    /// model, a sparse solve takes the model's file matrices as M and K
    /// without a copy. The same result.
    ///
    /// # Errors
    /// As [`Study::modes`].
    pub fn into_modes(self, o: &ModesOptions) -> Result<ModalResult> {
        if self.checked_solver(o)? != Solver::Sparse {
            return self.modes(o);
        }
        match Arc::try_unwrap(self.model) {
            Ok(model) => {
                let count = sparse_count(&model, o)?;
                sparse::from_model(model, count, o.above_hz, o.shapes)
            }
            Err(model) => Study { model }.modes(o),
        }
    }

    /// The solver [`Study::modes`] runs for `o` (a front end asks before
    /// it runs, to refuse its own flags): [`Solver::Sparse`], or
    /// [`Solver::Dense`] with the reason when the rule redirected a request
    /// for the sparse solver (`None` for [`SolverChoice::Dense`], or `Auto`
    /// within the dense limit).
    pub fn modes_solver(&self, o: &ModesOptions) -> Solver {
        plan(self.model(), o)
    }

    /// [`Study::modes_solver`] for options that it can serve.
    ///
    /// # Errors
    /// [`ModelError::OutOfRange`] for a `count` of 0 or above n, or for
    /// `above_hz` with the dense solver.
    fn checked_solver(&self, o: &ModesOptions) -> Result<Solver> {
        let n = self.model().dof();
        if let Some(c) = o.count.filter(|&c| c == 0 || c > n) {
            return Err(out_of_range("count", c, format!("1 ≤ count ≤ n = {n}")));
        }
        let solver = self.modes_solver(o);
        if let (Solver::Dense(_), Some(f)) = (solver, o.above_hz) {
            return Err(out_of_range(
                "above_hz",
                f,
                "none with the dense solver (above_hz selects modes on the sparse path)".into(),
            ));
        }
        Ok(solver)
    }
}

/// The count of a sparse solve.
///
/// # Errors
/// [`SparseError::ModeRequest`] when `o.count` is `None`.
fn sparse_count(model: &crate::model::Model, o: &ModesOptions) -> Result<usize> {
    o.count.ok_or_else(|| {
        SparseError::ModeRequest {
            count: 0,
            dim: model.dof(),
            shift: 0.0,
            reason: "the sparse path computes the lowest `count` modes: give a count",
        }
        .into()
    })
}

/// [`ModelError::OutOfRange`] for option `field`.
fn out_of_range(field: &str, value: impl std::fmt::Display, allowed: String) -> crate::Error {
    ModelError::OutOfRange {
        field: field.to_string(),
        value: value.to_string(),
        allowed,
    }
    .into()
}
