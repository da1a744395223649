//! Unit tests of the axes: data ↔ pixel mapping (linear, log, inverted y),
//! equal aspect, y tick spacing, x tick-label collision and the frame
//! layout.
//!
//! Moved from `crates/beatlab-plot/src/axes/tests.rs` (issue 27: the library compiles once).

use super::testkit::{assert_disjoint, with_canvas};
use beatlab_plot::__internals::axes::*;
use beatlab_plot::__internals::canvas::{Canvas, Rect};
use beatlab_plot::__internals::series::Scale;
use beatlab_plot::__internals::ticks::{self, Ticks};
use plotters::prelude::DrawingBackend;

fn mapping(scale: Scale, lo: f64, hi: f64, p0: f64, p1: f64) -> Mapping {
    Mapping {
        scale,
        lo,
        hi,
        p0,
        p1,
    }
}

fn labels(t: &Ticks) -> Vec<&str> {
    t.major.iter().map(|t| t.label.as_str()).collect()
}

#[test]
fn mapping_round_trips() {
    for m in [
        mapping(Scale::Linear, -3.7, 12.1, 50.5, 733.25),
        mapping(Scale::Linear, 0.0, 1e-9, 700.0, 40.0),
        mapping(Scale::Linear, -2e12, 5e12, 0.0, 1e4),
    ] {
        assert_eq!(m.at(m.lo), m.p0);
        assert!((m.at(m.hi) - m.p1).abs() <= 1e-12 * m.p1.abs().max(m.p0.abs()));
        assert!((m.at(0.5 * (m.lo + m.hi)) - 0.5 * (m.p0 + m.p1)).abs() < 1e-9);
        for i in 0..=20 {
            let t = m.lo + (m.hi - m.lo) * f64::from(i) / 20.0;
            let back = m.inverse(m.at(t));
            assert!((back - t).abs() <= 1e-12 * (m.hi - m.lo), "{t} → {back}");
            let p = m.p0 + (m.p1 - m.p0) * f64::from(i) / 20.0;
            assert!((m.at(m.inverse(p)) - p).abs() <= 1e-12 * 1e4, "{p}");
        }
    }
    // y grows upwards: pixel 400 at the bottom is lo.
    let y = mapping(Scale::Linear, 0.0, 2.0, 400.0, 0.0);
    assert_eq!(y.at(0.5), 300.0);
    assert_eq!(y.inverse(100.0), 1.5);
}

#[test]
fn log_mapping_works_in_decades() {
    let m = mapping(Scale::Log10, 0.0, 4.0, 100.0, 500.0);
    assert_eq!(m.data(1.0), Some(100.0));
    assert_eq!(m.data(1e4), Some(500.0));
    assert!((m.data(1000.0).unwrap() - 400.0).abs() < 1e-12);
    assert!((m.data(1e-2).unwrap() + 100.0).abs() < 1e-12);
    assert_eq!(m.data(0.0), None);
    assert_eq!(m.data(-5.0), None);
    assert!((10f64.powf(m.inverse(250.0)) - 10f64.powf(1.5)).abs() < 1e-12);
    for v in [1.0, 3.7, 42.0, 999.0, 1e4] {
        let back = 10f64.powf(m.inverse(m.data(v).unwrap()));
        assert!((back - v).abs() <= 1e-12 * v, "{v} → {back}");
    }
    // A linear mapping shows non-positive values.
    let lin = mapping(Scale::Linear, -1.0, 1.0, 0.0, 200.0);
    assert_eq!(lin.data(-0.5), Some(50.0));
}

#[test]
fn equalise_widens_the_narrower_range() {
    // x: 0.1 unit/px, y: 0.01 unit/px → y widens to 10 units about 0.5.
    let (x, y) = equalise((0.0, 10.0), (0.0, 1.0), 100.0, 100.0);
    assert_eq!(x, (0.0, 10.0));
    assert_eq!(y, (-4.5, 5.5));
    // x: 0.01 unit/px over 200 px, y: 0.05 unit/px → x widens to 10 units.
    let (x, y) = equalise((1.0, 3.0), (0.0, 5.0), 200.0, 100.0);
    assert_eq!(x, (-3.0, 7.0));
    assert_eq!(y, (0.0, 5.0));
}

#[test]
fn y_ticks_keep_two_and_a_half_label_heights_apart() {
    // 400 px: gap ≥ max(2.6·14, 400/9) = 44.4 px; step 0.1 (40 px) is too
    // dense, 0.2 (80 px) fits.
    let t = choose_y(&mapping(Scale::Linear, 0.0, 1.0, 400.0, 0.0), 14.0);
    assert_eq!(labels(&t), ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
    // 100 px: gap ≥ 36.4 px; steps 0.1, 0.2, 0.25 are too dense.
    let t = choose_y(&mapping(Scale::Linear, 0.0, 1.0, 100.0, 0.0), 14.0);
    assert_eq!(labels(&t), ["0.0", "0.5", "1.0"]);
    // Sixteen decades in 200 px (12.5 px each): gap ≥ 36.4 px, so every
    // third decade (37.5 px apart).
    let m = mapping(Scale::Log10, -16.0, 0.0, 200.0, 0.0);
    let t = choose_y(&m, 14.0);
    assert_eq!(
        labels(&t),
        ["10⁻¹⁵", "10⁻¹²", "10⁻⁹", "10⁻⁶", "10⁻³", "10⁰"]
    );
    for w in t.major.windows(2) {
        assert!((m.at(w[1].pos) - m.at(w[0].pos)).abs() >= 2.6 * 14.0);
    }
}

/// Boxes of the x tick labels as drawn: centred on the tick, `fs` high.
fn x_boxes<DB: DrawingBackend>(c: &Canvas<'_, DB>, m: &Mapping, t: &Ticks, fs: f64) -> Vec<Rect> {
    t.major
        .iter()
        .map(|tick| {
            let w = c.text_width(&tick.label, fs, false).unwrap();
            let x = m.at(tick.pos);
            Rect {
                x0: x - 0.5 * w,
                y0: 0.0,
                x1: x + 0.5 * w,
                y1: fs,
            }
        })
        .collect()
}

#[test]
fn x_tick_labels_never_collide() {
    with_canvas(14.0, |c| {
        let fs = c.fs(0.9);
        for m in [
            mapping(Scale::Linear, 0.0, 1.0, 0.0, 300.0),
            mapping(Scale::Linear, -5e7, 5e7, 60.0, 260.0),
            mapping(Scale::Linear, 0.0, 3e12, 0.0, 120.0),
            mapping(Scale::Linear, -123.4, 567.8, 10.0, 90.0),
            mapping(Scale::Log10, -16.0, 0.0, 0.0, 150.0),
            mapping(Scale::Log10, 0.2f64.log10(), 30f64.log10(), 0.0, 500.0),
        ] {
            let t = choose_x(c, &m, fs).unwrap();
            assert!(!t.major.is_empty());
            // Drawn labels are at least 1.2 F apart, so their boxes
            // widened by 0.6 F on each side are disjoint.
            let mut boxes = x_boxes(c, &m, &t, fs);
            for b in &mut boxes {
                b.x0 -= 0.6 * fs - 1e-9;
                b.x1 += 0.6 * fs - 1e-9;
            }
            let all = ticks::candidates(m.scale, m.lo, m.hi);
            let i = all.iter().position(|a| *a == t).unwrap();
            if i + 1 < all.len() {
                assert_disjoint(&boxes);
            }
            // Every denser candidate would have collided (or been closer
            // than 1/11 of the axis).
            for denser in &all[..i] {
                let boxes = x_boxes(c, &m, denser, fs);
                let collide = boxes.windows(2).any(|b| b[1].x0 - b[0].x1 < 1.2 * fs);
                let crowded = denser
                    .major
                    .windows(2)
                    .any(|w| (m.at(w[1].pos) - m.at(w[0].pos)).abs() < (m.p1 - m.p0) / 11.0);
                assert!(collide || crowded, "{:?} would have fitted", labels(denser));
            }
        }
        // 300 px for [0, 1]: "0.0" is about 17 px wide at 12.6 px, so the
        // labels need ≥ 32 px; step 0.1 (30 px) is too dense.
        let t = choose_x(c, &mapping(Scale::Linear, 0.0, 1.0, 0.0, 300.0), fs).unwrap();
        assert_eq!(labels(&t), ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
    });
}

#[test]
fn layout_places_the_plot_inside_the_panel() {
    with_canvas(14.0, |c| {
        let panel = Rect {
            x0: 0.0,
            y0: 0.0,
            x1: 560.0,
            y1: 400.0,
        };
        let x = AxisSpec {
            label: "t (s)",
            scale: Scale::Linear,
            lo: 0.0,
            hi: 10.0,
        };
        let y = AxisSpec {
            label: "x (m)",
            scale: Scale::Linear,
            lo: -1.0,
            hi: 1.0,
        };
        let f = layout(c, panel, true, &x, &y, 0.0, false).unwrap();
        // Top: pad 10 + 0.75 F + title 1.45 · 1.15 F; bottom: pad 10, tick
        // 4 + 3, tick labels 1.25 · 0.9 F, axis label 1.45 F.
        assert!((f.plot.y0 - (10.0 + 10.5 + 1.45 * 1.15 * 14.0)).abs() < 1e-9);
        assert!((f.plot.y1 - (400.0 - 17.0 - 1.25 * 12.6 - 1.45 * 14.0)).abs() < 1e-9);
        let widest =
            f.yt.major
                .iter()
                .map(|t| c.text_width(&t.label, 12.6, false).unwrap())
                .fold(0.0, f64::max);
        assert!((f.plot.x0 - (17.0 + 21.0 + widest)).abs() < 1e-9);
        assert!(f.plot.x1 <= 550.0 && f.plot.x1 >= 510.0);
        assert_eq!(
            (f.x.p0, f.x.p1, f.y.p0, f.y.p1),
            (f.plot.x0, f.plot.x1, f.plot.y1, f.plot.y0)
        );
        assert_eq!((f.x.lo, f.x.hi, f.y.lo, f.y.hi), (0.0, 10.0, -1.0, 1.0));
        // A reserve on the right (colour bar) narrows the plot by as much.
        let g = layout(c, panel, true, &x, &y, 80.0, false).unwrap();
        assert!((g.plot.x1 - (550.0 - 80.0)).abs() < 1e-9);

        // Equal aspect: one unit is as long on both axes.
        let y = AxisSpec {
            lo: 0.0,
            hi: 1.0,
            ..y
        };
        let e = layout(c, panel, false, &x, &y, 0.0, true).unwrap();
        let (ux, uy) = (
            (e.x.hi - e.x.lo) / e.plot.w(),
            (e.y.hi - e.y.lo) / e.plot.h(),
        );
        assert!((ux / uy - 1.0).abs() < 1e-9, "{ux} vs {uy}");
        assert_eq!((e.x.lo, e.x.hi), (0.0, 10.0));
        assert!(e.y.lo < 0.0 && e.y.hi > 1.0);
    });
}
