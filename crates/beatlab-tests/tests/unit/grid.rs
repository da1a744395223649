//! Moved from `crates/beatlab/src/grid.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::grid::*;

#[test]
fn ends_are_exact_and_both_roundings_agree_to_ulps() {
    for spacing in [Spacing::Linear, Spacing::Log] {
        for (a, b, n) in [(0.1, 40.0, 300), (0.5, 30.0, 200), (1000.0, 20.0, 7)] {
            for r in [Rounding::Step, Rounding::Fraction] {
                let v = spacing.points(a, b, n, r);
                assert_eq!((v[0], v[n - 1], v.len()), (a, b, n));
            }
            let s = spacing.points(a, b, n, Rounding::Step);
            let f = spacing.points(a, b, n, Rounding::Fraction);
            for (x, y) in s.iter().zip(&f) {
                assert!((x - y).abs() <= 64.0 * f64::EPSILON * x.abs(), "{x} {y}");
            }
        }
    }
}

#[test]
fn equations_of_the_points() {
    let lin = Spacing::Linear.points(1.0, 3.0, 5, Rounding::Step);
    assert_eq!(lin, vec![1.0, 1.5, 2.0, 2.5, 3.0]);
    let lin = Spacing::Linear.points(1.0, 3.0, 5, Rounding::Fraction);
    assert_eq!(lin, vec![1.0, 1.5, 2.0, 2.5, 3.0]);
    for r in [Rounding::Step, Rounding::Fraction] {
        let log = Spacing::Log.points(10.0, 1000.0, 3, r);
        assert!((log[1] - 100.0).abs() < 1e-12, "{log:?}");
    }
    // The two orders do round differently (which is why both are named).
    let s = Spacing::Log.points(0.1, 40.0, 300, Rounding::Step);
    let f = Spacing::Log.points(0.1, 40.0, 300, Rounding::Fraction);
    assert_ne!(s, f);
    // Fraction bits: START·(STOP/START)^(i/N).
    assert_eq!(f[7], 0.1 * (400.0f64).powf(7.0 / 299.0));
    assert_eq!(
        s[7],
        (7.0 * ((40.0f64.ln() - 0.1f64.ln()) / 299.0) + 0.1f64.ln()).exp()
    );
}

#[test]
fn split_and_count() {
    assert_eq!(split("1:2:3"), Ok(["1", "2", "3"]));
    assert_eq!(split(" 1 N: 2 N :3 "), Ok([" 1 N", " 2 N ", "3 "]));
    assert_eq!(split("1:2"), Err(2));
    assert_eq!(split("1:2:3:4"), Err(4));
    assert_eq!(split(""), Err(1));
    assert_eq!(parse_count(" 300 "), Ok(300));
    assert_eq!(
        parse_count("+3"),
        Err(CountError::NotWhole { source: None })
    );
    assert!(matches!(
        parse_count("2.5"),
        Err(CountError::NotWhole { source: Some(_) })
    ));
    assert!(matches!(
        parse_count(""),
        Err(CountError::NotWhole { source: Some(_) })
    ));
    let e = parse_count("99999999999999999999999").unwrap_err();
    assert!(matches!(e, CountError::TooLarge { .. }));
    assert_eq!(
        e.source().map(ToString::to_string).as_deref(),
        Some("number too large to fit in target type")
    );
}
