//! Moved from `crates/beatlab/src/study/engine/rows.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Tests of `rows.rs`.

use beatlab::__internals::study::engine::assembly::Parametric;
use beatlab::__internals::study::engine::rows::RowPlan;
use beatlab::model::{ElementKind, Model};

/// Terms of x alone, y alone and both, interleaved, and a mass that
/// depends on y: every entry the row assembly builds is bit for bit the
/// per-cell assembly's.
#[test]
fn row_entries_equal_the_per_cell_assembly_exactly() {
    let model = Model::new("mixed", &["x1", "x2", "x3"])
        .unwrap()
        .with_parameter("a", "100")
        .unwrap()
        .with_parameter("b", "7")
        .unwrap()
        .with_element(ElementKind::Inertia, "m1", "1.3", &[("x1", "1")])
        .unwrap()
        .with_element(ElementKind::Inertia, "m2", "2 + b/10", &[("x2", "1")])
        .unwrap()
        .with_element(
            ElementKind::Inertia,
            "m3",
            "0.7",
            &[("x3", "1"), ("x1", "0.25")],
        )
        .unwrap()
        .with_element(ElementKind::Spring, "k1", "b * 3.1", &[("x1", "1")])
        .unwrap()
        .with_element(ElementKind::Spring, "k2", "a", &[("x1", "-1"), ("x2", "1")])
        .unwrap()
        .with_element(
            ElementKind::Spring,
            "k3",
            "a * b / 3",
            &[("x2", "-1"), ("x3", "0.3")],
        )
        .unwrap()
        .with_element(
            ElementKind::Spring,
            "k4",
            "b + 0.1",
            &[("x3", "1"), ("x1", "0.7")],
        )
        .unwrap()
        .with_element(ElementKind::Spring, "k5", "17", &[("x2", "1")])
        .unwrap();
    let (ia, ib) = (
        model.parameter_index("a").unwrap(),
        model.parameter_index("b").unwrap(),
    );
    let sys = Parametric::new(&model, &[ia, ib]).unwrap();
    let xs: Vec<f64> = (0..37).map(|j| 10.0 + 3.7 * j as f64).collect();
    let ys: Vec<f64> = (0..5).map(|i| 0.3 + 1.9 * i as f64).collect();
    let plan = RowPlan::new(&sys, &xs, &ys, None, &|_, _| String::new())
        .unwrap()
        .expect("tabulated");
    let mut b = plan.buffer(&sys, xs.len());
    let (mut s, mut m, mut k) = (sys.scratch(), vec![0.0; 9], vec![0.0; 9]);
    let nx = xs.len();
    for (i, &y) in ys.iter().enumerate() {
        plan.fill(i, y, &xs, &mut b, false, &|_, _| String::new())
            .unwrap();
        for (j, &x) in xs.iter().enumerate() {
            sys.assemble(&[x, y], &mut s, &mut m, &mut k).unwrap();
            for (p, &(r, c)) in plan.pairs.iter().enumerate() {
                assert_eq!(
                    b.k[p * nx + j].to_bits(),
                    k[r * 3 + c].to_bits(),
                    "K[{r}][{c}] at ({x}, {y})"
                );
                assert_eq!(
                    b.m[p * nx + j].to_bits(),
                    m[r * 3 + c].to_bits(),
                    "M[{r}][{c}] at ({x}, {y})"
                );
            }
        }
    }
}

/// The engine's sink at the model's own parameter values is the dense
/// assembly: per cell and row-wise, bit for bit, on the paper model, the
/// chain, the quarter-car and a model of file and expression matrices.
#[test]
fn the_engine_at_the_models_values_is_the_dense_assembly() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/");
    let files = crate::unit::model_walk_tests::file_matrix_model();
    let quarter_car = Model::load(&format!("{dir}quarter-car.toml")).unwrap();
    let (paper, chain) = (Model::load("paper").unwrap(), Model::load("chain").unwrap());
    for (name, model, swept, rows) in [
        ("paper", &paper, ["c1", "c2"], true),
        // R enters a map coefficient: per cell only.
        ("paper", &paper, ["m3", "R"], false),
        ("paper", &paper, ["m1", "m2"], true),
        ("chain", &chain, ["k", "m"], true),
        ("quarter-car", &quarter_car, ["ks", "kt"], true),
        ("quarter-car", &quarter_car, ["mu", "ms"], true),
        ("files", &files, ["kb", "mb"], true),
        // Swept entries of the expression matrices: per cell only.
        ("files", &files, ["ka", "kb"], false),
    ] {
        let idx: Vec<usize> = swept
            .iter()
            .map(|s| model.parameter_index(s).unwrap())
            .collect();
        let sys = Parametric::new(model, &idx).unwrap();
        let base = model.parameter_values();
        let (x, y) = (base[idx[0]], base[idx[1]]);
        let (m0, k0) = model.assemble_with(&base).unwrap();
        let n = sys.dof();
        let (mut s, mut m, mut k) = (sys.scratch(), vec![0.0; n * n], vec![0.0; n * n]);
        sys.assemble(&[x, y], &mut s, &mut m, &mut k).unwrap();
        for (a, b) in m
            .iter()
            .chain(&k)
            .zip(m0.as_slice().iter().chain(k0.as_slice()))
        {
            assert_eq!(a.to_bits(), b.to_bits(), "{name} {swept:?}: {a} vs {b}");
        }
        let xs = [0.5 * x, x, 2.0 * x];
        let plan = RowPlan::new(&sys, &xs, &[y], None, &|_, _| String::new()).unwrap();
        assert_eq!(plan.is_some(), rows, "{name} {swept:?}");
        let Some(plan) = plan else { continue };
        let mut b = plan.buffer(&sys, xs.len());
        plan.fill(0, y, &xs, &mut b, false, &|_, _| String::new())
            .unwrap();
        for (p, &(r, c)) in plan.pairs.iter().enumerate() {
            assert_eq!(b.k[p * 3 + 1].to_bits(), k[r * n + c].to_bits(), "{name}");
            assert_eq!(b.m[p * 3 + 1].to_bits(), m[r * n + c].to_bits(), "{name}");
        }
    }
}

/// Where a static contribution follows a swept one on an entry of three,
/// the engine's sum (static part first) is the dense one reassociated:
/// k = 1 + 2⁻⁵³ + 2⁻⁵³ is 1 in the walk's order and 1 + 2⁻⁵² with the
/// swept a = 1 added last (the documented limit of `assembly.rs`).
#[test]
fn a_static_part_summed_first_is_the_dense_sum_reassociated() {
    let model = Model::new("three", &["x"])
        .unwrap()
        .with_parameter("a", "1")
        .unwrap()
        .with_parameter("m", "1")
        .unwrap()
        .with_element(ElementKind::Inertia, "m", "m", &[("x", "1")])
        .unwrap()
        .with_element(ElementKind::Spring, "a", "a", &[("x", "1")])
        .unwrap()
        .with_element(ElementKind::Spring, "b", "2^-53", &[("x", "1")])
        .unwrap()
        .with_element(ElementKind::Spring, "c", "2^-53", &[("x", "1")])
        .unwrap();
    let swept = [0, 1].map(|i| model.parameter_index(["a", "m"][i]).unwrap());
    let sys = Parametric::new(&model, &swept).unwrap();
    let (mut s, mut m, mut k) = (sys.scratch(), [0.0], [0.0]);
    sys.assemble(&[1.0, 1.0], &mut s, &mut m, &mut k).unwrap();
    let (_, k0) = model.assemble_with(&model.parameter_values()).unwrap();
    assert_eq!(k0.as_slice(), &[1.0]);
    assert_eq!(k, [1.0 + f64::EPSILON]);
}
