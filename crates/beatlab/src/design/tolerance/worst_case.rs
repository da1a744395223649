//! The worst case over the tolerance box: the smallest and largest value
//! of every quantity for parameters anywhere in the box
//! B = Π_j [p₀_j − h_j, p₀_j + h_j] (h_j: `spec.rs`, 3σ or the uniform bound).
//!
//! Method, in the scaled coordinates x_j = (p_j − p₀_j)/h_j ∈ [−1, 1]:
//!
//! 1. every vertex x ∈ {−1, 1}^d when d ≤ [`MAX_VERTEX_PARAMETERS`] (by the
//!    fast point engine) — a quantity monotone in each parameter over the
//!    box has its extremes there;
//! 2. from each start — the best vertex (or, past that d, the vertex the
//!    first-order signs predict), the nominal point, and any extra points a
//!    caller gives (the Monte Carlo's extreme samples) — a bounded local
//!    ascent: projected gradient steps x ← P(x + t·ĝ) along the exact
//!    scaled gradient g = h∘∇q (`gradient.rs`) normalised to ĝ = g/‖g‖∞
//!    (the norm over the coordinates free to move: not those on a face g
//!    pushes outward), so that t is measured in box half-widths whatever the quantity's
//!    unit (t = 2 crosses the box: a quantity monotone over the box reaches
//!    its vertex in a step or two), with Armijo backtracking (sufficient
//!    increase 10⁻⁴·gᵀΔx, t halved up to 50 times, the first step t = 2 and
//!    each next one starting at min(2t, 2)), at most [`MAX_ASCENT_STEPS`]
//!    steps, stopped when the projected step vanishes or the gain is
//!    ≤ 1e-14 relative. This finds an interior
//!    extreme (T_b near a coalescence is not monotone) and improves a vertex
//!    whose neighbourhood rises along a face.
//!
//! The result is a local search: it is exact for quantities monotone over
//! the box (the vertex scan) and otherwise the best of the local maxima
//! reached from the starts; the tests compare it with a dense grid.
//!
//! T_b is searched through the beat frequency Δω = ω₂ − ω₁ = 2π/T_b (smooth
//! while ω₁ ≠ ω₂): T_b's maximum is Δω's minimum. When that minimum
//! reaches a degenerate pair ([`crate::modal::is_degenerate`]) or the
//! sensitivities' cluster rule (λ₂ − λ₁ ≤ 1e-8·λ₂,
//! [`crate::rules::in_sensitivity_cluster`]: there the two modes are one
//! repeated eigenvalue for the derivatives, and Δω has no gradient to
//! follow further; a cone-shaped gap closes within that distance) the box
//! contains a coalescence: T_b is unbounded above (`max: None`) and the
//! point is reported — a result, not an error.

use super::gradient::quantity_gradients;
use super::points::PointEngine;
use super::spec::ResolvedTolerance;
use crate::error::Result;
use crate::model::Model;
use rayon::prelude::*;
use serde::Serialize;
use std::f64::consts::PI;

/// Most parameters whose 2^d vertices are scanned.
pub const MAX_VERTEX_PARAMETERS: usize = 12;
/// Most projected-gradient steps from one start.
pub const MAX_ASCENT_STEPS: usize = 200;

/// One extreme of a quantity over the box.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Extreme {
    /// The value (the quantity's unit); `None`: unbounded (T_b at a coalescence).
    pub value: Option<f64>,
    /// Where, SI, one value per toleranced parameter.
    pub at_si: Vec<f64>,
    /// Whether that point is a vertex of the box.
    pub on_vertex: bool,
}

/// The extremes of one quantity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorstCase {
    /// The smallest value over the box.
    pub min: Extreme,
    /// The largest value over the box.
    pub max: Extreme,
}

/// The worst case of every quantity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorstCaseResult {
    /// Per quantity (f_1 … f_n, T_b).
    pub quantities: Vec<WorstCase>,
    /// Vertices scanned (0 past [`MAX_VERTEX_PARAMETERS`]).
    pub vertices: usize,
    /// A point of the box where ω₁ = ω₂ (SI), when the box contains one.
    pub coalescence_si: Option<Vec<f64>>,
}

/// The problem: the engine, the model and the box.
pub struct Problem<'a> {
    /// The fast point engine.
    pub engine: &'a PointEngine<'a>,
    /// The model (for the gradients).
    pub model: &'a Model,
    /// The box.
    pub tolerances: &'a [ResolvedTolerance],
}

impl Problem<'_> {
    fn point(&self, x: &[f64]) -> Vec<f64> {
        self.tolerances
            .iter()
            .zip(x)
            .map(|(t, x)| t.nominal_si + t.half_width_si * x)
            .collect()
    }

    /// The objective of quantity `q` (T_b as Δω) at scaled `x`.
    fn value(&self, q: usize, x: &[f64]) -> Result<f64> {
        let mut ws = self.engine.workspace();
        let mut out = vec![0.0; self.engine.quantities()];
        self.engine.evaluate(&self.point(x), &mut ws, &mut out)?;
        Ok(objective(self.is_beat(q), out[q]))
    }

    /// The objective and its scaled gradient (`None` where not differentiable).
    fn gradient(&self, q: usize, x: &[f64]) -> Result<(f64, Option<Vec<f64>>)> {
        let g = quantity_gradients(self.engine, self.model, self.tolerances, &self.point(x))?;
        let v = g.values[q];
        let beat = self.is_beat(q);
        let grad = g.gradients[q].as_ref().map(|d| {
            d.iter()
                .zip(self.tolerances)
                .map(|(d, t)| {
                    let d = if beat { -2.0 * PI / (v * v) * d } else { *d };
                    d * t.half_width_si
                })
                .collect()
        });
        Ok((self.value(q, x)?, grad))
    }

    /// Whether modes 1 and 2 are one cluster at `p` (SI): the rule under
    /// which their derivatives are a repeated eigenvalue's
    /// ([`crate::rules::in_sensitivity_cluster`]).
    fn closed(&self, p: &[f64]) -> Result<bool> {
        let mut ws = self.engine.workspace();
        let ev = self.engine.eigenvalues(p, &mut ws)?;
        Ok(crate::rules::in_sensitivity_cluster(ev[0], ev[1]))
    }

    fn is_beat(&self, q: usize) -> bool {
        self.engine.dof() >= 2 && q == self.engine.dof()
    }
}

/// The searched function of a quantity: q itself, or Δω = 2π/T_b for T_b.
fn objective(beat: bool, v: f64) -> f64 {
    if beat {
        2.0 * PI / v
    } else {
        v
    }
}

/// The worst case of every quantity; `extra[q]` are further starts (SI)
/// for quantity q (its extreme Monte Carlo samples: the minimum first,
/// then the maximum).
///
/// # Errors
/// The errors of the points and gradients visited.
pub fn worst_case(problem: &Problem<'_>, extra: &[[Vec<f64>; 2]]) -> Result<WorstCaseResult> {
    let d = problem.tolerances.len();
    let nq = problem.engine.quantities();
    let vertices = if d <= MAX_VERTEX_PARAMETERS {
        1usize << d
    } else {
        0
    };
    let vertex = |v: usize| -> Vec<f64> {
        (0..d)
            .map(|j| if v >> j & 1 == 1 { 1.0 } else { -1.0 })
            .collect()
    };
    // Per vertex, the objectives of every quantity.
    let scanned: Vec<Vec<f64>> = (0..vertices)
        .into_par_iter()
        .map(|v| -> Result<Vec<f64>> { (0..nq).map(|q| problem.value(q, &vertex(v))).collect() })
        .collect::<Result<_>>()?;
    let nominal = vec![0.0; d];
    let mut out = Vec::with_capacity(nq);
    let mut coalescence = None;
    for q in 0..nq {
        let beat = problem.is_beat(q);
        // sense +1: the objective's maximum; −1: its minimum.
        let mut pair = [None, None];
        for (slot, sense) in [(0usize, -1.0), (1, 1.0)] {
            let mut starts: Vec<Vec<f64>> = vec![nominal.clone()];
            if vertices > 0 {
                let best = (0..vertices)
                    .max_by(|&a, &b| (sense * scanned[a][q]).total_cmp(&(sense * scanned[b][q])))
                    .map(vertex);
                starts.extend(best);
            } else if let (_, Some(g)) = problem.gradient(q, &nominal)? {
                starts.push(g.iter().map(|g| (sense * g).signum()).collect());
            }
            if let Some(e) = extra.get(q) {
                // The sample extreme of the same sense (objective's sense for T_b flips).
                let which = usize::from((sense > 0.0) != beat);
                starts.push(scaled(problem.tolerances, &e[which]));
            }
            let mut best: Option<(f64, Vec<f64>)> = None;
            for s in starts {
                let (v, x) = ascend(problem, q, sense, s)?;
                if best.as_ref().is_none_or(|(b, _)| sense * v > sense * b) {
                    best = Some((v, x));
                }
            }
            pair[slot] = best;
        }
        let [Some((lo, xlo)), Some((hi, xhi))] = pair else {
            unreachable!("every search has the nominal start")
        };
        let extreme = |v: f64, x: &[f64]| Extreme {
            value: if beat {
                let t = 2.0 * PI / v;
                t.is_finite().then_some(t)
            } else {
                Some(v)
            },
            at_si: problem.point(x),
            on_vertex: x.iter().all(|x| x.abs() == 1.0),
        };
        let (mut emin, emax) = (extreme(lo, &xlo), extreme(hi, &xhi));
        if beat {
            // Δω's minimum is T_b's maximum: unbounded at a coalescence.
            if emin.value.is_some() && problem.closed(&emin.at_si)? {
                emin.value = None;
            }
            if emin.value.is_none() {
                coalescence = Some(emin.at_si.clone());
            }
            out.push(WorstCase {
                min: emax,
                max: emin,
            });
        } else {
            out.push(WorstCase {
                min: emin,
                max: emax,
            });
        }
    }
    Ok(WorstCaseResult {
        quantities: out,
        vertices,
        coalescence_si: coalescence,
    })
}

/// The scaled coordinates of the point `p` (SI), clamped to the box.
fn scaled(tolerances: &[ResolvedTolerance], p: &[f64]) -> Vec<f64> {
    tolerances
        .iter()
        .zip(p)
        .map(|(t, p)| ((p - t.nominal_si) / t.half_width_si).clamp(-1.0, 1.0))
        .collect()
}

/// Projected gradient ascent of sense·objective from `x` (module doc).
fn ascend(problem: &Problem<'_>, q: usize, sense: f64, mut x: Vec<f64>) -> Result<(f64, Vec<f64>)> {
    const LONGEST: f64 = 2.0;
    let mut t = LONGEST;
    let (mut v, mut g) = problem.gradient(q, &x)?;
    for _ in 0..MAX_ASCENT_STEPS {
        let Some(grad) = g else { break };
        if v == 0.0 && problem.is_beat(q) {
            break;
        }
        // ‖g‖∞ over the coordinates the projection lets move (not those on
        // a face that g pushes outward), so that they move by t.
        let norm = grad
            .iter()
            .zip(&x)
            .filter(|(g, x)| !(x.abs() == 1.0 && sense * **g * **x > 0.0))
            .fold(0.0f64, |m, (g, _)| m.max(g.abs()));
        if !(norm > 0.0 && norm.is_finite()) {
            break;
        }
        let mut accepted = None;
        for _ in 0..50 {
            let y: Vec<f64> = x
                .iter()
                .zip(&grad)
                .map(|(x, g)| (x + t * sense * (g / norm)).clamp(-1.0, 1.0))
                .collect();
            if y == x {
                break;
            }
            let vy = problem.value(q, &y)?;
            let rise: f64 = grad
                .iter()
                .zip(y.iter().zip(&x))
                .map(|(g, (a, b))| sense * g * (a - b))
                .sum();
            if sense * (vy - v) >= 1e-4 * rise {
                accepted = Some((vy, y));
                break;
            }
            t *= 0.5;
        }
        let Some((vy, y)) = accepted else { break };
        let gain = sense * (vy - v);
        x = y;
        t = (2.0 * t).min(LONGEST);
        if gain <= 1e-14 * v.abs() {
            v = vy;
            break;
        }
        (v, g) = problem.gradient(q, &x)?;
    }
    Ok((v, x))
}
