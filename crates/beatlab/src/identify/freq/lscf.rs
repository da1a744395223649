//! The least-squares complex frequency method (LSCF, PolyMAX's
//! z-domain common-denominator form for one input): the poles of each
//! polynomial order from the reduced normal equations.
//!
//! ```text
//! Ω_k = exp(−iω_kΔt),  Δt = 1/(2 f_max)            (f_max: the band's last line)
//! G_o(k) = w_o H_o(ω_k),  w_o = 1/rms_k |H_o(ω_k)|   (each output weighs the same)
//! G_o(k) ≈ B_o(Ω_k)/A(Ω_k),  A(Ω) = Σ_{j≤n} α_j Ω^j,  B_o(Ω) = Σ_{j≤n} β_oj Ω^j,  α, β real
//! ε_o(k) = B_o(Ω_k) − G_o(k) A(Ω_k)                  (linear in α, β)
//! R(j,l)   = Re Σ_k Ω̄_k^j Ω_k^l          = Re r_{l−j},   r_d = Σ_k Ω_k^d
//! S_o(j,l) = −Re Σ_k Ω̄_k^j G_o(k) Ω_k^l  = −Re s_{o,l−j}, s_{o,d} = Σ_k G_o(k) Ω_k^d
//! T_o(j,l) = Re Σ_k |G_o(k)|² Ω̄_k^j Ω_k^l = Re t_{o,l−j}, t_{o,d} = Σ_k |G_o(k)|² Ω_k^d
//! ∂J/∂β_o = 0:  β_o = −R⁻¹ S_o α
//! M = Σ_o (T_o − S_oᵀ R⁻¹ S_o),   M α = 0 with α_n = 1:
//!     M[..n, ..n] α[..n] = −M[..n, n]
//! A(Ω_r) = 0 (the companion matrix's eigenvalues),  λ_r = −ln(Ω_r)/Δt
//! ```
//!
//! The sums are Toeplitz (they depend on l − j only), so the 2n + 1 sums
//! of the largest order give every smaller order's matrices as leading
//! blocks: forming them costs N_f·(2n + 1) per output, each order's solve
//! (n + 1)³ per output. The coefficients are real (the data's positive
//! frequencies only, the real part of each normal matrix: the fit of H(ω)
//! and of H(−ω) = H̄(ω) together). α_n = 1 is PolyMAX's constraint: a
//! physical pole is stable (|Ω_r| > 1 ⇔ Re λ < 0), noise poles scatter,
//! which makes the diagram clear. The poles come in conjugate pairs (real
//! coefficients); the pole of each pair with Im λ > 0 is kept (arg Ω_r in
//! (−π, 0)), real roots are dropped.
//!
//! The shape of pole r at this order is the vector of numerators
//! B_o(Ω_r)/w_o: the residue of H_o at Ω_r is B_o(Ω_r)/A′(Ω_r), and
//! A′(Ω_r) is common to all outputs.
//!
//! Scale: multiplying output o by c changes w_o by 1/c and nothing else,
//! so the poles do not depend on the unit of the data (rounding aside).

use crate::linalg::Complex64;
use faer::linalg::solvers::{Solve, SolveLstsq};
use faer::{Mat, Side};

/// The normal-equation sums of one band of measured lines, up to `max_order`.
pub(crate) struct Lscf {
    dt_s: f64,
    /// Re r_d, d = 0..=n_max.
    r: Vec<f64>,
    /// Per output: s_{o,d}, d = −n_max..=n_max (index d + n_max), real part.
    s: Vec<Vec<f64>>,
    /// Per output: Re t_{o,d}, d = 0..=n_max.
    t: Vec<Vec<f64>>,
    /// 1/w_o: the factor that takes a numerator back to the data's units.
    unweight: Vec<f64>,
}

/// The poles (Im λ > 0) of one order, with their shapes.
pub(crate) struct OrderFit {
    /// λ, rad/s, with the shape (one component per output, unnormalised).
    pub poles: Vec<(Complex64, Vec<Complex64>)>,
}

impl Lscf {
    /// The sums of the lines `omega_rad_s` (ascending, > 0) and the values
    /// `h[k * outputs + o]`, for orders up to `max_order`.
    pub(crate) fn new(
        omega_rad_s: &[f64],
        h: &[Complex64],
        outputs: usize,
        max_order: usize,
    ) -> Self {
        let nf = omega_rad_s.len();
        let top = omega_rad_s[nf - 1];
        let dt_s = std::f64::consts::PI / top;
        let unweight: Vec<f64> = (0..outputs)
            .map(|o| {
                let ms = (0..nf).map(|k| h[k * outputs + o].norm_sqr()).sum::<f64>() / nf as f64;
                ms.sqrt()
            })
            .collect();
        let n = max_order;
        // Ω_k^d for d = 0..=n, computed directly (no recursion error).
        let powers: Vec<Vec<Complex64>> = omega_rad_s
            .iter()
            .map(|&w| {
                (0..=n)
                    .map(|d| Complex64::from_polar(1.0, -w * dt_s * d as f64))
                    .collect()
            })
            .collect();
        let r = (0..=n)
            .map(|d| powers.iter().map(|p| p[d].re).sum())
            .collect();
        let mut s = Vec::with_capacity(outputs);
        let mut t = Vec::with_capacity(outputs);
        for (o, &u) in unweight.iter().enumerate() {
            let wo = if u > 0.0 { 1.0 / u } else { 0.0 };
            let g: Vec<Complex64> = (0..nf).map(|k| h[k * outputs + o] * wo).collect();
            let mut so = vec![0.0; 2 * n + 1];
            for d in 0..=n {
                let (mut plus, mut minus) = (0.0, 0.0);
                for (gk, p) in g.iter().zip(&powers) {
                    plus += (gk * p[d]).re;
                    minus += (gk * p[d].conj()).re;
                }
                so[n + d] = plus;
                so[n - d] = minus;
            }
            let to = (0..=n)
                .map(|d| {
                    g.iter()
                        .zip(&powers)
                        .map(|(gk, p)| gk.norm_sqr() * p[d].re)
                        .sum()
                })
                .collect();
            s.push(so);
            t.push(to);
        }
        Self {
            dt_s,
            r,
            s,
            t,
            unweight,
        }
    }

    /// The poles of order `n` (≤ the `max_order` of [`Lscf::new`]); `None`
    /// when the normal equations are singular to working precision or the
    /// companion matrix's eigenvalues do not converge.
    pub(crate) fn order(&self, n: usize) -> Option<OrderFit> {
        let nmax = self.r.len() - 1;
        let m1 = n + 1;
        let rmat = Mat::from_fn(m1, m1, |j, l| self.r[j.abs_diff(l)]);
        let rllt = rmat.llt(Side::Lower).ok()?;
        let mut mred = Mat::<f64>::zeros(m1, m1);
        let mut rinv_s = Vec::with_capacity(self.s.len());
        for (so, to) in self.s.iter().zip(&self.t) {
            // S_o(j, l) = −Re s_{o, l−j}, stored at index l − j + n_max.
            let smat = Mat::from_fn(m1, m1, |j, l| -so[nmax + l - j]);
            let x = rllt.solve(&smat);
            for j in 0..m1 {
                for l in 0..m1 {
                    let mut v = to[j.abs_diff(l)];
                    for i in 0..m1 {
                        v -= smat[(i, j)] * x[(i, l)];
                    }
                    mred[(j, l)] += v;
                }
            }
            rinv_s.push(x);
        }
        // α_n = 1: M[..n, ..n] α = −M[..n, n].
        let a = Mat::from_fn(n, n, |j, l| mred[(j, l)]);
        let b = Mat::from_fn(n, 1, |j, _| -mred[(j, n)]);
        let head = match a.llt(Side::Lower) {
            Ok(f) => f.solve(&b),
            Err(_) => a.col_piv_qr().solve_lstsq(&b),
        };
        let mut alpha: Vec<f64> = (0..n).map(|j| head[(j, 0)]).collect();
        alpha.push(1.0);
        if alpha.iter().any(|v| !v.is_finite()) {
            return None;
        }
        // Companion matrix of Ω^n + α_{n−1}Ω^{n−1} + … + α_0.
        let companion = Mat::from_fn(n, n, |i, j| {
            if j == n - 1 {
                -alpha[i]
            } else if i == j + 1 {
                1.0
            } else {
                0.0
            }
        });
        let roots = companion.eigenvalues().ok()?;
        let alpha_col = Mat::from_fn(m1, 1, |j, _| alpha[j]);
        // β_o = −R⁻¹ S_o α.
        let betas: Vec<Vec<f64>> = rinv_s
            .iter()
            .map(|x| {
                let b = x * &alpha_col;
                (0..m1).map(|j| -b[(j, 0)]).collect()
            })
            .collect();
        let mut poles = Vec::new();
        for z in roots {
            let z = Complex64::new(z.re, z.im);
            // Ω = exp(−λΔt): Im λ > 0 ⇔ arg Ω < 0; a real root has no pair.
            if z.im >= 0.0 || z.norm() == 0.0 {
                continue;
            }
            let lambda = -z.ln() / self.dt_s;
            let shape = betas
                .iter()
                .zip(&self.unweight)
                .map(|(beta, &u)| horner(beta, z) * u)
                .collect();
            poles.push((lambda, shape));
        }
        poles.sort_by(|a, b| a.0.norm().total_cmp(&b.0.norm()));
        Some(OrderFit { poles })
    }
}

/// Σ_j c_j z^j.
fn horner(c: &[f64], z: Complex64) -> Complex64 {
    c.iter()
        .rev()
        .fold(Complex64::new(0.0, 0.0), |acc, &cj| acc * z + cj)
}
