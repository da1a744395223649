//! Moved from `crates/beatlab/src/modal/mod.rs` (its `scale_tests` module; issue 27: the library compiles once).
//!
//! The self-checks at scale (n > [`beatlab::rules::EXACT_CHECK_MAX_DIM`]):
//! solutions corrupted before the checks are refused, naming the mode;
//! backward-stable solutions pass.

use beatlab::__internals::modal::accuracy;
use beatlab::__internals::modal::checks;
use beatlab::__internals::modal::eigen;
use beatlab::__internals::modal::large;
use beatlab::__internals::modal::products;
use beatlab::error::Error;
use beatlab::error::NumericError;
use beatlab::linalg::norm2;
use beatlab::linalg::Matrix;
use beatlab::modal::*;
use beatlab::Result;
use faer::Mat;
use std::f64::consts::PI;

/// SplitMix64 in [0, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let (u, v) = (1.0 - self.next(), self.next());
        (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
    }
}

/// A chain of n masses between walls with random springs and masses (as
/// /tmp/i26/gen.py): K tridiagonal, M diagonal.
fn random_chain(n: usize, seed: u64) -> (Matrix, Matrix) {
    let mut rng = Rng(seed);
    let ks: Vec<f64> = (0..=n)
        .map(|_| 1000.0 * (2.0 * rng.next() - 1.0).exp())
        .collect();
    let mut m = Matrix::zeros(n);
    let mut k = Matrix::zeros(n);
    for i in 0..n {
        m[(i, i)] = (rng.next() - 0.5).exp();
        k[(i, i)] = ks[i] + ks[i + 1];
        if i + 1 < n {
            k[(i, i + 1)] = -ks[i + 1];
            k[(i + 1, i)] = -ks[i + 1];
        }
    }
    (m, k)
}

/// A dense SPD pencil (as gen.py's dense2000): K = AAᵀ/n·1e4 + I·1e2,
/// M = I + BBᵀ/n·0.01.
fn dense_pencil(n: usize, seed: u64) -> (Matrix, Matrix) {
    let mut rng = Rng(seed);
    let a = Mat::from_fn(n, n, |_, _| rng.normal());
    let b = Mat::from_fn(n, n, |_, _| 0.1 * rng.normal());
    let k = &a * a.transpose();
    let m = &b * b.transpose();
    let mut km = Matrix::zeros(n);
    let mut mm = Matrix::zeros(n);
    for i in 0..n {
        for j in 0..n {
            let (kij, mij) = (0.5 * (k[(i, j)] + k[(j, i)]), 0.5 * (m[(i, j)] + m[(j, i)]));
            km[(i, j)] = kij / n as f64 * 1e4 + if i == j { 1e2 } else { 0.0 };
            mm[(i, j)] = mij / n as f64 + if i == j { 1.0 } else { 0.0 };
        }
    }
    (mm, km)
}

/// Times the checks of solved pencils (run by hand:
/// `cargo test --release -p beatlab-tests --test all unit::modal_scale_tests::time -- --ignored --nocapture`).
#[test]
#[ignore]
fn time_the_checks() {
    for n in [1000, 3000] {
        for (name, (m, k)) in [("chain", random_chain(n, 1)), ("dense", dense_pencil(n, 2))] {
            let t = std::time::Instant::now();
            let eig = eigen::solve(&m, &k).unwrap();
            let solve = t.elapsed().as_secs_f64();
            let mut times = Vec::new();
            let mut work = None;
            for _ in 0..3 {
                let t = std::time::Instant::now();
                let a = ModalAnalysis::check(&m, &k, eig.clone()).unwrap();
                times.push(t.elapsed().as_secs_f64());
                work = Some((a.certificate_work, a.checks));
            }
            println!("{name} n = {n}: solve {solve:.2} s, check {times:.3?} s, {work:?}");
        }
    }
}

/// The fixed–fixed chain of n equal masses m and springs k with its
/// eigenpairs in closed form: λ_j = (4k/m)·sin²(jπ/(2(n + 1))),
/// φ_j(i) = √(2/((n + 1)m))·sin(ijπ/(n + 1)) (mass-normalised). Formed in
/// floating point, the pairs are a backward-stable solution.
fn uniform_chain(n: usize) -> (Matrix, Matrix, GeneralizedEigen) {
    let (m, k) = (2.5, 4000.0);
    let mut mm = Matrix::zeros(n);
    let mut kk = Matrix::zeros(n);
    for i in 0..n {
        mm[(i, i)] = m;
        kk[(i, i)] = 2.0 * k;
        if i + 1 < n {
            kk[(i, i + 1)] = -k;
            kk[(i + 1, i)] = -k;
        }
    }
    let h = PI / (n + 1) as f64;
    let c = (2.0 / ((n + 1) as f64 * m)).sqrt();
    let values = (1..=n)
        .map(|j| 4.0 * k / m * (0.5 * j as f64 * h).sin().powi(2))
        .collect();
    // By column slices, not `Mat::from_fn`: see `dense_known`.
    let mut vectors = Mat::<f64>::zeros(n, n);
    for j in 0..n {
        let col = vectors.col_as_slice_mut(j);
        for i in 0..n {
            col[i] = c * (((i + 1) * (j + 1)) as f64 * h).sin();
        }
    }
    let eig = GeneralizedEigen {
        values,
        vectors,
        mass_min_eigenvalue: m,
        mass_max_eigenvalue: m,
        scaled_mass_condition: None,
        mass_factor: None,
    };
    (mm, kk, eig)
}

/// A dense pencil with known eigenpairs: with Householder reflectors
/// H_a, H_b and S = H_a·diag(s), M = SSᵀ, K = S H_b Λ H_b Sᵀ and
/// Φ = S⁻ᵀH_b (ΦᵀMΦ = I, ΦᵀKΦ = Λ), each formed in O(n²).
///
/// Built in column-major buffers by plain loops: this crate is compiled at
/// opt-level 0 (issue 27), where faer's closures and indexing are not
/// inlined and the same passes through `Mat::from_fn` took 10 s at n = 3000.
fn dense_known(n: usize) -> (Matrix, Matrix, GeneralizedEigen) {
    let mut rng = Rng(11);
    let unit = |rng: &mut Rng| {
        let v: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
        let len = norm2(&v);
        v.into_iter().map(|x| x / len).collect::<Vec<f64>>()
    };
    let (a, b) = (unit(&mut rng), unit(&mut rng));
    let s: Vec<f64> = (0..n).map(|_| 0.8 + 0.45 * rng.next()).collect();
    let values: Vec<f64> = (0..n).map(|j| 1000.0 + 10.0 * j as f64).collect();
    // X = H_b Λ H_b = Λ − 2b(Λb)ᵀ − 2(Λb)bᵀ + 4(bᵀΛb)bbᵀ.
    let lb: Vec<f64> = (0..n).map(|i| values[i] * b[i]).collect();
    let blb: f64 = (0..n).map(|i| b[i] * lb[i]).sum();
    let mut x = vec![0.0; n * n];
    for j in 0..n {
        let col = &mut x[j * n..(j + 1) * n];
        for i in 0..n {
            let d = if i == j { values[i] } else { 0.0 };
            col[i] = d - 2.0 * b[i] * lb[j] - 2.0 * lb[i] * b[j] + 4.0 * blb * b[i] * b[j];
        }
    }
    for j in 0..n {
        let col = &mut x[j * n..(j + 1) * n];
        for i in 0..n {
            col[i] = s[i] * col[i] * s[j];
        }
    }
    let k = reflect(n, &x, &a);
    let mut m = vec![0.0; n * n];
    for i in 0..n {
        m[i * n + i] = s[i] * s[i];
    }
    let m = reflect(n, &m, &a);
    // Φ = H_a Y with Y = S⁻¹ H_b: Φ = Y − 2a(aᵀY).
    let mut y = vec![0.0; n * n];
    for j in 0..n {
        let col = &mut y[j * n..(j + 1) * n];
        for i in 0..n {
            col[i] = (if i == j { 1.0 } else { 0.0 } - 2.0 * b[i] * b[j]) / s[i];
        }
    }
    let mut vectors = Mat::<f64>::zeros(n, n);
    for j in 0..n {
        let yc = &y[j * n..(j + 1) * n];
        let mut ay = 0.0;
        for i in 0..n {
            ay += a[i] * yc[i];
        }
        let out = vectors.col_as_slice_mut(j);
        for i in 0..n {
            out[i] = yc[i] - 2.0 * a[i] * ay;
        }
    }
    let s2 = s.iter().map(|v| v * v);
    let eig = GeneralizedEigen {
        values,
        vectors,
        mass_min_eigenvalue: s2.clone().fold(f64::INFINITY, f64::min),
        mass_max_eigenvalue: s2.fold(0.0, f64::max),
        scaled_mass_condition: None,
        mass_factor: None,
    };
    (symmetric_part(n, &m), symmetric_part(n, &k), eig)
}

/// H X H for a symmetric column-major X and a unit v:
/// X − 2v(Xv)ᵀ − 2(Xv)vᵀ + 4(vᵀXv)vvᵀ.
fn reflect(n: usize, x: &[f64], v: &[f64]) -> Vec<f64> {
    let mut xv = vec![0.0; n];
    for j in 0..n {
        let col = &x[j * n..(j + 1) * n];
        for i in 0..n {
            xv[i] += col[i] * v[j];
        }
    }
    let mut vxv = 0.0;
    for i in 0..n {
        vxv += v[i] * xv[i];
    }
    let mut out = vec![0.0; n * n];
    for j in 0..n {
        let (col, o) = (&x[j * n..(j + 1) * n], &mut out[j * n..(j + 1) * n]);
        for i in 0..n {
            o[i] = col[i] - 2.0 * v[i] * xv[j] - 2.0 * xv[i] * v[j] + 4.0 * vxv * v[i] * v[j];
        }
    }
    out
}

/// (X + Xᵀ)/2 of a column-major n × n buffer, exactly symmetric.
fn symmetric_part(n: usize, x: &[f64]) -> Matrix {
    let mut out = Matrix::zeros(n);
    let o = out.as_mut_slice();
    for i in 0..n {
        for j in 0..n {
            o[i * n + j] = 0.5 * (x[j * n + i] + x[i * n + j]);
        }
    }
    out
}

/// The 1-based mode a refusal names.
#[track_caller]
fn refused_mode(r: Result<ModalAnalysis>) -> usize {
    match r {
        Err(Error::Numeric(NumericError::ModeSelfCheckFailed { index, .. }))
        | Err(Error::Numeric(NumericError::RelativeAccuracy { index, .. })) => index,
        Err(other) => panic!("refused without naming a mode: {other}"),
        Ok(_) => panic!("a corrupted solution was accepted"),
    }
}

/// A copy of `eig` by column slices (memcpy). `eig.clone()` goes through
/// faer's element-wise clone, which this opt-level-0 crate instantiates
/// unoptimised: 72 MB at n = 3000 took about a second a copy.
fn copy(eig: &GeneralizedEigen) -> GeneralizedEigen {
    let v = &eig.vectors;
    let mut vectors = Mat::<f64>::zeros(v.nrows(), v.ncols());
    for j in 0..v.ncols() {
        vectors
            .col_as_slice_mut(j)
            .copy_from_slice(v.col_as_slice(j));
    }
    GeneralizedEigen {
        values: eig.values.clone(),
        vectors,
        mass_min_eigenvalue: eig.mass_min_eigenvalue,
        mass_max_eigenvalue: eig.mass_max_eigenvalue,
        scaled_mass_condition: eig.scaled_mass_condition,
        mass_factor: eig.mass_factor.clone(),
    }
}

/// Corrupts mode `j` (0-based) of `eig` three ways and checks each is
/// refused naming it (or, for a duplicated vector, its neighbour).
fn corruptions_are_refused(m: &Matrix, k: &Matrix, eig: &GeneralizedEigen, j: usize) {
    let n = m.dim();
    let mut rng = Rng(99);
    // φ_j + 1e-6·‖φ_j‖·u, u a random unit vector.
    let mut bad = copy(eig);
    let u: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
    let (ul, pl) = (norm2(&u), bad.vectors.col(j).norm_l2());
    for i in 0..n {
        bad.vectors[(i, j)] += 1e-6 * pl * u[i] / ul;
    }
    assert_eq!(refused_mode(ModalAnalysis::check(m, k, bad)), j + 1);
    // φ_j := φ_{j+1}.
    let mut bad = copy(eig);
    for i in 0..n {
        bad.vectors[(i, j)] = bad.vectors[(i, j + 1)];
    }
    let named = refused_mode(ModalAnalysis::check(m, k, bad));
    assert!(named == j + 1 || named == j + 2, "named mode {named}");
    // k²_j·(1 + 1e-7).
    let mut bad = copy(eig);
    bad.values[j] *= 1.0 + 1e-7;
    assert_eq!(refused_mode(ModalAnalysis::check(m, k, bad)), j + 1);
}

#[test]
fn a_corrupted_sparse_chain_at_n_3000_is_refused_naming_the_mode() {
    let (m, k, eig) = uniform_chain(3000);
    let a = ModalAnalysis::check(&m, &k, copy(&eig)).unwrap();
    assert_eq!(a.checks.residual_method, CheckMethod::Exact);
    assert!(a.checks.orthogonality_max <= 1e-10);
    corruptions_are_refused(&m, &k, &eig, 1234);
    corruptions_are_refused(&m, &k, &eig, 2);
}

#[test]
fn a_corrupted_dense_pencil_at_n_3000_is_refused_naming_the_mode() {
    let (m, k, eig) = dense_known(3000);
    let a = ModalAnalysis::check(&m, &k, copy(&eig)).unwrap();
    let randomized = CheckMethod::Randomized {
        probes: beatlab::rules::RANDOMIZED_PROBES,
    };
    assert_eq!(a.checks.residual_method, randomized);
    assert_eq!(a.checks.orthogonality_method, randomized);
    // Mass-orthonormal shapes to 1e-10, and every eigenvalue certified.
    assert!(a.checks.orthogonality_max <= 1e-10, "{:?}", a.checks);
    assert!(a.relative_accuracy.iter().all(|b| b.unwrap() <= 1e-8));
    corruptions_are_refused(&m, &k, &eig, 1500);
}

/// ‖x‖₂ of each column of a p × n probe result against the exact values:
/// est/exact within [lo, hi] for every column.
#[track_caller]
fn within(est: &[f64], exact: &[f64], lo: f64, hi: f64) {
    for (j, (e, x)) in est.iter().zip(exact).enumerate() {
        let r = e / x;
        assert!(
            (lo..=hi).contains(&r),
            "mode {}: estimate {e:e}, exact {x:e}",
            j + 1
        );
    }
}

#[test]
fn the_probes_estimate_the_exact_checks_at_n_500() {
    let n = 500;
    for (m, k) in [random_chain(n, 3), dense_pencil(n, 4)] {
        let eig = eigen::solve(&m, &k).unwrap();
        let exact_checks = ModalAnalysis::check(&m, &k, eig.clone()).unwrap().checks;
        // Every vector moved by 1e-8 relative: residuals and orthogonality
        // well above rounding, where est/exact is √(χ²₁₆/16).
        let mut rng = Rng(5);
        let mut moved = eig.clone();
        for j in 0..n {
            for i in 0..n {
                moved.vectors[(i, j)] *= 1.0 + 1e-8 * rng.normal();
            }
        }
        for g in [&eig, &moved] {
            let p = products::ModeProducts::new(&m, &k, &g.vectors);
            let exact = checks::Measured::exact(&p, &g.values);
            let mut c = accuracy::Certifier::deferred(&m, &k, accuracy::Refinement::None);
            let large = large::measure(&m, &k, g, &mut c);
            let gram = g.vectors.transpose() * &p.mphi;
            let rows: Vec<f64> = (0..n)
                .map(|i| {
                    let r2: f64 = (0..n)
                        .map(|j| (gram[(i, j)] - if i == j { 1.0 } else { 0.0 }).powi(2))
                        .sum();
                    r2.sqrt()
                })
                .collect();
            let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
            if std::ptr::eq(g, &moved) {
                // P(√(χ²₁₆/16) ∉ [0.3, 2]) < 1e-6 per mode.
                within(&large.measured.residual, &exact.residual, 0.3, 2.0);
                within(&large.measured.orthogonality, &rows, 0.3, 2.0);
            } else {
                // Rounding noise, measured two ways: the maxima agree to a
                // factor 4 (residuals), and the row 2-norms lie between the
                // largest entry and √n times it (orthogonality).
                within(
                    &[max(&large.measured.residual)],
                    &[max(&exact.residual)],
                    0.25,
                    4.0,
                );
                let o = max(&large.measured.orthogonality) / exact_checks.orthogonality_max;
                assert!((0.25..=4.0 * (n as f64).sqrt()).contains(&o), "{o}");
            }
            // The probabilistic b_M bounds the exact one's residual part.
            let mut exact_c =
                accuracy::Certifier::new(&m, &k, accuracy::Refinement::None, None).unwrap();
            let exact_bm = exact_c.normwise(&g.values, &p);
            for j in 0..n {
                assert!(
                    large.normwise[j] >= 0.1 * exact_bm[j],
                    "mode {}: b_M {:e} vs exact {:e}",
                    j + 1,
                    large.normwise[j],
                    exact_bm[j]
                );
            }
        }
    }
}
