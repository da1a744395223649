//! Targets as residuals: each [`Target`] becomes one or more dimensionless
//! rows e(u) in the log-parameters u = ln p, with their exact gradients,
//! from the natural frequencies f_i(u) and ∂f_i/∂u_j at the point
//! ([`ModalPoint`]).
//!
//! ```text
//! quantity q           value                       gradient ∂q/∂u_j
//! f_N                  f_N                         g_N = ∂f_N/∂u_j
//! T_b (modes J, I)     1/|f_J − f_I|               −sgn(f_J − f_I)·(g_J − g_I)/(f_J − f_I)²
//! f_J / f_I            f_J/f_I                     (g_J f_I − f_J g_I)/f_I²
//! (ratios and separations by the one definition of crate::design::sensitivity::pairs)
//!
//! relative error       e = q/v − 1                 (v the target's value)
//! =   residual         e                           (an equation)
//! <=  residual         max(0, e)                   (a one-sided constraint: zero when met)
//! >=  residual         max(0, −e)
//! separation>=D        max(0, 1 − (f_{i+1} − f_i)/D) for each neighbouring pair i
//! avoid=A:B            min(f_i − A, B − f_i)/(B − A) when f_i is in (A, B), else 0, for each mode i
//! frf-peak<=P          max(0, q_k/P − 1) for each candidate peak q_k of the target's Response
//! transfer REL τ       as = <= >= above, of the Response's one value
//! ```
//!
//! frf-peak and transfer are read from a [`Response`] the problem computes
//! at the point (`responses.rs`), given to [`rows_with`] and [`errors_with`].
//!
//! A one-sided constraint is a *hinge* residual: the solver sees the
//! equation e = 0 while the constraint is violated and nothing once it is
//! met, so a solution meets it exactly at the boundary or strictly inside
//! (an active set decided at each point by the sign of e, not a penalty
//! weight to be tuned; ½‖r‖² stays continuously differentiable). For avoid
//! the residual pushes a frequency inside the band to its nearer edge.
//! Each row is multiplied by its target's weight W when the solver forms
//! ½‖W r‖²; the convergence test reads the unweighted e.
//!
//! # Errors
//! [`ModelError::OutOfRange`] (option `targets`) for a mode number above
//! the model's number of modes.

use super::kind::{Relation, Target, TargetKind};
use super::responses::{is_response, Response};
use crate::design::sensitivity::{
    frequency_ratio, frequency_ratio_derivative, frequency_separation,
    frequency_separation_derivative,
};
use crate::error::{ModelError, OptionError, Result};

/// The natural frequencies at a point and their gradients in the
/// log-parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalPoint {
    /// f_i, Hz, ascending.
    pub frequencies_hz: Vec<f64>,
    /// ∂f_i/∂(ln p_j), Hz: `gradients[i][j]`.
    pub gradients: Vec<Vec<f64>>,
}

/// Whether a row is an equation or a one-sided constraint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowKind {
    /// Always counted: an equation of the solution set.
    Equation,
    /// A hinge: an equation only while violated.
    Constraint,
}

/// The residual rows of all targets at one point.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Rows {
    /// e, unweighted, dimensionless.
    pub values: Vec<f64>,
    /// ∂e/∂u_j, one row per value.
    pub jacobian: Vec<Vec<f64>>,
    /// W of the row's target.
    pub weights: Vec<f64>,
    /// Equation or constraint.
    pub kinds: Vec<RowKind>,
    /// Index of the target the row belongs to.
    pub target: Vec<usize>,
}

impl Rows {
    fn push(&mut self, target: usize, t: &Target, kind: RowKind, value: f64, grad: Vec<f64>) {
        self.values.push(value);
        self.jacobian.push(grad);
        self.weights.push(t.weight);
        self.kinds.push(kind);
        self.target.push(target);
    }

    /// max |e| over the rows (0 when there are none).
    pub fn max_abs(&self) -> f64 {
        self.values.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// The rows that are equations at this point: equations, and violated
    /// constraints.
    pub fn active(&self) -> Vec<usize> {
        (0..self.values.len())
            .filter(|&r| self.kinds[r] == RowKind::Equation || self.values[r] != 0.0)
            .collect()
    }
}

/// Refuses a target naming a mode above `modes`.
///
/// # Errors
/// [`ModelError::OutOfRange`] under option `targets`.
pub fn check_modes(targets: &[Target], modes: usize) -> Result<()> {
    for t in targets {
        let highest = match t.kind {
            TargetKind::BeatPeriod { upper, lower } | TargetKind::Ratio { upper, lower } => {
                upper.max(lower)
            }
            TargetKind::Frequency { mode } => mode,
            TargetKind::Separation
            | TargetKind::Avoid { .. }
            | TargetKind::FrfPeak { .. }
            | TargetKind::Transfer { .. } => 1,
        };
        if highest > modes {
            return Err(OptionError::invalid("targets")(
                ModelError::OutOfRange {
                    field: format!("target {}", t.text),
                    value: format!("mode {highest}"),
                    allowed: format!("modes 1 to {modes} (the model's number of modes)"),
                }
                .into(),
            ));
        }
    }
    Ok(())
}

/// The quantity q of a scalar target (beat period, frequency, ratio) and
/// its gradient; `None` for separation and avoid, which have one row per
/// pair or mode, and for the response targets (frf-peak, transfer).
pub fn quantity(kind: &TargetKind, point: &ModalPoint) -> Option<(f64, Vec<f64>)> {
    let f = &point.frequencies_hz;
    let g = &point.gradients;
    let n = g.first().map_or(0, Vec::len);
    match *kind {
        TargetKind::Frequency { mode } => Some((f[mode - 1], g[mode - 1].clone())),
        TargetKind::BeatPeriod { upper, lower } => {
            let d = f[upper - 1] - f[lower - 1];
            let grad = (0..n)
                .map(|j| -d.signum() * (g[upper - 1][j] - g[lower - 1][j]) / (d * d))
                .collect();
            Some((1.0 / d.abs(), grad))
        }
        TargetKind::Ratio { upper, lower } => {
            let (fj, fi) = (f[upper - 1], f[lower - 1]);
            // f_I = 0 (a rigid-body mode): the ratio is infinite, with no
            // gradient; the row then cannot be met.
            let grad = (0..n)
                .map(|j| {
                    frequency_ratio_derivative(fi, fj, g[lower - 1][j], g[upper - 1][j])
                        .unwrap_or(0.0)
                })
                .collect();
            Some((frequency_ratio(fi, fj).unwrap_or(f64::INFINITY), grad))
        }
        TargetKind::Separation
        | TargetKind::Avoid { .. }
        | TargetKind::FrfPeak { .. }
        | TargetKind::Transfer { .. } => None,
    }
}

/// The rows of every target at `point`, for targets of the frequencies
/// alone: a response target (frf-peak, transfer) needs [`rows_with`] and
/// is here one row NaN (not evaluated), which no solve accepts.
pub fn rows(targets: &[Target], point: &ModalPoint) -> Rows {
    rows_with(targets, point, &[])
}

/// The rows of every target at `point`, `responses[k]` the [`Response`]
/// of target k when it is frf-peak or transfer (module doc).
pub fn rows_with(targets: &[Target], point: &ModalPoint, responses: &[Option<Response>]) -> Rows {
    let mut out = Rows::default();
    let f = &point.frequencies_hz;
    let g = &point.gradients;
    for (k, t) in targets.iter().enumerate() {
        let scale = |grad: &[f64], s: f64| grad.iter().map(|x| x * s).collect::<Vec<_>>();
        match t.kind {
            TargetKind::Separation => {
                for i in 0..f.len().saturating_sub(1) {
                    let e = 1.0 - frequency_separation(f[i], f[i + 1]) / t.value;
                    let grad: Vec<f64> = (0..g[i].len())
                        .map(|j| -frequency_separation_derivative(g[i][j], g[i + 1][j]) / t.value)
                        .collect();
                    hinge(&mut out, k, t, e, grad);
                }
            }
            TargetKind::Avoid { lower_hz, upper_hz } => {
                let width = upper_hz - lower_hz;
                for (fi, gi) in f.iter().zip(g) {
                    let (above, below) = ((fi - lower_hz) / width, (upper_hz - fi) / width);
                    let (e, grad) = if above <= 0.0 || below <= 0.0 {
                        (0.0, vec![0.0; gi.len()])
                    } else if above <= below {
                        (above, scale(gi, 1.0 / width))
                    } else {
                        (below, scale(gi, -1.0 / width))
                    };
                    out.push(k, t, RowKind::Constraint, e, grad);
                }
            }
            ref kind if is_response(kind) => {
                let n = g.first().map_or(0, Vec::len);
                match responses.get(k).and_then(Option::as_ref) {
                    Some(r) => {
                        for (q, grad) in &r.parts {
                            relative(&mut out, k, t, *q, grad);
                        }
                    }
                    None => out.push(k, t, RowKind::Equation, f64::NAN, vec![0.0; n]),
                }
            }
            _ => {
                let (q, grad) = quantity(&t.kind, point).expect("a scalar target");
                relative(&mut out, k, t, q, &grad);
            }
        }
    }
    out
}

/// The row of q against the target's value under its relation.
fn relative(out: &mut Rows, k: usize, t: &Target, q: f64, grad: &[f64]) {
    let scale = |s: f64| grad.iter().map(|x| x * s).collect::<Vec<_>>();
    let e = q / t.value - 1.0;
    match t.relation {
        Relation::Equal => out.push(k, t, RowKind::Equation, e, scale(1.0 / t.value)),
        Relation::AtMost => hinge(out, k, t, e, scale(1.0 / t.value)),
        Relation::AtLeast => hinge(out, k, t, -e, scale(-1.0 / t.value)),
    }
}

/// max(0, e) with its gradient (zero where met).
fn hinge(out: &mut Rows, k: usize, t: &Target, e: f64, grad: Vec<f64>) {
    if e > 0.0 {
        out.push(k, t, RowKind::Constraint, e, grad);
    } else {
        let n = grad.len();
        out.push(k, t, RowKind::Constraint, 0.0, vec![0.0; n]);
    }
}

/// Each target's largest relative error (or violation) at the frequencies
/// `f` alone (no gradients): the test the re-verification applies.
pub fn errors(targets: &[Target], frequencies_hz: &[f64]) -> Vec<f64> {
    errors_with(targets, frequencies_hz, &[])
}

/// [`errors`] with the response targets' values (`responses[k]` of
/// target k, as [`rows_with`]; gradients may be empty).
pub fn errors_with(
    targets: &[Target],
    frequencies_hz: &[f64],
    responses: &[Option<Response>],
) -> Vec<f64> {
    let point = ModalPoint {
        frequencies_hz: frequencies_hz.to_vec(),
        gradients: vec![Vec::new(); frequencies_hz.len()],
    };
    let r = rows_with(targets, &point, responses);
    let mut worst = vec![0.0_f64; targets.len()];
    for (v, &k) in r.values.iter().zip(&r.target) {
        worst[k] = worst[k].max(v.abs());
    }
    worst
}
