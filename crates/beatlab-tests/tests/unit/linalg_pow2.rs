//! Moved from `crates/beatlab/src/linalg/pow2.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::linalg::pow2::*;

#[test]
fn the_exponent_brackets_the_value() {
    for x in [
        1e-300,
        -3e-7,
        1.0,
        1.5,
        2.0,
        -7e11,
        1e300,
        f64::MIN_POSITIVE,
    ] {
        let e = binary_exponent(x).unwrap();
        let m = x.abs() / 2f64.powi(e);
        assert!((1.0..2.0).contains(&m), "{x}: {m}");
    }
    for x in [0.0, f64::from_bits(1), f64::INFINITY, f64::NAN] {
        assert_eq!(binary_exponent(x), None, "{x}");
    }
}

#[test]
fn ldexp_is_exact_across_the_range() {
    assert_eq!(ldexp(1.0, -1074), f64::from_bits(1));
    assert_eq!(ldexp(3.0, 2000), f64::INFINITY);
    assert_eq!(ldexp(ldexp(1e-300, 1200), -1200), 1e-300);
    assert_eq!(ldexp(1.5, 10), 1536.0);
}
