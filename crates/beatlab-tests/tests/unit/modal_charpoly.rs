//! Moved from `crates/beatlab/src/modal/charpoly.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::modal::charpoly::*;

#[test]
fn paper_values_exact() {
    let p = CharacteristicPolynomial::new(
        [[14.0, 6.0], [6.0, 6.0]],
        [[5000.0, 1500.0], [1500.0, 4750.0]],
    );
    assert_eq!((p.a, p.b, p.c), (48.0, 78500.0, 21_500_000.0));
    assert_eq!(p.discriminant, 78500f64.powi(2) - 4.0 * 48.0 * 21.5e6);
    let s = 125.0 * 8137f64.sqrt() / 24.0;
    let exact = [19625.0 / 24.0 - s, 19625.0 / 24.0 + s];
    for (r, e) in p.roots.iter().zip(exact) {
        assert!((r - e).abs() <= 1e-12 * e, "{r} vs {e}");
    }
}

#[test]
fn coincident_roots_are_exact() {
    // K = 250·M: both roots are 250 with Δ = 0 exactly.
    let p = CharacteristicPolynomial::new(
        [[14.0, 6.0], [6.0, 6.0]],
        [[3500.0, 1500.0], [1500.0, 1500.0]],
    );
    assert_eq!(p.discriminant, 0.0);
    assert_eq!(p.roots, [250.0, 250.0]);
}
