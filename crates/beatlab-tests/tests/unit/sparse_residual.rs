//! Moved from `crates/beatlab/src/sparse/residual.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::sparse::kernels::ROWS;
use beatlab::__internals::sparse::matrix::SparseSym;
use beatlab::__internals::sparse::matrix::PARALLEL_MIN_DIM;
use beatlab::__internals::sparse::residual::*;

/// tridiag(−1, 2, −1).
fn chain(n: usize) -> SparseSym {
    let mut t = Vec::new();
    for j in 0..n {
        t.push((j, j, 2.0));
        if j + 1 < n {
            t.push((j + 1, j, -1.0));
            t.push((j, j + 1, -1.0));
        }
    }
    SparseSym::from_triplets(n, &t).unwrap()
}

/// The norms ‖M⁻¹e_j‖_M summed row block by row block equal those of the
/// stored bounds E (to the rounding of the two summation orders), and R is
/// the same either way, over several row blocks, in parallel.
#[test]
fn rounding_bound_norms_match_the_stored_bounds() {
    let n = PARALLEL_MIN_DIM + 3 * ROWS + 17;
    let k = chain(n);
    let d: Vec<f64> = (0..n).map(|i| 1.0 + (i % 5) as f64 / 4.0).collect();
    let m = SparseSym::from_diagonal(&d).unwrap();
    let c = 5;
    let phi: Vec<f64> = (0..n * c)
        .map(|p| ((p * 37 % 101) as f64 - 50.0) / 17.0)
        .collect();
    let lambdas: Vec<f64> = (0..c).map(|j| 0.5 + j as f64).collect();
    let (mut r, mut e, mut r2) = (vec![0.0; n * c], vec![0.0; n * c], vec![0.0; n * c]);
    assert!(residuals(&k, &m, &lambdas, &phi, &mut r, Bounds::Store(&mut e)).is_empty());
    let inv_d: Vec<f64> = d.iter().map(|x| 1.0 / x).collect();
    let norms = residuals(
        &k,
        &m,
        &lambdas,
        &phi,
        &mut r2,
        Bounds::InverseDiagonalNorms(&inv_d),
    );
    assert!(r == r2, "R does not depend on what is done with E");
    for (j, got) in norms.iter().enumerate() {
        let col = &e[j * n..(j + 1) * n];
        let want: f64 = col
            .iter()
            .zip(&inv_d)
            .map(|(x, w)| x * x * w)
            .sum::<f64>()
            .sqrt();
        assert!(want > 0.0);
        assert!(
            (got - want).abs() <= 1e-12 * want,
            "mode {j}: {got:e} vs {want:e}"
        );
    }
}
