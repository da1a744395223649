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

mod era;
mod lags;
mod realise;
mod ssi;

use super::record::TimeRecord;
use super::{Method, OrderPoles, StabilisationDiagram};
use crate::error::IdentifyError;
use realise::Realisation;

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

/// ERA's diagram of a free-decay record.
///
/// # Errors
/// [`IdentifyError::HankelTooShort`], [`IdentifyError::BlockRows`],
/// [`IdentifyError::Decomposition`].
pub fn era(
    record: &TimeRecord,
    options: &TimeOptions,
) -> Result<StabilisationDiagram, IdentifyError> {
    diagram(record, options, Method::Era)
}

/// SSI-cov's diagram of an ambient record.
///
/// # Errors
/// As [`era`].
pub fn ssi_cov(
    record: &TimeRecord,
    options: &TimeOptions,
) -> Result<StabilisationDiagram, IdentifyError> {
    diagram(record, options, Method::SsiCov)
}

fn diagram(
    record: &TimeRecord,
    options: &TimeOptions,
    method: Method,
) -> Result<StabilisationDiagram, IdentifyError> {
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
    let realisation: Realisation = match method {
        Method::SsiCov => ssi::realise(&record.data, m, r, k, record.rate_hz)?,
        _ => era::realise(&record.data, m, r, k, record.rate_hz)?,
    };
    if realisation.significant == 0 {
        return Err(IdentifyError::NoPhysicalMode {
            orders: options.orders.list().len(),
        });
    }
    let mut orders = realisation.all_poles(&options.orders.list())?;
    orders.sort_by_key(|(n, _)| *n);
    let band = options.band_hz.unwrap_or((0.0, f64::INFINITY));
    Ok(StabilisationDiagram {
        orders: orders
            .iter()
            .map(|(n, poles)| {
                let mut o = OrderPoles::from_poles(*n, poles);
                o.poles
                    .retain(|p| p.frequency_hz >= band.0 && p.frequency_hz <= band.1);
                o
            })
            .collect(),
    })
}
