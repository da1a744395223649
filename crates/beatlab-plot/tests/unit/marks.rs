//! Moved from `crates/beatlab-plot/src/marks.rs` (its `tests` module; issue 27: the library compiles once).

use super::testkit::{assert_disjoint, with_canvas};
use beatlab_plot::__internals::axes::{layout, AxisSpec};
use beatlab_plot::__internals::canvas::Rect;
use beatlab_plot::__internals::legend::{self, Entry, Placement};
use beatlab_plot::__internals::marks::*;
use beatlab_plot::__internals::palette::series_color;
use beatlab_plot::__internals::palette::Marker;
use beatlab_plot::__internals::series::Annotation;
use beatlab_plot::__internals::series::{LegendPos, Scale, Style};
use plotters::style::text_anchor::HPos;

/// The first label row (0 = top) where the span `x0..x1` keeps `gap` clear
/// of every span already there; the span is added to that row (the
/// library's rule with no row blocked; was a `#[cfg(test)]` function of
/// src/marks.rs).
fn stagger(rows: &mut Vec<Vec<(f64, f64)>>, span: (f64, f64), gap: f64) -> usize {
    stagger_avoiding(rows, span, gap, |_| false)
}

/// Panel 2 of the paper: the model's c3 and the veering point are
/// close (here closer than the first label is wide); it goes left of its line rather than across the
/// second line.
#[test]
fn a_label_does_not_straddle_another_line() {
    with_canvas(14.0, |c| {
        let panel = Rect {
            x0: 0.0,
            y0: 0.0,
            x1: 760.0,
            y1: 520.0,
        };
        let spec = |label, lo, hi| AxisSpec {
            label,
            scale: Scale::Log10,
            lo,
            hi,
        };
        let (xs, ys) = (spec("c3 (N/m)", 1.8, 6.2), spec("ω (rad/s)", 1.0, 2.5));
        let f = layout(c, panel, true, &xs, &ys, 0.0, false).unwrap();
        let marks = [
            Annotation::vline(3000.0, "model c3 = 3000 N/m"),
            Annotation::vline(10_000.0, "veering at 10⁴ N/m"),
        ];
        let labels = vline_labels(c, &f, &marks, &[]).unwrap();
        let at: Vec<f64> = marks.iter().map(|m| f.x.data(m.x).unwrap()).collect();
        for (l, own) in labels.iter().zip(&at) {
            for x in at.iter().filter(|x| *x != own) {
                assert!(
                    *x < l.bounds.x0 || *x > l.bounds.x1,
                    "{}: {:?} straddles the line at {x}",
                    l.text,
                    l.bounds
                );
            }
        }
        assert!(matches!(labels[0].anchor, HPos::Right));
    });
}

/// The Bode magnitude panels of `beatlab plot frf` on the presets
/// (760 × 420 panel, log f): the peak labels keep clear of the legend
/// in the upper right corner and of each other.
#[test]
fn bode_peak_labels_avoid_the_legend_on_the_presets() {
    // (f range of the grid, outputs, peaks (output, f))
    type Case<'a> = (f64, f64, &'a [&'a str], &'a [(&'a str, f64)]);
    let cases: [Case; 2] = [
        // paper-damped, --freq 0:10:2001 (first point > 0: 0.005 Hz)
        (
            0.005,
            10.0,
            &["x1", "x2"],
            &[("x1", 2.966), ("x2", 2.977), ("x2", 5.711), ("x1", 5.714)],
        ),
        // a 3-DOF damped chain (three-mass with Rayleigh damping)
        (
            0.5,
            10.0,
            &["x1", "x2", "x3"],
            &[
                ("x1", 2.884),
                ("x2", 2.892),
                ("x3", 2.893),
                ("x1", 5.97),
                ("x3", 6.031),
                ("x2", 6.579),
                ("x1", 6.649),
            ],
        ),
    ];
    for (lo, hi, outputs, peaks) in cases {
        with_canvas(14.0, |c| {
            let panel = Rect {
                x0: 0.0,
                y0: 0.0,
                x1: 760.0,
                y1: 420.0,
            };
            let xs = AxisSpec {
                label: "f (Hz)",
                scale: Scale::Log10,
                lo: lo.log10(),
                hi: hi.log10(),
            };
            let ys = AxisSpec {
                label: "|H| (m/N)",
                scale: Scale::Log10,
                lo: -5.0,
                hi: -2.0,
            };
            let f = layout(c, panel, true, &xs, &ys, 0.0, false).unwrap();
            let entries: Vec<Entry> = outputs
                .iter()
                .enumerate()
                .map(|(i, o)| Entry {
                    label: o.to_string(),
                    color: series_color(i),
                    style: Style::Line,
                    marker: Marker::Circle,
                    width: 2.0,
                })
                .collect();
            let placement = Placement::Inside(LegendPos::UpperRight);
            let legend_box = legend::rect(c, &entries, &f.plot, &placement).unwrap();
            let marks: Vec<Annotation> = peaks
                .iter()
                .map(|(o, hz)| Annotation::vline(*hz, format!("{o} {hz} Hz")))
                .collect();
            let before = vline_labels(c, &f, &marks, &[]).unwrap();
            let after = vline_labels(c, &f, &marks, &[legend_box]).unwrap();
            assert!(
                before.iter().any(|l| l.bounds.intersects(&legend_box)),
                "{lo}..{hi}: the case no longer tests the legend"
            );
            assert_eq!(after.len(), peaks.len());
            for l in &after {
                assert!(
                    !l.bounds.intersects(&legend_box),
                    "{}: {:?} meets the legend {legend_box:?}",
                    l.text,
                    l.bounds
                );
                assert!(l.bounds.x0 >= f.plot.x0 && l.bounds.x1 <= f.plot.x1);
                assert!(l.bounds.y1 <= f.plot.y1);
            }
            let boxes: Vec<Rect> = after.iter().map(|l| l.bounds).collect();
            assert_disjoint(&boxes);
        });
    }
}

#[test]
fn close_vline_labels_move_down_a_row() {
    let mut rows = Vec::new();
    let spans = [
        (10.0, 50.0),
        (40.0, 80.0),
        (85.0, 120.0),
        (20.0, 30.0),
        (52.0, 60.0),
    ];
    let got: Vec<usize> = spans.iter().map(|&s| stagger(&mut rows, s, 4.0)).collect();
    // (85, 120) is 35 px right of (10, 50) in row 0; (20, 30) ends 10 px
    // before (40, 80) in row 1; (52, 60) is within 4 px of row 0's
    // (10, 50) and overlaps rows 1's (40, 80).
    assert_eq!(got, [0, 1, 0, 1, 2]);
    assert_eq!(rows[0], [(10.0, 50.0), (85.0, 120.0)]);
    // Label boxes: span × row band (1.35 F per row), never overlapping.
    let boxes: Vec<Rect> = spans
        .iter()
        .zip(&got)
        .map(|(&(x0, x1), &r)| Rect {
            x0,
            y0: r as f64 * 13.5,
            x1,
            y1: r as f64 * 13.5 + 13.0,
        })
        .collect();
    assert_disjoint(&boxes);
}

/// The 3-DOF Bode plot's peaks (issue 27's figure review): six points
/// within 6 % in f near the legend. Their labels, placed in turn, keep
/// clear of each other, of the legend and of every marker — before, each
/// went right-and-above its marker and three printed over one another.
#[test]
fn clustered_point_labels_keep_clear_of_each_other_the_legend_and_the_markers() {
    with_canvas(14.0, |c| {
        let panel = Rect {
            x0: 0.0,
            y0: 0.0,
            x1: 760.0,
            y1: 420.0,
        };
        let spec = |label, lo, hi| AxisSpec {
            label,
            scale: Scale::Log10,
            lo,
            hi,
        };
        let (xs, ys) = (spec("f (Hz)", -0.3, 1.0), spec("|H| (m/N)", -5.2, -1.8));
        let f = layout(c, panel, true, &xs, &ys, 0.0, false).unwrap();
        let peaks = [
            (2.884, 6.5e-3, "x1 2.884 Hz"),
            (2.892, 1.2e-2, "x2 2.892 Hz"),
            (2.893, 5.4e-3, "x3 2.893 Hz"),
            (5.984, 7.8e-3, "x1 5.984 Hz"),
            (6.015, 7.1e-3, "x3 6.015 Hz"),
            (6.107, 1.6e-3, "x2 6.107 Hz"),
            (6.576, 4.6e-3, "x3 6.576 Hz"),
            (6.605, 3.3e-3, "x2 6.605 Hz"),
            (6.637, 7.6e-3, "x1 6.637 Hz"),
        ];
        let marks: Vec<Annotation> = peaks
            .iter()
            .map(|&(x, y, l)| Annotation::point(x, y, l))
            .collect();
        let legend_box = Rect {
            x0: f.plot.x1 - 70.0,
            y0: f.plot.y0 + 5.0,
            x1: f.plot.x1 - 5.0,
            y1: f.plot.y0 + 60.0,
        };
        let placed = point_labels(c, &f, &marks, vec![legend_box]).unwrap();
        assert_eq!(placed.len(), marks.len());
        let boxes: Vec<Rect> = placed.iter().map(|p| p.bounds).collect();
        assert_disjoint(&boxes);
        for p in &placed {
            assert!(
                !p.bounds.intersects(&legend_box),
                "{} under the legend",
                p.text
            );
            for q in placed.iter().filter(|q| q.text != p.text) {
                let marker = Rect {
                    x0: q.at.0 - q.r,
                    y0: q.at.1 - q.r,
                    x1: q.at.0 + q.r,
                    y1: q.at.1 + q.r,
                };
                assert!(
                    !p.bounds.intersects(&marker),
                    "{} covers {}'s marker",
                    p.text,
                    q.text
                );
            }
        }
        // A lone point keeps the usual place: right of and above its marker.
        let one = point_labels(c, &f, &marks[..1], vec![]).unwrap();
        assert!(matches!(one[0].anchor, HPos::Left) && one[0].cy < one[0].at.1);
    });
}

/// A reference line (a mode's f in the stabilisation diagram) passes
/// *behind* the data: in the SVG every dash of the vertical line comes
/// before the first marker of the series. Before,
/// the dashes were drawn over the stable poles' markers on the line.
#[test]
fn vertical_lines_are_drawn_behind_the_data() {
    use beatlab_plot::{render_svg, Figure, LinePanel, Panel, Series};
    let panel = LinePanel::new("t", "f (Hz)", "order")
        .series(
            Series::new("stable", vec![1.0, 1.0, 1.0], vec![2.0, 4.0, 6.0]).style(Style::Markers),
        )
        .annotation(Annotation::vline(1.0, "f_1 = 1 Hz"));
    let svg = render_svg(&Figure::new(vec![Panel::Lines(panel)])).unwrap();
    // The vline: ANNOTATION (#333333) at 85 % opacity; the markers: the
    // first series colour as a fill.
    let dash = svg
        .find(r##"opacity="0.85" stroke="#333333""##)
        .expect("the vertical line");
    let last_dash = svg.rfind(r##"opacity="0.85" stroke="#333333""##).unwrap();
    let fill = format!(r#"fill="{}""#, svg_hex(series_color(0)));
    let marker = svg.find(&fill).expect("a marker");
    assert!(dash < marker && last_dash < marker, "a dash after a marker");
}

fn svg_hex(c: plotters::style::RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}
