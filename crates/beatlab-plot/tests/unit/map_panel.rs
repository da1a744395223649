//! Moved from `crates/beatlab-plot/src/map_panel.rs` (its `tests` module; issue 27: the library compiles once).

use super::testkit::assert_disjoint;
use beatlab_plot::__internals::canvas::Rect;
use beatlab_plot::__internals::map_panel::*;

const PLOT: Rect = Rect {
    x0: 0.0,
    y0: 0.0,
    x1: 400.0,
    y1: 300.0,
};

fn hline(y: f64, x0: f64, x1: f64) -> Vec<(f64, f64)> {
    vec![(x0, y), (0.5 * (x0 + x1), y), (x1, y)]
}

#[test]
fn arc_length_and_points_along_a_polyline() {
    let l = [(0.0, 0.0), (3.0, 4.0), (3.0, 10.0)];
    assert_eq!(arc_length(&l), 11.0);
    assert_eq!(point_at(&l, 2.5), (1.5, 2.0));
    assert_eq!(point_at(&l, 8.0), (3.0, 7.0));
    assert_eq!(point_at(&l, 99.0), (3.0, 10.0));
}

#[test]
fn contour_labels_avoid_each_other_and_the_frame() {
    let (tw, fs) = (20.0, 10.0);
    let mut placed = Vec::new();
    // Two long pieces: one label each, at their middles.
    let level = [hline(100.0, 0.0, 400.0), hline(200.0, 50.0, 350.0)];
    let spots = label_spots(&level, tw, fs, &PLOT, &mut placed);
    assert_eq!(spots, [(200.0, 100.0), (200.0, 200.0)]);
    // A second level 8 px below the first: its middle would overlap the
    // first label (14 px high boxes); 0.3 of its length is free.
    let close = [hline(108.0, 0.0, 400.0)];
    let spots = label_spots(&close, tw, fs, &PLOT, &mut placed);
    assert_eq!(spots.len(), 1);
    assert!((spots[0].0 - 120.0).abs() < 1e-9 && spots[0].1 == 108.0);
    // At most two labels per level; pieces shorter than three label
    // widths get none; a piece along the frame gets none.
    let many = [
        hline(20.0, 0.0, 400.0),
        hline(40.0, 0.0, 400.0),
        hline(60.0, 0.0, 400.0),
    ];
    assert_eq!(label_spots(&many, tw, fs, &PLOT, &mut placed).len(), 2);
    let short = [hline(250.0, 0.0, 59.0)];
    assert!(label_spots(&short, tw, fs, &PLOT, &mut placed).is_empty());
    let edge = [hline(3.0, 0.0, 400.0)];
    assert!(label_spots(&edge, tw, fs, &PLOT, &mut placed).is_empty());
    assert_eq!(placed.len(), 5);
    assert_disjoint(&placed);
    for r in &placed {
        assert!(r.x0 > PLOT.x0 && r.x1 < PLOT.x1 && r.y0 > PLOT.y0 && r.y1 < PLOT.y1);
    }
    // A marked point's box blocks the middle of a piece.
    let mut placed = vec![Rect {
        x0: 190.0,
        y0: 140.0,
        x1: 210.0,
        y1: 160.0,
    }];
    let spots = label_spots(&[hline(150.0, 0.0, 400.0)], tw, fs, &PLOT, &mut placed);
    assert!((spots[0].0 - 120.0).abs() < 1e-9, "{spots:?}");
}
