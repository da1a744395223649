//! Unit tests of the matrix container and the reader dispatch.

use super::*;

#[test]
fn canonical_form_sorts_and_sums_duplicates() {
    let m = canonical_sparse(
        3,
        vec![2, 0, 2, 0, 1],
        vec![0, 1, 0, 0, 2],
        vec![1.0, 2.0, 3.0, 4.0, 5.0],
        false,
    );
    let MatrixData::Sparse {
        rows, cols, values, ..
    } = &m
    else {
        panic!("sparse expected");
    };
    assert_eq!(rows, &[0, 0, 1, 2]);
    assert_eq!(cols, &[0, 1, 2, 0]);
    assert_eq!(values, &[4.0, 2.0, 5.0, 4.0]);
    assert_eq!(m.nnz(), 4);
    assert_eq!(
        m.to_dense().unwrap(),
        [4.0, 2.0, 0.0, 0.0, 0.0, 5.0, 4.0, 0.0, 0.0]
    );
    // The comparison-sort path (n much larger than the entry count).
    let big = canonical_sparse(
        1 << 20,
        vec![7, 3, 7],
        vec![1, 2, 1],
        vec![1.0, 2.0, 0.5],
        false,
    );
    let MatrixData::Sparse { rows, values, .. } = &big else {
        panic!("sparse expected");
    };
    assert_eq!(
        (rows.as_slice(), values.as_slice()),
        (&[3, 7][..], &[2.0, 1.5][..])
    );
    assert!(big.to_dense().is_none());
}

#[test]
fn symmetry_and_consistency_checks() {
    let d = MatrixData::Dense {
        n: 2,
        values: vec![1.0, 2.0, 2.0, 3.0],
    };
    assert!(d.is_symmetric() && !d.is_sparse() && d.nnz() == 4);
    let s = canonical_sparse(2, vec![0, 1], vec![1, 0], vec![2.0, 2.5], false);
    assert!(!s.is_symmetric());
    // Mirrored, on both sort paths: the diagonal once.
    for n in [3, 1 << 20] {
        let m = canonical_sparse(n, vec![2, 0, 1], vec![0, 0, 0], vec![1.0, 2.0, 3.0], true);
        let MatrixData::Sparse {
            rows, cols, values, ..
        } = &m
        else {
            panic!("sparse expected");
        };
        assert_eq!(rows, &[0, 0, 0, 1, 2]);
        assert_eq!(cols, &[0, 1, 2, 0, 0]);
        assert_eq!(values, &[2.0, 3.0, 1.0, 3.0, 1.0]);
        assert!(m.is_symmetric());
    }
    let bad = MatrixData::Sparse {
        n: 2,
        rows: vec![5],
        cols: vec![0],
        values: vec![1.0],
    };
    assert!(bad.to_dense().is_none());
}

#[test]
fn abbreviates_long_text_on_a_char_boundary() {
    assert_eq!(abbreviate("  1 2 3 \r"), "1 2 3");
    let long = "é".repeat(100);
    assert_eq!(abbreviate(&long).chars().count(), 81);
}

#[test]
fn other_extensions_are_refused_naming_the_allowed_ones() {
    let e = read_matrix(Path::new("k.csv")).unwrap_err().to_string();
    assert!(
        e.contains("`.csv`") && e.contains(".mtx") && e.contains(".npy"),
        "{e}"
    );
    let e = read_matrix(Path::new("no_extension")).unwrap_err();
    assert!(matches!(e, MatrixFileError::Extension { .. }));
    assert!(e.to_string().contains("(no extension)"), "{e}");
    let e = read_matrix(Path::new("/nonexistent/k.mtx")).unwrap_err();
    assert!(matches!(e, MatrixFileError::Io { .. }));
}
