//! Moved from `crates/beatlab/src/npy/read.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::npy::read::*;

/// The header numpy 1.x/2.x `numpy.save` writes for `np.zeros((2, 3))`
/// (format 1.0: `{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }`
/// padded with spaces to a 64-byte multiple and ended by `\n`).
fn numpy_header() -> Vec<u8> {
    let mut b = b"\x93NUMPY\x01\x00v\x00".to_vec();
    b.extend_from_slice(b"{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }");
    b.extend_from_slice(&[b' '; 58]);
    b.push(b'\n');
    b
}

#[test]
fn reads_the_fields_of_a_numpy_header_with_their_offsets() {
    let bytes = numpy_header();
    let h = read_header(&bytes).unwrap();
    assert_eq!(h.version, (1, 0));
    assert_eq!(h.data_offset, 128);
    assert_eq!(
        h.descr,
        Field {
            text: "'<f8'",
            offset: 10 + 10
        }
    );
    assert_eq!(h.fortran_order.text, "False");
    assert_eq!(h.shape.text, "(2, 3)");
    assert_eq!(&bytes[h.shape.offset..h.shape.offset + 6], b"(2, 3)");
}

#[test]
fn version_2_has_a_u32_length_and_keys_in_any_order() {
    let dict = "{\"shape\": (4,), \"fortran_order\": True, \"descr\": \"<i4\"}\n";
    let mut b = b"\x93NUMPY\x02\x00".to_vec();
    b.extend_from_slice(&(dict.len() as u32).to_le_bytes());
    b.extend_from_slice(dict.as_bytes());
    let h = read_header(&b).unwrap();
    assert_eq!((h.version, h.data_offset), ((2, 0), 12 + dict.len()));
    assert_eq!(
        (h.descr.text, h.fortran_order.text, h.shape.text),
        ("\"<i4\"", "True", "(4,)")
    );
}

#[test]
fn refusals_name_the_offset() {
    let e = read_header(b"not an npy file").unwrap_err();
    assert_eq!(e.offset, 0);
    let mut b = numpy_header();
    b[6] = 4;
    let e = read_header(&b).unwrap_err();
    assert_eq!(
        (e.offset, e.reason.as_str()),
        (6, "version 4.0; allowed: 1.0, 2.0, 3.0")
    );
    let b = numpy_header();
    let e = read_header(&b[..50]).unwrap_err();
    assert_eq!(e.offset, 10);
    let mut b = numpy_header();
    b[12] = b'x'; // 'descr' → 'xescr'
    let e = read_header(&b).unwrap_err();
    assert_eq!(e.offset, 11);
    assert!(e.reason.starts_with("unknown key `xescr`"), "{}", e.reason);
    assert!(check_magic(b"\x93NUMP").is_err());
    assert!(check_magic(b"\x93NUMPY\x01").is_ok());
}
