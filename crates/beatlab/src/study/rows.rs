//! Whole-row assembly and kernels of maps (structure of arrays).
//!
//! Along a map row y is fixed, so an element whose value depends on x only
//! is tabulated once per column, one that depends on y only once per row,
//! and only values that depend on both are evaluated at every cell. The
//! upper-triangle entries of M and K are then built for the whole row as
//! arrays, with the same arithmetic, in the same order, as the per-cell
//! assembly of [`super::assembly`] (so the results are identical):
//!
//! ```text
//! K_pq[j] = K_static,pq + Σ_e (v_e[j]·g_e,p)·g_e,q      (N/m; likewise M in kg)
//! ```
//!
//! When M is constant its Cholesky factor L is fixed, and K enters the
//! reduced matrix C = L⁻¹KL⁻ᵀ linearly: C[j] = C_static + Σ_e v_e[j]·u_e u_eᵀ
//! with u_e = L⁻¹g_e, so the general path assembles C directly.
//!
//! Models whose swept parameters enter a map coefficient or a direct matrix
//! entry are not tabulated (the map falls back to per-cell assembly). The n = 2
//! closed-form kernel is compiled for AVX-512 and AVX2 as well and picked at
//! run time; any cell that fails a check makes the caller recompute the row
//! cell by cell, which reports the error exactly.
//!
//! The n = 2 kernel is division-bound, so it trades divisions for
//! multiplications by reciprocals (two per cell with M constant, instead of
//! five): λ₁ = C·(1/q), λ₂ = q·(1/A), and with u = 1/(|Δλ|·Σω·ω₂)
//!
//! ```text
//! T_b = 2π·Σω·(Σω·ω₂·u),   Δω/ω₂ = |Δλ|·(|Δλ|·u),   Σω = ω₁ + ω₂, Δλ = λ₂ − λ₁,
//! ```
//!
//! which differs from the per-cell path's direct divisions by a few ulps.

use super::assembly::{element_value, Parametric};
use super::map::{cell_value, Quantity};
use super::pencil::{self, jacobi_eigenvalues};
use crate::error::{Error, Result};
use crate::modal::{DEGENERATE_RELATIVE_GAP, MASS_CONDITION_LIMIT};
use crate::model::{Element, ElementKind};

#[derive(Debug, Clone)]
enum Source {
    X(Vec<f64>),
    Y(Vec<f64>),
    Xy,
}

#[derive(Debug, Clone)]
struct Term<'m> {
    el: &'m Element,
    source: Source,
    /// (upper-pair index, g_p, g_q) of the rank-one update.
    pairs: Vec<(usize, f64, f64)>,
    /// (L⁻¹g)(L⁻¹g)ᵀ, upper pairs (springs, when M is constant).
    reduced: Vec<f64>,
}

/// The row-wise assembly of one map.
#[derive(Debug, Clone)]
pub(crate) struct RowPlan<'m> {
    n: usize,
    pairs: Vec<(usize, usize)>,
    m0: Vec<f64>,
    k0: Vec<f64>,
    c0: Option<Vec<f64>>,
    terms: Vec<Term<'m>>,
    mass_constant: bool,
    swept: [usize; 2],
}

/// Per-thread row buffers: upper entries, pair-major (`k[p * nx + j]`).
pub(crate) struct RowBuf {
    k: Vec<f64>,
    m: Vec<f64>,
    c: Vec<f64>,
    vals: Vec<f64>,
    params: Vec<f64>,
    full: Vec<f64>,
    ev: Vec<f64>,
}

fn upper_pairs(n: usize) -> Vec<(usize, usize)> {
    (0..n).flat_map(|p| (p..n).map(move |q| (p, q))).collect()
}

impl<'m> RowPlan<'m> {
    /// `linv`: L⁻¹ (row-major) when M is constant. `None` when the model cannot be tabulated.
    pub(crate) fn new(
        sys: &Parametric<'m>,
        xs: &[f64],
        ys: &[f64],
        linv: Option<&[f64]>,
        point: &dyn Fn(Option<f64>, Option<f64>) -> String,
    ) -> Result<Option<Self>> {
        let n = sys.n;
        let swept = [sys.swept[0], sys.swept[1]];
        let depends = |e: &crate::expr::Expr| swept.iter().any(|&i| e.depends_on(i));
        if !sys.entries.is_empty()
            || sys
                .elements
                .iter()
                .any(|e| e.map.iter().any(|(_, c)| depends(c)))
        {
            return Ok(None);
        }
        let pairs = upper_pairs(n);
        let index = |p: usize, q: usize| pairs.iter().position(|&t| t == (p, q)).unwrap_or(0);
        let upper = |full: &[f64]| {
            pairs
                .iter()
                .map(|&(p, q)| full[p * n + q])
                .collect::<Vec<_>>()
        };
        let mass_constant = !sys.elements.iter().any(|e| e.kind == ElementKind::Inertia);
        let reduce = |u: &[f64]| pairs.iter().map(|&(p, q)| u[p] * u[q]).collect::<Vec<_>>();
        let mut terms = Vec::new();
        for &el in &sys.elements {
            let (dx, dy) = (el.value.depends_on(swept[0]), el.value.depends_on(swept[1]));
            let mut params = sys.base.clone();
            let mut table = |axis: usize, values: &[f64]| -> Result<Vec<f64>> {
                values
                    .iter()
                    .map(|&v| {
                        params[swept[axis]] = v;
                        element_value(el, &params).map_err(|e| Error::AtPoint {
                            point: if axis == 0 {
                                point(Some(v), None)
                            } else {
                                point(None, Some(v))
                            },
                            cause: Box::new(e),
                        })
                    })
                    .collect()
            };
            let source = match (dx, dy) {
                (true, false) => Source::X(table(0, xs)?),
                (false, true) => Source::Y(table(1, ys)?),
                _ => Source::Xy,
            };
            let mut g = Vec::new();
            for (idx, coef) in &el.map {
                let v = coef.eval(&sys.base);
                if !v.is_finite() {
                    return Ok(None);
                }
                g.push((*idx, v));
            }
            let mut tp = Vec::new();
            for &(i, gi) in &g {
                for &(j, gj) in &g {
                    if i <= j {
                        tp.push((index(i, j), gi, gj));
                    }
                }
            }
            let reduced = match (linv, el.kind) {
                (Some(l), ElementKind::Spring) => {
                    let mut dense = vec![0.0; n];
                    for &(i, gi) in &g {
                        dense[i] += gi;
                    }
                    let u: Vec<f64> = (0..n)
                        .map(|p| (0..n).map(|q| l[p * n + q] * dense[q]).sum())
                        .collect();
                    reduce(&u)
                }
                _ => Vec::new(),
            };
            terms.push(Term {
                el,
                source,
                pairs: tp,
                reduced,
            });
        }
        let c0 = linv.map(|l| {
            let k = &sys.k_static;
            let mut lk = vec![0.0; n * n];
            for p in 0..n {
                for q in 0..n {
                    lk[p * n + q] = (0..n).map(|r| l[p * n + r] * k[r * n + q]).sum();
                }
            }
            pairs
                .iter()
                .map(|&(p, q)| (0..n).map(|r| lk[p * n + r] * l[q * n + r]).sum())
                .collect()
        });
        Ok(Some(Self {
            n,
            m0: upper(&sys.m_static),
            k0: upper(&sys.k_static),
            pairs,
            c0,
            terms,
            mass_constant,
            swept,
        }))
    }

    pub(crate) fn buffer(&self, sys: &Parametric<'_>, nx: usize) -> RowBuf {
        let np = self.pairs.len();
        let mut m = vec![0.0; np * nx];
        for (p, &v) in self.m0.iter().enumerate() {
            m[p * nx..(p + 1) * nx].fill(v);
        }
        RowBuf {
            k: vec![0.0; np * nx],
            m,
            c: vec![0.0; if self.c0.is_some() { np * nx } else { 0 }],
            vals: vec![0.0; nx],
            params: sys.base.clone(),
            full: vec![0.0; 2 * self.n * self.n],
            ev: vec![0.0; self.n],
        }
    }

    /// Fills the upper entries of K (and M, C) for row y over `xs`.
    /// `reduced`: also build C = L⁻¹KL⁻ᵀ (general path with constant M).
    pub(crate) fn fill(
        &self,
        i: usize,
        y: f64,
        xs: &[f64],
        b: &mut RowBuf,
        reduced: bool,
        point: &dyn Fn(Option<f64>, Option<f64>) -> String,
    ) -> Result<()> {
        let reduced = reduced && self.c0.is_some();
        let nx = xs.len();
        for (p, &v) in self.k0.iter().enumerate() {
            b.k[p * nx..(p + 1) * nx].fill(v);
        }
        if !self.mass_constant {
            for (p, &v) in self.m0.iter().enumerate() {
                b.m[p * nx..(p + 1) * nx].fill(v);
            }
        }
        if let (Some(c0), true) = (&self.c0, reduced) {
            for (p, &v) in c0.iter().enumerate() {
                b.c[p * nx..(p + 1) * nx].fill(v);
            }
        }
        b.params[self.swept[1]] = y;
        for t in &self.terms {
            let vals: &[f64] = match &t.source {
                Source::X(table) => table,
                Source::Y(table) => {
                    let v = table[i];
                    let target = match t.el.kind {
                        ElementKind::Inertia => &mut b.m,
                        ElementKind::Spring => &mut b.k,
                    };
                    for &(p, gi, gj) in &t.pairs {
                        let add = v * gi * gj;
                        target[p * nx..(p + 1) * nx]
                            .iter_mut()
                            .for_each(|e| *e += add);
                    }
                    if reduced {
                        for (p, &h) in t.reduced.iter().enumerate() {
                            let add = v * h;
                            b.c[p * nx..(p + 1) * nx].iter_mut().for_each(|e| *e += add);
                        }
                    }
                    continue;
                }
                Source::Xy => {
                    for (j, &x) in xs.iter().enumerate() {
                        b.params[self.swept[0]] = x;
                        b.vals[j] = element_value(t.el, &b.params).map_err(|e| Error::AtPoint {
                            point: point(Some(x), Some(y)),
                            cause: Box::new(e),
                        })?;
                    }
                    &b.vals
                }
            };
            let target = match t.el.kind {
                ElementKind::Inertia => &mut b.m,
                ElementKind::Spring => &mut b.k,
            };
            for &(p, gi, gj) in &t.pairs {
                for (e, &v) in target[p * nx..(p + 1) * nx].iter_mut().zip(vals) {
                    *e += v * gi * gj;
                }
            }
            if reduced {
                for (p, &h) in t.reduced.iter().enumerate() {
                    for (e, &v) in b.c[p * nx..(p + 1) * nx].iter_mut().zip(vals) {
                        *e += v * h;
                    }
                }
            }
        }
        Ok(())
    }

    /// The n = 2 closed form over the row; true if a cell failed a check.
    pub(crate) fn closed_form_row(
        &self,
        q: Quantity,
        mass_min: Option<f64>,
        b: &RowBuf,
        values: &mut [f64],
        gaps: &mut [f64],
    ) -> bool {
        let nx = values.len();
        let m = [&b.m[..nx], &b.m[nx..2 * nx], &b.m[2 * nx..3 * nx]];
        let k = [&b.k[..nx], &b.k[nx..2 * nx], &b.k[2 * nx..3 * nx]];
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY: the CPU supports AVX-512F (checked just above).
                return unsafe { closed_form_avx512(q, mass_min, m, k, values, gaps) };
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2 (checked just above).
                return unsafe { closed_form_avx2(q, mass_min, m, k, values, gaps) };
            }
        }
        closed_form_kernel(q, mass_min, m, k, values, gaps)
    }

    /// The general path over the row; true if a cell failed a check.
    pub(crate) fn general_row(
        &self,
        q: Quantity,
        pencil: &mut pencil::Pencil,
        mass_min: Option<f64>,
        b: &mut RowBuf,
        values: &mut [f64],
        gaps: &mut [f64],
    ) -> bool {
        let (n, nx) = (self.n, values.len());
        let (mfull, kfull) = b.full.split_at_mut(n * n);
        for j in 0..nx {
            let ev = &mut b.ev;
            let ok = if let (Some(mass_min), false) =
                (mass_min, b.c.is_empty() || !self.mass_constant)
            {
                let mut norm2 = 0.0;
                for (p, &(r, s)) in self.pairs.iter().enumerate() {
                    let (c, kv) = (b.c[p * nx + j], b.k[p * nx + j]);
                    kfull[r * n + s] = c;
                    kfull[s * n + r] = c;
                    norm2 += if r == s { kv * kv } else { 2.0 * kv * kv };
                }
                match (n == 3).then(|| super::sym3::eigenvalues(kfull)).flatten() {
                    Some(e3) => ev.copy_from_slice(&e3),
                    None => jacobi_eigenvalues(kfull, n, ev),
                }
                let tol = 64.0 * n as f64 * f64::EPSILON * norm2.sqrt() / mass_min;
                pencil::clean_eigenvalues(ev, tol).is_ok()
            } else {
                for (p, &(r, s)) in self.pairs.iter().enumerate() {
                    for (full, src) in [(&mut *mfull, &b.m), (&mut *kfull, &b.k)] {
                        full[r * n + s] = src[p * nx + j];
                        full[s * n + r] = src[p * nx + j];
                    }
                }
                (self.mass_constant || pencil.set_mass(mfull).is_ok())
                    && pencil.eigenvalues(kfull, ev).is_ok()
            };
            if !ok {
                return true;
            }
            (values[j], gaps[j]) = cell_value(q, [ev[0], ev[1]]);
        }
        false
    }
}

/// The closed form of [`pencil::closed_form`] and the cell rules of
/// [`cell_value`] for arrays, by reciprocals (see the module header); dispatches on the
/// quantity and on whether M varies, so that the loop has no branches.
#[inline(always)]
fn closed_form_kernel(
    q: Quantity,
    mass_min: Option<f64>,
    m: [&[f64]; 3],
    k: [&[f64]; 3],
    values: &mut [f64],
    gaps: &mut [f64],
) -> bool {
    macro_rules! go {
        ($q:expr) => {
            match mass_min {
                Some(mm) => closed_form_loop::<$q, false>(mm, m, k, values, gaps),
                None => closed_form_loop::<$q, true>(1.0, m, k, values, gaps),
            }
        };
    }
    match q {
        Quantity::BeatPeriod => go!(0),
        Quantity::Omega1 => go!(1),
        Quantity::Omega2 => go!(2),
        Quantity::Separation => go!(3),
    }
}

#[inline(always)]
fn closed_form_loop<const Q: u8, const MASS_VARIES: bool>(
    mm: f64,
    m: [&[f64]; 3],
    k: [&[f64]; 3],
    values: &mut [f64],
    gaps: &mut [f64],
) -> bool {
    let mut bad = false;
    let nx = values.len();
    let (m0, m1, m2) = (&m[0][..nx], &m[1][..nx], &m[2][..nx]);
    let (k0, k1, k2) = (&k[0][..nx], &k[1][..nx], &k[2][..nx]);
    let gaps = &mut gaps[..nx];
    // With M constant along the row, 1/det M is computed once.
    let inv_det_m = match (MASS_VARIES, nx) {
        (false, 1..) => 1.0 / (m0[0] * m2[0] - m1[0] * m1[0]),
        _ => 0.0,
    };
    for j in 0..nx {
        let (a11, a12, a22) = (m0[j], m1[j], m2[j]);
        let (c11, c12, c22) = (k0[j], k1[j], k2[j]);
        let a = a11 * a22 - a12 * a12;
        let (mass_min, inv_a) = if MASS_VARIES {
            let half_tr = 0.5 * (a11 + a22);
            let r = (0.25 * (a11 - a22) * (a11 - a22) + a12 * a12).sqrt();
            let hi = half_tr + r;
            let lo = if hi > 0.0 { a / hi } else { half_tr - r };
            bad |= !(lo > 0.0) | !(a11 > 0.0) | (hi / lo > MASS_CONDITION_LIMIT);
            (lo, 1.0 / a)
        } else {
            (mm, inv_det_m)
        };
        let b = a11 * c22 + a22 * c11 - 2.0 * a12 * c12;
        let c = c11 * c22 - c12 * c12;
        let d1 = a11 * c22 - a22 * c11;
        let disc = (d1 * d1 + 4.0 * (a11 * c12 - a12 * c11) * (a22 * c12 - a12 * c22)).max(0.0);
        let qq = 0.5 * (b + disc.sqrt());
        let pos = qq > 0.0;
        // λ₁ = C/q and λ₂ = q/A (Vieta, no cancellation), by reciprocals.
        let l1 = if pos { c * (1.0 / qq) } else { 0.0 };
        let l2 = if pos { qq * inv_a } else { 0.0 };
        // τ₀ = 128·ε·‖K‖_F/λ_min(M), compared squared (no square root).
        let norm2 = c11 * c11 + c12 * c12 + c12 * c12 + c22 * c22;
        let scale = 64.0 * 2.0 * f64::EPSILON / mass_min;
        let tol2 = scale * scale * norm2;
        let (s1, s2) = (l1 * l1 <= tol2, l2 * l2 <= tol2);
        bad |= (l1 < 0.0 && !s1) | l1.is_nan() | (l2 < 0.0 && !s2) | l2.is_nan();
        let l1 = if s1 { 0.0 } else { l1 };
        let l2 = if s2 { 0.0 } else { l2 };
        // The rules of BeatPeriod::from_eigenvalues with one division:
        // Δω = |λ₂ − λ₁|/(ω₁ + ω₂), degenerate when Δω ≤ 1e-9·max ω; with
        // u = 1/(|Δλ|·Σω·ω₂): T_b = 2π·Σω·(Σω·ω₂·u), gap Δω/ω₂ = |Δλ|·(|Δλ|·u).
        let (w1, w2) = (l1.sqrt(), l2.sqrt());
        let sum = w1 + w2;
        let dl = (l2 - l1).abs();
        let degenerate = dl <= DEGENERATE_RELATIVE_GAP * w2.max(w1) * sum;
        let t1 = sum * w2;
        let prod = dl * t1;
        // A product outside the normal range (|λ| beyond ~1e150) sends the
        // row to the per-cell path, which divides directly.
        bad |= !degenerate & !(f64::MIN_POSITIVE..=f64::MAX).contains(&prod);
        let u = 1.0 / prod;
        let inv_dl = t1 * u;
        let gap = dl * (dl * u);
        gaps[j] = if degenerate { 0.0 } else { gap };
        values[j] = match Q {
            0 => {
                if degenerate {
                    f64::INFINITY
                } else {
                    2.0 * std::f64::consts::PI * sum * inv_dl
                }
            }
            1 => w1,
            2 => w2,
            _ => {
                if degenerate {
                    0.0
                } else {
                    w2 * gap
                }
            }
        };
    }
    bad
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn closed_form_avx512(
    q: Quantity,
    mass_min: Option<f64>,
    m: [&[f64]; 3],
    k: [&[f64]; 3],
    values: &mut [f64],
    gaps: &mut [f64],
) -> bool {
    closed_form_kernel(q, mass_min, m, k, values, gaps)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn closed_form_avx2(
    q: Quantity,
    mass_min: Option<f64>,
    m: [&[f64]; 3],
    k: [&[f64]; 3],
    values: &mut [f64],
    gaps: &mut [f64],
) -> bool {
    closed_form_kernel(q, mass_min, m, k, values, gaps)
}
