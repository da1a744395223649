//! The numerical rules that every solver path applies — the modal analysis,
//! the map engine (per cell and row-wise kernels), the coalescence search and
//! the model's static checks — defined once here.
//!
//! ```text
//! κ(M) = λ_max(M)/λ_min(M) ≤ MASS_CONDITION_LIMIT = 1e12
//! τ₀ = 64·n·ε·‖K‖_F / λ_min(M)        (rad²/s²)
//! |k²| ≤ τ₀ and not certified → a rigid-body zero (k² := 0, ω = 0)
//!   (kernels: (k²)² ≤ τ₀², the same rule squared)
//! k² < −τ₀   → an error: the model is unstable
//! b_i ≤ RELATIVE_ACCURACY_LIMIT = 1e-8 → certified (|k̂² − k²|/k² ≤ b_i)
//! compensated bounds ≤ max(16, n³/(32·nnz)), inverse iterations ≤ 8 per analysis
//! diag(M) or diag(K) spread > GRADING_RATIO = 1e3 → the graded reduction
//! |∂U/∂qᵢ| ≤ 1e-10 · (magnitude of its terms) → q is an equilibrium
//! max|φᵢᵀCφⱼ| (i ≠ j) ≤ 256·2n·ε·max(1, κ(M)) · max|φᵢᵀCφᵢ| → classical damping
//! η(λ, x) ≤ 64·2n·ε → a non-classical damped eigenpair is accepted
//! ```
//!
//! τ₀ is normwise, and a graded pencil (stiffness or mass ratios of 10⁴…10¹²)
//! can have a well-determined eigenvalue below it. So the rigid-body rule is
//! [`is_rigid_body`]: an eigenvalue is zero when it is below τ₀ *and* the
//! modal analysis could not certify it to relative accuracy
//! [`RELATIVE_ACCURACY_LIMIT`] (the componentwise bound b_i of
//! [`crate::modal`]'s accuracy check). Kernels that do not compute b_i (the
//! map engine, the coalescence search, the static check of K) apply the same
//! rule with no certificate, i.e. |k²| ≤ τ₀ alone.
//!
//! τ₀ bounds the absolute error of a backward-stable symmetric eigensolver on
//! the reduced matrix L⁻¹KL⁻ᵀ (‖L⁻¹KL⁻ᵀ‖₂ ≤ ‖K‖_F/λ_min(M)) with a safety
//! factor of 64·n. For K alone (its own positive semidefiniteness, with
//! M = I) the same rule is used with λ_min(M) = 1. The beat rules (T_b and
//! the degenerate pair) are [`crate::modal::BeatPeriod`] and [`crate::modal::relative_gap`].

use crate::error::NumericError;

/// The cluster rule of the sensitivities ([`crate::design::sensitivity`]):
/// eigenvalues λᵢ ≤ λⱼ (rad²/s²) belong to one cluster when
/// λⱼ − λᵢ ≤ [`SENSITIVITY_CLUSTER_RELATIVE_GAP`]·max(|λᵢ|, |λⱼ|) (relative,
/// so invariant under a scaling of K or M; chained over adjacent modes).
/// Within it the computed eigenvectors are determined only to about
/// ε/gap (≈ 2·10⁻⁸ at the threshold), so individual derivatives
/// φᵢᵀ(∂K/∂p − λᵢ∂M/∂p)φᵢ are replaced by the eigenvalues of the
/// derivative restricted to the cluster's subspace.
pub const SENSITIVITY_CLUSTER_RELATIVE_GAP: f64 = 1e-8;

/// Whether eigenvalues `lo` ≤ `hi` (rad²/s²) are in one cluster
/// ([`SENSITIVITY_CLUSTER_RELATIVE_GAP`]); two rigid-body zeros are.
pub fn in_sensitivity_cluster(lo: f64, hi: f64) -> bool {
    (hi - lo).abs() <= SENSITIVITY_CLUSTER_RELATIVE_GAP * lo.abs().max(hi.abs())
}

/// Largest accepted condition number of M.
pub const MASS_CONDITION_LIMIT: f64 = 1e12;

/// The conditioning rule of M from its extreme eigenvalues (kg):
/// κ(M) = λ_max/λ_min ≤ [`MASS_CONDITION_LIMIT`]; returns κ(M).
///
/// # Errors
/// [`NumericError::IllConditioned`] with κ(M) and the limit.
pub fn check_mass_condition(mass_min: f64, mass_max: f64) -> Result<f64, NumericError> {
    let condition = mass_max / mass_min;
    if exceeds_mass_condition(mass_min, mass_max) {
        return Err(NumericError::IllConditioned {
            condition,
            limit: MASS_CONDITION_LIMIT,
        });
    }
    Ok(condition)
}

/// Whether M with extreme eigenvalues `mass_min`, `mass_max` (kg) breaks
/// the conditioning rule: κ(M) = λ_max/λ_min > [`MASS_CONDITION_LIMIT`]
/// (false for NaN); branch-free, for kernels.
#[inline(always)]
pub fn exceeds_mass_condition(mass_min: f64, mass_max: f64) -> bool {
    mass_max / mass_min > MASS_CONDITION_LIMIT
}

/// Diagonal spread (max/min of the positive diagonal entries of M or K)
/// above which the modal analysis uses the scaled reduction
/// ([`crate::modal`], graded pencils); at or below it the unscaled one,
/// bit-identical to earlier releases.
pub const GRADING_RATIO: f64 = 1e3;

/// A mode of a run whose amplitude, or a coordinate whose largest |x| over
/// the record, is at most this fraction of the run's largest is not excited
/// (at rest): its phase, spectral peaks and phase lead would be rounding
/// noise (a node of the excited mode moves by ~ε of the others), so they
/// are withheld (null, none) rather than printed.
pub const AT_REST_RATIO: f64 = 1e-12;

/// Largest accepted relative error bound b_i of a non-rigid eigenvalue; a
/// larger one is refused ([`crate::error::NumericError::RelativeAccuracy`]).
pub const RELATIVE_ACCURACY_LIMIT: f64 = 1e-8;

/// The most modes per modal analysis that take a step of inverse iteration
/// (a dense LU of K − k̂²M, O(n³)) in the relative-accuracy check of a graded
/// pencil: all of them cost at most about the solve itself.
pub const INVERSE_ITERATION_LIMIT: usize = 8;

/// The most modes per modal analysis that take the compensated residual
/// bound (O(`terms`) each, `terms` = nnz of K and M together, plus 4n² at
/// BLAS-3 speed): max(16, n³/(32·terms)) — every mode of a sparse
/// finite-element matrix (terms ≈ 20n), n/32 of a dense one, so that the
/// step costs at most about the solve.
pub fn compensated_mode_budget(n: usize, terms: usize) -> usize {
    let n = n as f64;
    let by_cost = n * n * n / (32.0 * terms.max(1) as f64);
    (by_cost.min(usize::MAX as f64) as usize).max(16)
}

/// The largest n whose modal self-checks and normwise bound are formed
/// from the full n × n products (KΦ, MΦ, ΦᵀMΦ: O(n³), every entry exact to
/// rounding). Above it the residuals are exact through the sparse products
/// when K and M are sparse ([`sparse_check_terms`]) and probed otherwise,
/// and the orthogonality is probed ([`RANDOMIZED_PROBES`]).
pub const EXACT_CHECK_MAX_DIM: usize = 400;

/// The most nonzeros of K and M together for which the residuals of all n
/// modes are formed exactly from the sparse products, O(nnz·n): 64·n, so
/// that they cost about what the probes of a dense pencil do
/// (O(p·n²), p = [`RANDOMIZED_PROBES`]).
pub fn sparse_check_terms(n: usize) -> usize {
    64 * n
}

/// p, the Gaussian probe vectors of the randomised self-checks
/// ([`crate::modal`], "Self-checks at scale"). Each probe of a residual r
/// (or a row of ΦᵀMΦ − I) is zᵀr ~ N(0, ‖r‖²), so p·(estimate/‖r‖)² is
/// χ²_p: a pair whose error is ρ times the tolerance passes with
/// probability P(χ²_p ≤ p/ρ²), at p = 16 and ρ = [`PROBE_SAFETY`] = 10
/// below 4e-14 ((p/(2ρ²))^(p/2)/(p/2)! = 0.08⁸/8!).
pub const RANDOMIZED_PROBES: usize = 16;

/// ρ: a probed norm is bounded by ρ·estimate (an upper bound that fails
/// with probability below 4e-14 at p = [`RANDOMIZED_PROBES`]).
pub const PROBE_SAFETY: f64 = 10.0;

/// Whether the eigenvalue `k2` (rad²/s²) is a rigid-body zero: |k²| ≤ τ₀
/// (`zero_tolerance`) and not certified nonzero, i.e. `relative_bound` (the
/// b_i of the accuracy check, `None` when it could not be computed) is not
/// ≤ [`RELATIVE_ACCURACY_LIMIT`].
#[inline]
pub fn is_rigid_body(k2: f64, zero_tolerance: f64, relative_bound: Option<f64>) -> bool {
    k2.abs() <= zero_tolerance && !relative_bound.is_some_and(|b| b <= RELATIVE_ACCURACY_LIMIT)
}

/// τ₀/‖K‖_F = 64·n·ε/λ_min(M) (1/kg): the zero-eigenvalue tolerance per unit
/// Frobenius norm of K, for kernels that compare squares (τ₀² = s²·‖K‖²_F).
#[inline(always)]
pub fn zero_tolerance_per_stiffness(n: usize, mass_min_eigenvalue: f64) -> f64 {
    64.0 * n as f64 * f64::EPSILON / mass_min_eigenvalue
}

/// τ₀² = (64·n·ε/λ_min(M))²·‖K‖²_F ((rad²/s²)²) from ‖K‖²_F (`stiffness_norm2`):
/// the squared tolerance of kernels that compare squares.
#[inline(always)]
pub fn zero_tolerance_squared(n: usize, mass_min_eigenvalue: f64, stiffness_norm2: f64) -> f64 {
    let s = zero_tolerance_per_stiffness(n, mass_min_eigenvalue);
    s * s * stiffness_norm2
}

/// The zero rule |k²| ≤ τ₀ compared squared, (k²)² ≤ τ₀² (`tol_squared`,
/// [`zero_tolerance_squared`]), for kernels without `abs` or branches:
/// false for NaN. The map kernels apply it with no certificate
/// ([`is_rigid_body`] with `relative_bound = None`).
#[inline(always)]
pub fn within_zero_tolerance_squared(k2: f64, tol_squared: f64) -> bool {
    k2 * k2 <= tol_squared
}

/// The other side of the zero rule, for an eigenvalue k² = `num`/`den`
/// (den > 0) compared without dividing: (num)² > τ₀²·den², i.e. |k²| > τ₀
/// (false for NaN, so `!` of it fails a NaN cell). With `den_squared` = 1
/// it is the complement of [`within_zero_tolerance_squared`] for numbers.
#[inline(always)]
pub fn exceeds_zero_tolerance_squared(num: f64, den_squared: f64, tol_squared: f64) -> bool {
    num * num > tol_squared * den_squared
}

/// τ₀ = 64·n·ε·‖K‖_F/λ_min(M) (rad²/s²): eigenvalues with |k²| ≤ τ₀ are
/// rigid-body zeros, k² < −τ₀ is an error.
#[inline(always)]
pub fn zero_eigenvalue_tolerance(
    n: usize,
    stiffness_norm_fro: f64,
    mass_min_eigenvalue: f64,
) -> f64 {
    zero_tolerance_per_stiffness(n, mass_min_eigenvalue) * stiffness_norm_fro
}

/// The tolerance of the residual and orthogonality self-checks of an
/// eigenproblem of size n with κ(M) = `mass_condition`:
/// 256·n·ε·max(1, κ(M)) (used for K φ = k²Mφ and for the damped
/// (λ²M + λC + K)φ = 0).
pub fn residual_tolerance(n: usize, mass_condition: f64) -> f64 {
    let scale = mass_condition.max(1.0);
    256.0 * n as f64 * f64::EPSILON * scale
}

/// The constant c of the damped backward-error tolerance c·2n·ε
/// ([`damped_backward_error_tolerance`]).
pub const DAMPED_BACKWARD_ERROR_CONSTANT: f64 = 64.0;

/// The largest accepted backward error η(λ, x) of a non-classical damped
/// eigenpair of an n-DOF model: 64·2n·ε, independent of κ(M) and of the
/// units (η is scale-invariant). Why 64 and why no κ(M): the module
/// documentation of `damping::backward` (QZ on the scaled linearisation of
/// order 2n, no Cholesky factor of M).
pub fn damped_backward_error_tolerance(n: usize) -> f64 {
    DAMPED_BACKWARD_ERROR_CONSTANT * (2 * n) as f64 * f64::EPSILON
}

/// The largest off-diagonal |φᵢᵀCφⱼ| (φ mass-normalised undamped modes),
/// relative to the largest diagonal one, at which damping is classical: the
/// residual tolerance of the damped eigenproblem, so that a classical result
/// always passes its own check. (The commutator ‖CM⁻¹K − KM⁻¹C‖ is reported
/// too, but with repeated frequencies it vanishes for any C, while the modes
/// a solver returns need not diagonalise C: the modal test decides.)
pub fn classical_damping_tolerance(n: usize, mass_condition: f64) -> f64 {
    residual_tolerance(2 * n, mass_condition)
}

/// The size at or below which one of n computed quantities whose largest
/// magnitude is `top` is rounding noise and counts as exactly zero:
/// 64·n·ε·top (a rigid-body mode's modal damping φᵀCφ ≈ 1e-16 from a damper
/// it does not stretch; a rigid mode's component that should vanish).
pub fn rounding_floor(n: usize, top: f64) -> f64 {
    64.0 * n as f64 * f64::EPSILON * top
}

/// The largest accepted power-balance error of an exact (modal) damped run,
/// max|E(t) − E(0) + W_d(t)| relative to the largest energy
/// ([`crate::simulation`]'s balance): the exact response satisfies the
/// balance identically and the works are integrated to ~1e-13, so 1e-10
/// leaves three orders of margin while any error of the response above it
/// (a wrong eigenpair, a wrong C) is caught.
pub const POWER_BALANCE_EXACT_TOLERANCE: f64 = 1e-10;

/// Relative size below which a generalised force ∂U/∂qᵢ counts as zero, as
/// a fraction of the magnitude of its terms ([`crate::symbolic::Tape::magnitudes`]).
pub const EQUILIBRIUM_RELATIVE_TOLERANCE: f64 = 1e-10;

/// The largest |∂U/∂qᵢ| (N or N·m) at which q is an equilibrium, given the
/// magnitude of the terms of ∂U/∂qᵢ there: [`EQUILIBRIUM_RELATIVE_TOLERANCE`]
/// times it. A residual that is exactly zero always passes (so q = 0 of a
/// quadratic U, whose terms all vanish there, is an equilibrium).
pub fn equilibrium_tolerance(magnitude: f64) -> f64 {
    EQUILIBRIUM_RELATIVE_TOLERANCE * magnitude
}
