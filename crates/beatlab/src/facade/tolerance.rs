//! [`Study::tolerances`]: the natural frequencies and the beat period of a
//! model whose parameters are known within tolerances — first order, Monte
//! Carlo, worst case — and whether the design is fragile.
//!
//! The mathematics is in [`crate::design::tolerance`] (what `c1=5%` means
//! under each distribution, the generator, the quantile, the worst-case
//! search, the fragility rule); this file composes it:
//!
//! 1. the tolerances are read and resolved against the model (`spec`);
//! 2. the first order from the exact gradients at the nominal point;
//! 3. N samples by the fast point engine (`monte_carlo`), their statistics
//!    without sorting (`statistics::summarize`);
//! 4. the worst case over the box, started also from the extreme samples;
//! 5. the limits checked against the 95 % interval.
//!
//! Units: parameters SI (their unit in `parameters[].unit`), frequencies in
//! Hz (`frequencies_hz`), T_b in s (`beat_period_s`).
//!
//! # Errors
//! [`ModelError::OutOfRange`] for a bad tolerance, limit, sample count,
//! quantile or bin count; [`ModelError::UnknownParameter`] with the closest
//! name; the points' errors at the first failing sample.

use super::Study;
use crate::design::tolerance::gradient::quantity_gradients;
use crate::design::tolerance::limit::{check, quantity_names, SPREAD_INTERVAL};
use crate::design::tolerance::monte_carlo::{self, sample_point};
use crate::design::tolerance::points::PointEngine;
use crate::design::tolerance::spec::{resolve, TRUNCATION_SIGMAS};
use crate::design::tolerance::statistics::{summarize, summarize_blocks, Summary};
use crate::design::tolerance::worst_case::{worst_case, Problem};
use crate::error::{ModelError, Result};
use rayon::prelude::*;
use serde::Serialize;
use std::ops::Range;

pub use crate::design::tolerance::{
    Distribution, Extreme, FirstOrder, Histogram, Limit, LimitAmount, LimitCheck, QuantileValue,
    ResolvedTolerance, SampleStatistics, Tolerance, WorstCase,
};

/// The quantiles reported by default: 0.1 %, 2.5 %, 50 %, 97.5 %, 99.9 %.
pub const DEFAULT_QUANTILES: [f64; 5] = [0.001, 0.025, 0.5, 0.975, 0.999];
/// Histogram bins by default.
pub const DEFAULT_HISTOGRAM_BINS: usize = 40;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 100_000;
/// The generator's name in the result.
pub const GENERATOR: &str = "splitmix64-counter";

/// Whether a result keeps the sampled table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SampleTable {
    /// Statistics only (default).
    #[default]
    Drop,
    /// Keep the parameter values and quantities of every sample.
    Keep,
}

/// The options of [`Study::tolerances`].
#[derive(Debug, Clone, PartialEq)]
pub struct ToleranceOptions {
    /// `NAME=P%` or `NAME=±Q [unit]`, one per parameter. Required (no default).
    pub tolerances: Vec<String>,
    /// Default [`Distribution::Normal`] (σ = the tolerance, truncated at ±3σ).
    pub distribution: Distribution,
    /// N, default [`DEFAULT_SAMPLES`].
    pub samples: u64,
    /// Default 0.
    pub seed: u64,
    /// p of the reported quantiles, each in [0, 1]; default [`DEFAULT_QUANTILES`].
    pub quantiles: Vec<f64>,
    /// Default [`DEFAULT_HISTOGRAM_BINS`] (1 to 10 000).
    pub histogram_bins: usize,
    /// `QUANTITY=P%` or `QUANTITY=±Q`; default none.
    pub limits: Vec<String>,
    /// Default [`SampleTable::Drop`].
    pub table: SampleTable,
}

impl Default for ToleranceOptions {
    fn default() -> Self {
        Self {
            tolerances: Vec::new(),
            distribution: Distribution::Normal,
            samples: DEFAULT_SAMPLES,
            seed: 0,
            quantiles: DEFAULT_QUANTILES.to_vec(),
            histogram_bins: DEFAULT_HISTOGRAM_BINS,
            limits: Vec::new(),
            table: SampleTable::Drop,
        }
    }
}

/// The result of [`Study::tolerances`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToleranceResult {
    /// The model's name.
    pub model: String,
    /// The distribution of every parameter.
    pub distribution: Distribution,
    /// The normal's truncation, in σ (`None` for uniform).
    pub truncation_sigmas: Option<f64>,
    /// N.
    pub samples: u64,
    /// The seed.
    pub seed: u64,
    /// [`GENERATOR`].
    pub generator: &'static str,
    /// The toleranced parameters.
    pub parameters: Vec<ResolvedTolerance>,
    /// f_1 … f_n, Hz.
    pub frequencies_hz: Vec<QuantityTolerance>,
    /// T_b of modes 1 and 2, s (`None` for n = 1).
    pub beat_period_s: Option<QuantityTolerance>,
    /// Vertices of the box scanned by the worst case.
    pub worst_case_vertices: usize,
    /// A point of the box where ω₁ = ω₂ (SI, per parameter), if any: T_b unbounded.
    pub coalescence_in_box_si: Option<Vec<f64>>,
    /// The limits and their verdicts.
    pub limits: Vec<LimitCheck>,
    /// Whether any limit is exceeded.
    pub fragile: bool,
    /// The samples, when kept ([`SampleTable::Keep`]).
    #[serde(skip)]
    pub table: Option<Samples>,
}

/// Every sample's parameters and quantities (row-major).
#[derive(Debug, Clone, PartialEq)]
pub struct Samples {
    /// N × d parameter values, SI.
    pub parameters_si: Vec<f64>,
    /// N × q quantities: f_1 … f_n (Hz), T_b (s; +∞ when degenerate).
    pub quantities: Vec<f64>,
    /// The quantities' names (`f1`, …, `T_b`).
    pub names: Vec<String>,
}

/// One quantity's tolerance analysis (values in its unit: Hz or s).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QuantityTolerance {
    /// `f1`, …, `T_b`.
    pub name: String,
    /// q₀ at the nominal parameters (`None`: T_b degenerate there).
    pub nominal: Option<f64>,
    /// The first-order spread (`None`: not differentiable at the nominal point).
    pub first_order: Option<FirstOrder>,
    /// The Monte Carlo statistics.
    pub monte_carlo: SampleStatistics,
    /// The extremes over the box.
    pub worst_case: WorstCase,
}

impl Study {
    /// The tolerance analysis of `o` (module doc).
    ///
    /// # Errors
    /// See the module documentation.
    pub fn tolerances(&self, o: &ToleranceOptions) -> Result<ToleranceResult> {
        self.tolerances_of(o, None)
    }

    /// The quantities of samples `range` (of the run `o` describes),
    /// row-major: what a worker of a distributed run computes. Joined in
    /// order over [0, N), they are the table [`Study::tolerances`] samples.
    ///
    /// # Errors
    /// As [`Study::tolerances`], for the tolerances and the samples.
    pub fn tolerance_samples(&self, o: &ToleranceOptions, range: Range<u64>) -> Result<Vec<f64>> {
        let model = self.model();
        let tol = resolve(model, &parse_all(&o.tolerances)?, o.distribution)?;
        let engine = PointEngine::new(model, &tol)?;
        monte_carlo::run(&engine, &tol, o.distribution, o.seed, range)
    }

    /// [`Study::tolerances`] with the quantities of the N samples given
    /// (from [`Study::tolerance_samples`] over [0, N)) instead of computed.
    ///
    /// # Errors
    /// As [`Study::tolerances`]; a table whose length is not N × q.
    pub fn tolerances_from_samples(
        &self,
        o: &ToleranceOptions,
        quantities: Vec<f64>,
    ) -> Result<ToleranceResult> {
        self.tolerances_of(o, Some(quantities))
    }

    fn tolerances_of(
        &self,
        o: &ToleranceOptions,
        given: Option<Vec<f64>>,
    ) -> Result<ToleranceResult> {
        let model = self.model();
        let tol = resolve(model, &parse_all(&o.tolerances)?, o.distribution)?;
        check_options(o)?;
        let engine = PointEngine::new(model, &tol)?;
        let n = engine.dof();
        let q = engine.quantities();
        let names = quantity_names(n);
        let limits: Vec<Limit> = o
            .limits
            .iter()
            .map(|l| Limit::parse(l, n))
            .collect::<Result<_>>()?;
        let nominal_at: Vec<f64> = tol.iter().map(|t| t.nominal_si).collect();
        let nominal = quantity_gradients(&engine, model, &tol, &nominal_at)?;
        let first = crate::design::tolerance::first_order::first_order(&nominal, &tol);
        let (columns, blocks): (Vec<Vec<f64>>, _) = match given {
            Some(t) if t.len() as u64 != o.samples * q as u64 => {
                return Err(ModelError::OutOfRange {
                    field: "samples".into(),
                    value: format!("a table of {} values", t.len()),
                    allowed: format!("N × q = {} × {q} values", o.samples),
                }
                .into())
            }
            Some(t) => (
                (0..q)
                    .map(|c| t.iter().skip(c).step_by(q).copied().collect())
                    .collect(),
                None,
            ),
            None => {
                let s = monte_carlo::run_summarised(
                    &engine,
                    &tol,
                    o.distribution,
                    o.seed,
                    0..o.samples,
                )?;
                (s.columns, Some(s.blocks))
            }
        };
        let rows = o.samples as usize;
        // Per quantity: the statistics (the spread interval's quantiles
        // appended to the asked ones), and the samples of its extremes.
        let asked = o.quantiles.len();
        let probabilities: Vec<f64> = o
            .quantiles
            .iter()
            .chain(&SPREAD_INTERVAL)
            .copied()
            .collect();
        let summaries: Vec<Summary> = columns
            .par_iter()
            .enumerate()
            .map(|(c, col)| match &blocks {
                Some(b) => summarize_blocks(col, &b[c], &probabilities, o.histogram_bins),
                None => summarize(col, &probabilities, o.histogram_bins),
            })
            .collect();
        let at = |i: usize| {
            let mut p = vec![0.0; tol.len()];
            sample_point(&tol, o.distribution, o.seed, i as u64, &mut p);
            p
        };
        let extra: Vec<[Vec<f64>; 2]> = summaries
            .iter()
            .map(|s| [at(s.argmin), at(s.argmax)])
            .collect();
        let problem = Problem {
            engine: &engine,
            model,
            tolerances: &tol,
        };
        let worst = worst_case(&problem, &extra)?;
        let (stats, interval): (Vec<_>, Vec<_>) = summaries
            .into_iter()
            .map(|s| {
                let mut st = s.statistics;
                let spread: Vec<QuantileValue> = st.quantiles.split_off(asked);
                let value = |v: &QuantileValue| v.value.unwrap_or(f64::INFINITY);
                (st, [value(&spread[0]), value(&spread[1])])
            })
            .unzip();
        let checks: Vec<LimitCheck> = limits
            .iter()
            .map(|l| {
                let [lo, hi] = interval[l.index];
                check(l, nominal.values[l.index], lo, hi.is_finite().then_some(hi))
            })
            .collect();
        let fragile = checks.iter().any(|c| c.fragile);
        let mut quantities: Vec<QuantityTolerance> = names
            .iter()
            .zip(stats)
            .zip(first)
            .zip(worst.quantities)
            .enumerate()
            .map(|(i, (((name, mc), fo), wc))| QuantityTolerance {
                name: name.clone(),
                nominal: Some(nominal.values[i]).filter(|v| v.is_finite()),
                first_order: fo,
                monte_carlo: mc,
                worst_case: wc,
            })
            .collect();
        let beat = (n >= 2).then(|| quantities.pop()).flatten();
        let kept = (o.table == SampleTable::Keep).then(|| {
            let d = tol.len();
            let mut p = vec![0.0; rows * d];
            for (i, row) in p.chunks_exact_mut(d).enumerate() {
                sample_point(&tol, o.distribution, o.seed, i as u64, row);
            }
            Samples {
                parameters_si: p,
                quantities: monte_carlo::interleave(&columns),
                names: names.clone(),
            }
        });
        Ok(ToleranceResult {
            model: model.name().to_string(),
            distribution: o.distribution,
            truncation_sigmas: (o.distribution == Distribution::Normal)
                .then_some(TRUNCATION_SIGMAS),
            samples: o.samples,
            seed: o.seed,
            generator: GENERATOR,
            parameters: tol,
            frequencies_hz: quantities,
            beat_period_s: beat,
            worst_case_vertices: worst.vertices,
            coalescence_in_box_si: worst.coalescence_si,
            limits: checks,
            fragile,
            table: kept,
        })
    }
}

/// Every tolerance text parsed.
fn parse_all(texts: &[String]) -> Result<Vec<Tolerance>> {
    texts.iter().map(|t| Tolerance::parse(t)).collect()
}

/// Refuses quantiles outside [0, 1] and bin counts outside 1–10 000.
fn check_options(o: &ToleranceOptions) -> Result<()> {
    if let Some(p) = o.quantiles.iter().find(|p| !(0.0..=1.0).contains(*p)) {
        return Err(ModelError::OutOfRange {
            field: "quantiles".into(),
            value: p.to_string(),
            allowed: "each p in [0, 1]".into(),
        }
        .into());
    }
    if !(1..=10_000).contains(&o.histogram_bins) {
        return Err(ModelError::OutOfRange {
            field: "histogram_bins".into(),
            value: o.histogram_bins.to_string(),
            allowed: "1 to 10000".into(),
        }
        .into());
    }
    if o.samples == 0 {
        return Err(ModelError::OutOfRange {
            field: "samples".into(),
            value: "0".into(),
            allowed: "give at least 1 sample".into(),
        }
        .into());
    }
    Ok(())
}
