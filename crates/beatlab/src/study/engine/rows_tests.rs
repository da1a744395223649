//! Tests of `rows.rs`.

use super::RowPlan;
use crate::model::{ElementKind, Model};
use crate::study::engine::assembly::Parametric;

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
