//! The equilibrium q* about which a model is linearised: ∇U(q*) = 0.
//!
//! U is the whole potential: the `potential` expression plus ½ qᵀ K_el q of
//! the spring elements and the stiffness matrix, so
//!
//! ```text
//! g(q) = ∇U_expr(q) + K_el q          H(q) = ∇²U_expr(q) + K_el
//! ```
//!
//! A given point (the default q = 0, or `equilibrium = { q = value }`) is
//! checked: every |gᵢ| must be at most [`equilibrium_tolerance`] of the
//! magnitude of its terms ([`crate::symbolic::Tape::magnitudes`]), else
//! [`ModelError::NotAnEquilibrium`] names the coordinate and gᵢ.
//!
//! `"solve"` minimises U from the guess (default 0) by Newton's method with
//! Levenberg–Marquardt damping: the step solves (H + λI) δ = −g, with λ = 0
//! while H is positive definite and the step lowers U (or, where U changes
//! by no more than its rounding, ‖g‖: near q* U is flat to rounding while
//! ‖g‖ still falls; a step that raises U beyond its rounding is refused, as
//! it climbs towards a maximum or saddle), and λ raised
//! tenfold (from 10⁻¹²·max|Hᵢᵢ|) when it is not, until a step is accepted
//! or no longer changes q — not a fixed number of times, since far out on a
//! flat potential H can round to 0 (k·ln cosh x at x = 30: ∂²U =
//! k(1 − tanh²x) = 0 in doubles) and λ must then rise from 10⁻³²⁰ to the
//! size of ‖∇U‖/|q| before a step of the size of q is taken (the steps are
//! then those of steepest descent, λ⁻¹∇U, until H is positive definite
//! and trustworthy again). Near a minimum with
//! positive definite H the iteration is Newton's and converges
//! quadratically; it stops when the point passes the same check as a given
//! one (then up to three more Newton steps polish q* while they lower
//! ‖∇U‖, to rounding level), and fails after [`MAX_ITERATIONS`] iterations with
//! [`NumericError::EquilibriumNotFound`]. Minimising finds stable
//! equilibria; an unstable one is found only when it is the start itself
//! (an inverted pendulum started upright), and the model's assembly then
//! refuses it ([`ModelError::UnstableEquilibrium`]).

use super::derive::{upper_index, upper_len, Derived};
use crate::error::{ModelError, NumericError, Result};
use crate::linalg::small::{cholesky, cholesky_solve};
use crate::rules::{equilibrium_tolerance, EQUILIBRIUM_RELATIVE_TOLERANCE};
use crate::symbolic::Work;

/// Newton iterations before `"solve"` gives up.
pub const MAX_ITERATIONS: usize = 200;

/// Tenfold raises of λ within one iteration at most (10⁻³²⁴ to 10³⁰⁸ is
/// 632 of them; λ stops rising earlier when the step no longer moves q).
const MAX_DAMPING_RAISES: usize = 700;

/// ∇U, its magnitudes, ∇²U (full, row-major), M (full) and U at one point.
#[derive(Debug, Clone)]
pub(super) struct Statics {
    pub gradient: Vec<f64>,
    pub magnitude: Vec<f64>,
    pub hessian: Vec<f64>,
    pub mass: Vec<f64>,
    pub potential: f64,
    /// The magnitude of U's terms (its rounding is a few ε of it).
    pub potential_magnitude: f64,
}

/// Evaluates the statics of `d` at (params, q), with the elements' K_el
/// (row-major) added.
pub(super) fn statics(d: &Derived, params: &[f64], q: &[f64], k_el: &[f64]) -> Statics {
    let (n, p) = (d.n, d.p);
    let mut inputs = vec![0.0; p + 2 * n];
    inputs[..p].copy_from_slice(&params[..p]);
    inputs[p..p + n].copy_from_slice(q);
    let outs = d.statics.outputs();
    let (mut values, mut mags) = (vec![0.0; outs], vec![0.0; outs]);
    let mut work: Work = d.statics.work();
    d.statics
        .magnitudes(&inputs, &mut work, &mut values, &mut mags);
    let u = upper_len(n);
    let mut s = Statics {
        gradient: values[..n].to_vec(),
        magnitude: mags[..n].to_vec(),
        hessian: vec![0.0; n * n],
        mass: vec![0.0; n * n],
        potential: values[n + 2 * u],
        potential_magnitude: mags[n + 2 * u],
    };
    for i in 0..n {
        for j in 0..n {
            s.hessian[i * n + j] = values[n + upper_index(n, i, j)] + k_el[i * n + j];
            s.mass[i * n + j] = values[n + u + upper_index(n, i, j)];
        }
        for j in 0..n {
            let kq = k_el[i * n + j] * q[j];
            s.gradient[i] += kq;
            s.magnitude[i] += kq.abs();
            s.potential += 0.5 * q[i] * kq;
            s.potential_magnitude += (0.5 * q[i] * kq).abs();
        }
    }
    s
}

/// `x1 = 0.1, x2 = 0` for messages.
pub(crate) fn point(coordinates: &[String], q: &[f64]) -> String {
    coordinates
        .iter()
        .zip(q)
        .map(|(c, v)| format!("{c} = {}", crate::error::Shown(*v)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The first coordinate whose generalised force is not zero (index and
/// tolerance), or `None` at an equilibrium.
fn unbalanced(s: &Statics) -> Option<(usize, f64)> {
    s.gradient
        .iter()
        .zip(&s.magnitude)
        .enumerate()
        .map(|(i, (g, m))| (i, g.abs(), equilibrium_tolerance(*m)))
        .find(|&(_, g, tol)| !(g <= tol && g.is_finite()))
        .map(|(i, _, tol)| (i, tol))
}

/// Checks that `q` is an equilibrium.
///
/// # Errors
/// [`ModelError::NotAnEquilibrium`] naming the first unbalanced coordinate.
pub(super) fn check(
    d: &Derived,
    coordinates: &[String],
    params: &[f64],
    q: &[f64],
    k_el: &[f64],
) -> Result<()> {
    let s = statics(d, params, q, k_el);
    match unbalanced(&s) {
        None => Ok(()),
        Some((i, tolerance)) => Err(ModelError::NotAnEquilibrium {
            coordinate: coordinates[i].clone(),
            derivative: s.gradient[i],
            at: point(coordinates, q),
            tolerance,
            relative: EQUILIBRIUM_RELATIVE_TOLERANCE,
        }
        .into()),
    }
}

/// Up to [`POLISH_STEPS`] more Newton steps from an accepted point, each
/// kept only if it lowers ‖∇U‖: the acceptance test stops at 10⁻¹⁰ of the
/// terms, the polish takes q* to rounding level (one step of a linear
/// gradient from far away leaves an error of ε·|start|).
fn polish(d: &Derived, params: &[f64], mut q: Vec<f64>, mut s: Statics, k_el: &[f64]) -> Vec<f64> {
    let n = d.n;
    let norm = gradient_norm;
    let (mut l, mut step) = (vec![0.0; n * n], vec![0.0; n]);
    for _ in 0..POLISH_STEPS {
        if norm(&s.gradient) == 0.0 || !cholesky(&s.hessian, n, &mut l) {
            break;
        }
        for i in 0..n {
            step[i] = -s.gradient[i];
        }
        cholesky_solve(&l, n, &mut step);
        let trial: Vec<f64> = q.iter().zip(&step).map(|(x, dx)| x + dx).collect();
        let t = statics(d, params, &trial, k_el);
        if !(norm(&t.gradient) < norm(&s.gradient)) || unbalanced(&t).is_some() {
            break;
        }
        q = trial;
        s = t;
    }
    q
}

/// ‖g‖₂ without underflow (scaled by max|gᵢ|): near q* a gradient of
/// 1e-173 squares to 0, and a step from it to 0 must still count as lowering
/// ‖g‖.
fn gradient_norm(g: &[f64]) -> f64 {
    let top = g.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if top == 0.0 || !top.is_finite() {
        return top;
    }
    top * g.iter().map(|x| (x / top).powi(2)).sum::<f64>().sqrt()
}

/// U's change from `s` to `t` is within the rounding of U (a few ε of the
/// magnitude of its terms, [`POTENTIAL_ROUNDING`]): there a step can be
/// judged only by ‖∇U‖ (module doc). A step that raises U beyond its
/// rounding climbs, whatever it does to ‖∇U‖: a pendulum with a light bob,
/// whose first Newton step from θ = 0 jumped past the next maximum of U to
/// a point of smaller |∂U/∂θ|, had been walked off to θ = −2e15.
fn flat(s: &Statics, t: &Statics) -> bool {
    let magnitude = s.potential_magnitude.max(t.potential_magnitude);
    t.potential - s.potential <= POTENTIAL_ROUNDING * magnitude
}

/// The rounding of a computed U in units of the magnitude of its terms: 64ε
/// (a potential of a few dozen operations, each of error ε).
const POTENTIAL_ROUNDING: f64 = 64.0 * f64::EPSILON;

/// Newton steps after acceptance ([`polish`]).
const POLISH_STEPS: usize = 3;

/// Minimises U from `start` (module documentation).
///
/// # Errors
/// [`NumericError::EquilibriumNotFound`]; [`ModelError::NonFinite`] if ∇U
/// is not finite at the start.
pub(super) fn solve(
    d: &Derived,
    coordinates: &[String],
    params: &[f64],
    start: &[f64],
    k_el: &[f64],
) -> Result<Vec<f64>> {
    let n = d.n;
    let mut q = start.to_vec();
    let mut s = statics(d, params, &q, k_el);
    if let Some(i) = s.gradient.iter().position(|g| !g.is_finite()) {
        return Err(ModelError::NonFinite {
            field: format!(
                "∂U/∂{} at the start of equilibrium = \"solve\" ({})",
                coordinates[i],
                point(coordinates, &q)
            ),
            value: s.gradient[i],
        }
        .into());
    }
    let (mut a, mut l, mut step) = (vec![0.0; n * n], vec![0.0; n * n], vec![0.0; n]);
    let mut lambda = 0.0f64;
    let mut iterations = 0;
    while iterations < MAX_ITERATIONS {
        iterations += 1;
        if unbalanced(&s).is_none() {
            return Ok(polish(d, params, q, s, k_el));
        }
        let scale = (0..n)
            .map(|i| s.hessian[i * n + i].abs())
            .fold(0.0f64, f64::max)
            .max(f64::MIN_POSITIVE);
        let floor = 1e-12 * scale;
        let norm = gradient_norm;
        let mut accepted = false;
        // λ rises tenfold until a step is accepted or no longer moves q
        // (module docs): from the floor that can take hundreds of raises
        // when H rounds to 0, so the count only guards against a loop.
        for _ in 0..MAX_DAMPING_RAISES {
            if !lambda.is_finite() {
                break;
            }
            a.copy_from_slice(&s.hessian);
            for i in 0..n {
                a[i * n + i] += lambda;
            }
            if cholesky(&a, n, &mut l) {
                for i in 0..n {
                    step[i] = -s.gradient[i];
                }
                cholesky_solve(&l, n, &mut step);
                let trial: Vec<f64> = q.iter().zip(&step).map(|(x, dx)| x + dx).collect();
                if trial == q {
                    break; // the step no longer changes q: no progress possible
                }
                let t = statics(d, params, &trial, k_el);
                let finite = t.potential.is_finite() && t.gradient.iter().all(|g| g.is_finite());
                if finite
                    && (t.potential < s.potential
                        || (flat(&s, &t) && norm(&t.gradient) < norm(&s.gradient)))
                {
                    q = trial;
                    s = t;
                    lambda = if lambda <= floor { 0.0 } else { lambda / 10.0 };
                    accepted = true;
                    break;
                }
            }
            lambda = (10.0 * lambda).max(floor);
        }
        if !accepted {
            break;
        }
    }
    if unbalanced(&s).is_none() {
        return Ok(polish(d, params, q, s, k_el));
    }
    let residual = s.gradient.iter().fold(0.0f64, |m, g| m.max(g.abs()));
    Err(NumericError::EquilibriumNotFound {
        start: point(coordinates, start),
        iterations,
        at: point(coordinates, &q),
        residual,
    }
    .into())
}
