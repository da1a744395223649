//! Vectorised per-row kernels of maps: the n = 2 closed form, and the cell
//! rules applied to a row of n = 3 eigenvalues.
//!
//! Both apply, per cell, the rules of [`crate::study::cell`] and of the
//! per-cell path — zero-eigenvalue tolerance τ₀ = 64·n·ε·‖K‖_F/λ_min(M)
//! ([`crate::rules`])
//! (compared squared: no square root), an eigenvalue below −τ₀ or NaN
//! fails the cell, and the beat rules of `BeatPeriod::from_eigenvalues` —
//! but branch-free, so that the loops vectorise; they are compiled for
//! AVX-512 and AVX2 as well and picked at run time (`crate::simd::run!`). A failed cell makes the
//! caller recompute the row cell by cell, which reports the error exactly.
//!
//! Each cell also gives the squared relative gap (Δω/ω₂)², exactly 0 where
//! degenerate (the convention of [`crate::study::cell`]). The rules are
//! called, not restated: τ₀ squared is [`crate::rules::zero_tolerance_squared`]
//! with [`crate::rules::within_zero_tolerance_squared`] /
//! [`crate::rules::exceeds_zero_tolerance_squared`], the degeneracy test the
//! division-free forms of [`crate::modal::is_degenerate`]
//! ([`crate::modal::is_degenerate_eigen_gap`], [`crate::modal::is_degenerate_squared`]),
//! the mass rule [`crate::rules::exceeds_mass_condition`]; the tests of the
//! engine hold the kernels to the per-cell path.
//!
//! The loops are bound by the divider (square roots and divisions), so they
//! trade divisions for multiplications by reciprocals. With A = det M,
//! C = det K, D = B² − 4AC (in its cancellation-free form) and
//! q = (B + √D)/2, the n = 2 beat period forms no eigenvalue: with
//! P = B + 2√(AC) = A·(ω₁ + ω₂)² and D = A²·(λ₂ − λ₁)²,
//!
//! ```text
//! T_b² = (2π)²·A·P/D,   (Δω/ω₂)² = D/(P·q),   both from u = 1/(D·P·q),
//! degenerate ⇔ D ≤ (1e-9)²·P·q   (Δω ≤ 1e-9·ω₂),
//! ```
//!
//! so one division and three square roots per cell; λ₂ − λ₁ = √D/A carries
//! no cancellation, which makes it more accurate near coalescence than the
//! difference of the two eigenvalues (on the paper's map it differs from
//! that by up to 2.2e-13, at T_b ≈ 278 s, and is the closer to the exact
//! value). The checks of λ₁ = C/q and λ₂ = q/A are made without dividing;
//! a zero eigenvalue within τ₀ (a rigid-body mode) fails the cell, and the
//! per-cell path cleans it. The other quantities (ω₁, ω₂, Δω) and the n = 3
//! rules use λ₁ = C·(1/q), λ₂ = q·(1/A) and, with u = 1/(|Δλ|·Σω·ω₂),
//!
//! ```text
//! Δω/ω₂ = |Δλ|·(|Δλ|·u),   Σω = ω₁ + ω₂, Δλ = λ₂ − λ₁,
//! degenerate ⇔ |Δλ| ≤ 1e-9·max(ω₁, ω₂)·Σω   (Δω ≤ 1e-9·max ω, as Δω = |Δλ|/Σω).
//! ```
//!
//! The results differ from the per-cell path's direct divisions by a few
//! ulps (more near coalescence, where T_b itself is ill-conditioned). Where
//! an intermediate product (D·P·q, |Δλ|·Σω·ω₂) leaves the normal range
//! (|λ| beyond about 1e±150) the cell fails and the per-cell path divides
//! directly.

use crate::modal::{is_degenerate_eigen_gap, is_degenerate_squared};
use crate::rules::{
    exceeds_mass_condition, exceeds_zero_tolerance_squared, within_zero_tolerance_squared,
    zero_tolerance_squared,
};
use crate::study::cell::{Quantity, DEGENERATE_GAP};

/// The n = 2 closed form over a row: M and K as upper entries (11, 12, 22)
/// per cell. `mass_min`: λ_min(M) when M is constant along the row (else it
/// is checked per cell). True if a cell failed.
pub(crate) fn closed_form_row(
    q: Quantity,
    mass_min: Option<f64>,
    m: [&[f64]; 3],
    k: [&[f64]; 3],
    values: &mut [f64],
    gaps: &mut [f64],
) -> bool {
    crate::simd::run!(closed_form_kernel(q, mass_min, m, k, values, gaps))
}

/// The cell rules over a row of n = 3 eigenvalues `ev` (ascending, per
/// cell), with ‖K‖²_F per cell (`knorm2`) for τ₀ and λ_min(M) = `mass_min`.
/// True if a cell failed.
pub(crate) fn three_dof_row(
    q: Quantity,
    mass_min: f64,
    knorm2: &[f64],
    ev: [&[f64]; 3],
    values: &mut [f64],
    gaps: &mut [f64],
) -> bool {
    crate::simd::run!(three_dof_kernel(q, mass_min, knorm2, ev, values, gaps))
}

/// Dispatches on the quantity, so that the loops have no branches.
macro_rules! by_quantity {
    ($q:expr, $f:ident::<_ $(, $c:tt)*>($($arg:expr),*)) => {
        match $q {
            // A damped quantity's cells keep the undamped T_b's gap (`Quantity::kernel`).
            Quantity::BeatPeriod
            | Quantity::Zeta1
            | Quantity::Zeta2
            | Quantity::DampedBeatPeriod => $f::<0 $(, $c)*>($($arg),*),
            // A frequency in Hz is its angular kernel's (converted by the engine).
            Quantity::Omega1 | Quantity::Frequency1 => $f::<1 $(, $c)*>($($arg),*),
            Quantity::Omega2 | Quantity::Frequency2 => $f::<2 $(, $c)*>($($arg),*),
            Quantity::Separation | Quantity::BeatFrequency => $f::<3 $(, $c)*>($($arg),*),
        }
    };
}

#[inline(always)]
fn closed_form_kernel(
    q: Quantity,
    mass_min: Option<f64>,
    m: [&[f64]; 3],
    k: [&[f64]; 3],
    values: &mut [f64],
    gaps: &mut [f64],
) -> bool {
    match mass_min {
        Some(mm) => by_quantity!(q, closed_form_loop::<_, false>(mm, m, k, values, gaps)),
        None => by_quantity!(q, closed_form_loop::<_, true>(1.0, m, k, values, gaps)),
    }
}

#[inline(always)]
fn three_dof_kernel(
    q: Quantity,
    mass_min: f64,
    knorm2: &[f64],
    ev: [&[f64]; 3],
    values: &mut [f64],
    gaps: &mut [f64],
) -> bool {
    by_quantity!(q, three_dof_loop::<_>(mass_min, knorm2, ev, values, gaps))
}

/// The cell's (value, squared relative gap (Δω/ω₂)², failed) from its two
/// lowest eigenvalues (rad²/s²), given τ₀² (see the module docs).
#[inline(always)]
fn beat_cell<const Q: u8>(l1: f64, l2: f64, tol2: f64) -> (f64, f64, bool) {
    let (s1, s2) = (
        within_zero_tolerance_squared(l1, tol2),
        within_zero_tolerance_squared(l2, tol2),
    );
    let bad = (l1 < 0.0 && !s1) | l1.is_nan() | (l2 < 0.0 && !s2) | l2.is_nan();
    let l1 = if s1 { 0.0 } else { l1 };
    let l2 = if s2 { 0.0 } else { l2 };
    let (w1, w2) = (l1.sqrt(), l2.sqrt());
    let sum = w1 + w2;
    let dl = (l2 - l1).abs();
    let degenerate = is_degenerate_eigen_gap(dl, w1, w2, sum);
    let t1 = sum * w2;
    let prod = dl * t1;
    let bad = bad | (!degenerate & !(f64::MIN_POSITIVE..=f64::MAX).contains(&prod));
    let u = 1.0 / prod;
    let gap = dl * (dl * u);
    let value = match Q {
        0 if degenerate => f64::INFINITY,
        0 => 2.0 * std::f64::consts::PI * sum * (t1 * u),
        1 => w1,
        2 => w2,
        _ if degenerate => 0.0,
        _ => w2 * gap,
    };
    (
        value,
        if degenerate {
            DEGENERATE_GAP
        } else {
            gap * gap
        },
        bad,
    )
}

/// T_b and (Δω/ω₂)² of an n = 2 cell with one division and no eigenvalue
/// formed (see the module docs), and whether the cell fails: a zero
/// eigenvalue within τ₀ (a rigid-body mode; the per-cell path cleans it), a
/// negative one, NaN, or |D|·P·q outside the normal range.
#[inline(always)]
fn beat_period_cell(
    a: f64,
    b: f64,
    c: f64,
    disc: f64,
    qq: f64,
    inv_a: f64,
    tol2: f64,
) -> (f64, f64, bool) {
    // λ₁ = C/q, λ₂ = q/A: their checks without dividing (q > 0, A > 0).
    let (qq2, l2) = (qq * qq, qq * inv_a);
    let bad = !(qq > 0.0)
        | !exceeds_zero_tolerance_squared(c, qq2, tol2)
        | (c < 0.0)
        | !exceeds_zero_tolerance_squared(l2, 1.0, tol2);
    // P = B + 2√(AC) = A(ω₁ + ω₂)²; D = A²(λ₂ − λ₁)².
    let p = b + 2.0 * (a * c).max(0.0).sqrt();
    let prod = disc * p * qq;
    let degenerate = is_degenerate_squared(disc, p, qq);
    let bad = bad | (!degenerate & !(f64::MIN_POSITIVE..=f64::MAX).contains(&prod));
    let inv = 1.0 / prod;
    // T_b² = (2π)²·A·P/D and (Δω/ω₂)² = D/(P·q).
    let tb = 2.0 * std::f64::consts::PI * (a * p * p * qq * inv).sqrt();
    if degenerate {
        (f64::INFINITY, DEGENERATE_GAP, bad)
    } else {
        (tb, disc * disc * inv, bad)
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
            bad |= !(lo > 0.0) | !(a11 > 0.0) | exceeds_mass_condition(lo, hi);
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
        let norm2 = c11 * c11 + c12 * c12 + c12 * c12 + c22 * c22;
        let tol2 = zero_tolerance_squared(2, mass_min, norm2);
        if Q == 0 {
            let (value, gap2, failed) = beat_period_cell(a, b, c, disc, qq, inv_a, tol2);
            bad |= failed;
            (values[j], gaps[j]) = (value, gap2);
            continue;
        }
        // λ₁ = C/q and λ₂ = q/A (Vieta, no cancellation), by reciprocals.
        let l1 = if pos { c * (1.0 / qq) } else { 0.0 };
        let l2 = if pos { qq * inv_a } else { 0.0 };
        let (value, gap, failed) = beat_cell::<Q>(l1, l2, tol2);
        bad |= failed;
        (values[j], gaps[j]) = (value, gap);
    }
    bad
}

#[inline(always)]
fn three_dof_loop<const Q: u8>(
    mass_min: f64,
    knorm2: &[f64],
    ev: [&[f64]; 3],
    values: &mut [f64],
    gaps: &mut [f64],
) -> bool {
    let mut bad = false;
    let nx = values.len();
    let knorm2 = &knorm2[..nx];
    let ev = ev.map(|v| &v[..nx]);
    let gaps = &mut gaps[..nx];
    for j in 0..nx {
        let tol2 = zero_tolerance_squared(3, mass_min, knorm2[j]);
        let l3 = ev[2][j];
        bad |= (l3 < 0.0 && !within_zero_tolerance_squared(l3, tol2)) | l3.is_nan();
        let (value, gap, failed) = beat_cell::<Q>(ev[0][j], ev[1][j], tol2);
        bad |= failed;
        (values[j], gaps[j]) = (value, gap);
    }
    bad
}
