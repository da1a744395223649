//! The non-classical damped modes: the quadratic eigenproblem
//! Q(λ)x = (λ²M + λC + K_η)x = 0, K_η = (1 + iη)K, solved through a scaled
//! companion linearisation by the QZ algorithm (faer's generalised
//! eigensolver, real QZ when η = 0).
//!
//! ```text
//! λ = γμ,   Q̃(μ) = δ·Q(γμ) = μ²(γ²δM) + μ(γδC) + δK_η
//! A z = μ B z,   A = [[0, I], [−δK_η, −γδC]],   B = [[I, 0], [0, γ²δM]],   z = [x; μx]
//! τ = ‖C‖/√(‖M‖‖K_η‖)                                  (Frobenius norms)
//! τ ≤ 1:  γ = √(‖K_η‖/‖M‖),  δ = 2/(‖K_η‖ + γ‖C‖)       (Fan, Lin & Van Dooren 2004)
//! τ > 1:  γ₊ = ‖C‖/‖M‖ and γ₋ = ‖K_η‖/‖C‖,  δ = 1/(γ‖C‖) (tropical scaling)
//! ```
//!
//! Unscaled, A = [[0, I], [−M⁻¹K, −M⁻¹C]] mixes blocks of size 1 and
//! ‖K‖/‖M‖ (10⁴ for 10 kN/m on 1 kg): a backward-stable solve of A is then
//! *not* backward stable for Q — its quadratic backward error grows with
//! that ratio (5e-12 = 2.4e4·ε on a 3-mass chain). After Fan–Lin–Van Dooren
//! scaling the coefficients of Q̃ have norms ≤ 2 and, for τ ≲ 1, the
//! backward error of an eigenpair of (A, B) maps to one of Q within a small
//! constant (Higham, Mackey, Tisseur & Garvey 2008). For heavy damping
//! (τ > 1) the eigenvalues split into a large group of size ~γ₊ and a small
//! one of size ~γ₋, and one scaling serves only one of them (Gaubert &
//! Sharify 2009; Hammarling, Munro & Tisseur 2013, `quadeig`): both are
//! solved, each eigenvalue of the γ₊ solve is paired with the nearest
//! unpaired one of the γ₋ solve, and the member of the pair with the smaller
//! backward error is kept. The eigenvector x is whichever block of z gives the
//! smaller backward error (Higham, Li & Tisseur 2007). No Cholesky factor of
//! M is formed, so κ(M) does not enter. The backward error itself and its
//! tolerance are [`super::backward`].

use super::backward::backward_error;
use crate::error::{NumericError, Result};
use crate::linalg::Complex64 as c64;
use crate::linalg::Matrix;

/// One eigenpair of Q: λ (rad/s), x, and its backward error η(λ, x).
#[derive(Debug, Clone)]
pub(crate) struct Eigenpair {
    pub lambda: c64,
    pub x: Vec<c64>,
    pub backward_error: f64,
}

/// All 2n eigenpairs of λ²M + λC + (1 + iη)K (module documentation).
///
/// # Errors
/// [`NumericError::Eigensolver`] if QZ does not converge.
pub(crate) fn eigenpairs(m: &Matrix, c: &Matrix, k: &Matrix, eta: f64) -> Result<Vec<Eigenpair>> {
    let (nm, nc) = (m.norm_fro(), c.norm_fro());
    let nk = k.norm_fro() * eta.hypot(1.0);
    let tau = if nm > 0.0 && nk > 0.0 {
        nc / (nm * nk).sqrt()
    } else {
        0.0
    };
    if !(tau > 1.0) || nk == 0.0 {
        let gamma = if nk > 0.0 { (nk / nm).sqrt() } else { 1.0 };
        let delta = 2.0 / (nk + gamma * nc).max(f64::MIN_POSITIVE);
        return scaled(m, c, k, eta, gamma, delta);
    }
    let (plus, minus) = (nc / nm, nk / nc);
    let large = scaled(m, c, k, eta, plus, 1.0 / (plus * nc))?;
    let small = scaled(m, c, k, eta, minus, 1.0 / (minus * nc))?;
    Ok(pair_up(large, small))
}

/// Pairs every eigenvalue of `a` with the nearest unpaired one of `b`
/// (closest pairs first) and keeps the member with the smaller backward error.
fn pair_up(a: Vec<Eigenpair>, b: Vec<Eigenpair>) -> Vec<Eigenpair> {
    let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(a.len() * b.len());
    for (i, p) in a.iter().enumerate() {
        for (j, q) in b.iter().enumerate() {
            pairs.push(((p.lambda - q.lambda).norm(), i, j));
        }
    }
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
    let (mut used_a, mut used_b) = (vec![false; a.len()], vec![false; b.len()]);
    let mut out = Vec::with_capacity(a.len());
    for (_, i, j) in pairs {
        if used_a[i] || used_b[j] {
            continue;
        }
        used_a[i] = true;
        used_b[j] = true;
        out.push(if a[i].backward_error <= b[j].backward_error {
            a[i].clone()
        } else {
            b[j].clone()
        });
    }
    out
}

/// The eigenpairs of the pencil (A, B) of the module documentation for one
/// scaling (γ, δ), mapped back (λ = γμ) with their backward errors.
fn scaled(
    m: &Matrix,
    c: &Matrix,
    k: &Matrix,
    eta: f64,
    gamma: f64,
    delta: f64,
) -> Result<Vec<Eigenpair>> {
    let n = m.dim();
    let big = 2 * n;
    let a_re = |i: usize, j: usize| -> f64 {
        match (i < n, j < n) {
            (true, true) => 0.0,
            (true, false) => f64::from(u8::from(j - n == i)),
            (false, true) => -delta * k[(i - n, j)],
            (false, false) => -gamma * delta * c[(i - n, j - n)],
        }
    };
    let b_re = |i: usize, j: usize| -> f64 {
        match (i < n, j < n) {
            (true, true) => f64::from(u8::from(i == j)),
            (false, false) => gamma * gamma * delta * m[(i - n, j - n)],
            _ => 0.0,
        }
    };
    let failed = |e: faer::linalg::gevd::GevdError| NumericError::Eigensolver {
        what: "the scaled linearisation of the damped quadratic eigenproblem",
        source: e.into(),
    };
    let eig = if eta == 0.0 {
        let a = faer::Mat::<f64>::from_fn(big, big, a_re);
        let b = faer::Mat::<f64>::from_fn(big, big, b_re);
        faer::linalg::solvers::GeneralizedEigen::new_from_real(a.as_ref(), b.as_ref())
            .map_err(failed)?
    } else {
        let a = faer::Mat::<c64>::from_fn(big, big, |i, j| {
            let v = a_re(i, j);
            if i >= n && j < n {
                c64::new(v, v * eta)
            } else {
                c64::new(v, 0.0)
            }
        });
        let b = faer::Mat::<c64>::from_fn(big, big, |i, j| c64::new(b_re(i, j), 0.0));
        faer::linalg::solvers::GeneralizedEigen::new(a.as_ref(), b.as_ref()).map_err(failed)?
    };
    let (u, sa, sb) = (eig.U(), eig.S_a(), eig.S_b());
    let mut out = Vec::with_capacity(big);
    for col in 0..big {
        let mu = sa[col] / sb[col];
        let mut lambda = mu * gamma;
        if eta == 0.0 && sa[col].im == 0.0 {
            lambda.im = 0.0;
        }
        let top: Vec<c64> = (0..n).map(|i| u[(i, col)]).collect();
        let bottom: Vec<c64> = (n..big).map(|i| u[(i, col)]).collect();
        let (et, eb) = (
            backward_error(m, c, k, eta, lambda, &top),
            backward_error(m, c, k, eta, lambda, &bottom),
        );
        let (x, backward_error) = if eb < et { (bottom, eb) } else { (top, et) };
        out.push(Eigenpair {
            lambda,
            x,
            backward_error,
        });
    }
    Ok(out)
}
