//! Moved from `crates/beatlab-cli/src/figures/mod.rs` (its `tests` module; issue 27: the CLI compiles once).

use beatlab_cli::__internals::figures::number;

#[test]
fn figure_numbers_never_show_a_code_exponent() {
    // The veering point of the paper's c3 sweep, and plain values.
    assert_eq!(beatlab_cli::__internals::format::g(15_849.0, 3), "1.58e4");
    assert_eq!(number(15_849.0, 3), "1.58×10⁴");
    assert_eq!(number(374.2, 3), "374");
    assert_eq!(number(3000.0, 6), "3000");
    assert_eq!(number(2.9664, 4), "2.966");
    assert_eq!(number(1.5, 4), "1.5");
}
