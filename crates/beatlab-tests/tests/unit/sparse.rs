//! Moved from `crates/beatlab/src/sparse/mod.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Unit tests of the sparse module's parts: the matrix (assembly, checks,
//! products), the factorisations (orderings, solves, inertia, errors), the
//! kernels (against naive loops, and the same bits whatever the number of
//! threads), the compensated residual (against exact integer arithmetic),
//! the Lanczos (restarts, locking, partial reorthogonalisation:
//! `tests_lanczos.rs`) and the entry point's refusals. Numeric assertions are
//! in residual form with c·n·ε tolerances.

use beatlab::__internals::sparse::faer_factor::fill_free;
use beatlab::__internals::sparse::kernels::{
    dots, gram, max_abs, project, scale, subtract, transform, update, ROWS,
};
use beatlab::__internals::sparse::lanczos::{BasisLoss, Lanczos, Reorthogonalisation, Rng};
use beatlab::__internals::sparse::matrix::PARALLEL_MIN_DIM;
use beatlab::__internals::sparse::residual::{residuals, Bounds};
use beatlab::error::SparseError;
use beatlab::sparse::*;

#[path = "sparse_lanczos.rs"]
mod lanczos;

/// The 5-point Laplacian of an a × b grid plus `shift`·I (rows y fastest).
fn grid(a: usize, b: usize, shift: f64) -> SparseSym {
    let mut t = Vec::new();
    for x in 0..a {
        for y in 0..b {
            let p = x * b + y;
            t.push((p, p, 4.0 + shift));
            for (q, ok) in [(p + b, x + 1 < a), (p + 1, y + 1 < b)] {
                if ok {
                    t.extend([(p, q, -1.0), (q, p, -1.0)]);
                }
            }
        }
    }
    SparseSym::from_triplets(a * b, &t).unwrap()
}

/// The 7-point Laplacian of an a × b × c grid (the last index fastest).
fn cube(a: usize, b: usize, c: usize) -> SparseSym {
    let mut t = Vec::new();
    for x in 0..a {
        for y in 0..b {
            for z in 0..c {
                let p = (x * b + y) * c + z;
                t.push((p, p, 6.0));
                for (q, ok) in [
                    (p + b * c, x + 1 < a),
                    (p + c, y + 1 < b),
                    (p + 1, z + 1 < c),
                ] {
                    if ok {
                        t.extend([(p, q, -1.0), (q, p, -1.0)]);
                    }
                }
            }
        }
    }
    SparseSym::from_triplets(a * b * c, &t).unwrap()
}

fn dense(a: &SparseSym) -> faer::Mat<f64> {
    faer::Mat::from_fn(a.dim(), a.dim(), |i, j| a.get(i, j))
}

fn pseudo_random(n: usize, seed: u64) -> Vec<f64> {
    (0..n)
        .map(|i| ((i as u64 * 2654435761 + seed) % 1000) as f64 / 500.0 - 1.0)
        .collect()
}

#[test]
fn triplets_are_summed_checked_and_symmetrised() {
    let t = [
        (0, 0, 1.0),
        (0, 0, 2.0),
        (1, 0, -1.0),
        (0, 1, -1.0),
        (2, 2, 5.0),
    ];
    let a = SparseSym::from_triplets(3, &t).unwrap();
    assert_eq!(
        (a.dim(), a.nnz(), a.get(0, 0), a.get(1, 0), a.get(1, 1)),
        (3, 4, 3.0, -1.0, 0.0)
    );
    assert_eq!(a.diagonal(), vec![3.0, 0.0, 5.0]);
    assert!((a.norm_fro() - (9.0f64 + 1.0 + 1.0 + 25.0).sqrt()).abs() < 1e-15);
    // A tiny asymmetry (within 16ε·max|a|) is averaged away, pattern united.
    let tiny = [(0, 0, 1.0), (1, 1, 1.0), (0, 1, 1e-17)];
    let b = SparseSym::from_triplets(2, &tiny).unwrap();
    assert_eq!((b.get(0, 1), b.get(1, 0), b.nnz()), (5e-18, 5e-18, 4));
    let e = SparseSym::from_triplets(2, &[(2, 0, 1.0)]).unwrap_err();
    assert!(
        matches!(
            e,
            SparseError::Entry {
                row: 2,
                col: 0,
                dim: 2,
                ..
            }
        ),
        "{e}"
    );
    let e = SparseSym::from_triplets(2, &[(0, 0, f64::NAN)]).unwrap_err();
    assert!(e.to_string().contains("not finite"), "{e}");
}

#[test]
fn products_combinations_and_conversions_match_dense() {
    let a = grid(7, 5, 0.3);
    let n = a.dim();
    let x = pseudo_random(n, 3);
    let mut y = vec![0.0; n];
    a.mul_vec(&x, &mut y);
    let d = dense(&a);
    for i in 0..n {
        let want: f64 = (0..n).map(|j| d[(i, j)] * x[j]).sum();
        assert!((y[i] - want).abs() < 1e-14);
    }
    let m = SparseSym::from_diagonal(&vec![2.0; n]).unwrap();
    let c = SparseSym::combine(1.0, &a, -2.15, &m);
    assert!(c.same_pattern(&SparseSym::combine(1.0, &a, 0.0, &m)));
    assert_eq!(c.get(0, 0), a.get(0, 0) - 2.15 * 2.0);
    assert_eq!(c.nnz(), a.nnz());
    let (lo, hi) = a.gershgorin();
    assert!((lo - 0.3).abs() < 1e-15 && (hi - 8.3).abs() < 1e-15);
    let lower = a.to_faer_lower();
    assert_eq!(lower.compute_nnz(), (a.nnz() + n) / 2);
    assert_eq!(a.to_faer().compute_nnz(), a.nnz());
}

#[test]
fn the_natural_order_is_kept_only_when_it_does_not_fill() {
    assert!(fill_free(&grid(1, 50, 0.0)));
    assert!(!fill_free(&grid(6, 6, 0.0)));
    // A star: centre last eliminates without fill, centre first fills it all.
    let star = |centre: usize| {
        let mut t: Vec<_> = (0..6).map(|i| (i, i, 6.0)).collect();
        for i in (0..6).filter(|&i| i != centre) {
            t.extend([(i, centre, -1.0), (centre, i, -1.0)]);
        }
        SparseSym::from_triplets(6, &t).unwrap()
    };
    assert!(fill_free(&star(5)) && !fill_free(&star(0)));
    let s = SymbolicFactor::new(&grid(1, 50, 0.0)).unwrap();
    assert_eq!(s.factor_nnz(), 99);
}

/// ‖Ax − b‖∞ / (‖A‖_F‖x‖∞) after x = A⁻¹b.
fn solve_residual(a: &SparseSym, f: &Factor) -> f64 {
    let n = a.dim();
    let b = pseudo_random(n, 11);
    let mut x = b.clone();
    f.solve_in_place(&mut x);
    let mut ax = vec![0.0; n];
    a.mul_vec(&x, &mut ax);
    let top = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    ax.iter()
        .zip(&b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
        / (a.norm_fro() * top)
}

#[test]
fn factorisations_solve_and_count_negative_pivots() {
    let mut supernodal = false;
    for (a, b, c) in [(1, 1, 300), (1, 11, 13), (16, 16, 16)] {
        let k = cube(a, b, c);
        let s1 = |i: usize, d: usize| {
            2.0 - 2.0 * (i as f64 * std::f64::consts::PI / (d + 1) as f64).cos()
        };
        let mut eig: Vec<f64> = (1..=a.min(4))
            .flat_map(|i| {
                (1..=b.min(4))
                    .flat_map(move |j| (1..=c.min(8)).map(move |l| s1(i, a) + s1(j, b) + s1(l, c)))
            })
            .collect();
        eig.sort_by(f64::total_cmp);
        let n = k.dim();
        let m = SparseSym::from_diagonal(&vec![1.0; n]).unwrap();
        let s = SymbolicFactor::new(&SparseSym::combine(1.0, &k, 0.0, &m)).unwrap();
        let llt = s.factor_shifted(&k, &m, -0.1, FactorKind::Llt).unwrap();
        supernodal |= s.is_supernodal();
        assert!(solve_residual(&SparseSym::combine(1.0, &k, 0.1, &m), &llt) < 1e-15 * n as f64);
        // Inside the spectrum: LDLᵀ, its inertia against the closed form.
        let sigma = 0.5 * (eig[6] + eig[7]);
        let ldlt = s.factor_shifted(&k, &m, sigma, FactorKind::Ldlt).unwrap();
        assert_eq!(ldlt.negative_pivots(), 7, "{a} × {b} × {c}");
        let shifted = SparseSym::combine(1.0, &k, -sigma, &m);
        assert!(solve_residual(&shifted, &ldlt) < 1e-12, "{a} × {b} × {c}");
        let e = s
            .factor_shifted(&k, &m, sigma, FactorKind::Llt)
            .unwrap_err();
        assert!(
            matches!(e, SparseError::NotPositiveDefinite { shift: Some(_), coordinate, .. } if coordinate < n)
        );
        // Several columns at once, as one at a time.
        let mut many: Vec<f64> = pseudo_random(3 * n, 5);
        let mut one = many[n..2 * n].to_vec();
        ldlt.solve_columns_in_place(&mut many, 3);
        ldlt.solve_in_place(&mut one);
        assert!(one
            .iter()
            .zip(&many[n..2 * n])
            .all(|(p, q)| (p - q).abs() <= 1e-12 * p.abs().max(1.0)));
    }
    assert!(
        supernodal,
        "the 16³ cube exercises faer's supernodal factor"
    );
    // faer's plan wants its exact pattern, the band plan entries within
    // its band: a chain fits the band of a 3 × 3 grid, not the reverse.
    for (plan, values) in [
        (grid(6, 6, 0.0), grid(1, 36, 0.0)),
        (grid(1, 9, 0.0), grid(3, 3, 0.0)),
    ] {
        let e = SymbolicFactor::new(&plan)
            .unwrap()
            .factor(&values, FactorKind::Llt)
            .unwrap_err();
        assert!(matches!(e, SparseError::PatternMismatch { .. }), "{e}");
    }
    let band = SymbolicFactor::new(&grid(3, 3, 0.0)).unwrap();
    assert!(band.factor(&grid(1, 9, 0.0), FactorKind::Llt).is_ok());
}

#[test]
fn kernels_match_naive_loops_and_do_not_depend_on_threads() {
    let n = 3 * ROWS + 17;
    let (cols, big) = (5, PARALLEL_MIN_DIM + 3);
    let check = |n: usize| {
        let v = pseudo_random(n * cols, 1);
        let d: Vec<f64> = pseudo_random(n, 2).iter().map(|x| 1.5 + x).collect();
        let mut w = pseudo_random(n, 3);
        let mut h = vec![0.0; cols];
        let coefs = [(1, 0.25), (3, -0.5)];
        let mut naive = w.clone();
        for &(c, a) in &coefs {
            (0..n).for_each(|i| naive[i] -= a * v[c * n + i]);
        }
        let norm2 = project(&v, n, &d, &coefs, &mut w, &mut h);
        assert!(w.iter().zip(&naive).all(|(a, b)| a == b));
        for c in 0..cols {
            let want: f64 = (0..n).map(|i| v[c * n + i] * d[i] * naive[i]).sum();
            assert!((h[c] - want).abs() < 1e-12 * n as f64);
        }
        let want: f64 = (0..n).map(|i| naive[i] * d[i] * naive[i]).sum();
        assert!((norm2 - want).abs() < 1e-12 * want);
        let mut w2 = w.clone();
        let all: Vec<(usize, f64)> = h.iter().copied().enumerate().collect();
        let after = update(&v, n, &d, &all, &mut w);
        subtract(&v, n, &all, &mut w2);
        assert!(w == w2 && after > 0.0);
        let mut h2 = vec![0.0; cols];
        dots(&v, n, &w, &mut h2);
        let g = gram(&v, n, cols, Some(&d));
        let want: f64 = (0..n).map(|i| v[n + i] * d[i] * v[2 * n + i]).sum();
        assert!((g[cols + 2] - want).abs() < 1e-12 * n as f64);
        assert_eq!(g[cols + 2], g[2 * cols + 1]);
        let y: Vec<f64> = pseudo_random(cols * 2, 9);
        let mut vt = v.clone();
        transform(&mut vt, n, cols, &y, 2);
        let want: f64 = (0..cols).map(|c| v[c * n + 7] * y[cols + c]).sum();
        assert!((vt[n + 7] - want).abs() < 1e-14);
        let top = max_abs(&w);
        assert_eq!(top, w.iter().fold(0.0f64, |m, x| m.max(x.abs())));
        assert!(top > 0.0);
        let mut ws = w.clone();
        scale(&mut ws, -0.75);
        assert!(ws.iter().zip(&w).all(|(a, b)| *a == -0.75 * b));
        (h, h2, g, vt, top, ws)
    };
    check(n);
    let parallel = check(big);
    let serial = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| check(big));
    assert!(
        parallel == serial,
        "the block sums must not depend on the threads"
    );
}

#[test]
fn compensated_residual_is_exact_where_plain_arithmetic_cancels() {
    // K = tridiag(−1, 2, −1), M = I, φ_i = 1 + i·2⁻⁴⁰, λ = 2⁻⁴⁵: every row of
    // Kφ − λφ is an integer multiple of 2⁻⁸⁵, computed exactly in i128.
    let n = 6;
    let k = grid(1, n, -2.0);
    let m = SparseSym::from_diagonal(&vec![1.0; n]).unwrap();
    let phi: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 * 2f64.powi(-40)).collect();
    let lambda = 2f64.powi(-45);
    let (mut r, mut e) = (vec![0.0; n], vec![0.0; n]);
    residuals(&k, &m, &[lambda], &phi, &mut r, Bounds::Store(&mut e));
    for p in 0..n {
        let scaled = |i: usize| (1i128 << 40) + i as i128; // φ_i·2⁴⁰
        let mut exact = (2 * scaled(p)) << 45;
        for q in [p.wrapping_sub(1), p + 1].into_iter().filter(|&q| q < n) {
            exact -= scaled(q) << 45;
        }
        exact -= scaled(p); // λφ_p·2⁸⁵
        let exact = exact as f64 * 2f64.powi(-85);
        assert!((r[p] - exact).abs() <= e[p], "row {p}: {} vs {exact}", r[p]);
        assert!(e[p] <= 4.0 * f64::EPSILON * exact.abs() + 1e-40);
    }
}

#[test]
fn the_pencil_plan_is_the_plan_of_the_union_pattern() {
    let diag = |n: usize| SparseSym::from_diagonal(&vec![1.0; n]).unwrap();
    for k in [
        grid(1, 50, 0.0),
        grid(3, 3, 0.0),
        grid(6, 6, 0.0),
        cube(4, 4, 4),
    ] {
        let n = k.dim();
        for m in [diag(n), grid(1, n, 0.0)] {
            let pencil = SymbolicFactor::for_pencil(&k, &m).unwrap();
            let union = SymbolicFactor::new(&SparseSym::combine(1.0, &k, 1.0, &m)).unwrap();
            assert_eq!(pencil.factor_nnz(), union.factor_nnz(), "n = {n}");
            assert_eq!(pencil.is_supernodal(), union.is_supernodal());
        }
    }
}

#[test]
fn the_entry_point_refuses_what_it_cannot_do() {
    let k = grid(1, 6, -2.0);
    let m = SparseSym::from_diagonal(&[1.0; 6]).unwrap();
    let refused = |r: beatlab::Result<LowestModes>| match r {
        Err(beatlab::Error::Sparse(e)) => e,
        other => panic!("{other:?}"),
    };
    assert!(matches!(
        refused(lowest_modes(&m, &k, 0, Shift::Zero)),
        SparseError::ModeRequest { count: 0, .. }
    ));
    let e = refused(lowest_modes(&m, &k, 2, Shift::Below(f64::NAN)));
    assert!(e.to_string().contains("not finite"), "{e}");
    let small = SparseSym::from_diagonal(&[1.0; 5]).unwrap();
    assert!(matches!(
        refused(lowest_modes(&small, &k, 2, Shift::Zero)),
        SparseError::DimensionMismatch { .. }
    ));
    // σ between λ₄ and λ₅ of 6: only two modes lie above it.
    let lam = |j: f64| 4.0 * (j * std::f64::consts::PI / 14.0).sin().powi(2);
    let e = refused(lowest_modes(
        &m,
        &k,
        3,
        Shift::Above(0.5 * (lam(4.0) + lam(5.0))),
    ));
    assert!(
        matches!(
            e,
            SparseError::TooFewModesAbove {
                count: 3,
                available: 2,
                dim: 6,
                ..
            }
        ),
        "{e}"
    );
    let neg = SparseSym::from_diagonal(&[1.0, -1.0, 1.0, 1.0, 1.0, 1.0]).unwrap();
    let e = refused(lowest_modes(&neg, &k, 2, Shift::Zero));
    assert!(
        matches!(
            e,
            SparseError::NotPositiveDefinite {
                coordinate: 1,
                shift: None,
                ..
            }
        ),
        "{e}"
    );
    // The message counts from 1, as coordinate names do, and says what M needs.
    let e = e.to_string();
    assert!(
        e.contains("pivot at coordinate 2, 1-based")
            && e.contains("every coordinate needs inertia"),
        "{e}"
    );
    let massless = SparseSym::from_diagonal(&[1.0, 1.0, 0.0, 1.0, 1.0, 1.0]).unwrap();
    let e = refused(lowest_modes(&massless, &k, 2, Shift::Zero)).to_string();
    assert!(
        e.contains("coordinate 3, 1-based") && e.contains("massless"),
        "{e}"
    );
    let one = |v: f64| SparseSym::from_diagonal(&[v]).unwrap();
    let r = lowest_modes(&one(4.0), &one(6.0), 1, Shift::Zero).unwrap();
    assert_eq!((r.eigenvalues.len(), r.vector(0).len()), (1, 1));
    assert!((r.eigenvalues[0] - 1.5).abs() < 1e-15 && (r.vector(0)[0] - 0.5).abs() < 1e-15);
    let r = lowest_modes(&m, &k, 2, Shift::above_hz(0.0)).unwrap();
    assert!((r.frequencies_hz()[0] - lam(1.0).sqrt() / (2.0 * std::f64::consts::PI)).abs() < 1e-15);
    assert_eq!((r.modes_below_shift, r.searches), (0, 1));
}

/// The Lanczos matrix T holds θ = 1/(λ − σ), in the inverse units of the
/// pencil (≈ 1e-12 s² for steel): its eigendecomposition past 128 rows (a
/// basis of 2·count + 20 vectors, count ≥ 54) must not depend on that scale
/// (faer's divide and conquer has absolute tolerances; it reached a backward
/// error of 2e-10 here unscaled). Descending θ, residual ≤ 4mε‖T‖.
#[test]
fn the_lanczos_matrix_is_solved_whatever_its_units() {
    let m = 300;
    for scale in [1e-12, 1.0, 1e12] {
        let t: Vec<f64> = (0..m * m)
            .map(|p| {
                let (i, j): (usize, usize) = (p / m, p % m);
                scale
                    * match i.abs_diff(j) {
                        0 => 2.0 + (i as f64 / m as f64).powi(4) * 1e6,
                        1 => -1.0,
                        3 => 0.25,
                        _ => 0.0,
                    }
            })
            .collect();
        let (theta, y) = beatlab::__internals::sparse::kernels::eigen_desc(&t, m).unwrap();
        assert!(theta.windows(2).all(|w| w[0] >= w[1]));
        let norm = theta[0].abs().max(theta[m - 1].abs());
        let tol = 4.0 * m as f64 * f64::EPSILON * norm;
        for (k, th) in theta.iter().enumerate() {
            let v = &y[k * m..(k + 1) * m];
            let r = (0..m)
                .map(|i| {
                    let tv: f64 = (0..m).map(|j| t[i * m + j] * v[j]).sum();
                    (tv - th * v[i]).powi(2)
                })
                .sum::<f64>()
                .sqrt();
            assert!(r <= tol, "scale {scale:e}, θ_{k}: residual {r:e} > {tol:e}");
        }
    }
}
