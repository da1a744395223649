//! The compensated residual bound of [`super::accuracy`], for many modes at
//! once: Dot2 residuals over the stored nonzeros of K and M, then the
//! triangular solves of all modes as matrix solves (BLAS-3).
//!
//! For the pair (λ̂, φ) of the pencil (K + σM, M), in compensated arithmetic
//! (Dot2, Ogita, Rump & Oishi 2005, over the 3·k terms of a row, k = the most
//! nonzeros in a row of K or M; exact zeros add nothing, exactly):
//!
//! ```text
//! r = Kφ − λ̂Mφ,   |r̂ − r| ≤ e = ε|r̂| + γ²_{3k}·(|K||φ| + |λ̂||M||φ|)
//! b_M = β/(1 − β),  β = (‖L_M⁻¹r̂‖₂ + ‖L_M⁻¹e‖₂)/(λ̂‖φ‖_M)       (M = L_M L_Mᵀ)
//! b   = (‖A⁻¹r̂‖_M + ‖A⁻¹e‖_M)/‖φ‖_M · (λ̂ + σ)/λ̂               (A = K + σM)
//! ```
//!
//! and the pair gets min(b, b_M) (∞ if λ̂ ≤ 0 or not finite). The residuals
//! cost O(nnz(K) + nnz(M)) per mode (sparse finite-element matrices: a few
//! dozen terms a row, not n), the solves 4n² per mode at BLAS-3 speed.

use super::factor::Factor;
use crate::linalg::Csr;
use crate::linalg::Matrix;
use faer::Mat;
use rayon::prelude::*;

/// The union of the nonzero patterns of K and M, row by row (every column
/// when more than a quarter of the entries are nonzero).
pub struct Pattern {
    /// Column indices of row p: `cols[ptr[p]..ptr[p + 1]]`; `None` = dense.
    rows: Option<(Vec<usize>, Vec<u32>)>,
    /// The most nonzeros in a row of K or of M.
    pub max_row_terms: usize,
    /// nnz of the union.
    pub terms: usize,
}

impl Pattern {
    pub fn new(mass: &Matrix, stiffness: &Matrix) -> Self {
        let n = mass.dim();
        let mut ptr = Vec::with_capacity(n + 1);
        let mut cols = Vec::new();
        let mut max_row_terms = 0;
        ptr.push(0);
        for p in 0..n {
            let (k, m) = (stiffness.row(p), mass.row(p));
            let (mut nk, mut nm) = (0, 0);
            for q in 0..n {
                nk += usize::from(k[q] != 0.0);
                nm += usize::from(m[q] != 0.0);
                if k[q] != 0.0 || m[q] != 0.0 {
                    cols.push(q as u32);
                }
            }
            max_row_terms = max_row_terms.max(nk).max(nm);
            ptr.push(cols.len());
        }
        let terms = cols.len();
        let rows = (4 * terms <= n * n).then_some((ptr, cols));
        Self {
            rows,
            max_row_terms: max_row_terms.max(1),
            terms,
        }
    }

    /// The columns of row p's pattern, ascending; `None` when the pattern
    /// is dense (every column).
    #[inline]
    pub fn row(&self, p: usize) -> Option<&[u32]> {
        self.rows
            .as_ref()
            .map(|(ptr, cols)| &cols[ptr[p]..ptr[p + 1]])
    }
}

/// One pair to bound: its eigenvalue and vector, with ‖φ‖_M.
pub struct Pair<'v> {
    pub lambda: f64,
    pub phi: &'v [f64],
    pub phi_m_norm: f64,
}

/// min(b, b_M) of every pair (module documentation), for the pencil
/// (`pencil` = the Cholesky factor of K + σM, M = `mass_llt`).
pub(super) fn bounds(
    mass: &Matrix,
    stiffness: &Matrix,
    pattern: &Pattern,
    mass_llt: &Factor,
    pencil: &Factor,
    sigma: f64,
    pairs: &[Pair<'_>],
) -> Vec<f64> {
    let n = mass.dim();
    let c = pairs.len();
    if c == 0 {
        return Vec::new();
    }
    let gamma2 = gamma(3 * pattern.max_row_terms).powi(2);
    let columns = residuals(mass, stiffness, pattern, pairs, gamma2);
    // [R E], n × 2c.
    let re = Mat::from_fn(n, 2 * c, |i, j| {
        if j < c {
            columns[j].0[i]
        } else {
            columns[j - c].1[i]
        }
    });
    // ‖M⁻¹x‖_M = ‖L_M⁻¹x‖₂.
    let mut y = re.clone();
    mass_llt.solve_lower_in_place(y.as_mut());
    // ‖A⁻¹x‖_M = √(xᵀA⁻¹MA⁻¹x).
    let x = pencil.solve(&re);
    // M·X by M's nonzeros when it is sparse (the rule of the sparse
    // self-checks), a dense product otherwise.
    let mx = match Csr::from_dense(mass, crate::rules::sparse_check_terms(n)) {
        Some(csr) => {
            let mut mx = Mat::zeros(n, x.ncols());
            csr.mul_mat(x.as_ref(), mx.as_mut());
            mx
        }
        None => mass.to_faer() * &x,
    };
    let m_norm = |j: usize| {
        (0..n)
            .map(|i| x[(i, j)] * mx[(i, j)])
            .sum::<f64>()
            .max(0.0)
            .sqrt()
    };
    (0..c)
        .map(|j| {
            let Pair {
                lambda, phi_m_norm, ..
            } = pairs[j];
            let bm = (y.col(j).norm_l2() + y.col(c + j).norm_l2()) / (phi_m_norm * lambda);
            let bm = bm / (1.0 - bm);
            let b = (m_norm(j) + m_norm(c + j)) / phi_m_norm;
            let b = if sigma != 0.0 {
                b * (lambda + sigma) / lambda
            } else {
                b
            };
            let b = if bm > 0.0 && bm < b { bm } else { b };
            if lambda > 0.0 && b.is_finite() {
                b
            } else {
                f64::INFINITY
            }
        })
        .collect()
}

/// r̂ and its rounding bound e of one pair, in compensated arithmetic over
/// the pattern's nonzeros ([`residuals`] of one pair).
pub fn residual(
    mass: &Matrix,
    stiffness: &Matrix,
    pattern: &Pattern,
    pair: &Pair<'_>,
    gamma2: f64,
) -> (Vec<f64>, Vec<f64>) {
    residuals(mass, stiffness, pattern, std::slice::from_ref(pair), gamma2)
        .pop()
        .expect("one pair, one residual")
}

/// Pairs computed side by side: one SIMD lane per pair (two AVX2 vectors:
/// one row's Dot2 chain is latency-bound, eight independent ones fill the
/// adders, and each entry of K and M is read once for eight pairs).
const LANES: usize = 8;

/// r̂ and e of every pair (in the order given): each entry of each residual
/// is its own Dot2 sum over the row's pattern in increasing column order,
/// the same operations whichever lane or instruction set computes it, so
/// the results are the same to the bit as one pair at a time in scalar
/// code. The fused multiply–adds are the instruction where the CPU has it
/// ([`crate::simd::run!`]) and the library's exactly rounded `fma`
/// otherwise (that call was 37 % of a dense n = 2000 `modes` run). Rows
/// run in parallel.
pub fn residuals(
    mass: &Matrix,
    stiffness: &Matrix,
    pattern: &Pattern,
    pairs: &[Pair<'_>],
    gamma2: f64,
) -> Vec<(Vec<f64>, Vec<f64>)> {
    let n = mass.dim();
    let mut out = Vec::with_capacity(pairs.len());
    for group in pairs.chunks(LANES) {
        // Unused lanes: φ = 0 and λ = 0, whose sums stay 0.
        let mut lambda = [0.0; LANES];
        let mut phi = vec![0.0; n * LANES];
        for (l, pair) in group.iter().enumerate() {
            lambda[l] = pair.lambda;
            for (q, &x) in pair.phi.iter().enumerate() {
                phi[q * LANES + l] = x;
            }
        }
        let rows: Vec<[[f64; LANES]; 2]> = (0..n)
            .into_par_iter()
            .with_min_len(16)
            .map(|p| {
                crate::simd::run!(row_residuals(
                    mass, stiffness, pattern, p, &lambda, &phi, gamma2
                ))
            })
            .collect();
        for l in 0..group.len() {
            out.push((
                rows.iter().map(|x| x[0][l]).collect(),
                rows.iter().map(|x| x[1][l]).collect(),
            ));
        }
    }
    out
}

/// Entry p of r̂ and e for the [`LANES`] pairs whose λ are `lambda` and
/// whose vectors are interleaved in `phi` (φ_l[q] = `phi[q·LANES + l]`).
#[inline(always)]
fn row_residuals(
    mass: &Matrix,
    stiffness: &Matrix,
    pattern: &Pattern,
    p: usize,
    lambda: &[f64; LANES],
    phi: &[f64],
    gamma2: f64,
) -> [[f64; LANES]; 2] {
    let n = mass.dim();
    let mut acc = LaneSums::default();
    // The columns swept by a function, not through a closure: a closure's
    // body was compiled apart, without the kernel's target features (perf
    // showed `row_residuals::{{closure}}`).
    let (krow, mrow) = (stiffness.row(p), mass.row(p));
    match pattern.row(p) {
        Some(cols) => acc.add_columns(krow, mrow, phi, lambda, cols.iter().map(|&q| q as usize)),
        None => acc.add_columns(krow, mrow, phi, lambda, 0..n),
    }
    let (mut r, mut e) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        r[l] = acc.sum[l] + acc.err[l];
        e[l] = f64::EPSILON * r[l].abs() + gamma2 * acc.abs[l];
    }
    [r, e]
}

/// One row's Dot2 sums (`sum + err`) and magnitudes, a lane per pair.
#[derive(Default)]
struct LaneSums {
    sum: [f64; LANES],
    err: [f64; LANES],
    abs: [f64; LANES],
}

impl LaneSums {
    /// += [`term`] of (k_q, m_q, φ_l[q], λ_l) for the columns `cols` of one
    /// row, column by column in order, every lane.
    #[inline(always)]
    fn add_columns(
        &mut self,
        krow: &[f64],
        mrow: &[f64],
        phi: &[f64],
        lambda: &[f64; LANES],
        cols: impl Iterator<Item = usize>,
    ) {
        for q in cols {
            let (k, m, x) = (krow[q], mrow[q], &phi[q * LANES..][..LANES]);
            for l in 0..LANES {
                let (sum, err, abs) = (&mut self.sum[l], &mut self.err[l], &mut self.abs[l]);
                term(sum, err, abs, k, m, x[l], lambda[l]);
            }
        }
    }
}

/// One column's terms of row p: k·φ_q − λ·(m·φ_q), the product m·φ_q split
/// exactly into h + l first, and the magnitude (|k| + |λ||m|)|φ_q|.
/// `sum + err` is the Dot2 sum so far ([`add_product`]).
#[inline(always)]
fn term(sum: &mut f64, err: &mut f64, abs: &mut f64, k: f64, m: f64, x: f64, lambda: f64) {
    add_product(sum, err, k, x);
    let (h, l) = two_prod(m, x);
    add_product(sum, err, -lambda, h);
    add_product(sum, err, -lambda, l);
    *abs += (k.abs() + lambda.abs() * m.abs()) * x.abs();
}

/// γ_m = mε/(1 − mε).
pub(super) fn gamma(m: usize) -> f64 {
    let g = m as f64 * f64::EPSILON;
    g / (1.0 - g)
}

/// a·b = p + e exactly (fused multiply–add).
#[inline(always)]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// One step of a compensated sum of products (Dot2, Ogita, Rump & Oishi
/// 2005): sum + a·b by TwoSum of the product's high part, the rounding errors
/// (the sum's and the product's) added to `err`; `sum + err` is the value.
#[inline(always)]
fn add_product(sum: &mut f64, err: &mut f64, a: f64, b: f64) {
    let (p, pe) = two_prod(a, b);
    let s = *sum + p;
    let z = s - *sum;
    *err += (*sum - (s - z)) + (p - z) + pe;
    *sum = s;
}
