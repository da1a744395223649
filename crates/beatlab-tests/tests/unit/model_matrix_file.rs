//! Moved from `crates/beatlab/src/model/matrix_file/mod.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Unit tests of the matrix container and the reader dispatch.

use beatlab::__internals::model::matrix_file::canonical::canonical_sparse;
use beatlab::__internals::model::matrix_file::mtx;
use beatlab::error::abbreviate;
use beatlab::error::MatrixFileError;
use beatlab::model::matrix_file::*;
use std::path::Path;

#[test]
fn canonical_form_sorts_and_sums_duplicates() {
    let m = canonical_sparse(
        3,
        vec![2, 0, 2, 0, 1],
        vec![0, 1, 0, 0, 2],
        vec![1.0, 2.0, 3.0, 4.0, 5.0],
        Symmetry::Undeclared,
    );
    let (rows, cols, values) = m.coo();
    assert_eq!(rows, [0, 0, 1, 2]);
    assert_eq!(cols, [0, 1, 2, 0]);
    assert_eq!(values, [4.0, 2.0, 5.0, 4.0]);
    let MatrixData::Sparse { row_ptr, .. } = &m else {
        panic!("sparse expected");
    };
    assert_eq!(row_ptr, &[0, 2, 3, 4]);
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
        Symmetry::Undeclared,
    );
    let (rows, _, values) = big.coo();
    assert_eq!((&rows[..], &values[..]), (&[3, 7][..], &[2.0, 1.5][..]));
    assert!(big.to_dense().is_none());
}

#[test]
fn symmetry_and_consistency_checks() {
    let d = MatrixData::Dense {
        n: 2,
        values: vec![1.0, 2.0, 2.0, 3.0],
    };
    assert!(d.is_symmetric() && !d.is_sparse() && d.nnz() == 4);
    let s = canonical_sparse(
        2,
        vec![0, 1],
        vec![1, 0],
        vec![2.0, 2.5],
        Symmetry::Undeclared,
    );
    assert!(!s.is_symmetric());
    // Mirrored, on both sort paths: the diagonal once.
    for n in [3, 1 << 20] {
        let m = canonical_sparse(
            n,
            vec![2, 0, 1],
            vec![0, 0, 0],
            vec![1.0, 2.0, 3.0],
            Symmetry::Declared,
        );
        let (rows, cols, values) = m.coo();
        assert_eq!(rows, [0, 0, 0, 1, 2]);
        assert_eq!(cols, [0, 1, 2, 0, 0]);
        assert_eq!(values, [2.0, 3.0, 1.0, 3.0, 1.0]);
        assert!(m.is_symmetric());
    }
    // Compressed rows that do not hold together: refused by the structure
    // check, so neither expanded nor called symmetric.
    for (row_ptr, cols) in [
        (vec![0, 1], vec![0]),
        (vec![0, 1, 2], vec![0]),
        (vec![0, 1, 0], vec![0]),
        (vec![0, 0, 1], vec![5]),
    ] {
        let bad = MatrixData::Sparse {
            n: 2,
            row_ptr,
            cols,
            values: vec![1.0],
        };
        assert!(bad.check_structure().is_err());
        assert!(bad.to_dense().is_none() && !bad.is_symmetric());
    }
    let short = MatrixData::Dense {
        n: 2,
        values: vec![1.0; 3],
    };
    assert!(short
        .check_structure()
        .unwrap_err()
        .contains("3 values for a 2 × 2"));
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

#[test]
fn a_file_declared_symmetric_reads_as_exactly_symmetric() {
    // Random lower-triangle entries with repeats, read by the sequential
    // loop: what lets the model skip its symmetry check.
    let mut s = 0x2545_f491_4f6c_dd1du64;
    let mut next = move |m: u64| {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s % m
    };
    for _ in 0..50 {
        let n = 1 + next(12) as usize;
        let lines: Vec<String> = (0..next(40))
            .map(|_| {
                let i = 1 + next(n as u64);
                let j = 1 + next(i);
                format!("{i} {j} {}e-{}", next(2000) as f64 - 1000.0, next(20))
            })
            .collect();
        let text = format!(
            "%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {}\n{}\n",
            lines.len(),
            lines.join("\n")
        );
        let (m, declared) = mtx::parse_declared(text.as_bytes(), "k.mtx").unwrap();
        assert!(declared == Symmetry::Declared && m.is_symmetric(), "{text}");
        let dense = m.to_dense().unwrap();
        assert!((0..n * n).all(|p| dense[p].to_bits() == dense[(p % n) * n + p / n].to_bits()));
    }
    let general = "%%MatrixMarket matrix coordinate real general\n1 1 1\n1 1 1\n";
    let (_, symmetry) = mtx::parse_declared(general.as_bytes(), "k.mtx").unwrap();
    assert_eq!(symmetry, Symmetry::Undeclared);
}
