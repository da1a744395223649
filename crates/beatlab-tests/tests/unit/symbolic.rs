//! Moved from `crates/beatlab/src/symbolic/mod.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::symbolic::*;

#[test]
fn graph_api_without_the_parser() {
    let mut g = Graph::new();
    let (x, two) = (g.var(0), g.constant(2.0));
    let f = g.pow(x, two);
    assert_eq!(g.node(f), Node::PowI(x, 2));
    let d = g.derivative(f, 0);
    assert_eq!(g.eval(d, &[1.5]), 3.0);
    let tape = Tape::compile(&g, &[f, d]);
    let mut out = [0.0; 2];
    tape.eval(&[1.5], &mut tape.work(), &mut out);
    assert_eq!(out, [2.25, 3.0]);
}
