//! The checks that a record can be trusted: uniform sampling, no clipping,
//! long enough for the orders asked. Each rule is defined here once.
//!
//! - **Uniform sampling** ([`uniform_rate`]): with Δt = (t_last − t₀)/(N − 1)
//!   (or 1/rate when a rate is given too), every sample must satisfy
//!   |t_k − (t₀ + k·Δt)| ≤ [`SAMPLING_TOLERANCE`]·Δt. Measured in sample
//!   periods, so the same at any rate and any time unit; 1 % of a period is
//!   far above the rounding of times printed with 6 significant digits at
//!   10⁵ samples and far below a lost or doubled sample (a whole period).
//! - **Clipping** ([`check_clipping`]): a channel is clipped when its largest
//!   value M (or its smallest m), not 0, is held for [`CLIP_RUN`] or more
//!   consecutive samples — a flat top — unless quantisation explains it.
//!   A smooth signal sampled as f64 does not repeat its extreme exactly
//!   (the samples around a peak of A·cos(ωt) differ from A by A(ωΔt)²/2,
//!   above f64's resolution for ωΔt > 10⁻⁸); a quantised one heavily
//!   oversampled holds its peak code for several samples (16 bits at 2000
//!   samples per period: 5). The two differ in the pile-up at the extreme.
//!   With d the largest step from M to the two samples beside the run (at
//!   least one code), a smooth peak, a parabola near its top, spends in the
//!   band (M − d, M) at least √2 − 1 = 0.41 of the time it spends at M
//!   (√(q + d) − √q ≥ (√2 − 1)√q for the top code's width q ≤ d), and the
//!   band holds the two samples beside the run: so
//!   R = #(x = M) / #(0 < |M − x| ≤ d) ≤ 2.41 (≤ 2.5 for runs of ≤ 5,
//!   by counting). A saturated sensor sits at M while the signal exceeds
//!   its range and crosses the band in about one sample at each edge: R of
//!   the order of the run's length. A run is quantisation when
//!   R ≤ [`CLIP_PILE_UP`] (4) and the channel resolves its peak's shape:
//!   at least [`CLIP_CODES`] (256: 8 bits) distinct values; otherwise it is
//!   clipping (a channel of fewer values, or a run at the record's end with
//!   no sample beside, keeps the rule of three). Counts and comparisons of
//!   a channel's own values: scale-free. [`ClipCheck::Allow`] skips the
//!   check.
//! - **Too short** ([`minimum_samples`], [`minimum_lines`]): at least as
//!   many equations as unknowns for the largest order n asked. A realisation
//!   of state dimension n from p channels needs a block Hankel matrix of
//!   ⌈n/p⌉ block rows and n columns and its one-sample shift:
//!   N ≥ n + ⌈n/p⌉ + 1 samples. A common-denominator fit of order n to p
//!   FRFs has p(n + 1) numerator and n denominator unknowns, one complex
//!   equation per line and output: L ≥ n + 1 + ⌈n/p⌉ lines.
//!
//! # Errors
//! [`IdentifyError::RecordSampling`], [`IdentifyError::RecordClipped`],
//! [`IdentifyError::RecordTooShort`].

use super::{FrfRecord, TimeRecord};
use crate::error::{IdentifyError, RecordLayout, Result};
use std::path::Path;

/// The largest deviation of a sample's time from the uniform grid, in
/// sample periods.
pub const SAMPLING_TOLERANCE: f64 = 0.01;

/// The shortest run of samples at a channel's extreme taken as clipping.
pub const CLIP_RUN: usize = 3;

/// The fewest distinct values a channel needs for a run at its extreme to
/// be read as quantisation (256: 8 bits).
pub const CLIP_CODES: usize = 256;

/// The largest pile-up R at the extreme of a quantised smooth peak (module
/// doc: ≤ 2.41, and ≤ 2.5 by counting for short runs).
pub const CLIP_PILE_UP: f64 = 4.0;

/// Whether a reader refuses clipped channels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ClipCheck {
    /// Refuse a channel with a run of [`CLIP_RUN`] samples at its extreme
    /// (the default).
    #[default]
    Refuse,
    /// Read it anyway (a coarsely quantised, heavily oversampled record).
    Allow,
}

/// The rate 1/Δt of the times `t` (s) of `file`'s rows at `lines`, column
/// `column`, checked to be uniform ([module docs](self)). With `given_hz`
/// the grid is t₀ + k/given_hz and the rate returned is `given_hz`.
///
/// # Errors
/// [`IdentifyError::RecordTooShort`] for fewer than 2 samples (no rate),
/// [`IdentifyError::RecordSampling`] for the first sample off the grid.
pub fn uniform_rate(
    file: &Path,
    t: &[f64],
    (lines, column): (&[usize], usize),
    given_hz: Option<f64>,
) -> Result<f64> {
    let n = t.len();
    if n < 2 {
        return Err(IdentifyError::RecordTooShort {
            what: file.display().to_string(),
            found: format!("{n} sample"),
            needed: "2".into(),
            why: "a time column gives a rate only from two samples or more".into(),
        }
        .into());
    }
    let (dt, basis) = match given_hz {
        Some(r) => (1.0 / r, "from the given rate"),
        None => (
            (t[n - 1] - t[0]) / (n - 1) as f64,
            "from the first and last t",
        ),
    };
    for (k, &tk) in t.iter().enumerate() {
        let expected = t[0] + k as f64 * dt;
        let deviation = (tk - expected).abs() / dt.abs();
        // `!(≤)` so that a zero or negative span (dt ≤ 0, deviation NaN or
        // a reversal) is refused too.
        if !(dt > 0.0 && deviation <= SAMPLING_TOLERANCE) && k > 0 {
            return Err(IdentifyError::RecordSampling {
                file: file.to_path_buf(),
                line: lines[k],
                column,
                found_s: tk,
                expected_s: expected,
                deviation,
                tolerance: SAMPLING_TOLERANCE,
                basis,
            }
            .into());
        }
    }
    Ok(given_hz.unwrap_or(1.0 / dt))
}

/// Where a record's samples are in its file: CSV lines and columns, or
/// array samples and channels.
#[derive(Debug, Clone, Copy)]
pub struct Positions<'a> {
    /// How positions are counted.
    pub layout: RecordLayout,
    /// The 1-based line of each sample (CSV); `None`: sample k is k + 1.
    pub lines: Option<&'a [usize]>,
    /// The 1-based column of each channel.
    pub columns: &'a [usize],
}

/// Refuses a clipped channel of `record` ([module docs](self)).
///
/// # Errors
/// [`IdentifyError::RecordClipped`] for the first clipped channel.
pub fn check_clipping(record: &TimeRecord, file: &Path, at: Positions<'_>) -> Result<()> {
    let p = record.channels.len();
    let n = record.samples();
    for j in 0..p {
        let x = record.data.iter().skip(j).step_by(p);
        let (lo, hi) = x
            .clone()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
        let mut run = 0usize;
        let mut held = f64::NAN;
        let mut channel: Option<Vec<f64>> = None;
        for (k, &v) in x.enumerate() {
            let extreme = v != 0.0 && (v == hi || v == lo);
            run = if extreme && v == held { run + 1 } else { 1 };
            held = if extreme { v } else { f64::NAN };
            let ends = k + 1 == n || record.data[(k + 1) * p + j] != v;
            if extreme && run >= CLIP_RUN && ends {
                let first = k + 1 - run;
                let beside = [first.checked_sub(1), Some(k + 1).filter(|&b| b < n)];
                let beside: Vec<f64> = beside
                    .into_iter()
                    .flatten()
                    .map(|b| record.data[b * p + j])
                    .collect();
                if quantised(channel.get_or_insert_with(|| record.channel(j)), v, &beside) {
                    continue;
                }
                return Err(IdentifyError::RecordClipped {
                    file: file.to_path_buf(),
                    layout: at.layout,
                    line: at.lines.map_or(first + 1, |l| l[first]),
                    column: at.columns[j],
                    channel: record.channels[j].clone(),
                    extreme: if v == hi { "largest" } else { "smallest" },
                    value: v,
                    run,
                    limit: CLIP_RUN,
                }
                .into());
            }
        }
    }
    Ok(())
}

/// Whether a run at the extreme `v` of channel `x`, with the samples
/// `beside` it, is quantisation of a smooth peak (module doc).
fn quantised(x: &[f64], v: f64, beside: &[f64]) -> bool {
    let Some(d) = beside.iter().map(|b| (v - b).abs()).reduce(f64::max) else {
        return false;
    };
    let at = x.iter().filter(|&&y| y == v).count();
    let band = x.iter().filter(|&&y| y != v && (v - y).abs() <= d).count();
    if band == 0 || at as f64 > CLIP_PILE_UP * band as f64 {
        return false;
    }
    let mut sorted = x.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    sorted.len() >= CLIP_CODES
}

/// The fewest samples for orders up to `max_order` from `channels` channels:
/// n + ⌈n/p⌉ + 1 ([module docs](self)).
pub fn minimum_samples(max_order: usize, channels: usize) -> usize {
    max_order + max_order.div_ceil(channels.max(1)) + 1
}

/// The fewest FRF lines for orders up to `max_order` of `outputs` outputs:
/// n + 1 + ⌈n/p⌉ ([module docs](self)).
pub fn minimum_lines(max_order: usize, outputs: usize) -> usize {
    max_order + 1 + max_order.div_ceil(outputs.max(1))
}

impl TimeRecord {
    /// [`minimum_samples`] for this record's channels.
    pub fn minimum_samples(&self, max_order: usize) -> usize {
        minimum_samples(max_order, self.channels.len())
    }

    /// Refuses a record too short for orders up to `max_order`.
    ///
    /// # Errors
    /// [`IdentifyError::RecordTooShort`].
    pub fn check_orders(&self, max_order: usize) -> Result<()> {
        let (n, p) = (self.samples(), self.channels.len());
        let needed = self.minimum_samples(max_order);
        if n >= needed {
            return Ok(());
        }
        Err(IdentifyError::RecordTooShort {
            what: "the record".into(),
            found: format!("{n} samples"),
            needed: needed.to_string(),
            why: format!("orders up to {max_order} from {p} channel(s) need n + ⌈n/p⌉ + 1 = {needed} samples (a Hankel matrix of ⌈n/p⌉ block rows and n columns, and its shift); ask for lower orders or give a longer record"),
        }
        .into())
    }
}

impl FrfRecord {
    /// [`minimum_lines`] for this record's outputs.
    pub fn minimum_lines(&self, max_order: usize) -> usize {
        minimum_lines(max_order, self.outputs.len())
    }

    /// Refuses FRFs with too few lines for orders up to `max_order`.
    ///
    /// # Errors
    /// [`IdentifyError::RecordTooShort`].
    pub fn check_orders(&self, max_order: usize) -> Result<()> {
        let (l, p) = (self.frequencies_hz.len(), self.outputs.len());
        let needed = self.minimum_lines(max_order);
        if l >= needed {
            return Ok(());
        }
        Err(IdentifyError::RecordTooShort {
            what: "the FRF record".into(),
            found: format!("{l} frequency lines"),
            needed: needed.to_string(),
            why: format!("orders up to {max_order} for {p} output(s) need n + 1 + ⌈n/p⌉ = {needed} lines (as many equations as unknowns); ask for lower orders or measure more lines"),
        }
        .into())
    }
}
