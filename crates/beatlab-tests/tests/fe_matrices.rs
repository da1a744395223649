//! The dense modal path on real finite-element matrices (issue 24, items
//! 21–22).
//!
//! - A plane-strain steel cantilever (scikit-fem, P1 triangles, SI units,
//!   n = 240, k² from 4.0e5 to 8.6e11 rad²/s², κ(M) = 13), read from
//!   `tests/fixtures/fe_cantilever/` (written by `tools/make_fe_fixtures.py`
//!   with scipy.linalg.eigh's eigenvalues): every eigenvalue against scipy's
//!   to the normwise bound 4·n·ε·k²_max of a backward-stable solver, the
//!   backward error and M-orthogonality to n·ε (they were 1.3e-5 and the
//!   model was refused: faer's divide and conquer has an absolute tolerance).
//! - The same pencil with K × 10^p and M × 10^q: eigenvalues × 10^(p−q),
//!   shapes × 10^(−q/2), checks passed, for every p, q.
//! - A 2-D P1 pencil of 1920 coordinates with a closed form, steel-sized:
//!   every eigenvalue to 4·n·ε·k²_max, and the certificate's costly steps
//!   counted (it is not graded: no inverse iteration, a few compensated
//!   bounds), so that a certificate costing O(n⁴) fails here, not on a clock.

use beatlab::linalg::Matrix;
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use serde_json::Value;
use std::f64::consts::PI;
use std::path::PathBuf;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/fe_cantilever")
        .join(name)
}

/// M and K of the cantilever, and scipy's eigenvalues.
fn cantilever() -> (Matrix, Matrix, Vec<f64>) {
    let model = Model::from_path(&fixture("cantilever.toml")).unwrap();
    let system = model.assemble().unwrap();
    let reference: Value =
        serde_json::from_str(&std::fs::read_to_string(fixture("reference.json")).unwrap()).unwrap();
    let want: Vec<f64> = reference["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(want.len(), system.mass_matrix.dim());
    (system.mass_matrix, system.stiffness_matrix, want)
}

fn scaled(a: &Matrix, s: f64) -> Matrix {
    let mut out = a.clone();
    out.as_mut_slice().iter_mut().for_each(|v| *v *= s);
    out
}

/// Every eigenvalue within 4·n·ε·k²_max of `want`, the backward error and
/// the M-orthogonality within n·ε; returns the largest relative error.
#[track_caller]
fn assert_backward_stable(a: &ModalAnalysis, want: &[f64], what: &str) -> f64 {
    let n = want.len() as f64;
    let top = want[want.len() - 1];
    let mut worst = 0.0f64;
    for (m, &w) in a.modes.iter().zip(want) {
        let err = (m.eigenvalue - w).abs();
        assert!(
            err <= 4.0 * n * f64::EPSILON * top,
            "{what}: mode {}: {} vs {w} (|Δ| = {err:e})",
            m.index,
            m.eigenvalue
        );
        worst = worst.max(err / w);
    }
    let tol = n * f64::EPSILON;
    assert!(
        a.checks.residual_max <= tol,
        "{what}: backward error {:e} > {tol:e}",
        a.checks.residual_max
    );
    assert!(
        a.checks.orthogonality_max <= tol,
        "{what}: orthogonality {:e} > {tol:e}",
        a.checks.orthogonality_max
    );
    worst
}

#[test]
fn the_steel_cantilever_matches_scipy() {
    let (m, k, want) = cantilever();
    let a = ModalAnalysis::from_matrices(&m, &k).unwrap();
    let worst = assert_backward_stable(&a, &want, "cantilever");
    // Each certified bound covers the distance to scipy's value, itself
    // within its own normwise error of the exact eigenvalue.
    let n = want.len() as f64;
    for (i, m) in a.modes.iter().enumerate() {
        let b = a.relative_accuracy[i].unwrap();
        let scipy = 4.0 * n * f64::EPSILON * want[want.len() - 1] / want[i];
        let err = ((m.eigenvalue - want[i]) / want[i]).abs();
        assert!(
            err <= b + scipy,
            "mode {}: {err:e} > {b:e} + {scipy:e}",
            i + 1
        );
    }
    assert_eq!(a.certificate_work.inverse_iterations, 0);
    println!(
        "cantilever: worst relative difference from scipy {worst:.2e}, backward error {:.2e}",
        a.checks.residual_max
    );
}

#[test]
fn scaling_k_or_m_by_powers_of_ten_scales_the_results_and_nothing_else() {
    let (m, k, want) = cantilever();
    let base = ModalAnalysis::from_matrices(&m, &k).unwrap();
    for (p, q) in [(-9, 0), (0, 4), (3, -3), (9, 2), (-12, -6), (6, 6)] {
        let (sk, sm) = (10f64.powi(p), 10f64.powi(q));
        let what = format!("K × 1e{p}, M × 1e{q}");
        let a = ModalAnalysis::from_matrices(&scaled(&m, sm), &scaled(&k, sk)).unwrap();
        let ratio = 10f64.powi(p - q);
        let expect: Vec<f64> = want.iter().map(|w| w * ratio).collect();
        assert_backward_stable(&a, &expect, &what);
        // Against the unscaled run: eigenvalues by the same rule, the
        // well-separated lowest shapes × 10^(−q/2) to their sensitivity
        // ε·k²_max/gap ≈ 1e-8.
        let n = want.len() as f64;
        for (x, y) in a.modes.iter().zip(&base.modes) {
            let d = (x.eigenvalue - y.eigenvalue * ratio).abs();
            assert!(
                d <= 4.0 * n * f64::EPSILON * want[want.len() - 1] * ratio,
                "{what}: {d:e}"
            );
        }
        let shape = 10f64.powf(-q as f64 / 2.0);
        for (x, y) in a.modes.iter().zip(&base.modes).take(5) {
            let top = y
                .shape_mass_normalized
                .iter()
                .fold(0.0f64, |t, v| t.max(v.abs()));
            for (u, v) in x.shape_mass_normalized.iter().zip(&y.shape_mass_normalized) {
                assert!(
                    (u / shape - v).abs() <= 1e-6 * top,
                    "{what}: mode {} shape {u} vs {}",
                    x.index,
                    v * shape
                );
            }
        }
        assert!(a.checks.residual_max <= a.checks.tolerance);
    }
}

/// The 1-D P1 matrices on N interior nodes of (0, L): K₁ = tridiag(−1, 2, −1)/h,
/// M₁ = h·tridiag(1, 4, 1)/6, with generalised eigenvalues
/// μ_j = 6(1 − cos θ_j)/(h²(2 + cos θ_j)), θ_j = jπ/(N + 1).
fn p1(nodes: usize, length: f64) -> ([[f64; 3]; 2], Vec<f64>) {
    let h = length / (nodes + 1) as f64;
    let mu = (1..=nodes)
        .map(|j| {
            let c = (j as f64 * PI / (nodes + 1) as f64).cos();
            6.0 * (1.0 - c) / (h * h * (2.0 + c))
        })
        .collect();
    // [off-diagonal, diagonal, off-diagonal] of K₁ and of M₁.
    (
        [
            [-1.0 / h, 2.0 / h, -1.0 / h],
            [h / 6.0, 4.0 * h / 6.0, h / 6.0],
        ],
        mu,
    )
}

#[test]
fn a_fe_pencil_of_1920_coordinates_is_right_and_its_certificate_is_cheap() {
    // K = E·(K₁ˣ⊗M₁ʸ + M₁ˣ⊗K₁ʸ), M = ρ·M₁ˣ⊗M₁ʸ on 48 × 40 nodes of a
    // 1 m × 0.1 m plate: k² = (E/ρ)(μˣ_i + μʸ_j), from 4.3e9 to 3.0e14.
    let (young, rho) = (200e9, 7850.0);
    let (nx, ny) = (48, 40);
    let (sx, mux) = p1(nx, 1.0);
    let (sy, muy) = p1(ny, 0.1);
    let n = nx * ny;
    let (mut k, mut m) = (Matrix::zeros(n), Matrix::zeros(n));
    for i1 in 0..nx {
        for i2 in 0..ny {
            for j1 in i1.saturating_sub(1)..(i1 + 2).min(nx) {
                for j2 in i2.saturating_sub(1)..(i2 + 2).min(ny) {
                    let (a, b) = (j1 + 1 - i1, j2 + 1 - i2);
                    let (r, c) = (i1 * ny + i2, j1 * ny + j2);
                    k[(r, c)] = young * (sx[0][a] * sy[1][b] + sx[1][a] * sy[0][b]);
                    m[(r, c)] = rho * sx[1][a] * sy[1][b];
                }
            }
        }
    }
    let mut want: Vec<f64> = mux
        .iter()
        .flat_map(|&a| muy.iter().map(move |b| young / rho * (a + b)))
        .collect();
    want.sort_by(f64::total_cmp);
    let a = ModalAnalysis::from_matrices(&m, &k).unwrap();
    let worst = assert_backward_stable(&a, &want, "n = 1920");
    let w = a.certificate_work;
    println!("n = {n}: worst relative error {worst:.2e}, certificate {w:?}");
    // Not graded: no LU per mode; the compensated bound only where the
    // normwise one does not certify, a few of the lowest modes.
    assert_eq!(w.normwise_modes, n);
    assert_eq!(w.inverse_iterations, 0);
    assert_eq!(w.over_budget_modes, 0);
    assert!(w.compensated_modes <= 16, "{w:?}");
}
