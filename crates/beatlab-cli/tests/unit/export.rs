//! Moved from `crates/beatlab-cli/src/export.rs` (its `tests` module; issue 27: the CLI compiles once).

use beatlab_cli::__internals::export::push_short;

#[test]
fn short_pushes_append_exactly_the_bytes() {
    let text: Vec<u8> = (0..40u8).map(|i| b'a' + i % 26).collect();
    for n in 0..=40 {
        let mut out = b"x,".to_vec();
        push_short(&mut out, &text[..n]);
        assert_eq!(&out[..2], b"x,");
        assert_eq!(&out[2..], &text[..n], "length {n}");
    }
}
