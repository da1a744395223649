//! H(Ω) at one frequency: the modal sum (classical or no damping) or the
//! direct complex solve (non-classical damping).
//!
//! ```text
//! (K(1 + iη) − Ω²M + iΩC) X = F(Ω)
//! force at coordinate k:  F = e_k                              (X/F: m/N)
//! base input u:           F = −(K_u(1 + iη) + iΩC_u − Ω²M_u)   (X/U: m/m)
//! modal:  X_j = Σ_r φ_jr (φ_rᵀF) / (ω_r²(1 + iη) − Ω² + iΩc_r),  c_r = φ_rᵀCφ_r
//! ```
//!
//! The modal sum is exact for classical damping (all n modes, no
//! truncation): the undamped modes diagonalise M, K and C. A term whose
//! denominator vanishes (an undamped resonance hit exactly, a rigid-body
//! mode at 0 Hz) is infinite, never NaN; for rigid-body modes the factor Ω
//! of the denominator is cancelled against the kind's iΩ or −Ω² first, so
//! mobility and accelerance at 0 Hz take their limits.

use super::scaled::Omega;
use super::zero_limit::ZeroLimit;
use crate::linalg::Complex64 as c64;
use crate::linalg::Matrix;

/// Receptance X/F, mobility iΩ·X/F or accelerance −Ω²·X/F.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FrfKind {
    /// Displacement per force (m/N).
    Receptance,
    /// Velocity per force (m/(N·s)).
    Mobility,
    /// Acceleration per force (m/(N·s²)).
    Accelerance,
}

impl FrfKind {
    /// The name as written on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Receptance => "receptance",
            Self::Mobility => "mobility",
            Self::Accelerance => "accelerance",
        }
    }

    /// What it is, with its unit (as the CLI's `--help` shows it).
    pub fn describe(self) -> &'static str {
        match self {
            Self::Receptance => "Displacement per force, m/N (per base displacement: m/m)",
            Self::Mobility => "Velocity per force, m/(N·s)",
            Self::Accelerance => "Acceleration per force, m/(N·s²)",
        }
    }

    /// p of the factor (iΩ)^p: 0, 1, 2.
    pub(super) fn power(self) -> usize {
        match self {
            Self::Receptance => 0,
            Self::Mobility => 1,
            Self::Accelerance => 2,
        }
    }

    /// (iΩₛ)^p = (iΩ)^p·2^(−p·b) with p = 0, 1, 2 ([`Omega`]).
    fn scaled_factor(self, om: Omega) -> c64 {
        match self {
            Self::Receptance => c64::new(1.0, 0.0),
            Self::Mobility => c64::new(0.0, om.ws),
            Self::Accelerance => c64::new(-om.ws * om.ws, 0.0),
        }
    }
}

impl crate::choice::Choice for FrfKind {
    const ALL: &'static [Self] = &[Self::Receptance, Self::Mobility, Self::Accelerance];

    fn name(self) -> &'static str {
        FrfKind::name(self)
    }

    fn describe(self) -> &'static str {
        FrfKind::describe(self)
    }
}

impl std::fmt::Display for FrfKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// a/b, infinite rather than NaN when b = 0 — with the signs of a and of
/// the signed zero b (−Ω² at Ω = 0 is −0, so the limit from Ω > 0 is kept);
/// 0/0 = 0 (a mode that the input or output does not see).
pub(super) fn divide(a: c64, b: c64) -> c64 {
    if b.re == 0.0 && b.im == 0.0 {
        // IEEE division by a signed zero: x/±0 = ±∞·sign(x); 0/0 → 0.
        let part = |x: f64, d: f64| if x == 0.0 { 0.0 } else { x / d };
        return if b.im.is_sign_negative() && !b.re.is_sign_negative() {
            // b = 0 − 0i (an imaginary zero): a/(i·(−0)) = i·a/0.
            c64::new(part(-a.im, b.im), part(a.re, b.im))
        } else {
            c64::new(part(a.re, b.re), part(a.im, b.re))
        };
    }
    a / b
}

/// a·b, where a zero coefficient b gives (a signed) zero even when the power
/// of Ω in a has overflowed: the term is absent, not ∞·0 (the force input's
/// −Ω²·f2 with f2 = 0 beyond 1.3e154 Hz).
fn times(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        a.signum() * b
    } else {
        a * b
    }
}

/// Replaces NaN parts (∞ − ∞ of two infinite terms) by +∞.
pub(super) fn no_nan(z: c64) -> c64 {
    let f = |x: f64| if x.is_nan() { f64::INFINITY } else { x };
    c64::new(f(z.re), f(z.im))
}

/// The modal data of a classically damped system for one excitation.
#[derive(Debug, Clone)]
pub(super) struct Modal {
    /// ω_r², c_r per mode.
    pub omega2: Vec<f64>,
    pub c: Vec<f64>,
    pub eta: f64,
    /// φ_jr per output j (rows) and mode r.
    pub outputs: Vec<Vec<f64>>,
    /// Modal force φ_rᵀF(Ω) = f0 + iΩ·f1 − Ω²·f2 (real parts of each power).
    /// For a base input f0 of a rigid-body mode is exactly 0 (a rigid motion
    /// does not stretch the springs to the base), so its force is Ω·(i·f1 − Ω·f2)
    /// and that Ω cancels too (`base`).
    pub f0: Vec<c64>,
    pub base: bool,
    pub f1: Vec<f64>,
    pub f2: Vec<f64>,
}

impl Modal {
    /// H_j(Ω) of every output into `out`, each term scaled as [`Omega`]
    /// says (numerator and denominator by the same power of two).
    pub fn eval(&self, om: Omega, kind: FrfKind, out: &mut [c64]) {
        out.iter_mut().for_each(|o| *o = c64::new(0.0, 0.0));
        let w = om.w;
        let p = kind.power() as i32;
        let i = c64::new(0.0, 1.0);
        for r in 0..self.omega2.len() {
            // φ_rᵀF·2^(−e·b).
            let force = |e: i32| {
                c64::new(om.scale(self.f0[r].re, e), om.scale(self.f0[r].im, e))
                    + c64::new(
                        times(-om.pow(2, e), self.f2[r]),
                        times(om.pow(1, e), self.f1[r]),
                    )
            };
            // (−Ω + i·c_r)·2^(−b).
            let lag = c64::new(-om.ws, om.scale(self.c[r], 1));
            let (num, den) = if self.omega2[r] == 0.0 && self.base {
                // F = Ω·G with G = i·f1 − Ω·f2; den = Ω(ic_r − Ω) (or −Ω²).
                let g =
                    |e: i32| c64::new(times(-om.pow(1, e), self.f2[r]), om.scale(self.f1[r], e));
                if self.c[r] == 0.0 {
                    // den = −Ω²: one more Ω to cancel.
                    match kind {
                        FrfKind::Receptance => (g(1), c64::new(-om.ws, 0.0)),
                        FrfKind::Mobility => (g(0) * (-i), c64::new(1.0, 0.0)),
                        FrfKind::Accelerance => (g(0) * w, c64::new(1.0, 0.0)),
                    }
                } else {
                    let kind_g = match kind {
                        FrfKind::Receptance => g(1),
                        FrfKind::Mobility => g(0) * c64::new(0.0, om.ws),
                        FrfKind::Accelerance => g(0) * (-om.pow(2, 1)),
                    };
                    (kind_g, lag)
                }
            } else if self.omega2[r] == 0.0 {
                // A rigid-body mode: den = −Ω² + iΩc_r = Ω(ic_r − Ω), and
                // the kind's factor (1, iΩ, −Ω²) cancels powers of Ω first.
                let one = c64::new(1.0, 0.0);
                if self.c[r] == 0.0 {
                    match kind {
                        FrfKind::Receptance => (force(2), c64::new(-om.ws * om.ws, 0.0)),
                        FrfKind::Mobility => (force(1) * i, c64::new(-om.ws, 0.0)),
                        FrfKind::Accelerance => (force(0), one),
                    }
                } else {
                    match kind {
                        FrfKind::Receptance => (force(2), lag * om.ws),
                        FrfKind::Mobility => (force(1) * i, lag),
                        FrfKind::Accelerance => (force(0) * (-om.ws), lag),
                    }
                }
            } else {
                // Scaled by 2^(−2b): ω_r²(1 + iη)σ − Ωₛ² + iΩc_rσ.
                let den = c64::new(
                    om.scale(self.omega2[r], 2) - om.ws * om.ws,
                    om.scale(self.omega2[r] * self.eta, 2) + om.pow(1, 2) * self.c[r],
                );
                (force(2 - p) * kind.scaled_factor(om), den)
            };
            for (o, phi) in out.iter_mut().zip(&self.outputs) {
                *o += divide(num * phi[r], den);
            }
        }
        out.iter_mut().for_each(|o| *o = no_nan(*o));
    }
}

/// The matrices of a non-classically damped system for one excitation.
#[derive(Debug, Clone)]
pub(super) struct Direct {
    pub m: Matrix,
    pub c: Matrix,
    pub k: Matrix,
    pub eta: f64,
    pub outputs: Vec<usize>,
    /// F(Ω) = f0 + iΩ·f1 − Ω²·f2.
    pub f0: Vec<c64>,
    pub f1: Vec<f64>,
    pub f2: Vec<f64>,
    /// The exact values at 0 Hz when there are rigid-body modes (K singular).
    pub zero: Option<ZeroLimit>,
}

impl Direct {
    /// H_j(Ω) of every output into `out` (∞ where the matrix is singular;
    /// at 0 Hz with rigid-body modes the limits of [`ZeroLimit`]).
    ///
    /// Solves (σZ)·Y = 2^(−(2−p)b)·F with the scaled dynamic stiffness σZ
    /// ([`Omega`]); then H = Y·(iΩₛ)ᵖ.
    pub fn eval(&self, om: Omega, kind: FrfKind, out: &mut [c64]) {
        if let (0.0, Some(z)) = (om.w, &self.zero) {
            return z.eval(kind.power(), out);
        }
        let n = self.m.dim();
        let w2 = om.ws * om.ws;
        let mut a = vec![c64::new(0.0, 0.0); n * n];
        for i in 0..n {
            for j in 0..n {
                let kij = self.k[(i, j)];
                a[i * n + j] = c64::new(
                    om.scale(kij, 2) - w2 * self.m[(i, j)],
                    om.scale(kij * self.eta, 2) + om.pow(1, 2) * self.c[(i, j)],
                );
            }
        }
        let e = 2 - kind.power() as i32;
        let mut x: Vec<c64> = (0..n)
            .map(|i| {
                c64::new(om.scale(self.f0[i].re, e), om.scale(self.f0[i].im, e))
                    + c64::new(
                        times(-om.pow(2, e), self.f2[i]),
                        times(om.pow(1, e), self.f1[i]),
                    )
            })
            .collect();
        let solved = solve(&mut a, n, &mut x);
        let factor = kind.scaled_factor(om);
        for (o, &j) in out.iter_mut().zip(&self.outputs) {
            *o = if solved {
                no_nan(x[j] * factor)
            } else {
                c64::new(f64::INFINITY, 0.0)
            };
        }
    }
}

/// Gaussian elimination with partial pivoting on the complex n × n `a`
/// (row-major), overwriting `b` with a⁻¹b; false if a pivot is exactly 0.
fn solve(a: &mut [c64], n: usize, b: &mut [c64]) -> bool {
    for col in 0..n {
        let p = (col..n)
            .max_by(|&i, &j| {
                a[i * n + col]
                    .norm_sqr()
                    .total_cmp(&a[j * n + col].norm_sqr())
            })
            .unwrap_or(col);
        if a[p * n + col].norm_sqr() == 0.0 {
            return false;
        }
        if p != col {
            for j in 0..n {
                a.swap(p * n + j, col * n + j);
            }
            b.swap(p, col);
        }
        let inv = c64::new(1.0, 0.0) / a[col * n + col];
        for i in col + 1..n {
            let f = a[i * n + col] * inv;
            if f.re == 0.0 && f.im == 0.0 {
                continue;
            }
            for j in col..n {
                let v = a[col * n + j];
                a[i * n + j] -= f * v;
            }
            let v = b[col];
            b[i] -= f * v;
        }
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for j in i + 1..n {
            s -= a[i * n + j] * b[j];
        }
        b[i] = s / a[i * n + i];
    }
    true
}
