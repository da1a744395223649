//! Eigenvalues of a symmetric 3 × 3 matrix in closed form, for maps of
//! 3-DOF models (the reduced matrix C = L⁻¹ K L⁻ᵀ at every cell).
//!
//! With m = tr C / 3, B = C − m I, p = ‖B‖²_F / 6 and q = det B / 2, the
//! eigenvalues are (Smith 1961, with atan2 instead of acos for accuracy)
//!
//! ```text
//! φ = atan2(√(p³ − q²), q) / 3,      0 ≤ φ ≤ π/3
//! λ_max = m + 2√p cos φ
//! λ_min = m − √p (cos φ + √3 sin φ)
//! λ_mid = m − √p (cos φ − √3 sin φ)
//! ```
//!
//! The formula's absolute error is a few ε‖C‖ when the eigenvalues are well
//! apart, but it grows like ε‖C‖/gap as two of them meet, and a small λ_min
//! keeps only the absolute accuracy. So [`eigenvalues`] declines (returns
//! `None`) unless every gap and λ_min itself exceed [`ACCEPT`]·λ_max; the
//! caller then uses the Jacobi kernel. Where it accepts, its relative error
//! is below 1e-12 (tested on random matrices of known spectrum, within a small
//! factor of the Jacobi kernel's).

/// Relative size of λ_min and of each gap (to λ_max) below which the closed
/// form declines.
pub(crate) const ACCEPT: f64 = 1e-3;

/// Ascending eigenvalues of the symmetric matrix `a` (row-major 3 × 3, only
/// the upper triangle is read), or `None` where the closed form would lose
/// accuracy (see the module docs).
#[inline]
pub(crate) fn eigenvalues(a: &[f64]) -> Option<[f64; 3]> {
    let (a00, a01, a02, a11, a12, a22) = (a[0], a[1], a[2], a[4], a[5], a[8]);
    let m = (a00 + a11 + a22) / 3.0;
    let (b00, b11, b22) = (a00 - m, a11 - m, a22 - m);
    let off = a01 * a01 + a02 * a02 + a12 * a12;
    let p = (b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * off) / 6.0;
    if !(p > 0.0) {
        return None;
    }
    let det = b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02)
        + a02 * (a01 * a12 - b11 * a02);
    let q = 0.5 * det;
    let sp = p.sqrt();
    let disc = (p * p * p - q * q).max(0.0);
    let phi = disc.sqrt().atan2(q) / 3.0;
    let (s, c) = phi.sin_cos();
    let r3s = 3f64.sqrt() * s;
    let hi = m + 2.0 * sp * c;
    let lo = m - sp * (c + r3s);
    let mid = m - sp * (c - r3s);
    let tol = ACCEPT * hi;
    let ok = hi > 0.0 && lo > tol && mid - lo > tol && hi - mid > tol;
    ok.then_some([lo, mid, hi])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::pencil::jacobi_eigenvalues;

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
            jacobi_eigenvalues(&mut full, 3, &mut jac);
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
                assert!(
                    lo < 1.01 * ACCEPT * hi || gap < 1.01 * ACCEPT * hi,
                    "{jac:?} declined"
                );
            }
        }
        assert!(accepted > 10_000, "accepted only {accepted}");
        // Where it accepts, the closed form is within a small factor of Jacobi.
        assert!(
            worst < 50.0 * worst_jacobi.max(f64::EPSILON),
            "{worst:e} vs Jacobi {worst_jacobi:e}"
        );
        eprintln!("closed form {worst:e}, Jacobi {worst_jacobi:e} (max relative error, {accepted} accepted)");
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
        // Diagonal with distinct entries: exact.
        let ev = eigenvalues(&[3.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0]).unwrap();
        for (e, want) in ev.iter().zip([1.0, 2.0, 3.0]) {
            assert!((e - want).abs() < 4.0 * f64::EPSILON * 3.0, "{ev:?}");
        }
    }
}
