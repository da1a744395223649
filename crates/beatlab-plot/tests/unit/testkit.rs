//! Test support: a canvas on an SVG backend at 1 device pixel per logical
//! pixel, so that layout code which measures text (tick labels, legends,
//! colour bars) can be unit-tested with the bundled fonts; and a check that
//! label boxes do not overlap.

use std::cell::RefCell;

use plotters::prelude::{IntoDrawingArea, SVGBackend};

use beatlab_plot::__internals::canvas::{register_fonts, Canvas, Kind, Rect};

/// Runs `f` on an 800 × 600 SVG canvas with base font size `font`.
pub fn with_canvas<R>(font: f64, f: impl FnOnce(&Canvas<'_, SVGBackend<'_>>) -> R) -> R {
    register_fonts();
    let mut svg = String::new();
    let area = SVGBackend::with_string(&mut svg, (800, 600)).into_drawing_area();
    let canvas = Canvas {
        area: &area,
        kind: Kind::Svg,
        s: 1.0,
        font,
        rasters: RefCell::new(Vec::new()),
    };
    f(&canvas)
}

/// Panics if two of the boxes overlap.
pub fn assert_disjoint(boxes: &[Rect]) {
    for (i, a) in boxes.iter().enumerate() {
        for b in &boxes[i + 1..] {
            assert!(!a.intersects(b), "{a:?} overlaps {b:?}");
        }
    }
}
