//! The direct (non-classical) FRF at exactly 0 Hz when the system has
//! rigid-body modes: there K(1 + iη) is singular, so the solve of
//! `super::response::Direct` cannot be used, and the value is the limit
//! Ω → 0⁺ of z = (iΩ)^p X(Ω) (p = 0, 1, 2 for receptance, mobility,
//! accelerance), computed exactly from its Laurent expansion.
//!
//! In the undamped modal basis (Φ mass-normalised, X = Φy, g = ΦᵀF with
//! F(Ω) = f0 + iΩf1 − Ω²f2, Ĉ = ΦᵀCΦ) the equations are
//! (Λ(1 + iη) − Ω²I + iΩĈ) y = g. The rigid-body block Ĉ_RR (positive
//! semidefinite) is diagonalised, Ĉ_RR = V diag(c) Vᵀ, which splits the
//! rigid-body modes ψ = Φ_R V into
//!
//! - **free** ones (c = 0): C ψ = 0 exactly (C is PSD), so they decouple:
//!   −Ω²y = g, z = −(iΩ)^p g/Ω²;
//! - **damped** ones (c > 0): (iΩc − Ω²)y + iΩ(Ĉ_DE y_E) = g, so y = a/Ω + b
//!   with a = g0/(ic);
//!
//! and the elastic modes e (λ = ω² > 0) then have λ(1 + iη)y_E → g_E0 −
//! Ĉ_ED(g_D0/c). The limits, per kind (∞ where a leading coefficient is
//! not zero):
//!
//! ```text
//!                 free z_F                    damped z_D                    elastic z_E
//! receptance    g2 (∞ unless g0 = g1 = 0)    (g1 − Ĉ_DE y_E)/c (∞ unless g0 = 0)   y_E
//! mobility      g1 (∞ unless g0 = 0)         g0/c                          0
//! accelerance   g0                           0                             0
//! ```
//!
//! X_j = Σ ψ_j z over all modes. An output that sees an infinite term is +∞
//! (the convention of `response::no_nan`). A coefficient at rounding level
//! ([`crate::rules::rounding_floor`] of its vector) is zero; for a base
//! input g0 of every rigid-body mode and g1 of a free one are zero by
//! theory (a rigid motion stretches no spring or damper to the base), as
//! in the modal path.

use crate::linalg::Complex64 as c64;
use crate::linalg::{dot, Matrix};
use crate::modal::ModalAnalysis;
use crate::rules::rounding_floor;

/// One mode of the expansion (a rotated rigid-body mode or an elastic one).
struct Term {
    shape: Vec<f64>,
    /// Modal forces of the powers Ω⁰, iΩ, −Ω².
    g: [c64; 3],
}

/// The 0 Hz values of every kind and output.
#[derive(Debug, Clone)]
pub(super) struct ZeroLimit {
    /// Per kind (receptance, mobility, accelerance), per output.
    values: [Vec<c64>; 3],
}

impl ZeroLimit {
    /// The limits for the excitation F(Ω) = f0 + iΩ·f1 − Ω²·f2; `None` when
    /// the system has no rigid-body mode (K is then regular at 0 Hz).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn new(
        modal: &ModalAnalysis,
        c: &Matrix,
        eta: f64,
        f: (&[c64], &[f64], &[f64]),
        base: bool,
        outputs: &[usize],
    ) -> Option<Self> {
        let n = c.dim();
        let (rigid, elastic): (Vec<_>, Vec<_>) =
            modal.modes.iter().partition(|m| m.eigenvalue == 0.0);
        if rigid.is_empty() {
            return None;
        }
        let r = rigid.len();
        let cphi = |phi: &[f64]| c.mul_vec(phi);
        // Ĉ_RR and its eigen-decomposition (r is small).
        let crr = faer::Mat::<f64>::from_fn(r, r, |i, j| {
            dot(
                &rigid[i].shape_mass_normalized,
                &cphi(&rigid[j].shape_mass_normalized),
            )
        });
        let Ok((vals, vecs)) = crate::linalg::symmetric_eigen(&crr) else {
            return None;
        };
        let top = vals.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let floor = rounding_floor(n, top.max(c.norm_fro()));
        let (f0, f1, f2) = f;
        let re: Vec<f64> = f0.iter().map(|z| z.re).collect();
        let im: Vec<f64> = f0.iter().map(|z| z.im).collect();
        let project = |shape: &[f64]| -> [c64; 3] {
            [
                c64::new(dot(&re, shape), dot(&im, shape)),
                c64::new(dot(f1, shape), 0.0),
                c64::new(dot(f2, shape), 0.0),
            ]
        };
        let f0max = f0.iter().fold(0.0f64, |m, z| m.max(z.norm()));
        let f1max = f1.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // The rotated rigid-body modes ψ_i = Φ_R v_i with their cᵢ.
        let mut free = Vec::new();
        let mut damped = Vec::new();
        for i in 0..r {
            let shape: Vec<f64> = (0..n)
                .map(|k| {
                    (0..r)
                        .map(|l| rigid[l].shape_mass_normalized[k] * vecs[(l, i)])
                        .sum()
                })
                .collect();
            let mut g = project(&shape);
            let scale = shape.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let small = |z: c64, vmax: f64| z.norm() <= rounding_floor(n, scale * vmax);
            if base || small(g[0], f0max) {
                g[0] = c64::new(0.0, 0.0);
            }
            let is_free = vals[i] <= floor;
            if is_free && (base || small(g[1], f1max)) {
                g[1] = c64::new(0.0, 0.0);
            }
            let term = Term { shape, g };
            if is_free {
                free.push(term);
            } else {
                damped.push((term, vals[i]));
            }
        }
        // Elastic y_E at 0 Hz for receptance: (g_E0 − Ĉ_ED(g_D0/c))/(λ(1 + iη)).
        let elastic: Vec<(Term, c64)> = elastic
            .iter()
            .map(|m| {
                let shape = m.shape_mass_normalized.clone();
                let g = project(&shape);
                let ce = cphi(&shape);
                let mut rhs = g[0];
                for (d, cd) in &damped {
                    rhs -= d.g[0] * (dot(&ce, &d.shape) / cd);
                }
                let y = rhs / c64::new(m.eigenvalue, m.eigenvalue * eta);
                (Term { shape, g }, y)
            })
            .collect();
        let infinite = c64::new(f64::INFINITY, 0.0);
        let zero = c64::new(0.0, 0.0);
        let is_zero = |z: c64| z.re == 0.0 && z.im == 0.0;
        let mut values: [Vec<c64>; 3] = Default::default();
        for (p, kind_values) in values.iter_mut().enumerate() {
            // (shape, z) of every term at this kind.
            let mut terms: Vec<(&[f64], c64)> = Vec::new();
            for t in &free {
                let z = match p {
                    0 if is_zero(t.g[0]) && is_zero(t.g[1]) => t.g[2],
                    1 if is_zero(t.g[0]) => t.g[1],
                    2 => t.g[0],
                    _ => infinite,
                };
                terms.push((&t.shape, z));
            }
            for (t, cd) in &damped {
                let z = match p {
                    0 if is_zero(t.g[0]) => {
                        let coupling: c64 = elastic
                            .iter()
                            .map(|(e, y)| *y * dot(&cphi(&t.shape), &e.shape))
                            .sum();
                        (t.g[1] - coupling) / cd
                    }
                    0 => infinite,
                    1 => t.g[0] / cd,
                    _ => zero,
                };
                terms.push((&t.shape, z));
            }
            for (e, y) in &elastic {
                terms.push((&e.shape, if p == 0 { *y } else { zero }));
            }
            for &j in outputs {
                let top = terms.iter().fold(0.0f64, |m, t| m.max(t.0[j].abs()));
                let seen = |s: &[f64]| s[j].abs() > rounding_floor(n, top);
                let mut sum = zero;
                for (shape, z) in &terms {
                    if z.re.is_infinite() {
                        if seen(shape) {
                            sum = infinite;
                            break;
                        }
                    } else {
                        sum += *z * shape[j];
                    }
                }
                kind_values.push(sum);
            }
        }
        Some(Self { values })
    }

    /// The 0 Hz value of every output for the kind with factor (iΩ)^p
    /// (p = 0 receptance, 1 mobility, 2 accelerance) into `out`.
    pub(super) fn eval(&self, p: usize, out: &mut [c64]) {
        out.copy_from_slice(&self.values[p.min(2)]);
    }
}
