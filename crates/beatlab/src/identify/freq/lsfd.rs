//! Least-squares frequency-domain residues (LSFD): given the selected poles,
//! each output's residues and its lower and upper residual terms, by one
//! real linear least-squares problem shared by all outputs.
//!
//! ```text
//! H_o(ω) = (iω)^p [ Σ_r ( A_or/(iω − λ_r) + Ā_or/(iω − λ̄_r) ) + L_o/(iω)² + U_o ]
//! p = 0, 1, 2 for receptance, mobility, accelerance (the data are fitted as given)
//! A_or = a + ib:  a·(iω)^p [1/(iω−λ) + 1/(iω−λ̄)] + b·(iω)^p i[1/(iω−λ) − 1/(iω−λ̄)]
//! unknowns a_r, b_r, L_o, U_o real; rows Re and Im of each line: 2N_f × (2N + 2)
//! ```
//!
//! L_o (1/kg: L/(iω)² is a mass line, −L/ω²) stands for the modes below
//! the band, U_o (m/N: a constant compliance) for those above. The residue
//! of H_o at λ_r is A_or (receptance units × rad/s); the shape of mode r is
//! (A_or)_o (the residue of one input column is ψ_r ψ_qr / a_r: proportional
//! to the complex shape ψ_r). Each column of the design matrix is scaled to
//! unit 2-norm before faer's QR solves it (the columns span many decades:
//! (iω)^{p−2} against (iω)^p), which makes the solution independent of the
//! unit of the data and of the frequency.

use crate::frf::FrfKind;
use crate::linalg::Complex64;
use faer::linalg::solvers::SolveLstsq;
use faer::Mat;

/// The LSFD fit of all outputs.
pub(crate) struct Residues {
    /// Per pole, per output: A_or.
    pub residues: Vec<Vec<Complex64>>,
    /// The fitted FRFs, `values[k * outputs + o]` on the fitted lines.
    pub synthesized: Vec<Complex64>,
    /// ‖H − H_fit‖/‖H‖ over all fitted lines and outputs.
    pub relative_residual: f64,
}

/// (iω)^p of a kind.
fn factor(kind: FrfKind, omega: f64) -> Complex64 {
    let iw = Complex64::new(0.0, omega);
    match kind {
        FrfKind::Receptance => Complex64::new(1.0, 0.0),
        FrfKind::Mobility => iw,
        FrfKind::Accelerance => iw * iw,
    }
}

/// The complex basis functions of line ω: 2 per pole, then L and U.
fn basis(kind: FrfKind, omega: f64, poles: &[Complex64], out: &mut Vec<Complex64>) {
    out.clear();
    let iw = Complex64::new(0.0, omega);
    let f = factor(kind, omega);
    let i = Complex64::new(0.0, 1.0);
    for &l in poles {
        let (p, q) = (1.0 / (iw - l), 1.0 / (iw - l.conj()));
        out.push(f * (p + q));
        out.push(f * i * (p - q));
    }
    out.push(f / (iw * iw));
    out.push(f);
}

/// The scaled real design matrix of `poles` on the lines, and its column scales.
fn design(
    omega_rad_s: &[f64],
    kind: FrfKind,
    poles: &[Complex64],
) -> (Vec<Vec<Complex64>>, Mat<f64>, Vec<f64>) {
    let nf = omega_rad_s.len();
    let cols = 2 * poles.len() + 2;
    let mut rows: Vec<Vec<Complex64>> = Vec::with_capacity(nf);
    let mut buf = Vec::with_capacity(cols);
    for &w in omega_rad_s {
        basis(kind, w, poles, &mut buf);
        rows.push(buf.clone());
    }
    let scale: Vec<f64> = (0..cols)
        .map(|c| {
            let n = rows.iter().map(|r| r[c].norm_sqr()).sum::<f64>().sqrt();
            if n > 0.0 {
                1.0 / n
            } else {
                0.0
            }
        })
        .collect();
    let a = Mat::from_fn(2 * nf, cols, |i, c| {
        let z = rows[i / 2][c];
        (if i % 2 == 0 { z.re } else { z.im }) * scale[c]
    });
    (rows, a, scale)
}

/// The data as real rows (Re, Im of each line), each output scaled to unit
/// norm, and the norms.
pub(super) fn normalised_data(h: &[Complex64], nf: usize, outputs: usize) -> (Mat<f64>, Vec<f64>) {
    let hnorm: Vec<f64> = (0..outputs)
        .map(|o| {
            (0..nf)
                .map(|k| h[k * outputs + o].norm_sqr())
                .sum::<f64>()
                .sqrt()
        })
        .collect();
    let b = Mat::from_fn(2 * nf, outputs, |i, o| {
        let z = h[(i / 2) * outputs + o];
        let s = if hnorm[o] > 0.0 { 1.0 / hnorm[o] } else { 0.0 };
        (if i % 2 == 0 { z.re } else { z.im }) * s
    });
    (b, hnorm)
}

/// Σ_o ‖b_o − A x_o‖² of the normalised data: the cost [`refine`] lowers.
fn cost(omega_rad_s: &[f64], kind: FrfKind, poles: &[Complex64], b: &Mat<f64>) -> f64 {
    let (_, a, _) = design(omega_rad_s, kind, poles);
    let x = a.col_piv_qr().solve_lstsq(b);
    let r = b - &a * &x;
    r.squared_norm_l2()
}

/// The poles that minimise the output error Σ_o ‖H_o − H_fit,o‖²/‖H_o‖²
/// of the LSFD model (each output weighing the same), from `poles` by
/// Levenberg–Marquardt on (Re λ_r, Im λ_r) with the residues eliminated
/// (variable projection, Kaufman's Jacobian: J = −(I − P) ∂A/∂θ x, P the
/// projector on A's range). LSCF's linearised equation error
/// B(Ω) − H A(Ω) weighs each line by |A(Ω_k)|, which is small at the
/// resonances, and is biased by the noise (damping low, close poles pushed
/// apart); this step is the maximum-likelihood estimate for white noise of
/// the same variance on every line of an output. A step is taken only if it
/// lowers the cost (so the result is never worse than LSCF's poles), Im λ
/// stays > 0; at most [`REFINE_STEPS`] steps.
pub(crate) fn refine(
    omega_rad_s: &[f64],
    h: &[Complex64],
    outputs: usize,
    kind: FrfKind,
    poles: &[Complex64],
) -> Vec<Complex64> {
    let nf = omega_rad_s.len();
    let (b, _) = normalised_data(h, nf, outputs);
    let np = poles.len();
    let mut poles = poles.to_vec();
    let mut now = cost(omega_rad_s, kind, &poles, &b);
    let mut mu = 1e-3;
    for _ in 0..REFINE_STEPS {
        let (j, rs) = jacobian(omega_rad_s, kind, &poles, &b);
        let jtj = j.transpose() * &j;
        let jtr = j.transpose() * &rs;
        let mut improved = false;
        for _ in 0..8 {
            let lm = Mat::from_fn(2 * np, 2 * np, |i, j| {
                jtj[(i, j)] + if i == j { mu * jtj[(i, i)] } else { 0.0 }
            });
            let step = lm.col_piv_qr().solve_lstsq(&jtr);
            let trial: Vec<Complex64> = (0..np)
                .map(|rr| {
                    // r = b − A x: the model moves by +J δ when θ moves by δ.
                    poles[rr] + Complex64::new(step[(2 * rr, 0)], step[(2 * rr + 1, 0)])
                })
                .collect();
            if trial.iter().any(|l| !(l.im > 0.0) || !l.re.is_finite()) {
                mu *= 10.0;
                continue;
            }
            let c = cost(omega_rad_s, kind, &trial, &b);
            if c < now {
                let done = (now - c) <= STOP_DECREASE * now;
                poles = trial;
                now = c;
                mu = (mu / 10.0).max(1e-9);
                improved = !done;
                break;
            }
            mu *= 10.0;
        }
        if !improved {
            break;
        }
    }
    poles
}

/// Kaufman's projected Jacobian J = (I − P) ∂(A x)/∂θ of the output error
/// at `poles` (θ = Re λ_r, Im λ_r; rows: output o's Re and Im rows of
/// every line, then output o + 1's; column 2r + i: θ_r's real (i = 0) or
/// imaginary (i = 1) part) and the residual r = b − A x stacked the same
/// way, x the least-squares residues of the normalised data `b`.
pub(super) fn jacobian(
    omega_rad_s: &[f64],
    kind: FrfKind,
    poles: &[Complex64],
    b: &Mat<f64>,
) -> (Mat<f64>, Mat<f64>) {
    let nf = omega_rad_s.len();
    let np = poles.len();
    let outputs = b.ncols();
    let (_, a, scale) = design(omega_rad_s, kind, poles);
    let qr = a.col_piv_qr();
    let x = qr.solve_lstsq(b);
    let r = b - &a * &x;
    // ∂(A x_o)/∂θ for θ = Re λ_r, Im λ_r: (iω)^p [A p² ± Ā q²] (times i for Im).
    let i1 = Complex64::new(0.0, 1.0);
    let mut d = Mat::<f64>::zeros(2 * nf, 2 * np * outputs);
    for (k, &w) in omega_rad_s.iter().enumerate() {
        let iw = Complex64::new(0.0, w);
        let f = factor(kind, w);
        for (rr, &l) in poles.iter().enumerate() {
            let (p, q) = (1.0 / (iw - l), 1.0 / (iw - l.conj()));
            for o in 0..outputs {
                let res = Complex64::new(
                    x[(2 * rr, o)] * scale[2 * rr],
                    x[(2 * rr + 1, o)] * scale[2 * rr + 1],
                );
                let dre = f * (res * p * p + res.conj() * q * q);
                let dim = f * i1 * (res * p * p - res.conj() * q * q);
                let c = (2 * rr) * outputs + o;
                d[(2 * k, c)] = dre.re;
                d[(2 * k + 1, c)] = dre.im;
                d[(2 * k, c + outputs)] = dim.re;
                d[(2 * k + 1, c + outputs)] = dim.im;
            }
        }
    }
    // (I − P) d.
    let proj = &d - &a * qr.solve_lstsq(&d);
    // J (2N_f·outputs × 2N_p): column θ stacks its outputs' projected columns.
    let rows = 2 * nf;
    let j = Mat::from_fn(rows * outputs, 2 * np, |i, t| {
        proj[(i % rows, t * outputs + i / rows)]
    });
    let rs = Mat::from_fn(rows * outputs, 1, |i, _| r[(i % rows, i / rows)]);
    (j, rs)
}

/// At most this many Levenberg–Marquardt steps in [`refine`].
pub const REFINE_STEPS: usize = 20;

/// [`refine`] stops when a step lowers the cost by less than this fraction
/// (the poles then move by ~√ of it relative to their scatter: nothing).
const STOP_DECREASE: f64 = 1e-9;

/// LSFD on lines `omega_rad_s` of values `h[k * outputs + o]` of `kind`,
/// for `poles` (Im λ > 0); `None` when the fit is not finite.
pub(crate) fn lsfd(
    omega_rad_s: &[f64],
    h: &[Complex64],
    outputs: usize,
    kind: FrfKind,
    poles: &[Complex64],
) -> Option<Residues> {
    let nf = omega_rad_s.len();
    let cols = 2 * poles.len() + 2;
    let (rows, a, scale) = design(omega_rad_s, kind, poles);
    let (b, hnorm) = normalised_data(h, nf, outputs);
    let x = a.col_piv_qr().solve_lstsq(&b);
    let coef = |c: usize, o: usize| x[(c, o)] * scale[c] * hnorm[o];
    if (0..cols).any(|c| (0..outputs).any(|o| !coef(c, o).is_finite())) {
        return None;
    }
    let residues = (0..poles.len())
        .map(|r| {
            (0..outputs)
                .map(|o| Complex64::new(coef(2 * r, o), coef(2 * r + 1, o)))
                .collect()
        })
        .collect();
    let mut synthesized = vec![Complex64::new(0.0, 0.0); nf * outputs];
    let (mut err, mut tot) = (0.0, 0.0);
    for (k, row) in rows.iter().enumerate() {
        for o in 0..outputs {
            let v: Complex64 = row.iter().enumerate().map(|(c, z)| z * coef(c, o)).sum();
            synthesized[k * outputs + o] = v;
            err += (v - h[k * outputs + o]).norm_sqr();
            tot += h[k * outputs + o].norm_sqr();
        }
    }
    let relative_residual = if tot > 0.0 { (err / tot).sqrt() } else { 0.0 };
    Some(Residues {
        residues,
        synthesized,
        relative_residual,
    })
}
