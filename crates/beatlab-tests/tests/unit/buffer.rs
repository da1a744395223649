//! `buffer::zeroed`: the advice for huge pages never changes a buffer's
//! contents or length, below and above the size advised.

use beatlab::__internals::buffer::{zeroed, HUGE_MIN_BYTES};

#[test]
fn zeroed_buffers_are_zero_and_keep_what_is_written() {
    let advised = HUGE_MIN_BYTES / 8 * 3 + 5; // 12 MB + 40 B: advised, not page-aligned
    for len in [0, 1, 1000, HUGE_MIN_BYTES / 8 - 1, advised] {
        let mut v = zeroed(len);
        assert_eq!(v.len(), len);
        assert!(v.iter().all(|x| x.to_bits() == 0), "len {len}");
        for (i, x) in v.iter_mut().enumerate() {
            *x = i as f64;
        }
        assert!(
            v.iter().enumerate().all(|(i, x)| *x == i as f64),
            "len {len}"
        );
    }
}
