//! One test for each problem the parser property tests (tests/fuzz_parsers.rs)
//! were written against or found; see docs/FUZZING.md for the list.

use beatlab::error::ModelError;
use beatlab::expr::Expr;
use beatlab::model::Model;
use beatlab::study::{ParamRange, Spacing};
use beatlab::units::parse_quantity;
use beatlab::Error;

/// A unit power past i8 (`/m^-128` is m^128) was an i8 overflow: a panic
/// in a debug build, a wrong dimension in a release build.
#[test]
fn unit_powers_beyond_i8_are_an_error() {
    for text in [
        "1 /m^-128",
        "1 m^-1/m^-128",
        "1 kg^100 kg^100",
        "1 m^127",
        "1 m^25",
    ] {
        let e = parse_quantity("fld", text, None).unwrap_err();
        assert!(
            matches!(e, Error::Model(ModelError::InvalidNumber { .. })),
            "{text}: {e}"
        );
        let r = e.report();
        assert!(r.contains("fld") && r.contains("±24"), "{r}");
    }
    assert_eq!(parse_quantity("f", "1 kg^24", None).unwrap().si, 1.0);
}

/// "1e308 km" was accepted with an infinite SI value.
#[test]
fn quantities_that_overflow_in_si_are_not_finite() {
    for text in ["1e308 km", "1e308 GPa^2", "1e300 km^24"] {
        let e = parse_quantity("fld", text, None).unwrap_err();
        assert!(
            matches!(e, Error::Model(ModelError::NonFinite { .. })),
            "{text}: {e}"
        );
        assert!(e.report().starts_with("fld = inf is not finite"), "{e}");
    }
    // Underflow to zero is a finite value.
    assert_eq!(parse_quantity("f", "1e-320 mg", None).unwrap().si, 0.0);
}

/// -1e308:1e308 was accepted and gave infinite points (STOP − START = inf).
#[test]
fn ranges_whose_span_overflows_are_refused() {
    let paper = Model::load("paper").unwrap();
    for text in ["c1=-1e308:1e308:3", "c1=1.7e308:-1.7e308:2"] {
        let e = ParamRange::parse(text, Spacing::Linear, &paper).unwrap_err();
        let r = e.report();
        assert!(
            r.contains("c1 STOP − START") && r.contains("must be finite"),
            "{r}"
        );
    }
    let r = ParamRange::parse("c1=-1e307:1e307:5", Spacing::Linear, &paper).unwrap();
    assert!(r.values().iter().all(|v| v.is_finite()));
}

/// A COUNT beyond usize was reported as 18446744073709551615 points.
#[test]
fn counts_beyond_usize_are_quoted() {
    let paper = Model::load("paper").unwrap();
    let e =
        ParamRange::parse("c1=1:2:99999999999999999999999", Spacing::Linear, &paper).unwrap_err();
    assert!(
        e.report()
            .contains("COUNT = 99999999999999999999999 is more than the limit of 1000000 points"),
        "{}",
        e.report()
    );
}

/// 10⁵ nested parentheses, unary signs or `^` overflowed the parser's
/// stack, and 10⁵ terms of a sum the evaluation's and the drop's.
#[test]
fn deep_expressions_are_refused_with_the_column() {
    let n = 100_000;
    for (text, column) in [
        (format!("{}1{}", "(".repeat(n), ")".repeat(n)), 258),
        (format!("{}1", "-".repeat(n)), 514),
        (vec!["2"; n].join("^"), 1027),
        (vec!["1"; n].join("+"), 514),
    ] {
        let e = Expr::parse("fld", &text, &[]).unwrap_err();
        let r = e.report();
        assert!(
            r.starts_with("fld: cannot parse expression")
                && r.contains(&format!(
                    "at column {column}: the expression is nested more than 256 levels deep"
                )),
            "{r}"
        );
        assert!(
            r.len() < 300,
            "the message repeats the whole text: {} bytes",
            r.len()
        );
    }
}

/// A model of 10⁵ coordinates asked for dense 10⁵ × 10⁵ matrices (80 GB):
/// an abort, not an error. Now it reads (the sparse path can take it) and
/// the dense assembly refuses it before allocating.
#[test]
fn models_with_too_many_coordinates_are_refused() {
    let names: Vec<String> = (0..100_000).map(|i| format!("\"q{i}\"")).collect();
    let text = format!(
        "coordinates = [{}]\n[[inertia]]\nvalue = 1\nvelocity = {{ q0 = 1 }}\n",
        names.join(",")
    );
    let e = Model::from_toml(&text).unwrap().assemble().unwrap_err();
    assert!(
        e.report().contains("100000 degrees of freedom"),
        "{}",
        e.report()
    );
}
