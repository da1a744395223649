//! Moved from `crates/beatlab/src/sparse/checks.rs` (its `tests` module; issue 27: the library compiles once).

#[test]
fn norm2_is_exact_on_pythagorean_triples_at_every_scale() {
    for scale in [1.0, 1e-200, 1e200, 1e-300] {
        let x: Vec<f64> = [3.0, 4.0, 12.0].iter().map(|v| v * scale).collect();
        let want = 13.0 * scale;
        assert!(
            (beatlab::__internals::sparse::checks::norm2(&x) - want).abs()
                <= 4.0 * f64::EPSILON * want,
            "{scale:e}"
        );
    }
    assert_eq!(beatlab::__internals::sparse::checks::norm2(&[0.0; 5]), 0.0);
}
