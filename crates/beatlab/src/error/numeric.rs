//! Errors of the numeric layer: matrices that cannot be solved, solvers
//! that fail, and self-checks that refuse a result. Each carries the values
//! (eigenvalues, condition numbers, tolerances) that decided it.

use super::Shown;
use crate::linalg::small::NotConverged;

/// A matrix, solver or self-check that makes a result untrustworthy.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum NumericError {
    /// The mass matrix is not positive definite.
    #[error("mass matrix is not positive definite (smallest eigenvalue {min_eigenvalue:.6e} kg); every coordinate needs inertia")]
    MassNotPositiveDefinite {
        /// The smallest eigenvalue of M.
        min_eigenvalue: f64,
    },
    /// The stiffness matrix has a negative eigenvalue.
    #[error("stiffness matrix is not positive semidefinite (smallest eigenvalue {min_eigenvalue:.6e}, tolerance {tolerance:.3e}): the model is statically unstable")]
    StiffnessIndefinite {
        /// The smallest eigenvalue of K.
        min_eigenvalue: f64,
        /// How negative an eigenvalue may be and still count as zero.
        tolerance: f64,
    },
    /// A generalised eigenvalue k² that is clearly negative.
    #[error("mode {index}: eigenvalue k² = {eigenvalue:.6e} rad²/s² is negative beyond rounding (tolerance {tolerance:.3e}): the model is unstable")]
    NegativeEigenvalue {
        /// 1-based mode index.
        index: usize,
        /// The eigenvalue, rad²/s².
        eigenvalue: f64,
        /// The rounding tolerance it exceeded.
        tolerance: f64,
    },
    /// The mass matrix is too ill-conditioned for trustworthy results.
    #[error("mass matrix condition number {condition:.3e} exceeds {limit:.0e}: results would have too few correct digits")]
    IllConditioned {
        /// The 2-norm condition number of M.
        condition: f64,
        /// The limit.
        limit: f64,
    },
    /// A self-check on a computed result failed; the numbers are withheld.
    #[error("self-check failed: {check} = {value:.3e} exceeds tolerance {tolerance:.3e}; results withheld")]
    SelfCheckFailed {
        /// Which check.
        check: &'static str,
        /// Its value.
        value: f64,
        /// The tolerance it had to meet.
        tolerance: f64,
    },
    /// A non-rigid eigenvalue whose relative accuracy cannot be guaranteed:
    /// its componentwise bound b (|k̂² − k²|/k² ≤ b) exceeds the limit.
    #[error("mode {index}: relative accuracy of eigenvalue k² = {eigenvalue:.6e} rad²/s² cannot be guaranteed (bound {bound:.3e} exceeds {limit:.0e}); results withheld")]
    RelativeAccuracy {
        /// 1-based mode index.
        index: usize,
        /// The computed eigenvalue, rad²/s².
        eigenvalue: f64,
        /// The relative error bound b of mode `index` (∞ when none could be formed).
        bound: f64,
        /// [`crate::rules::RELATIVE_ACCURACY_LIMIT`].
        limit: f64,
    },
    /// An eigenvalue iteration did not converge.
    #[error("eigen solver failed on {what}")]
    Eigensolver {
        /// The matrix or pencil it was solving (`the mass matrix`, …).
        what: &'static str,
        /// Which iteration failed, and how.
        #[source]
        source: EigenFailure,
    },
    /// RK45 would attempt more steps than allowed.
    #[error("rk45 would need more than max_steps = {limit} steps: {reason}; raise max_steps (--max-steps on the command line), loosen rtol/atol, or shorten the duration")]
    StepLimit {
        /// The limit.
        limit: usize,
        /// The count or estimate that exceeded it.
        reason: String,
    },
    /// A time integrator could not produce a trustworthy response.
    #[error("{method} failed: {reason}")]
    Integration {
        /// The method (`verlet`, `newmark`, `rk45`, `exact`).
        method: &'static str,
        /// What went wrong, with the values involved.
        reason: String,
    },
    /// A damping matrix with a negative eigenvalue (a damper that feeds energy in).
    #[error("damping matrix C is not positive semidefinite (smallest eigenvalue {min_eigenvalue:.6e} N·s/m, tolerance {tolerance:.3e}): some motion would gain energy")]
    DampingIndefinite {
        /// The smallest eigenvalue of C.
        min_eigenvalue: f64,
        /// The rigid-body rule's tolerance for C.
        tolerance: f64,
    },
    /// Newton's method on ∇U(q) = 0 found no equilibrium.
    #[error("equilibrium = \"solve\": no equilibrium found from {start} after {iterations} iterations (largest |∂U/∂q| = {} at {at}); give equilibrium_guess nearer to one, or the equilibrium itself", Shown(*.residual))]
    EquilibriumNotFound {
        /// The start, `x1 = 0, x2 = 0`.
        start: String,
        /// Iterations made.
        iterations: usize,
        /// The last point.
        at: String,
        /// The largest |∂U/∂qᵢ| there.
        residual: f64,
    },
    /// A coordinate triplet of a sparse matrix outside the matrix, or with a
    /// non-finite value.
    #[error("sparse matrix entry ({row}, {col}) = {value:e} of a {dim} × {dim} matrix: {reason}")]
    SparseEntry {
        /// Row index (0-based).
        row: usize,
        /// Column index (0-based).
        col: usize,
        /// The value given.
        value: f64,
        /// The dimension n.
        dim: usize,
        /// What is wrong (`index out of range`, `value is not finite`).
        reason: &'static str,
    },
    /// Compressed sparse rows whose offsets, columns and values do not make
    /// an n × n matrix.
    #[error("compressed sparse rows of a {dim} × {dim} matrix: {reason}")]
    SparseRows {
        /// The dimension n.
        dim: usize,
        /// What does not hold, with the offending numbers.
        reason: String,
    },
    /// A sparse matrix that must be symmetric is not: a_ij and a_ji differ by
    /// more than 16·ε·max|a|.
    #[error("sparse matrix is not symmetric: entry ({row}, {col}) = {value:e} but ({col}, {row}) = {transposed:e} (tolerance {tolerance:.3e} = 16ε·max|a|)")]
    SparseAsymmetric {
        /// Row index i (0-based).
        row: usize,
        /// Column index j (0-based).
        col: usize,
        /// a_ij (duplicates summed).
        value: f64,
        /// a_ji (0 if not given).
        transposed: f64,
        /// The tolerance 16·ε·max|a|.
        tolerance: f64,
    },
    /// The matrices of a pencil have different dimensions.
    #[error("{what}: dimensions differ ({left} and {right})")]
    DimensionMismatch {
        /// Which matrices (`mass and stiffness`).
        what: &'static str,
        /// The first dimension.
        left: usize,
        /// The second dimension.
        right: usize,
    },
    /// A sparse LLᵀ factorisation met a non-positive pivot.
    #[error("{matrix}{} is not positive definite (sparse Cholesky: non-positive pivot at coordinate {}, 1-based){}", shift_at(.shift), .coordinate + 1, advice(matrix, .shift))]
    SparseNotPositiveDefinite {
        /// The matrix (`K − σM`, `the mass matrix M`, `the matrix`).
        matrix: &'static str,
        /// σ (rad²/s²) when the matrix is K − σM.
        shift: Option<f64>,
        /// The coordinate (0-based, original order) of the failing pivot.
        coordinate: usize,
    },
    /// An unpivoted sparse LDLᵀ factorisation met an exactly zero pivot.
    #[error("K − σM{} has a zero pivot at coordinate {} (1-based; unpivoted LDLᵀ): σ is numerically an eigenvalue; move σ", shift_at(.shift), .coordinate + 1)]
    SparseZeroPivot {
        /// σ (rad²/s²), when known.
        shift: Option<f64>,
        /// The coordinate (0-based, original order) of the zero pivot.
        coordinate: usize,
    },
    /// faer could not factorise (out of memory, index overflow).
    #[error("sparse factorisation failed: {reason}")]
    SparseFactorization {
        /// faer's error.
        reason: String,
    },
    /// A numeric refactorisation was given a matrix of another pattern.
    #[error("sparse refactorisation: the matrix has another pattern ({nnz} entries; the symbolic factorisation has {expected})")]
    SparsePatternMismatch {
        /// Entries of the matrix given.
        nnz: usize,
        /// Entries of the symbolic factorisation's pattern.
        expected: usize,
    },
    /// An impossible number of modes, or a shift that cannot be used.
    #[error("{count} modes of a pencil of dimension {dim} with σ = {shift:e} rad²/s²: {reason}")]
    SparseModeRequest {
        /// Modes requested.
        count: usize,
        /// The dimension n.
        dim: usize,
        /// The shift σ.
        shift: f64,
        /// What is wrong.
        reason: &'static str,
    },
    /// Fewer eigenvalues lie above σ (inside the spectrum) than modes were
    /// requested: the inertia of K − σM counts ν(σ) below it, n − ν(σ) above.
    #[error("{count} modes at or above σ = {shift:e} rad²/s² (f = {} Hz) requested, but only {available} of the {dim} eigenvalues lie there (Sturm count: {} below σ); ask for at most {available}", sig(hz(*.shift)), .dim - .available)]
    TooFewModesAbove {
        /// Modes requested.
        count: usize,
        /// n − ν(σ): eigenvalues at or above σ.
        available: usize,
        /// The dimension n.
        dim: usize,
        /// σ, rad²/s².
        shift: f64,
    },
    /// σ lies above the whole spectrum: every natural frequency is below f.
    #[error("no modes lie at or above f = {} Hz (σ = {shift:e} rad²/s²): all {dim} natural frequencies are below it; the highest is {} Hz (located by Sturm counts to 7 significant digits)", sig(hz(*.shift)), sig(hz(.highest_rad2_s2.0.sqrt() * .highest_rad2_s2.1.sqrt())))]
    NoModesAbove {
        /// σ = (2πf)², rad²/s².
        shift: f64,
        /// The dimension n.
        dim: usize,
        /// The highest eigenvalue λ_n lies in [lo, hi), rad²/s² (ν(lo) < n = ν(hi)).
        highest_rad2_s2: (f64, f64),
    },
    /// A damped model on the sparse path, which computes undamped modes only.
    #[error("the sparse path computes undamped modes (K φ = λ M φ) only, and model {model} has damping ({keys}); {}", damped_advice(*.dof, *.limit))]
    SparseDamped {
        /// The model's name.
        model: String,
        /// Its damping, as the model-file keys (`damper, damping_matrix`).
        keys: String,
        /// Its coordinates n.
        dof: usize,
        /// The largest n of the dense solver ([`crate::model::MAX_DENSE_DOF`]).
        limit: usize,
    },
    /// The shift-invert Lanczos iteration did not converge.
    #[error("shift-invert Lanczos: {converged} of {wanted} modes converged after {iterations} steps and {restarts} restarts (largest relative Ritz residual {residual:.3e}, tolerance {tolerance:.3e})")]
    LanczosNotConverged {
        /// Converged modes.
        converged: usize,
        /// Modes wanted.
        wanted: usize,
        /// Operator applications.
        iterations: usize,
        /// Thick restarts.
        restarts: usize,
        /// The largest ρ/|θ| among the wanted Ritz pairs.
        residual: f64,
        /// The tolerance on ρ/|θ|.
        tolerance: f64,
    },
    /// The Sturm count (inertia of K − τM) disagrees with the modes found.
    #[error("Sturm check: K − τM at τ = {tau:e} rad²/s² has {count} eigenvalues in (σ, τ] (σ = {shift:e}) but {found} were found; results withheld")]
    SturmMismatch {
        /// σ, rad²/s².
        shift: f64,
        /// τ, rad²/s² (just above the highest mode returned).
        tau: f64,
        /// Eigenvalues in (σ, τ] by the inertia of K − σM and K − τM.
        count: usize,
        /// Eigenvalues in (σ, τ] found.
        found: usize,
    },
}

/// f = √σ/2π, Hz (0 for σ ≤ 0).
fn hz(sigma: f64) -> f64 {
    sigma.max(0.0).sqrt() / (2.0 * std::f64::consts::PI)
}

/// x to 7 significant digits, without trailing zeros.
fn sig(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let digits = (6 - x.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// What to do with a damped model the sparse path cannot solve.
fn damped_advice(dof: usize, limit: usize) -> String {
    if dof <= limit {
        format!(
            "its damped modes come from the dense solver (n = {dof} ≤ {limit}): use the dense path"
        )
    } else {
        format!(
            "its damped modes need the dense solver, which takes n ≤ {limit} coordinates \
             (the model has {dof}): remove the damping to compute its undamped modes on the \
             sparse path, or reduce the model"
        )
    }
}

/// ` at σ = …` for messages about K − σM.
fn shift_at(shift: &Option<f64>) -> String {
    shift.map_or(String::new(), |s| format!(" at σ = {s:e} rad²/s²"))
}

/// How [`NumericError::SparseNotPositiveDefinite`] names the mass matrix
/// (the one name its advice recognises).
pub(crate) const MASS_MATRIX: &str = "the mass matrix M";

/// What to do when K − σM (or M) has no Cholesky factor.
fn advice(matrix: &str, shift: &Option<f64>) -> &'static str {
    if shift.is_some() {
        ": σ lies above an eigenvalue, or K is indefinite; take σ below the lowest eigenvalue (σ < 0 when K has rigid-body modes), or a shift inside the spectrum"
    } else if matrix == MASS_MATRIX {
        ": every coordinate needs inertia (condense massless coordinates out of K first)"
    } else {
        ""
    }
}

/// How an eigenvalue iteration failed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum EigenFailure {
    /// faer's symmetric eigensolver reached its iteration limit.
    #[error("faer's symmetric eigensolver did not converge")]
    Faer,
    /// faer's QZ algorithm (generalised eigenproblem) reached its iteration limit.
    #[error("faer's QZ algorithm did not converge")]
    Qz,
    /// The small-matrix Jacobi iteration did not converge.
    #[error(transparent)]
    Jacobi(#[from] NotConverged),
}

impl From<faer::linalg::gevd::GevdError> for EigenFailure {
    fn from(e: faer::linalg::gevd::GevdError) -> Self {
        match e {
            faer::linalg::gevd::GevdError::NoConvergence => Self::Qz,
        }
    }
}

impl From<faer::linalg::evd::EvdError> for EigenFailure {
    fn from(e: faer::linalg::evd::EvdError) -> Self {
        match e {
            faer::linalg::evd::EvdError::NoConvergence => Self::Faer,
        }
    }
}
