//! Moved from `crates/beatlab-plot/src/palette.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab_plot::__internals::palette::*;

#[test]
fn viridis_end_points() {
    // matplotlib: viridis(0) = #440154, viridis(1) = #fde725.
    let close = |a: [u8; 3], b: [u8; 3]| a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= 4);
    assert!(
        close(viridis(0.0), [0x44, 0x01, 0x54]),
        "{:?}",
        viridis(0.0)
    );
    assert!(
        close(viridis(1.0), [0xfd, 0xe7, 0x25]),
        "{:?}",
        viridis(1.0)
    );
    assert!(
        close(viridis(0.5), [0x21, 0x91, 0x8c]),
        "{:?}",
        viridis(0.5)
    );
}
