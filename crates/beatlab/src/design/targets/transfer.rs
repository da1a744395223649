//! The energy transfer τ from coordinate s to coordinate t within a beat,
//! and its exact derivative.
//!
//! ```text
//! x(0) = a e_s, ẋ(0) = 0, undamped:  x(t) = a Σ_i φ_i (φ_iᵀ M e_s) cos ω_i t        (φ_i mass-normalised)
//! x_t(t) = a Re z(t),  z(t) = Σ_i c_i e^{iω_i t},  c_i = φ_ti (Mφ_i)_s               (|z|: x_t's envelope)
//! μ_s = M_ss (the mass moved when s alone is displaced), μ_t = 1/(M⁻¹)_tt (the mass a force at t moves)
//! E_t(t) = ½ μ_t ω̄² a²|z(t)|² of t's envelope, E_s = ½ μ_s ω̄² a² of the displacement given (common ω̄)
//! τ = max_{0 ≤ t ≤ T_b} E_t/E_s = max g(t) / D,   g = |z|²,  D = M_ss (M⁻¹)_tt,  T_b = 2π/(ω₂ − ω₁)
//! ```
//!
//! 0 ≤ τ ≤ 1 for any n (Cauchy–Schwarz: Σ|φ_ti||(Mφ_i)_s| ≤ √(Σφ_ti²)·√(Σ(Mφ_i)_s²)
//! = √((M⁻¹)_tt M_ss), from ΦΦᵀ = M⁻¹). Two modes: Σc_i = δ_st (ΦΦᵀM = I),
//! so c₂ = −c₁, g = 2c₁²(1 − cos(ω₂ − ω₁)t) is T_b-periodic with its maximum
//! 4c₁² at t = T_b/2, and for a diagonal M with amplitude ratios r_i = φ_2i/φ_1i
//! (m₁ + m₂r₁r₂ = 0): τ = 4|r₁r₂|/(|r₁| + |r₂|)², 1 exactly when |r₁| = |r₂|
//! (a symmetric system, at any coupling).
//!
//! **The maximum.** g is a trigonometric sum of the differences ω_i − ω_j
//! (computed with δ_i = ω_i − ω₁, so the carrier does not enter): sampled at
//! N = max(64, 32·(ω_n − ω₁)/(ω₂ − ω₁) + 1) equal steps of [0, T_b] (at most
//! [`MAX_SAMPLES`]: 32 per period of its fastest term, whose peaks are then
//! within the bracket of a sampled one), every sampled local maximum is
//! refined by safeguarded Newton on g′ = 0 in its bracket to |Δt| ≤ 4ε·T_b,
//! and the largest refined value (or the end T_b) is the maximum.
//!
//! **The derivative** (envelope theorem: at an interior maximiser g′ = 0,
//! so t*'s own shift does not enter):
//!
//! ```text
//! ∂τ/∂p = (∂g/∂p|_t* + g′(T_b)·∂T_b/∂p [t* = T_b only]) / D − τ ∂D/∂p / D
//! ∂g/∂p = 2 Re(conj(z) Σ_i (c_i′ + i t* δ_i′ c_i) e^{iδ_i t*}),   δ_i′ = ω_i′ − ω₁′
//! c_i′ = φ_ti′ (Mφ_i)_s + φ_ti (M′φ_i + Mφ_i′)_s                          (φ_i′ by Nelson's method)
//! ∂D/∂p = M′_ss y_t − M_ss yᵀM′y,   y = M⁻¹ e_t;   ∂T_b/∂p = −T_b (ω₂′ − ω₁′)/(ω₂ − ω₁)
//! ```
//!
//! Damping is not part of τ: it is the conservative exchange of the
//! undamped modes (a damped model's transfer is that of its M and K).

use super::dense::{dot, solve_square};
use std::f64::consts::PI;

/// The most samples of [0, T_b] the search takes (module doc).
pub const MAX_SAMPLES: usize = 1 << 20;

/// The undamped modes at a point, as τ needs them.
#[derive(Debug, Clone, Copy)]
pub struct TransferModes<'a> {
    /// ω_i, rad/s, ascending (at least two).
    pub omega: &'a [f64],
    /// φ_i, mass-normalised, one per mode.
    pub shapes: &'a [Vec<f64>],
    /// M, n × n rows.
    pub mass: &'a [Vec<f64>],
    /// s, the coordinate displaced.
    pub source: usize,
    /// t, the coordinate receiving.
    pub target: usize,
}

/// τ and where it is reached.
#[derive(Debug, Clone, PartialEq)]
pub struct Transfer {
    /// τ, dimensionless (0 … 1).
    pub value: f64,
    /// t*, s.
    pub time_s: f64,
    /// T_b = 2π/(ω₂ − ω₁), s.
    pub beat_period_s: f64,
    /// Whether t* is the end T_b of the interval (not a stationary point).
    pub at_end: bool,
    c: Vec<f64>,
    d: f64,
    y: Vec<f64>,
}

/// The derivatives of the modes with respect to one parameter.
#[derive(Debug, Clone, Copy)]
pub struct TransferDerivative<'a> {
    /// ∂ω_i/∂p.
    pub omega: &'a [f64],
    /// ∂φ_i/∂p.
    pub shapes: &'a [Vec<f64>],
    /// ∂M/∂p, n × n rows.
    pub mass: &'a [Vec<f64>],
}

/// z(t) = Σ c_i e^{iδ_i t} and its first two t-derivatives, as (re, im).
fn sums(c: &[f64], delta: &[f64], t: f64) -> [(f64, f64); 3] {
    let mut out = [(0.0, 0.0); 3];
    for (&ci, &di) in c.iter().zip(delta) {
        let (s, co) = (di * t).sin_cos();
        out[0].0 += ci * co;
        out[0].1 += ci * s;
        // i δ c e^{iδt}
        out[1].0 -= di * ci * s;
        out[1].1 += di * ci * co;
        // −δ² c e^{iδt}
        out[2].0 -= di * di * ci * co;
        out[2].1 -= di * di * ci * s;
    }
    out
}

/// g, g′, g″ at t.
fn g_derivatives(c: &[f64], delta: &[f64], t: f64) -> (f64, f64, f64) {
    let [z, z1, z2] = sums(c, delta, t);
    let g = z.0 * z.0 + z.1 * z.1;
    let g1 = 2.0 * (z.0 * z1.0 + z.1 * z1.1);
    let g2 = 2.0 * (z1.0 * z1.0 + z1.1 * z1.1 + z.0 * z2.0 + z.1 * z2.1);
    (g, g1, g2)
}

/// The stationary point of g in [a, b] (g′(a) ≥ 0 ≥ g′(b) expected), by
/// Newton steps kept inside the bracket (bisection otherwise).
fn refine(c: &[f64], delta: &[f64], mut a: f64, mut b: f64, tol: f64) -> f64 {
    let mut t = 0.5 * (a + b);
    for _ in 0..100 {
        let (_, g1, g2) = g_derivatives(c, delta, t);
        if g1 > 0.0 {
            a = t;
        } else {
            b = t;
        }
        let newton = t - g1 / g2;
        let next = if g2 < 0.0 && newton > a && newton < b {
            newton
        } else {
            0.5 * (a + b)
        };
        let step = (next - t).abs();
        t = next;
        if step <= tol || b - a <= tol {
            break;
        }
    }
    t
}

/// D = M_ss (M⁻¹)_tt and y = M⁻¹e_t; `None` when M is singular.
fn denominator(mass: &[Vec<f64>], s: usize, t: usize) -> Option<(f64, Vec<f64>)> {
    let mut e_t = vec![0.0; mass.len()];
    e_t[t] = 1.0;
    let y = solve_square(mass, &e_t)?;
    Some((mass[s][s] * y[t], y))
}

/// D = M_ss (M⁻¹)_tt of τ(s→t) (module doc), the ratio μ_s/μ_t of the two
/// energies' masses; `None` when M is singular. The measured exchange
/// ([`crate::identify::beats`]) divides by the same D.
pub fn transfer_denominator(mass: &[Vec<f64>], source: usize, target: usize) -> Option<f64> {
    denominator(mass, source, target).map(|(d, _)| d)
}

/// τ of `m` (module doc); `None` when ω₂ = ω₁ (no beat) or M is singular.
pub fn transfer(m: &TransferModes) -> Option<Transfer> {
    let (s, t) = (m.source, m.target);
    let (w1, w2) = (m.omega[0], *m.omega.get(1)?);
    if w2 <= w1 {
        return None;
    }
    let tb = 2.0 * PI / (w2 - w1);
    let c: Vec<f64> = m
        .shapes
        .iter()
        .map(|phi| phi[t] * dot(&m.mass[s], phi))
        .collect();
    let (d, y) = denominator(m.mass, s, t)?;
    let delta: Vec<f64> = m.omega.iter().map(|w| w - w1).collect();
    let spread = delta.iter().fold(0.0_f64, |x, &v| x.max(v.abs()));
    let count = ((32.0 * spread / (w2 - w1)).ceil() as usize + 1).clamp(64, MAX_SAMPLES);
    let h = tb / count as f64;
    let g_at = |k: usize| g_derivatives(&c, &delta, k as f64 * h).0;
    let samples: Vec<f64> = (0..=count).map(g_at).collect();
    let tol = 4.0 * f64::EPSILON * tb;
    let mut best = (samples[count], tb, true);
    for k in 1..count {
        if samples[k] >= samples[k - 1] && samples[k] >= samples[k + 1] {
            let tk = refine(&c, &delta, (k - 1) as f64 * h, (k + 1) as f64 * h, tol);
            let gk = g_derivatives(&c, &delta, tk).0;
            if gk > best.0 {
                best = (gk, tk, false);
            }
        }
    }
    Some(Transfer {
        value: best.0 / d,
        time_s: best.1,
        beat_period_s: tb,
        at_end: best.2,
        c,
        d,
        y,
    })
}

/// ∂τ/∂p at `x` = [`transfer`]`(m)` (module doc).
pub fn transfer_derivative(m: &TransferModes, x: &Transfer, dp: &TransferDerivative) -> f64 {
    let (s, t) = (m.source, m.target);
    let (w1, w2) = (m.omega[0], m.omega[1]);
    let delta: Vec<f64> = m.omega.iter().map(|w| w - w1).collect();
    let ts = x.time_s;
    let [z, ..] = sums(&x.c, &delta, ts);
    // Σ (c′ + i t δ′ c) e^{iδt}
    let (mut re, mut im) = (0.0, 0.0);
    for i in 0..m.omega.len() {
        let (phi, dphi) = (&m.shapes[i], &dp.shapes[i]);
        let mphi_s = dot(&m.mass[s], phi);
        let dc = dphi[t] * mphi_s + phi[t] * (dot(&dp.mass[s], phi) + dot(&m.mass[s], dphi));
        let dd = dp.omega[i] - dp.omega[0];
        let (sn, co) = (delta[i] * ts).sin_cos();
        let (ar, ai) = (dc, ts * dd * x.c[i]);
        re += ar * co - ai * sn;
        im += ar * sn + ai * co;
    }
    let mut dg = 2.0 * (z.0 * re + z.1 * im);
    if x.at_end {
        let (_, g1, _) = g_derivatives(&x.c, &delta, ts);
        let dtb = -x.beat_period_s * (dp.omega[1] - dp.omega[0]) / (w2 - w1);
        dg += g1 * dtb;
    }
    let my: Vec<f64> = dp.mass.iter().map(|row| dot(row, &x.y)).collect();
    let dd = dp.mass[s][s] * x.y[t] - m.mass[s][s] * dot(&x.y, &my);
    dg / x.d - x.value * dd / x.d
}
