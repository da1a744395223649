//! Moved from `crates/beatlab/src/error/number.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::error::number::fmt_value;

#[test]
fn plain_in_the_middle_scientific_at_the_ends() {
    let cases: [(f64, &str); 14] = [
        (0.0, "0"),
        (-0.0, "-0"),
        (2500.0, "2500"),
        (0.1, "0.1"),
        (1e-4, "0.0001"),
        (9.99e-5, "9.99e-5"),
        (999_999.5, "999999.5"),
        (1e6, "1e6"),
        (-2.5e6, "-2.5e6"),
        (1e308, "1e308"),
        (f64::MAX, "1.7976931348623157e308"),
        (5e-324, "5e-324"),
        (f64::INFINITY, "inf"),
        (f64::NAN, "NaN"),
    ];
    for (x, want) in cases {
        assert_eq!(fmt_value(x), want, "{x:e}");
    }
}

/// Every printed value reads back as the same f64 and is short.
#[test]
fn every_value_round_trips_in_at_most_24_characters() {
    let mut x = 3.7e-320_f64;
    while x.is_finite() {
        for v in [x, -x, x * 1.000_000_000_000_1] {
            let s = fmt_value(v);
            assert_eq!(s.parse::<f64>().unwrap(), v, "{s}");
            assert!(s.len() <= 24, "{s}");
        }
        x *= 7.3;
    }
}
