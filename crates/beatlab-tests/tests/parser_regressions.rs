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
/// stack (and 10⁵ terms of a sum the evaluation's and the drop's, until a
/// sum became one level of any length: see the next test).
#[test]
fn deep_expressions_are_refused_with_the_column() {
    let n = 100_000;
    for (text, column) in [
        (format!("{}1{}", "(".repeat(n), ")".repeat(n)), 258),
        (format!("{}1", "-".repeat(n)), 514),
        (vec!["2"; n].join("^"), 1027),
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

/// Length is not nesting (issue 24): energies with a 20 000-term sum and a
/// 20 000-factor product used to be refused as nested more than 256 levels;
/// now they parse, lower, differentiate (twice, without recursion over the
/// chain) and give the closed form: U = Σ ½k x² over 20 000 terms is
/// K = 20 000 k, and T = ½ m x'² · p·p·…·p with p = 1 is M = m.
#[test]
fn energies_of_twenty_thousand_terms_are_read_and_differentiated() {
    let n = 20_000;
    let potential = vec!["1/2*k*x^2"; n].join(" + ");
    let kinetic = format!("1/2*m*x'^2*{}", vec!["p"; n].join("*"));
    let text = format!(
        "coordinates = [\"x\"]\nkinetic = \"{kinetic}\"\n\
         potential = \"{potential}\"\n[parameters]\nk = 2\nm = 5\np = 1\n"
    );
    // On a thread with a small (256 KiB) stack: nothing recurses per term.
    let sys = std::thread::Builder::new()
        .stack_size(256 << 10)
        .spawn(move || Model::from_toml(&text).unwrap().assemble().unwrap())
        .unwrap()
        .join()
        .unwrap();
    assert_eq!(sys.stiffness_matrix.as_slice(), &[20_000.0 * 2.0]);
    assert_eq!(sys.mass_matrix.as_slice(), &[5.0]);
}

/// Numbers in messages are in shortest form (issue 24): an equilibrium
/// given at x = 1e308 was printed with 309 digits, and its limit as NaN
/// (the terms of ∂U/∂x overflow there).
#[test]
fn an_equilibrium_far_away_is_named_in_short_form_without_nan() {
    let text = "coordinates = [\"x\"]\n\
                kinetic = \"1/2*x'^2\"\npotential = \"1/2*k*x^2 + x^4\"\n\
                equilibrium = { x = 1e308 }\n[parameters]\nk = 1\n";
    let e = Model::from_toml(text).and_then(|m| m.assemble().map(|_| ()));
    let r = e.unwrap_err().report();
    assert!(r.contains("at x = 1e308"), "{r}");
    assert!(!r.contains("NaN") && !r.contains("00000"), "{r}");
    assert!(r.len() < 300, "{r}");
    // A finite tolerance still reads as one.
    let text = text.replace("1e308", "0.5");
    let r = Model::from_toml(&text)
        .and_then(|m| m.assemble().map(|_| ()))
        .unwrap_err()
        .report();
    assert!(
        r.contains("at x = 0.5") && r.contains("allowed: |∂U/∂x| ≤ "),
        "{r}"
    );
}
