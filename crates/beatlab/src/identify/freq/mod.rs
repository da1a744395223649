//! Frequency-domain identification: LSCF poles and LSFD residues.
//!
//! OWNER: helper `freq` (issue 30 item 3).
//!
//! [`lscf`] runs, on the lines of a measured [`FrfRecord`] inside the band:
//!
//! 1. [`lscf`](self::lscf) (`lscf.rs`): for each polynomial order n of
//!    [`Orders`], the z-domain common-denominator model H_o ≈ B_o(Ω)/A(Ω),
//!    Ω = exp(−iωΔt), Δt = 1/(2 f_max), by the reduced normal equations
//!    M α = 0 (α_n = 1); the poles λ = −ln(Ω_r)/Δt of A(Ω_r) = 0 with Im λ > 0
//!    form the stabilisation diagram (order n: up to n/2 modes);
//! 2. [`stabilise`]: the statuses of the diagram's poles and the
//!    physical modes (stable in frequency, damping and shape over orders,
//!    ζ > 0), by the [`ModeSelection`] rules;
//! 3. `refine.rs`: the selected poles refined to the minimum of the output
//!    error (maximum likelihood for white noise; LSCF's linearised equation
//!    error is biased); `lsfd.rs`: then each output's residues A_or and its lower and
//!    upper residual terms by linear least squares; the shapes are the
//!    residues (largest component 1 + 0i), the synthesized FRFs the fitted
//!    model on the band's lines. The count of stable orders stays that of
//!    the diagram's chain;
//! 4. `variance.rs`: each mode's uncertainty, the first-order variance of
//!    the refined pole at the output-error optimum
//!    ([`UncertaintySource::Variance`](super::UncertaintySource)):
//!
//! ```text
//! C_θ = H⁻¹ (Σ_o s_o² J_oᵀJ_o) H⁻¹,  H = Σ_o J_oᵀJ_o,  s_o² = ‖r_o‖²/ν_o
//!     = s²(JᵀJ)⁻¹ when every s_o = s,  s² = ‖r‖²/(rows − nonlinear − linear)
//! θ = (Re λ_r, Im λ_r),  J_o = (I − P) ∂(A x_o)/∂θ (Kaufman's, of refine)
//! σ_f² = ∇fᵀC_r∇f, σ_ζ² = ∇ζᵀC_r∇ζ,  f = |λ|/2π, ζ = −Re λ/|λ| (delta method)
//! ```
//!
//!    for white noise of one variance per output (equal on every line of an
//!    output; each output's data are normalised to unit norm, so each has
//!    its own s_o², estimated from its residual with ν_o = 2N_f − (2N_p + 2)
//!    − 2N_p/N_o degrees of freedom). First order: valid at high SNR, where
//!    the error is small against the half-power bandwidth; it assumes the
//!    model right (every mode of the band selected) and does not contain a
//!    bias. When the information matrix is singular (no such estimate) the
//!    mode keeps the diagram's spread ([`UncertaintySource::AcrossOrders`](
//!    super::UncertaintySource)). The diagram's spread is kept for every mode
//!    in [`LscfFit::across_orders`] (it measures the scatter of LSCF's
//!    poles over orders, not the refined pole's error: 3–45× too wide on
//!    the paper's and the close pairs' FRFs at 40 dB,
//!    `tests/identify_freq_variance.rs`).
//!
//! Mobility and accelerance are fitted as given: LSCF's rational model
//! holds for any of the three (the factor (iω)^p is a polynomial), and LSFD
//! multiplies its receptance basis by (iω)^p, so the residues and shapes are
//! those of the receptance whatever the kind.
//!
//! Self-checks (refused as [`IdentifyError::FrfFit`]): the normal equations
//! and the companion matrix solved at every order (an order that fails is
//! left out of the diagram, and all failing is an error); the LSFD solution
//! finite, with a relative residual ‖H − H_fit‖/‖H‖ ≤ 1 (a least-squares fit
//! can never be worse than zero). Every tolerance is relative: the result
//! is the same for the data in m/N and in µm/N.
//!
//! # Errors
//! [`IdentifyError::LscfOption`] for a band or orders that do not fit the
//! record, [`IdentifyError::FrfFit`] for a failed self-check,
//! [`IdentifyError::NoPhysicalMode`] when no pole is stable.

mod lscf;
mod lsfd;
mod refine;
mod variance;

use super::record::FrfRecord;
use super::stabilise::{mpc, normalise, stabilise, ModeSelection};
use super::time::Orders;
use super::{complex_pairs, IdentifiedMode, OrderPoles, Pole, StabilisationDiagram, Uncertainty};
use crate::error::{IdentifyError, Result};
use crate::linalg::Complex64;
use serde::Serialize;

/// What [`lscf`] fits.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LscfOptions {
    /// The band [low, high] in Hz: only the record's lines inside it (ends
    /// included) are fitted, and only poles inside it are kept. Default
    /// `None`: every line.
    pub band_hz: Option<(f64, f64)>,
    /// The polynomial orders n of the diagram (n poles, up to n/2 modes per
    /// order). Default [`Orders::default`]: 2 to 40 in steps of 2.
    pub orders: Orders,
    /// The selection of the physical modes. Default
    /// [`ModeSelection::default`] (see [`crate::identify::stabilise`]).
    pub selection: ModeSelection,
}

/// What [`lscf`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct LscfFit {
    /// The physical modes, ascending in frequency.
    pub modes: Vec<IdentifiedMode>,
    /// The diagram over the polynomial orders.
    pub diagram: StabilisationDiagram,
    /// The fitted model (LSFD) on the band's measured lines, of the
    /// record's kind.
    pub synthesized: FrfRecord,
    /// ‖H − H_fit‖/‖H‖ over the band's lines and all outputs.
    pub relative_residual: f64,
    /// Per mode (the order of `modes`): the standard deviation of its
    /// LSCF pole over the diagram's stable orders
    /// ([`UncertaintySource::AcrossOrders`](super::UncertaintySource)) —
    /// the diagram's scatter, not the refined pole's error (that is each
    /// mode's `uncertainty`, module docs).
    pub across_orders: Vec<Uncertainty>,
}

/// LSCF poles and LSFD shapes of `record` (module docs).
///
/// # Errors
/// See the module's `# Errors`.
pub fn lscf(record: &FrfRecord, options: &LscfOptions) -> Result<LscfFit> {
    let outputs = record.outputs.len();
    let (lo, hi) = options
        .band_hz
        .unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
    if options.band_hz.is_some() && !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(option(
            "band_hz",
            format!("{lo}:{hi}"),
            "finite low < high, Hz",
        ));
    }
    let orders = options.orders;
    if orders.min < 2 || orders.step == 0 || orders.min > orders.max {
        return Err(option(
            "orders",
            format!("{}:{}:{}", orders.min, orders.max, orders.step),
            "min ≥ 2, min ≤ max, step ≥ 1",
        ));
    }
    let lines: Vec<usize> = (0..record.frequencies_hz.len())
        .filter(|&k| (lo..=hi).contains(&record.frequencies_hz[k]))
        .collect();
    if lines.len() <= orders.max || outputs == 0 {
        return Err(option(
            "band_hz",
            format!("{} lines of {} outputs", lines.len(), outputs),
            "more lines than the largest order, and at least one output",
        ));
    }
    let omega: Vec<f64> = lines
        .iter()
        .map(|&k| std::f64::consts::TAU * record.frequencies_hz[k])
        .collect();
    let h: Vec<Complex64> = lines
        .iter()
        .flat_map(|&k| {
            record.values[k * outputs..(k + 1) * outputs]
                .iter()
                .copied()
        })
        .collect();
    let (f_lo, f_hi) = (
        record.frequencies_hz[lines[0]],
        record.frequencies_hz[lines[lines.len() - 1]],
    );
    let fit = lscf::Lscf::new(&omega, &h, outputs, orders.max);
    let mut diagram = StabilisationDiagram::default();
    let mut n = orders.min;
    while n <= orders.max {
        if let Some(order) = fit.order(n) {
            let kept: Vec<Pole> = order
                .poles
                .into_iter()
                .filter(|(l, _)| (f_lo..=f_hi).contains(&(l.norm() / std::f64::consts::TAU)))
                .map(|(lambda_rad_s, shape)| Pole {
                    lambda_rad_s,
                    shape,
                })
                .collect();
            diagram.orders.push(OrderPoles::from_poles(n, &kept));
        }
        n += orders.step;
    }
    if diagram.orders.is_empty() {
        return Err(IdentifyError::FrfFit {
            what: "the normal equations of every order",
        }
        .into());
    }
    let selected = stabilise(&mut diagram, &options.selection)?;
    let lscf_poles: Vec<Complex64> = selected.iter().map(pole_of).collect();
    let (b, _) = lsfd::normalised_data(&h, omega.len(), outputs);
    let ml = refine::refine(&omega, &b, record.kind, &lscf_poles);
    let poles = ml.poles;
    let res = lsfd::lsfd(&omega, &h, outputs, record.kind, &poles)
        .filter(|r| r.relative_residual.is_finite() && r.relative_residual <= 1.0 + 1e-9)
        .ok_or(IdentifyError::FrfFit {
            what: "the LSFD residues",
        })?;
    let variance = variance::pole_uncertainties(&ml.at_optimum, omega.len(), &poles);
    let mut modes: Vec<(IdentifiedMode, Uncertainty)> = selected
        .into_iter()
        .zip(&poles)
        .zip(&res.residues)
        .enumerate()
        .map(|(i, ((m, &l), a))| {
            let spread = m.uncertainty;
            let mut mode = refined(m, l, a);
            if let Some(v) = &variance {
                mode.uncertainty = v[i];
            }
            (mode, spread)
        })
        .collect();
    modes.sort_by(|a, b| {
        a.0.undamped_frequency_hz
            .total_cmp(&b.0.undamped_frequency_hz)
    });
    let (modes, across_orders) = modes.into_iter().unzip();
    Ok(LscfFit {
        modes,
        diagram,
        synthesized: FrfRecord {
            frequencies_hz: lines.iter().map(|&k| record.frequencies_hz[k]).collect(),
            outputs: record.outputs.clone(),
            kind: record.kind,
            values: res.synthesized,
        },
        relative_residual: res.relative_residual,
        across_orders,
    })
}

fn option(field: &'static str, value: String, allowed: &'static str) -> crate::error::Error {
    IdentifyError::LscfOption {
        field,
        value,
        allowed,
    }
    .into()
}

/// λ = ω(−ζ + i√(1 − ζ²)) of a selected mode.
fn pole_of(m: &IdentifiedMode) -> Complex64 {
    let w = std::f64::consts::TAU * m.undamped_frequency_hz;
    let z = m.damping_ratio;
    Complex64::new(-z * w, w * (1.0 - z * z).max(0.0).sqrt())
}

/// A selected mode with its refined pole λ and its LSFD residues as shape.
fn refined(m: IdentifiedMode, l: Complex64, residues: &[Complex64]) -> IdentifiedMode {
    let shape = normalise(residues);
    IdentifiedMode {
        undamped_frequency_hz: l.norm() / std::f64::consts::TAU,
        damped_frequency_hz: l.im / std::f64::consts::TAU,
        damping_ratio: -l.re / l.norm(),
        mpc: mpc(&shape),
        shape,
        ..m
    }
}

/// Serialises a synthesized [`FrfRecord`] as `{frequencies_hz, outputs,
/// kind, unit, values_si}`, `values_si[k][o] = [re, im]` at
/// `frequencies_hz[k]` (SI: m/N, m/(N·s) or m/(N·s²)).
///
/// # Errors
/// The serializer's.
pub fn synthesized_json<S: serde::Serializer>(
    v: &Option<FrfRecord>,
    s: S,
) -> std::result::Result<S::Ok, S::Error> {
    #[derive(Serialize)]
    struct Line<'a>(#[serde(serialize_with = "complex_pairs")] &'a [Complex64]);
    #[derive(Serialize)]
    struct Json<'a> {
        frequencies_hz: &'a [f64],
        outputs: &'a [String],
        kind: &'static str,
        unit: &'static str,
        values_si: Vec<Line<'a>>,
    }
    match v {
        None => s.serialize_none(),
        Some(r) => {
            let n = r.outputs.len().max(1);
            Json {
                frequencies_hz: &r.frequencies_hz,
                outputs: &r.outputs,
                kind: r.kind.name(),
                unit: unit(r.kind),
                values_si: r.values.chunks(n).map(Line).collect(),
            }
            .serialize(s)
        }
    }
}

/// The SI unit of an FRF of `kind` per force input.
fn unit(kind: crate::frf::FrfKind) -> &'static str {
    match kind {
        crate::frf::FrfKind::Receptance => "m/N",
        crate::frf::FrfKind::Mobility => "m/(N*s)",
        crate::frf::FrfKind::Accelerance => "m/(N*s^2)",
    }
}
