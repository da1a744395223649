//! Time-domain identification: ERA (free decay, [`era`]) and
//! covariance-driven SSI (ambient, [`ssi_cov`]).
//!
//! OWNER: helper `time` (issue 30 item 2).
//!
//! Both build a block Hankel matrix of r block rows from the record
//! ([`lags`]: one GEMM pass over the samples), decompose it once for the
//! largest order and realise every order of the diagram by truncation
//! ([`realise`]): A_n's eigenvalues μ give λ = ln(μ)·f_s, the shapes C_n ψ.
//!
//! # The Hankel size
//!
//! ```text
//! r = max(2, ⌈2·n_max / m⌉)        (block rows; m channels, n_max the largest order)
//! ```
//!
//! so that the r·m singular values hold the largest order twice over (the
//! truncation always drops at least as many noise directions as it keeps),
//! unless [`TimeOptions::block_rows`] says otherwise. ERA uses every sample:
//! s = N − r columns; SSI-cov estimates the correlations R_0 … R_{2r} with
//! s = N − 2r terms each. Limits: r·m ≤ [`MAX_HANKEL_ROWS`] (the rm × rm
//! decomposition is O((rm)³)); the record needs N ≥ r + r·m samples (ERA)
//! or N ≥ 2r + 4·r·m (SSI-cov: at least 4 independent terms per correlation
//! entry), else [`IdentifyError::HankelTooShort`]. No decimation: the
//! record is used at its own rate (decimate first for a record sampled far
//! above its band: the r block rows then span too short a time).
//!
//! # Noise
//!
//! A record none of whose Hankel singular directions stands above its noise
//! floor (the rule of each method, [`realise`]) is noise:
//! [`IdentifyError::NoPhysicalMode`] before any diagram is drawn.
//!
//! # The diagram
//!
//! Each order n of [`Orders`] up to the Hankel matrix's numerical rank gives
//! its poles with Im λ > 0 (and, with a band, |λ|/2π inside it); orders
//! above the rank are left out (see [`realise`]).

pub mod blocks;
mod era;
mod lags;
mod realise;
mod ssi;

use super::record::TimeRecord;
use super::stabilise::mac;
use super::{IdentifiedMode, Method, OrderPoles, PoleStatus, StabilisationDiagram};
use super::{Uncertainty, UncertaintySource};
use crate::error::IdentifyError;
use crate::linalg::Complex64;
use blocks::Statistic;
use std::f64::consts::TAU;

/// The largest r·m (Hankel rows) accepted: 1200.
pub const MAX_HANKEL_ROWS: usize = 1200;
/// The largest model order accepted: 600.
pub const MAX_ORDER: usize = 600;

/// The orders fitted: the state dimension from `min` to `max` in `step`s.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Orders {
    /// Smallest order (≥ 1; a mode is a complex pair: 2 states). Default 2.
    pub min: usize,
    /// Largest order (min … [`MAX_ORDER`]). Default 40.
    pub max: usize,
    /// Step (≥ 1; even keeps whole pairs). Default 2.
    pub step: usize,
}

impl Default for Orders {
    fn default() -> Self {
        Self {
            min: 2,
            max: 40,
            step: 2,
        }
    }
}

impl Orders {
    /// Validated orders: 1 ≤ min ≤ max ≤ [`MAX_ORDER`], step ≥ 1.
    ///
    /// # Errors
    /// [`IdentifyError::InvalidOrders`] naming the field, its value and what
    /// is allowed.
    pub fn new(min: usize, max: usize, step: usize) -> Result<Self, IdentifyError> {
        let bad = |field, value, allowed: String| {
            Err(IdentifyError::InvalidOrders {
                field,
                value,
                allowed,
            })
        };
        if min < 1 {
            return bad("min", min, "at least 1".into());
        }
        if max < min || max > MAX_ORDER {
            return bad("max", max, format!("from min = {min} to {MAX_ORDER}"));
        }
        if step < 1 {
            return bad("step", step, "at least 1".into());
        }
        Ok(Self { min, max, step })
    }

    /// The orders min, min + step, … ≤ max.
    pub fn list(&self) -> Vec<usize> {
        (self.min..=self.max).step_by(self.step.max(1)).collect()
    }
}

/// What the time-domain methods need besides the record.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TimeOptions {
    /// The orders of the diagram. Default [`Orders::default`].
    pub orders: Orders,
    /// Block rows r of the Hankel matrix. Default `None`: the rule of the
    /// module doc, max(2, ⌈2·n_max/m⌉).
    pub block_rows: Option<usize>,
    /// Keep only poles with |λ|/2π in [lo, hi] Hz. Default `None`: all.
    pub band_hz: Option<(f64, f64)>,
}

/// The block rows for `options` on a record of `m` channels (module doc).
pub fn block_rows(options: &TimeOptions, m: usize) -> usize {
    options
        .block_rows
        .unwrap_or_else(|| (2 * options.orders.max).div_ceil(m.max(1)).max(2))
}

/// A time-domain fit: its diagram and the record's statistic (for the
/// modes' variance, [`TimeFit::uncertainties`]).
#[derive(Debug, Clone)]
pub struct TimeFit {
    /// The stabilisation diagram.
    pub diagram: StabilisationDiagram,
    /// The statistic the diagram was realised from, in blocks.
    pub statistic: Statistic,
}

impl TimeFit {
    /// Each mode's uncertainty: the block variance of its pole at the
    /// diagram order whose stable pole is nearest the mode's frequency with
    /// shape MAC ≥ `mac_min` ([`blocks`]), added in quadrature to the mode's
    /// spread across orders ([`UncertaintySource::Blocks`]):
    ///
    /// ```text
    /// σ_f² = σ_f,blocks² + σ_f,orders²,    σ_ζ² = σ_ζ,blocks² + σ_ζ,orders²
    /// ```
    ///
    /// A mode without a block estimate (a record of fewer than
    /// [`blocks::MIN_BLOCKS`] blocks, an ambiguous pole) keeps its spread
    /// across orders ([`UncertaintySource::AcrossOrders`]).
    pub fn uncertainties(&self, modes: &[IdentifiedMode], mac_min: f64) -> Vec<Uncertainty> {
        let requests: Vec<Option<(usize, Complex64)>> = modes
            .iter()
            .map(|mode| representative(&self.diagram, mode, mac_min))
            .collect();
        let asked: Vec<(usize, Complex64)> = requests.iter().flatten().copied().collect();
        let mut sigmas = self.statistic.sigmas(&asked).into_iter();
        modes
            .iter()
            .zip(&requests)
            .map(|(mode, request)| {
                let spread = mode.uncertainty;
                match request.and_then(|_| sigmas.next().flatten()) {
                    Some(b) => Uncertainty {
                        frequency_hz: b.frequency_hz.hypot(spread.frequency_hz),
                        damping_ratio: b.damping_ratio.hypot(spread.damping_ratio),
                        source: UncertaintySource::Blocks,
                    },
                    None => spread,
                }
            })
            .collect()
    }
}

/// The (order, λ) of the stable pole nearest `mode`'s frequency whose shape
/// has MAC ≥ `mac_min` with the mode's.
fn representative(
    diagram: &StabilisationDiagram,
    mode: &IdentifiedMode,
    mac_min: f64,
) -> Option<(usize, Complex64)> {
    let f = mode.undamped_frequency_hz;
    diagram
        .orders
        .iter()
        .flat_map(|o| o.poles.iter().map(move |p| (o.order, p)))
        .filter(|(_, p)| p.status == PoleStatus::Stable && mac(&p.shape, &mode.shape) >= mac_min)
        .min_by(|a, b| {
            (a.1.frequency_hz - f)
                .abs()
                .total_cmp(&(b.1.frequency_hz - f).abs())
        })
        .map(|(n, p)| {
            let w = TAU * p.frequency_hz;
            let z = p.damping_ratio;
            (n, Complex64::new(-z * w, w * (1.0 - z * z).max(0.0).sqrt()))
        })
}

/// ERA's fit of a free-decay record.
///
/// # Errors
/// [`IdentifyError::HankelTooShort`], [`IdentifyError::BlockRows`],
/// [`IdentifyError::Decomposition`].
pub fn era(record: &TimeRecord, options: &TimeOptions) -> Result<TimeFit, IdentifyError> {
    diagram(record, options, Method::Era)
}

/// SSI-cov's fit of an ambient record.
///
/// # Errors
/// As [`era`].
pub fn ssi_cov(record: &TimeRecord, options: &TimeOptions) -> Result<TimeFit, IdentifyError> {
    diagram(record, options, Method::SsiCov)
}

fn diagram(
    record: &TimeRecord,
    options: &TimeOptions,
    method: Method,
) -> Result<TimeFit, IdentifyError> {
    let m = record.channels.len();
    let n = record.samples();
    let r = block_rows(options, m);
    if r < 2 || r * m > MAX_HANKEL_ROWS {
        return Err(IdentifyError::BlockRows {
            value: r,
            channels: m,
            allowed: format!(
                "2 to {} block rows ({MAX_HANKEL_ROWS} Hankel rows / {m} channels)",
                MAX_HANKEL_ROWS / m.max(1)
            ),
        });
    }
    let needed = match method {
        Method::SsiCov => 2 * r + 4 * r * m,
        _ => r + r * m,
    };
    if m == 0 || n < needed {
        return Err(IdentifyError::HankelTooShort {
            samples: n,
            needed,
            block_rows: r,
        });
    }
    let k = options.orders.max.min(r * m);
    let statistic = Statistic::new(method, &record.data, m, r, k, record.rate_hz);
    let realisation = statistic.realise()?;
    if realisation.significant == 0 {
        return Err(IdentifyError::NoPhysicalMode {
            orders: options.orders.list().len(),
        });
    }
    let mut orders = realisation.all_poles(&options.orders.list())?;
    orders.sort_by_key(|(n, _)| *n);
    let band = options.band_hz.unwrap_or((0.0, f64::INFINITY));
    let diagram = StabilisationDiagram {
        orders: orders
            .iter()
            .map(|(n, poles)| {
                let mut o = OrderPoles::from_poles(*n, poles);
                o.poles
                    .retain(|p| p.frequency_hz >= band.0 && p.frequency_hz <= band.1);
                o
            })
            .collect(),
    };
    Ok(TimeFit { diagram, statistic })
}
