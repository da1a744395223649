//! Moved from `crates/beatlab/src/model/matrix_file/mtx_parallel.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Tests of the parallel coordinate reader: the same matrices as the
//! sequential loop, the fallback on every line it does not accept.

use beatlab::__internals::model::matrix_file::canonical::canonical_sparse;
use beatlab::__internals::model::matrix_file::mtx::parse_declared;
use beatlab::__internals::model::matrix_file::mtx_parallel::*;
use beatlab::model::matrix_file::MatrixData;
use beatlab::model::matrix_file::{parse_matrix_market, Symmetry};

/// A body of `lines` entries "i j v" of a symmetric 1000 × 1000 matrix,
/// in no order, with blank and comment lines and CRLF ends here and there.
fn body(lines: usize) -> String {
    let mut s = String::new();
    for k in 0..lines {
        let (i, j) = (k % 1000 + 1, (k * 7) % (k % 1000 + 1) + 1);
        let end = if k % 5 == 0 { "\r\n" } else { "\n" };
        s.push_str(&format!("{i} {j} {k}.5e-3{end}"));
        if k % 97 == 0 {
            s.push_str("\n% comment\n \t\n");
        }
    }
    s
}

/// The entries of a body as a test parser reads them (three fields,
/// 1-based indices), 0-based, in file order.
fn entries(body: &str) -> (Vec<usize>, Vec<usize>, Vec<f64>) {
    let (mut is, mut js, mut vs) = (vec![], vec![], vec![]);
    for line in body.lines() {
        let f: Vec<&str> = line.split_ascii_whitespace().collect();
        if f.is_empty() || f[0].starts_with('%') {
            continue;
        }
        is.push(f[0].parse::<usize>().unwrap() - 1);
        js.push(f[1].parse::<usize>().unwrap() - 1);
        vs.push(f[2].parse().unwrap());
    }
    (is, js, vs)
}

fn real(v: &str) -> Option<f64> {
    v.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// The body of a matrix of order n, its lines sorted by (row, column) or
/// by (column, row), lower triangle only if `lower`; a band of width 3.
fn sorted_body(n: usize, by_row: bool, lower: bool) -> String {
    let mut pos = vec![];
    for i in 0..n {
        for j in i.saturating_sub(3)..(i + 4).min(n) {
            if !lower || i >= j {
                pos.push(if by_row { (i, j) } else { (j, i) });
            }
        }
    }
    pos.sort();
    let mut s = String::new();
    for (a, b) in pos {
        let (i, j) = if by_row { (a, b) } else { (b, a) };
        let v = if (i + j) % 11 == 0 {
            0.0
        } else {
            (i * 31 + j) as f64 / 8.0 - 3e3
        };
        s.push_str(&format!("{} {} {v:e}\n", i + 1, j + 1));
    }
    s
}

#[test]
fn chunks_cut_after_line_ends_and_cover_the_body() {
    let b = body(5000);
    let parts = chunks(&b, 1000);
    assert!(parts.len() > 10);
    assert_eq!(parts.concat(), b);
    assert!(parts[..parts.len() - 1].iter().all(|p| p.ends_with('\n')));
}

#[test]
fn unsorted_entries_give_the_canonical_form_of_the_file_order() {
    let b = body(20_000);
    let (is, js, vs) = entries(&b);
    for symmetry in [Symmetry::Declared, Symmetry::Undeclared] {
        let want = canonical_sparse(1000, is.clone(), js.clone(), vs.clone(), symmetry);
        for size in [64, 4096, 1 << 20] {
            let got = in_chunks(&b, size, 1000, symmetry, 20_000, &real).unwrap();
            assert_eq!(got, want, "{symmetry:?} size {size}");
        }
    }
}

#[test]
fn sorted_symmetric_files_are_placed_directly_as_canonical_sparse_sorts_them() {
    for by_row in [true, false] {
        for lower in [true, false] {
            let b = sorted_body(3000, by_row, lower);
            let (is, js, vs) = entries(&b);
            let count = vs.len() as u64;
            for symmetry in [Symmetry::Declared, Symmetry::Undeclared] {
                let symmetric = symmetry == Symmetry::Declared;
                if symmetric && !lower {
                    assert!(in_chunks(&b, 4096, 3000, Symmetry::Declared, count, &real).is_none());
                    continue;
                }
                let want = canonical_sparse(3000, is.clone(), js.clone(), vs.clone(), symmetry);
                for size in [50, 4096, 1 << 20] {
                    let got = in_chunks(&b, size, 3000, symmetry, count, &real).unwrap();
                    let bits = |m: &MatrixData| match m {
                        MatrixData::Sparse { values, .. } => {
                            values.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
                        }
                        MatrixData::Dense { .. } => unreachable!(),
                    };
                    assert_eq!(got, want, "{by_row} {lower} {symmetric} {size}");
                    assert_eq!(bits(&got), bits(&want));
                    if symmetric {
                        assert!(got.is_symmetric());
                    }
                }
            }
        }
    }
}

#[test]
fn a_repeated_position_in_a_sorted_looking_file_is_summed_in_file_order() {
    let mut b = sorted_body(2000, true, true);
    b.push_str("2000 1999 0.1\n2000 1999 0.2\n");
    let (is, js, vs) = entries(&b);
    let want = canonical_sparse(2000, is, js, vs.clone(), Symmetry::Declared);
    let got = in_chunks(&b, 4096, 2000, Symmetry::Declared, vs.len() as u64, &real).unwrap();
    assert_eq!(got, want);
}

#[test]
fn a_line_not_accepted_or_a_wrong_count_gives_none() {
    let good = body(3000);
    assert!(in_chunks(&good, 512, 1000, Symmetry::Declared, 2999, &real).is_none());
    assert!(in_chunks(&good, 512, 1000, Symmetry::Declared, 3001, &real).is_none());
    for bad in [
        "1 2 3\n",
        "1 1\n",
        "1 1 x\n",
        "0 1 1\n",
        "1001 1 1\n",
        "1 1 inf\n",
        "1 1 1 1\n",
        "1 1\n 3\n",
        "+1 1 1\n",
        "1\u{b}1 1\n",
        "1x 1 1\n",
        "0000000000000000000001 1 1\n",
        "1 1 1\u{a0}\n",
    ] {
        let text = format!("{good}{bad}");
        let count = 3000 + bad.lines().count() as u64;
        assert!(
            in_chunks(&text, 512, 1000, Symmetry::Declared, count, &real).is_none(),
            "{bad:?}"
        );
    }
}

#[test]
fn odd_but_valid_lines_are_read_as_the_sequential_reader_reads_them() {
    let head = "%%MatrixMarket matrix coordinate real symmetric\n1000 1000 ";
    let mut b = sorted_body(1000, true, true);
    for line in [
        "  7\t3  1e1 \r\n",
        "\u{c}9 09 -0\n",
        "\n  % x y z\n",
        "12 5 +.5\r\n",
    ] {
        b.push_str(line);
    }
    b = b.repeat(40);
    let count = entries(&b).2.len();
    let text = format!("{head}{count}\n{b}");
    assert!(b.len() >= PARALLEL_MIN_BYTES);
    let fast = parse_declared(text.as_bytes(), "k.mtx").unwrap();
    let (is, js, vs) = entries(&b);
    assert_eq!(
        fast,
        (
            canonical_sparse(1000, is, js, vs, Symmetry::Declared),
            Symmetry::Declared
        )
    );
    let general = text.replacen("symmetric", "general", 1);
    let (is, js, vs) = entries(&b);
    let want = canonical_sparse(1000, is, js, vs, Symmetry::Undeclared);
    assert_eq!(
        parse_matrix_market(general.as_bytes(), "k.mtx").unwrap(),
        want
    );
}

#[test]
fn a_large_file_reads_as_the_sequential_reader_reads_it() {
    let head = "%%MatrixMarket matrix coordinate real symmetric\n1000 1000 ";
    let b = body(80_000);
    assert!(b.len() >= PARALLEL_MIN_BYTES);
    let read = |text: String| parse_matrix_market(text.as_bytes(), "k.mtx");
    let fast = read(format!("{head}80000\n{b}")).unwrap();
    let (is, js, vs) = entries(&b);
    assert_eq!(fast, canonical_sparse(1000, is, js, vs, Symmetry::Declared));
    // Errors far into the file: the sequential reader names them.
    let lines = b.lines().count() + 3;
    for (count, bad) in [(80_001, "1 2 3"), (80_001, "1 1 1e999"), (80_000, "5 5 5")] {
        let err = read(format!("{head}{count}\n{b}{bad}\n"))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains(&format!("line {lines}")) && err.contains(bad),
            "{err}"
        );
    }
}
