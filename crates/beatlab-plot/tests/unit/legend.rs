//! Unit tests of the legend: entry sizes, wrapping into columns, entries
//! inside their box, and placement (explicit corners, the corner that hides
//! no data, headroom above the data, outside on the right).
//!
//! Moved from `crates/beatlab-plot/src/legend/tests.rs` (issue 27: the library compiles once).

use super::testkit::{assert_disjoint, with_canvas};
use beatlab_plot::__internals::canvas::{Canvas, Rect};
use beatlab_plot::__internals::legend::*;
use beatlab_plot::__internals::palette::series_color;
use beatlab_plot::__internals::palette::Marker;
use beatlab_plot::__internals::series::{LegendPos, Style};
use plotters::prelude::DrawingBackend;

fn entries(n: usize) -> Vec<Entry> {
    (0..n)
        .map(|i| Entry {
            label: format!("series {i}"),
            color: series_color(i),
            style: Style::Line,
            marker: Marker::Circle,
            width: 1.0,
        })
        .collect()
}

const PLOT: Rect = Rect {
    x0: 0.0,
    y0: 0.0,
    x1: 400.0,
    y1: 300.0,
};

/// Points on a 5 px grid filling `r`.
fn cloud(r: Rect) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut y = r.y0;
    while y <= r.y1 {
        let mut x = r.x0;
        while x <= r.x1 {
            out.push((x, y));
            x += 5.0;
        }
        y += 5.0;
    }
    out
}

fn widest<DB: DrawingBackend>(c: &Canvas<'_, DB>, e: &[Entry]) -> f64 {
    e.iter()
        .map(|e| c.text_width(&e.label, 11.9, false).unwrap())
        .fold(0.0, f64::max)
}

#[test]
fn entry_sizes_are_font_relative() {
    with_canvas(14.0, |c| {
        // F = 14: label 0.85 F = 11.9 px, rows 1.45 · 11.9 = 17.255 px,
        // padding 0.55 · 11.9 = 6.545 px, sample 26 px.
        let e = entries(3);
        let l = measure(c, &e, 1000.0).unwrap();
        assert_eq!(l.rows, 3);
        assert!((l.row_h - 17.255).abs() < 1e-12);
        assert!((l.h - (3.0 * 17.255 + 2.0 * 6.545 - 0.3 * 11.9)).abs() < 1e-9);
        assert!((l.h - 61.285).abs() < 1e-9);
        let w = widest(c, &e);
        assert!(w > 30.0 && w < 60.0, "{w}");
        assert!((l.w - (26.0 + 0.5 * 11.9 + w + 2.0 * 6.545)).abs() < 1e-9);
    });
}

#[test]
fn many_entries_wrap_into_columns() {
    with_canvas(14.0, |c| {
        // 90 px hold floor((90 − 13.09) / 17.255) = 4 rows: 10 entries
        // take 3 columns of 4, 4 and 2.
        let e = entries(10);
        let l = measure(c, &e, 90.0).unwrap();
        assert_eq!(l.rows, 4);
        assert!(l.h <= 90.0);
        let col_w = 26.0 + 0.5 * 11.9 + widest(c, &e) + 11.9;
        assert!((l.col_w - col_w).abs() < 1e-9);
        assert!((l.w - (3.0 * col_w - 11.9 + 2.0 * 6.545)).abs() < 1e-9);
        // Too little height for one row still gives one row per column.
        assert_eq!(measure(c, &e, 5.0).unwrap().rows, 1);
        // Entries: column-major, each sample and label inside the box, the
        // labels' boxes disjoint.
        let rect = place(LegendPos::UpperRight, &PLOT, l.w, l.h, 6.0);
        let mut boxes = Vec::new();
        for (i, e) in e.iter().enumerate() {
            let (x, cy) = l.entry_at(&rect, i, 11.9);
            assert!((x - (rect.x0 + 6.545 + (i / 4) as f64 * col_w)).abs() < 1e-9);
            assert!(
                (cy - (rect.y0 + 6.545 + ((i % 4) as f64 + 0.5) * 17.255 - 1.785)).abs() < 1e-9
            );
            let tw = c.text_width(&e.label, 11.9, false).unwrap();
            let b = Rect {
                x0: x,
                y0: cy - 0.5 * 11.9,
                x1: x + 26.0 + 0.5 * 11.9 + tw,
                y1: cy + 0.5 * 11.9,
            };
            assert!(
                rect.contains((b.x0, b.y0)) && rect.contains((b.x1, b.y1)),
                "{b:?} outside {rect:?}"
            );
            boxes.push(b);
        }
        assert_disjoint(&boxes);
    });
}

#[test]
fn corners_are_inset_from_the_plot() {
    let r = place(LegendPos::UpperLeft, &PLOT, 100.0, 50.0, 6.0);
    assert_eq!(
        r,
        Rect {
            x0: 6.0,
            y0: 6.0,
            x1: 106.0,
            y1: 56.0
        }
    );
    let r = place(LegendPos::LowerRight, &PLOT, 100.0, 50.0, 6.0);
    assert_eq!(
        r,
        Rect {
            x0: 294.0,
            y0: 244.0,
            x1: 394.0,
            y1: 294.0
        }
    );
    let r = place(LegendPos::LowerLeft, &PLOT, 100.0, 50.0, 6.0);
    assert_eq!(
        r,
        Rect {
            x0: 6.0,
            y0: 244.0,
            x1: 106.0,
            y1: 294.0
        }
    );
    // Auto, Hidden and Right place like upper right.
    let r = place(LegendPos::Auto, &PLOT, 100.0, 50.0, 6.0);
    assert_eq!(
        r,
        Rect {
            x0: 294.0,
            y0: 6.0,
            x1: 394.0,
            y1: 56.0
        }
    );
}

#[test]
fn auto_legend_avoids_the_data() {
    with_canvas(14.0, |c| {
        let e = entries(3);
        let l = measure(c, &e, 0.45 * PLOT.h()).unwrap();
        let plan = |pts: &[(f64, f64)], grow: bool| {
            beatlab_plot::__internals::legend::plan(c, &e, &PLOT, LegendPos::Auto, pts, grow)
                .unwrap()
        };
        let quadrant = |x0: f64, y0: f64| Rect {
            x0,
            y0,
            x1: x0 + 200.0,
            y1: y0 + 150.0,
        };
        let cases = [
            (vec![quadrant(200.0, 0.0)], LegendPos::UpperLeft),
            (
                vec![quadrant(0.0, 0.0), quadrant(200.0, 0.0)],
                LegendPos::LowerRight,
            ),
            (
                vec![
                    quadrant(0.0, 0.0),
                    quadrant(200.0, 0.0),
                    quadrant(200.0, 150.0),
                ],
                LegendPos::LowerLeft,
            ),
            (vec![quadrant(0.0, 150.0)], LegendPos::UpperRight),
        ];
        for (regions, want) in cases {
            let pts: Vec<(f64, f64)> = regions.into_iter().flat_map(cloud).collect();
            let got = plan(&pts, true);
            assert_eq!(got, Placement::Inside(want));
            let (_, r) = frame(c, &e, &PLOT, &got).unwrap();
            assert!(pts.iter().all(|&p| !r.contains(p)), "{want:?} covers data");
            assert!(r.x0 >= PLOT.x0 && r.x1 <= PLOT.x1 && r.y0 >= PLOT.y0 && r.y1 <= PLOT.y1);
            assert!((r.w() - l.w).abs() < 1e-9 && (r.h() - l.h).abs() < 1e-9);
        }
        // Data everywhere: headroom above them when the y range may grow,
        // in the upper corner over fewer points; the fraction of the plot
        // is the legend height plus two insets.
        let strip = |x0: f64, y0: f64| {
            cloud(Rect {
                x0,
                y0,
                x1: x0 + 100.0,
                y1: y0 + 50.0,
            })
        };
        let fraction = (l.h + 12.0) / 300.0;
        let mut left_heavy = cloud(PLOT);
        left_heavy.extend(strip(0.0, 0.0));
        assert_eq!(
            plan(&left_heavy, true),
            Placement::Headroom(LegendPos::UpperRight, fraction)
        );
        let mut right_heavy = cloud(PLOT);
        right_heavy.extend(strip(300.0, 0.0));
        assert_eq!(
            plan(&right_heavy, true),
            Placement::Headroom(LegendPos::UpperLeft, fraction)
        );
        // A fixed y range: few entries stay inside, in the corner hiding
        // the fewest points; many go outside.
        let mut all = cloud(PLOT);
        all.extend(strip(0.0, 0.0));
        all.extend(strip(300.0, 0.0));
        all.extend(strip(300.0, 250.0));
        assert_eq!(plan(&all, false), Placement::Inside(LegendPos::LowerLeft));
        let four = entries(4);
        let got =
            beatlab_plot::__internals::legend::plan(c, &four, &PLOT, LegendPos::Auto, &all, false)
                .unwrap();
        let w = measure(c, &four, PLOT.h()).unwrap().w;
        assert_eq!(got, Placement::Outside(w + 8.0));
        let (_, r) = frame(c, &four, &PLOT, &got).unwrap();
        assert_eq!((r.x0, r.y0), (408.0, 0.0));
        // A point or two under the legend (≤ 0.5 %) is tolerated.
        let mut pts = cloud(quadrant(0.0, 150.0));
        pts.extend(cloud(quadrant(0.0, 0.0)));
        pts.extend(cloud(quadrant(200.0, 150.0)));
        pts.push((390.0, 10.0));
        assert_eq!(plan(&pts, true), Placement::Inside(LegendPos::UpperRight));
    });
}

#[test]
fn explicit_positions_are_kept() {
    with_canvas(14.0, |c| {
        let e = entries(2);
        let pts = cloud(PLOT);
        for pos in [
            LegendPos::UpperLeft,
            LegendPos::LowerLeft,
            LegendPos::LowerRight,
            LegendPos::UpperRight,
        ] {
            assert_eq!(
                plan(c, &e, &PLOT, pos, &pts, true).unwrap(),
                Placement::Inside(pos)
            );
        }
        let w = measure(c, &e, PLOT.h()).unwrap().w;
        assert_eq!(
            plan(c, &e, &PLOT, LegendPos::Right, &[], true).unwrap(),
            Placement::Outside(w + 8.0)
        );
    });
}
