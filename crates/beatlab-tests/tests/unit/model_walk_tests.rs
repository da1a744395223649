//! Moved from `crates/beatlab/src/model/mod.rs` (its `walk_tests` module; issue 27: the library compiles once).
//!
//! Identities of the assembly walk (`walk.rs`): the dense sink's M, K and C
//! are the sparse sink's triplets summed in the walk's order, bit for bit,
//! on the paper model, the chain, the damped quarter-car and a model of
//! file matrices, expression matrices, elements and dampers together; and
//! the sparse matrices built from those triplets agree with them.

use beatlab::__internals::model::assembly::Dense;
use beatlab::__internals::model::sparse_assembly::Triplets;
use beatlab::model::matrix_file::MatrixData;
use beatlab::model::{MatrixRole, Model};

/// A model of everything the walk visits: a dense file M and C, a sparse
/// file K, expression matrices of M, K and C, inertia, springs (with
/// repeated and non-unit coefficients) and dampers on 4 coordinates.
pub(crate) fn file_matrix_model() -> Model {
    let text = r#"
coordinates = ["q1", "q2", "q3", "q4"]
mass_matrix = [["m0", 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, "m0/3"]]
stiffness_matrix = [["ka/7", "-ka/7", 0, 0], ["-ka/7", "ka/7", 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]]
damping_matrix = [[0.1, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0.3]]
[parameters]
m0 = 0.7
mb = 1.9
ka = 130
kb = 41
cd = 2.5
[[inertia]]
value = "mb"
velocity = { q2 = 1, q3 = 0.3 }
[[inertia]]
value = "mb/3"
velocity = { q1 = 0.1, q4 = -0.7 }
[[spring]]
value = "ka"
stretch = { q1 = 1 }
[[spring]]
value = "kb"
stretch = { q2 = -1.3, q3 = 0.7 }
[[spring]]
value = "kb/11"
stretch = { q4 = 0.9, q1 = -0.1 }
[[damper]]
value = "cd"
rate = { q3 = 1, q2 = -0.4 }
"#;
    let n = 4;
    let diag = |d: f64, off: f64| MatrixData::Dense {
        n,
        values: (0..n * n)
            .map(|p| match (p / n, p % n) {
                (i, j) if i == j => d + i as f64,
                (i, j) if i.abs_diff(j) == 1 => off,
                _ => 0.0,
            })
            .collect(),
    };
    // K: a fixed–fixed chain of springs 3.3 N/m with an explicit zero.
    let (mut rows, mut cols, mut values) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..n {
        for j in i.saturating_sub(1)..(i + 2).min(n) {
            rows.push(i);
            cols.push(j);
            values.push(match (i, j) {
                (2, 3) | (3, 2) => 0.0,
                _ if i == j => 6.6,
                _ => -3.3,
            });
        }
    }
    let k = MatrixData::Sparse {
        n,
        row_ptr: beatlab::sparse::row_offsets(n, &rows),
        cols,
        values,
    };
    Model::from_toml(text)
        .unwrap()
        .with_matrix_data(MatrixRole::Mass, "M", diag(1.1, 0.2))
        .unwrap()
        .with_matrix_data(MatrixRole::Stiffness, "K", k)
        .unwrap()
        .with_matrix_data(MatrixRole::Damping, "C", diag(0.05, -0.01))
        .unwrap()
}

/// The models of the identities.
fn models() -> Vec<(&'static str, Model)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/");
    vec![
        ("paper", Model::load("paper").unwrap()),
        ("chain", Model::load("chain").unwrap()),
        (
            "quarter-car",
            Model::load(&format!("{dir}quarter-car.toml")).unwrap(),
        ),
        (
            "paper-damped",
            Model::load(&format!("{dir}paper-damped.toml")).unwrap(),
        ),
        ("files", file_matrix_model()),
    ]
}

/// M, K, C (row-major) walked into the dense sink.
fn dense(model: &Model) -> [Vec<f64>; 3] {
    let n = model.dof();
    let [mut m, mut k, mut c] = [0; 3].map(|_| vec![0.0; n * n]);
    let params = model.parameter_values();
    model
        .walk(&params, &mut Dense::new(n, &mut m, &mut k, false))
        .unwrap();
    model
        .walk_damping(&params, &mut Dense::damping(n, &mut c))
        .unwrap();
    [m, k, c]
}

#[test]
fn the_dense_sink_is_the_sparse_sinks_triplets_summed_bit_for_bit() {
    for (name, model) in models() {
        let n = model.dof();
        let params = model.parameter_values();
        let mut t = Triplets::new([false; 2]);
        model.walk(&params, &mut t).unwrap();
        model.walk_damping(&params, &mut t).unwrap();
        let want = dense(&model);
        let viscous = !model.dampers().is_empty() || model.damping_spec().matrix.is_some();
        assert_eq!(want[2].iter().any(|&c| c != 0.0), viscous, "{name}");
        for (r, (part, want)) in t.parts.iter().zip(&want).enumerate() {
            let mut sum = vec![0.0; n * n];
            for &(i, j, v) in part {
                sum[i * n + j] += v;
            }
            for (p, (a, b)) in sum.iter().zip(want).enumerate() {
                assert_eq!(
                    a.to_bits(),
                    b.to_bits(),
                    "{name}: matrix {r} ({p}) {a} vs {b}"
                );
            }
        }
        // And the public paths agree with the sinks: M, K exactly, the
        // sparse matrices (duplicates summed in sorted order) to 4ε.
        let (m, k) = model.assemble_with(&params).unwrap();
        assert_eq!(m.as_slice(), &want[0][..], "{name}");
        assert_eq!(k.as_slice(), &want[1][..], "{name}");
        let c = model.assemble_viscous_elements(&params).unwrap();
        assert_eq!(c.as_slice(), &want[2][..], "{name}");
        let (sm, sk) = model.assemble_sparse().unwrap();
        for (s, d) in [(&sm, &want[0]), (&sk, &want[1])] {
            for i in 0..n {
                for j in 0..n {
                    let (a, b) = (s.get(i, j), d[i * n + j]);
                    assert!((a - b).abs() <= 4.0 * f64::EPSILON * b.abs(), "{name}");
                }
            }
        }
    }
}

#[test]
fn zero_entries_are_skipped_and_stored_zeros_kept() {
    let model = file_matrix_model();
    let mut t = Triplets::new([false; 2]);
    let params = model.parameter_values();
    model.walk(&params, &mut t).unwrap();
    // K: 10 stored entries of the file (two explicit zeros), the 4
    // non-zeros of the expression matrix, 1 + 4 + 4 element products.
    assert_eq!(t.parts[1].len(), 10 + 4 + 1 + 4 + 4);
    assert_eq!(t.parts[1].iter().filter(|e| e.2 == 0.0).count(), 2);
    // M: the 4 + 6 non-zeros of the dense file, 2 of the expression
    // matrix, 4 + 4 element products.
    assert_eq!(t.parts[0].len(), 10 + 2 + 4 + 4);
}

#[test]
fn the_walk_checks_each_value_and_names_it() {
    let text = r#"
coordinates = ["a", "b"]
mass_matrix = [[1, 0], [0, "1/z"]]
[parameters]
z = 0
[[spring]]
value = 1
stretch = { a = 1 }
"#;
    let model = Model::from_toml(text).unwrap();
    let params = model.parameter_values();
    let (mut m, mut k) = (vec![0.0; 4], vec![0.0; 4]);
    let e = model
        .walk(&params, &mut Dense::new(2, &mut m, &mut k, false))
        .unwrap_err()
        .to_string();
    assert!(e.contains("mass_matrix[2][2]"), "{e}");
    let mut model = file_matrix_model();
    model.set_parameter("cd", -1.0).unwrap();
    let e = model
        .assemble_viscous_elements(&model.parameter_values())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("[[damper]] #1: value") && e.contains("≥ 0"),
        "{e}"
    );
}
