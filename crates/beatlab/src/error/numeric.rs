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
    /// A diagonal entry of the mass matrix is not positive: eᵢᵀ M eᵢ = M_ii ≤ 0
    /// proves M is not positive definite without an eigenvalue (an O(n)
    /// test, where the smallest eigenvalue costs O(n³)).
    #[error("mass matrix is not positive definite: M[{coordinate}, {coordinate}] = {value:e} (coordinate {index} has no inertia); every coordinate needs inertia")]
    MassWithoutInertia {
        /// The coordinate's name.
        coordinate: String,
        /// Its 1-based index.
        index: usize,
        /// M_ii (kg or kg·m²).
        value: f64,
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
    /// A self-check of one mode failed (the residual of its eigenpair, or
    /// its row of ΦᵀMΦ − I); the numbers are withheld.
    #[error("mode {index}: self-check failed: {check} = {value:.3e} exceeds tolerance {tolerance:.3e}; results withheld")]
    ModeSelfCheckFailed {
        /// 1-based mode index (the worst mode).
        index: usize,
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
    /// A derivative that does not exist at this point, or that beatlab does
    /// not compute exactly (it never falls back to finite differences).
    #[error("model {model}: ∂{quantity}/∂{parameter} is not available: {reason}")]
    NotDifferentiable {
        /// The model's name.
        model: String,
        /// The quantity (`q*`, `T_b`, `f2`).
        quantity: String,
        /// The parameter.
        parameter: String,
        /// Why.
        reason: String,
    },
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
