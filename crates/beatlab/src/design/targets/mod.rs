//! Target solving: the varied parameters p (each within [LO, HI]) that meet
//! the targets, found in the log-parameters u = ln p.
//!
//! ```text
//! 1. targets → dimensionless rows e(u) with their exact Jacobian        residual.rs (spec.rs parses them;
//!    frf-peak and transfer from the model's responses                   responses.rs, transfer.rs)
//! 2. from each start (the model, then shifted Halton points of the box):
//!    bounded Levenberg–Marquardt on ½‖W e‖²                             lm.rs, multistart.rs
//! 3. each met end moved to the nearest point of its solution set,
//!    min ‖u − u⁰‖ s.t. e_A(u) = 0 (the minimum-change solution), in waves;
//!    a projection entering the basin of a solution found stops           nearest.rs, multistart.rs
//! 4. distinct solutions (max |Δu_j| > 1e-6; one-sided targets only: one per
//!    connected feasible region), nearest u⁰ first: the first is the answer
//! 5. one unknown more than active equations: the curve through it,
//!    by pseudo-arclength continuation, both ways to the bounds           continuation.rs
//! 6. no start met the targets: the end of lowest cost is the closest achievable point
//! ```
//!
//! The problem is any [`Problem`] (rows and Jacobian at u); the model's own
//! is the facade's `ModelProblem` (`facade/tune/problem.rs`), whose
//! Jacobian comes from the exact modal sensitivities of
//! [`crate::design::sensitivity`] through `Study::sensitivities`. The small dense
//! algebra is in `dense.rs`.
//!
//! # Errors
//! [`design`] passes on the problem's error at the model's own point (the
//! starting model cannot be analysed); every other failure is a result
//! (an unmet design).

mod continuation;
mod dense;
mod kind;
mod lm;
mod multistart;
mod nearest;
mod residual;
mod responses;
mod secant;
mod spec;
mod transfer;

pub use continuation::{Branch, BranchEnd, H_MAX, H_MIN, H_START, MAX_POINTS};
pub use dense::solve_spd;
pub use lm::{
    cost, normal_equations, solve, Bounds, LeastChange, Problem, Solve, Stop, Tolerances,
};
pub use multistart::{
    distance, merge, solve_all, starts, Merged, BASIN_CAP, DEFAULT_SEED, DEFAULT_STARTS,
    MERGE_DISTANCE, SEGMENT_POINTS, WAVE,
};
pub use nearest::{max_distance, nearest, nearest_or_known, Basin, Projected};
pub use residual::{
    check_modes, errors, errors_with, quantity, rows, rows_with, ModalPoint, RowKind, Rows,
};
pub use responses::{is_response, resolve, Response};
pub use secant::{Model, Secant};
pub use spec::{parse_target, parse_vary, Relation, Target, TargetKind, Vary, TARGET_KINDS};
pub use transfer::{
    transfer, transfer_denominator, transfer_derivative, Transfer, TransferDerivative,
    TransferModes, MAX_SAMPLES,
};

use crate::error::Result;

/// How [`design`] searches; every field has a default.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Search {
    /// The stopping tests. Default [`Tolerances::default`].
    pub tolerances: Tolerances,
    /// Starting points, the model's own among them (≥ 1). Default
    /// [`DEFAULT_STARTS`] (16).
    pub starts: usize,
    /// Seed of the starts' shift. Default [`DEFAULT_SEED`] (28).
    pub seed: u64,
    /// Whether to trace the solution curve when there is one. Default
    /// [`Curve::Trace`].
    pub curve: CurveChoice,
}

/// Whether [`design`] traces a solution curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CurveChoice {
    /// Trace it when the solution set is a curve (the default).
    #[default]
    Trace,
    /// Do not.
    Skip,
}

impl Default for Search {
    fn default() -> Self {
        Self {
            tolerances: Tolerances::default(),
            starts: DEFAULT_STARTS,
            seed: DEFAULT_SEED,
            curve: CurveChoice::Trace,
        }
    }
}

/// The traced solution curve, in log-parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// The points, from one end to the other through the answer.
    pub points: Vec<Vec<f64>>,
    /// The signed arclength in ln p of each point from the answer.
    pub arclength: Vec<f64>,
    /// How the branch before and the branch after the answer ended.
    pub ends: [BranchEnd; 2],
}

/// What [`design`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// The distinct met solutions, nearest the origin first (each the
    /// nearest point of its solution set); empty when unmet.
    pub solutions: Vec<Solve>,
    /// When no start met the targets: the end of lowest cost.
    pub closest: Option<Solve>,
    /// The dimension of the solution set at the answer (unknowns off their
    /// bounds minus active equations; 0 for an isolated solution).
    pub dimension: usize,
    /// The curve through the answer when `dimension` is 1.
    pub curve: Option<Curve>,
    /// Starts run.
    pub starts: usize,
    /// Residual evaluations over all starts (their solves and projections).
    pub evaluations: usize,
}

impl Design {
    /// The answer: the nearest solution, or the closest point.
    pub fn answer(&self) -> Option<&Solve> {
        self.solutions.first().or(self.closest.as_ref())
    }
}

/// Solves `problem` in `bounds` from `origin` (the model's own u).
///
/// # Errors
/// The problem's error at `origin` (clamped).
pub fn design(
    problem: &dyn Problem,
    bounds: &Bounds,
    origin: &[f64],
    search: &Search,
) -> Result<Design> {
    let tol = &search.tolerances;
    // The model's own point must be analysable: its error is the user's.
    problem.rows(&bounds.clamp(origin))?;
    let points = starts(bounds, origin, search.starts, search.seed);
    let ends = multistart::solve_all(problem, bounds, &points, tol);
    Ok(finish(problem, bounds, origin, ends, points.len(), search))
}

/// The design from the starts' Levenberg–Marquardt ends (in start order,
/// [`solve_all`], computed here or elsewhere): steps 3 to 6 of the module
/// doc, by [`merge`].
pub fn finish(
    problem: &dyn Problem,
    bounds: &Bounds,
    origin: &[f64],
    ends: Vec<Solve>,
    starts: usize,
    search: &Search,
) -> Design {
    let tol = &search.tolerances;
    let Merged {
        solutions,
        closest,
        evaluations,
        ..
    } = merge(problem, bounds, origin, ends, tol);
    let (dimension, curve) = match solutions.first() {
        Some(best) => {
            let free = (0..best.u.len())
                .filter(|&j| bounds.at_bound(&best.u, j).is_none())
                .count();
            let dimension = free.saturating_sub(best.rows.active().len());
            let curve = (dimension == 1 && search.curve == CurveChoice::Trace)
                .then(|| trace_curve(problem, bounds, best, tol))
                .flatten();
            (dimension, curve)
        }
        None => (0, None),
    };
    Design {
        closest,
        solutions,
        dimension,
        curve,
        starts,
        evaluations,
    }
}

fn trace_curve(
    problem: &dyn Problem,
    bounds: &Bounds,
    best: &Solve,
    tol: &Tolerances,
) -> Option<Curve> {
    let [ahead, behind] = continuation::trace(problem, bounds, &best.u, &best.rows, tol)?;
    let mut points: Vec<Vec<f64>> = behind.points.iter().rev().cloned().collect();
    let first = points.len();
    points.push(best.u.clone());
    points.extend(ahead.points.iter().cloned());
    let mut arclength = vec![0.0; points.len()];
    for k in (0..first).rev() {
        arclength[k] = arclength[k + 1] - distance(&points[k], &points[k + 1]);
    }
    for k in first + 1..points.len() {
        arclength[k] = arclength[k - 1] + distance(&points[k], &points[k - 1]);
    }
    Some(Curve {
        points,
        arclength,
        ends: [behind.end, ahead.end],
    })
}
