//! Unit tests of the colour bar: tick values (monotone, inside the colour
//! range, decades on a log colour scale, never closer than 2.4 label
//! heights), the "∞" and "n/a" swatches and their stacking, the label with
//! its multiplier, and the reserved width.
//!
//! Moved from `crates/beatlab-plot/src/colorbar/tests.rs` (issue 27: the library compiles once).

use super::testkit::{assert_disjoint, with_canvas};
use beatlab_plot::__internals::axes::Mapping;
use beatlab_plot::__internals::canvas::Rect;
use beatlab_plot::__internals::colorbar::*;
use beatlab_plot::__internals::map_check;
use beatlab_plot::__internals::panel::MapPanel;
use beatlab_plot::__internals::series::Scale;
use beatlab_plot::__internals::ticks::Ticks;

fn map(values: Vec<f64>) -> MapPanel {
    MapPanel::new("m", "x", "y", vec![1.0, 2.0], vec![1.0, 2.0], values)
}

fn mapping(scale: Scale, lo: f64, hi: f64, height: f64) -> Mapping {
    Mapping {
        scale,
        lo,
        hi,
        p0: height,
        p1: 0.0,
    }
}

fn assert_ticks_inside(m: &Mapping, t: &Ticks, fs: f64) {
    assert!(t.major.len() >= 2, "{t:?}");
    for w in t.major.windows(2) {
        assert!(w[0].pos < w[1].pos, "not increasing: {t:?}");
        assert!((m.at(w[1].pos) - m.at(w[0].pos)).abs() >= 2.4 * fs);
    }
    for p in t.major.iter().map(|t| t.pos).chain(t.minor.iter().copied()) {
        assert!(
            p >= m.lo - 1e-9 && p <= m.hi + 1e-9,
            "{p} outside {}..{}",
            m.lo,
            m.hi
        );
    }
}

#[test]
fn log_colour_scale_ticks_at_decades() {
    // 0.1 … 100 over 300 px: four decades 100 px apart, minor ticks at
    // 2 … 9 × 10ᵏ in the three decades between.
    let m = mapping(Scale::Log10, -1.0, 2.0, 300.0);
    let t = bar_ticks(&m, 12.6);
    let labels: Vec<&str> = t.major.iter().map(|t| t.label.as_str()).collect();
    assert_eq!(labels, ["10⁻¹", "10⁰", "10¹", "10²"]);
    assert_eq!(t.minor.len(), 24);
    assert!((t.minor[0] - 2f64.log10() + 1.0).abs() < 1e-12);
    assert_ticks_inside(&m, &t, 12.6);
    // The same range over 60 px: decades are 20 px apart (< 2.4 · 12.6 =
    // 30.24 px); every other decade (40 px) fits.
    let m = mapping(Scale::Log10, -1.0, 2.0, 60.0);
    let t = bar_ticks(&m, 12.6);
    let labels: Vec<&str> = t.major.iter().map(|t| t.label.as_str()).collect();
    assert_eq!(labels, ["10⁰", "10²"]);
    assert_ticks_inside(&m, &t, 12.6);
}

#[test]
fn linear_colour_scale_ticks_stay_in_range() {
    for (lo, hi, h) in [
        (2.7, 3.3, 200.0),
        (0.0, 5e4, 300.0),
        (-1e-3, 1e-3, 120.0),
        (0.1, 17.3, 500.0),
    ] {
        let m = mapping(Scale::Linear, lo, hi, h);
        let t = bar_ticks(&m, 12.6);
        assert_ticks_inside(&m, &t, 12.6);
    }
    let t = bar_ticks(&mapping(Scale::Linear, 0.0, 5e4, 300.0), 12.6);
    assert_eq!(t.multiplier.as_deref(), Some("×10³"));
    let labels: Vec<&str> = t.major.iter().map(|t| t.label.as_str()).collect();
    assert_eq!(labels, ["0", "10", "20", "30", "40", "50"]);
}

#[test]
fn special_cells_get_swatches_above_the_bar() {
    let inf = f64::INFINITY;
    let cases = [
        (vec![1.0, 2.0, 3.0, 4.0], vec![]),
        (vec![1.0, inf, 3.0, 4.0], vec!["∞"]),
        (vec![1.0, f64::NAN, 3.0, 4.0], vec!["n/a"]),
        (vec![1.0, inf, f64::NAN, -inf], vec!["∞", "n/a"]),
    ];
    let plot = Rect {
        x0: 50.0,
        y0: 20.0,
        x1: 450.0,
        y1: 320.0,
    };
    let g = Geometry {
        gap: 14.0,
        bar_w: 15.4,
        tick: 4.0,
    };
    for (values, want) in cases {
        let p = map(values);
        let k = map_check::check(0, &p).unwrap();
        assert_eq!(swatches(&k), want);
        let (sw, bar) = stack(&plot, &g, &k);
        let names: Vec<&str> = sw.iter().map(|s| s.0).collect();
        assert_eq!(names, want);
        // Swatches 15.4 px square, 9.24 px apart, from the plot's top; the
        // bar fills the rest down to the plot's bottom.
        for (i, (_, r)) in sw.iter().enumerate() {
            assert!((r.y0 - (20.0 + i as f64 * 1.6 * 15.4)).abs() < 1e-9);
            assert_eq!((r.x0, r.x1), (464.0, 479.4));
            assert!((r.h() - 15.4).abs() < 1e-12);
        }
        assert!((bar.y0 - (20.0 + want.len() as f64 * 1.6 * 15.4)).abs() < 1e-9);
        assert_eq!((bar.x0, bar.x1, bar.y1), (464.0, 479.4, 320.0));
        let mut all: Vec<Rect> = sw.iter().map(|s| s.1).collect();
        all.push(bar);
        assert_disjoint(&all);
    }
    // Log colour scale: non-positive values are missing too.
    let p = map(vec![1.0, 0.0, 10.0, 100.0]).log_color();
    let k = map_check::check(0, &p).unwrap();
    assert_eq!(swatches(&k), ["n/a"]);
    assert_eq!((k.cmap.lo, k.cmap.hi), (0.0, 2.0));
}

#[test]
fn label_carries_the_multiplier() {
    let p = map(vec![0.0, 1e4, 2e4, 5e4]).colorbar_label("E (J)");
    let k = map_check::check(0, &p).unwrap();
    let t = bar_ticks(&mapping(Scale::Linear, k.cmap.lo, k.cmap.hi, 300.0), 12.6);
    assert_eq!(label_text(&k, &t), "E (J)  [×10³]");
    let bare = map(vec![0.0, 1e4, 2e4, 5e4]);
    let k = map_check::check(0, &bare).unwrap();
    assert_eq!(label_text(&k, &t), "×10³");
    assert_eq!(label_text(&k, &Ticks::default()), "");
}

#[test]
fn reserved_width_fits_ticks_and_label() {
    with_canvas(14.0, |c| {
        let p = map(vec![0.1, 1.0, 10.0, f64::INFINITY])
            .log_color()
            .colorbar_label("T_b (s)");
        let k = map_check::check(0, &p).unwrap();
        let t = bar_ticks(
            &mapping(Scale::Log10, k.cmap.lo, k.cmap.hi, 0.72 * 400.0),
            12.6,
        );
        let widest = t
            .major
            .iter()
            .map(|t| c.text_width(&t.label, 12.6, false).unwrap())
            .fold(c.text_width("n/a", 12.6, false).unwrap(), f64::max);
        // gap F + bar 1.1 F + tick 4 + 3 + labels + 6 + label 1.5 F.
        let want = 14.0 + 15.4 + 4.0 + 3.0 + widest + 6.0 + 21.0;
        assert!((width(c, &k, 400.0).unwrap() - want).abs() < 1e-9);
        // Without a label: 1.5 F less.
        let unlabelled = map(vec![0.1, 1.0, 10.0, f64::INFINITY]).log_color();
        let k = map_check::check(0, &unlabelled).unwrap();
        assert!((width(c, &k, 400.0).unwrap() - (want - 21.0)).abs() < 1e-9);
    });
}
