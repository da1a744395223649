//! Moved from `crates/beatlab/src/text.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::text::g;

#[test]
fn general_format() {
    assert_eq!(g(14.0, 6), "14");
    assert_eq!(g(347.888951297, 9), "347.888951");
    assert_eq!(g(21_500_000.0, 9), "21500000");
    assert_eq!(g(1.2345e-17, 3), "1.23e-17");
    assert_eq!(g(-0.5, 4), "-0.5");
    assert_eq!(g(f64::INFINITY, 4), "∞");
}
