//! Moved from `crates/beatlab/src/model/sparse_assembly.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::model::matrix_file::MatrixData;
use beatlab::model::ElementKind;
use beatlab::model::MatrixRole;
use beatlab::model::Model;
use beatlab::sparse::SparseSym;

/// The entries of K of a fixed–fixed chain of n springs k, row by row.
fn chain_entries(n: usize, k: f64) -> Vec<(usize, usize, f64)> {
    let mut t = Vec::new();
    for i in 0..n {
        if i > 0 {
            t.push((i, i - 1, -k));
        }
        t.push((i, i, 2.0 * k));
        if i + 1 < n {
            t.push((i, i + 1, -k));
        }
    }
    t
}

/// K of a fixed–fixed chain of n unit springs, as compressed rows.
fn chain(n: usize) -> MatrixData {
    let t = chain_entries(n, 1.0);
    let rows: Vec<usize> = t.iter().map(|e| e.0).collect();
    MatrixData::Sparse {
        n,
        row_ptr: beatlab::sparse::row_offsets(n, &rows),
        cols: t.iter().map(|e| e.1).collect(),
        values: t.iter().map(|e| e.2).collect(),
    }
}

#[test]
fn file_matrices_alone_are_taken_as_read_and_names_stay_unmade() {
    let n = 6;
    let mass = MatrixData::Dense {
        n,
        values: (0..n * n)
            .map(|p| if p % (n + 1) == 0 { 2.0 } else { 0.0 })
            .collect(),
    };
    let model = Model::with_generated_coordinates("chain", "q", n)
        .unwrap()
        .with_matrix_data(MatrixRole::Mass, "M", mass)
        .unwrap()
        .with_matrix_data(MatrixRole::Stiffness, "K", chain(n))
        .unwrap();
    let (m, k) = model.assemble_sparse().unwrap();
    assert!(
        !model.coordinate_names_made(),
        "the sparse assembly made the names"
    );
    let want = SparseSym::from_triplets(n, &chain_entries(n, 1.0)).unwrap();
    assert_eq!(k, want);
    assert_eq!(m, SparseSym::from_diagonal(&[2.0; 6]).unwrap());
    assert_eq!(k.dim(), n);
    assert_eq!(model.coordinates()[n - 1], "q6");
    assert!(model.coordinate_names_made());
}

/// A fixed–fixed chain of n masses m = 2 kg and n + 1 springs of value
/// `spring` (an expression of k = 3 N/m) written as elements on
/// generated coordinates q1 … qn.
fn element_chain(n: usize, spring: &str) -> Model {
    let mut model = Model::with_generated_coordinates("chain", "q", n)
        .unwrap()
        .with_parameter("m", "2")
        .unwrap()
        .with_parameter("k", "3")
        .unwrap();
    for i in 1..=n {
        let q = format!("q{i}");
        model = model
            .with_element(ElementKind::Inertia, &format!("m{i}"), "m", &[(&q, "1")])
            .unwrap();
    }
    for i in 0..=n {
        let (a, b) = (format!("q{i}"), format!("q{}", i + 1));
        let map: Vec<(&str, &str)> = match i {
            0 => vec![(&b, "1")],
            _ if i == n => vec![(&a, "-1")],
            _ => vec![(&a, "-1"), (&b, "1")],
        };
        model = model
            .with_element(ElementKind::Spring, &format!("s{i}"), spring, &map)
            .unwrap();
    }
    model
}

#[test]
fn elements_on_generated_coordinates_assemble_without_making_the_names() {
    let n = 7;
    let model = element_chain(n, "k");
    let (m, k) = model.assemble_sparse().unwrap();
    assert!(
        !model.coordinate_names_made(),
        "the elements made the names"
    );
    assert_eq!(m, SparseSym::from_diagonal(&[2.0; 7]).unwrap());
    let want = SparseSym::from_triplets(n, &chain_entries(n, 3.0)).unwrap();
    assert_eq!(k, want);
}

#[test]
fn a_non_finite_element_value_or_coefficient_is_named_in_the_error() {
    let e = element_chain(3, "k/0")
        .assemble_sparse()
        .unwrap_err()
        .to_string();
    assert!(e.contains("[[spring]] s0: value"), "{e}");
    let model = Model::with_generated_coordinates("c", "q", 2)
        .unwrap()
        .with_parameter("z", "0")
        .unwrap()
        .with_element(ElementKind::Inertia, "m1", "1", &[("q1", "1")])
        .unwrap()
        .with_element(ElementKind::Inertia, "m2", "1", &[("q2", "1")])
        .unwrap()
        .with_element(ElementKind::Spring, "s", "1", &[("q1", "1"), ("q2", "0/z")])
        .unwrap();
    let e = model.assemble_sparse().unwrap_err().to_string();
    assert!(e.contains("[[spring]] s: stretch.q2"), "{e}");
}

#[test]
fn an_undeclared_asymmetric_file_matrix_is_refused_before_assembly() {
    let MatrixData::Sparse {
        n,
        row_ptr,
        cols,
        mut values,
    } = chain(4)
    else {
        unreachable!()
    };
    values[1] = -1.5; // (0, 1) ≠ (1, 0)
    let data = MatrixData::Sparse {
        n,
        row_ptr,
        cols,
        values,
    };
    let e = Model::with_generated_coordinates("c", "q", 4)
        .unwrap()
        .with_matrix_data(MatrixRole::Stiffness, "K", data)
        .unwrap_err()
        .to_string();
    assert!(e.contains("symmetric"), "{e}");
    let broken = MatrixData::Sparse {
        n: 4,
        row_ptr: vec![0, 2, 1, 3, 4],
        cols: vec![0, 1, 1, 2],
        values: vec![1.0; 4],
    };
    let e = Model::with_generated_coordinates("c", "q", 4)
        .unwrap()
        .with_matrix_data(MatrixRole::Stiffness, "K", broken)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("stiffness_matrix (K)")
            && e.contains("row 1 (0-based) starts at offset 2 but ends at 1"),
        "{e}"
    );
}
