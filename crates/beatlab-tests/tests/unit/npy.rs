//! Moved from `crates/beatlab/src/npy/mod.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::npy::*;

#[test]
fn round_trip() {
    let mut w = NpyWriter::new(Vec::new(), &[2, 3]).unwrap();
    w.write(&[1.0, 2.0]).unwrap();
    w.write(&[3.0, f64::INFINITY, -0.5, 6.0]).unwrap();
    let bytes = w.finish().unwrap();
    let h = parse_header(&bytes).unwrap();
    assert_eq!(h.shape, vec![2, 3]);
    // numpy pads this header to 128 bytes as well.
    assert_eq!(h.data_offset, 128);
    assert_eq!(bytes.len(), 128 + 6 * 8);
    let text = std::str::from_utf8(&bytes[10..128]).unwrap();
    assert!(text.starts_with("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }"));
    let v: Vec<f64> = bytes[128..]
        .chunks(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    assert_eq!(v, vec![1.0, 2.0, 3.0, f64::INFINITY, -0.5, 6.0]);
}

#[test]
fn counts_are_checked() {
    let mut w = NpyWriter::new(Vec::new(), &[2, 2]).unwrap();
    w.write(&[1.0; 3]).unwrap();
    assert!(w.finish().is_err());
    let mut w = NpyWriter::new(Vec::new(), &[1, 2]).unwrap();
    assert!(w.write(&[1.0; 3]).is_err());
    assert_eq!(parse_header(&header(&[7])).unwrap().shape, vec![7]);
    // Byte for byte what numpy.save writes for a (2, 3) float64 array.
    let mut expected = b"\x93NUMPY\x01\x00v\x00".to_vec();
    expected.extend_from_slice(b"{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }");
    expected.extend_from_slice(&[b' '; 58]);
    expected.push(b'\n');
    assert_eq!(header(&[2, 3]), expected);
    assert!(parse_header(b"not an npy file").is_none());
}
