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
pub(super) fn factor(kind: FrfKind, omega: f64) -> Complex64 {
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

/// The scaled real design matrix of `poles` on the lines into `a`
/// (2N_f × (2N_p + 2), rows Re and Im of each line), each column scaled to
/// unit 2-norm, and the scales into `scale`.
pub(super) fn design_into(
    omega_rad_s: &[f64],
    kind: FrfKind,
    poles: &[Complex64],
    a: &mut Mat<f64>,
    scale: &mut [f64],
) {
    let cols = 2 * poles.len() + 2;
    let mut buf = Vec::with_capacity(cols);
    let mut norm_sq = vec![0.0; cols];
    for (k, &w) in omega_rad_s.iter().enumerate() {
        basis(kind, w, poles, &mut buf);
        for (c, z) in buf.iter().enumerate() {
            norm_sq[c] += z.norm_sqr();
            a[(2 * k, c)] = z.re;
            a[(2 * k + 1, c)] = z.im;
        }
    }
    for (c, s) in scale.iter_mut().enumerate() {
        let n = norm_sq[c].sqrt();
        *s = if n > 0.0 { 1.0 / n } else { 0.0 };
        for i in 0..a.nrows() {
            a[(i, c)] *= *s;
        }
    }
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
    let mut a = Mat::zeros(2 * nf, cols);
    let mut scale = vec![0.0; cols];
    design_into(omega_rad_s, kind, poles, &mut a, &mut scale);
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
    let mut row = Vec::with_capacity(cols);
    for (k, &w) in omega_rad_s.iter().enumerate() {
        basis(kind, w, poles, &mut row);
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
