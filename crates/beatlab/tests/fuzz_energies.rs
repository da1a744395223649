//! Property tests of the energy expressions and their exact derivatives:
//! random text never panics the parser or the derivation, and on random
//! expression trees the symbolic derivative equals an independent
//! forward-mode (dual-number) derivative to rounding, and the compiled tape
//! equals the graph bit for bit.

use beatlab::expr::Expr;
use beatlab::model::{EquilibriumText, Model};
use beatlab::symbolic::{Func, Graph, Id, Node, Tape};
use proptest::prelude::*;

/// Variables of the energies: x, y and the velocity x'.
const NAMES: &[&str] = &["x", "y", "x'"];

fn two_dof() -> Model {
    Model::new("fuzz", &["q1", "q2"])
        .unwrap()
        .with_parameter("m", "2")
        .unwrap()
}

proptest! {
    #[test]
    fn energy_text_never_panics(
        t in "(q1|q2|q1'|q2'|m|sin|cos|sqrt|[-+*/^()']|[0-9.]{1,3}| ){0,30}",
        u in "(q1|q2|m|cos|exp|[-+*/^()]|[0-9.]{1,3}| ){0,20}",
    ) {
        match two_dof().with_energies(Some(&t), Some(&u), EquilibriumText::Solve(&[])) {
            Ok(model) => {
                // Whatever the assembly says, it says it without panicking.
                if let Err(e) = model.assemble() {
                    prop_assert!(!e.to_string().is_empty());
                }
            }
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }

    #[test]
    fn energy_expressions_any_text(text in any::<String>()) {
        if let Err(e) = Expr::parse_energy("kinetic", &text, NAMES) {
            prop_assert!(e.to_string().contains("kinetic"), "{e}");
        }
    }

    #[test]
    fn symbolic_derivatives_equal_dual_numbers(text in tree(), x in -1.5f64..1.5, y in 0.2f64..2.0, v in -2.0f64..2.0) {
        let e = Expr::parse_energy("f", &text, NAMES).unwrap();
        let mut g = Graph::new();
        let f = e.lower(&mut g);
        let inputs = [x, y, v];
        for var in 0..3 {
            let d = g.derivative(f, var);
            let tape = Tape::compile(&g, &[f, d]);
            let mut work = tape.work();
            let (mut val, mut mag) = ([0.0; 2], [0.0; 2]);
            tape.magnitudes(&inputs, &mut work, &mut val, &mut mag);
            // The tape evaluates exactly what the graph describes…
            prop_assert_eq!(val[0].to_bits(), g.eval(f, &inputs).to_bits());
            // …and the simplified graph what was written (the tree walk of
            // the unsimplified expression), to the rounding of reordering.
            let written = e.eval(&inputs);
            if written.is_finite() && mag[0] < 1e12 {
                prop_assert!(
                    (val[0] - written).abs() <= 1e-12 * (mag[0] + written.abs()) + 1e-300,
                    "{text} at {inputs:?}: simplified {} vs written {written}", val[0]
                );
            }
            let dual = dual_eval(&g, f, &inputs, var);
            if !(dual.0.is_finite() && dual.1.is_finite() && val[1].is_finite()) || mag[1] > 1e12 {
                continue; // outside the domain, or too large to judge
            }
            prop_assert!(
                (val[1] - dual.1).abs() <= 1e-10 * (mag[1] + dual.1.abs()) + 1e-300,
                "d/dv{var} of {text} at {inputs:?}: symbolic {} vs dual {} (magnitude {})",
                val[1], dual.1, mag[1]
            );
        }
    }
}

/// Random expressions of x, y, x' on a domain where they are finite.
fn tree() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        Just("x".to_string()),
        Just("y".to_string()),
        Just("x'".to_string()),
        (1u32..40).prop_map(|k| format!("{}", f64::from(k) / 8.0)),
    ];
    leaf.prop_recursive(5, 40, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a} + {b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a} - {b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a}*{b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a}/(1 + ({b})^2))")),
            (inner.clone(), 0i32..4).prop_map(|(a, k)| format!("({a})^{k}")),
            inner.clone().prop_map(|a| format!("-{a}")),
            inner.clone().prop_map(|a| format!("sin({a})")),
            inner.clone().prop_map(|a| format!("cos({a})")),
            inner.clone().prop_map(|a| format!("sqrt(1 + ({a})^2)")),
            inner.clone().prop_map(|a| format!("exp(sin({a}))")),
            inner.clone().prop_map(|a| format!("ln(2 + cos({a}))")),
            inner.clone().prop_map(|a| format!("atan({a})")),
            inner.clone().prop_map(|a| format!("tanh({a})")),
            inner.clone().prop_map(|a| format!("abs({a})")),
            inner.clone().prop_map(|a| format!("(1 + ({a})^2)^0.75")),
        ]
    })
}

/// (value, ∂/∂v_var) of node `id` by forward-mode differentiation with
/// dual numbers: an evaluation independent of [`Graph::derivative`].
fn dual_eval(g: &Graph, id: Id, inputs: &[f64], var: usize) -> (f64, f64) {
    let mut memo = std::collections::HashMap::new();
    dual(g, id, inputs, var, &mut memo)
}

fn dual(
    g: &Graph,
    id: Id,
    inputs: &[f64],
    var: usize,
    memo: &mut std::collections::HashMap<Id, (f64, f64)>,
) -> (f64, f64) {
    if let Some(&d) = memo.get(&id) {
        return d;
    }
    let mut e = |x: Id| dual(g, x, inputs, var, memo);
    let r = match g.node(id) {
        Node::Const(c) => (c, 0.0),
        Node::Var(i) => (inputs[i], if i == var { 1.0 } else { 0.0 }),
        Node::Add(a, b) => {
            let ((a, da), (b, db)) = (e(a), e(b));
            (a + b, da + db)
        }
        Node::Mul(a, b) => {
            let ((a, da), (b, db)) = (e(a), e(b));
            (a * b, da * b + a * db)
        }
        Node::Neg(a) => {
            let (a, da) = e(a);
            (-a, -da)
        }
        Node::Div(a, b) => {
            let ((a, da), (b, db)) = (e(a), e(b));
            (a / b, (da * b - a * db) / (b * b))
        }
        Node::PowI(a, k) => {
            let (a, da) = e(a);
            (a.powi(k), f64::from(k) * a.powi(k - 1) * da)
        }
        Node::Pow(a, b) => {
            let ((a, da), (b, db)) = (e(a), e(b));
            let p = a.powf(b);
            (p, p * (db * a.ln() + b * da / a))
        }
        Node::Call(f, a) => {
            let (a, da) = e(a);
            let d = match f {
                Func::Sqrt => 0.5 / a.sqrt(),
                Func::Abs => a.signum(),
                Func::Exp => a.exp(),
                Func::Ln => 1.0 / a,
                Func::Log10 => 1.0 / (a * std::f64::consts::LN_10),
                Func::Sin => a.cos(),
                Func::Cos => -a.sin(),
                Func::Tan => 1.0 / a.cos().powi(2),
                Func::Asin => 1.0 / (1.0 - a * a).sqrt(),
                Func::Acos => -1.0 / (1.0 - a * a).sqrt(),
                Func::Atan => 1.0 / (1.0 + a * a),
                Func::Sinh => a.cosh(),
                Func::Cosh => a.sinh(),
                Func::Tanh => 1.0 / a.cosh().powi(2),
                Func::Sign => 0.0,
            };
            (f.apply(a), d * da)
        }
    };
    memo.insert(id, r);
    r
}
