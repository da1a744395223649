//! Moved from `crates/beatlab/src/expr/mod.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Tests of the expression parser: precedence, errors, nesting limits.

use beatlab::expr::*;

fn ev(s: &str) -> f64 {
    Expr::parse("t", s, &["x", "R", "m3"])
        .unwrap()
        .eval(&[3.0, 0.4, 8.0])
}

#[test]
fn precedence_is_mathematical() {
    assert_eq!(ev("-x^2"), -9.0);
    assert_eq!(ev("2^3^2"), 512.0);
    assert_eq!(ev("2^-1"), 0.5);
    assert_eq!(ev("-2^2"), -4.0);
    assert_eq!(ev("(-2)^2"), 4.0);
    assert_eq!(ev("1 - 2 - 3"), -4.0);
    assert_eq!(ev("8/4/2"), 1.0);
    assert_eq!(ev("2*-x"), -6.0);
    assert_eq!(ev("1e-3*1E3"), 1.0);
    assert_eq!(ev(".5 + 0.5"), 1.0);
}

#[test]
fn paper_coefficients() {
    assert!((ev("m3*R^2/2") - 0.64).abs() < 1e-15);
    assert_eq!(ev("1/R"), 2.5);
    assert_eq!(ev("sqrt(16) + abs(-1)"), 5.0);
    assert!((ev("cos(pi)") + 1.0).abs() < 1e-15);
}

#[test]
fn errors_name_the_problem() {
    let e = Expr::parse("value", "m4*R", &["m3", "R"]).unwrap_err();
    let s = e.to_string();
    assert!(s.contains("`m4`") && s.contains("did you mean `m3`"), "{s}");
    let e = Expr::parse("value", "2*(x+1", &["x"]).unwrap_err();
    assert!(e.to_string().contains("expected ')'"), "{e}");
    let e = Expr::parse("value", "2 $ 3", &[]).unwrap_err();
    assert!(e.to_string().contains("column 3"), "{e}");
    assert!(Expr::parse("value", "", &[]).is_err());
    assert!(Expr::parse("value", "sqrt 2", &[]).is_err());
    assert!(Expr::parse("value", "1..2", &[]).is_err());
}

#[test]
fn deep_nesting_is_refused_not_overflowed() {
    let n = 100_000;
    let cases = [
        format!("{}1{}", "(".repeat(n), ")".repeat(n)),
        format!("{}1", "-".repeat(n)),
        format!("{}1", "+".repeat(n)),
        vec!["2"; n].join("^"),
        format!("{}1{}", "sqrt(".repeat(n), ")".repeat(n)),
        // Deep through the terms of a sum, not its length.
        format!("{}1{}", "(1+".repeat(n), ")".repeat(n)),
    ];
    for text in &cases {
        let e = Expr::parse("value", text, &[]).unwrap_err().to_string();
        assert!(
            e.starts_with("value: cannot parse expression") && e.contains("nested more than 256"),
            "{}",
            &e[..e.len().min(200)]
        );
    }
    // At the limit it still parses.
    let ok = format!("{}1{}", "(".repeat(200), ")".repeat(200));
    assert_eq!(Expr::parse("v", &ok, &[]).unwrap().eval(&[]), 1.0);
    assert_eq!(ev(&vec!["1"; 200].join("+")), 200.0);
}

/// Length is not nesting: sums and products of 10⁵ terms parse, evaluate
/// left to right (exactly here: integers below 2⁵³, powers of two), lower
/// and drop.
#[test]
fn long_sums_and_products_are_one_level() {
    let n = 100_000;
    assert_eq!(ev(&vec!["1"; n].join("+")), n as f64);
    assert_eq!(ev(&vec!["1"; n].join("-")), 2.0 - n as f64);
    assert_eq!(ev(&format!("1{}", "*2/2".repeat(n))), 1.0);
    assert_eq!(ev(&format!("2^-1{}", "*2".repeat(1000))), 2f64.powi(999));
    // Left to right, as written: (1e16 + 1) + 1 rounds each time (to 1e16),
    // where 1e16 + (1 + 1) would not.
    assert_eq!(ev("1e16 + 1 + 1"), 1e16);
    // Nested sums count their nesting only: 255 levels of a long sum parse.
    let deep = format!("{}1{}", "(1+1+1+".repeat(200), ")".repeat(200));
    assert_eq!(ev(&deep), 601.0);
}

#[test]
fn dependency_tracking() {
    let e = Expr::parse("v", "m3*R^2/2", &["x", "R", "m3"]).unwrap();
    assert!(e.depends_on(1) && e.depends_on(2) && !e.depends_on(0));
}
