//! A complete free-vibration run: trajectory, energies, error against the
//! exact solution, spectra, peaks matched to the analytic frequencies, and
//! the measured phase lead of acceleration over velocity.
//!
//! The reference for `max_error_vs_exact` is modal superposition on the same
//! grid: max_k,j |x_kj − x_kj^exact| / max_k,j |x_kj^exact|. Energies are
//! T = ½vᵀMv, U = ½xᵀKx (J). Spectra follow the contract of
//! [`crate::spectrum`]; each peak is matched to the nearest spectral line —
//! the undamped f_i, the damped f_d,i of a damped run, or a forcing
//! frequency ([`lines`]) — and reported with |f − f_line|/f_line. Damped and
//! forced runs add the power balance E(t) − E(0) = W_in(t) − W_d(t)
//! ([`balance`]).
//!
//! Spectra, peaks and phases are taken over the half-open record
//! [0, T), T = (N − 1)·Δt: the first N − 1 of the N samples, the last one
//! closing the period. So the bins are exactly fₖ = k/T (0.1 Hz for a 10 s
//! record) and, on the usual grids, the FFT length is smooth (10 s at
//! 0.1 ms: 10⁵ = 2⁵·5⁵ rather than the prime-factor-heavy 100 001).
//!
//! A coordinate at rest — its largest |x| over the record at most
//! [`AT_REST_RATIO`] of the largest coordinate's — has no peaks and a null
//! phase lead: what it shows is rounding noise (the node of a mode moves by
//! ~ε of the others, and two backward-stable eigensolvers put its "phase"
//! 20° apart).
//!
//! When a natural frequency is at or above the Nyquist frequency 1/(2Δt),
//! a peak may be its alias ([`crate::spectrum::nyquist`]): the peaks and
//! phases are then withheld (empty, null) and `nyquist` names the
//! frequencies.

use crate::error::{ModelError, NumericError, Result};
use crate::integrate::{simulate, Method, RunStats};
use crate::lagrange::NamedPoint;
use crate::modal::ModalAnalysis;
use crate::model::System;
use crate::response::{EnergyHistory, FreeResponse, TimeGrid, Trajectory};
use crate::rules::AT_REST_RATIO;
use crate::spectrum::nyquist::{Comparison, NyquistCheck};
use crate::spectrum::{peaks::peaks_in, phase, AmplitudeSpectrum, Analyzer, Window};
use rayon::prelude::*;
use serde::Serialize;

pub(crate) mod balance;
mod damped;
pub mod lines;
pub mod measurement;
mod nonlinear;
mod work;

pub use balance::WorkHistory;
pub use lines::{LineKind, MatchedPeak, ModeLine, SpectralLines};

/// What to simulate.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationSpec {
    /// Initial displacement x₀, m (one per coordinate).
    pub x0: Vec<f64>,
    /// Initial velocity v₀, m/s.
    pub v0: Vec<f64>,
    /// Output grid.
    pub grid: TimeGrid,
    /// Integration method.
    pub method: Method,
    /// Window of the spectra.
    pub window: Window,
}

/// The start of a free vibration in mode `mode` (1-based) alone: x₀ along
/// its unit shape φ, scaled so that its largest component has the magnitude
/// of the largest component of `x0` (x₀' = a·φ/max|φᵢ|, a = max|x0ᵢ|), and
/// v₀ = 0. Returns (x₀', v₀').
///
/// # Errors
/// [`ModelError::OutOfRange`] (field `mode`) if the model has no mode `mode`.
pub fn pure_mode_start(
    modal: &ModalAnalysis,
    mode: usize,
    x0: &[f64],
) -> Result<(Vec<f64>, Vec<f64>)> {
    let n = modal.modes.len();
    let Some(m) = modal.modes.get(mode.wrapping_sub(1)) else {
        return Err(ModelError::OutOfRange {
            field: "mode".into(),
            value: mode.to_string(),
            allowed: format!("the model has modes 1 to {n}"),
        }
        .into());
    };
    let amp = x0.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let top = m.shape_unit.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let start = m.shape_unit.iter().map(|v| amp * v / top).collect();
    Ok((start, vec![0.0; m.shape_unit.len()]))
}

/// The beat envelope e(t) ≥ 0 of x(t) = a·sin(ω₁t + β₁) + b·sin(ω₂t + β₂),
/// one coordinate of a free vibration in two modes (a = A₁φ₁ⱼ, b = A₂φ₂ⱼ
/// with the amplitudes A and phases β of Eq. 13 and the unit shapes φ):
/// e(t) = √(a² + b² + 2ab·cos((ω₂ − ω₁)t + β₂ − β₁)), so |x(t)| ≤ e(t) and
/// x touches ±e once per carrier period; e varies with the beat period
/// 2π/|ω₂ − ω₁|. One value per time in `times`, s.
pub fn beat_envelope(
    [a, b]: [f64; 2],
    [w1, w2]: [f64; 2],
    [beta1, beta2]: [f64; 2],
    times: &[f64],
) -> Vec<f64> {
    times
        .iter()
        .map(|t| {
            (a * a + b * b + 2.0 * a * b * ((w2 - w1) * t + beta2 - beta1).cos())
                .max(0.0)
                .sqrt()
        })
        .collect()
}

/// Amplitudes and phases of Eq. (13).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalSummary {
    /// A_i, m, along the unit shapes (0 for rigid-body modes).
    pub amplitudes: Vec<f64>,
    /// β_i, rad; `None` (null) for a mode that is not excited, i.e. whose
    /// amplitude is at most [`AT_REST_RATIO`] of the largest (its phase is
    /// rounding noise).
    pub phases_rad: Vec<Option<f64>>,
    /// f_i, Hz.
    pub frequencies_hz: Vec<f64>,
}

/// The energy part of the summary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EnergySummary {
    /// E(0), J.
    pub initial_j: f64,
    /// E(T) at the last sample, J.
    pub final_j: f64,
    /// The numerical energy drift: the energy not accounted for, relative.
    /// max |E − E₀|/E₀ for an undamped, unforced run; for a damped or
    /// forced run the power-balance error max|E − E₀ − W_in + W_d|/max(E,
    /// |W_in|, W_d) (`work.power_balance_relative_error`): energy lost to
    /// damping is dissipation (`work.dissipated_energy_j`), not drift.
    pub max_relative_drift: f64,
}

/// The summary written to `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimulationSummary {
    /// Model name.
    pub model: String,
    /// Coordinate names.
    pub coordinates: Vec<String>,
    /// Method name.
    pub method: String,
    /// Δt, s.
    pub dt_s: f64,
    /// Last sample time, s.
    pub duration_s: f64,
    /// Number of samples.
    pub samples: usize,
    /// x₀, m.
    pub x0_m: Vec<f64>,
    /// v₀, m/s.
    pub v0_m_s: Vec<f64>,
    /// Energy balance.
    pub energy: EnergySummary,
    /// max|x − x_exact| / max|x_exact| (0 for the exact method; null for
    /// `--nonlinear`, which has no exact solution to compare with).
    pub max_error_vs_exact: Option<f64>,
    /// The nonlinear run's equilibrium and its deviation from the
    /// linearised motion (absent for linear runs).
    #[serde(skip_serializing_if = "Option::is_none", flatten)]
    pub nonlinear: Option<NonlinearSummary>,
    /// Work done by damping and loads (absent for undamped, unforced runs).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub work: Option<WorkSummary>,
    /// Integrator counters.
    pub stats: RunStats,
    /// Eq. (13) amplitudes and phases.
    pub modal: ModalSummary,
    /// Window name.
    pub window: String,
    /// Spectral resolution Δf = 1/T = 1/((N − 1)Δt), Hz (module docs).
    pub spectrum_resolution_hz: f64,
    /// The natural and forcing lines the peaks are matched with.
    pub spectral_lines: SpectralLines,
    /// Peaks of every coordinate not at rest (module docs), each matched to
    /// its line.
    pub spectrum_peaks: Vec<MatchedPeak>,
    /// Measured phase lead of a over v per coordinate, degrees (null if v ≡ 0,
    /// for a coordinate at rest, or if the comparison is withheld for
    /// aliasing).
    pub phase_lead_acc_vs_vel_deg: Vec<Option<f64>>,
    /// The Nyquist frequency and the natural frequencies at or above it
    /// (then `spectrum_peaks` is empty and the phases null: module docs).
    pub nyquist: NyquistCheck,
}

/// What a run of the full nonlinear equations adds to the summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NonlinearSummary {
    /// `"nonlinear"`: the full Lagrange equations were integrated.
    pub equations: &'static str,
    /// The equilibrium q* that x is measured from.
    pub equilibrium: NamedPoint,
    /// max|x − x_linear| / max|x_linear|: how far the motion departs from
    /// the exact solution of the linearised equations (≈ 0 for small motions).
    pub max_deviation_from_linear: f64,
}

/// The energy balance of a damped or forced run ([`balance`]):
/// E(T) − E(0) = W_in − W_d, the works integrated independently of E.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WorkSummary {
    /// W_d = ∫ q̇ᵀC q̇ dt ≥ 0 over the record: the energy dissipated, J.
    pub dissipated_energy_j: f64,
    /// W_in = ∫ f(t)ᵀq̇ dt: the energy put in by forces and base motions, J.
    pub input_energy_j: f64,
    /// E(T) − E(0), J.
    pub energy_change_j: f64,
    /// W_d / (E(0) + W_in): the fraction of the energy dissipated (null
    /// when no energy was present or put in).
    pub dissipated_fraction: Option<f64>,
    /// max_t |E(t) − E(0) − W_in(t) + W_d(t)| / max(E, |W_in|, W_d).
    pub power_balance_relative_error: f64,
    /// The check it passed: [`balance::POWER_BALANCE_EXACT_TOLERANCE`] for
    /// the exact method; null for integrated runs, whose balance error
    /// measures their energy error and is reported, not checked.
    pub power_balance_tolerance: Option<f64>,
}

/// An integration's results before the spectral analysis.
struct Run {
    trajectory: Trajectory,
    energy: EnergyHistory,
    stats: RunStats,
    max_error_vs_exact: Option<f64>,
    nonlinear: Option<NonlinearSummary>,
    work: Option<WorkSummary>,
    /// The lines peaks are matched with.
    lines: SpectralLines,
    work_history: Option<WorkHistory>,
}

/// A finished run.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The sampled motion.
    pub trajectory: Trajectory,
    /// T, U per sample.
    pub energy: EnergyHistory,
    /// One spectrum per coordinate (of x).
    pub spectra: Vec<AmplitudeSpectrum>,
    /// W_d(t), W_in(t) of a damped or forced run (None otherwise).
    pub work_history: Option<WorkHistory>,
    /// The summary.
    pub summary: SimulationSummary,
    /// The measurement-like record the options asked for
    /// ([`measurement::SensorOptions`]), or `None`.
    pub measurement: Option<measurement::SensorRecord>,
}

impl Simulation {
    /// Runs `spec` on `system` with its modal analysis `modal`.
    ///
    /// # Errors
    /// Bad initial conditions or integrator options.
    pub fn run(
        model_name: &str,
        system: &System,
        modal: &ModalAnalysis,
        spec: &SimulationSpec,
    ) -> Result<Self> {
        let free = FreeResponse::new(system, modal, &spec.x0, &spec.v0)?;
        work::check_free(
            spec,
            modal,
            &free,
            crate::integrate::budget::Equations::Linear,
        )?;
        let (traj, stats) = simulate(system, modal, spec.method, &spec.x0, &spec.v0, spec.grid)?;
        check_finite(&traj, spec.method.name())?;
        let max_error_vs_exact = if spec.method == Method::Exact {
            0.0
        } else {
            let (exact, _) = simulate(system, modal, Method::Exact, &spec.x0, &spec.v0, spec.grid)?;
            traj.max_relative_error(&exact)
        };
        let energy = EnergyHistory::new(&traj, &system.mass_matrix, &system.stiffness_matrix);
        let run = Run {
            trajectory: traj,
            energy,
            stats,
            max_error_vs_exact: Some(max_error_vs_exact),
            nonlinear: None,
            work: None,
            lines: SpectralLines::undamped(modal),
            work_history: None,
        };
        Self::finish(model_name, system, modal, spec, run)
    }

    /// Spectra, peaks, phases and the summary of a finished integration.
    fn finish(
        model_name: &str,
        system: &System,
        modal: &ModalAnalysis,
        spec: &SimulationSpec,
        run: Run,
    ) -> Result<Self> {
        let Run {
            trajectory: traj,
            energy,
            stats,
            max_error_vs_exact,
            nonlinear,
            work,
            lines,
            work_history,
        } = run;
        let n = system.dof();
        let free = FreeResponse::new(system, modal, &spec.x0, &spec.v0)?;
        let dt = spec.grid.dt_s;
        // The half-open record [0, T) (module docs).
        let len = spectral_length(spec.grid.samples);
        let an = Analyzer::new(len, dt, spec.window);
        let reach: Vec<f64> = (0..n)
            .map(|j| traj.x(j)[..len].iter().fold(0.0f64, |m, v| m.max(v.abs())))
            .collect();
        let top = reach.iter().fold(0.0f64, |m, &v| m.max(v));
        // Per coordinate, in parallel: the spectrum of x with its peaks, and
        // the phase of a against v (each FFT and refinement is independent);
        // a coordinate at rest has its spectrum only (module docs).
        let per: Vec<_> = (0..n)
            .into_par_iter()
            .map(|j| {
                let x = &traj.x(j)[..len];
                let moving = reach[j] > AT_REST_RATIO * top;
                let ((spectrum, found), lead) = rayon::join(
                    || {
                        let spectrum = an.spectrum(x);
                        let found = if moving {
                            peaks_in(&an, x, &spectrum, usize::MAX)
                        } else {
                            Vec::new()
                        };
                        (spectrum, found)
                    },
                    || {
                        moving
                            .then(|| phase::lead(&an, &traj.v(j)[..len], &traj.a(j)[..len]))
                            .flatten()
                    },
                );
                let matched: Vec<_> = found
                    .into_iter()
                    .filter(|p| !lines.is_rigid_body_content(p))
                    .map(|p| lines.classify(&system.coordinates[j], p))
                    .collect();
                (spectrum, matched, lead)
            })
            .collect();
        let mut spectra = Vec::with_capacity(n);
        let mut peaks = Vec::new();
        let mut leads = Vec::with_capacity(n);
        for (spectrum, matched, lead) in per {
            spectra.push(spectrum);
            peaks.extend(matched);
            leads.push(lead);
        }
        let nyquist = NyquistCheck::new(
            modal
                .modes
                .iter()
                .filter(|m| !m.rigid_body)
                .map(|m| (m.index, m.frequency_hz)),
            dt,
        );
        if nyquist.peaks_and_phases == Comparison::Withheld {
            // A peak may be an alias: no comparison with the natural
            // frequencies, no phase check (module docs).
            peaks.clear();
            leads.iter_mut().for_each(|l| *l = None);
        }
        let summary = SimulationSummary {
            model: model_name.to_string(),
            coordinates: system.coordinates.clone(),
            method: spec.method.name().to_string(),
            dt_s: dt,
            duration_s: spec.grid.time(spec.grid.samples - 1),
            samples: spec.grid.samples,
            x0_m: spec.x0.clone(),
            v0_m_s: spec.v0.clone(),
            energy: EnergySummary {
                initial_j: energy.initial_j,
                final_j: energy.total_j().last().copied().unwrap_or(0.0),
                max_relative_drift: work.map_or(energy.max_relative_drift, |w| {
                    w.power_balance_relative_error
                }),
            },
            max_error_vs_exact,
            nonlinear,
            work,
            stats,
            modal: ModalSummary {
                amplitudes: free.terms().iter().map(|t| t.amplitude_m).collect(),
                phases_rad: {
                    let top = free
                        .terms()
                        .iter()
                        .fold(0.0f64, |m, t| m.max(t.amplitude_m.abs()));
                    free.terms()
                        .iter()
                        .map(|t| (t.amplitude_m.abs() > AT_REST_RATIO * top).then_some(t.phase_rad))
                        .collect()
                },
                frequencies_hz: modal.modes.iter().map(|m| m.frequency_hz).collect(),
            },
            window: spec.window.name().to_string(),
            spectrum_resolution_hz: spectra.first().map_or(f64::NAN, |s| s.resolution_hz),
            spectral_lines: lines,
            spectrum_peaks: peaks,
            phase_lead_acc_vs_vel_deg: leads,
            nyquist,
        };
        Ok(Self {
            trajectory: traj,
            energy,
            spectra,
            work_history,
            summary,
            measurement: None,
        })
    }
}

/// Refuses a trajectory with non-finite values.
fn check_finite(traj: &Trajectory, method: &'static str) -> Result<()> {
    if traj.is_finite() {
        return Ok(());
    }
    Err(NumericError::Integration {
        method,
        reason: "non-finite values (unstable step?)".into(),
    }
    .into())
}

/// Samples of the half-open record [0, T): all but the last (which closes
/// the period), or all of them for a record of fewer than 3.
fn spectral_length(samples: usize) -> usize {
    if samples >= 3 {
        samples - 1
    } else {
        samples
    }
}
