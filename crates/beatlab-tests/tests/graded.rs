//! Graded pencils (mass or stiffness ratios 1e4 … 1e12, n = 2, 5, 6): every
//! eigenvalue to 1e-12 relative against 50-digit references, and refusal of
//! pencils whose small eigenvalue the data do not determine. The cases the
//! fixture marks `well_determined: false` (alternating stiff and soft springs,
//! whose K entries hi + lo keep lo only to ε·hi/lo) must be certified within
//! their bound (≤ 1e-8) or refused by the relative-accuracy check.
//!
//! The references are `tests/fixtures/graded.json`, written by
//! `tools/graded_reference.py` (mpmath, 50 digits; Cholesky reduction +
//! eigsy, checked against eig of M⁻¹K). Regenerate with
//! `python3 tools/graded_reference.py` (mpmath: `pip install mpmath`).

use beatlab::error::{Error, NumericError};
use beatlab::linalg::Matrix;
use beatlab::modal::ModalAnalysis;
use serde_json::Value;

fn matrix(v: &Value) -> Matrix {
    let rows: Vec<Vec<f64>> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_str().unwrap().parse().unwrap())
                .collect()
        })
        .collect();
    Matrix::from_rows(&rows)
}

#[test]
fn graded_pencils_are_right_to_1e_12_relative() {
    let text = include_str!("fixtures/graded.json");
    let fixture: Value = serde_json::from_str(text).unwrap();
    let cases = fixture["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 26);
    let mut worst = 0.0f64;
    for case in cases {
        let name = case["name"].as_str().unwrap();
        let (m, k) = (matrix(&case["mass"]), matrix(&case["stiffness"]));
        let determined = case["well_determined"].as_bool().unwrap();
        let a = match ModalAnalysis::from_matrices(&m, &k) {
            Ok(a) => a,
            Err(Error::Numeric(NumericError::RelativeAccuracy { index, bound, .. }))
                if !determined =>
            {
                println!("{name}: refused (mode {index}, bound {bound:.2e})");
                continue;
            }
            Err(e) => panic!("{name}: refused: {e}"),
        };
        let reference: Vec<f64> = case["eigenvalues"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap().parse().unwrap())
            .collect();
        assert_eq!(a.modes.len(), reference.len(), "{name}");
        let mut case_worst = 0.0f64;
        for (mode, &want) in a.modes.iter().zip(&reference) {
            assert!(
                !mode.rigid_body,
                "{name}: mode {} declared rigid",
                mode.index
            );
            let err = ((mode.eigenvalue - want) / want).abs();
            case_worst = case_worst.max(err);
            assert!(
                err <= if determined { 1e-12 } else { 1e-8 },
                "{name}: mode {}: {} vs {want} (relative error {err:.2e})",
                mode.index,
                mode.eigenvalue
            );
            // The certified bound holds and is what the check accepted.
            let b = a.relative_accuracy[mode.index - 1].unwrap();
            // (b bounds the error of k̂² against the exact eigenvalue; the
            // reference is that rounded to binary64, hence the ε.)
            assert!(
                err <= b + f64::EPSILON && b <= 1e-8,
                "{name}: mode {}: error {err:e}, bound {b:e}",
                mode.index
            );
        }
        println!("{name}: max relative error {case_worst:.2e}");
        if determined {
            worst = worst.max(case_worst);
        }
    }
    println!("worst relative error over the well-determined cases: {worst:.2e}");
}

#[track_caller]
fn refused_mode(m: &[Vec<f64>], k: &[Vec<f64>]) -> (usize, f64, f64) {
    let e = ModalAnalysis::from_matrices(&Matrix::from_rows(m), &Matrix::from_rows(k)).unwrap_err();
    let text = e.to_string();
    match e {
        Error::Numeric(NumericError::RelativeAccuracy {
            index,
            eigenvalue,
            bound,
            limit,
        }) => {
            assert!(bound > limit, "{text}");
            assert!(text.contains(&format!("mode {index}")), "{text}");
            assert!(text.contains("cannot be guaranteed"), "{text}");
            (index, eigenvalue, bound)
        }
        other => panic!("expected a relative-accuracy refusal, got {other}"),
    }
}

/// The smaller eigenvalue of the stored symmetric 2 × 2 `k` to a few ulps:
/// det = k₁₁k₂₂ − k₁₂² from error-free products (the difference of the two
/// leading parts is exact, Sterbenz, when det cancels), λ₁ = det/λ₂.
fn small_eigenvalue_2x2(k: &[Vec<f64>]) -> f64 {
    let two_product = |a: f64, b: f64| {
        let p = a * b;
        (p, a.mul_add(b, -p))
    };
    let (p1, e1) = two_product(k[0][0], k[1][1]);
    let (p2, e2) = two_product(k[0][1], k[0][1]);
    let det = (p1 - p2) + (e1 - e2);
    let (t, d) = (k[0][0] + k[1][1], k[0][0] - k[1][1]);
    let large = 0.5 * (t + (d * d + 4.0 * k[0][1] * k[0][1]).sqrt());
    det / large
}

/// K = R(θ) diag(2, 2·10⁻¹¹) R(θ)ᵀ formed in floating point: λ₁ ≈ 1e-11
/// is set by cancellation in every scaling. A backward-stable solver may
/// miss it by ~ε‖K‖/λ₁ ≈ 1e-5 relative (faer's tridiagonal QR: 6.9e-6);
/// the cyclic Jacobi of the small path misses the stored K's λ₁ by 4.3e-8,
/// still more than the 1e-8 a certified mode must meet.
fn cancelling_stiffness(d: [f64; 2]) -> Vec<Vec<f64>> {
    let (s, c) = 0.3f64.sin_cos();
    let (a, b) = (2.0, 2e-11);
    let k = [
        [c * c * a + s * s * b, c * s * (a - b)],
        [c * s * (a - b), s * s * a + c * c * b],
    ];
    (0..2)
        .map(|i| (0..2).map(|j| d[i] * k[i][j] * d[j]).collect())
        .collect()
}

#[test]
fn an_eigenvalue_set_by_cancellation_is_refused_naming_the_mode() {
    let eye = [vec![1.0, 0.0], vec![0.0, 1.0]];
    let k = cancelling_stiffness([1.0, 1.0]);
    let (index, eigenvalue, bound) = refused_mode(&eye, &k);
    assert_eq!(index, 1);
    // The refusal is honest: the bound covers the computed eigenvalue's
    // true error against the stored K's λ₁ (and is not loose by more than
    // a factor 10 here).
    let exact = small_eigenvalue_2x2(&k);
    let error = ((eigenvalue - exact) / exact).abs();
    assert!(
        error <= bound && bound <= 10.0 * error.max(1e-8),
        "error {error:e}, bound {bound:e}"
    );
    // The same block scaled by 1e6 (λ ≈ 2e-5, 2e6) next to an uncoupled
    // coordinate with k = 1e-6 (λ = 1e-6): diag(K) spans 1e12, so the scaled
    // path runs; mode 1 is certified, mode 2 refused — scaling cannot create
    // information the data lack.
    let b = cancelling_stiffness([1e3, 1e3]);
    let k = vec![
        vec![b[0][0], b[0][1], 0.0],
        vec![b[1][0], b[1][1], 0.0],
        vec![0.0, 0.0, 1e-6],
    ];
    let eye3: Vec<Vec<f64>> = (0..3)
        .map(|i| (0..3).map(|j| if i == j { 1.0 } else { 0.0 }).collect())
        .collect();
    let (index, _, _) = refused_mode(&eye3, &k);
    assert_eq!(index, 2);
}

#[test]
fn a_small_eigenvalue_exact_in_the_stored_data_is_certified() {
    // Two unit masses joined by a unit spring, each grounded by δ: the
    // stored d = fl(1 + 1e-11) gives λ₁ = d − 1 exactly (1.0000000827e-11),
    // above τ₀, and it is computed to full relative accuracy.
    let d = 1.0 + 1e-11;
    let a = ModalAnalysis::from_matrices(
        &Matrix::from_rows(&[vec![1.0, 0.0], vec![0.0, 1.0]]),
        &Matrix::from_rows(&[vec![d, -1.0], vec![-1.0, d]]),
    )
    .unwrap();
    let want = d - 1.0;
    assert!(((a.modes[0].eigenvalue - want) / want).abs() <= 1e-8);
    assert!(a.relative_accuracy[0].unwrap() <= 1e-8);
}

#[test]
fn well_scaled_and_rigid_body_pencils_still_pass() {
    // A free pair: one rigid-body mode (certified as such), one at 2k/m.
    let a = ModalAnalysis::from_matrices(
        &Matrix::from_rows(&[vec![1.0, 0.0], vec![0.0, 1.0]]),
        &Matrix::from_rows(&[vec![3.0, -3.0], vec![-3.0, 3.0]]),
    )
    .unwrap();
    assert!(a.modes[0].rigid_body);
    assert_eq!(a.relative_accuracy[0], None);
    assert!((a.modes[1].eigenvalue - 6.0).abs() <= 1e-14 * 6.0);
    assert!(a.relative_accuracy[1].unwrap() <= 1e-13);
}
