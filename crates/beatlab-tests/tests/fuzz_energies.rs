//! Property tests of the energy expressions and their exact derivatives:
//! random text never panics the parser or the derivation, and either fails
//! with an error of the documented kinds or assembles an M and K equal to the
//! Hessians of T and U computed independently (hyper-dual numbers); energies
//! generated from coefficients assemble to exactly those coefficients, or
//! fail with the error their eigenvalues call for; on random expression trees
//! the symbolic derivative equals an independent forward-mode (dual-number)
//! derivative to rounding, and the compiled tape equals the graph bit for bit.

use beatlab::error::{Error, ModelError, NumericError};
use beatlab::expr::Expr;
use beatlab::model::{EquilibriumText, Model};
use beatlab::symbolic::{Func, Graph, Id, Node, Tape};
use proptest::prelude::*;

/// Variables of the energies: x, y and the velocity x'.
const NAMES: &[&str] = &["x", "y", "x'"];

/// The variables of `two_dof`'s energies: the parameter, the coordinates,
/// the velocities (the order of [`Expr::lower`]'s inputs).
const MODEL_NAMES: &[&str] = &["m", "q1", "q2", "q1'", "q2'"];

/// The value of `m` in `two_dof`.
const M: f64 = 2.0;

fn two_dof() -> Model {
    Model::new("fuzz", &["q1", "q2"])
        .unwrap()
        .with_parameter("m", "2")
        .unwrap()
}

/// The errors `with_energies` and `assemble` document for energies over
/// `two_dof`'s names, from a "solve" equilibrium: the text's (syntax,
/// unknown names, not a quadratic form in the velocities), the
/// equilibrium's (not found, non-finite ∇U, an unstable one) and the
/// system's (M not positive definite, a non-finite entry). Anything else
/// (a panic, a self-check, an eigensolver failure) is a defect.
fn assert_documented(e: &Error, t: &str, u: &str) -> Result<(), TestCaseError> {
    let message = e.report();
    prop_assert!(!message.is_empty());
    match e.root() {
        Error::Model(
            ModelError::Expression { field, .. } | ModelError::UnknownName { field, .. },
        ) => {
            // `kinetic = "…"`: the field and the text.
            prop_assert!(
                field.starts_with("kinetic") || field.starts_with("potential"),
                "{field}: {message}"
            );
            prop_assert!(message.contains(field.as_str()), "{message}");
        }
        Error::Model(ModelError::NotQuadratic { field, .. }) => {
            prop_assert_eq!(*field, "kinetic", "{}", message);
        }
        Error::Model(
            ModelError::NonFinite { .. }
            | ModelError::UnstableEquilibrium { .. }
            | ModelError::NotSymmetric { .. },
        )
        | Error::Numeric(
            NumericError::EquilibriumNotFound { .. }
            | NumericError::MassNotPositiveDefinite { .. }
            | NumericError::MassWithoutInertia { .. },
        ) => {}
        other => prop_assert!(false, "T = {t:?}, U = {u:?}: undocumented {other:?}"),
    }
    Ok(())
}

/// The Hessian of an energy text over `names` (T in the velocities, U in
/// the coordinates: variables `offset`, `offset + 1`) at `inputs`, by
/// hyper-dual numbers over a graph lowered from a second parse: independent
/// of the symbolic derivatives the assembly uses. Each entry comes with the
/// magnitude of its terms ([`Tape::magnitudes`] of the symbolic second
/// derivative), the scale of its rounding; and the gradient with its
/// magnitudes.
struct Hessian {
    h: [[f64; 2]; 2],
    magnitude: [[f64; 2]; 2],
    gradient: [f64; 2],
    gradient_magnitude: [f64; 2],
}

fn hessian(text: &str, names: &[&str], offset: usize, inputs: &[f64]) -> Hessian {
    let e = Expr::parse_energy("energy", text, names).unwrap();
    let mut g = Graph::new();
    let f = e.lower(&mut g);
    let mut out = Hessian {
        h: [[0.0; 2]; 2],
        magnitude: [[0.0; 2]; 2],
        gradient: [0.0; 2],
        gradient_magnitude: [0.0; 2],
    };
    let magnitude = |g: &Graph, id: Id| {
        let tape = Tape::compile(g, &[id]);
        let (mut val, mut mag) = ([0.0], [0.0]);
        tape.magnitudes(inputs, &mut tape.work(), &mut val, &mut mag);
        mag[0]
    };
    for i in 0..2 {
        let d1 = g.derivative(f, offset + i);
        out.gradient[i] = hyper_dual(&g, f, inputs, offset + i, offset + i).a;
        out.gradient_magnitude[i] = magnitude(&g, d1);
        for j in 0..2 {
            let d2 = g.derivative(d1, offset + j);
            out.h[i][j] = hyper_dual(&g, f, inputs, offset + i, offset + j).ab;
            out.magnitude[i][j] = magnitude(&g, d2);
        }
    }
    out
}

/// The smaller eigenvalue of a symmetric 2 × 2 matrix (closed form).
fn smallest(h: [[f64; 2]; 2]) -> f64 {
    eig2([h[0][0], h[0][1], h[1][1]])[0]
}

/// `got` equals the hyper-dual value to rounding: 10⁻¹⁰ of the magnitude
/// of the terms.
fn agrees(got: f64, want: f64, magnitude: f64) -> bool {
    (got - want).abs() <= 1e-10 * (magnitude + want.abs()) + 1e-300
}

/// Which matrix a refusal speaks of.
#[derive(Debug, Clone, Copy)]
enum Matrix {
    Mass,
    Stiffness,
}

/// What a refusal of `assemble` reported, to check against the Hessians.
#[derive(Debug, Clone, Copy)]
enum Refused {
    /// The smallest eigenvalue of M or K.
    Smallest(Matrix, f64),
    /// M_ii ≤ 0 (0-based `i`: the coordinate without inertia).
    MassDiagonal { i: usize, value: f64 },
}

/// The property of every energy text: either a documented error (and, for
/// a non-positive-definite M or an unstable q*, the smallest eigenvalue it
/// reports is that of the independent Hessian at q*), or a system whose M
/// and K are the Hessians of T and U at q* and ∇U(q*) = 0 to the rule.
fn outcome(model: Result<Model, Error>, t: &str, u: &str) -> Result<(), TestCaseError> {
    let model = match model {
        Ok(m) => m,
        Err(e) => return assert_documented(&e, t, u),
    };
    let result = model.assemble();
    if let Err(e) = &result {
        assert_documented(e, t, u)?;
    }
    let (check, min) = match &result {
        Ok(_) => (true, None),
        Err(e) => match e.root() {
            Error::Numeric(NumericError::MassNotPositiveDefinite { min_eigenvalue }) => {
                (true, Some(Refused::Smallest(Matrix::Mass, *min_eigenvalue)))
            }
            Error::Model(ModelError::UnstableEquilibrium { min_eigenvalue, .. }) => (
                true,
                Some(Refused::Smallest(Matrix::Stiffness, *min_eigenvalue)),
            ),
            Error::Numeric(NumericError::MassWithoutInertia { index, value, .. }) => (
                true,
                Some(Refused::MassDiagonal {
                    i: index - 1,
                    value: *value,
                }),
            ),
            _ => (false, None),
        },
    };
    if !check {
        return Ok(());
    }
    let q = model.equilibrium().unwrap().unwrap();
    let inputs = [M, q[0], q[1], 0.0, 0.0];
    let mass = hessian(t, MODEL_NAMES, 3, &inputs);
    let stiffness = hessian(u, &MODEL_NAMES[..3], 1, &inputs[..3]);
    for i in 0..2 {
        // ∂U/∂qᵢ(q*) = 0 to the equilibrium rule (1 % for the rounding of
        // a second evaluation).
        let (g, mag) = (stiffness.gradient[i], stiffness.gradient_magnitude[i]);
        prop_assert!(
            g.abs() <= 1.01 * beatlab::rules::equilibrium_tolerance(mag) + 1e-300,
            "U = {u:?}: ∂U/∂q{} = {g} at q* = {q:?} (terms {mag})",
            i + 1
        );
    }
    let finite = |h: &Hessian| h.h.iter().flatten().all(|v| v.is_finite());
    match (result, min) {
        (Ok(sys), _) => {
            for (name, got, want) in [
                ("M", &sys.mass_matrix, &mass),
                ("K", &sys.stiffness_matrix, &stiffness),
            ] {
                if !finite(want) {
                    continue; // 0/0 at q*, simplified away by the graph
                }
                for i in 0..2 {
                    for j in 0..2 {
                        prop_assert!(
                            agrees(got[(i, j)], want.h[i][j], want.magnitude[i][j]),
                            "T = {t:?}, U = {u:?} at q* = {q:?}: {name}[{i}][{j}] = {} vs hyper-dual {}",
                            got[(i, j)],
                            want.h[i][j]
                        );
                    }
                }
            }
        }
        (Err(_), Some(Refused::MassDiagonal { i, value: reported })) => {
            // The diagonal entry named is the Hessian's and not positive,
            // which proves M indefinite (eᵢᵀ M eᵢ = M_ii).
            if finite(&mass) {
                let scale = mass
                    .magnitude
                    .iter()
                    .flatten()
                    .fold(0.0f64, |a, &b| a.max(b));
                prop_assert!(
                    agrees(reported, mass.h[i][i], mass.magnitude[i][i]),
                    "T = {t:?}: M[{i}][{i}] reported {reported} vs hyper-dual {}",
                    mass.h[i][i]
                );
                prop_assert!(
                    mass.h[i][i] <= 1e-10 * scale,
                    "T = {t:?}: M[{i}][{i}] = {} > 0",
                    mass.h[i][i]
                );
            }
        }
        (Err(_), Some(Refused::Smallest(which, reported))) => {
            let want = match which {
                Matrix::Mass => &mass,
                Matrix::Stiffness => &stiffness,
            };
            if finite(want) {
                let exact = smallest(want.h);
                let scale = want
                    .magnitude
                    .iter()
                    .flatten()
                    .fold(0.0f64, |a, &b| a.max(b));
                prop_assert!(
                    exact < 0.0 || exact.abs() <= 1e-10 * scale,
                    "T = {t:?}, U = {u:?}: refused, but λ_min = {exact}"
                );
                prop_assert!(
                    (reported - exact).abs() <= 1e-10 * (scale + exact.abs()),
                    "T = {t:?}, U = {u:?}: reported λ_min = {reported} vs {exact}"
                );
            }
        }
        (Err(_), None) => unreachable!(),
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2048))]
    /// Either a documented error, or a system whose M and K are the
    /// Hessians of T and U at q*.
    #[test]
    fn energy_text_fails_cleanly_or_assembles_its_hessians(
        t in "(q1|q2|q1'|q2'|m|sin|cos|sqrt|[-+*/^()']|[0-9.]{1,3}| ){0,30}",
        u in "(q1|q2|m|cos|exp|[-+*/^()]|[0-9.]{1,3}| ){0,20}",
    ) {
        let model = two_dof().with_energies(Some(&t), Some(&u), EquilibriumText::Solve(&[]));
        outcome(model, &t, &u)?;
    }
}

/// Kinetic energies that are mostly quadratic forms in the velocities with
/// coefficients depending on q (and sometimes not: a term linear or cubic
/// in a velocity, or one without any), of either sign.
fn kinetic() -> impl Strategy<Value = String> {
    let weight = prop_oneof![
        Just("1"),
        Just("m"),
        Just("cos(q1)^2"),
        Just("(1 + q2^2)"),
        Just("exp(sin(q1))"),
        Just("(2 + q1)"),
    ];
    let velocity = prop_oneof![Just("q1'"), Just("q2'")];
    let good = (coefficient(), weight, velocity.clone(), velocity.clone())
        .prop_map(|(c, w, a, b)| format!("{c}*{w}*{a}*{b}"));
    let bad = prop_oneof![
        coefficient().prop_map(|c| format!("{c}*q1'")),
        coefficient().prop_map(|c| format!("{c}*q2'^3")),
        coefficient().prop_map(|c| format!("{c}*q1")),
        Just("sqrt(q1'^2)".to_string()),
    ];
    let term = prop_oneof![12 => good, 1 => bad];
    (
        base("q1'^2", "q2'^2", 0.9),
        prop::collection::vec(term, 0..4),
    )
        .prop_map(|(b, t)| std::iter::once(b).chain(t).collect::<Vec<_>>().join(" + "))
}

/// Potentials with a minimum, a maximum, a saddle or none, near q = 0.
fn potential() -> impl Strategy<Value = String> {
    let shape = prop_oneof![
        Just("q1^2"),
        Just("q2^2"),
        Just("q1*q2"),
        Just("(q1 - q2)^2"),
        Just("q1"),
        Just("q2"),
        Just("cos(q1)"),
        Just("(1 - cos(q2))"),
        Just("q1^4"),
        Just("exp(q2)"),
        Just("(1 + q1^2)^0.5"),
        Just("m*q2^2"),
    ];
    (
        base("q1^2", "q2^2", 0.7),
        prop::collection::vec((coefficient(), shape), 0..4),
    )
        .prop_map(|(b, t)| {
            std::iter::once(b)
                .chain(t.iter().map(|(c, s)| format!("{c}*{s}")))
                .collect::<Vec<_>>()
                .join(" + ")
        })
}

/// `a*x + b*y` with 0.5 ≤ a, b ≤ 5 (a positive definite diagonal) with
/// probability `p`, else `0`.
fn base(x: &'static str, y: &'static str, p: f64) -> impl Strategy<Value = String> {
    (prop::bool::weighted(p), 5u32..50, 5u32..50).prop_map(move |(on, a, b)| {
        if on {
            format!("{}*{x} + {}*{y}", f64::from(a) / 10.0, f64::from(b) / 10.0)
        } else {
            "0".to_string()
        }
    })
}

/// ±0.1 … ±5, as written in a model file.
fn coefficient() -> impl Strategy<Value = String> {
    (1u32..50, prop::bool::weighted(0.2)).prop_map(|(k, neg)| {
        let v = f64::from(k) / 10.0;
        if neg {
            format!("(-{v})")
        } else {
            format!("{v}")
        }
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1024))]
    /// Energies built from terms: a documented error, or M and K equal to
    /// the Hessians of T and U at the q* that balances U.
    #[test]
    fn generated_energies_fail_cleanly_or_assemble_their_hessians(t in kinetic(), u in potential()) {
        let model = two_dof().with_energies(Some(&t), Some(&u), EquilibriumText::Solve(&[]));
        outcome(model, &t, &u)?;
    }
}

/// A symmetric 2 × 2 matrix with eigenvalues `mu` and eigenvectors at
/// angle `angle`: (a11, a12, a22).
fn sym2(angle: f64, mu: [f64; 2]) -> [f64; 3] {
    let (s, c) = angle.sin_cos();
    [
        c * c * mu[0] + s * s * mu[1],
        c * s * (mu[0] - mu[1]),
        s * s * mu[0] + c * c * mu[1],
    ]
}

/// The eigenvalues of (a11, a12, a22), ascending (closed form).
fn eig2(a: [f64; 3]) -> [f64; 2] {
    let mean = 0.5 * (a[0] + a[2]);
    let r = (0.25 * (a[0] - a[2]).powi(2) + a[1] * a[1]).sqrt();
    [mean - r, mean + r]
}

/// An eigenvalue of either sign, 0.1 ≤ |μ| ≤ 10, so that definiteness is
/// decided far from rounding.
fn eigenvalue() -> impl Strategy<Value = f64> {
    (0.1f64..10.0, any::<bool>()).prop_map(|(v, neg)| if neg { -v } else { v })
}

proptest! {
    /// T = (m/4)·q̇ᵀ A q̇ (m = 2) and U = ½ qᵀ B q + bᵀq from coefficients
    /// (written with every bit): with A and B positive definite, M = A and
    /// K = B to rounding (8·n·ε·max|a|) and q* = −B⁻¹b; otherwise the error
    /// the eigenvalues call for, reporting the smallest one.
    #[test]
    fn quadratic_energies_assemble_to_their_coefficients(
        angles in (0.0f64..std::f64::consts::PI, 0.0f64..std::f64::consts::PI),
        mass in (eigenvalue(), eigenvalue()),
        stiffness in (eigenvalue(), eigenvalue()),
        force in prop_oneof![Just([0.0, 0.0]), (-5.0f64..5.0, -5.0f64..5.0).prop_map(|(a, b)| [a, b])],
    ) {
        let a = sym2(angles.0, [mass.0, mass.1]);
        let k = sym2(angles.1, [stiffness.0, stiffness.1]);
        let t = format!(
            "m/4*(({:?})*q1'^2 + 2*({:?})*q1'*q2' + ({:?})*q2'^2)",
            a[0], a[1], a[2]
        );
        let u = format!(
            "({:?})/2*q1^2 + ({:?})*q1*q2 + ({:?})/2*q2^2 + ({:?})*q1 + ({:?})*q2",
            k[0], k[1], k[2], force[0], force[1]
        );
        let model = two_dof()
            .with_energies(Some(&t), Some(&u), EquilibriumText::Solve(&[]))
            .unwrap();
        let (ea, ek) = (eig2(a), eig2(k));
        let n = 2.0;
        let scale = |x: [f64; 3]| x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let close = |got: f64, want: f64, of: [f64; 3]| (got - want).abs() <= 8.0 * n * f64::EPSILON * scale(of);
        let result = model.assemble();
        if ek[0] > 0.0 {
            // q* = −B⁻¹b by Cramer's rule.
            let det = k[0] * k[2] - k[1] * k[1];
            let want = [
                -(k[2] * force[0] - k[1] * force[1]) / det,
                -(k[0] * force[1] - k[1] * force[0]) / det,
            ];
            let q = model.equilibrium().unwrap().unwrap();
            let cond = ek[1] / ek[0];
            for i in 0..2 {
                prop_assert!(
                    (q[i] - want[i]).abs() <= 1e-12 * cond * (want[0].abs() + want[1].abs()) + 1e-300,
                    "q* = {q:?}, want {want:?}"
                );
            }
            if ea[0] > 0.0 {
                let sys = result.unwrap();
                let (m, kk) = (&sys.mass_matrix, &sys.stiffness_matrix);
                for (got, want) in [(m, a), (kk, k)] {
                    prop_assert!(close(got[(0, 0)], want[0], want), "{got:?} vs {want:?}");
                    prop_assert!(close(got[(0, 1)], want[1], want), "{got:?} vs {want:?}");
                    prop_assert!(close(got[(1, 0)], want[1], want), "{got:?} vs {want:?}");
                    prop_assert!(close(got[(1, 1)], want[2], want), "{got:?} vs {want:?}");
                }
            } else {
                match result.unwrap_err().root() {
                    Error::Numeric(NumericError::MassNotPositiveDefinite { min_eigenvalue }) => {
                        prop_assert!(
                            (min_eigenvalue - ea[0]).abs() <= 1e-12 * scale(a),
                            "λ_min(M) = {min_eigenvalue} vs {}", ea[0]
                        );
                    }
                    Error::Numeric(NumericError::MassWithoutInertia { index, value, .. }) => {
                        let diagonal = [a[0], a[2]][index - 1];
                        prop_assert!(diagonal <= 0.0 && *value == diagonal, "M = {a:?}: {value}");
                    }
                    other => prop_assert!(false, "M = {a:?}: {other:?}"),
                }
            }
        } else if force == [0.0, 0.0] {
            // q = 0 balances U; it is a saddle or a maximum of U.
            prop_assert_eq!(model.equilibrium().unwrap().unwrap(), vec![0.0, 0.0]);
            match result.unwrap_err().root() {
                Error::Numeric(NumericError::MassNotPositiveDefinite { min_eigenvalue }) => {
                    prop_assert!(ea[0] < 0.0, "M = {a:?} is positive definite");
                    prop_assert!((min_eigenvalue - ea[0]).abs() <= 1e-12 * scale(a));
                }
                Error::Numeric(NumericError::MassWithoutInertia { index, value, .. }) => {
                    let diagonal = [a[0], a[2]][index - 1];
                    prop_assert!(diagonal <= 0.0 && *value == diagonal, "M = {a:?}: {value}");
                }
                Error::Model(ModelError::UnstableEquilibrium { min_eigenvalue, .. }) => {
                    prop_assert!(ea[0] > 0.0, "M = {a:?} is not positive definite");
                    prop_assert!(
                        (min_eigenvalue - ek[0]).abs() <= 1e-12 * scale(k),
                        "λ_min(K) = {min_eigenvalue} vs {}", ek[0]
                    );
                }
                other => prop_assert!(false, "K = {k:?}: {other:?}"),
            }
        } else {
            // U is unbounded below: minimising it finds no equilibrium.
            match result.unwrap_err().root() {
                Error::Numeric(NumericError::EquilibriumNotFound { .. }) | Error::Model(ModelError::NonFinite { .. }) => {}
                other => prop_assert!(false, "K = {k:?}, b = {force:?}: {other:?}"),
            }
        }
    }
}

proptest! {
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

/// A hyper-dual number v + a·ε₁ + b·ε₂ + ab·ε₁ε₂ (ε₁² = ε₂² = 0): carried
/// through f, `ab` is ∂²f/∂vᵢ∂vⱼ exactly (to rounding), `a` is ∂f/∂vᵢ.
#[derive(Debug, Clone, Copy)]
struct HyperDual {
    v: f64,
    a: f64,
    b: f64,
    ab: f64,
}

impl HyperDual {
    fn constant(v: f64) -> Self {
        Self {
            v,
            a: 0.0,
            b: 0.0,
            ab: 0.0,
        }
    }
    fn add(self, o: Self) -> Self {
        Self {
            v: self.v + o.v,
            a: self.a + o.a,
            b: self.b + o.b,
            ab: self.ab + o.ab,
        }
    }
    fn mul(self, o: Self) -> Self {
        Self {
            v: self.v * o.v,
            a: self.a * o.v + self.v * o.a,
            b: self.b * o.v + self.v * o.b,
            ab: self.ab * o.v + self.a * o.b + self.b * o.a + self.v * o.ab,
        }
    }
    /// g(self) given g, g′ and g″ at self.v.
    fn chain(self, g: f64, d1: f64, d2: f64) -> Self {
        Self {
            v: g,
            a: d1 * self.a,
            b: d1 * self.b,
            ab: d2 * self.a * self.b + d1 * self.ab,
        }
    }
}

/// f(inputs) and its derivatives in inputs `i` and `j` by hyper-dual numbers.
fn hyper_dual(g: &Graph, id: Id, inputs: &[f64], i: usize, j: usize) -> HyperDual {
    let mut memo = std::collections::HashMap::new();
    hd(g, id, inputs, (i, j), &mut memo)
}

fn hd(
    g: &Graph,
    id: Id,
    inputs: &[f64],
    vars: (usize, usize),
    memo: &mut std::collections::HashMap<Id, HyperDual>,
) -> HyperDual {
    if let Some(&d) = memo.get(&id) {
        return d;
    }
    let mut e = |x: Id| hd(g, x, inputs, vars, memo);
    let r = match g.node(id) {
        Node::Const(c) => HyperDual::constant(c),
        Node::Var(k) => HyperDual {
            v: inputs[k],
            a: f64::from(u8::from(k == vars.0)),
            b: f64::from(u8::from(k == vars.1)),
            ab: 0.0,
        },
        Node::Add(a, b) => e(a).add(e(b)),
        Node::Mul(a, b) => e(a).mul(e(b)),
        Node::Neg(a) => e(a).mul(HyperDual::constant(-1.0)),
        Node::Div(a, b) => {
            let (a, b) = (e(a), e(b));
            let y = b.v;
            a.mul(b.chain(1.0 / y, -1.0 / (y * y), 2.0 / (y * y * y)))
        }
        Node::PowI(a, k) => {
            let a = e(a);
            let x = a.v;
            let kf = f64::from(k);
            let d1 = if k == 0 { 0.0 } else { kf * x.powi(k - 1) };
            let d2 = if k == 0 || k == 1 {
                0.0
            } else {
                kf * (kf - 1.0) * x.powi(k - 2)
            };
            a.chain(x.powi(k), d1, d2)
        }
        Node::Pow(a, b) => {
            // aᵇ = exp(b·ln a), for a > 0 (NaN otherwise: skipped).
            let (a, b) = (e(a), e(b));
            let x = a.v;
            let ln = a.chain(x.ln(), 1.0 / x, -1.0 / (x * x));
            let p = ln.mul(b);
            let ex = p.v.exp();
            p.chain(ex, ex, ex)
        }
        Node::Call(f, a) => {
            let a = e(a);
            let x = a.v;
            let (d1, d2) = match f {
                Func::Sqrt => (0.5 / x.sqrt(), -0.25 / (x * x.sqrt())),
                Func::Abs => (x.signum(), 0.0),
                Func::Exp => (x.exp(), x.exp()),
                Func::Ln => (1.0 / x, -1.0 / (x * x)),
                Func::Log10 => (
                    1.0 / (x * std::f64::consts::LN_10),
                    -1.0 / (x * x * std::f64::consts::LN_10),
                ),
                Func::Sin => (x.cos(), -x.sin()),
                Func::Cos => (-x.sin(), -x.cos()),
                Func::Tan => {
                    let s2 = 1.0 / x.cos().powi(2);
                    (s2, 2.0 * s2 * x.tan())
                }
                Func::Asin => (1.0 / (1.0 - x * x).sqrt(), x / (1.0 - x * x).powf(1.5)),
                Func::Acos => (-1.0 / (1.0 - x * x).sqrt(), -x / (1.0 - x * x).powf(1.5)),
                Func::Atan => (1.0 / (1.0 + x * x), -2.0 * x / (1.0 + x * x).powi(2)),
                Func::Sinh => (x.cosh(), x.sinh()),
                Func::Cosh => (x.sinh(), x.cosh()),
                Func::Tanh => {
                    let s2 = 1.0 / x.cosh().powi(2);
                    (s2, -2.0 * x.tanh() * s2)
                }
                Func::Sign => (0.0, 0.0),
            };
            a.chain(f.apply(x), d1, d2)
        }
    };
    memo.insert(id, r);
    r
}
