//! [`Study::tune`]: the varied parameters solved for the targets
//! (`beatlab tune --vary … --target …`), by [`crate::design::targets`].
//!
//! Units: parameters in SI (`*_si`), frequencies in Hz, beat periods in s;
//! `change_log` is ‖ln p − ln p⁰‖₂ (dimensionless: 0.01 is about a 1 %
//! change), `arclength_log` the same along the curve.
//!
//! Every reported point is re-verified: its model (the study's with the
//! varied values replaced) is solved again by an independent
//! [`Study::modes`] run, and each target's relative error is read from
//! those frequencies ([`VERIFY_TOLERANCE`]). A design whose answer fails it
//! is reported unmet.
//!
//! # Errors
//! [`OptionError::Invalid`] (options `vary`, `targets`) for a malformed
//! or unknown parameter, bound, target or unit, or a mode the model does
//! not have; [`ModelError::OutOfRange`] for no `vary` or no `targets`
//! (field `vary`, `targets`), or a parameter varied twice; the model's
//! errors at its own point.

use super::{ModesOptions, Study};
use crate::design::targets::{
    check_modes, design, errors_with, parse_target, quantity, BranchEnd, Design, ModalPoint, Solve,
};
use crate::error::{ModelError, OptionError, Result};
use crate::model::Model;
use std::collections::BTreeMap;

mod ends;
mod point;
mod problem;
mod responses;

pub use ends::TuneEnds;
pub use problem::ModelProblem;
pub use responses::peak_grid;

pub use crate::design::model_file::{model_text, rewrite_parameters, WRITE_TOLERANCE};
pub use crate::design::targets::{
    parse_vary, CurveChoice, LeastChange, Relation, Search, Stop, Target, TargetKind, Tolerances,
    Vary, DEFAULT_SEED, DEFAULT_STARTS,
};
pub use crate::model::{model_source_text, names_a_file, preset_source};

/// The largest relative error of a target, read from an independent modes
/// run, for the design to count as met.
pub const VERIFY_TOLERANCE: f64 = 1e-10;

/// What [`Study::tune`] solves; `vary` and `targets` are required.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TuneOptions {
    /// `NAME=LO:HI` per varied parameter (the `--vary` texts). No default.
    pub vary: Vec<String>,
    /// The targets (the `--target` texts). No default.
    pub targets: Vec<String>,
    /// Multistart, tolerances, curve. Default [`Search::default`]: 16
    /// starts, seed 28, residual 1e-12, step 1e-13, gradient 1e-10, 200
    /// iterations, the curve traced when there is one.
    pub search: Search,
}

/// One point of a design: parameter values and how the targets fare there.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TunedPoint {
    /// The varied parameters' values, SI.
    pub parameters_si: BTreeMap<String, f64>,
    /// ‖ln p − ln p⁰‖₂.
    pub change_log: f64,
    /// The natural frequencies there, Hz (from the independent modes run).
    pub frequencies_hz: Vec<f64>,
    /// T_b of modes 1 and 2, s (null for one mode or coincident ones).
    pub beat_period_s: Option<f64>,
    /// Each target there.
    pub targets: Vec<TargetOutcome>,
    /// The varied parameters at a bound.
    pub active_bounds: Vec<ActiveBound>,
    /// The largest relative error (or violation) of any target.
    pub max_relative_error: f64,
    /// Whether this is its solution set's point of least change
    /// (`reached`, `isolated`, `path-end`, `not-reached`, `not-sought`).
    pub least_change: LeastChange,
}

/// A target at one point.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TargetOutcome {
    /// The target as written.
    pub target: String,
    /// The quantity there in SI (s, Hz, or a number); for separation the
    /// smallest neighbour gap, Hz; null for avoid.
    pub achieved_si: Option<f64>,
    /// Its relative error (or violation; 0 for a met constraint).
    pub relative_error: f64,
    /// Whether it is met to [`VERIFY_TOLERANCE`].
    pub met: bool,
}

/// A varied parameter held at a bound.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ActiveBound {
    /// The parameter.
    pub parameter: String,
    /// `lower` or `upper`.
    pub bound: &'static str,
    /// The bound's value, SI.
    pub value_si: f64,
}

/// The traced solution curve (one unknown more than active targets).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TuneCurve {
    /// The points in order; each meets every target.
    pub points: Vec<CurvePoint>,
    /// How each end was reached: `bound` (with `parameter`), `constraint`,
    /// `step-too-small` or `point-cap`.
    pub ends: [CurveEnd; 2],
}

/// A point of the curve.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CurvePoint {
    /// Signed arclength from the answer in ln p.
    pub arclength_log: f64,
    /// The varied parameters, SI.
    pub parameters_si: BTreeMap<String, f64>,
    /// The frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
}

/// An end of the curve.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CurveEnd {
    /// `bound`, `constraint`, `step-too-small` or `point-cap`.
    pub reason: &'static str,
    /// The parameter at its bound, for `bound`.
    pub parameter: Option<String>,
    /// `lower` or `upper`, for `bound`.
    pub bound: Option<&'static str>,
}

/// Whether the targets were met.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TuneStatus {
    /// Every target met, verified.
    Met,
    /// Not within the bounds: the answer is the closest achievable point.
    Unmet,
}

/// The result of [`Study::tune`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TuneResult {
    /// The model's name.
    pub model: String,
    /// Met or unmet.
    pub status: TuneStatus,
    /// The varied parameters and their bounds.
    pub varied: Vec<Vary>,
    /// The model's own values of them, SI.
    pub start_si: BTreeMap<String, f64>,
    /// The targets.
    pub targets: Vec<Target>,
    /// The answer: the met solution nearest the start (smallest change in
    /// log-parameters, the minimum-change point of a solution set), or the
    /// closest achievable point when unmet.
    pub answer: TunedPoint,
    /// Every distinct met solution, the answer first.
    pub solutions: Vec<TunedPoint>,
    /// Dimension of the solution set at the answer (0: isolated).
    pub solution_set_dimension: usize,
    /// The curve through the answer when that dimension is 1.
    pub curve: Option<TuneCurve>,
    /// Starts run.
    pub starts: usize,
    /// Modal evaluations (each one modes run with its sensitivities).
    pub evaluations: usize,
    /// Why the answer's solve stopped.
    pub stop: Stop,
}

impl TuneResult {
    /// The answer's parameter values as `(name, SI)` in the order varied.
    pub fn tuned_values(&self) -> Vec<(String, f64)> {
        self.varied
            .iter()
            .map(|v| (v.name.clone(), self.answer.parameters_si[&v.name]))
            .collect()
    }
}

impl Study {
    /// Solves the varied parameters for the targets (module doc).
    ///
    /// # Errors
    /// As the module doc.
    pub fn tune(&self, options: &TuneOptions) -> Result<TuneResult> {
        let problem = self.tune_problem(options)?;
        let found = design(
            &problem,
            &problem.bounds(),
            &problem.origin(),
            &options.search,
        )?;
        self.tune_report(&problem, found)
    }

    /// The options' varied parameters and targets as the model's problem.
    ///
    /// # Errors
    /// As the module doc.
    fn tune_problem(&self, options: &TuneOptions) -> Result<ModelProblem> {
        let model = self.model();
        let varied = parse_all_vary(model, &options.vary)?;
        if options.targets.is_empty() {
            return Err(required(
                "targets",
                "at least one target, e.g. beat-period=4s",
            ));
        }
        let targets: Vec<Target> = options
            .targets
            .iter()
            .map(|t| parse_target(t))
            .collect::<Result<_>>()?;
        check_modes(&targets, model.dof())?;
        ModelProblem::new(model.clone(), varied, targets)
    }

    /// The result of a design, every point verified (module doc).
    ///
    /// # Errors
    /// The model's errors at a reported point.
    fn tune_report(&self, problem: &ModelProblem, found: Design) -> Result<TuneResult> {
        let model = self.model();
        let (varied, targets) = (problem.varied().to_vec(), problem.targets().to_vec());
        let origin = problem.origin();
        let answer = found
            .answer()
            .expect("at least the model's own start")
            .clone();
        let point = |s: &Solve| self.verified_point(problem, &origin, s);
        let solutions: Vec<TunedPoint> =
            found.solutions.iter().map(point).collect::<Result<_>>()?;
        let answer_point = point(&answer)?;
        let status = if !found.solutions.is_empty() && answer_point.targets.iter().all(|t| t.met) {
            TuneStatus::Met
        } else {
            TuneStatus::Unmet
        };
        let curve = match &found.curve {
            Some(c) => Some(self.curve(problem, c)?),
            None => None,
        };
        let values = model.parameter_values();
        Ok(TuneResult {
            model: model.name().to_string(),
            status,
            start_si: varied
                .iter()
                .map(|v| (v.name.clone(), values[v.index]))
                .collect(),
            varied,
            targets,
            answer: answer_point,
            solutions,
            solution_set_dimension: found.dimension,
            curve,
            starts: found.starts,
            evaluations: found.evaluations,
            stop: answer.stop,
        })
    }

    /// The point `u` checked by an independent modes run of its model.
    fn verified_point(
        &self,
        problem: &ModelProblem,
        origin: &[f64],
        solve: &Solve,
    ) -> Result<TunedPoint> {
        let u = &solve.u[..];
        let tuned = Study::new(problem.model_at(u)?);
        let modes = tuned.modes(&ModesOptions::default())?;
        let f: Vec<f64> = modes.modes.iter().map(|m| m.frequency_hz).collect();
        let responses = responses::responses(&tuned, problem.targets(), responses::Want::Values)?;
        let errs = errors_with(problem.targets(), &f, &responses);
        let bounds = problem.bounds();
        let varied = problem.varied();
        let flat = ModalPoint {
            frequencies_hz: f.clone(),
            gradients: vec![Vec::new(); f.len()],
        };
        let targets = problem
            .targets()
            .iter()
            .zip(&errs)
            .zip(&responses_or_none(&responses, problem.targets().len()))
            .map(|((t, &e), r)| TargetOutcome {
                target: t.text.clone(),
                achieved_si: match (&t.kind, r) {
                    (_, Some(r)) => Some(r.value()),
                    (TargetKind::Separation, _) => {
                        f.windows(2).map(|w| w[1] - w[0]).reduce(f64::min)
                    }
                    (TargetKind::Avoid { .. }, _) => None,
                    _ => quantity(&t.kind, &flat).map(|(q, _)| q),
                },
                relative_error: e,
                met: e <= VERIFY_TOLERANCE,
            })
            .collect();
        let active_bounds = (0..u.len())
            .filter_map(|j| {
                bounds.at_bound(u, j).map(|upper| ActiveBound {
                    parameter: varied[j].name.clone(),
                    bound: if upper { "upper" } else { "lower" },
                    value_si: if upper {
                        varied[j].upper_si
                    } else {
                        varied[j].lower_si
                    },
                })
            })
            .collect();
        Ok(TunedPoint {
            parameters_si: named(varied, u),
            change_log: crate::design::targets::distance(u, origin),
            beat_period_s: modes.beat_period_s,
            frequencies_hz: f,
            targets,
            active_bounds,
            max_relative_error: errs.iter().copied().fold(0.0, f64::max),
            least_change: solve.least_change,
        })
    }

    fn curve(
        &self,
        problem: &ModelProblem,
        c: &crate::design::targets::Curve,
    ) -> Result<TuneCurve> {
        let varied = problem.varied();
        let points = c
            .points
            .iter()
            .zip(&c.arclength)
            .map(|(u, &s)| {
                Ok(CurvePoint {
                    arclength_log: s,
                    parameters_si: named(varied, u),
                    frequencies_hz: problem.modal_point(u)?.frequencies_hz,
                })
            })
            .collect::<Result<_>>()?;
        let end = |e: &BranchEnd| match e {
            BranchEnd::Bound { unknown, upper } => CurveEnd {
                reason: "bound",
                parameter: Some(varied[*unknown].name.clone()),
                bound: Some(if *upper { "upper" } else { "lower" }),
            },
            BranchEnd::Constraint => CurveEnd {
                reason: "constraint",
                parameter: None,
                bound: None,
            },
            BranchEnd::StepTooSmall => CurveEnd {
                reason: "step-too-small",
                parameter: None,
                bound: None,
            },
            BranchEnd::PointCap => CurveEnd {
                reason: "point-cap",
                parameter: None,
                bound: None,
            },
        };
        Ok(TuneCurve {
            points,
            ends: [end(&c.ends[0]), end(&c.ends[1])],
        })
    }
}

/// `responses` padded with `None` to one per target.
fn responses_or_none(
    responses: &[Option<crate::design::targets::Response>],
    count: usize,
) -> Vec<Option<crate::design::targets::Response>> {
    let mut r = responses.to_vec();
    r.resize(count, None);
    r
}

fn named(varied: &[Vary], u: &[f64]) -> BTreeMap<String, f64> {
    varied
        .iter()
        .zip(u)
        .map(|(v, x)| (v.name.clone(), x.exp()))
        .collect()
}

fn required(option: &'static str, allowed: &str) -> crate::Error {
    OptionError::invalid(option)(
        ModelError::OutOfRange {
            field: option.to_string(),
            value: "none".to_string(),
            allowed: allowed.to_string(),
        }
        .into(),
    )
}

/// The `vary` texts parsed against `model`, each parameter once (also
/// [`Study::update`]'s).
///
/// # Errors
/// As the module doc.
pub(crate) fn parse_all_vary(model: &Model, texts: &[String]) -> Result<Vec<Vary>> {
    if texts.is_empty() {
        return Err(required(
            "vary",
            "at least one NAME=LO:HI, e.g. c3=100:20000",
        ));
    }
    let mut out: Vec<Vary> = Vec::new();
    for t in texts {
        let v = parse_vary(model, t)?;
        if out.iter().any(|o| o.name == v.name) {
            return Err(OptionError::invalid("vary")(
                ModelError::Duplicate {
                    kind: "varied parameter",
                    name: v.name,
                }
                .into(),
            ));
        }
        out.push(v);
    }
    Ok(out)
}
