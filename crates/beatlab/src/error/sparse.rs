//! Errors of the sparse path only (`crate::sparse`: sparse matrices, their
//! factorisations, shift-invert Lanczos and its Sturm checks), beside
//! [`super::NumericError`] and joined into [`super::Error`] (`Error::Sparse`).
//! Each variant carries the values that decided it (indices, shifts σ in
//! rad²/s², counts, tolerances); the messages are the ones the sparse path
//! has always printed.

/// A sparse matrix, factorisation or eigensolve that cannot give a result.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SparseError {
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
    /// A coordinate triplet of a sparse matrix outside the matrix, or with a
    /// non-finite value.
    #[error("sparse matrix entry ({row}, {col}) = {value:e} of a {dim} × {dim} matrix: {reason}")]
    Entry {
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
    Rows {
        /// The dimension n.
        dim: usize,
        /// What does not hold, with the offending numbers.
        reason: String,
    },
    /// A sparse matrix that must be symmetric is not: a_ij and a_ji differ by
    /// more than 16·ε·max|a|.
    #[error("sparse matrix is not symmetric: entry ({row}, {col}) = {value:e} but ({col}, {row}) = {transposed:e} (tolerance {tolerance:.3e} = 16ε·max|a|)")]
    Asymmetric {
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
    /// A sparse LLᵀ factorisation met a non-positive pivot.
    #[error("{matrix}{} is not positive definite (sparse Cholesky: non-positive pivot at coordinate {}, 1-based){}", shift_at(.shift), .coordinate + 1, advice(matrix, .shift))]
    NotPositiveDefinite {
        /// The matrix (`K − σM`, `the mass matrix M`, `the matrix`).
        matrix: &'static str,
        /// σ (rad²/s²) when the matrix is K − σM.
        shift: Option<f64>,
        /// The coordinate (0-based, original order) of the failing pivot.
        coordinate: usize,
    },
    /// An unpivoted sparse LDLᵀ factorisation met an exactly zero pivot.
    #[error("K − σM{} has a zero pivot at coordinate {} (1-based; unpivoted LDLᵀ): σ is numerically an eigenvalue; move σ", shift_at(.shift), .coordinate + 1)]
    ZeroPivot {
        /// σ (rad²/s²), when known.
        shift: Option<f64>,
        /// The coordinate (0-based, original order) of the zero pivot.
        coordinate: usize,
    },
    /// faer could not factorise (out of memory, index overflow).
    #[error("sparse factorisation failed: {reason}")]
    Factorization {
        /// faer's error.
        reason: String,
    },
    /// A numeric refactorisation was given a matrix of another pattern.
    #[error("sparse refactorisation: the matrix has another pattern ({nnz} entries; the symbolic factorisation has {expected})")]
    PatternMismatch {
        /// Entries of the matrix given.
        nnz: usize,
        /// Entries of the symbolic factorisation's pattern.
        expected: usize,
    },
    /// An impossible number of modes, or a shift that cannot be used.
    #[error("{count} modes of a pencil of dimension {dim} with σ = {shift:e} rad²/s²: {reason}")]
    ModeRequest {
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
    Damped {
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

/// How [`SparseError::NotPositiveDefinite`] names the mass matrix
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
