//! Moved from `crates/beatlab/src/sparse/omega.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::sparse::omega::*;

/// A tridiagonal T whose Lanczos vectors are exactly orthogonal keeps
/// every estimate at the rounding level: the recurrence of exact
/// vectors (ω_jk = 0) propagates only the ϑ and ψ terms.
#[test]
fn estimates_start_at_the_rounding_level_and_grow() {
    let mut o = Omega::new();
    let mut worst = 0.0f64;
    for _ in 0..5 {
        let w = o.estimate(2.0, 1.0);
        worst = worst.max(w);
        o.accept(1.0);
    }
    assert!(worst < 1e-12, "{worst:e}");
    assert!(worst > 0.0);
}

#[test]
fn a_small_beta_asks_for_a_measurement_which_then_replaces_the_estimates() {
    let mut o = Omega::new();
    o.estimate(1.0, 1.0);
    o.accept(1.0);
    // β ≈ ε·‖T‖: w was nearly in the span of the basis.
    assert!(o.estimate(1.0, 1e-12) > semi_orthogonality());
    o.measured(&[1e-10, -2e-10], 0.5);
    assert_eq!(o.cur.len(), 3);
    let psi = ROUNDING * f64::EPSILON * o.norm / 0.5;
    assert_eq!(o.cur[0], 1e-10 / 0.5 + psi);
    assert_eq!(o.cur[1], -2e-10 / 0.5 - psi);
    o.estimate(1.0, 1.0);
    o.reset(1.0);
    assert!(o.cur[..3]
        .iter()
        .all(|w| *w == ROUNDING * f64::EPSILON * o.norm));
    assert!(o.estimate(1.0, 0.0).is_infinite());
}
