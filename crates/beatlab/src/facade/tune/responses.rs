//! The [`Response`] of each frf-peak and transfer target at a point
//! (`design/targets/responses.rs`), with ∂q/∂u_j = p_j ∂q/∂p_j or value only.
//!
//! ```text
//! frf-peak   candidates: |H(0)| (receptance: (K(1 + iη))⁻¹, ∂H = −H Z′ H at ω = 0), then the refined peaks
//!            of Study::frf on peak_grid, whose ∂|H|/∂p are Study::frf_peak_sensitivities' (the envelope
//!            theorem: the partial derivative at the peak's frequency ω*, which moves with p but whose
//!            shift does not enter to first order, ∂|H|/∂ω = 0 there); padded to n + 1 rows
//! transfer   τ = max g(t)/D over [0, T_b] (transfer.rs), the undamped modes of Study::sensitivities
//!            (ω_i, ∂ω_i) and Study::shape_sensitivities (φ_i, ∂φ_i by Nelson), M and ∂M/∂p
//! ```
//!
//! `peak_grid`: 0 Hz (unless a rigid-body mode makes H(0) infinite; then
//! only the resonance peaks count), 100 log-spaced points per decade from
//! f_min/10 to 10·f_max, and 51 points within ±5 % of each natural
//! frequency f_i (steps of 0.2 %), so that every resonance has a sampled
//! local maximum in its basin; the refinement then finds it to rounding.
//!
//! # Errors
//! The model's; [`NumericError::NotDifferentiable`] for a transfer at a
//! repeated eigenvalue (no ∂φ) or with no beat (ω₂ = ω₁), and those of
//! [`Study::frf_peak_sensitivities`].

use crate::design::sensitivity::{
    derivative_terms, expr_derivative, receptance_derivative, Impedance,
};
use crate::design::targets::{
    transfer, transfer_derivative, Response, Target, TargetKind, TransferDerivative, TransferModes,
    Vary,
};
use crate::error::{NumericError, Result};
use crate::facade::{
    matrix_derivatives, Frequencies, FrfKind, FrfOptions, ModesOptions, SensitivityOptions,
    SensitivityResult, Shapes, SolverChoice, Study,
};
use crate::linalg::Matrix;

/// Whether [`responses`] gives gradients.
#[derive(Debug, Clone, Copy)]
pub(super) enum Want<'a> {
    /// Values only (the re-verification of a point).
    Values,
    /// ∂q/∂u_j of the varied parameters, with the point's sensitivities.
    Gradients(&'a [Vary], &'a SensitivityResult),
}

/// The [`Response`] of each target of `study` (`None` for a modal target).
///
/// # Errors
/// As the module doc.
pub(super) fn responses(
    study: &Study,
    targets: &[Target],
    want: Want,
) -> Result<Vec<Option<Response>>> {
    targets
        .iter()
        .map(|t| match &t.kind {
            TargetKind::FrfPeak { input, output, frf } => {
                frf_peak(study, input, output, *frf, want).map(Some)
            }
            TargetKind::Transfer { from, to } => {
                let (from, to) = (from.as_deref(), to.as_deref());
                transfer_response(
                    study,
                    from.unwrap_or_default(),
                    to.unwrap_or_default(),
                    want,
                )
                .map(Some)
            }
            _ => Ok(None),
        })
        .collect()
}

/// The frequencies the peaks are sought on (module doc).
pub fn peak_grid(natural_hz: &[f64], rigid_body: bool) -> Vec<f64> {
    let positive: Vec<f64> = natural_hz.iter().copied().filter(|f| *f > 0.0).collect();
    let lo = positive.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = positive.iter().copied().fold(0.0, f64::max);
    let mut grid = Vec::new();
    if !rigid_body {
        grid.push(0.0);
    }
    if hi > 0.0 {
        let (a, b) = ((lo / 10.0).log10(), (hi * 10.0).log10());
        let count = ((b - a) * 100.0).ceil() as usize;
        grid.extend((0..=count).map(|k| 10f64.powf(a + (b - a) * k as f64 / count as f64)));
        for f in &positive {
            grid.extend((-25..=25).map(|k| f * (1.0 + 0.002 * f64::from(k))));
        }
    }
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    grid
}

fn frf_peak(
    study: &Study,
    input: &str,
    output: &str,
    kind: FrfKind,
    want: Want,
) -> Result<Response> {
    let model = study.model();
    let modes = study.modes(&ModesOptions {
        shapes: Shapes::Omit,
        ..Default::default()
    })?;
    let natural: Vec<f64> = modes.modes.iter().map(|m| m.frequency_hz).collect();
    let rigid = modes.modes.iter().any(|m| m.rigid_body);
    let options = FrfOptions {
        input: input.to_string(),
        outputs: vec![output.to_string()],
        frequencies: Frequencies::List(peak_grid(&natural, rigid)),
        kind,
    };
    let rows = natural.len() + 1;
    let static_candidate = kind == FrfKind::Receptance && !rigid;
    let mut parts: Vec<(f64, Vec<f64>)> = Vec::with_capacity(rows);
    match want {
        Want::Values => {
            let r = study.frf(&options)?;
            let h0 = if static_candidate {
                r.values[0][0].norm()
            } else {
                0.0
            };
            parts.push((h0, Vec::new()));
            parts.extend(r.summary.peaks.iter().map(|p| (p.magnitude, Vec::new())));
        }
        Want::Gradients(varied, _) => {
            let names: Vec<String> = varied.iter().map(|v| v.name.clone()).collect();
            let values = model.parameter_values();
            let p: Vec<f64> = varied.iter().map(|v| values[v.index]).collect();
            let s = study.frf_peak_sensitivities(&options, &names)?;
            let peaks = s.len() / names.len().max(1);
            let index = |c: &str| model.coordinates().iter().position(|x| x == c);
            let h0 = match (static_candidate, modes.dense(), index(input), index(output)) {
                (true, Some(d), Some(j), Some(o)) => static_part(study, d, varied, j, o)?,
                _ => (0.0, vec![0.0; varied.len()]),
            };
            parts.push(h0);
            for k in 0..peaks {
                let grad = (0..names.len())
                    .map(|j| s[j * peaks + k].magnitude_per_si * p[j])
                    .collect();
                parts.push((s[k].magnitude, grad));
            }
        }
    }
    // The n largest peaks (a smaller one is met when they are), in order.
    while parts.len() > rows {
        let smallest = (1..parts.len())
            .min_by(|&a, &b| parts[a].0.total_cmp(&parts[b].0))
            .expect("more than one part");
        parts.remove(smallest);
    }
    let width = match want {
        Want::Values => 0,
        Want::Gradients(v, _) => v.len(),
    };
    parts.resize(rows, (0.0, vec![0.0; width]));
    Ok(Response { parts })
}

/// |H(0)| of the receptance and its gradient: `receptance_derivative` at
/// ω = 0 (the same ∂H = −H Z′ H as the peaks').
fn static_part(
    study: &Study,
    d: &crate::facade::DenseSolution,
    varied: &[Vary],
    j: usize,
    o: usize,
) -> Result<(f64, Vec<f64>)> {
    let model = study.model();
    let params = model.parameter_values();
    let mut value = 0.0;
    let mut grad = Vec::with_capacity(varied.len());
    for v in varied {
        let t = derivative_terms(model, v.index, &params)?;
        let z = Impedance {
            mass: &d.mass_matrix,
            damping: d.damping_matrix.as_ref(),
            stiffness: &d.stiffness_matrix,
            loss_factor: d.loss_factor,
            loss_factor_derivative: model
                .damping_spec()
                .loss_factor
                .as_ref()
                .map_or(0.0, |e| expr_derivative(e, v.index, &params)),
        };
        let (h, dh) = receptance_derivative(&z, &t, 0.0, j, o).ok_or_else(|| {
            crate::Error::from(NumericError::NotDifferentiable {
                model: model.name().to_string(),
                quantity: "|H(0)|".into(),
                parameter: v.name.clone(),
                reason: "K is singular".into(),
            })
        })?;
        value = h.norm();
        grad.push(if value > 0.0 {
            (h.conj() * dh).re / value * params[v.index]
        } else {
            0.0
        });
    }
    Ok((value, grad))
}

fn rows_of(m: &Matrix) -> Vec<Vec<f64>> {
    let n = m.dim();
    (0..n)
        .map(|r| (0..n).map(|c| m[(r, c)]).collect())
        .collect()
}

fn transfer_response(study: &Study, from: &str, to: &str, want: Want) -> Result<Response> {
    let model = study.model();
    let index = |c: &str| model.coordinates().iter().position(|x| x == c);
    let (Some(source), Some(target)) = (index(from), index(to)) else {
        unreachable!("the coordinates are resolved when the problem is made")
    };
    let modal = study.modes(&ModesOptions {
        shapes: Shapes::MassNormalized,
        solver: SolverChoice::Dense,
        ..Default::default()
    })?;
    let not = |parameter: &str, reason: &str| -> crate::Error {
        NumericError::NotDifferentiable {
            model: model.name().to_string(),
            quantity: format!("the transfer {from} → {to}"),
            parameter: parameter.to_string(),
            reason: reason.to_string(),
        }
        .into()
    };
    let dense = modal
        .dense()
        .ok_or_else(|| not("", "the transfer needs the dense modal solve"))?;
    let mass = rows_of(&dense.mass_matrix);
    let (omega, shapes) = match want {
        Want::Values => (
            modal
                .modes
                .iter()
                .map(|m| m.omega_rad_s)
                .collect::<Vec<_>>(),
            modal
                .modes
                .iter()
                .map(|m| m.shape_mass_normalized.clone())
                .collect::<Vec<_>>(),
        ),
        Want::Gradients(_, s) => (s.modes.iter().map(|m| m.omega_rad_s).collect(), Vec::new()),
    };
    let Want::Gradients(varied, s) = want else {
        let m = TransferModes {
            omega: &omega,
            shapes: &shapes,
            mass: &mass,
            source,
            target,
        };
        let x = transfer(&m).ok_or_else(|| not("", "ω₂ = ω₁: there is no beat"))?;
        return Ok(Response {
            parts: vec![(x.value, Vec::new())],
        });
    };
    let shape_s = study.shape_sensitivities(&SensitivityOptions {
        parameters: varied.iter().map(|v| v.name.clone()).collect(),
        count: None,
        solver: SolverChoice::Dense,
    })?;
    let m = TransferModes {
        omega: &omega,
        shapes: &shape_s.shapes,
        mass: &mass,
        source,
        target,
    };
    let x = transfer(&m).ok_or_else(|| not("", "ω₂ = ω₁: there is no beat"))?;
    let n = mass.len();
    let mut grad = Vec::with_capacity(varied.len());
    for (j, v) in varied.iter().enumerate() {
        let p = &s.parameters[j];
        let d_omega: Vec<f64> = p
            .modes
            .iter()
            .map(|m| m.omega_rad_s_per_si.unwrap_or(0.0))
            .collect();
        let d_shapes: Vec<Vec<f64>> = shape_s.parameters[j]
            .1
            .iter()
            .cloned()
            .collect::<Option<_>>()
            .ok_or_else(|| {
                not(
                    &v.name,
                    "a repeated eigenvalue: the mode shapes have no derivative",
                )
            })?;
        let dm = matrix_derivatives(model, &v.name)?.mass;
        let d_mass: Vec<Vec<f64>> = dm.chunks(n).map(<[f64]>::to_vec).collect();
        let d = TransferDerivative {
            omega: &d_omega,
            shapes: &d_shapes,
            mass: &d_mass,
        };
        grad.push(p.value_si * transfer_derivative(&m, &x, &d));
    }
    Ok(Response {
        parts: vec![(x.value, grad)],
    })
}
