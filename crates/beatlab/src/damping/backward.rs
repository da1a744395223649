//! The self-check of the damped modes: the backward error of each eigenpair
//! of the quadratic eigenproblem Q(λ)x = (λ²M + λC + K_η)x = 0, K_η = (1 + iη)K
//! (Tisseur 2000, Theorem 1):
//!
//! ```text
//! η(λ, x) = ‖Q(λ)x‖₂ / ((|λ|²‖M‖_F + |λ|‖C‖_F + ‖K_η‖_F)·‖x‖₂),   ‖K_η‖_F = √(1 + η²)‖K‖_F
//! ```
//!
//! η is the smallest ε' such that (λ, x) is an exact eigenpair of
//! (M + ΔM, C + ΔC, K_η + ΔK) with ‖ΔM‖₂ ≤ ε'‖M‖_F, ‖ΔC‖₂ ≤ ε'‖C‖_F,
//! ‖ΔK‖₂ ≤ ε'‖K_η‖_F. It is dimensionless and invariant under any scaling of
//! M, C, K (units), of λ (time) and of x.
//!
//! **Tolerance** ([`crate::rules::damped_backward_error_tolerance`]):
//! 64·2n·ε for the non-classical modes, whatever κ(M). Justification: QZ on
//! the scaled pencil of [`super::quadratic`] (order 2n, ‖A‖, ‖B‖ ≤ 2) is
//! backward stable with a backward error of a modest multiple of 2n·ε
//! relative to the pencil; scaling makes the map to Q's backward error a
//! factor of order one (≤ 4 for the block chosen; Higham, Mackey, Tisseur &
//! Garvey 2008, with tropical scaling for τ > 1), and evaluating ‖Q(λ)x‖
//! itself costs about (n + 2)·ε relative. 64 covers those constants with a
//! margin of ~40 over the largest value measured (max η/(2n) = 1.5·ε,
//! max η = 8.1·ε, over 10⁴ random 2–10 DOF models with masses 0.1–100 kg,
//! stiffnesses 10²–10⁷ N/m, damping ratios 10⁻⁴–10, a tenth with a loss
//! factor: tests/damped_backward_error.rs; 5.4·ε on issue 24's 3-mass chain,
//! where the unscaled state space gave 5.3e-12 = 2.4·10⁴·ε), while a
//! relative error of 10⁻⁸ in the largest eigenvalue lifts η to ≥ 18 times
//! the tolerance. (A perturbation that η does not see — a small eigenvalue
//! of a graded model, a shape component whose column of Q(λ) nearly
//! vanishes — leaves an exact eigenpair of a problem within tolerance of
//! the model's: refusing it would refuse a backward-stable result.) Classical modes are the undamped modes with scalar
//! quadratics: they inherit the undamped check's tolerance (256·2n·ε·κ(M),
//! [`crate::rules::classical_damping_tolerance`]).

use super::DampedMode;
use crate::linalg::Complex64 as c64;
use crate::linalg::Matrix;
use crate::modal::ModalAnalysis;

/// η(λ, x) of the module documentation (∞ for x = 0). M, C and K are real,
/// so Q(λ)x = λ²(Mx) + λ(Cx) + (1 + iη)(Kx) from six real matrix–vector
/// products (of Re x and Im x).
pub fn backward_error(m: &Matrix, c: &Matrix, k: &Matrix, eta: f64, lambda: c64, x: &[c64]) -> f64 {
    let re: Vec<f64> = x.iter().map(|v| v.re).collect();
    let im: Vec<f64> = x.iter().map(|v| v.im).collect();
    let product = |a: &Matrix| -> Vec<c64> {
        let (p, q) = (a.mul_vec(&re), a.mul_vec(&im));
        p.into_iter().zip(q).map(|(p, q)| c64::new(p, q)).collect()
    };
    let (mx, cx, kx) = (product(m), product(c), product(k));
    let (l2, kf) = (lambda * lambda, c64::new(1.0, eta));
    let r = (0..x.len())
        .map(|i| (l2 * mx[i] + lambda * cx[i] + kf * kx[i]).norm_sqr())
        .sum::<f64>()
        .sqrt();
    let xn = x.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
    let scale = (lambda.norm_sqr() * m.norm_fro()
        + lambda.norm() * c.norm_fro()
        + eta.hypot(1.0) * k.norm_fro())
        * xn;
    if scale > 0.0 {
        r / scale
    } else if r == 0.0 && xn > 0.0 {
        0.0
    } else {
        f64::INFINITY
    }
}

/// The largest η over `modes` (their stored λ and shapes: the complex
/// shape, or the undamped mode's real one; both poles of an overdamped
/// classical mode).
pub(crate) fn max_backward_error(
    (m, c, k): (&Matrix, &Matrix, &Matrix),
    eta: f64,
    modal: &ModalAnalysis,
    modes: &[DampedMode],
) -> f64 {
    let mut worst = 0.0f64;
    for mode in modes {
        let shape: Vec<c64> = match (&mode.shape_complex, mode.undamped_mode) {
            (Some(s), _) => s.iter().map(|v| c64::new(v[0], v[1])).collect(),
            (None, Some(u)) => match modal.modes.get(u - 1) {
                Some(um) => um.shape_unit.iter().map(|&v| c64::new(v, 0.0)).collect(),
                None => return f64::INFINITY,
            },
            (None, None) => continue,
        };
        let poles = match mode.real_poles {
            Some([a, b]) => vec![c64::new(a, 0.0), c64::new(b, 0.0)],
            None => vec![c64::new(
                mode.eigenvalue_complex[0],
                mode.eigenvalue_complex[1],
            )],
        };
        for lambda in poles {
            let e = backward_error(m, c, k, eta, lambda, &shape);
            // NaN is the worst.
            worst = if e.is_nan() { f64::NAN } else { worst.max(e) };
            if worst.is_nan() {
                return worst;
            }
        }
    }
    worst
}
