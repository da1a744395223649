//! The zeros of the undamped FRF, which tell a true antiresonance of a
//! damped |H| from a mere minimum between two peaks.
//!
//! Undamped (C = 0, η = 0, C_u = 0), output j's response to the excitation
//! F(Ω) = f₀ − Ω² f₂ (a unit force on coordinate i: f₀ = e_i, f₂ = 0; a
//! unit base motion: f₀ = −K_u, f₂ = −M_u) is, with λ = Ω² and the
//! mass-normalised modes (λ_r, φ_r), the real rational function
//!
//!   H_u(λ) = Σ_r φ_jr (φ_rᵀf₀ − λ φ_rᵀf₂) / (λ_r − λ).
//!
//! For a force its zeros are the eigenvalues of K − λM with the input's row
//! i and the output's column j removed (Cramer's rule: H_ji = (−1)^{i+j}
//! det(minor)/det(K − λM)): the undamped antiresonances. A driving point
//! (j = i) has exactly one between each pair of consecutive poles (its
//! residues φ_ir² are all positive, so H_u runs from −∞ to +∞ there: the
//! zeros interlace the poles); a cross FRF has one where the residues of
//! the two poles have the same sign and none (or two) where they differ.
//!
//! A minimum of the damped |H| at λ_min is an antiresonance when H_u has a
//! zero between the two poles seen by output j that bracket λ_min (0 below
//! the first, ∞ above the last); otherwise it is a minimum between peaks.
//! The zeros are located as sign changes of H_u at [`SAMPLES`] points
//! clustered towards both poles, each bisected to rounding; two zeros
//! closer than the sampling are taken for none (they nearly cancel, and
//! so does the dip they would make). Only poles the output sees (modal
//! participation above 1e-12 of the largest, as for the undamped peaks)
//! enter H_u and bracket the intervals.

use crate::linalg::dot;
use crate::modal::ModalAnalysis;

/// Sign-change samples per interval between two poles.
pub const SAMPLES: usize = 512;

/// A pole's participation below this fraction of the largest is not seen.
const SEEN: f64 = 1e-12;

/// H_u of one output: the poles it sees and their numerator terms.
#[derive(Debug, Clone, Default)]
pub struct UndampedFrf {
    /// λ_r, rad²/s², ascending.
    lambda: Vec<f64>,
    /// φ_jr·φ_rᵀf₀ (the residue of a force).
    a: Vec<f64>,
    /// φ_jr·φ_rᵀf₂.
    b: Vec<f64>,
}

impl UndampedFrf {
    /// H_u of output `j` for the excitation (f₀, f₂) (real parts: the
    /// undamped system), on the modes of `modal`.
    pub fn new(modal: &ModalAnalysis, j: usize, f0: &[f64], f2: &[f64]) -> Self {
        let terms: Vec<(f64, f64, f64)> = modal
            .modes
            .iter()
            .map(|m| {
                let phi = m.shape_mass_normalized.as_slice();
                (m.eigenvalue, phi[j] * dot(phi, f0), phi[j] * dot(phi, f2))
            })
            .collect();
        let top = terms
            .iter()
            .fold(0.0f64, |t, (_, a, b)| t.max(a.abs() + b.abs()));
        let mut out = Self::default();
        for (l, a, b) in terms {
            if a.abs() + b.abs() > SEEN * top {
                out.lambda.push(l);
                out.a.push(a);
                out.b.push(b);
            }
        }
        out
    }

    /// H_u(λ).
    fn eval(&self, lambda: f64) -> f64 {
        (0..self.lambda.len())
            .map(|r| (self.a[r] - lambda * self.b[r]) / (self.lambda[r] - lambda))
            .sum()
    }

    /// The zero of H_u nearest `f_hz` between the two poles seen that
    /// bracket it, Hz; `None` if H_u has none there (a minimum between
    /// peaks).
    pub fn zero_near(&self, f_hz: f64) -> Option<f64> {
        let to_lambda = |f: f64| (2.0 * std::f64::consts::PI * f).powi(2);
        let at = to_lambda(f_hz);
        let lo = self
            .lambda
            .iter()
            .copied()
            .filter(|&l| l < at)
            .fold(0.0f64, f64::max);
        // Above the last pole: up to 10⁴ times the larger of it and λ_min.
        let hi = self
            .lambda
            .iter()
            .copied()
            .filter(|&l| l > at)
            .fold(f64::INFINITY, f64::min);
        let hi = if hi.is_finite() { hi } else { 1e4 * at.max(lo) };
        let point = |k: usize| {
            let t = (1.0 - (std::f64::consts::PI * (k as f64 + 0.5) / SAMPLES as f64).cos()) / 2.0;
            lo + (hi - lo) * t
        };
        let mut best: Option<f64> = None;
        let (mut x0, mut h0) = (point(0), self.eval(point(0)));
        for k in 1..SAMPLES {
            let (x1, h1) = (point(k), self.eval(point(k)));
            if h0 == 0.0 || (h0 < 0.0) != (h1 < 0.0) {
                let z = self.bisect(x0, x1, h0);
                let hz = z.sqrt() / (2.0 * std::f64::consts::PI);
                if best.is_none_or(|b| (hz - f_hz).abs() < (b - f_hz).abs()) {
                    best = Some(hz);
                }
            }
            (x0, h0) = (x1, h1);
        }
        best
    }

    /// The λ in [a, b] where H_u changes sign (H_u(a) = `ha`).
    fn bisect(&self, mut a: f64, mut b: f64, ha: f64) -> f64 {
        if ha == 0.0 {
            return a;
        }
        for _ in 0..200 {
            let mid = 0.5 * (a + b);
            if mid <= a || mid >= b {
                break;
            }
            if (self.eval(mid) < 0.0) == (ha < 0.0) {
                a = mid;
            } else {
                b = mid;
            }
        }
        0.5 * (a + b)
    }
}
