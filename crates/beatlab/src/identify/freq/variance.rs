//! The first-order variance of the refined poles (the output-error optimum
//! of [`super::refine`]) and, by the delta method, of each mode's
//! frequency and damping ratio.
//!
//! ```text
//! b_o = H_o/‖H_o‖ (2N_f real rows),  r_o = b_o − A x̂_o,  θ = (Re λ_r, Im λ_r)_r
//! J_o = (I − P) ∂(A x_o)/∂θ            (Kaufman's projected Jacobian, 2N_f × 2N_p)
//! ν_o = 2N_f − (2N_p + 2) − 2N_p/N_o   (rows − linear − nonlinear share)
//! s_o² = ‖r_o‖²/ν_o
//! H = Σ_o J_oᵀJ_o,   C_θ = H⁻¹ (Σ_o s_o² J_oᵀJ_o) H⁻¹
//!   = s²(JᵀJ)⁻¹ when every s_o = s (s² = ‖r‖²/(rows − nonlinear − linear))
//! f = |λ|/2π:      ∇f = (Re λ, Im λ)/(2π|λ|)
//! ζ = −Re λ/|λ|:   ∇ζ = (−(Im λ)², Re λ·Im λ)/|λ|³
//! σ_f² = ∇fᵀ C_r ∇f,  σ_ζ² = ∇ζᵀ C_r ∇ζ   (C_r: pole r's 2 × 2 block)
//! ```
//!
//! Assumed: the model is right (every mode of the band selected, the
//! residual terms absorb the rest) and the noise is white, zero-mean,
//! independent between lines and between Re and Im, with one variance per
//! output (the same on every line of an output; outputs may differ: each
//! output's s_o² is estimated from its own residual, the sandwich form
//! then holds although the equal weighting of the outputs is not the
//! maximum-likelihood one for unequal noise). J_oᵀJ_o is the θ block of the
//! Fisher information with the residues eliminated (the Schur complement of
//! the joint (θ, x) problem: Kaufman's J is exact to first order here). The
//! estimate is first order: valid at high signal-to-noise ratio, where the
//! pole's error is small against the half-power bandwidth and the
//! cost is quadratic over ±σ; it holds at the optimum (the refinement
//! stops when a step lowers the cost by less than 1e-9 of it, or after
//! its 20 steps). A systematic error (a missing mode, a wrong kind) is not
//! in σ, nor is noise whose variance follows |H| line by line (the golden
//! fixture's: frequency errors ~3.7 σ there).

use super::refine::Linearised;
use crate::identify::{Uncertainty, UncertaintySource};
use crate::linalg::Complex64;
use faer::linalg::solvers::Solve;
use faer::{Mat, Side};

/// σ_f and σ_ζ of each of the refined `poles`, in their order, from the
/// linearisation `at` them on `lines` lines; `None` when the information
/// matrix is singular, there are no degrees of freedom left, or a σ is not
/// finite and positive.
pub(crate) fn pole_uncertainties(
    at: &Linearised,
    lines: usize,
    poles: &[Complex64],
) -> Option<Vec<Uncertainty>> {
    let np = poles.len();
    let outputs = at.grams.len();
    let dof = (2 * lines) as f64 - (2 * np + 2) as f64 - (2 * np) as f64 / outputs as f64;
    if np == 0 || outputs == 0 || !(dof > 0.0) {
        return None;
    }
    let n = 2 * np;
    let mut info = Mat::<f64>::zeros(n, n);
    let mut meat = Mat::<f64>::zeros(n, n);
    for (g, r2) in at.grams.iter().zip(&at.residual_sq) {
        info += g;
        meat += g * faer::Scale(r2 / dof);
    }
    // Scaled to unit diagonal before the Cholesky factorisation: θ's
    // columns span the band's decades (rad/s).
    let d: Vec<f64> = (0..n).map(|i| 1.0 / info[(i, i)].sqrt()).collect();
    if d.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let scaled = Mat::from_fn(n, n, |i, k| info[(i, k)] * d[i] * d[k]);
    let meat = Mat::from_fn(n, n, |i, k| meat[(i, k)] * d[i] * d[k]);
    let llt = scaled.llt(Side::Lower).ok()?;
    // C' = H'⁻¹ M' H'⁻¹ = H'⁻¹ (H'⁻¹ M')ᵀ (H', M' symmetric).
    let x = llt.solve(&meat);
    let c = llt.solve(x.transpose());
    poles
        .iter()
        .enumerate()
        .map(|(p, l)| {
            let (i, k) = (2 * p, 2 * p + 1);
            let cov = [
                [c[(i, i)] * d[i] * d[i], c[(i, k)] * d[i] * d[k]],
                [c[(k, i)] * d[k] * d[i], c[(k, k)] * d[k] * d[k]],
            ];
            let m = l.norm();
            let grad_f = [
                l.re / (std::f64::consts::TAU * m),
                l.im / (std::f64::consts::TAU * m),
            ];
            let grad_z = [-l.im * l.im / m.powi(3), l.re * l.im / m.powi(3)];
            let quad = |g: [f64; 2]| {
                g[0] * g[0] * cov[0][0]
                    + g[0] * g[1] * (cov[0][1] + cov[1][0])
                    + g[1] * g[1] * cov[1][1]
            };
            let (vf, vz) = (quad(grad_f), quad(grad_z));
            (vf > 0.0 && vz > 0.0 && vf.is_finite() && vz.is_finite()).then(|| Uncertainty {
                frequency_hz: vf.sqrt(),
                damping_ratio: vz.sqrt(),
                source: UncertaintySource::Variance,
            })
        })
        .collect()
}
