//! Eigenvalues of a symmetric 3 × 3 matrix in closed form, for maps of
//! 3-DOF models (the reduced matrix C = L⁻¹ K L⁻ᵀ at every cell).
//!
//! With C scaled by a power of two (exact) so that its largest entry is in
//! [1, 2), m = tr C / 3, B = C − m I, p = ‖B‖²_F / 6 and r = det(B/√p)/2 =
//! cos 3φ, the eigenvalues are (Smith 1961, with atan2 instead of acos)
//!
//! ```text
//! φ = atan2(√((1 − r)(1 + r)), r) / 3,      0 ≤ φ ≤ π/3
//! λ_max = m + 2√p cos φ
//! λ_min = m − √p (cos φ + √3 sin φ)
//! λ_mid = m − √p (cos φ − √3 sin φ)
//! ```
//!
//! The formula's error grows as the eigenvalues meet (φ is ill-determined
//! near 0 and π/3) and as λ_min becomes small against λ_max (it keeps only
//! absolute accuracy): measured on random matrices of known spectrum, its
//! relative error is at most about 0.6·ε·λ_max²/(λ_min·gap_min).
//! So [`eigenvalues`] declines (returns `None`) unless
//! λ_min·gap_min ≥ [`ACCEPT`]·λ_max², and the caller uses the Jacobi kernel.
//!
//! The evaluation is branch-free and call-free (polynomial arctangent and
//! sine/cosine from [`super::trig`], r never formed, one division), so that
//! [`eigenvalues_row`] vectorises over the cells of a map row.

/// The closed form accepts only where (λ_min/λ_max)·(gap_min/λ_max) is at
/// least this; its relative error is then below 0.6ε/ACCEPT ≈ 1.3e-13
/// (the measured constant 0.6, see the tests) — where a backward-stable
/// solver such as Jacobi guarantees about ε·λ_max/λ_min.
pub(crate) const ACCEPT: f64 = 1e-3;

/// Ascending eigenvalues of the symmetric matrix `a` (row-major 3 × 3, only
/// the upper triangle is read), or `None` where the closed form would lose
/// accuracy (see the module docs), for a zero, subnormal or non-finite
/// matrix, and for one that is not positive definite.
#[inline]
pub(crate) fn eigenvalues(a: &[f64]) -> Option<[f64; 3]> {
    let (ev, ok) = accepted([a[0], a[1], a[2], a[4], a[5], a[8]]);
    ok.then_some(ev)
}

/// [`eigenvalues`] of every cell of a row given as the upper entries
/// (00, 01, 02, 11, 12, 22) in separate arrays: ascending eigenvalues into
/// `out[0..3][j]` and whether the closed form accepted cell j into `ok[j]`
/// (where it did not, `out` holds unspecified values). The loop has no
/// branches and no calls, so it vectorises; it is compiled for AVX-512 and
/// AVX2 as well and picked at run time. Results equal [`eigenvalues`]'s.
///
/// # Panics
/// If the slices are shorter than `ok`.
pub(crate) fn eigenvalues_row(c: [&[f64]; 6], out: [&mut [f64]; 3], ok: &mut [bool]) {
    crate::simd::run!(row_kernel(c, out, ok))
}

#[inline(always)]
fn row_kernel(c: [&[f64]; 6], out: [&mut [f64]; 3], ok: &mut [bool]) {
    let nx = ok.len();
    let c = c.map(|v| &v[..nx]);
    let [lo, mid, hi] = out;
    let (lo, mid, hi) = (&mut lo[..nx], &mut mid[..nx], &mut hi[..nx]);
    for j in 0..nx {
        let (ev, good) = accepted([c[0][j], c[1][j], c[2][j], c[3][j], c[4][j], c[5][j]]);
        (lo[j], mid[j], hi[j], ok[j]) = (ev[0], ev[1], ev[2], good);
    }
}

/// The closed form and its acceptance test (module docs), branch-free.
#[inline(always)]
fn accepted(a: [f64; 6]) -> ([f64; 3], bool) {
    let ([lo, mid, hi], s, formed) = closed_form_scaled(a);
    // In the scaled units (hi ≈ 1 … 6): no overflow, and no division.
    let gap = (mid - lo).min(hi - mid);
    let ok = formed & (hi > 0.0) & (lo > 0.0) & (gap > 0.0) & (lo * gap >= ACCEPT * hi * hi);
    ([lo * s, mid * s, hi * s], ok)
}

/// The closed form on the upper entries (00, 01, 02, 11, 12, 22), and
/// whether it could be formed (false for a zero, subnormal or non-finite
/// matrix, or one with three equal eigenvalues).
#[cfg(test)]
fn closed_form(a: [f64; 6]) -> ([f64; 3], bool) {
    let ([lo, mid, hi], s, formed) = closed_form_scaled(a);
    ([lo * s, mid * s, hi * s], formed)
}

/// The eigenvalues of C/s, the power of two s, and whether the closed form
/// could be formed. Branch-free, with one division: the trigonometry is
/// [`super::trig`]'s, θ = atan2(√(1 − r²), r) is taken through the half
/// angle, θ = 2·atan(√(1 − r²)/(1 + r)) for r ≥ 0 and π − 2·atan(√(1 − r²)/(1 − r))
/// otherwise, without forming r (see below) and with the arctangent's
/// reduction folded into the same division; 1/s is formed from the
/// exponent bits, and the divisions by 3 and 6 are multiplications.
#[inline(always)]
fn closed_form_scaled(a: [f64; 6]) -> ([f64; 3], f64, bool) {
    const EXP: u64 = 0x7ff0_0000_0000_0000;
    // Scale by the power of two at or below the largest entry (exact), so
    // that nothing below over- or underflows whatever the units.
    let big = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let bits = big.to_bits() & EXP;
    // Normal, and not above 2^1022 (so that 1/s is normal too).
    let formed = (big >= f64::MIN_POSITIVE) & (bits < (2046 << 52));
    let s = f64::from_bits(bits);
    let inv_s = f64::from_bits(((2046 << 52) - bits.min(2045 << 52)) & EXP);
    let [a00, a01, a02, a11, a12, a22] = a.map(|v| v * inv_s);
    let m = (a00 + a11 + a22) * (1.0 / 3.0);
    let (b00, b11, b22) = (a00 - m, a11 - m, a22 - m);
    let off = a01 * a01 + a02 * a02 + a12 * a12;
    let p = (b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * off) * (1.0 / 6.0);
    let formed = formed & (p > 0.0);
    let det = b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02)
        + a02 * (a01 * a12 - b11 * a02);
    let sp = p.sqrt();
    // r = det(B/√p)/2 = cos 3φ is never formed: with h = det/2 and P = p^{3/2},
    // atan2(√(1 − r²), r) = atan2(√((P − |h|)(P + |h|)), h), and through the
    // half angle its tangent is √((P − |h|)(P + |h|))/(P + |h|) for h ≥ 0.
    // (P − |h| < 0 by rounding is clamped, like |r| > 1.)
    let (h, pp) = (0.5 * det, p * sp);
    let w = pp + h.abs();
    let y = ((pp - h.abs()).max(0.0) * w).sqrt();
    let half = super::trig::atan_ratio(y, w);
    let theta = if h >= 0.0 {
        2.0 * half
    } else {
        std::f64::consts::PI - 2.0 * half
    };
    let (sn, c) = super::trig::sin_cos_third(theta * (1.0 / 3.0));
    let r3s = 3f64.sqrt() * sn;
    let hi = m + 2.0 * sp * c;
    let lo = m - sp * (c + r3s);
    let mid = m - sp * (c - r3s);
    ([lo, mid, hi], s, formed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::small::jacobi_eigenvalues;

    /// A deterministic generator (SplitMix64) for test matrices.
    fn rng(seed: &mut u64) -> f64 {
        *seed = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = *seed;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Q diag(λ) Qᵀ with a random rotation Q.
    fn matrix(lam: [f64; 3], seed: &mut u64) -> Vec<f64> {
        let mut v: Vec<[f64; 3]> = Vec::new();
        while v.len() < 3 {
            let mut x = [rng(seed) - 0.5, rng(seed) - 0.5, rng(seed) - 0.5];
            for u in &v {
                let d: f64 = (0..3).map(|i| x[i] * u[i]).sum();
                for i in 0..3 {
                    x[i] -= d * u[i];
                }
            }
            let n = x.iter().map(|t| t * t).sum::<f64>().sqrt();
            if n > 1e-3 {
                v.push(x.map(|t| t / n));
            }
        }
        let mut a = vec![0.0; 9];
        for i in 0..3 {
            for j in 0..3 {
                a[i * 3 + j] = (0..3).map(|k| v[k][i] * lam[k] * v[k][j]).sum();
            }
        }
        a
    }

    /// Sorted spectrum [l, m, 1]·scale with l and the gaps log-uniform down
    /// to 1e-5 (so that the corner where both are small is sampled densely).
    fn spectrum(seed: &mut u64, scale: f64) -> [f64; 3] {
        let l = 10f64.powf(-5.0 * rng(seed));
        let g = (1.0 - l) * 10f64.powf(-5.0 * rng(seed));
        let m = if rng(seed) < 0.5 { l + g } else { 1.0 - g };
        [l * scale, m.clamp(l, 1.0) * scale, scale]
    }

    /// Where it accepts, the closed form is accurate to 2e-13 relative, at
    /// any scale; where it declines, λ_min·gap_min < ACCEPT·λ_max² indeed. Also
    /// checks the error model of the module docs: err ≲ 0.6ε·λ_max²/(λ_min·gap).
    #[test]
    fn accurate_where_it_accepts_at_any_scale() {
        let mut seed = 7;
        let (mut accepted, mut worst, mut worst_jacobi, mut worst_model) =
            (0, 0.0f64, 0.0f64, 0.0f64);
        for k in 0..40_000 {
            let scale = 10f64.powf(500.0 * rng(&mut seed) - 250.0);
            let lam = spectrum(&mut seed, scale);
            if lam[1] == lam[0] || lam[1] == lam[2] {
                continue;
            }
            let a = matrix(lam, &mut seed);
            let rel = |ev: [f64; 3]| {
                (0..3)
                    .map(|i| ((ev[i] - lam[i]) / lam[i]).abs())
                    .fold(0.0, f64::max)
            };
            let gap = (lam[1] - lam[0]).min(lam[2] - lam[1]);
            let product = (lam[0] / lam[2]) * (gap / lam[2]);
            if let ([lo, mid, hi], true) = closed_form([a[0], a[1], a[2], a[4], a[5], a[8]]) {
                let ev = [lo, mid, hi];
                // The error model (skipping the cases the matrix's own
                // rounding, ε/l relative, dominates).
                if product > 1e-8 {
                    worst_model = worst_model.max(rel(ev) * product / f64::EPSILON);
                }
            }
            match eigenvalues(&a) {
                Some(ev) => {
                    accepted += 1;
                    worst = worst.max(rel(ev));
                    if k % 4 == 0 {
                        let (mut full, mut jac) = (a.clone(), [0.0; 3]);
                        jacobi_eigenvalues(&mut full, 3, &mut jac).unwrap();
                        worst_jacobi = worst_jacobi.max(rel(jac));
                    }
                    assert!(rel(ev) < 2e-13, "{lam:?}: {ev:?} ({:e})", rel(ev));
                }
                None => assert!(
                    product < 1.01 * ACCEPT,
                    "{lam:?} declined (product {product:e})"
                ),
            }
        }
        eprintln!("accepted {accepted}: worst {worst:e} (Jacobi {worst_jacobi:e}); error·product/ε ≤ {worst_model:.1}");
        assert!(accepted > 1_000, "accepted only {accepted}");
        assert!(worst_model < 2.0, "error model constant {worst_model}");
    }

    #[test]
    fn agrees_with_jacobi_where_it_accepts() {
        let mut seed = 7;
        let mut accepted = 0;
        let (mut worst, mut worst_jacobi) = (0.0f64, 0.0f64);
        for _ in 0..20_000 {
            let scale = 10f64.powf(6.0 * rng(&mut seed) - 3.0);
            let mut lam = [rng(&mut seed), rng(&mut seed), rng(&mut seed)].map(|t| scale * t);
            lam.sort_by(f64::total_cmp);
            let a = matrix(lam, &mut seed);
            let mut full = a.clone();
            let mut jac = [0.0; 3];
            jacobi_eigenvalues(&mut full, 3, &mut jac).unwrap();
            if let Some(ev) = eigenvalues(&a) {
                accepted += 1;
                for k in 0..3 {
                    // Against the eigenvalues the matrix was built from.
                    let rel = (ev[k] - lam[k]).abs() / lam[k];
                    let rel_jacobi = (jac[k] - lam[k]).abs() / lam[k];
                    worst = worst.max(rel);
                    worst_jacobi = worst_jacobi.max(rel_jacobi);
                    assert!(rel < 1e-12, "λ{k}: {} vs {} ({rel:e})", ev[k], lam[k]);
                }
            } else {
                let (lo, hi) = (jac[0], jac[2]);
                let gap = (jac[1] - jac[0]).min(jac[2] - jac[1]);
                assert!(lo * gap < 1.01 * ACCEPT * hi * hi, "{jac:?} declined");
            }
        }
        assert!(accepted > 5_000, "accepted only {accepted}");
        // Where it accepts, the closed form is within a small factor of Jacobi.
        assert!(
            worst < 50.0 * worst_jacobi.max(f64::EPSILON),
            "{worst:e} vs Jacobi {worst_jacobi:e}"
        );
        eprintln!("closed form {worst:e}, Jacobi {worst_jacobi:e} (max relative error, {accepted} accepted)");
    }

    /// The row kernel (vectorised, AVX-512/AVX2) gives the scalar results
    /// bit for bit, including which cells it declines.
    #[test]
    fn row_kernel_equals_the_scalar_closed_form() {
        let mut seed = 5;
        let cells: Vec<Vec<f64>> = (0..1003)
            .map(|k| {
                let lam = match k % 3 {
                    0 => {
                        let scale = 10f64.powf(20.0 * rng(&mut seed) - 10.0);
                        spectrum(&mut seed, scale)
                    }
                    1 => [1.0, 1.0 + 1e-7, 2.0],
                    _ => [rng(&mut seed), 1.0 + rng(&mut seed), 2.5],
                };
                matrix(lam, &mut seed)
            })
            .collect();
        let upper = [0, 1, 2, 4, 5, 8];
        let cols: Vec<Vec<f64>> = upper
            .iter()
            .map(|&e| cells.iter().map(|a| a[e]).collect())
            .collect();
        let n = cells.len();
        let (mut lo, mut mid, mut hi, mut ok) =
            (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![false; n]);
        eigenvalues_row(
            std::array::from_fn(|p| cols[p].as_slice()),
            [&mut lo, &mut mid, &mut hi],
            &mut ok,
        );
        let mut declined = 0;
        for (j, a) in cells.iter().enumerate() {
            match eigenvalues(a) {
                Some(ev) => {
                    assert!(ok[j], "cell {j}");
                    for (got, want) in [lo[j], mid[j], hi[j]].iter().zip(ev) {
                        assert_eq!(got.to_bits(), want.to_bits(), "cell {j}");
                    }
                }
                None => {
                    declined += 1;
                    assert!(!ok[j], "cell {j}");
                }
            }
        }
        assert!(declined > 300 && declined < n, "declined {declined}");
    }

    #[test]
    fn declines_near_coalescence_and_stiff_spectra() {
        let mut seed = 11;
        for lam in [
            [1.0, 1.0 + 1e-6, 3.0],
            [1.0, 2.0, 2.0],
            [1e-6, 1.0, 2.0],
            [2.0, 2.0, 2.0],
        ] {
            assert!(eigenvalues(&matrix(lam, &mut seed)).is_none(), "{lam:?}");
        }
        // Zero, NaN, infinite, subnormal, indefinite and negative definite.
        let nan = f64::NAN;
        for a in [
            [0.0; 9],
            [nan, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0],
            [f64::INFINITY, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0],
            [1e-310, 0.0, 0.0, 0.0, 2e-310, 0.0, 0.0, 0.0, 3e-310],
            [-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0],
            [-3.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -2.0],
        ] {
            assert!(eigenvalues(&a).is_none(), "{a:?}");
        }
        // Where p³ and q² would overflow or underflow unscaled (the review's
        // cases): accurate.
        for scale in [1e-150, 3e-54, 1e51, 1e150, 1e300] {
            let lam = [scale, 3.0 * scale, 3.5 * scale];
            let ev = eigenvalues(&matrix(lam, &mut seed)).unwrap();
            for i in 0..3 {
                assert!(
                    ((ev[i] - lam[i]) / lam[i]).abs() < 1e-13,
                    "{scale:e}: {ev:?}"
                );
            }
        }
        // Diagonal with distinct entries: exact.
        let ev = eigenvalues(&[3.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0]).unwrap();
        for (e, want) in ev.iter().zip([1.0, 2.0, 3.0]) {
            assert!((e - want).abs() < 4.0 * f64::EPSILON * 3.0, "{ev:?}");
        }
    }
}
