//! Moved from `crates/beatlab/src/expr/mod.rs` (its `lower_tests` module; issue 27: the library compiles once).
//!
//! Expressions lowered into the symbolic layer: derivatives against closed
//! forms, simplifications that must be exact, and the tape against the graph.

use beatlab::symbolic::{Graph, Id, Node, Tape};

/// A graph and the node of `text` over names `x`, `y`.
fn parse(g: &mut Graph, text: &str) -> Id {
    beatlab::expr::Expr::parse_energy("t", text, &["x", "y", "x'"])
        .unwrap()
        .lower(g)
}

#[test]
fn simplification_is_exact_where_it_applies() {
    let mut g = Graph::new();
    let a = parse(&mut g, "x*0 + 1*y - y + (x - x)");
    assert_eq!(g.as_const(a), Some(0.0));
    let b = parse(&mut g, "--x");
    let x = g.var(0);
    assert_eq!(b, x);
    let c = parse(&mut g, "(x^2)^3");
    assert_eq!(g.node(c), Node::PowI(x, 6));
    // Hash consing: the same subexpression is one node.
    let d1 = parse(&mut g, "sin(x*y)");
    let d2 = parse(&mut g, "sin(y*x)");
    assert_eq!(d1, d2);
}

#[test]
fn derivatives_match_closed_forms() {
    type ClosedForm = fn(f64, f64) -> f64;
    let cases: &[(&str, ClosedForm)] = &[
        ("x^3*y", |x, y| 3.0 * x * x * y),
        ("sin(x)*cos(y)", |x, y| x.cos() * y.cos()),
        ("x/(1 + x^2)", |x, _| (1.0 - x * x) / (1.0 + x * x).powi(2)),
        ("sqrt(x)", |x, _| 0.5 / x.sqrt()),
        ("exp(2*x)", |x, _| 2.0 * (2.0 * x).exp()),
        ("ln(x)", |x, _| 1.0 / x),
        ("log10(x)", |x, _| 1.0 / (x * std::f64::consts::LN_10)),
        ("tan(x)", |x, _| 1.0 / x.cos().powi(2)),
        ("asin(x/2)", |x, _| 0.5 / (1.0 - x * x / 4.0).sqrt()),
        ("acos(x/2)", |x, _| -0.5 / (1.0 - x * x / 4.0).sqrt()),
        ("atan(x)", |x, _| 1.0 / (1.0 + x * x)),
        ("sinh(x)", |x, _| x.cosh()),
        ("cosh(x)", |x, _| x.sinh()),
        ("tanh(x)", |x, _| 1.0 / x.cosh().powi(2)),
        ("abs(x - 1)", |x, _| (x - 1.0).signum()),
        ("x^y", |x, y| y * x.powf(y - 1.0)),
        ("x^2.5", |x, _| 2.5 * x.powf(1.5)),
        ("-x^2", |x, _| -2.0 * x),
    ];
    for &(text, exact) in cases {
        let mut g = Graph::new();
        let f = parse(&mut g, text);
        let d = g.derivative(f, 0);
        for &(x, y) in &[(0.3, 1.7), (1.2, 0.4), (1.9, 2.5)] {
            let got = g.eval(d, &[x, y, 0.0]);
            let want = exact(x, y);
            assert!(
                (got - want).abs() <= 8.0 * f64::EPSILON * want.abs().max(1.0),
                "d/dx {text} at ({x}, {y}): {got} vs {want}"
            );
        }
    }
}

#[test]
fn second_derivatives_and_substitution() {
    let mut g = Graph::new();
    // T = ½ m (x')² cos(x): ∂²T/∂x'² = cos x, exactly free of x'.
    let t = parse(&mut g, "1/2*y*x'^2*cos(x)");
    let p = g.derivative(t, 2);
    let m = g.derivative(p, 2);
    assert_eq!(g.variables(m), vec![0, 1]);
    assert_eq!(g.eval(m, &[0.5, 3.0, 9.0]), 3.0 * 0.5f64.cos());
    let zero = g.constant(0.0);
    let at_rest = g.substitute(p, 2, zero);
    assert_eq!(g.as_const(at_rest), Some(0.0));
    // The third derivative vanishes identically.
    let third = g.derivative(m, 2);
    assert_eq!(g.as_const(third), Some(0.0));
}

#[test]
fn the_tape_equals_the_graph_and_shares_work() {
    let mut g = Graph::new();
    let f = parse(&mut g, "sin(x*y) + sin(x*y)^2 + x'^2/y");
    let dx = g.derivative(f, 0);
    let dy = g.derivative(f, 1);
    let tape = Tape::compile(&g, &[f, dx, dy]);
    assert_eq!(tape.inputs(), 3);
    assert_eq!(tape.outputs(), 3);
    let mut work = tape.work();
    let mut out = [0.0; 3];
    for inputs in [[0.3, 1.1, 2.0], [-1.0, 0.7, 0.1]] {
        tape.eval(&inputs, &mut work, &mut out);
        for (o, id) in out.iter().zip([f, dx, dy]) {
            assert_eq!(*o, g.eval(id, &inputs));
        }
    }
}

#[test]
fn magnitudes_measure_the_terms_of_a_cancellation() {
    let mut g = Graph::new();
    // k·x − m·g at x = m·g/k: value 0, magnitude 2·m·g.
    let f = parse(&mut g, "100*x - 9.81*y");
    let sine = parse(&mut g, "9.81*sin(x)");
    let tape = Tape::compile(&g, &[f, sine]);
    let mut work = tape.work();
    let (mut v, mut m) = ([0.0; 2], [0.0; 2]);
    tape.magnitudes(&[0.0981, 1.0, 0.0], &mut work, &mut v, &mut m);
    assert!(v[0].abs() < 1e-15);
    assert!((m[0] - 2.0 * 9.81).abs() < 1e-12);
    // A bounded factor counts at its bound, whatever its argument.
    tape.magnitudes(&[1e-20, 1.0, 0.0], &mut work, &mut v, &mut m);
    assert_eq!(m[1], 9.81);
}
