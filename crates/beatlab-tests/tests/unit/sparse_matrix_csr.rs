//! Moved from `crates/beatlab/src/sparse/matrix/csr.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::sparse::matrix::csr::*;
use beatlab::__internals::sparse::matrix::SparseSym;
use beatlab::__internals::sparse::matrix::PARALLEL_MIN_DIM;
use beatlab::error::SparseError;

/// A random sparse n × n matrix as triplets sorted by row, then column:
/// symmetric or not, with zeros and (if `bad`) a NaN, or two entries of a
/// row out of order.
fn random(seed: u64, n: usize, symmetric: bool, bad: u64) -> Vec<(usize, usize, f64)> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    let mut t = std::collections::BTreeMap::new();
    for i in 0..n {
        t.insert((i, i), (next() % 7) as f64 - 1.0);
        for _ in 0..(next() % 4) {
            let j = i.saturating_sub((next() % 40) as usize);
            let v = ((next() % 2001) as f64 - 1000.0) / 64.0;
            t.insert((i, j), v);
            let w = if symmetric {
                v
            } else {
                v + (next() % 2) as f64
            };
            t.insert((j, i), w);
        }
    }
    let mut t: Vec<_> = t.into_iter().map(|((i, j), v)| (i, j, v)).collect();
    match bad {
        1 => t[n / 2].2 = f64::NAN,
        2 => {
            // Two entries of one row swapped (the row stays the row).
            let k = (1..t.len()).find(|&k| t[k].0 == t[k - 1].0).unwrap();
            t.swap(k - 1, k);
        }
        _ => {}
    }
    t
}

fn csr(n: usize, t: &[(usize, usize, f64)]) -> (Vec<usize>, Vec<usize>, Vec<f64>) {
    let rows: Vec<usize> = t.iter().map(|e| e.0).collect();
    (
        row_offsets(n, &rows),
        t.iter().map(|e| e.1).collect(),
        t.iter().map(|e| e.2).collect(),
    )
}

fn bits(m: &SparseSym) -> Vec<u64> {
    m.parts().2.iter().map(|v| v.to_bits()).collect()
}

fn same(a: &Result<SparseSym, SparseError>, b: &Result<SparseSym, SparseError>, what: &str) {
    match (a, b) {
        (Ok(a), Ok(b)) => {
            assert!(a.same_pattern(b), "{what}");
            assert_eq!(bits(a), bits(b), "{what}");
        }
        (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "{what}"),
        (a, b) => panic!("{what}: {a:?} vs {b:?}"),
    }
}

#[test]
fn every_csr_constructor_is_from_triplets_bit_for_bit() {
    // Every (symmetric, bad) pair twice: clean symmetric input takes the
    // rows as they are (and the declared constructor trusts them).
    for seed in 0..12 {
        for n in [10, PARALLEL_MIN_DIM / 3, PARALLEL_MIN_DIM + 7] {
            let (symmetric, bad) = (seed % 2 == 0, (seed / 2) % 3);
            let t = random(seed, n, symmetric, bad);
            let (row_ptr, cols, values) = csr(n, &t);
            let what = format!("seed {seed} n {n}");
            let want = SparseSym::from_triplets(n, &t);
            same(
                &want,
                &SparseSym::from_csr(n, &row_ptr, &cols, &values),
                &what,
            );
            same(
                &want,
                &SparseSym::from_csr_par(n, &row_ptr, &cols, &values),
                &what,
            );
            let (r, c, v) = (row_ptr.clone(), cols.clone(), values.clone());
            same(&want, &SparseSym::from_csr_vecs(n, r, c, v), &what);
            if symmetric {
                let (r, c, v) = (row_ptr.clone(), cols.clone(), values.clone());
                same(&want, &SparseSym::from_csr_declared_vecs(n, r, c, v), &what);
            }
        }
    }
}

#[test]
fn an_exactly_symmetric_matrix_is_taken_as_its_rows() {
    let n = PARALLEL_MIN_DIM + 7;
    let t = random(5, n, true, 0);
    let (row_ptr, cols, values) = csr(n, &t);
    for a in [
        SparseSym::from_csr(n, &row_ptr, &cols, &values).unwrap(),
        SparseSym::from_csr_par(n, &row_ptr, &cols, &values).unwrap(),
        SparseSym::from_csr_declared_vecs(n, row_ptr.clone(), cols.clone(), values.clone())
            .unwrap(),
    ] {
        assert_eq!(a.parts().0, row_ptr);
        assert_eq!(a.parts().1, cols);
        assert_eq!(
            bits(&a),
            values.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
    }
}

/// Row offsets, columns, values and what the refusal says.
type Case = (Vec<usize>, Vec<usize>, Vec<f64>, &'static str);

#[test]
fn rows_that_do_not_make_a_matrix_are_refused_with_what_is_wrong() {
    let n = 3;
    let (row_ptr, cols, values) = (vec![0, 1, 2, 3], vec![0, 1, 2], vec![1.0, 2.0, 3.0]);
    assert!(check_csr(n, &row_ptr, &cols, &values).is_ok());
    let cases: [Case; 5] = [
        (
            vec![0, 1, 3],
            cols.clone(),
            values.clone(),
            "3 row offsets for 3 rows",
        ),
        (
            row_ptr.clone(),
            vec![0, 1],
            values.clone(),
            "2 column indices for 3 values",
        ),
        (
            vec![0, 1, 2, 2],
            cols.clone(),
            values.clone(),
            "from 0 to 2",
        ),
        (
            vec![0, 2, 1, 3],
            cols.clone(),
            values.clone(),
            "row 1 (0-based) starts at offset 2 but ends at 1",
        ),
        (
            row_ptr.clone(),
            vec![0, 3, 2],
            values.clone(),
            "column index 3",
        ),
    ];
    for (r, c, v, why) in cases {
        let reason = check_csr(n, &r, &c, &v).unwrap_err();
        assert!(reason.contains(why), "{reason} (wanted {why})");
        let err = SparseSym::from_csr_par(n, &r, &c, &v).unwrap_err();
        assert!(matches!(err, SparseError::Rows { dim: 3, .. }), "{err}");
        // Broken rows are iterated without a panic, within the entries.
        assert!(csr_entries(&r, &c, &v).all(|(i, _, x)| i < n && v.contains(&x)));
    }
}

#[test]
fn row_offsets_and_entries_invert_each_other() {
    let n = 40;
    let t = random(9, n, false, 0);
    let (row_ptr, cols, values) = csr(n, &t);
    assert_eq!(row_ptr.len(), n + 1);
    let back: Vec<_> = csr_entries(&row_ptr, &cols, &values).collect();
    assert_eq!(back, t);
    assert_eq!(row_offsets(3, &[]), vec![0, 0, 0, 0]);
    assert_eq!(row_offsets(3, &[1, 1, 2]), vec![0, 0, 2, 3]);
}
