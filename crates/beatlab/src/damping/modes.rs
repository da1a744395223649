//! The damped modes: roots λ of det(λ²M + λC + K(1 + iη)) = 0 and their shapes.
//!
//! - **Classical** damping (or none): the undamped modes φᵢ (φᵀMφ = 1)
//!   diagonalise C, cᵢ = φᵢᵀCφᵢ, and each mode is the scalar quadratic
//!   λ² + cᵢλ + ωᵢ²(1 + iη) = 0: λ = (−cᵢ + √(cᵢ² − 4ωᵢ²(1 + iη)))/2 (the
//!   root with Im λ ≥ 0). With η = 0 and cᵢ ≥ 2ωᵢ (ζᵢ ≥ 1) the mode is
//!   overdamped: two real poles −ωᵢ(ζᵢ ∓ √(ζᵢ² − 1)).
//! - **Non-classical**: the quadratic eigenproblem itself, through a scaled
//!   companion linearisation solved by QZ ([`super::quadratic`]); the roots
//!   with Im λ > 0 are oscillatory modes, real roots (η = 0) are real poles;
//!   the shape φ is scaled so that its largest component is 1.
//!
//! Per mode: ωₙ = |λ|, ζ = −Re λ/|λ|, ω_d = Im λ, f_d = ω_d/2π,
//! δ = 2π·ζ/√(1 − ζ²) = −2π·Re λ/Im λ (logarithmic decrement), Q = 1/(2ζ).
//! Self-check: the backward error η(λ, φ) of every pair of the quadratic
//! problem ([`super::backward`]), recomputed from the reported λ and φ,
//! ≤ [`damped_backward_error_tolerance`] = 64·2n·ε (non-classical) or
//! [`classical_damping_tolerance`] (classical: the undamped modes' own
//! tolerance), else the result is refused. Units: rad/s, Hz, s.

use super::{Damping, DampingClass};
use crate::error::{NumericError, Result};
use crate::linalg::Complex64 as c64;
use crate::linalg::Matrix;
use crate::modal::ModalAnalysis;
use crate::model::System;
use crate::rules::{classical_damping_tolerance, damped_backward_error_tolerance};
use serde::Serialize;
use std::f64::consts::PI;

/// One damped mode (or real pole).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DampedMode {
    /// 1-based, in ascending order of |λ|.
    pub index: usize,
    /// λ = [Re, Im], rad/s (Im ≥ 0; for an overdamped mode the slower pole).
    pub eigenvalue_complex: [f64; 2],
    /// ωₙ = |λ| (the undamped ω for classical modes), rad/s.
    pub natural_omega_rad_s: f64,
    /// ζ = −Re λ/|λ| (cᵢ/(2ωᵢ) for classical modes); null for a rigid-body
    /// mode and for a real pole of non-classical damping.
    pub damping_ratio: Option<f64>,
    /// ω_d = Im λ, rad/s (0 for real poles).
    pub damped_omega_rad_s: f64,
    /// f_d = ω_d/2π, Hz.
    pub damped_frequency_hz: f64,
    /// 2π/ω_d, s; null for real poles.
    pub damped_period_s: Option<f64>,
    /// δ = ln(x(t)/x(t + T_d)) = 2πζ/√(1 − ζ²); null for real poles.
    pub log_decrement: Option<f64>,
    /// Q = 1/(2ζ); null when ζ is 0 or undefined.
    pub quality_factor: Option<f64>,
    /// Whether the mode is a real pole (ζ ≥ 1).
    pub overdamped: bool,
    /// Both real poles of an overdamped classical mode, 1/s.
    pub real_poles: Option<[f64; 2]>,
    /// The undamped mode this one is (classical damping).
    pub undamped_mode: Option<usize>,
    /// Complex shape [Re, Im] per coordinate, largest component 1
    /// (non-classical damping only; classical modes have the real undamped shapes).
    pub shape_complex: Option<Vec<[f64; 2]>>,
}

impl DampedMode {
    /// Whether this entry is a lone real pole of non-classical damping
    /// (a pair that split on the real axis, or a rigid-body root): it is
    /// not one of the numbered damped modes ([`DampedAnalysis::numbered`]).
    pub fn is_real_pole(&self) -> bool {
        self.overdamped && self.undamped_mode.is_none()
    }
}

/// The self-checks of a damped modal analysis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DampedChecks {
    /// Largest backward error of a pair (module documentation).
    pub residual_max: f64,
    /// Its tolerance.
    pub tolerance: f64,
    /// ‖CM⁻¹K − KM⁻¹C‖_F / ‖CM⁻¹K‖_F.
    pub commutator: f64,
}

/// The damped modes of a system.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DampedAnalysis {
    /// `none`, `classical` or `non-classical`.
    pub class: DampingClass,
    /// The modes and real poles, ascending |λ|.
    pub modes: Vec<DampedMode>,
    /// 2π/|ω_d2 − ω_d1| of the two lowest oscillatory modes; null if there
    /// are fewer than two or their damped frequencies coincide.
    pub beat_period_s: Option<f64>,
    /// Self-checks.
    pub checks: DampedChecks,
}

impl DampedAnalysis {
    /// The damped modes of `system` (undamped modes `modal`) with `damping`.
    ///
    /// # Errors
    /// [`NumericError::Eigensolver`]; [`NumericError::SelfCheckFailed`] when
    /// a pair's backward error exceeds its tolerance.
    pub fn new(system: &System, modal: &ModalAnalysis, damping: &Damping) -> Result<Self> {
        let mut modes = match damping.class {
            DampingClass::NonClassical => state_space(system, damping)?,
            _ => classical(modal, damping),
        };
        modes.sort_by(|a, b| a.natural_omega_rad_s.total_cmp(&b.natural_omega_rad_s));
        for (i, m) in modes.iter_mut().enumerate() {
            m.index = i + 1;
        }
        let mut analysis = Self {
            class: damping.class,
            modes,
            beat_period_s: None,
            checks: DampedChecks {
                residual_max: f64::NAN,
                tolerance: f64::NAN,
                commutator: damping.commutator,
            },
        };
        analysis.checks = analysis.verify(system, modal, damping)?;
        let modes = analysis.modes;
        let oscillatory: Vec<f64> = modes
            .iter()
            .filter(|m| m.damped_omega_rad_s > 0.0)
            .map(|m| m.damped_omega_rad_s)
            .collect();
        let beat_period_s = match oscillatory.as_slice() {
            [a, b, ..] if (b - a).abs() > 0.0 => Some(2.0 * PI / (b - a).abs()),
            _ => None,
        };
        Ok(Self {
            modes,
            beat_period_s,
            ..analysis
        })
    }

    /// The self-check (module documentation), recomputed from the reported
    /// eigenvalues and shapes: the largest backward error and its tolerance.
    ///
    /// # Errors
    /// [`NumericError::SelfCheckFailed`] when it exceeds the tolerance.
    pub fn verify(
        &self,
        system: &System,
        modal: &ModalAnalysis,
        damping: &Damping,
    ) -> Result<DampedChecks> {
        let n = system.dof();
        let zero = Matrix::zeros(n);
        let c = damping.matrix.as_ref().unwrap_or(&zero);
        let (m, k) = (&system.mass_matrix, &system.stiffness_matrix);
        let residual_max =
            super::backward::max_backward_error((m, c, k), damping.loss_factor, modal, &self.modes);
        let tolerance = match self.class {
            DampingClass::NonClassical => damped_backward_error_tolerance(n),
            _ => classical_damping_tolerance(n, modal.checks.mass_condition_number),
        };
        if !(residual_max <= tolerance) {
            return Err(NumericError::SelfCheckFailed {
                check: "damped backward error max ‖(λ²M + λC + K)φ‖/((|λ|²‖M‖ + |λ|‖C‖ + ‖K‖)‖φ‖)",
                value: residual_max,
                tolerance,
            }
            .into());
        }
        Ok(DampedChecks {
            residual_max,
            tolerance,
            commutator: damping.commutator,
        })
    }
}

impl DampedAnalysis {
    /// The numbered damped modes, ascending |λ|: every entry but the lone
    /// real poles of non-classical damping ([`DampedMode::is_real_pole`]).
    /// With classical damping (or none) the i-th is undamped mode i (an
    /// overdamped one included, ζ ≥ 1); with non-classical damping the i-th
    /// oscillatory pair. At most n entries: "damped mode i" (ζᵢ) of sweeps
    /// and maps.
    pub fn numbered(&self) -> impl Iterator<Item = &DampedMode> {
        self.modes.iter().filter(|m| !m.is_real_pole())
    }

    /// The lone real poles of non-classical damping, 1/s (≤ 0), ascending |λ|.
    pub fn real_poles_per_s(&self) -> Vec<f64> {
        self.modes
            .iter()
            .filter(|m| m.is_real_pole())
            .map(|m| m.eigenvalue_complex[0])
            .collect()
    }
}

/// A mode from its root λ (Im ≥ 0); `zeta` overrides −Re λ/|λ|.
fn from_root(lambda: c64, zeta: Option<f64>) -> DampedMode {
    let wn = lambda.norm();
    let zeta = zeta.or_else(|| (wn > 0.0).then(|| -lambda.re / wn));
    let wd = lambda.im.max(0.0);
    DampedMode {
        index: 0,
        eigenvalue_complex: [lambda.re, wd],
        natural_omega_rad_s: wn,
        damping_ratio: zeta,
        damped_omega_rad_s: wd,
        damped_frequency_hz: wd / (2.0 * PI),
        damped_period_s: (wd > 0.0).then(|| 2.0 * PI / wd),
        log_decrement: (wd > 0.0).then(|| -2.0 * PI * lambda.re / wd),
        quality_factor: zeta.filter(|z| *z > 0.0).map(|z| 1.0 / (2.0 * z)),
        overdamped: false,
        real_poles: None,
        undamped_mode: None,
        shape_complex: None,
    }
}

fn classical(modal: &ModalAnalysis, damping: &Damping) -> Vec<DampedMode> {
    let eta = damping.loss_factor;
    let cs: Vec<f64> = modal
        .modes
        .iter()
        .map(|mode| {
            let phi = &mode.shape_mass_normalized;
            damping.matrix.as_ref().map_or(0.0, |c| {
                let cphi = c.mul_vec(phi);
                crate::linalg::dot(phi, &cphi)
            })
        })
        .collect();
    // cᵣ at rounding level (a rigid-body mode's 1e-16 from a damper it does
    // not stretch) is zero.
    let top = cs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let floor = crate::rules::rounding_floor(cs.len(), top);
    modal
        .modes
        .iter()
        .zip(cs)
        .map(|(mode, ci)| {
            let ci = if ci.abs() <= floor { 0.0 } else { ci };
            let w = mode.omega_rad_s;
            let k = c64::new(w * w, w * w * eta);
            let disc = c64::new(ci * ci, 0.0) - k * 4.0;
            let mut m = if eta == 0.0 && disc.re >= 0.0 && w > 0.0 {
                // Overdamped (or critically damped): two real poles.
                let s = disc.re.sqrt();
                let (slow, fast) = ((-ci + s) / 2.0, (-ci - s) / 2.0);
                let mut m = from_root(c64::new(slow, 0.0), Some(ci / (2.0 * w)));
                m.natural_omega_rad_s = w;
                m.overdamped = true;
                m.real_poles = Some([slow, fast]);
                m.quality_factor = Some(w / ci);
                m
            } else if w == 0.0 {
                // A rigid-body mode: poles 0 and −cᵢ.
                let mut m = from_root(c64::new(0.0, 0.0), None);
                m.real_poles = (ci > 0.0).then_some([0.0, -ci]);
                m.overdamped = ci > 0.0;
                m
            } else {
                let mut root = (c64::new(-ci, 0.0) + disc.sqrt()) / 2.0;
                if root.im < 0.0 {
                    root = (c64::new(-ci, 0.0) - disc.sqrt()) / 2.0;
                }
                let zeta = (eta == 0.0).then(|| ci / (2.0 * w));
                let mut m = from_root(root, zeta);
                if eta == 0.0 {
                    m.natural_omega_rad_s = w;
                }
                m
            };
            m.undamped_mode = Some(mode.index);
            m
        })
        .collect()
}

/// The non-classical modes from the quadratic eigenproblem ([`super::quadratic`]).
fn state_space(system: &System, damping: &Damping) -> Result<Vec<DampedMode>> {
    let n = system.dof();
    let zero = Matrix::zeros(n);
    let c = damping.matrix.as_ref().unwrap_or(&zero);
    let eta = damping.loss_factor;
    let pairs =
        super::quadratic::eigenpairs(&system.mass_matrix, c, &system.stiffness_matrix, eta)?;
    let mut modes = Vec::new();
    for pair in pairs {
        let lambda = pair.lambda;
        let real = eta == 0.0 && lambda.im == 0.0;
        if !(lambda.im > 0.0 || real) {
            continue;
        }
        let p = &pair.x;
        let top = (0..n)
            .max_by(|&i, &j| p[i].norm().total_cmp(&p[j].norm()))
            .unwrap_or(0);
        let scale = p[top];
        let shape: Vec<[f64; 2]> = p
            .iter()
            .map(|&v| {
                let v = v / scale;
                [v.re, v.im]
            })
            .collect();
        let mut mode = from_root(lambda, None);
        if real {
            mode.damping_ratio = None;
            mode.overdamped = true;
            mode.quality_factor = None;
        }
        mode.shape_complex = Some(shape);
        modes.push(mode);
    }
    Ok(modes)
}
