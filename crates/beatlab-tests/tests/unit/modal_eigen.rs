//! Moved from `crates/beatlab/src/modal/eigen.rs` (its `tests` module; issue 27: the library compiles once).

use crate::unit::linalg_profile::shuffle;
use beatlab::__internals::modal::eigen::reduce::{banded, dense, diagonal, Scaling};
use beatlab::__internals::modal::eigen::spectrum;
use beatlab::__internals::modal::eigen::{solve, Reduction, Structure};
use beatlab::linalg::Matrix;
use beatlab::modal::GeneralizedEigen;
use std::f64::consts::PI;

const EPS: f64 = f64::EPSILON;

/// Tridiagonal n × n with `d` on the diagonal and `o` beside it.
fn tridiagonal(n: usize, d: f64, o: f64) -> Matrix {
    let mut a = Matrix::zeros(n);
    for i in 0..n {
        a[(i, i)] = d;
        if i + 1 < n {
            a[(i, i + 1)] = o;
            a[(i + 1, i)] = o;
        }
    }
    a
}

/// A fixed–fixed chain of n masses m on springs k, grounded by `kg` each:
/// λ_j = kg/m + (4k/m) sin²(jπ/(2(n+1))).
fn chain(n: usize, m: f64, k: f64, kg: f64) -> (Matrix, Matrix, Vec<f64>) {
    let exact = (1..=n)
        .map(|j| kg / m + 4.0 * k / m * (j as f64 * PI / (2.0 * (n + 1) as f64)).sin().powi(2))
        .collect();
    let mass = tridiagonal(n, m, 0.0);
    (mass, tridiagonal(n, 2.0 * k + kg, -k), exact)
}

/// A fixed–fixed bar of N linear elements (length h, E, ρ, unit area),
/// consistent mass, n = N − 1 interior nodes:
/// K = (E/h) tridiag(−1, 2, −1),  M = (ρh/6) tridiag(1, 4, 1),
/// λ_j = (6E/(ρh²))(1 − cos θ_j)/(2 + cos θ_j),  θ_j = jπ/N
/// (K and M share the eigenvectors sin(i θ_j); the ratio of their
/// eigenvalues (E/h)(2 − 2cos θ)/((ρh/6)(4 + 2cos θ)) gives 6E/(ρh²), not
/// 12E/(ρh²): for small θ it tends to (E/ρ)(jπ/L)², the continuous bar).
fn bar(elements: usize, e: f64, rho: f64, h: f64) -> (Matrix, Matrix, Vec<f64>) {
    let n = elements - 1;
    let exact = (1..=n)
        .map(|j| {
            let c = (j as f64 * PI / elements as f64).cos();
            6.0 * e / (rho * h * h) * (1.0 - c) / (2.0 + c)
        })
        .collect();
    let mass = tridiagonal(n, 4.0 * rho * h / 6.0, rho * h / 6.0);
    (mass, tridiagonal(n, 2.0 * e / h, -e / h), exact)
}

/// max |Φᵀ M Φ − I| by faer.
fn mass_orthogonality(mass: &Matrix, eig: &GeneralizedEigen) -> f64 {
    let g = eig.vectors.transpose() * (mass.to_faer() * &eig.vectors);
    let n = mass.dim();
    (0..n)
        .flat_map(|j| (0..n).map(move |i| (i, j)))
        .map(|(i, j)| (g[(i, j)] - if i == j { 1.0 } else { 0.0 }).abs())
        .fold(0.0, f64::max)
}

/// |λ̂_j − λ_j| ≤ tol·λ_max for all j.
fn assert_values(got: &[f64], exact: &[f64], tol: f64, what: &str) {
    let top = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (j, (a, b)) in got.iter().zip(exact).enumerate() {
        assert!(
            (a - b).abs() <= tol * top,
            "{what}: λ_{} = {a} vs {b}",
            j + 1
        );
    }
}

#[test]
fn a_uniform_chain_takes_the_diagonal_path_and_is_the_closed_form() {
    let n = 300;
    let (mass, stiffness, exact) = chain(n, 2.0, 1000.0, 0.0);
    assert_eq!(
        Structure::detect(&mass, &stiffness).reduction,
        Reduction::Diagonal
    );
    let eig = solve(&mass, &stiffness).unwrap();
    assert_values(&eig.values, &exact, 16.0 * n as f64 * EPS, "chain");
    // Small pencils take the dense kernels whatever their structure.
    let (small_m, small_k, _) = chain(
        beatlab::__internals::modal::eigen::DENSE_MAX_DOF,
        2.0,
        1000.0,
        0.0,
    );
    let small = Structure::detect(&small_m, &small_k);
    assert_eq!(small.reduction, Reduction::Dense);
    assert_eq!(
        (eig.mass_min_eigenvalue, eig.mass_max_eigenvalue),
        (2.0, 2.0)
    );
    let err = mass_orthogonality(&mass, &eig);
    assert!(err <= 4.0 * n as f64 * EPS, "ΦᵀMΦ − I: {err:e}");
}

#[test]
fn a_bar_with_consistent_mass_takes_the_band_path_and_is_the_closed_form() {
    let elements = 401;
    let n = elements - 1;
    let (mass, stiffness, exact) = bar(elements, 210e9, 7850.0, 1e-3);
    let s = Structure::detect(&mass, &stiffness);
    assert_eq!(
        s.reduction,
        Reduction::Banded {
            mass: 1,
            stiffness: 1
        }
    );
    assert_eq!(s.order, None);
    let eig = solve(&mass, &stiffness).unwrap();
    assert_values(&eig.values, &exact, 16.0 * n as f64 * EPS, "bar, band");
    // κ(M) = (4 + 2cos(π/N))/(4 − 2cos(π/N)) ≤ 3, from the Lanczos estimate
    // (n > EXACT_MAX_DOF): from below, and close.
    let c = (PI / elements as f64).cos();
    let (lo, hi) = (
        7850.0e-3 / 6.0 * (4.0 - 2.0 * c),
        7850.0e-3 / 6.0 * (4.0 + 2.0 * c),
    );
    assert!(n > spectrum::EXACT_MAX_DOF);
    assert!(
        eig.mass_min_eigenvalue >= lo * (1.0 - 1e-12),
        "{}",
        eig.mass_min_eigenvalue
    );
    assert!(
        eig.mass_max_eigenvalue <= hi * (1.0 + 1e-12),
        "{}",
        eig.mass_max_eigenvalue
    );
    let kappa = eig.mass_max_eigenvalue / eig.mass_min_eigenvalue;
    assert!(
        (kappa - hi / lo).abs() <= 1e-2 * hi / lo,
        "κ(M) ≈ {kappa} vs {}",
        hi / lo
    );
    let err = mass_orthogonality(&mass, &eig);
    assert!(err <= 4.0 * n as f64 * EPS * 3.0, "ΦᵀMΦ − I: {err:e}");
    // The dense kernels on the same pencil agree with the closed form too.
    let d = dense(&mass, &stiffness, &Scaling::None).unwrap();
    assert_values(&d.values, &exact, 16.0 * n as f64 * EPS, "bar, dense");
    assert!(mass_orthogonality(&mass, &d) <= 12.0 * n as f64 * EPS);
    // And the band kernels with a wider declared band (structural zeros in it).
    let w = banded(&mass, &stiffness, 7, 9, None).unwrap();
    assert_values(&w.values, &exact, 16.0 * n as f64 * EPS, "bar, band 7");
}

#[test]
fn a_shuffled_pencil_is_reordered_and_gives_the_same_modes() {
    let elements = 241;
    let n = elements - 1;
    let (mass, stiffness, exact) = bar(elements, 70e9, 2700.0, 1e-2);
    let q = shuffle(n, 11);
    // Position i of the shuffled pencil holds coordinate q[i].
    let permute = |a: &Matrix| {
        let mut b = Matrix::zeros(n);
        for i in 0..n {
            for j in 0..n {
                b[(i, j)] = a[(q[i], q[j])];
            }
        }
        b
    };
    let (pm, pk) = (permute(&mass), permute(&stiffness));
    let s = Structure::detect(&pm, &pk);
    assert_eq!(
        s.reduction,
        Reduction::Banded {
            mass: 1,
            stiffness: 1
        }
    );
    assert!(s.order.is_some());
    let shuffled = solve(&pm, &pk).unwrap();
    let plain = solve(&mass, &stiffness).unwrap();
    assert_values(
        &shuffled.values,
        &exact,
        16.0 * n as f64 * EPS,
        "shuffled bar",
    );
    assert_values(
        &shuffled.values,
        &plain.values,
        16.0 * n as f64 * EPS,
        "shuffled vs plain",
    );
    // The shuffled vectors are the plain ones permuted (up to sign; the
    // eigenvalues are simple and separated by ≥ 1e-4·λ_max).
    for j in 0..n {
        let sign = if shuffled.vectors[(0, j)] * plain.vectors[(q[0], j)] < 0.0 {
            -1.0
        } else {
            1.0
        };
        let scale = (0..n).fold(0.0f64, |m, i| m.max(plain.vectors[(i, j)].abs()));
        for i in 0..n {
            let d = shuffled.vectors[(i, j)] - sign * plain.vectors[(q[i], j)];
            assert!(d.abs() <= 1e-9 * scale, "mode {j}, row {i}: {d:e}");
        }
    }
    assert!(mass_orthogonality(&pm, &shuffled) <= 12.0 * n as f64 * EPS);
    // The diagonal path reorders as well: a shuffled chain.
    let (cm, ck, cexact) = chain(n, 1.0, 500.0, 5.0);
    let (pcm, pck) = (permute(&cm), permute(&ck));
    let s = Structure::detect(&pcm, &pck);
    assert_eq!(s.reduction, Reduction::Diagonal);
    assert!(s.order.is_some());
    let eig = diagonal(&pcm, &pck, s.order.as_deref()).unwrap();
    assert_values(
        &eig.values,
        &cexact,
        16.0 * n as f64 * EPS,
        "shuffled chain",
    );
    assert!(mass_orthogonality(&pcm, &eig) <= 4.0 * n as f64 * EPS);
}

#[test]
fn a_dense_pencil_takes_the_dense_path() {
    let n = 200;
    let (mass, stiffness, exact) = bar(n + 1, 1.0, 1.0, 1.0);
    // M + u uᵀ with u = e₁ + e_n couples the ends: not banded, not sparse
    // enough for an ordering to help once every row is coupled.
    let mut full = mass.clone();
    for i in 0..n {
        for j in 0..n {
            full[(i, j)] += 1e-3;
        }
    }
    assert_eq!(
        Structure::detect(&full, &stiffness).reduction,
        Reduction::Dense
    );
    let eig = solve(&full, &stiffness).unwrap();
    // The exact spectrum of (K, M + 1e-3·11ᵀ) is not in closed form: check
    // the residual ‖K φ − λ M φ‖ and M-orthonormality instead, and that the
    // bar itself (through the dense kernels) is the closed form.
    let kf = stiffness.to_faer();
    let mf = full.to_faer();
    let r = &kf * &eig.vectors
        - &mf
            * &eig.vectors
            * faer::Mat::from_fn(n, n, |i, j| if i == j { eig.values[i] } else { 0.0 });
    let res = r.norm_max();
    // Backward stable: ‖r‖ ≲ c·n·ε·(‖K‖ + |λ|‖M‖)·max|φ|, ‖K‖ ≤ 4, λ ≤ 12·1.1.
    assert!(res <= 64.0 * n as f64 * EPS * 18.0, "residual {res:e}");
    assert!(mass_orthogonality(&full, &eig) <= 64.0 * n as f64 * EPS);
    let d = dense(&mass, &stiffness, &Scaling::None).unwrap();
    assert_values(&d.values, &exact, 16.0 * n as f64 * EPS, "bar, dense");
}

#[test]
fn a_graded_pencil_past_the_jacobi_size_keeps_the_bar_eigenvalues() {
    // T K T, T M T with T = diag(10^(3i/n)) has the eigenvalues of (K, M):
    // a coupled graded pencil (diagonal spread 1e6) with a closed form.
    let elements = 41;
    let n = elements - 1;
    let (mass, stiffness, exact) = bar(elements, 1.0, 1.0, 1.0);
    let t: Vec<f64> = (0..n)
        .map(|i| 10f64.powf(3.0 * i as f64 / n as f64))
        .collect();
    let scale = |a: &Matrix| {
        let mut b = a.clone();
        for i in 0..n {
            for j in 0..n {
                b[(i, j)] = t[i] * a[(i, j)] * t[j];
            }
        }
        b
    };
    let (gm, gk) = (scale(&mass), scale(&stiffness));
    assert!(beatlab::__internals::modal::graded::is_graded(&gm, &gk));
    let eig = solve(&gm, &gk).unwrap();
    for (j, (a, b)) in eig.values.iter().zip(&exact).enumerate() {
        assert!((a - b).abs() <= 1e-12 * b, "λ_{} = {a} vs {b}", j + 1);
    }
    let kappa = eig.scaled_mass_condition.unwrap();
    assert!(kappa < 10.0, "κ(M̃) = {kappa}");
    assert!(mass_orthogonality(&gm, &eig) <= 1e-12);
    // Diagonal M, graded K, n > 12: the diagonal path, exactly as unscaled.
    let (cm, ck, cexact) = chain(n, 1.0, 1.0, 1e-4);
    let cm = scale(&cm);
    let ck = scale(&ck);
    let graded = solve(&cm, &ck).unwrap();
    assert!(graded.scaled_mass_condition.unwrap() <= 4.0);
    for (j, (a, b)) in graded.values.iter().zip(&cexact).enumerate() {
        assert!((a - b).abs() <= 1e-11 * b, "chain λ_{} = {a} vs {b}", j + 1);
    }
}

#[test]
fn a_chain_of_3000_is_the_closed_form_to_1e_9_and_mass_orthonormal_to_1e_10() {
    let n = 3000;
    let (mass, stiffness, exact) = chain(n, 1.0, 1000.0, 10.0);
    let eig = solve(&mass, &stiffness).unwrap();
    for (j, (a, b)) in eig.values.iter().zip(&exact).enumerate() {
        assert!((a - b).abs() <= 1e-9 * b, "λ_{} = {a} vs {b}", j + 1);
    }
    let err = mass_orthogonality(&mass, &eig);
    assert!(err <= 1e-10, "ΦᵀMΦ − I: {err:e}");
}

/// Times [`solve`] on the pencils in /tmp/i26 (skipped when absent)
/// and checks each result by a random probe: for z random,
/// ‖K Φ z − M Φ Λ z‖ ≤ 1e-8·(‖K‖_F + λ_max‖M‖_F)·‖Φ z‖ and
/// ‖Φᵀ M Φ z − z‖ ≤ 1e-9·‖z‖. Not a timed test: it asserts only
/// correctness; run with `--ignored i26` and read the printed times.
#[test]
#[ignore = "measurement on the files in /tmp/i26"]
fn i26_pencils() {
    use std::time::Instant;
    for name in ["chain3000", "fe1000", "fe3000", "dense2000"] {
        let path = format!("/tmp/i26/{name}.toml");
        if !std::path::Path::new(&path).exists() {
            continue;
        }
        let system = beatlab::model::Model::load(&path)
            .unwrap()
            .assemble()
            .unwrap();
        let (mass, stiffness) = (&system.mass_matrix, &system.stiffness_matrix);
        let n = mass.dim();
        let t = Instant::now();
        let s = Structure::detect(mass, stiffness);
        let detect = t.elapsed().as_secs_f64();
        let mut times = Vec::new();
        let mut eig = None;
        for _ in 0..2 {
            let t = Instant::now();
            eig = Some(solve(mass, stiffness).unwrap());
            times.push(t.elapsed().as_secs_f64());
        }
        let eig = eig.unwrap();
        let z = faer::Mat::from_fn(n, 1, |i, _| ((i * 7919) % 1000) as f64 / 1000.0 - 0.5);
        let x = &eig.vectors * &z;
        let lz = faer::Mat::from_fn(n, 1, |i, _| eig.values[i] * z[(i, 0)]);
        let (kf, mf) = (stiffness.to_faer(), mass.to_faer());
        let r = &kf * &x - &mf * (&eig.vectors * &lz);
        let top = eig.values[n - 1];
        let scale = (stiffness.norm_fro() + top * mass.norm_fro()) * x.norm_l2();
        let orth = eig.vectors.transpose() * (&mf * &x) - &z;
        println!(
            "{name}: n = {n}, {:?}, reordered {}, detect {detect:.3} s, solve {times:.2?} s, \
             κ(M) ≈ {:.4e}, residual {:.1e}, orthogonality {:.1e}",
            s.reduction,
            s.order.is_some(),
            eig.mass_max_eigenvalue / eig.mass_min_eigenvalue,
            r.norm_l2() / scale,
            orth.norm_l2() / z.norm_l2()
        );
        if n <= 1100 {
            let (lo, hi) = spectrum::exact(mass).unwrap();
            println!(
                "  exact λ_min(M) {lo:.6e} (estimate {:.6e}), λ_max(M) {hi:.6e} (estimate {:.6e})",
                eig.mass_min_eigenvalue, eig.mass_max_eigenvalue
            );
        }
        assert!(r.norm_l2() <= 1e-8 * scale);
        assert!(orth.norm_l2() <= 1e-9 * z.norm_l2());
    }
}
