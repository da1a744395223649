//! Moved from `crates/beatlab/src/model/matrix_file/npy.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Unit tests of the .npy reader's details.

use beatlab::__internals::model::matrix_file::npy::*;
use beatlab::model::matrix_file::MatrixData;
use beatlab::npy::MAGIC;

/// A `.npy` file of `version` with the dict `dict` and `data`.
fn npy(version: u8, dict: &str, data: &[u8]) -> Vec<u8> {
    let mut b = MAGIC.to_vec();
    b.extend_from_slice(&[version, 0]);
    let h = format!("{dict}   \n");
    if version == 1 {
        b.extend_from_slice(&(h.len() as u16).to_le_bytes());
    } else {
        b.extend_from_slice(&(h.len() as u32).to_le_bytes());
    }
    b.extend_from_slice(h.as_bytes());
    b.extend_from_slice(data);
    b
}

fn f8(values: &[f64]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

fn message(bytes: &[u8]) -> String {
    parse_npy(bytes, "k.npy").unwrap_err().to_string()
}

const C: &str = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 2), }";

#[test]
fn reads_c_and_fortran_order_in_every_version() {
    let want = MatrixData::Dense {
        n: 2,
        values: vec![1.0, 2.0, 3.0, 4.0],
    };
    for v in [1, 2, 3] {
        assert_eq!(
            parse_npy(&npy(v, C, &f8(&[1.0, 2.0, 3.0, 4.0])), "k").unwrap(),
            want
        );
        let f = "{\"shape\": (2,2), \"fortran_order\": True, \"descr\": \"<f8\"}";
        assert_eq!(
            parse_npy(&npy(v, f, &f8(&[1.0, 3.0, 2.0, 4.0])), "k").unwrap(),
            want
        );
    }
}

#[test]
fn converts_f4_i8_and_i4() {
    let d = |t: &str| format!("{{'descr': '{t}', 'fortran_order': False, 'shape': (1L, 1L), }}");
    let one = |t: &str, data: Vec<u8>| parse_npy(&npy(1, &d(t), &data), "k").unwrap();
    let want = |v: f64| MatrixData::Dense {
        n: 1,
        values: vec![v],
    };
    assert_eq!(
        one("<f4", 0.1f32.to_le_bytes().to_vec()),
        want(0.1f32 as f64)
    );
    assert_eq!(one("<i8", (-7i64).to_le_bytes().to_vec()), want(-7.0));
    assert_eq!(
        one("<i4", 123_456i32.to_le_bytes().to_vec()),
        want(123_456.0)
    );
}

#[test]
fn reads_what_the_study_writer_writes() {
    let mut w = beatlab::npy::NpyWriter::new(Vec::new(), &[3, 3]).unwrap();
    let values: Vec<f64> = (0..9).map(|k| k as f64 / 7.0).collect();
    w.write(&values).unwrap();
    let m = parse_npy(&w.finish().unwrap(), "k").unwrap();
    assert_eq!(m, MatrixData::Dense { n: 3, values });
}

#[test]
fn dtype_errors_say_why_and_what_is_allowed() {
    for (descr, reason) in [
        ("'>f8'", "big-endian"),
        ("'|O'", "object arrays"),
        ("'<c16'", "not one of the numeric dtypes"),
        ("[('a', '<f8')]", "structured dtype"),
        ("float64", "not a quoted dtype string"),
    ] {
        let d = format!("{{'descr': {descr}, 'fortran_order': False, 'shape': (1, 1), }}");
        let e = message(&npy(1, &d, &[0; 8]));
        assert!(
            e.contains(reason) && e.contains("allowed: '<f8', '<f4', '<i8', '<i4'"),
            "{e}"
        );
        assert!(e.starts_with("k.npy, byte 20: "), "{e}");
    }
}

#[test]
fn shape_and_length_errors() {
    for (shape, reason) in [
        ("(4,)", "1 dimensions"),
        ("(2, 2, 2)", "3 dimensions"),
        ("(2, 3)", "2 × 3"),
        ("(0, 0)", "n = 0"),
        ("(1000000000000, 1000000000000)", "n = 1000000000000"),
        ("(a, 2)", "`a` is not a non-negative integer"),
        ("[2, 2]", "tuple"),
    ] {
        let d = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': {shape}, }}");
        let e = message(&npy(1, &d, &[]));
        assert!(e.contains(reason) && e.contains("byte 60"), "{shape}: {e}");
    }
    let e = message(&npy(1, C, &f8(&[1.0, 2.0, 3.0])));
    assert!(
        e.contains("byte 73") && e.contains("24 bytes") && e.contains("need 32"),
        "{e}"
    );
    let e = message(&npy(1, C, &f8(&[1.0, 2.0, f64::NAN, 4.0])));
    assert!(
        e.contains("byte 89") && e.contains("row 2, column 1 is NaN"),
        "{e}"
    );
}

#[test]
fn header_errors_give_the_offset() {
    for (bytes, reason) in [
        (b"".to_vec(), "byte 0: bad .npy header: not a .npy file"),
        (
            b"\x93NUMPY".to_vec(),
            "byte 6: bad .npy header: the file ends before the version",
        ),
        (
            b"\x93NUMPY\x04\x00".to_vec(),
            "version 4.0; allowed: 1.0, 2.0, 3.0",
        ),
        (
            b"\x93NUMPY\x01\x00\x10".to_vec(),
            "byte 8: bad .npy header: the file ends in",
        ),
        (
            b"\x93NUMPY\x01\x00\x10\x00{}".to_vec(),
            "byte 10: bad .npy header: the header of 16 bytes runs past",
        ),
    ] {
        let e = message(&bytes);
        assert!(e.contains(reason), "{e}");
    }
    for (dict, reason) in [
        ("[]", "must be a dict"),
        (
            "{'descr': '<f8', 'fortran_order': False}",
            "the key `shape` is missing",
        ),
        (
            "{'descr': '<f8', 'fortran_order': 0, 'shape': (1, 1)}",
            "fortran_order is `0`",
        ),
        (
            "{'descr': '<f8', 'extra': 1, 'fortran_order': False, 'shape': (1, 1)}",
            "unknown key `extra`",
        ),
        ("{'descr' '<f8'}", "expected `:`"),
        ("{'descr': '<f8' 'shape': (1, 1)}", "expected `,` or `}`"),
        (
            "{'descr': '<f8', 'shape': (1, 1",
            "unterminated value of `shape`",
        ),
        ("{descr: 1}", "expected a quoted key"),
    ] {
        let e = message(&npy(1, dict, &[0; 8]));
        assert!(e.contains(reason), "{dict}: {e}");
    }
}

/// Deterministic mutations (xorshift) of a valid file: every result is a
/// matrix or an error, never a panic.
#[test]
fn mutated_files_never_panic() {
    let valid = npy(1, C, &f8(&[1.0, 2.0, 3.0, 4.0]));
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let alphabet = b" '\"(),:{}[]<>|0129fiOTF\n\x00\xff";
    for _ in 0..20_000 {
        let mut bytes = valid.clone();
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
        if let Ok(m) = parse_npy(&bytes, "k.npy") {
            assert!(m.to_dense().is_some());
        }
    }
}
