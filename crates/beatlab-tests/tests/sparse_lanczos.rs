//! The sparse shift-invert Lanczos ([`beatlab::sparse::lowest_modes`])
//! against closed forms (fixed–fixed and free–free chains of equal masses and
//! springs), the dense solver (a graded chain), a pencil with doubly repeated
//! eigenvalues, a shift inside the spectrum, and its refusals. Run with
//! `--release` (n = 10⁵; the n = 10⁶ timing is `#[ignore]`d).

use beatlab::error::{Error, SparseError};
use beatlab::linalg::Matrix;
use beatlab::modal::ModalAnalysis;
use beatlab::sparse::{lowest_modes, LowestModes, Shift, SparseSym};
use std::f64::consts::PI;
use std::time::Instant;

/// M = diag(masses) and K of a chain: `springs[i]` joins mass i − 1 and
/// mass i, with a wall at each end when `fixed` (n + 1 springs; n − 1 free).
fn chain(masses: &[f64], springs: &[f64], fixed: bool) -> (SparseSym, SparseSym) {
    let n = masses.len();
    let mut t = Vec::with_capacity(3 * n);
    let mut spring = |a: Option<usize>, b: Option<usize>, k: f64| {
        for (p, q) in [(a, a), (b, b)] {
            if let (Some(p), Some(q)) = (p, q) {
                t.push((p, q, k));
            }
        }
        if let (Some(a), Some(b)) = (a, b) {
            t.push((a, b, -k));
            t.push((b, a, -k));
        }
    };
    if fixed {
        assert_eq!(springs.len(), n + 1);
        for (i, &k) in springs.iter().enumerate() {
            spring(i.checked_sub(1), (i < n).then_some(i), k);
        }
    } else {
        assert_eq!(springs.len(), n - 1);
        for (i, &k) in springs.iter().enumerate() {
            spring(Some(i), Some(i + 1), k);
        }
    }
    let k = SparseSym::from_triplets(n, &t).unwrap();
    (SparseSym::from_diagonal(masses).unwrap(), k)
}

fn uniform(n: usize, m: f64, k: f64, fixed: bool) -> (SparseSym, SparseSym) {
    chain(
        &vec![m; n],
        &vec![k; if fixed { n + 1 } else { n - 1 }],
        fixed,
    )
}

fn worst_relative(got: &[f64], want: &[f64]) -> f64 {
    got.iter()
        .zip(want)
        .map(|(g, w)| ((g - w) / w).abs())
        .fold(0.0, f64::max)
}

fn report(what: &str, r: &LowestModes, seconds: f64) {
    eprintln!(
        "{what}: {seconds:.3} s, {} steps, {} restarts, {} searches, factor nnz {}, residual {:.2e}, orth {:.2e}, b max {:.2e}, sturm {:?}",
        r.iterations,
        r.restarts,
        r.searches,
        r.factor_nnz,
        r.checks.residual_max,
        r.checks.orthogonality_max,
        r.checks.relative_bounds.iter().flatten().fold(0.0f64, |a, b| a.max(*b)),
        r.checks.sturm
    );
}

fn fixed_fixed(n: usize, count: usize) -> (LowestModes, f64) {
    let (m, k) = (2.5, 4.0e3);
    let start = Instant::now();
    let (mass, stiffness) = uniform(n, m, k, true);
    eprintln!("assembly n = {n}: {:.3} s", start.elapsed().as_secs_f64());
    let start = Instant::now();
    let r = lowest_modes(&mass, &stiffness, count, Shift::Zero).unwrap();
    let seconds = start.elapsed().as_secs_f64();
    let exact: Vec<f64> = (1..=count)
        .map(|j| 4.0 * k / m * (j as f64 * PI / (2.0 * (n + 1) as f64)).sin().powi(2))
        .collect();
    let worst = worst_relative(&r.eigenvalues, &exact);
    assert!(worst < 1e-10, "n = {n}: worst relative error {worst:e}");
    assert!(r.rigid_body.iter().all(|r| !r));
    assert_eq!(r.checks.sturm.below_tau, count);
    // M-orthonormal, and each vector is the sine shape.
    for j in 0..count {
        let phi = r.vector(j);
        let dot: f64 = phi.iter().map(|x| m * x * x).sum();
        assert!((dot - 1.0).abs() < 1e-12);
        let norm = (2.0 / ((n + 1) as f64 * m)).sqrt();
        let shape = (0..n)
            .map(|i| {
                (phi[i] - norm * (((i + 1) * (j + 1)) as f64 * PI / (n + 1) as f64).sin()).abs()
            })
            .fold(0.0, f64::max);
        assert!(shape < 1e-6 * norm, "mode {j}: shape error {shape:e}");
    }
    (r, seconds)
}

#[test]
fn fixed_fixed_chain_of_1000_matches_the_closed_form() {
    let (r, s) = fixed_fixed(1000, 10);
    report("fixed-fixed n = 1000", &r, s);
}

#[test]
fn fixed_fixed_chain_of_100000_matches_the_closed_form() {
    let (r, s) = fixed_fixed(100_000, 10);
    report("fixed-fixed n = 1e5", &r, s);
    // The zero tolerance τ₀ = 64·n·ε·‖K‖_F/λ_min(M), the normwise floor of
    // a backward-stable solver's absolute error, is far above λ₁ here
    // (≈ 1.1e3·λ₁, as on a stiff 3-D mesh): λ₁ is still elastic, and to the
    // closed form above, because its certified bound separates it from 0
    // (docs/GUIDE.md, `checks.zero_tolerance`).
    assert!(r.checks.zero_tolerance > 1e3 * r.eigenvalues[0]);
    assert!(r.checks.relative_bounds[0].is_some_and(|b| b <= 1e-10));
}

#[test]
#[ignore = "timing: cargo test --release -p beatlab-tests --test all sparse_lanczos:: -- --ignored"]
fn fixed_fixed_chain_of_a_million_timing() {
    let (r, s) = fixed_fixed(1_000_000, 10);
    report("fixed-fixed n = 1e6", &r, s);
}

#[test]
fn free_free_chain_has_a_rigid_mode_and_the_closed_form() {
    let (n, m, k) = (1000, 1.5, 800.0);
    let (mass, stiffness) = uniform(n, m, k, false);
    let lambda2 = 4.0 * k / m * (PI / (2.0 * n as f64)).sin().powi(2);
    let r = lowest_modes(&mass, &stiffness, 8, Shift::Below(-0.5 * lambda2)).unwrap();
    report("free-free n = 1000", &r, 0.0);
    assert!(r.rigid_body[0] && r.rigid_body[1..].iter().all(|r| !r));
    assert!(r.eigenvalues[0].abs() <= 1e-12 * lambda2);
    let exact: Vec<f64> = (2..=8)
        .map(|j| 4.0 * k / m * ((j - 1) as f64 * PI / (2.0 * n as f64)).sin().powi(2))
        .collect();
    let worst = worst_relative(&r.eigenvalues[1..], &exact);
    assert!(worst < 1e-10, "worst relative error {worst:e}");
    // The rigid mode is the uniform translation 1/√(n·m).
    let u = 1.0 / (n as f64 * m).sqrt();
    assert!(r.vector(0).iter().all(|x| (x - u).abs() < 1e-9 * u));
    // σ = 0 is not below the spectrum of a free chain.
    let e = lowest_modes(&mass, &stiffness, 3, Shift::Zero).unwrap_err();
    assert!(
        matches!(e, Error::Sparse(SparseError::NotPositiveDefinite { shift: Some(s), .. }) if s == 0.0),
        "{e}"
    );
}

#[test]
fn graded_chain_agrees_with_the_dense_solver() {
    let n = 200;
    let masses: Vec<f64> = (0..n)
        .map(|i| 10f64.powf(6.0 * i as f64 / (n - 1) as f64))
        .collect();
    let springs: Vec<f64> = (0..=n).map(|i| 1e3 * (1.0 + (i % 3) as f64)).collect();
    let (mass, stiffness) = chain(&masses, &springs, true);
    let dense = |a: &SparseSym| {
        Matrix::from_rows(
            &(0..n)
                .map(|i| (0..n).map(|j| a.get(i, j)).collect())
                .collect::<Vec<_>>(),
        )
    };
    let modal = ModalAnalysis::from_matrices(&dense(&mass), &dense(&stiffness)).unwrap();
    let count = 12;
    assert!(masses[n - 1] / masses[0] >= 0.99e6);
    let r = lowest_modes(&mass, &stiffness, count, Shift::Zero).unwrap();
    report("graded n = 200", &r, 0.0);
    // The dense solver certifies its graded eigenvalues only to b_i ≈ 1e-9
    // (its relative bound), the sparse one to ≈ 1e-13: they must agree
    // within the sum of the two bounds.
    for j in 0..count {
        let (sparse, dense) = (r.eigenvalues[j], modal.modes[j].eigenvalue);
        let b_dense = modal.relative_accuracy[j].unwrap();
        let b_sparse = r.checks.relative_bounds[j].unwrap();
        assert!(b_sparse < 1e-12, "mode {j}: sparse bound {b_sparse:e}");
        let diff = ((sparse - dense) / dense).abs();
        assert!(
            diff <= b_dense + b_sparse + 1e-14,
            "mode {j}: {diff:e} > {b_dense:e} + {b_sparse:e}"
        );
    }
    for j in 0..count {
        let phi = &modal.modes[j].shape_mass_normalized;
        let s = r
            .vector(j)
            .iter()
            .zip(phi)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let top = phi.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        assert!(s < 1e-7 * top, "mode {j}: vector difference {s:e}");
    }
}

#[test]
fn doubly_repeated_eigenvalues_are_all_found() {
    // Two identical fixed–fixed chains side by side: every eigenvalue twice.
    let half = 300;
    let (m1, k1) = uniform(half, 1.0, 1.0, true);
    let mut tm = Vec::new();
    let mut tk = Vec::new();
    for block in 0..2 {
        let o = block * half;
        for j in 0..half {
            tm.push((o + j, o + j, m1.get(j, j)));
            let (rows, vals) = k1.col(j);
            tk.extend(rows.iter().zip(vals).map(|(&i, &v)| (o + i, o + j, v)));
        }
    }
    let mass = SparseSym::from_triplets(2 * half, &tm).unwrap();
    let stiffness = SparseSym::from_triplets(2 * half, &tk).unwrap();
    let count = 7;
    let r = lowest_modes(&mass, &stiffness, count, Shift::Zero).unwrap();
    report("repeated n = 600", &r, 0.0);
    let single = |j: usize| 4.0 * (j as f64 * PI / (2.0 * (half + 1) as f64)).sin().powi(2);
    let want: Vec<f64> = (0..count).map(|i| single(i / 2 + 1)).collect();
    let worst = worst_relative(&r.eigenvalues, &want);
    assert!(worst < 1e-10, "{:?} vs {want:?}", r.eigenvalues);
}

#[test]
fn a_shift_inside_the_spectrum_gives_the_modes_above_it() {
    let (n, m, k) = (1000, 1.0, 1.0);
    let (mass, stiffness) = uniform(n, m, k, true);
    let exact = |j: usize| 4.0 * k / m * (j as f64 * PI / (2.0 * (n + 1) as f64)).sin().powi(2);
    let sigma = 0.5 * (exact(5) + exact(6));
    let r = lowest_modes(&mass, &stiffness, 6, Shift::Above(sigma)).unwrap();
    report("above n = 1000", &r, 0.0);
    assert_eq!(r.modes_below_shift, 5);
    let want: Vec<f64> = (6..12).map(exact).collect();
    let worst = worst_relative(&r.eigenvalues, &want);
    assert!(worst < 1e-10, "worst relative error {worst:e}");
}

#[test]
fn asymmetric_input_is_refused_with_the_entry() {
    let t = [(0, 0, 2.0), (1, 1, 2.0), (0, 1, -1.0), (1, 0, -1.5)];
    let e = SparseSym::from_triplets(2, &t).unwrap_err();
    assert!(
        matches!(e, SparseError::Asymmetric { row: 1, col: 0, value, transposed, .. } if value == -1.5 && transposed == -1.0),
        "{e}"
    );
    assert!(e.to_string().contains("(1, 0)"), "{e}");
}

#[test]
fn count_up_to_n_is_exact_and_beyond_n_refused() {
    let n = 7;
    let (mass, stiffness) = uniform(n, 2.0, 3.0, true);
    let r = lowest_modes(&mass, &stiffness, n, Shift::Zero).unwrap();
    let exact: Vec<f64> = (1..=n)
        .map(|j| 4.0 * 3.0 / 2.0 * (j as f64 * PI / (2.0 * (n + 1) as f64)).sin().powi(2))
        .collect();
    assert!(worst_relative(&r.eigenvalues, &exact) < 1e-12);
    let e = lowest_modes(&mass, &stiffness, n + 1, Shift::Zero).unwrap_err();
    assert!(
        matches!(
            e,
            Error::Sparse(SparseError::ModeRequest {
                count: 8,
                dim: 7,
                ..
            })
        ),
        "{e}"
    );
}

#[test]
fn consistent_mass_chain_agrees_with_the_dense_solver() {
    // A bar of n elements, fixed at both ends: consistent mass m/6·[2 1; 1 2]
    // and stiffness k·[1 −1; −1 1] per element (M not diagonal).
    let (n, m, k): (usize, f64, f64) = (150, 0.3, 2.0e4);
    let (mut tm, mut tk) = (Vec::new(), Vec::new());
    for e in 0..=n {
        let nodes = [e.checked_sub(1), (e < n).then_some(e)];
        for (a, na) in nodes.iter().enumerate() {
            for (b, nb) in nodes.iter().enumerate() {
                if let (Some(p), Some(q)) = (na, nb) {
                    tm.push((*p, *q, m / 6.0 * if a == b { 2.0 } else { 1.0 }));
                    tk.push((*p, *q, k * if a == b { 1.0 } else { -1.0 }));
                }
            }
        }
    }
    let mass = SparseSym::from_triplets(n, &tm).unwrap();
    let stiffness = SparseSym::from_triplets(n, &tk).unwrap();
    assert!(!mass.is_diagonal());
    let dense = |a: &SparseSym| {
        Matrix::from_rows(
            &(0..n)
                .map(|i| (0..n).map(|j| a.get(i, j)).collect())
                .collect::<Vec<_>>(),
        )
    };
    let modal = ModalAnalysis::from_matrices(&dense(&mass), &dense(&stiffness)).unwrap();
    let r = lowest_modes(&mass, &stiffness, 6, Shift::Zero).unwrap();
    report("consistent mass n = 150", &r, 0.0);
    for j in 0..6 {
        let (sparse, dense) = (r.eigenvalues[j], modal.modes[j].eigenvalue);
        let bound =
            modal.relative_accuracy[j].unwrap() + r.checks.relative_bounds[j].unwrap() + 1e-13;
        assert!(
            ((sparse - dense) / dense).abs() <= bound,
            "mode {j}: {sparse} vs {dense}"
        );
    }
}

#[test]
fn square_membrane_finds_both_copies_of_its_double_eigenvalues() {
    // The 5-point Laplacian on an a × a grid (Dirichlet): λ = 4 sin²(iπ/2(a+1))
    // + 4 sin²(jπ/2(a+1)); (i, j) and (j, i) coincide. AMD ordering (the
    // natural one fills in).
    let a = 40;
    let n = a * a;
    let mut t = Vec::new();
    for x in 0..a {
        for y in 0..a {
            let p = x * a + y;
            t.push((p, p, 4.0));
            for (dx, dy) in [(1, 0), (0, 1)] {
                let (qx, qy) = (x + dx, y + dy);
                if qx < a && qy < a {
                    let q = qx * a + qy;
                    t.push((p, q, -1.0));
                    t.push((q, p, -1.0));
                }
            }
        }
    }
    let stiffness = SparseSym::from_triplets(n, &t).unwrap();
    let mass = SparseSym::from_diagonal(&vec![1.0; n]).unwrap();
    let count = 8;
    let r = lowest_modes(&mass, &stiffness, count, Shift::Zero).unwrap();
    report("membrane 40 × 40", &r, 0.0);
    let s = |i: usize| 4.0 * (i as f64 * PI / (2.0 * (a + 1) as f64)).sin().powi(2);
    let mut exact: Vec<f64> = (1..=6)
        .flat_map(|i| (1..=6).map(move |j| s(i) + s(j)))
        .collect();
    exact.sort_by(f64::total_cmp);
    let worst = worst_relative(&r.eigenvalues, &exact[..count]);
    assert!(
        worst < 1e-10,
        "{:?} vs {:?}",
        r.eigenvalues,
        &exact[..count]
    );
    assert!(r.factor_nnz < n * a, "AMD keeps the fill below the band's");
}

#[test]
fn a_free_chain_shifted_far_below_its_elastic_modes_is_certified_not_zeroed() {
    // σ = −10⁻⁶·min(K_ii/M_ii) is ≈ 2000 λ₂ for n = 10⁵: the bound from σ
    // alone misses 1e-8 for λ₂ (a factor |λ − σ|/λ ≈ 2000), and λ₂ ≪ τ₀.
    // The mode must be re-certified nearer to it, not declared rigid.
    let (n, m, k) = (100_000, 1.0, 1.0);
    let (mass, stiffness) = uniform(n, m, k, false);
    let lambda = |j: usize| 4.0 * k / m * ((j - 1) as f64 * PI / (2.0 * n as f64)).sin().powi(2);
    let r = lowest_modes(&mass, &stiffness, 4, Shift::Below(-2e-6 * k / m)).unwrap();
    report("free-free n = 1e5, far shift", &r, 0.0);
    assert!(2e-6 / lambda(2) > 1e3);
    assert_eq!(r.rigid_body, vec![true, false, false, false]);
    let exact: Vec<f64> = (2..=4).map(lambda).collect();
    assert!(worst_relative(&r.eigenvalues[1..], &exact) < 1e-10);
    assert!(r.checks.relative_bounds[1].unwrap() <= 1e-8);
}
