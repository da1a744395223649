//! Bounded Levenberg–Marquardt in the log-parameters u = ln p, on any
//! [`Problem`] that gives the residual rows and their exact Jacobian.
//!
//! ```text
//! cost      c(u) = ½ Σ_r (W_r e_r)²               A = Jᵀ W² J,  g = Jᵀ W² e
//! bounds    ln LO_j ≤ u_j ≤ ln HI_j
//! active    j held at its bound when u_j = ln LO_j and g_j > 0, or u_j = ln HI_j and g_j < 0
//! model     H = A, or A + S when that model predicted the last accepted step's
//!           decrease better (secant.rs: S the second-order term Gauss–Newton
//!           drops, by a structured secant update; it decides where the targets
//!           cannot be met, and S → 0 where they are)
//! step      (H_FF + λ I) δ_F = −g_F over the free set F, u' = clamp(u + δ)   (projection)
//!           (H + λI not positive definite: the step is retried with H = A)
//! gain      ρ = (c(u) − c(u')) / (−gᵀs − ½ sᵀ H s),  s = u' − u
//! accept    ρ > 1e-4: λ ← λ·max(1/3, 1 − (2ρ − 1)³), ν ← 2;  else λ ← λ·ν, ν ← 2ν   (Nielsen 1999)
//! λ₀        1e-3 · max_j A_jj
//! ```
//!
//! Stopping tests, in this order, each a [`Stop`]:
//! 1. [`Stop::Met`]: max_r |e_r| ≤ `residual` (default 1e-12), every
//!    target met to that relative error (the unweighted rows);
//! 2. [`Stop::Gradient`]: max over the free set of |g_j| / (‖W J_j‖ ‖W e‖)
//!    ≤ `gradient` (default 1e-10), the cosine between the residual and
//!    every free direction of the Jacobian (MINPACK's gtol): a stationary
//!    point that does not meet the targets (a least-squares compromise, or
//!    a bound in the way);
//! 3. [`Stop::Step`]: ‖s‖₂ ≤ `step` · (1 + ‖u‖₂) (default 1e-13) for an
//!    accepted step, a rejected step whose predicted decrease is below the
//!    rounding of c itself ((m + 2) ε c over m rows), or λ above 1e16
//!    after rejections: no progress left;
//! 4. [`Stop::IterationCap`]: `max_iterations` (default 200) steps.
//!
//! The clamp is the projection onto the box; holding the active set fixed
//! before solving makes the projected step a descent direction (the free
//! part is an LM step, the held part is zero), so the bounded iteration has
//! the unconstrained one's local quadratic convergence once the active set
//! settles.
//!
//! # Errors
//! The problem's error at the starting point; an error at a trial point
//! is a rejected step.

use super::dense::{dot, norm, solve_spd};
use super::residual::Rows;
use super::secant::{Model, Secant};
use crate::error::Result;

/// A target system: residual rows e(u) and ∂e/∂u at log-parameters u.
pub trait Problem: Sync {
    /// The number of unknowns n.
    fn unknowns(&self) -> usize;
    /// The rows at `u` (length n).
    ///
    /// # Errors
    /// A point where the model cannot be analysed.
    fn rows(&self, u: &[f64]) -> Result<Rows>;
}

/// The box of the log-parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Bounds {
    /// ln LO_j.
    pub lower: Vec<f64>,
    /// ln HI_j.
    pub upper: Vec<f64>,
}

impl Bounds {
    /// `u` clamped into the box.
    pub fn clamp(&self, u: &[f64]) -> Vec<f64> {
        u.iter()
            .enumerate()
            .map(|(j, &x)| x.clamp(self.lower[j], self.upper[j]))
            .collect()
    }

    /// The coordinates at a bound: `Some(false)` lower, `Some(true)` upper.
    pub fn at_bound(&self, u: &[f64], j: usize) -> Option<bool> {
        if u[j] <= self.lower[j] {
            Some(false)
        } else if u[j] >= self.upper[j] {
            Some(true)
        } else {
            None
        }
    }
}

/// The stopping tests; every field has a default.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// max |e| that counts as met. Default 1e-12.
    pub residual: f64,
    /// Relative step. Default 1e-13.
    pub step: f64,
    /// Scaled gradient (cosine). Default 1e-10.
    pub gradient: f64,
    /// Steps. Default 200.
    pub max_iterations: usize,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            residual: 1e-12,
            step: 1e-13,
            gradient: 1e-10,
            max_iterations: 200,
        }
    }
}

/// Why a solve stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Stop {
    /// Every target met.
    Met,
    /// A stationary point that does not meet them.
    Gradient,
    /// No progress.
    Step,
    /// The iteration cap.
    IterationCap,
}

/// Whether a solution is the point of least change of its solution set
/// (`nearest.rs`), and if not, why.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LeastChange {
    /// Not sought: the solver's own end (an unmet point).
    NotSought,
    /// The projection converged: the nearest point of the set to the start.
    Reached,
    /// The solution is isolated (as many active equations as free
    /// unknowns): there is no other point to choose from.
    Isolated,
    /// No active equation (every target a met one-sided constraint): the
    /// solver's path from the start, kept where it met the last one.
    PathEnd,
    /// The projection did not converge, lost rank or left the model's
    /// domain: the solver's end is kept — a solution, but not shown to be
    /// the nearest one.
    NotReached,
}

/// The end of one solve.
#[derive(Debug, Clone, PartialEq)]
pub struct Solve {
    /// The log-parameters reached.
    pub u: Vec<f64>,
    /// The rows there.
    pub rows: Rows,
    /// Accepted and rejected steps.
    pub iterations: usize,
    /// Residual evaluations.
    pub evaluations: usize,
    /// Why it stopped.
    pub stop: Stop,
    /// Whether it is the set's point of least change.
    pub least_change: LeastChange,
}

/// ½‖W e‖².
pub fn cost(rows: &Rows) -> f64 {
    0.5 * rows
        .values
        .iter()
        .zip(&rows.weights)
        .map(|(e, w)| (w * e).powi(2))
        .sum::<f64>()
}

/// (m + 2) ε c: the rounding bound of c = ½ Σ (W_r e_r)² over m rows; a
/// decrease predicted below it cannot be told from rounding.
fn unresolved(rows: &Rows, c: f64) -> f64 {
    (rows.values.len() + 2) as f64 * f64::EPSILON * c
}

/// A = JᵀW²J and g = JᵀW²e.
pub fn normal_equations(rows: &Rows, n: usize) -> (Vec<Vec<f64>>, Vec<f64>) {
    let mut a = vec![vec![0.0; n]; n];
    let mut g = vec![0.0; n];
    for (r, row) in rows.jacobian.iter().enumerate() {
        let w2 = rows.weights[r].powi(2);
        for i in 0..n {
            g[i] += w2 * row[i] * rows.values[r];
            for j in 0..n {
                a[i][j] += w2 * row[i] * row[j];
            }
        }
    }
    (a, g)
}

/// Minimises ½‖W e(u)‖² over the box from `start` (clamped first).
///
/// # Errors
/// The problem's error at the starting point.
pub fn solve(
    problem: &dyn Problem,
    bounds: &Bounds,
    start: &[f64],
    tol: &Tolerances,
) -> Result<Solve> {
    let n = problem.unknowns();
    let mut u = bounds.clamp(start);
    let mut rows = problem.rows(&u)?;
    let mut evaluations = 1;
    let mut c = cost(&rows);
    let (a0, _) = normal_equations(&rows, n);
    let mut lambda = 1e-3 * (0..n).map(|j| a0[j][j]).fold(1e-12, f64::max);
    let mut nu = 2.0;
    let mut iterations = 0;
    let mut secant = Secant::new(n);
    let stop = loop {
        if rows.max_abs() <= tol.residual {
            break Stop::Met;
        }
        if iterations >= tol.max_iterations {
            break Stop::IterationCap;
        }
        let (a, g) = normal_equations(&rows, n);
        let free: Vec<usize> = (0..n)
            .filter(|&j| match bounds.at_bound(&u, j) {
                Some(false) => g[j] <= 0.0,
                Some(true) => g[j] >= 0.0,
                None => true,
            })
            .collect();
        let rnorm = (2.0 * c).sqrt();
        let cosine = free
            .iter()
            .map(|&j| g[j].abs() / (a[j][j].sqrt() * rnorm).max(f64::MIN_POSITIVE))
            .fold(0.0, f64::max);
        if cosine <= tol.gradient {
            break Stop::Gradient;
        }
        if lambda > 1e16 {
            break Stop::Step;
        }
        iterations += 1;
        let h = secant.hessian(&a);
        let h_ff: Vec<Vec<f64>> = free
            .iter()
            .map(|&i| free.iter().map(|&j| h[i][j]).collect())
            .collect();
        let g_f: Vec<f64> = free.iter().map(|&j| -g[j]).collect();
        let Some(delta) = solve_spd(&h_ff, lambda, &g_f) else {
            match secant.model {
                // A + S + λI not positive definite: Gauss–Newton's model.
                Model::Augmented => secant.model = Model::GaussNewton,
                Model::GaussNewton => {
                    lambda *= nu;
                    nu *= 2.0;
                }
            }
            continue;
        };
        let mut trial = u.clone();
        for (k, &j) in free.iter().enumerate() {
            trial[j] += delta[k];
        }
        let trial = bounds.clamp(&trial);
        let s: Vec<f64> = trial.iter().zip(&u).map(|(t, x)| t - x).collect();
        let as_: Vec<f64> = a.iter().map(|row| dot(row, &s)).collect();
        let gauss_newton = -dot(&g, &s) - 0.5 * dot(&s, &as_);
        let predicted = match secant.model {
            Model::GaussNewton => gauss_newton,
            Model::Augmented => gauss_newton - secant.half_curvature(&s),
        };
        let evaluated = problem.rows(&trial);
        evaluations += 1;
        let accepted = match evaluated {
            Ok(new_rows) => {
                let c_new = cost(&new_rows);
                let rho = if predicted > 0.0 {
                    (c - c_new) / predicted
                } else {
                    -1.0
                };
                if rho > 1e-4 || (c_new < c && predicted <= 0.0) {
                    lambda *= (1.0 - (2.0 * rho - 1.0).powi(3)).max(1.0 / 3.0);
                    nu = 2.0;
                    let small = norm(&s) <= tol.step * (1.0 + norm(&u));
                    secant.update(&s, &rows, &new_rows, c - c_new, gauss_newton);
                    u = trial;
                    rows = new_rows;
                    c = c_new;
                    if small && rows.max_abs() > tol.residual {
                        break Stop::Step;
                    }
                    true
                } else {
                    false
                }
            }
            Err(_) => false,
        };
        if !accepted && predicted.abs() <= unresolved(&rows, c) {
            break Stop::Step;
        }
        if !accepted {
            lambda *= nu;
            nu *= 2.0;
        }
    };
    Ok(Solve {
        u,
        rows,
        iterations,
        evaluations,
        stop,
        least_change: LeastChange::NotSought,
    })
}
