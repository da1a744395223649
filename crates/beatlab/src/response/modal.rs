//! Exact free response by modal superposition (Eq. 13).
//!
//! With mass-normalised shapes φᵢ (Φᵀ M Φ = I) the modal coordinates are
//! decoupled, ηᵢ'' + ωᵢ² ηᵢ = 0, and start from
//!
//! ```text
//! ηᵢ(0) = φᵢᵀ M x₀,    η̇ᵢ(0) = φᵢᵀ M v₀.
//! ```
//!
//! A vibrating mode contributes φᵢ(aᵢ cos ωᵢt + bᵢ sin ωᵢt) with aᵢ = ηᵢ(0),
//! bᵢ = η̇ᵢ(0)/ωᵢ, i.e. Aᵢ ψᵢ sin(ωᵢ t + βᵢ) with ψᵢ the unit-length shape,
//!
//! ```text
//! Aᵢ = ‖φᵢ‖·√(aᵢ² + bᵢ²)   (m, the amplitude along ψᵢ),   βᵢ = atan2(aᵢ, bᵢ)   (rad),
//! ```
//!
//! so x₁(t) = Σ Aᵢψ₁ᵢ sin(ωᵢt + βᵢ) and x_j(t) = Σ rᵢ Aᵢψ₁ᵢ sin(ωᵢt + βᵢ) with
//! rᵢ = ψⱼᵢ/ψ₁ᵢ as in the paper. A rigid-body mode contributes
//! φᵢ(ηᵢ(0) + η̇ᵢ(0)·t). x (m), v (m/s) and a (m/s²) are evaluated in closed
//! form at any t (s).

use super::trajectory::{TimeGrid, Trajectory};
use crate::error::{Error, Result};
use crate::linalg::dot;
use crate::modal::ModalAnalysis;
use crate::model::System;
use serde::Serialize;

/// One mode's part of the free response.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalTerm {
    /// 1-based mode index.
    pub mode: usize,
    /// ω, rad/s.
    pub omega_rad_s: f64,
    /// ηᵢ(0) = φᵢᵀMx₀ (√kg·m).
    pub initial_modal_displacement: f64,
    /// η̇ᵢ(0) = φᵢᵀMv₀ (√kg·m/s).
    pub initial_modal_velocity: f64,
    /// Aᵢ, m: amplitude along the unit shape (0 for a rigid-body mode).
    pub amplitude_m: f64,
    /// βᵢ, rad, in (−π, π].
    pub phase_rad: f64,
    /// Whether this is a rigid-body mode (drifts instead of oscillating).
    pub rigid_body: bool,
}

/// The exact free response from x₀, v₀.
#[derive(Debug, Clone)]
pub struct FreeResponse {
    shapes: Vec<Vec<f64>>,
    terms: Vec<ModalTerm>,
    n: usize,
}

impl FreeResponse {
    /// Projects x₀ (m) and v₀ (m/s) onto the modes.
    ///
    /// # Errors
    /// [`Error::WrongLength`] if x₀ or v₀ does not have one entry per
    /// coordinate; [`Error::NonFinite`] for a non-finite entry.
    pub fn new(system: &System, modal: &ModalAnalysis, x0: &[f64], v0: &[f64]) -> Result<Self> {
        let n = system.dof();
        for (field, v) in [("x0", x0), ("v0", v0)] {
            if v.len() != n {
                return Err(Error::WrongLength {
                    field: field.into(),
                    what: "components",
                    found: v.len(),
                    expected: n,
                });
            }
            if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
                return Err(Error::NonFinite {
                    field: field.into(),
                    value: *bad,
                });
            }
        }
        let mx0 = system.mass_matrix.mul_vec(x0);
        let mv0 = system.mass_matrix.mul_vec(v0);
        let mut terms = Vec::with_capacity(n);
        let mut shapes = Vec::with_capacity(n);
        for m in &modal.modes {
            let phi = &m.shape_mass_normalized;
            let (a, eta_dot) = (dot(phi, &mx0), dot(phi, &mv0));
            let len = crate::linalg::norm2(phi);
            let (amp, phase) = if m.rigid_body {
                (0.0, 0.0)
            } else {
                let b = eta_dot / m.omega_rad_s;
                (len * a.hypot(b), a.atan2(b))
            };
            terms.push(ModalTerm {
                mode: m.index,
                omega_rad_s: m.omega_rad_s,
                initial_modal_displacement: a,
                initial_modal_velocity: eta_dot,
                amplitude_m: amp,
                phase_rad: phase,
                rigid_body: m.rigid_body,
            });
            shapes.push(phi.clone());
        }
        Ok(Self { shapes, terms, n })
    }

    /// The modal terms (amplitudes and phases of Eq. 13).
    pub fn terms(&self) -> &[ModalTerm] {
        &self.terms
    }

    /// Mass-normalised shapes, one per term.
    pub fn shapes(&self) -> &[Vec<f64>] {
        &self.shapes
    }

    /// Number of coordinates.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// Writes x(t) (m), v(t) (m/s) and a(t) (m/s²) into the slices.
    ///
    /// # Panics
    /// If a slice is shorter than the number of coordinates.
    pub fn state_into(&self, t: f64, x: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        x[..self.n].fill(0.0);
        v[..self.n].fill(0.0);
        a[..self.n].fill(0.0);
        for (term, phi) in self.terms.iter().zip(&self.shapes) {
            let (eta, eta_d, eta_dd) = modal_coordinate(term, t);
            for j in 0..self.n {
                x[j] += phi[j] * eta;
                v[j] += phi[j] * eta_d;
                a[j] += phi[j] * eta_dd;
            }
        }
    }

    /// (x, v, a) at time t (s).
    pub fn state(&self, t: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let (mut x, mut v, mut a) = (vec![0.0; self.n], vec![0.0; self.n], vec![0.0; self.n]);
        self.state_into(t, &mut x, &mut v, &mut a);
        (x, v, a)
    }
}

/// Exact samples are re-seeded with `sin_cos` every this many steps.
const RESEED: usize = 64;

impl FreeResponse {
    /// The exact response on a uniform grid.
    ///
    /// Each mode's phase e^{iωtₖ} is advanced by one complex multiplication
    /// per sample and re-seeded from `sin_cos(ω·tₖ)` every 64 samples, so the
    /// rounding error stays below ~64·ε relative (measured ≤ 1e-14) while the
    /// cost is a few multiply-adds per sample and mode.
    pub fn sample(&self, grid: TimeGrid) -> Trajectory {
        let n = self.n;
        let mut tr = Trajectory::zeros(grid, n);
        let dt = grid.dt_s;
        for (term, phi) in self.terms.iter().zip(&self.shapes) {
            let (a0, ad) = (term.initial_modal_displacement, term.initial_modal_velocity);
            if term.rigid_body {
                for k in 0..grid.samples {
                    let t = grid.time(k);
                    add_mode(&mut tr, k, phi, a0 + ad * t, ad, 0.0);
                }
                continue;
            }
            let w = term.omega_rad_s;
            let b = ad / w;
            let (rs, rc) = (w * dt).sin_cos();
            let (mut s, mut c) = (0.0f64, 1.0f64);
            for k in 0..grid.samples {
                if k % RESEED == 0 {
                    (s, c) = (w * grid.time(k)).sin_cos();
                }
                let eta = a0 * c + b * s;
                add_mode(&mut tr, k, phi, eta, w * (b * c - a0 * s), -w * w * eta);
                (s, c) = (s * rc + c * rs, c * rc - s * rs);
            }
        }
        tr
    }
}

#[inline]
fn add_mode(tr: &mut Trajectory, k: usize, phi: &[f64], eta: f64, eta_d: f64, eta_dd: f64) {
    let n = phi.len();
    let base = k * n;
    for j in 0..n {
        tr.x[base + j] += phi[j] * eta;
        tr.v[base + j] += phi[j] * eta_d;
        tr.a[base + j] += phi[j] * eta_dd;
    }
}

/// η, η̇, η̈ of one modal coordinate at time t.
fn modal_coordinate(term: &ModalTerm, t: f64) -> (f64, f64, f64) {
    let (a, ad) = (term.initial_modal_displacement, term.initial_modal_velocity);
    if term.rigid_body {
        return (a + ad * t, ad, 0.0);
    }
    let w = term.omega_rad_s;
    let b = ad / w;
    let (s, c) = (w * t).sin_cos();
    let eta = a * c + b * s;
    (eta, w * (b * c - a * s), -w * w * eta)
}
