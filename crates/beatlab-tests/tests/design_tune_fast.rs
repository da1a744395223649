//! The tune problem's fast rows (facade/tune/point.rs: the parameter
//! values alone, ∂K/∂p formed once, the derivatives of the targeted modes
//! only) against the general path (a copy of the model through
//! `Study::sensitivities`, every mode and parameter), bit for bit, at
//! points across the box — and that the fast path is taken exactly where
//! its conditions hold.

use beatlab::design::targets::{parse_target, parse_vary, rows_with, Rows};
use beatlab::facade::ModelProblem;
use beatlab::model::ElementKind::{Inertia, Spring};
use beatlab::model::Model;

/// A fixed–fixed chain of `n` unit masses; spring i has value `value(i)`.
fn chain(n: usize, value: impl Fn(usize) -> String) -> Model {
    let names: Vec<String> = (1..=n).map(|i| format!("q{i}")).collect();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut m = Model::new("chain", &refs)
        .unwrap()
        .with_parameter("m", "1")
        .unwrap();
    for i in 1..=n + 1 {
        let k = format!("{}", 1000.0 * (1.0 + i as f64 / 20.0));
        m = m.with_parameter(&format!("k{i}"), &k).unwrap();
    }
    for q in &refs {
        m = m.with_element(Inertia, q, "m", &[(q, "1")]).unwrap();
    }
    m = m
        .with_element(Spring, "s1", &value(1), &[("q1", "1")])
        .unwrap();
    for i in 2..=n {
        let (a, b) = (format!("q{i}"), format!("q{}", i - 1));
        m = m
            .with_element(
                Spring,
                &format!("s{i}"),
                &value(i),
                &[(&a, "1"), (&b, "-1")],
            )
            .unwrap();
    }
    m.with_element(Spring, "end", &value(n + 1), &[(&names[n - 1], "1")])
        .unwrap()
}

fn problem(model: Model, vary: &[&str], targets: &[&str]) -> ModelProblem {
    let varied = vary
        .iter()
        .map(|v| parse_vary(&model, v).unwrap())
        .collect();
    let targets = targets.iter().map(|t| parse_target(t).unwrap()).collect();
    ModelProblem::new(model, varied, targets).unwrap()
}

fn bits(r: &Rows) -> Vec<u64> {
    r.values
        .iter()
        .chain(r.jacobian.iter().flatten())
        .map(|x| x.to_bits())
        .collect()
}

/// The fast rows equal the general path's at `points` points of the box.
fn same_rows(p: &ModelProblem, points: usize) {
    let b = p.bounds();
    for k in 0..points {
        // A deterministic spread over the box (a fixed irrational stride).
        let u: Vec<f64> = (0..b.lower.len())
            .map(|j| {
                let t = ((k * 7 + j * 3) as f64 * 0.618_033_988_749_895).fract();
                b.lower[j] + t * (b.upper[j] - b.lower[j])
            })
            .collect();
        let fast = beatlab::design::targets::Problem::rows(p, &u).unwrap();
        let general = rows_with(p.targets(), &p.modal_point(&u).unwrap(), &[]);
        assert_eq!(bits(&fast), bits(&general), "at u = {u:?}");
        assert_eq!(fast.kinds, general.kinds);
    }
}

#[test]
fn fast_rows_equal_the_general_path_on_the_chain() {
    let model = chain(20, |i| format!("k{i}"));
    let vary: Vec<String> = (1..=10).map(|i| format!("k{i}=100:1e5")).collect();
    let vary: Vec<&str> = vary.iter().map(String::as_str).collect();
    let targets = [
        "frequency1=1Hz",
        "frequency3=3Hz",
        "beat-period=2s",
        "ratio54=1.2",
    ];
    let p = problem(model.clone(), &vary, &targets);
    assert!(p.uses_fast_rows());
    same_rows(&p, 12);
    // Targets that read every mode.
    let p = problem(model, &vary, &["separation>=0.3Hz", "avoid=5:6Hz"]);
    assert!(p.uses_fast_rows());
    same_rows(&p, 6);
}

#[test]
fn fast_rows_differentiate_a_repeated_eigenvalue_by_its_cluster() {
    // Two identical uncoupled oscillators: λ₁ = λ₂ at the start, and along
    // the diagonal k1 = k2 of the box; frequency2 names the second mode of
    // the cluster, whose directional derivative needs both shapes.
    let model = Model::new("twins", &["x", "y"])
        .unwrap()
        .with_parameter("m", "1")
        .unwrap()
        .with_parameter("k1", "1000")
        .unwrap()
        .with_parameter("k2", "1000")
        .unwrap()
        .with_element(Inertia, "mx", "m", &[("x", "1")])
        .unwrap()
        .with_element(Inertia, "my", "m", &[("y", "1")])
        .unwrap()
        .with_element(Spring, "sx", "k1", &[("x", "1")])
        .unwrap()
        .with_element(Spring, "sy", "k2", &[("y", "1")])
        .unwrap();
    let p = problem(
        model,
        &["k1=1000:1000.000001", "k2=1000:1000.000001"],
        &["frequency2=5.1Hz"],
    );
    assert!(p.uses_fast_rows());
    same_rows(&p, 5);
}

#[test]
fn the_fast_path_is_refused_where_its_derivatives_are_not_constant() {
    // A spring written as an expression of the varied parameter (v′ = 2,
    // constant, but not by the rule's test: p itself as the value): the
    // general path runs.
    let model = chain(6, |i| {
        if i == 1 {
            "2*k1".into()
        } else {
            format!("k{i}")
        }
    });
    let p = problem(
        model.clone(),
        &["k1=100:1e5", "k2=100:1e5"],
        &["frequency1=3Hz"],
    );
    assert!(!p.uses_fast_rows());
    // A damped model: the general path (its damped modes are analysed too).
    let damped = model
        .clone()
        .with_parameter("c", "0.5")
        .unwrap()
        .with_damper("d", "c", &[("q1", "1")])
        .unwrap();
    let p = problem(damped, &["k2=100:1e5"], &["frequency1=3Hz"]);
    assert!(!p.uses_fast_rows());
    // The fast path where it applies: k2 alone on the same chain.
    let p = problem(model, &["k2=100:1e5", "k3=100:1e5"], &["frequency2=5Hz"]);
    assert!(p.uses_fast_rows());
    same_rows(&p, 4);
}
