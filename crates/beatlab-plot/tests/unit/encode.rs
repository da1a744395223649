//! Moved from `crates/beatlab-plot/src/encode.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab_plot::__internals::encode::*;

#[test]
fn downsample_averages_blocks() {
    // 4×2 source, factor 2 → 2×1.
    let mut src = vec![0u8; 4 * 2 * 3];
    for px in [0usize, 1, 4, 5] {
        src[3 * px] = 200;
    }
    let out = downsample(&src, 2, 1, 2);
    assert_eq!(out, vec![200, 0, 0, 0, 0, 0]);
}

#[test]
fn placeholders_become_images() {
    let mut svg = format!(
        "<svg width=\"10\"><text x=\"1\" y=\"2\">{}</text></svg>",
        placeholder(0)
    );
    let r = PendingRaster {
        x: 1,
        y: 2,
        w: 1,
        h: 1,
        rgb: vec![1, 2, 3],
    };
    embed_rasters(&mut svg, &[r]).unwrap();
    assert!(svg.contains("<image x=\"1\" y=\"2\" width=\"1\" height=\"1\""));
    assert!(!svg.contains("<text"));
    assert!(svg.contains("xmlns:xlink"));
}
