//! Moved from `crates/beatlab/src/sparse/tests_lanczos.rs` (a submodule of
//! `sparse`'s tests; issue 27: the library compiles once).
//!
//! Unit tests of the Lanczos process: thick restarts, locked vectors,
//! reproducibility, and partial reorthogonalisation against the full one
//! (the basis semi-orthogonal, the same eigenvalues, the chain's closed form).

use super::*;
use beatlab::__internals::sparse::kernels;

#[test]
fn lanczos_restarts_lock_and_extend_a_locked_set() {
    // K = diag(1…n), M = I: θ_i = 1/i; a small basis forces restarts.
    let n = 400;
    let k = SparseSym::from_diagonal(&(1..=n).map(|i| i as f64).collect::<Vec<_>>()).unwrap();
    let m = SparseSym::from_diagonal(&vec![1.0; n]).unwrap();
    let s = SymbolicFactor::new(&SparseSym::combine(1.0, &k, 0.0, &m)).unwrap();
    let f = s.factor_shifted(&k, &m, 0.0, FactorKind::Llt).unwrap();
    let op = kernels::Mass::new(&m);
    let mut rng = Rng::new();
    let ritz = Lanczos::new(&f, &op, n, 9).run(4, None, &mut rng).unwrap();
    assert!(ritz.restarts > 0);
    for (i, t) in ritz.theta.iter().enumerate() {
        assert!((t - 1.0 / (i + 1) as f64).abs() < 1e-13, "θ_{i} = {t}");
    }
    assert_unit_vectors(&ritz.vectors, n, 0..4);
    // Locked: the first two; the run must find the next two, and keep the
    // locked pairs as given.
    let locked = (ritz.theta[..2].to_vec(), ritz.vectors[..2 * n].to_vec());
    let more = Lanczos::new(&f, &op, n, 12)
        .run(4, Some((&locked.0, &locked.1)), &mut rng)
        .unwrap();
    assert_eq!(more.theta.len(), 4);
    assert!((more.theta[2] - 1.0 / 3.0).abs() < 1e-13 && (more.theta[3] - 0.25).abs() < 1e-13);
    for (a, b) in more.theta[..2].iter().zip(&locked.0) {
        assert!(
            (a - b).abs() <= 4.0 * f64::EPSILON * b,
            "locked θ {a} vs {b}"
        );
    }
    assert_unit_vectors(&more.vectors, n, 0..4);
    // The same input gives the same bits: values, vectors and the counts.
    let again = Lanczos::new(&f, &op, n, 9)
        .run(4, None, &mut Rng::new())
        .unwrap();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&again.theta), bits(&ritz.theta));
    assert_eq!(bits(&again.vectors), bits(&ritz.vectors));
    assert_eq!(
        (again.iterations, again.restarts, again.full_steps),
        (ritz.iterations, ritz.restarts, ritz.full_steps)
    );
}

/// Columns `cols` of the n-row column-major `vectors` are ±e_j (j = the
/// column): the eigenvectors of K = diag(1…n), M = I for θ_j = 1/(j + 1).
/// The M-norm is 1 to the basis' M-orthonormality (10⁻¹³, the bound of the
/// full reorthogonalisation in the next test); every other component is
/// below 10⁻⁹. (Measured: 4·10⁻¹⁶, 10⁻¹³, 7·10⁻¹², 5·10⁻¹⁰ for θ = 1, ½,
/// ⅓, ¼, so ‖OP x − θx‖ = 4·10⁻¹⁰ for θ = ¼, while the convergence test's
/// estimate ρ = |β_m y_m| claims 10⁻¹⁴·θ: the estimate is optimistic here;
/// the eigenvalues, second order in the vector error, are not affected.)
fn assert_unit_vectors(vectors: &[f64], n: usize, cols: std::ops::Range<usize>) {
    for j in cols {
        let v = &vectors[j * n..(j + 1) * n];
        assert!(
            (v[j].abs() - 1.0).abs() <= 1e-13,
            "vector {j}: component {j} = {}",
            v[j]
        );
        let off = v
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != j)
            .fold(0.0f64, |a, (_, x)| a.max(x.abs()));
        assert!(off <= 1e-9, "vector {j}: off-diagonal component {off:e}");
    }
}

#[test]
fn partial_reorthogonalisation_keeps_the_basis_semi_orthogonal_and_the_eigenvalues() {
    // A fixed–fixed chain (λ_j = 4sin²(jπ/(2(n+1))), band factor), a graded
    // chain with a consistent (non-diagonal) M, and a 2-D grid (faer's factor):
    // the wanted θ converge fast, so orthogonality is lost within a few steps.
    let n = 3000;
    let chain = grid(1, n, -2.0);
    let graded: Vec<(usize, usize, f64)> = (0..n)
        .flat_map(|j| {
            let m = 1.0 + (j % 7) as f64;
            let mut t = vec![(j, j, 4.0 * m)];
            if j + 1 < n {
                t.extend([(j, j + 1, m), (j + 1, j, m)]);
            }
            t
        })
        .collect();
    let graded = SparseSym::from_triplets(n, &graded).unwrap();
    let identity = SparseSym::from_diagonal(&vec![1.0; n]).unwrap();
    let plane = grid(40, 60, 0.0);
    let plane_mass = SparseSym::from_diagonal(&vec![1.0; 2400]).unwrap();
    for (k, m) in [
        (&chain, &identity),
        (&chain, &graded),
        (&plane, &plane_mass),
    ] {
        let dim = k.dim();
        let s = SymbolicFactor::new(&SparseSym::combine(1.0, k, 1.0, m)).unwrap();
        let f = s.factor_shifted(k, m, 0.0, FactorKind::Llt).unwrap();
        let op = kernels::Mass::new(m);
        let run = |r| {
            Lanczos::new(&f, &op, dim, 40)
                .with(r)
                .measuring(BasisLoss::Measure)
                .run(10, None, &mut Rng::new())
                .unwrap()
        };
        let (full, partial) = (
            run(Reorthogonalisation::Full),
            run(Reorthogonalisation::Partial),
        );
        let (full_loss, partial_loss) = (full.basis_loss.unwrap(), partial.basis_loss.unwrap());
        assert!(
            partial_loss <= 2.0 * f64::EPSILON.sqrt(),
            "{partial_loss:e}"
        );
        assert!(full_loss <= 1e-13, "{full_loss:e}");
        assert!(
            partial.full_steps < partial.iterations - 2,
            "{} of {}",
            partial.full_steps,
            partial.iterations
        );
        assert_eq!(full.full_steps, full.iterations - 2);
        for (a, b) in full.theta.iter().zip(&partial.theta) {
            assert!((a - b).abs() <= 1e-12 * a.abs(), "θ {a} vs {b}");
        }
    }
    // The chain against its closed form, through the entry point.
    let r = lowest_modes(&identity, &chain, 10, Shift::Zero).unwrap();
    for (j, l) in r.eigenvalues.iter().enumerate() {
        let half = (j + 1) as f64 * std::f64::consts::PI / (2 * (n + 1)) as f64;
        let exact = 4.0 * half.sin().powi(2);
        assert!(
            (l - exact).abs() <= 1e-12 * exact,
            "λ_{} = {l} vs {exact}",
            j + 1
        );
    }
}
