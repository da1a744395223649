//! The minimum-change solution: with more unknowns than active equations
//! the solutions form a set (a curve, a surface), and the design reported
//! is its point nearest the starting model in log-parameters,
//!
//! ```text
//! min ½‖u − u⁰‖₂²   subject to   e_A(u) = 0     (A: equations and violated constraints)
//! ```
//!
//! found from a solution u on the set by sequential quadratic programming
//! over the free coordinates F (a coordinate the update would push out of
//! the box is held at its bound and the step redone):
//!
//! ```text
//! step      min_δ  gᵀδ + ½ δᵀ H δ   s.t.   J_F δ = −e_A,     g = u_F − u⁰_F
//!           δ = −H⁻¹(g + J_Fᵀ μ),   (J_F H⁻¹ J_Fᵀ) μ = e_A − J_F H⁻¹ g
//! H         the Hessian of the Lagrangian L = ½‖u − u⁰‖² + μᵀ e_A, I + Σ μ_r ∇²e_r,
//!           estimated by BFGS from H₀ = I (Powell's damping keeps it positive definite):
//!           s = δ, y = s + (J(u + δ) − J(u))ᵀ μ;  sᵀy < 0.2 sᵀHs ⇒ y ← θ y + (1 − θ) H s,
//!           θ = 0.8 sᵀHs / (sᵀHs − sᵀy);  H ← H − H s sᵀ H / sᵀHs + y yᵀ / sᵀy
//! ```
//!
//! With H = I the step is the Gauss–Newton projection u⁺ = u⁰ + J_F⁺ (J_F (u −
//! u⁰) − e_A), whose fixed point is the first-order condition of the minimum
//! (e_A = 0, u − u⁰ orthogonal to the set's tangent space) and which is exact
//! in one step on a set that is flat in log-parameters (f = √(k/m)/2π:
//! ln k − ln m = const); it converges only linearly on a curved set (the
//! rate is the neglected curvature term Σ μ_r ∇²e_r), and the BFGS estimate
//! of that term makes the convergence superlinear (on the 20-DOF chain of
//! bench/tune.sh: from the model's own end 20 updates → 9, from the other
//! starts' 19–25 → 13–19). A step longer than the one before
//! resets H to I. It stops when the update is below 1e-12·(1 + ‖u‖) with
//! every row met ([`LeastChange::Reached`]); if it does not within 100
//! updates, or J_F loses full row rank, the solution it started from is kept
//! and says so ([`LeastChange::NotReached`]). With no active row (only
//! one-sided targets, all met) the solve's own end is kept
//! ([`LeastChange::PathEnd`]): the Levenberg–Marquardt path from u⁰ stops
//! where the last violated constraint became met; an isolated solution is
//! [`LeastChange::Isolated`].
//!
//! [`nearest_or_known`] also stops, as a duplicate, a projection whose
//! iterate enters the basin of a solution already found ([`Basin`],
//! `multistart.rs`).

use super::dense::{dot, norm};
use super::lm::{Bounds, LeastChange, Problem, Solve, Tolerances};
use super::residual::Rows;
use crate::linalg::small::{cholesky, cholesky_solve};

/// Projection updates before giving up.
const MAX_UPDATES: usize = 100;

/// A solution already found and the ball around it (max-norm radius in
/// ln p) from which a projection is taken to reach it (`multistart.rs`).
#[derive(Debug, Clone, PartialEq)]
pub struct Basin {
    /// The solution's log-parameters.
    pub u: Vec<f64>,
    /// The radius of the ball, max_j |Δu_j|.
    pub radius: f64,
}

/// The end of one projection.
#[derive(Debug, Clone, PartialEq)]
pub enum Projected {
    /// A solution (reached, or kept as the [`LeastChange`] says), with the
    /// max-norm distances from it of the projection's iterates, first to last.
    Solution(Solve, Vec<f64>),
    /// An iterate entered the basin of the known solution of this index,
    /// after this many residual evaluations in all (the solve's and the
    /// projection's).
    Known(usize, usize),
}

/// The nearest point to `origin` on the solution set through `from` (a met
/// solve); `from` itself when the set is a point or the projection fails,
/// its [`Solve::least_change`] saying which.
pub fn nearest(
    problem: &dyn Problem,
    bounds: &Bounds,
    origin: &[f64],
    from: Solve,
    tol: &Tolerances,
) -> Solve {
    match nearest_or_known(problem, bounds, origin, from, tol, &[]) {
        Projected::Solution(s, _) => s,
        Projected::Known(..) => unreachable!("no basin to enter"),
    }
}

/// [`nearest`], stopped as [`Projected::Known`] as soon as an iterate lies
/// in one of `known`'s balls.
pub fn nearest_or_known(
    problem: &dyn Problem,
    bounds: &Bounds,
    origin: &[f64],
    from: Solve,
    tol: &Tolerances,
    known: &[Basin],
) -> Projected {
    let n = problem.unknowns();
    let mut fixed = vec![false; n];
    let mut u = from.u.clone();
    let mut rows = from.rows.clone();
    let mut evaluations = from.evaluations;
    let mut path: Vec<Vec<f64>> = vec![u.clone()];
    let mut hessian = identity(n);
    let mut last_step = f64::INFINITY;
    let kept = |why: LeastChange, path: Vec<Vec<f64>>| {
        let s = Solve {
            least_change: why,
            ..from.clone()
        };
        let d = distances(&path, &s.u);
        Projected::Solution(s, d)
    };
    for k in 0..MAX_UPDATES {
        let active = rows.active();
        let free: Vec<usize> = (0..n).filter(|&j| !fixed[j]).collect();
        // No equation (every one-sided target met, none on its boundary
        // counted): the LM path from the origin stopped where the last
        // violated constraint became met, which is kept. Or a point.
        if active.is_empty() {
            return kept(LeastChange::PathEnd, path);
        }
        if active.len() >= free.len() {
            // Isolated from the start; after a bound was taken, the
            // projection could not finish.
            let why = if k == 0 {
                LeastChange::Isolated
            } else {
                LeastChange::NotReached
            };
            return kept(why, path);
        }
        let Some((next, mu)) = sqp_step(&rows, &active, &free, &hessian, &u, origin) else {
            return kept(LeastChange::NotReached, path);
        };
        if let Some(i) = known
            .iter()
            .position(|b| max_distance(&next, &b.u) <= b.radius)
        {
            return Projected::Known(i, evaluations);
        }
        let clamped = bounds.clamp(&next);
        if let Some(j) = (0..n).find(|&j| !fixed[j] && clamped[j] != next[j]) {
            fixed[j] = true;
            u[j] = clamped[j];
            match problem.rows(&u) {
                Ok(r) => rows = r,
                Err(_) => return kept(LeastChange::NotReached, path),
            }
            evaluations += 1;
            hessian = identity(n);
            last_step = f64::INFINITY;
            path.push(u.clone());
            continue;
        }
        let s: Vec<f64> = next.iter().zip(&u).map(|(a, b)| a - b).collect();
        let step = norm(&s);
        let Ok(new_rows) = problem.rows(&next) else {
            return kept(LeastChange::NotReached, path);
        };
        evaluations += 1;
        if step > last_step {
            hessian = identity(n);
        } else {
            update(&mut hessian, &s, &rows, &new_rows, &active, &mu);
        }
        last_step = step;
        u = next;
        rows = new_rows;
        path.push(u.clone());
        if step <= tol.step * (1.0 + norm(&u)) * 10.0 && rows.max_abs() <= tol.residual {
            let d = distances(&path, &u);
            return Projected::Solution(
                Solve {
                    u,
                    rows,
                    iterations: from.iterations + k + 1,
                    evaluations,
                    stop: from.stop,
                    least_change: LeastChange::Reached,
                },
                d,
            );
        }
    }
    kept(LeastChange::NotReached, path)
}

/// The SQP step's end point and multipliers μ (module doc), over `free`
/// (the other coordinates stay); `None` when J_F loses full row rank.
fn sqp_step(
    rows: &Rows,
    active: &[usize],
    free: &[usize],
    hessian: &[f64],
    u: &[f64],
    origin: &[f64],
) -> Option<(Vec<f64>, Vec<f64>)> {
    let n = u.len();
    let (f, m) = (free.len(), active.len());
    let mut h = vec![0.0; f * f];
    for (a, &i) in free.iter().enumerate() {
        for (b, &j) in free.iter().enumerate() {
            h[a * f + b] = hessian[i * n + j];
        }
    }
    let mut l = vec![0.0; f * f];
    if !cholesky(&h, f, &mut l) {
        return None;
    }
    let inv = |v: &[f64]| {
        let mut x = v.to_vec();
        cholesky_solve(&l, f, &mut x);
        x
    };
    let g: Vec<f64> = free.iter().map(|&j| u[j] - origin[j]).collect();
    let j_f: Vec<Vec<f64>> = active
        .iter()
        .map(|&r| free.iter().map(|&j| rows.jacobian[r][j]).collect())
        .collect();
    let hg = inv(&g);
    let hj: Vec<Vec<f64>> = j_f.iter().map(|row| inv(row)).collect();
    // S = J H⁻¹ Jᵀ (m × m, SPD for J of full row rank), b = e − J H⁻¹ g.
    let mut schur = vec![0.0; m * m];
    for r in 0..m {
        for c in 0..m {
            schur[r * m + c] = dot(&j_f[r], &hj[c]);
        }
    }
    let mut mu: Vec<f64> = (0..m)
        .map(|r| rows.values[active[r]] - dot(&j_f[r], &hg))
        .collect();
    let mut ls = vec![0.0; m * m];
    if !cholesky(&schur, m, &mut ls) {
        return None;
    }
    cholesky_solve(&ls, m, &mut mu);
    let mut next = u.to_vec();
    for (a, &j) in free.iter().enumerate() {
        next[j] = u[j] - hg[a] - (0..m).map(|r| hj[r][a] * mu[r]).sum::<f64>();
    }
    next.iter()
        .chain(&mu)
        .all(|v| v.is_finite())
        .then_some((next, mu))
}

/// The damped BFGS update of H (module doc) for the step `s` between the
/// points of `before` and `after`, with the multipliers `mu` of `active`.
fn update(
    hessian: &mut [f64],
    s: &[f64],
    before: &Rows,
    after: &Rows,
    active: &[usize],
    mu: &[f64],
) {
    let n = s.len();
    let mut y = s.to_vec();
    for (&r, &m) in active.iter().zip(mu) {
        for j in 0..n {
            y[j] += (after.jacobian[r][j] - before.jacobian[r][j]) * m;
        }
    }
    let hs: Vec<f64> = (0..n)
        .map(|i| dot(&hessian[i * n..(i + 1) * n], s))
        .collect();
    let shs = dot(s, &hs);
    let sy = dot(s, &y);
    if !(shs > 0.0) {
        return;
    }
    if sy < 0.2 * shs {
        let theta = 0.8 * shs / (shs - sy);
        for j in 0..n {
            y[j] = theta * y[j] + (1.0 - theta) * hs[j];
        }
    }
    let sy = dot(s, &y);
    if !(sy > 0.0) {
        return;
    }
    for i in 0..n {
        for j in 0..n {
            hessian[i * n + j] += y[i] * y[j] / sy - hs[i] * hs[j] / shs;
        }
    }
}

fn identity(n: usize) -> Vec<f64> {
    let mut h = vec![0.0; n * n];
    for i in 0..n {
        h[i * n + i] = 1.0;
    }
    h
}

/// max_j |a_j − b_j|.
pub fn max_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn distances(path: &[Vec<f64>], end: &[f64]) -> Vec<f64> {
    path.iter().map(|p| max_distance(p, end)).collect()
}
