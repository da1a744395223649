//! Moved from `crates/beatlab/src/model/matrix_file/mtx.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Unit tests of the Matrix Market reader's details.

use beatlab::__internals::model::matrix_file::mtx::*;
use beatlab::error::MatrixFileError;
use beatlab::model::matrix_file::MatrixData;

fn read(text: &str) -> Result<MatrixData, MatrixFileError> {
    parse_matrix_market(text.as_bytes(), "k.mtx")
}

fn message(text: &str) -> String {
    read(text).unwrap_err().to_string()
}

fn sparse(m: &MatrixData) -> (Vec<usize>, Vec<usize>, Vec<f64>) {
    m.coo()
}

#[test]
fn symmetric_coordinate_is_expanded_with_the_diagonal_once() {
    let m = read(
        "%%MatrixMarket matrix coordinate real symmetric\n% c\n3 3 4\n\
         1 1 2\n2 1 -1\n3 3 4.5e0\n3 2 -5E-1\n",
    )
    .unwrap();
    assert_eq!(m.dim(), 3);
    let (r, c, v) = sparse(&m);
    assert_eq!(r, [0, 0, 1, 1, 2, 2]);
    assert_eq!(c, [0, 1, 0, 2, 1, 2]);
    assert_eq!(v, [2.0, -1.0, -1.0, -0.5, -0.5, 4.5]);
    assert!(m.is_symmetric());
}

#[test]
fn keywords_are_case_insensitive_and_layout_is_lenient() {
    let text = "\u{feff}%%matrixmarket MATRIX Coordinate DOUBLE General\r\n\r\n%\r\n\
                2  2  3 \r\n 2\t1 7\r\n\r\n% late comment\r\n1 1 1\r\n2 1 0.5";
    let (r, c, v) = sparse(&read(text).unwrap());
    assert_eq!((r, c, v), (vec![0, 1], vec![0, 0], vec![1.0, 7.5]));
}

#[test]
fn duplicates_are_summed_in_file_order() {
    let m =
        read("%%MatrixMarket matrix coordinate integer symmetric\n2 2 3\n2 1 3\n2 1 -4\n1 1 0\n")
            .unwrap();
    assert_eq!(m.to_dense().unwrap(), [0.0, -1.0, -1.0, 0.0]);
    assert_eq!(m.nnz(), 3); // the explicit zero is kept
}

#[test]
fn array_formats_are_column_major() {
    let g = read("%%MatrixMarket matrix array real general\n2 2\n1\n2\n3\n4\n").unwrap();
    assert_eq!(
        g,
        MatrixData::Dense {
            n: 2,
            values: vec![1.0, 3.0, 2.0, 4.0]
        }
    );
    let s = read("%%MatrixMarket matrix array integer symmetric\n3 3\n1\n2\n3\n4\n5\n6\n").unwrap();
    assert_eq!(
        s.to_dense().unwrap(),
        [1.0, 2.0, 3.0, 2.0, 4.0, 5.0, 3.0, 5.0, 6.0]
    );
}

#[test]
fn header_errors_say_what_is_allowed() {
    let e = message("");
    assert!(e.contains("line 1") && e.contains("empty"), "{e}");
    let e = message("%MatrixMarket matrix coordinate real general\n1 1 1\n1 1 1\n");
    assert!(
        e.contains("line 1") && e.contains("starts with `%%MatrixMarket`"),
        "{e}"
    );
    let e = message("%%MatrixMarket matrix coordinate real\n");
    assert!(
        e.contains("expected 5 words") && e.contains("found 4"),
        "{e}"
    );
    for (word, what, allowed) in [
        ("vector coordinate real general", "object", "matrix"),
        ("matrix dense real general", "format", "coordinate, array"),
        (
            "matrix coordinate pattern general",
            "field",
            "real, double, integer",
        ),
        (
            "matrix coordinate complex general",
            "field",
            "real, double, integer",
        ),
        (
            "matrix coordinate real hermitian",
            "symmetry",
            "general, symmetric",
        ),
        (
            "matrix coordinate real skew-symmetric",
            "symmetry",
            "general, symmetric",
        ),
    ] {
        let e = message(&format!("%%MatrixMarket {word}\n1 1 1\n1 1 1\n"));
        assert!(
            e.contains(&format!("{what} `")) && e.contains(allowed),
            "{e}"
        );
        assert!(e.starts_with("k.mtx, line 1: "), "{e}");
    }
}

#[test]
fn size_errors_name_the_line() {
    let h = "%%MatrixMarket matrix coordinate real general\n% one\n";
    let e = message(h);
    assert!(
        e.contains("line 3") && e.contains("rows columns entries"),
        "{e}"
    );
    let e = message(&format!("{h}3 3\n"));
    assert!(e.contains("line 3") && e.contains("found 2 fields"), "{e}");
    let e = message(&format!("{h}3 x 1\n"));
    assert!(e.contains("`x` is not a non-negative integer"), "{e}");
    let e = message(&format!("{h}3 2 1\n1 1 1\n"));
    assert!(e.contains("line 3") && e.contains("3 × 2"), "{e}");
    let e = message(&format!("{h}0 0 0\n"));
    assert!(e.contains("0 × 0"), "{e}");
    let huge = "1000000000000";
    let e = read(&format!("{h}{huge} {huge} {huge}\n")).unwrap_err();
    assert!(
        matches!(e, MatrixFileError::TooLarge { what: "rows", .. }),
        "{e}"
    );
    let e = read(&format!("{h}5 5 {huge}\n1 1 1\n")).unwrap_err();
    assert!(
        matches!(
            e,
            MatrixFileError::TooLarge {
                what: "entries",
                ..
            }
        ),
        "{e}"
    );
    let e = read(&format!("{h}9999999 9999999 999999999\n1 1 1\n")).unwrap_err();
    assert!(
        matches!(e, MatrixFileError::TooFewEntries { found: 1, .. }),
        "{e}"
    );
    let a = "%%MatrixMarket matrix array real general\n";
    let e = read(&format!("{a}10000000 10000000\n1\n")).unwrap_err();
    assert!(
        matches!(e, MatrixFileError::TooFewEntries { found: 1, .. }),
        "{e}"
    );
}

#[test]
fn entry_errors_name_the_line_and_the_text() {
    let h = "%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 1\n";
    for (entry, reason) in [
        ("2 1", "has 2 fields; expected 3"),
        ("2 1 1 1", "has 4 fields"),
        ("0 1 1", "row index 0 is out of range; allowed: 1 to 2"),
        ("2 3 1", "column index 3 is out of range"),
        ("-1 1 1", "`-1` is not a row index"),
        ("2 1.0 1", "`1.0` is not a column index"),
        ("2 1 abc", "`abc` is not a real number"),
        ("2 1 1.0D+00", "`1.0D+00` is not a real number"),
        ("2 1 NaN", "value `NaN` is not finite"),
        ("2 1 -inf", "value `-inf` is not finite"),
        ("1 2 1", "row 1, column 2 is in the upper triangle"),
    ] {
        let e = message(&format!("{h}{entry}\n"));
        assert!(
            e.starts_with("k.mtx, line 4: ") && e.contains(entry) && e.contains(reason),
            "{entry}: {e}"
        );
    }
    let e = message(&format!("{h}2 1 1\n% end\n2 2 1\n"));
    assert!(
        e.contains("line 6") && e.contains("one too many") && e.contains("line 2"),
        "{e}"
    );
    let e = message(&format!("{h}\n% end\n"));
    assert!(
        e.contains("line 3") && e.contains("after 1 entries") && e.contains("announces 2"),
        "{e}"
    );
    let e = message("%%MatrixMarket matrix array integer general\n1 1\n2.5\n");
    assert!(e.contains("line 3") && e.contains("an integer"), "{e}");
    let e = message("%%MatrixMarket matrix array real general\n1 1\n2 3\n");
    assert!(
        e.contains("line 3") && e.contains("expected 1: `value`"),
        "{e}"
    );
}

#[test]
fn bytes_that_are_not_utf8_are_located() {
    let e = parse_matrix_market(
        b"%%MatrixMarket matrix array real general\n1 1\n\xff\n",
        "k.mtx",
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            MatrixFileError::NotText {
                line: 3,
                offset: 45,
                ..
            }
        ),
        "{e}"
    );
}

/// Deterministic mutations (xorshift) of valid files: every result is a
/// matrix or an error, never a panic.
#[test]
fn mutated_files_never_panic() {
    let samples = [
        "%%MatrixMarket matrix coordinate real symmetric\n% c\n3 3 4\n1 1 2\n2 1 -1\n3 3 4.5e0\n3 2 -5E-1\n",
        "%%MatrixMarket matrix array real symmetric\n2 2\n1\n2\n3\n",
        "%%MatrixMarket matrix coordinate integer general\n2 2 2\n2 1 3\n1 2 -4\n",
    ];
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let alphabet = b" \n\r\t%019-+.eE\xc3\xa9\xffxX";
    for _ in 0..20_000 {
        let mut bytes = samples[(next() % 3) as usize].as_bytes().to_vec();
        for _ in 0..1 + next() % 4 {
            let at = (next() as usize) % (bytes.len() + 1);
            let c = alphabet[(next() as usize) % alphabet.len()];
            match next() % 3 {
                0 if at < bytes.len() => bytes[at] = c,
                1 if at < bytes.len() => {
                    bytes.remove(at);
                }
                _ => bytes.insert(at, c),
            }
        }
        if let Ok(m) = parse_matrix_market(&bytes, "k.mtx") {
            assert!(m.to_dense().is_some());
        }
    }
}
