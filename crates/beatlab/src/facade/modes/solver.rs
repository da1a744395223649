//! Which eigensolver a request for the lowest modes runs: the sparse
//! shift-invert Lanczos of [`crate::sparse`] or the dense solver of
//! [`crate::modal`] (and [`crate::damping`]), one rule for
//! [`super::SolverChoice::PreferSparse`] (`modes --sparse`, `sweep --sparse`)
//! and for `Auto` past the dense limit.
//!
//! ```text
//! n > MAX_DENSE_DOF (5000)                          sparse (damping refused, SparseDamped)
//! damped model, no --above                          dense  (the damped modes; the sparse path solves Kφ = λMφ only)
//! 3·count ≥ n (DENSE_COUNT_DIVISOR), no --above     dense  (the whole spectrum costs less than a basis of 2·count + 20)
//! otherwise                                         sparse
//! ```
//!
//! The fraction: the Lanczos keeps a basis of m = min(n, 2·count + 20)
//! vectors, reorthogonalises against it and solves its m × m tridiagonal
//! eigenproblem every 1 + m/80 steps, O(n·m² + m⁴/80) in all; the dense
//! solver is O(n³) for every mode. Measured on fixed–fixed chains (release
//! build, 2 shared cores, `--no-shapes --json`): n = 1000, dense (every
//! mode) 1.05–1.33 s, sparse count 250 / 300 / 400 in 0.93 / 0.95 / 2.38 s
//! (count = n: 12.5 s); n = 2000, dense 8.1 s, sparse count 500 / 800 in
//! 3.7 / 9.9 s. The two meet near count = n/3 at both sizes, and the
//! dense cost grows as n³ like the sparse one at a fixed count/n, so the
//! rule is count ≥ n/3. With `--above` the modes are numbered by the
//! inertia at σ and the sparse path runs whatever the count. Past
//! [`MAX_DENSE_DOF`] the dense solver is not available (it forms n × n
//! matrices), so the sparse path runs for any count.

use crate::model::{Model, MAX_DENSE_DOF};
use serde::Serialize;

/// The dense solver runs from count ≥ n / DENSE_COUNT_DIVISOR (module doc).
pub const DENSE_COUNT_DIVISOR: usize = 3;

/// Why the dense solver runs for a request of the sparse path.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DenseReason {
    /// The model is damped: its damped modes need the dense solver.
    Damped,
    /// The count is at least n / [`DENSE_COUNT_DIVISOR`].
    LargeCount,
}

impl DenseReason {
    /// One line for the text output.
    pub fn describe(self, count: usize, n: usize) -> String {
        match self {
            Self::Damped => format!(
                "the model is damped and the sparse path computes undamped modes only; \
                 the dense solver computes its damped modes (n = {n} ≤ {MAX_DENSE_DOF})"
            ),
            Self::LargeCount => format!(
                "{count} of {n} modes is at least n/{DENSE_COUNT_DIVISOR}, where the dense solver is faster"
            ),
        }
    }
}

/// The solver the module doc's rule chooses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Solver {
    /// Shift-invert Lanczos on a sparse factor of K − σM.
    Sparse,
    /// The dense solver (every mode; damped modes for a damped model), with
    /// the reason when the rule chose it over the sparse one that was asked
    /// for (`None`: the dense solver as asked).
    Dense(Option<DenseReason>),
}

impl Solver {
    /// The solver for `count` modes of `model` (at or above `above_hz` when
    /// given), by the module doc's rule.
    pub fn choose(model: &Model, count: usize, above_hz: Option<f64>) -> Self {
        let n = model.dof();
        if n > MAX_DENSE_DOF || above_hz.is_some() {
            Self::Sparse
        } else if model.is_damped() {
            Self::Dense(Some(DenseReason::Damped))
        } else if DENSE_COUNT_DIVISOR * count >= n {
            Self::Dense(Some(DenseReason::LargeCount))
        } else {
            Self::Sparse
        }
    }
}
