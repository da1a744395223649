//! Moved from `crates/beatlab-plot/src/raster.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab_plot::__internals::axes::Mapping;
use beatlab_plot::__internals::palette::{viridis, NAN_FILL};
use beatlab_plot::__internals::raster::*;

#[test]
fn bilinear_and_special_nodes() {
    let tx = [0.0, 1.0, 2.0];
    let ty = [0.0, 1.0];
    let nodes = [
        Node::Value(0.0),
        Node::Value(1.0),
        Node::Inf,
        Node::Value(0.0),
        Node::Value(1.0),
        Node::Missing,
    ];
    let g = Grid {
        tx: &tx,
        ty: &ty,
        nodes: &nodes,
    };
    let cmap = ColorMap {
        lo: 0.0,
        hi: 1.0,
        bands: vec![],
    };
    let xm = Mapping {
        scale: beatlab_plot::Scale::Linear,
        lo: 0.0,
        hi: 2.0,
        p0: 0.0,
        p1: 20.0,
    };
    let ym = Mapping {
        scale: beatlab_plot::Scale::Linear,
        lo: 0.0,
        hi: 1.0,
        p0: 10.0,
        p1: 0.0,
    };
    let img = rasterise(&g, &cmap, &xm, &ym, (0, 0), (20, 10), 8);
    let px = |c: usize, r: usize| {
        [
            img[(r * 20 + c) * 3],
            img[(r * 20 + c) * 3 + 1],
            img[(r * 20 + c) * 3 + 2],
        ]
    };
    assert_eq!(px(0, 5), viridis(0.05));
    assert_eq!(px(9, 5), viridis(0.95));
    let top_right = px(19, 0);
    let bottom_right = px(19, 9);
    assert_eq!(top_right, [NAN_FILL.0, NAN_FILL.1, NAN_FILL.2]);
    assert!(bottom_right == hatch(19, 9, 8));
}

#[test]
fn bands_are_flat() {
    let cmap = ColorMap {
        lo: 0.0,
        hi: 4.0,
        bands: vec![1.0, 2.0, 3.0],
    };
    assert_eq!(cmap.rgb(1.1), cmap.rgb(1.9));
    assert_ne!(cmap.rgb(0.9), cmap.rgb(1.1));
    assert_eq!(cmap.rgb(3.5), viridis(0.875));
}
