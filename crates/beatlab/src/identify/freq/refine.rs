//! The output-error refinement of the selected poles: the minimum of
//! Σ_o ‖H_o − H_fit,o‖²/‖H_o‖² of the LSFD model (each output weighing the
//! same) over (Re λ_r, Im λ_r), the residues eliminated.
//!
//! ```text
//! b_o = H_o/‖H_o‖ (Re, Im rows of each line),  x_o = A⁺ b_o,  r_o = (I − P) b_o
//! J_o = (I − P) D_o,  D_o = ∂(A x_o)/∂θ   (Kaufman's Jacobian; P the projector on A's range)
//! (Σ_o J_oᵀJ_o + μ diag) δ = Σ_o J_oᵀ r_o        (Levenberg–Marquardt)
//! ```
//!
//! LSCF's linearised equation error B(Ω) − H A(Ω) weighs each line by
//! |A(Ω_k)|, which is small at the resonances, and is biased by the noise
//! (damping low, close poles pushed apart); this is the maximum-likelihood
//! estimate for white noise of the same variance on every line of an
//! output. A step is taken only if it lowers the cost (so the result is
//! never worse than LSCF's poles) and keeps Im λ > 0; at most
//! [`REFINE_STEPS`] steps.
//!
//! Buffers: the design matrix, the derivative blocks D (2N_f × N_o·2N_p,
//! projected in place) and the least-squares solutions live in one
//! [`Workspace`] for the whole refinement, and J is never formed: JᵀJ and
//! Jᵀr are summed from output o's block of (I − P)D (Jᵀr = Σ_o D_oᵀ r_o
//! would do too; the projected form is kept for its rounding). Fresh 6000
//! × 72 blocks at every step were ~40 % of the close pairs' time (page
//! faults and memsets, bench/README.md).

use super::lsfd::{design_into, factor};
use crate::frf::FrfKind;
use crate::linalg::Complex64;
use faer::linalg::matmul::matmul;
use faer::linalg::solvers::{ColPivQr, SolveLstsq};
use faer::{get_global_parallelism, Accum, Mat};

/// At most this many Levenberg–Marquardt steps in [`refine`].
pub const REFINE_STEPS: usize = 20;

/// [`refine`] stops when a step lowers the cost by less than this fraction
/// (the poles then move by ~√ of it relative to their scatter: nothing).
const STOP_DECREASE: f64 = 1e-9;

/// The output error linearised at some poles.
pub(crate) struct Linearised {
    /// Per output: J_oᵀJ_o, 2N_p × 2N_p (θ = Re λ_0, Im λ_0, Re λ_1, …).
    pub grams: Vec<Mat<f64>>,
    /// Per output: ‖r_o‖².
    pub residual_sq: Vec<f64>,
    /// Σ_o J_oᵀ r_o.
    jtr: Mat<f64>,
}

/// The refined poles, and the linearisation at them.
pub(crate) struct Refined {
    pub poles: Vec<Complex64>,
    pub at_optimum: Linearised,
}

/// The buffers of one refinement (module docs).
struct Workspace<'a> {
    omega_rad_s: &'a [f64],
    kind: FrfKind,
    /// The normalised data, 2N_f × N_o.
    b: &'a Mat<f64>,
    /// The scaled design matrix, 2N_f × (2N_p + 2), and its column scales.
    a: Mat<f64>,
    scale: Vec<f64>,
    /// The least-squares residues: 2N_f × N_o, the first 2N_p + 2 rows.
    x: Mat<f64>,
    /// D, then (I − P)D: output o's 2N_p columns from o·2N_p.
    d: Mat<f64>,
    /// The least-squares solve of D (in place), then the first 2N_p + 2 rows.
    sol: Mat<f64>,
    /// The residual b − A x.
    r: Mat<f64>,
    /// The poles of the last fit, and its QR.
    fitted: Option<(Vec<Complex64>, ColPivQr<f64>)>,
}

impl<'a> Workspace<'a> {
    fn new(omega_rad_s: &'a [f64], kind: FrfKind, b: &'a Mat<f64>, np: usize) -> Self {
        let (rows, outputs) = (b.nrows(), b.ncols());
        Self {
            omega_rad_s,
            kind,
            b,
            a: Mat::zeros(rows, 2 * np + 2),
            scale: vec![0.0; 2 * np + 2],
            x: Mat::zeros(rows, outputs),
            d: Mat::zeros(rows, 2 * np * outputs),
            sol: Mat::zeros(rows, 2 * np * outputs),
            r: Mat::zeros(rows, outputs),
            fitted: None,
        }
    }

    /// The design at `poles`, its QR, the residues and r = b − A x.
    fn fit(&mut self, poles: &[Complex64]) -> ColPivQr<f64> {
        design_into(
            self.omega_rad_s,
            self.kind,
            poles,
            &mut self.a,
            &mut self.scale,
        );
        let qr = self.a.col_piv_qr();
        self.x.copy_from(self.b);
        qr.solve_lstsq_in_place(&mut self.x);
        let cols = self.a.ncols();
        self.r.copy_from(self.b);
        matmul(
            &mut self.r,
            Accum::Add,
            &self.a,
            self.x.subrows(0, cols),
            -1.0,
            get_global_parallelism(),
        );
        qr
    }

    /// Σ_o ‖b_o − A x_o‖² at `poles`: the cost [`refine`] lowers.
    fn cost(&mut self, poles: &[Complex64]) -> f64 {
        let qr = self.fit(poles);
        self.fitted = Some((poles.to_vec(), qr));
        self.r.squared_norm_l2()
    }

    /// J_oᵀJ_o, Jᵀr and ‖r_o‖² at `poles` (the last fit's when it was at
    /// `poles`: the accepted trial's).
    fn linearise(&mut self, poles: &[Complex64]) -> Linearised {
        let qr = match self.fitted.take() {
            Some((p, qr)) if p.as_slice() == poles => qr,
            _ => self.fit(poles),
        };
        let (np, outputs) = (poles.len(), self.b.ncols());
        let n = 2 * np;
        // ∂(A x_o)/∂θ for θ = Re λ_r, Im λ_r: (iω)^p [A p² ± Ā q²] (times i for Im).
        let i1 = Complex64::new(0.0, 1.0);
        for (k, &w) in self.omega_rad_s.iter().enumerate() {
            let iw = Complex64::new(0.0, w);
            let f = factor(self.kind, w);
            for (rr, &l) in poles.iter().enumerate() {
                let (p, q) = (1.0 / (iw - l), 1.0 / (iw - l.conj()));
                for o in 0..outputs {
                    let res = Complex64::new(
                        self.x[(2 * rr, o)] * self.scale[2 * rr],
                        self.x[(2 * rr + 1, o)] * self.scale[2 * rr + 1],
                    );
                    let dre = f * (res * p * p + res.conj() * q * q);
                    let dim = f * i1 * (res * p * p - res.conj() * q * q);
                    let c = o * n + 2 * rr;
                    self.d[(2 * k, c)] = dre.re;
                    self.d[(2 * k + 1, c)] = dre.im;
                    self.d[(2 * k, c + 1)] = dim.re;
                    self.d[(2 * k + 1, c + 1)] = dim.im;
                }
            }
        }
        // (I − P) D = D − A (A⁺ D), in place.
        self.sol.copy_from(&self.d);
        qr.solve_lstsq_in_place(&mut self.sol);
        self.fitted = Some((poles.to_vec(), qr));
        let cols = self.a.ncols();
        matmul(
            &mut self.d,
            Accum::Add,
            &self.a,
            self.sol.subrows(0, cols),
            -1.0,
            get_global_parallelism(),
        );
        let mut jtr = Mat::<f64>::zeros(n, 1);
        let mut grams = Vec::with_capacity(outputs);
        let mut residual_sq = Vec::with_capacity(outputs);
        for o in 0..outputs {
            let jo = self.d.subcols(o * n, n);
            let ro = self.r.col(o);
            grams.push(jo.transpose() * jo);
            residual_sq.push(ro.squared_norm_l2());
            matmul(
                jtr.as_mut(),
                Accum::Add,
                jo.transpose(),
                ro.as_mat(),
                1.0,
                get_global_parallelism(),
            );
        }
        Linearised {
            grams,
            residual_sq,
            jtr,
        }
    }
}

/// The poles that minimise the output error of the normalised data `b`
/// (2N_f × N_o, from [`super::lsfd::normalised_data`]) on the lines
/// `omega_rad_s`, from `poles` (module docs), with the linearisation there.
pub(crate) fn refine(
    omega_rad_s: &[f64],
    b: &Mat<f64>,
    kind: FrfKind,
    poles: &[Complex64],
) -> Refined {
    let np = poles.len();
    let mut ws = Workspace::new(omega_rad_s, kind, b, np);
    let mut poles = poles.to_vec();
    let mut now = ws.cost(&poles);
    let mut mu = 1e-3;
    // The linearisation and whether it is at `poles`.
    let mut lin = ws.linearise(&poles);
    let mut current = true;
    for _ in 0..REFINE_STEPS {
        if !current {
            lin = ws.linearise(&poles);
            current = true;
        }
        let mut jtj = Mat::<f64>::zeros(2 * np, 2 * np);
        for g in &lin.grams {
            jtj += g;
        }
        let mut improved = false;
        for _ in 0..8 {
            let lm = Mat::from_fn(2 * np, 2 * np, |i, j| {
                jtj[(i, j)] + if i == j { mu * jtj[(i, i)] } else { 0.0 }
            });
            let step = lm.col_piv_qr().solve_lstsq(&lin.jtr);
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
            let c = ws.cost(&trial);
            if c < now {
                let done = (now - c) <= STOP_DECREASE * now;
                poles = trial;
                current = false;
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
    if !current {
        lin = ws.linearise(&poles);
    }
    Refined {
        poles,
        at_optimum: lin,
    }
}
