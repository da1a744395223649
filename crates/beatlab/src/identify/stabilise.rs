//! The stabilisation diagram's pole statuses and the selection of the
//! physical modes — for any method's diagram (ERA, SSI-cov, LSCF).
//!
//! OWNER: helper `time` (issue 30 item 2); used by `freq` too.
//!
//! # Status against the order below
//!
//! Each pole p of an order is matched one-to-one with a pole q of the order
//! fitted just before it (pairs taken greedily by increasing relative
//! frequency distance). With the [`StabilityTolerances`] (defaults 1 %, 5 %, 0.98):
//!
//! ```text
//! frequency stable:  |f_p − f_q| ≤ δ_f · f_q
//! damping stable:    |ζ_p − ζ_q| ≤ δ_ζ · |ζ_q|
//! shape stable:      MAC(φ_p, φ_q) = |φ_pᴴ φ_q|² / ((φ_pᴴ φ_p)(φ_qᴴ φ_q)) ≥ MAC_min
//! ```
//!
//! An unmatched pole, or one outside δ_f, is [`PoleStatus::New`]. A pole
//! without a shape (an LSCF pole before its residues) passes the shape test:
//! its status is decided by frequency and damping alone.
//!
//! # ModeSelection of the physical modes
//!
//! The matches chain a pole through the orders. A chain is a mode candidate
//! when it holds at least [`ModeSelection::min_stable_orders`] poles of status
//! [`PoleStatus::Stable`] whose damping is in (0, [`ModeSelection::max_damping_ratio`]]:
//! a noise pole moves from order to order and never builds such a chain
//! (this is the clustering of stable poles across orders). The mode is the
//! median frequency and median damping of those stable poles, the shape of
//! the stable pole nearest that median frequency; its uncertainty is their
//! standard deviation (n − 1 in the denominator, [`UncertaintySource::AcrossOrders`]).
//! The modal phase collinearity of that shape (Pappa & Juang), with
//! S_xx = Re φ·Re φ, S_yy = Im φ·Im φ, S_xy = Re φ·Im φ,
//!
//! ```text
//! MPC = ((S_xx − S_yy)² + 4 S_xy²) / (S_xx + S_yy)²    ∈ [0, 1]
//! ```
//!
//! (the squared normalised difference of the eigenvalues of the 2 × 2
//! scatter matrix; 1 for a real shape, invariant under φ → c·φ), must be at
//! least [`ModeSelection::min_mpc`]. Two candidates within δ_f of each other
//! whose shapes have MAC ≥ MAC_min are one mode (a chain broken at one
//! order): the longer is kept. Every rule is dimensionless, so the modes do
//! not depend on the units of the record.
//!
//! # The contribution of a free-decay mode
//!
//! The rules above let pass the noise of a short record: past the order of
//! the signal (2 × the modes), the realisation spends its extra states on
//! the largest periodogram lines of the noise, and the nested truncation
//! finds the same line at every higher order. Its frequency is stable (the
//! same noise direction), its damping wanders, but 5 consecutive-order
//! matches within 5 % in a chain of ~20 happen: the paper's 2-DOF system,
//! 1–8 s at 200 Hz, 20–60 dB, gave such "modes" at 52–92 Hz with MPC ≥ 0.98
//! for a third of the seeds (the same frequency at every SNR: the seed fixes
//! the shape of the noise). A mode must therefore also explain the record:
//! [`free_decay_modes`] fits the free decay y_t by least squares on the
//! candidates' discrete poles (a constant and Re/Im μ_qᵗ, free coefficients
//! per channel) and keeps mode q when its extra sum of squares over the
//! residual's variance,
//!
//! ```text
//! W_q = (E(all) − E(all \ q)) / σ̂²  ≥  2m · 10^(min_contribution_db/10)
//! ```
//!
//! ([`ModeSelection::min_contribution_db`], default 20 dB; m channels;
//! [`contributions`]). A mode absent from the record has W_q ~ χ²(2m), mean
//! 2m: the rule asks 20 dB more per fitted degree of freedom, above the
//! largest of ~N candidate lines of white noise (2·ln N/2 per degree of
//! freedom: 11 dB at N = 10⁶). Measured on those paper records: the noise
//! "modes" at −8 to +9 dB, the real ones at 26–90 dB; a real mode 30 dB
//! below the strongest at 60 dB SNR, 400 samples: > 40 dB. W_q is a ratio
//! of energies of the same record: dimensionless, independent of its units
//! and scale. It applies to free decays (ERA): an ambient record is not a
//! sum of decaying exponentials from t = 0 (SSI-cov keeps the rules above).
//! A mode below the noise of its record, however real, is not identified.
//!
//! # Errors
//! [`IdentifyError::NoPhysicalMode`] when no chain qualifies.

mod significance;

pub use significance::contributions;

use super::record::TimeRecord;
use super::{
    IdentifiedMode, OrderPoles, PoleStatus, StabilisationDiagram, Uncertainty, UncertaintySource,
};
use crate::error::IdentifyError;
use crate::linalg::Complex64;

/// Default relative frequency tolerance δ_f between consecutive orders (1 %).
pub const DEFAULT_FREQUENCY_TOLERANCE: f64 = 0.01;
/// Default relative damping tolerance δ_ζ between consecutive orders (5 %).
pub const DEFAULT_DAMPING_TOLERANCE: f64 = 0.05;
/// Default smallest MAC between consecutive orders' shapes (0.98).
pub const DEFAULT_MAC_MIN: f64 = 0.98;
/// Default number of orders at which a mode's pole must be stable (5).
pub const DEFAULT_MIN_STABLE_ORDERS: usize = 5;
/// Default largest damping ratio of a physical mode (0.2).
pub const DEFAULT_MAX_DAMPING_RATIO: f64 = 0.2;
/// Default smallest modal phase collinearity of a physical mode (0.5).
pub const DEFAULT_MIN_MPC: f64 = 0.5;
/// Default smallest contribution of a free-decay mode per fitted degree of
/// freedom over the record's noise variance, dB (20 dB: 100×).
pub const DEFAULT_MIN_CONTRIBUTION_DB: f64 = 20.0;

/// The stability tolerances between consecutive orders.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilityTolerances {
    /// Relative frequency tolerance δ_f. Default 0.01.
    pub frequency: f64,
    /// Relative damping tolerance δ_ζ. Default 0.05.
    pub damping: f64,
    /// Smallest MAC of the shapes. Default 0.98.
    pub mac: f64,
}

impl Default for StabilityTolerances {
    fn default() -> Self {
        Self {
            frequency: DEFAULT_FREQUENCY_TOLERANCE,
            damping: DEFAULT_DAMPING_TOLERANCE,
            mac: DEFAULT_MAC_MIN,
        }
    }
}

/// The rules that select the physical modes of a diagram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeSelection {
    /// Stability between consecutive orders. Default [`StabilityTolerances::default`].
    pub tolerances: StabilityTolerances,
    /// Stable poles a mode needs across the orders. Default 5.
    pub min_stable_orders: usize,
    /// Largest damping ratio of a physical mode. Default 0.2.
    pub max_damping_ratio: f64,
    /// Smallest MPC of a physical mode's shape. Default 0.5.
    pub min_mpc: f64,
    /// Smallest contribution W_q/(2m) of a free-decay mode to its record,
    /// dB over the noise variance ([`free_decay_modes`]). Default 20.
    pub min_contribution_db: f64,
}

impl Default for ModeSelection {
    fn default() -> Self {
        Self {
            tolerances: StabilityTolerances::default(),
            min_stable_orders: DEFAULT_MIN_STABLE_ORDERS,
            max_damping_ratio: DEFAULT_MAX_DAMPING_RATIO,
            min_mpc: DEFAULT_MIN_MPC,
            min_contribution_db: DEFAULT_MIN_CONTRIBUTION_DB,
        }
    }
}

/// The modal assurance criterion |aᴴb|² / ((aᴴa)(bᴴb)) in [0, 1]; 1 when
/// either shape is empty (nothing to compare) or the lengths differ.
pub fn mac(a: &[Complex64], b: &[Complex64]) -> f64 {
    if a.is_empty() || b.is_empty() || a.len() != b.len() {
        return 1.0;
    }
    let ab: Complex64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    let aa: f64 = a.iter().map(|x| x.norm_sqr()).sum();
    let bb: f64 = b.iter().map(|x| x.norm_sqr()).sum();
    if aa == 0.0 || bb == 0.0 {
        return 0.0;
    }
    ab.norm_sqr() / (aa * bb)
}

/// The modal phase collinearity ((S_xx − S_yy)² + 4 S_xy²) / (S_xx + S_yy)²
/// of a shape (module doc); 1 for an empty or zero shape.
pub fn mpc(shape: &[Complex64]) -> f64 {
    let (sxx, syy, sxy) = shape.iter().fold((0.0, 0.0, 0.0), |(xx, yy, xy), z| {
        (xx + z.re * z.re, yy + z.im * z.im, xy + z.re * z.im)
    });
    let total = sxx + syy;
    if total == 0.0 {
        return 1.0;
    }
    (((sxx - syy).powi(2) + 4.0 * sxy * sxy) / (total * total)).clamp(0.0, 1.0)
}

/// For each pole of `upper`, the index of its one-to-one match in `lower`
/// within the frequency tolerance, if any.
fn matches(lower: &OrderPoles, upper: &OrderPoles, frequency_tolerance: f64) -> Vec<Option<usize>> {
    let mut pairs = Vec::new();
    for (i, p) in upper.poles.iter().enumerate() {
        for (j, q) in lower.poles.iter().enumerate() {
            let d = (p.frequency_hz - q.frequency_hz).abs() / q.frequency_hz.abs();
            if d <= frequency_tolerance {
                pairs.push((d, i, j));
            }
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut up = vec![None; upper.poles.len()];
    let mut taken = vec![false; lower.poles.len()];
    for (_, i, j) in pairs {
        if up[i].is_none() && !taken[j] {
            up[i] = Some(j);
            taken[j] = true;
        }
    }
    up
}

/// Sets every pole's status against the order below (module doc) and returns
/// the matches: `links[k][i]` is the pole of order `k − 1` matched with pole
/// `i` of order `k` (`links[0]` is all `None`).
pub fn classify(
    diagram: &mut StabilisationDiagram,
    tol: &StabilityTolerances,
) -> Vec<Vec<Option<usize>>> {
    let mut links = Vec::with_capacity(diagram.orders.len());
    for k in 0..diagram.orders.len() {
        let m = match k {
            0 => vec![None; diagram.orders[0].poles.len()],
            _ => matches(&diagram.orders[k - 1], &diagram.orders[k], tol.frequency),
        };
        let (before, after) = diagram.orders.split_at_mut(k);
        for (p, j) in after[0].poles.iter_mut().zip(&m) {
            p.status = match j {
                None => PoleStatus::New,
                Some(j) => {
                    let q = &before[k - 1].poles[*j];
                    let damping = (p.damping_ratio - q.damping_ratio).abs()
                        <= tol.damping * q.damping_ratio.abs();
                    let shape = mac(&p.shape, &q.shape) >= tol.mac;
                    match (damping, shape) {
                        (true, true) => PoleStatus::Stable,
                        (true, false) => PoleStatus::FrequencyDamping,
                        (false, true) => PoleStatus::FrequencyShape,
                        (false, false) => PoleStatus::Frequency,
                    }
                }
            };
        }
        links.push(m);
    }
    links
}

/// A chain's stable, positively damped poles: (order index, pole index).
type Chain = Vec<(usize, usize)>;

/// The chains of matched poles, each as its qualifying stable poles.
fn chains(
    diagram: &StabilisationDiagram,
    links: &[Vec<Option<usize>>],
    rules: &ModeSelection,
) -> Vec<Chain> {
    // successor[k][j]: the pole of order k + 1 matched with pole j of order k.
    let mut has_pred: Vec<Vec<bool>> = Vec::with_capacity(links.len());
    let mut successor: Vec<Vec<Option<usize>>> = diagram
        .orders
        .iter()
        .map(|o| vec![None; o.poles.len()])
        .collect();
    for (k, l) in links.iter().enumerate() {
        has_pred.push(l.iter().map(Option::is_some).collect());
        if k > 0 {
            for (i, j) in l.iter().enumerate() {
                if let Some(j) = j {
                    successor[k - 1][*j] = Some(i);
                }
            }
        }
    }
    let mut out = Vec::new();
    for (k0, starts) in has_pred.iter().enumerate() {
        for (i0, pred) in starts.iter().enumerate() {
            if *pred {
                continue;
            }
            let mut chain = Vec::new();
            let (mut k, mut i) = (k0, i0);
            loop {
                let p = &diagram.orders[k].poles[i];
                if p.status == PoleStatus::Stable
                    && p.damping_ratio > 0.0
                    && p.damping_ratio <= rules.max_damping_ratio
                {
                    chain.push((k, i));
                }
                match successor[k][i] {
                    Some(next) => (k, i) = (k + 1, next),
                    None => break,
                }
            }
            if chain.len() >= rules.min_stable_orders.max(1) {
                out.push(chain);
            }
        }
    }
    out
}

/// The median of `v` (sorted in place); NaN for an empty `v`.
pub fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    match n % 2 {
        1 => v[n / 2],
        _ => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

fn std_dev(v: &[f64]) -> f64 {
    if v.len() < 2 {
        return 0.0;
    }
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
}

/// The mode a chain stands for.
fn mode_of(diagram: &StabilisationDiagram, chain: &Chain) -> IdentifiedMode {
    let poles: Vec<_> = chain
        .iter()
        .map(|&(k, i)| &diagram.orders[k].poles[i])
        .collect();
    let f: Vec<f64> = poles.iter().map(|p| p.frequency_hz).collect();
    let z: Vec<f64> = poles.iter().map(|p| p.damping_ratio).collect();
    let frequency_hz = median(&mut f.clone());
    let damping_ratio = median(&mut z.clone());
    let nearest = poles
        .iter()
        .min_by(|a, b| {
            (a.frequency_hz - frequency_hz)
                .abs()
                .total_cmp(&(b.frequency_hz - frequency_hz).abs())
        })
        .map(|p| normalise(&p.shape))
        .unwrap_or_default();
    IdentifiedMode {
        undamped_frequency_hz: frequency_hz,
        damped_frequency_hz: frequency_hz * (1.0 - damping_ratio * damping_ratio).max(0.0).sqrt(),
        damping_ratio,
        mpc: mpc(&nearest),
        shape: nearest,
        uncertainty: Uncertainty {
            frequency_hz: std_dev(&f),
            damping_ratio: std_dev(&z),
            source: UncertaintySource::AcrossOrders,
        },
        stable_orders: chain.len(),
    }
}

/// A shape scaled so that its largest component is 1 + 0i.
pub fn normalise(shape: &[Complex64]) -> Vec<Complex64> {
    let big = shape
        .iter()
        .copied()
        .max_by(|a, b| a.norm_sqr().total_cmp(&b.norm_sqr()));
    match big {
        Some(b) if b.norm_sqr() > 0.0 => shape.iter().map(|z| z / b).collect(),
        _ => shape.to_vec(),
    }
}

/// Classifies the diagram's poles ([`classify`]) and selects its physical
/// modes (module doc), ascending in frequency.
///
/// # Errors
/// [`IdentifyError::NoPhysicalMode`] when no chain of poles qualifies.
pub fn stabilise(
    diagram: &mut StabilisationDiagram,
    rules: &ModeSelection,
) -> Result<Vec<IdentifiedMode>, IdentifyError> {
    let links = classify(diagram, &rules.tolerances);
    let mut candidates: Vec<IdentifiedMode> = chains(diagram, &links, rules)
        .iter()
        .map(|c| mode_of(diagram, c))
        .filter(|m| m.mpc >= rules.min_mpc)
        .collect();
    // The longest chains first, so that a broken chain's shorter part is the
    // duplicate dropped.
    candidates.sort_by_key(|m| std::cmp::Reverse(m.stable_orders));
    let mut modes: Vec<IdentifiedMode> = Vec::new();
    for c in candidates {
        let duplicate = modes.iter().any(|m| {
            (m.undamped_frequency_hz - c.undamped_frequency_hz).abs()
                <= rules.tolerances.frequency * m.undamped_frequency_hz
                && mac(&m.shape, &c.shape) >= rules.tolerances.mac
        });
        if !duplicate {
            modes.push(c);
        }
    }
    modes.sort_by(|a, b| a.undamped_frequency_hz.total_cmp(&b.undamped_frequency_hz));
    if modes.is_empty() {
        return Err(IdentifyError::NoPhysicalMode {
            orders: diagram.orders.len(),
        });
    }
    Ok(modes)
}

/// The modes of [`stabilise`] that stand above the noise of the free decay
/// `record` they were identified from: W_q ≥ 2m·10^(dB/10) with dB
/// [`ModeSelection::min_contribution_db`] (module doc, [`contributions`]).
/// A record too short for the fit keeps every mode.
///
/// # Errors
/// [`IdentifyError::NoPhysicalMode`] when no mode stands above the noise.
pub fn free_decay_modes(
    modes: Vec<IdentifiedMode>,
    record: &TimeRecord,
    rules: &ModeSelection,
    orders: usize,
) -> Result<Vec<IdentifiedMode>, IdentifyError> {
    let Some(w) = contributions(record, &modes) else {
        return Ok(modes);
    };
    let least = 2.0 * record.channels.len() as f64 * 10f64.powf(rules.min_contribution_db / 10.0);
    let kept: Vec<IdentifiedMode> = modes
        .into_iter()
        .zip(w)
        .filter(|(_, w)| *w >= least)
        .map(|(m, _)| m)
        .collect();
    if kept.is_empty() {
        return Err(IdentifyError::NoPhysicalMode { orders });
    }
    Ok(kept)
}
