//! Moved from `crates/beatlab/src/facade/modes/shift.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::facade::modes::shift::*;
use beatlab::sparse::SparseSym;

/// ν(τ) of a list of eigenvalues.
fn count(eigenvalues: &[f64], tau: f64) -> Option<usize> {
    Some(eigenvalues.iter().filter(|&&l| l < tau).count())
}

/// σ is within a factor of 10 of λₑ.
fn near(sigma: f64, lambda: f64) -> bool {
    sigma < 0.0 && (0.1..=10.0).contains(&(-sigma / lambda))
}

#[test]
fn the_shift_lands_within_ten_of_the_lowest_elastic_eigenvalue() {
    let (s, floor, ceiling) = (1e-3, 4.4e-10, 2e4);
    // A free chain of 10⁶ masses (one rigid mode, λₑ = 9.87e-9 ≪ s) and
    // of 10⁵ (λₑ = 9.87e-7); two rigid modes; λₑ just above a τ_j and
    // just below one; λₑ above s (the search goes up); no rigid mode.
    for (eigenvalues, lambda) in [
        (vec![0.0, 9.87e-9, 3.95e-8, 8.9e-8], 9.87e-9),
        (vec![0.0, 9.87e-7, 3.95e-6, 8.9e-6], 9.87e-7),
        (vec![0.0, 0.0, 2e-5, 3e-5], 2e-5),
        (vec![0.0, 1.0001e-7, 1.0], 1.0001e-7),
        (vec![0.0, 0.9999e-7, 1.0], 0.9999e-7),
        (vec![0.0, 3.0, 7.0], 3.0),
        (vec![0.0, 1e-3, 7.0], 1e-3),
        (vec![2e-8, 5e-8], 2e-8),
    ] {
        let mut asked = 0;
        let sigma = search(s, floor, ceiling, |tau| {
            asked += 1;
            count(&eigenvalues, tau)
        });
        assert!(near(sigma, lambda), "{eigenvalues:?}: σ = {sigma:e}");
        // At most 4 counts down (10⁻³ … 10⁻⁹ ≥ the floor) and 3 up
        // (10⁻¹ … 10³ ≤ the ceiling).
        assert!(asked <= 7, "{eigenvalues:?}: {asked} counts");
    }
}

#[test]
fn the_highest_eigenvalue_is_bracketed_to_its_width() {
    // K = diag(1, 5, 9) with M = I: λ_n = 9 = max K_ii/M_ii (the lower
    // end of the search); and a 2 × 2 K whose λ_n = 3 + √2 lies above
    // its largest diagonal ratio 4.
    let m = SparseSym::from_diagonal(&[1.0; 3]).unwrap();
    let k = SparseSym::from_diagonal(&[1.0, 5.0, 9.0]).unwrap();
    let (lo, hi) = highest_eigenvalue(&m, &k, 1e4, |tau| count(&[1.0, 5.0, 9.0], tau));
    assert!(
        lo <= 9.0 && 9.0 < hi && hi <= lo * (1.0 + HIGHEST_WIDTH),
        "{lo} {hi}"
    );
    let m2 = SparseSym::from_diagonal(&[1.0; 2]).unwrap();
    let k2 =
        SparseSym::from_triplets(2, &[(0, 0, 2.0), (1, 1, 4.0), (0, 1, 1.0), (1, 0, 1.0)]).unwrap();
    let lambda = [3.0 - 2f64.sqrt(), 3.0 + 2f64.sqrt()];
    let mut asked = 0;
    let (lo, hi) = highest_eigenvalue(&m2, &k2, 1e6, |tau| {
        asked += 1;
        count(&lambda, tau)
    });
    assert!(lo <= lambda[1] && lambda[1] < hi, "{lo} {hi}");
    assert!(hi <= lo * (1.0 + HIGHEST_WIDTH));
    assert!(asked <= 32, "{asked} counts");
}

#[test]
fn without_an_interval_the_shift_stays_at_s() {
    let (s, floor, ceiling) = (1e-3, 4.4e-10, 2e4);
    // Only rigid modes (and one below the floor, taken for rigid); an
    // elastic eigenvalue past the ceiling; a count that fails at once.
    for eigenvalues in [vec![0.0, 0.0], vec![0.0, 1e-11], vec![0.0, 1e6]] {
        let sigma = search(s, floor, ceiling, |tau| count(&eigenvalues, tau));
        assert_eq!(sigma, -s, "{eigenvalues:?}");
    }
    assert_eq!(search(s, floor, ceiling, |_| None), -s);
    // A count that fails further down keeps what was found above it:
    // here λₑ = 2e-5 lies in [1e-5, 1e-3), counted before τ = 1e-7 fails.
    let counts = |tau: f64| (tau > 5e-6).then(|| usize::from(tau > 2e-5) + 1);
    assert!(near(search(s, floor, ceiling, counts), 2e-5));
}
