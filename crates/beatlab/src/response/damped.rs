//! The exact free response of a damped system M q̈ + C q̇ + K q = 0.
//!
//! **Classical damping** (modes φᵣ with φᵀMφ = 1 diagonalise C): each modal
//! coordinate obeys η̈ + 2aη̇ + ω²η = 0 with a = cᵣ/2, cᵣ = φᵣᵀCφᵣ, and
//!
//! ```text
//! η(t) = e^{−at}·[η₀·C(t) + (η̇₀ + aη₀)·S(t)],   d² = a² − ω²
//! C = cosh(dt), S = sinh(dt)/d  (d² > 0);  C = cos(ω_d t), S = sin(ω_d t)/ω_d  (d² < 0);
//! C = 1, S = t  (critical)
//! η̇(t) = −a·η + e^{−at}·[η₀·d²·S + (η̇₀ + aη₀)·C]
//! ```
//!
//! one formula for under-, critically and over-damped modes and rigid-body
//! modes (ω = 0), with the exponentials combined (e^{−at}cosh(dt) =
//! ½(e^{(d−a)t} + e^{−(d+a)t}), e^{−at}sinh(dt)/d = −e^{(d−a)t}·expm1(−2dt)/(2d))
//! so that no factor overflows and S stays accurate as d → 0.
//!
//! **Non-classical damping**: the state y = (q, q̇), ẏ = Ay with
//! A = [[0, I], [−M⁻¹K, −M⁻¹C]], is expanded in the eigenvectors of A
//! (complex modal superposition): y(t) = Re Σₖ cₖ e^{λₖt} vₖ, V c = y₀.
//! The expansion is refused (`NumericError::SelfCheckFailed`) when V is so
//! ill-conditioned (a nearly defective A, close to critical damping) that
//! V c reproduces y₀ or A V reproduces V Λ worse than 1e-10; rk45 then
//! integrates it.

use super::{TimeGrid, Trajectory};
use crate::damping::{Damping, DampingClass};
use crate::error::{ModelError, NumericError, Result};
use crate::linalg::Complex64 as c64;
use crate::linalg::Matrix;
use crate::modal::ModalAnalysis;
use crate::model::System;

/// Accuracy below which the eigenvector expansion is accepted.
const EXPANSION_LIMIT: f64 = 1e-10;

#[derive(Debug, Clone)]
enum Form {
    /// Per mode: φ (mass-normalised), a, d², η₀, η̇₀, ω².
    Classical(Vec<(Vec<f64>, f64, f64, f64, f64, f64)>),
    /// Per eigenvalue λₖ: cₖ·vₖ (2n components).
    StateSpace(Vec<(c64, Vec<c64>)>),
}

/// The exact free response of a damped system.
#[derive(Debug, Clone)]
pub struct DampedFreeResponse {
    n: usize,
    form: Form,
}

impl DampedFreeResponse {
    /// From x₀ (m), v₀ (m/s).
    ///
    /// # Errors
    /// Wrong lengths or non-finite values ([`ModelError`]); a loss factor
    /// (frequency domain only); an ill-conditioned eigenvector expansion.
    pub fn new(
        system: &System,
        modal: &ModalAnalysis,
        damping: &Damping,
        x0: &[f64],
        v0: &[f64],
    ) -> Result<Self> {
        let n = system.dof();
        super::modal::FreeResponse::new(system, modal, x0, v0)?;
        if damping.loss_factor > 0.0 {
            return Err(loss_factor_refused(damping.loss_factor));
        }
        let zero = Matrix::zeros(n);
        let c = damping.matrix.as_ref().unwrap_or(&zero);
        let m = &system.mass_matrix;
        let form = if damping.class == DampingClass::NonClassical {
            Form::StateSpace(expansion(system, c, x0, v0)?)
        } else {
            let (mx, mv) = (m.mul_vec(x0), m.mul_vec(v0));
            Form::Classical(
                modal
                    .modes
                    .iter()
                    .map(|mode| {
                        let phi = mode.shape_mass_normalized.clone();
                        let cr = crate::linalg::dot(&phi, &c.mul_vec(&phi));
                        let a = cr / 2.0;
                        let w2 = mode.eigenvalue;
                        let (e0, ed0) =
                            (crate::linalg::dot(&phi, &mx), crate::linalg::dot(&phi, &mv));
                        (phi, a, a * a - w2, e0, ed0, w2)
                    })
                    .collect(),
            )
        };
        Ok(Self { n, form })
    }

    /// (x, v, a) at time t into the three slices.
    pub fn state(&self, t: f64, x: &mut [f64], v: &mut [f64], acc: &mut [f64]) {
        x.fill(0.0);
        v.fill(0.0);
        acc.fill(0.0);
        match &self.form {
            Form::Classical(modes) => {
                for (phi, a, d2, e0, ed0, w2) in modes {
                    let (ct, st) = c_s(*a, *d2, t);
                    let b = ed0 + a * e0;
                    let eta = e0 * ct + b * st;
                    let etad = -a * eta + e0 * d2 * st + b * ct;
                    let etadd = -2.0 * a * etad - w2 * eta;
                    for j in 0..self.n {
                        x[j] += phi[j] * eta;
                        v[j] += phi[j] * etad;
                        acc[j] += phi[j] * etadd;
                    }
                }
            }
            Form::StateSpace(terms) => {
                for (lambda, cv) in terms {
                    let e = (*lambda * t).exp();
                    for j in 0..self.n {
                        let q = cv[j] * e;
                        let qd = cv[self.n + j] * e;
                        x[j] += q.re;
                        v[j] += qd.re;
                        acc[j] += (qd * *lambda).re;
                    }
                }
            }
        }
    }

    /// The response on `grid`.
    pub fn sample(&self, grid: TimeGrid) -> Trajectory {
        let n = self.n;
        let mut tr = Trajectory::zeros(grid, n);
        let (mut x, mut v, mut a) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        for k in 0..grid.samples {
            self.state(grid.time(k), &mut x, &mut v, &mut a);
            tr.set(k, &x, &v, &a);
        }
        tr
    }
}

/// The refusal of a loss factor η in a time response.
pub(crate) fn loss_factor_refused(eta: f64) -> crate::Error {
    ModelError::OutOfRange {
        field: "loss_factor".into(),
        value: crate::error::fmt_value(eta),
        allowed: "hysteretic damping K(1 + iη) is defined for harmonic motion only (it is not causal in time); use frf, or viscous damping for time responses".into(),
    }
    .into()
}

/// e^{−at}·C(t) and e^{−at}·S(t) (module documentation).
fn c_s(a: f64, d2: f64, t: f64) -> (f64, f64) {
    if d2 > 0.0 {
        let d = d2.sqrt();
        let slow = ((d - a) * t).exp();
        let fast = (-(d + a) * t).exp();
        // e^{−at}sinh(dt)/d = e^{(d−a)t}(1 − e^{−2dt})/(2d): no factor
        // overflows at large t, and it stays accurate as d → 0.
        (
            0.5 * (slow + fast),
            slow * -(-2.0 * d * t).exp_m1() / (2.0 * d),
        )
    } else if d2 < 0.0 {
        let wd = (-d2).sqrt();
        let e = (-a * t).exp();
        (e * (wd * t).cos(), e * (wd * t).sin() / wd)
    } else {
        let e = (-a * t).exp();
        (e, e * t)
    }
}

/// The terms cₖvₖ of y₀ = V c for A = [[0, I], [−M⁻¹K, −M⁻¹C]].
fn expansion(system: &System, c: &Matrix, x0: &[f64], v0: &[f64]) -> Result<Vec<(c64, Vec<c64>)>> {
    let n = system.dof();
    let chol = crate::linalg::Cholesky::new(&system.mass_matrix).ok_or(
        NumericError::MassNotPositiveDefinite {
            min_eigenvalue: f64::NAN,
        },
    )?;
    let (mk, mc) = (
        chol.solve_matrix(&system.stiffness_matrix),
        chol.solve_matrix(c),
    );
    let big = 2 * n;
    let a = faer::Mat::<f64>::from_fn(big, big, |i, j| match (i < n, j < n) {
        (true, false) => f64::from(u8::from(j - n == i)),
        (true, true) => 0.0,
        (false, true) => -mk[(i - n, j)],
        (false, false) => -mc[(i - n, j - n)],
    });
    let eig = faer::linalg::solvers::Eigen::new_from_real(a.as_ref()).map_err(|e| {
        NumericError::Eigensolver {
            what: "the state-space matrix of the free response",
            source: e.into(),
        }
    })?;
    let (u, s) = (eig.U(), eig.S());
    let y0: Vec<f64> = x0.iter().chain(v0).copied().collect();
    let rhs = faer::Mat::<c64>::from_fn(big, 1, |i, _| c64::new(y0[i], 0.0));
    let coef = {
        use faer::linalg::solvers::Solve;
        u.partial_piv_lu().solve(&rhs)
    };
    // Self-checks: V c = y₀ and A V = V Λ, relative.
    let y0n = y0
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt()
        .max(f64::MIN_POSITIVE);
    let mut recon = 0.0f64;
    for i in 0..big {
        let mut s_i = c64::new(0.0, 0.0);
        for k in 0..big {
            s_i += u[(i, k)] * coef[(k, 0)];
        }
        recon = recon.max((s_i - c64::new(y0[i], 0.0)).norm() / y0n);
    }
    let anorm = a.norm_l2().max(f64::MIN_POSITIVE);
    let mut eres = 0.0f64;
    for k in 0..big {
        let vn = (0..big).map(|i| u[(i, k)].norm_sqr()).sum::<f64>().sqrt();
        for i in 0..big {
            let mut av = c64::new(0.0, 0.0);
            for j in 0..big {
                av += u[(j, k)] * a[(i, j)];
            }
            eres = eres.max((av - u[(i, k)] * s[k]).norm() / (anorm * vn));
        }
    }
    let worst = recon.max(eres);
    if !(worst <= EXPANSION_LIMIT) {
        return Err(NumericError::SelfCheckFailed {
            check: "complex modal expansion of the free response (nearly defective state matrix): use --method rk45",
            value: worst,
            tolerance: EXPANSION_LIMIT,
        }
        .into());
    }
    Ok((0..big)
        .map(|k| {
            let ck = coef[(k, 0)];
            (s[k], (0..big).map(|i| u[(i, k)] * ck).collect())
        })
        .collect())
}
