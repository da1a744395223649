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
use crate::error::{ModelError, Result};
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
    /// [`ModelError::WrongLength`] if x₀ or v₀ does not have one entry per
    /// coordinate; [`ModelError::NonFinite`] for a non-finite entry;
    /// [`ModelError::OutOfRange`] when their energy overflows.
    pub fn new(system: &System, modal: &ModalAnalysis, x0: &[f64], v0: &[f64]) -> Result<Self> {
        let n = system.dof();
        for (field, v) in [("x0", x0), ("v0", v0)] {
            if v.len() != n {
                return Err(ModelError::WrongLength {
                    field: field.into(),
                    what: "components",
                    found: v.len(),
                    expected: n,
                }
                .into());
            }
            if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
                return Err(ModelError::NonFinite {
                    field: field.into(),
                    value: *bad,
                }
                .into());
            }
        }
        let mx0 = system.mass_matrix.mul_vec(x0);
        let mv0 = system.mass_matrix.mul_vec(v0);
        // Finite entries whose energy overflows (|x| ~ 1e308) would give a
        // non-finite response: refuse them here, naming the culprit.
        let kx0 = system.stiffness_matrix.mul_vec(x0);
        for (field, v, w) in [("x0", x0, &kx0), ("x0", x0, &mx0), ("v0", v0, &mv0)] {
            let e = 0.5 * dot(v, w);
            if !e.is_finite() || w.iter().any(|c| !c.is_finite()) {
                return Err(ModelError::OutOfRange {
                    field: field.into(),
                    value: format!("{v:?}"),
                    allowed: "initial conditions whose energy ½x₀ᵀKx₀ + ½v₀ᵀMv₀ and products Mx₀, Kx₀, Mv₀ are finite".into(),
                }
                .into());
            }
        }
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

/// Samples per block; each block re-seeds its phases from `sin_cos`.
const BLOCK: usize = 256;
/// Independent phase recurrences per mode (samples k ≡ ℓ mod LANES).
const LANES: usize = 8;
/// Samples per parallel task (a whole number of blocks).
const PIECE: usize = 16 * BLOCK;

/// The vibrating modes' data the sampling kernel needs.
struct Vibrating<'a> {
    terms: Vec<&'a ModalTerm>,
    shapes: Vec<&'a [f64]>,
    /// e^{iωℓΔt} per mode and lane, as (sin, cos).
    offsets: Vec<[(f64, f64); LANES]>,
}

impl FreeResponse {
    /// The exact response on a uniform grid (allocates the trajectory).
    ///
    /// In blocks of 256 samples, each mode's phase e^{iωtₖ} starts from
    /// `sin_cos(ω·tₖ)` in 8 interleaved lanes and advances by the exact
    /// rotation e^{8iωΔt}, so each value carries at most 33 rounded complex
    /// multiplications (error ≲ 33·ε relative, far below 1e-12). The modal
    /// coordinates ηᵢ, η̇ᵢ of a block are then combined into x, v, a with
    /// contiguous multiply-adds (compiled for AVX-512/AVX2 too, see
    /// `crate::simd`).
    /// Pieces of 4096 samples are computed in parallel (rayon); each sample's
    /// value does not depend on how the grid is cut.
    pub fn sample(&self, grid: TimeGrid) -> Trajectory {
        let mut tr = Trajectory::zeros(grid, self.n);
        self.sample_into(&mut tr);
        tr
    }

    /// As [`FreeResponse::sample`], into an existing trajectory (its grid is
    /// kept; its buffers are overwritten), so repeated runs reuse memory.
    ///
    /// # Panics
    /// If `tr` has a different number of coordinates.
    pub fn sample_into(&self, tr: &mut Trajectory) {
        use rayon::prelude::*;
        assert_eq!(
            tr.dof(),
            self.n,
            "trajectory has the wrong number of coordinates"
        );
        let grid = tr.grid;
        let (terms, shapes): (Vec<&ModalTerm>, Vec<&[f64]>) = self
            .terms
            .iter()
            .zip(&self.shapes)
            .filter(|(t, _)| !t.rigid_body)
            .map(|(t, s)| (t, s.as_slice()))
            .unzip();
        let offsets = terms
            .iter()
            .map(|t| std::array::from_fn(|l| (t.omega_rad_s * grid.dt_s * l as f64).sin_cos()))
            .collect();
        let vib = Vibrating {
            terms,
            shapes,
            offsets,
        };
        tr.pieces_mut(PIECE)
            .into_par_iter()
            .enumerate()
            .for_each(|(c, mut cols)| self.sample_piece(&vib, grid, c * PIECE, &mut cols));
    }

    /// Samples `start …` into the 3n column pieces `cols` (x…, v…, a…).
    fn sample_piece(
        &self,
        vib: &Vibrating<'_>,
        grid: TimeGrid,
        start: usize,
        cols: &mut [&mut [f64]],
    ) {
        crate::simd::run!(Self::sample_piece_kernel(self, vib, grid, start, cols))
    }

    #[inline(always)]
    fn sample_piece_kernel(
        &self,
        vib: &Vibrating<'_>,
        grid: TimeGrid,
        start: usize,
        cols: &mut [&mut [f64]],
    ) {
        let n = self.n;
        let nm = vib.terms.len();
        let len = cols.first().map_or(0, |c| c.len());
        let mut eta = vec![0.0; nm * BLOCK];
        let mut eta_d = vec![0.0; nm * BLOCK];
        let dt = grid.dt_s;
        for b0 in (0..len).step_by(BLOCK) {
            let bl = BLOCK.min(len - b0);
            for (m, t) in vib.terms.iter().enumerate() {
                let (a, w) = (t.initial_modal_displacement, t.omega_rad_s);
                let b = t.initial_modal_velocity / w;
                let (rs, rc) = (w * dt * LANES as f64).sin_cos();
                // Lane l starts at e^{iω(t₀ + lΔt)} = e^{iωt₀}·e^{iωlΔt}.
                let (s0, c0) = (w * grid.time(start + b0)).sin_cos();
                let (mut s, mut c) = ([0.0; LANES], [0.0; LANES]);
                for l in 0..LANES {
                    let (sl, cl) = vib.offsets[m][l];
                    (s[l], c[l]) = (s0 * cl + c0 * sl, c0 * cl - s0 * sl);
                }
                let e = &mut eta[m * BLOCK..(m + 1) * BLOCK];
                let ed = &mut eta_d[m * BLOCK..(m + 1) * BLOCK];
                let (wa, wb) = (w * a, w * b);
                for (ee, eed) in e.chunks_exact_mut(LANES).zip(ed.chunks_exact_mut(LANES)) {
                    let (mut ns, mut nc) = ([0.0; LANES], [0.0; LANES]);
                    for l in 0..LANES {
                        ee[l] = a * c[l] + b * s[l];
                        eed[l] = wb * c[l] - wa * s[l];
                        ns[l] = s[l] * rc + c[l] * rs;
                        nc[l] = c[l] * rc - s[l] * rs;
                    }
                    (s, c) = (ns, nc);
                }
            }
            let (xs, rest) = cols.split_at_mut(n);
            let (vs, accs) = rest.split_at_mut(n);
            for j in 0..n {
                let (x, v, acc) = (
                    &mut xs[j][b0..b0 + bl],
                    &mut vs[j][b0..b0 + bl],
                    &mut accs[j][b0..b0 + bl],
                );
                if nm == 0 {
                    x.fill(0.0);
                    v.fill(0.0);
                    acc.fill(0.0);
                }
                for m in 0..nm {
                    let p = vib.shapes[m][j];
                    let w = vib.terms[m].omega_rad_s;
                    let pa = -p * w * w;
                    let (e, ed) = (
                        &eta[m * BLOCK..m * BLOCK + bl],
                        &eta_d[m * BLOCK..m * BLOCK + bl],
                    );
                    if m == 0 {
                        for q in 0..bl {
                            x[q] = p * e[q];
                            v[q] = p * ed[q];
                            acc[q] = pa * e[q];
                        }
                    } else {
                        for q in 0..bl {
                            x[q] += p * e[q];
                            v[q] += p * ed[q];
                            acc[q] += pa * e[q];
                        }
                    }
                }
            }
        }
        for (term, phi) in self
            .terms
            .iter()
            .zip(&self.shapes)
            .filter(|(t, _)| t.rigid_body)
        {
            let (q0, qd) = (term.initial_modal_displacement, term.initial_modal_velocity);
            for j in 0..n {
                let (x, v) = cols.split_at_mut(n);
                for k in 0..len {
                    x[j][k] += phi[j] * (q0 + qd * grid.time(start + k));
                    v[j][k] += phi[j] * qd;
                }
            }
        }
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
