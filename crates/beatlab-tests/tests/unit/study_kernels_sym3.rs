//! Moved from `crates/beatlab/src/study/kernels/sym3.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::study::kernels::sym3::*;
use beatlab::linalg::small::jacobi_eigenvalues;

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
    let (mut accepted, mut worst, mut worst_jacobi, mut worst_model) = (0, 0.0f64, 0.0f64, 0.0f64);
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
    eprintln!(
        "closed form {worst:e}, Jacobi {worst_jacobi:e} (max relative error, {accepted} accepted)"
    );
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
