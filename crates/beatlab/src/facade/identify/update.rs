//! [`Study::compare`] (`compare.rs`) and [`Study::update`]: model updating
//! from identified modes (`beatlab identify --model M --vary NAME=LO:HI`).
//!
//! OWNER: helper `update` (issue 30 item 5).
//!
//! The model's modes are paired with the identified ones once, at the
//! model's own values ([`Study::compare`]'s greedy rule); the `vary`
//! parameters (the `NAME=LO:HI` texts of `beatlab tune --vary`) are then
//! found by the tune solver ([`crate::design::targets::design`]: bounded
//! Levenberg–Marquardt in u = ln p from the model and the box's multistart
//! points, the end of least weighted cost) minimising
//!
//! ```text
//! χ²(u) = Σ_pairs ((f_i(u) − f̂_j)/σ_j)² + Σ_pairs (1 − MAC_ij(u))/σ_shape²
//! ```
//!
//! with the exact Jacobian of `problem.rs` (frequency sensitivities of
//! [`Study::sensitivities`], shape sensitivities of
//! [`Study::shape_sensitivities`]). f_i is the undamped natural frequency
//! of M and K, f̂_j the identified |λ|/2π: equal for classical damping,
//! first-order close otherwise (damping is not updated).
//!
//! **Confidence intervals.** At the solution u*, with J the rows' Jacobian
//! and W their weights, the covariance of u is
//!
//! ```text
//! C_u = (Jᵀ W² J)⁻¹,    σ(p_k) = p_k √(C_u)_kk,    95 %: p_k·exp(±1.96 √(C_u)_kk)
//! ```
//!
//! assuming independent Gaussian errors of the identified frequencies with
//! the stated σ (and shapes with σ_shape), a correct model, and a χ² that
//! is linear in u over the interval (C_u is not rescaled by χ²/(m − n): the
//! σ are taken as given, so the intervals scale ∝ σ). A parameter at a
//! bound, or a singular JᵀW²J (parameters the modes do not determine), has
//! no interval. The σ are the identification's own: the delete-a-block
//! jackknife of ERA and SSI-cov ([`crate::identify::time::blocks`]), the
//! residual variance of LSCF's refined poles. Measured
//! (`tests/identify_variance.rs`: the paper's model with c1 × 1.07 and
//! c2 × 0.94, free decays at 40 dB, 16 seeds, frequencies only): the RMS of
//! (p̂ − p)/σ(p) is 0.50 and every interval holds the truth — wider than
//! needed there, where the frequencies' own errors are calibrated (RMS
//! 0.92) but their correlation is not in W (independent errors assumed).
//!
//! **Self-check.** The residuals after are recomputed from an independent
//! [`Study::modes`] run of the updated model (not the solver's rows), and
//! the updated model's text (`model_text`, as `tune --write-model`) is read
//! back by [`crate::design::model_file::model_text`]'s own check.
//!
//! # Errors
//! As [`Study::compare`]; [`IdentifyError::FrequencySigma`] for a paired
//! mode whose σ is not positive and finite; the `vary` errors of
//! [`Study::tune`]; [`crate::design::model_file`]'s for the model text.

mod compare;
mod problem;

pub use compare::{
    mac, pair_modes, ChannelMap, Comparison, ExchangeComparison, MappedChannel, ModePair,
};

use super::IdentifyResult;
use crate::design::model_file::model_text;
use crate::design::targets::{design, normal_equations, solve_spd, Search, Stop};
use crate::error::{IdentifyError, Result};
use crate::facade::{ModelProblem, ModesOptions, Study};
use compare::restrict_measured;
use problem::{Observed, UpdateProblem};
use serde::Serialize;
use std::path::PathBuf;

/// σ of a shape row by default: 0.01 of the shape's norm.
pub const DEFAULT_SHAPE_SIGMA: f64 = 0.01;

/// The two-sided 95 % quantile of the normal distribution.
pub const Z_95: f64 = 1.959_963_984_540_054;

/// Whether the shapes enter the fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShapeRows {
    /// Frequencies only.
    Excluded,
    /// The shape rows of `problem.rs` with this σ (relative to the shape's norm).
    Included {
        /// σ_shape (> 0).
        sigma: f64,
    },
}

impl Default for ShapeRows {
    fn default() -> Self {
        Self::Included {
            sigma: DEFAULT_SHAPE_SIGMA,
        }
    }
}

/// The model file's text, for the updated model's text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelSource {
    /// The model file's text (a preset's: [`crate::facade::preset_source`]).
    pub text: String,
    /// The folder its matrix files are read from (`None` for a preset).
    pub base: Option<PathBuf>,
}

/// What [`Study::update`] solves; `vary` is required.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct UpdateOptions {
    /// `NAME=LO:HI` per varied parameter (as `tune --vary`). No default.
    pub vary: Vec<String>,
    /// Channels → coordinates. Default [`ChannelMap::ByName`].
    pub channels: ChannelMap,
    /// Default [`ShapeRows::Included`] with σ = [`DEFAULT_SHAPE_SIGMA`] (0.01).
    pub shapes: ShapeRows,
    /// The solver's search. Default [`Search::default`] (16 starts, seed 28,
    /// residual 1e-12, step 1e-13, gradient 1e-10, 200 iterations).
    pub search: Search,
    /// The model's text, for `model_text`. Default `None`: no text.
    pub source: Option<ModelSource>,
}

/// One updated parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParameterEstimate {
    /// Its name.
    pub parameter: String,
    /// The model's value, SI.
    pub start_si: f64,
    /// The updated value, SI.
    pub updated_si: f64,
    /// σ = p √(C_u)_kk, SI; `None` at a bound or for a singular JᵀW²J.
    pub sigma_si: Option<f64>,
    /// p·exp(±1.96 √(C_u)_kk), SI; `None` as `sigma_si`.
    pub interval_95_si: Option<[f64; 2]>,
    /// `lower` or `upper` when held at a bound.
    pub at_bound: Option<&'static str>,
}

/// A paired mode's residual at one point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeResidual {
    /// The model's mode, 1-based.
    pub model_mode: usize,
    /// The identified mode, 1-based.
    pub identified_mode: usize,
    /// The model's frequency there, Hz.
    pub model_frequency_hz: f64,
    /// f̂, Hz.
    pub identified_frequency_hz: f64,
    /// (f − f̂)/σ.
    pub normalized_residual: f64,
    /// MAC there.
    pub mac: f64,
}

/// The residuals at one point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Residuals {
    /// Per pair.
    pub modes: Vec<ModeResidual>,
    /// χ² (module doc).
    pub chi_square: f64,
}

/// The result of [`Study::update`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UpdateResult {
    /// The model's name.
    pub model: String,
    /// Why the solve stopped (`met`: every row zero to 1e-12).
    pub stop: Stop,
    /// The updated parameters, in the order varied.
    pub parameters: Vec<ParameterEstimate>,
    /// The correlation matrix of the parameters (`None` when C_u is singular).
    pub correlation: Option<Vec<Vec<f64>>>,
    /// Rows minus unknowns.
    pub degrees_of_freedom: isize,
    /// At the model's values.
    pub before: Residuals,
    /// At the updated values (an independent modes run).
    pub after: Residuals,
    /// The updated model file's text, when the options gave the source.
    pub model_text: Option<String>,
    /// Starts run.
    pub starts: usize,
    /// Modal evaluations.
    pub evaluations: usize,
}

impl Study {
    /// Updates the `vary` parameters to the identified modes (module doc).
    ///
    /// # Errors
    /// As the module doc.
    pub fn update(
        &self,
        identified: &IdentifyResult,
        options: &UpdateOptions,
    ) -> Result<UpdateResult> {
        let comparison = self.compare_with(identified, &options.channels)?;
        let model = self.model();
        let varied = crate::facade::parse_all_vary(model, &options.vary)?;
        let observed = comparison
            .pairs
            .iter()
            .map(|p| {
                let sigma = p.identified_frequency_sigma_hz;
                if !(sigma.is_finite() && sigma > 0.0) {
                    return Err(IdentifyError::FrequencySigma {
                        mode: p.identified_mode,
                        sigma_hz: sigma,
                    }
                    .into());
                }
                let psi = restrict_measured(
                    &identified.modes[p.identified_mode - 1].shape,
                    &comparison.channels,
                );
                let norm = psi.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
                Ok(Observed {
                    model: p.model_mode - 1,
                    identified: p.identified_mode - 1,
                    frequency_hz: p.identified_frequency_hz,
                    sigma_hz: sigma,
                    shape: psi
                        .iter()
                        .map(|z| z / norm.max(f64::MIN_POSITIVE))
                        .collect(),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let base = ModelProblem::new(model.clone(), varied.clone(), Vec::new())?;
        let (bounds, origin) = (base.bounds(), base.origin());
        let problem = UpdateProblem {
            base,
            observed,
            coordinates: comparison
                .channels
                .iter()
                .map(|c| c.coordinate_index)
                .collect(),
            shape_sigma: match options.shapes {
                ShapeRows::Excluded => None,
                ShapeRows::Included { sigma } => Some(sigma),
            },
        };
        let found = design(&problem, &bounds, &origin, &options.search)?;
        let answer = found
            .answer()
            .expect("at least the model's own start")
            .clone();
        let rows = &answer.rows;
        let n = varied.len();
        let (a, _) = normal_equations(rows, n);
        let columns: Option<Vec<Vec<f64>>> = (0..n)
            .map(|k| {
                let mut e = vec![0.0; n];
                e[k] = 1.0;
                solve_spd(&a, 0.0, &e)
            })
            .collect();
        let updated = problem.base.model_at(&answer.u)?;
        let parameters = varied
            .iter()
            .enumerate()
            .map(|(k, v)| {
                let p = answer.u[k].exp();
                let at_bound =
                    bounds
                        .at_bound(&answer.u, k)
                        .map(|upper| if upper { "upper" } else { "lower" });
                let su = columns
                    .as_ref()
                    .filter(|_| at_bound.is_none())
                    .map(|c| c[k][k].sqrt());
                ParameterEstimate {
                    parameter: v.name.clone(),
                    start_si: origin[k].exp(),
                    updated_si: p,
                    sigma_si: su.map(|s| p * s),
                    interval_95_si: su.map(|s| [p * (-Z_95 * s).exp(), p * (Z_95 * s).exp()]),
                    at_bound,
                }
            })
            .collect();
        let correlation = columns.map(|c| {
            (0..n)
                .map(|i| {
                    (0..n)
                        .map(|j| c[i][j] / (c[i][i] * c[j][j]).sqrt())
                        .collect()
                })
                .collect()
        });
        let updated_study = Study::new(updated.clone());
        let model_text = match &options.source {
            Some(s) => Some(model_text(&s.text, s.base.as_deref(), &updated)?),
            None => None,
        };
        Ok(UpdateResult {
            model: model.name().to_string(),
            stop: answer.stop,
            parameters,
            correlation,
            degrees_of_freedom: rows.values.len() as isize - n as isize,
            before: residuals(self, &problem)?,
            after: residuals(&updated_study, &problem)?,
            model_text,
            starts: found.starts,
            evaluations: found.evaluations,
        })
    }
}

/// The residuals of `study`'s model against the problem's observed modes,
/// from an independent modes run (module doc).
fn residuals(study: &Study, problem: &UpdateProblem) -> Result<Residuals> {
    let modal = study.modes(&ModesOptions::default())?;
    let coordinates = &problem.coordinates;
    let mut chi_square = 0.0;
    let modes = problem
        .observed
        .iter()
        .map(|ob| {
            let m = &modal.modes[ob.model];
            let phi: Vec<f64> = coordinates
                .iter()
                .map(|&c| m.shape_mass_normalized[c])
                .collect();
            let mac = mac(&phi, &ob.shape);
            let r = (m.frequency_hz - ob.frequency_hz) / ob.sigma_hz;
            chi_square += r * r;
            if let Some(s) = problem.shape_sigma {
                chi_square += (1.0 - mac).max(0.0) / (s * s);
            }
            ModeResidual {
                model_mode: m.index,
                identified_mode: ob.identified + 1,
                model_frequency_hz: m.frequency_hz,
                identified_frequency_hz: ob.frequency_hz,
                normalized_residual: r,
                mac,
            }
        })
        .collect();
    Ok(Residuals { modes, chi_square })
}
