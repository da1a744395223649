//! Annotations drawn over panel data: dashed vertical lines with staggered
//! labels, and labelled point markers.
//!
//! Vertical-line labels sit at the top of the plot, right of their line (left
//! of it when there is no room); a label that would overlap the previous one
//! moves down a row, so closely spaced lines (two nearby natural
//! frequencies) stay readable. Labels get a translucent white box so that
//! they remain legible over data or a colour map.

use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::HPos;
use plotters::style::{Color, RGBColor};

use crate::axes::Frame;
use crate::canvas::{Canvas, Rect};
use crate::error::PlotError;
use crate::palette::{Marker, INK};
use crate::series::Annotation;

/// Colours of a set of marks: line/marker colour and marker outline.
#[derive(Clone, Copy)]
pub(crate) struct MarkColors {
    pub ink: RGBColor,
    pub outline: RGBColor,
}

/// Draws all annotations of a panel.
pub(crate) fn draw<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    marks: &[Annotation],
    colors: MarkColors,
) -> Result<(), PlotError> {
    let fs = c.fs(0.8);
    let p = &f.plot;
    let gap = c.px(4.0);
    let row_h = 1.35 * fs;
    let mut rows: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut labels: Vec<(String, f64, f64, HPos)> = Vec::new();
    let mut vlines: Vec<(f64, &Annotation)> = marks
        .iter()
        .filter(|a| a.y.is_none())
        .filter_map(|a| f.x.data(a.x).map(|x| (x, a)))
        .filter(|(x, _)| *x >= p.x0 - 0.5 && *x <= p.x1 + 0.5)
        .collect();
    vlines.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (x, a) in &vlines {
        let dash = Some((c.px(6.0), c.px(4.0)));
        c.polyline(
            &[(*x, p.y0), (*x, p.y1)],
            p,
            colors.ink.mix(0.85),
            c.px(1.3),
            dash,
        )?;
        if a.label.is_empty() {
            continue;
        }
        let w = c.text_width(&a.label, fs, false)?;
        let (x0, x1, anchor) = if *x + gap + w <= p.x1 - gap {
            (*x + gap, *x + gap + w, HPos::Left)
        } else {
            (*x - gap - w, *x - gap, HPos::Right)
        };
        let row = stagger(&mut rows, (x0, x1), gap);
        let cy = p.y0 + c.px(4.0) + (row as f64 + 0.5) * row_h;
        let ax = if matches!(anchor, HPos::Left) { x0 } else { x1 };
        labels.push((a.label.clone(), ax, cy, anchor));
    }
    for a in marks {
        let Some(pl) = place_point(c, f, a)? else {
            continue;
        };
        let outline = Some((colors.outline.to_rgba(), c.px(1.5)));
        c.marker(Marker::Circle, pl.at, pl.r, colors.ink.to_rgba(), outline)?;
        if !a.label.is_empty() {
            labels.push((a.label.clone(), pl.label_x, pl.label_cy, pl.anchor));
        }
    }
    for (text, x, cy, anchor) in labels {
        label_box(c, &text, x, cy, fs, anchor)?;
    }
    Ok(())
}

/// The first label row (0 = top) where the span `x0..x1` keeps `gap` clear
/// of every span already there; the span is added to that row.
fn stagger(rows: &mut Vec<Vec<(f64, f64)>>, (x0, x1): (f64, f64), gap: f64) -> usize {
    let row = (0..)
        .find(|&r| {
            let free =
                |spans: &Vec<(f64, f64)>| spans.iter().all(|s| x1 + gap < s.0 || x0 > s.1 + gap);
            rows.get(r).map(free).unwrap_or(true)
        })
        .unwrap_or(0);
    if rows.len() <= row {
        rows.resize(row + 1, Vec::new());
    }
    rows[row].push((x0, x1));
    row
}

/// Text centred at height `cy`, anchored at `x`, on a translucent white box.
pub(crate) fn label_box<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    text: &str,
    x: f64,
    cy: f64,
    fs: f64,
    anchor: HPos,
) -> Result<(), PlotError> {
    let w = c.text_width(text, fs, false)?;
    let x0 = match anchor {
        HPos::Left => x,
        HPos::Right => x - w,
        HPos::Center => x - 0.5 * w,
    };
    let m = 0.2 * fs;
    let r = Rect {
        x0: x0 - m,
        y0: cy - 0.6 * fs,
        x1: x0 + w + m,
        y1: cy + 0.55 * fs,
    };
    c.rect(&r, Some(RGBColor(255, 255, 255).mix(0.78)), None)?;
    c.text_mid(text, x, cy, fs, false, INK.to_rgba(), anchor)
}

/// Where a point annotation and its label go.
struct PointPlacement {
    at: (f64, f64),
    r: f64,
    label_x: f64,
    label_cy: f64,
    anchor: HPos,
    /// Marker and label together.
    bounds: Rect,
}

fn place_point<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    a: &Annotation,
) -> Result<Option<PointPlacement>, PlotError> {
    let p = &f.plot;
    let Some(y) = a.y else { return Ok(None) };
    let (Some(px), Some(py)) = (f.x.data(a.x), f.y.data(y)) else {
        return Ok(None);
    };
    if !p.contains((px, py)) {
        return Ok(None);
    }
    let (fs, gap, r) = (c.fs(0.8), c.px(4.0), c.px(4.5));
    let w = c.text_width(&a.label, fs, false)?;
    let right = px + r + gap + w <= p.x1 - gap;
    let cy = if py - r - 0.8 * fs > p.y0 {
        py - r - 0.45 * fs
    } else {
        py + r + 0.6 * fs
    };
    let (label_x, anchor, lx0, lx1) = if right {
        (px + r + 0.5 * gap, HPos::Left, px + r, px + r + gap + w)
    } else {
        (px - r - 0.5 * gap, HPos::Right, px - r - gap - w, px - r)
    };
    let bounds = Rect {
        x0: lx0.min(px - r),
        y0: (cy - 0.7 * fs).min(py - r),
        x1: lx1.max(px + r),
        y1: (cy + 0.7 * fs).max(py + r),
    };
    Ok(Some(PointPlacement {
        at: (px, py),
        r,
        label_x,
        label_cy: cy,
        anchor,
        bounds,
    }))
}

/// Rectangles covered by point annotations and their labels (so that other
/// labels can avoid them).
pub(crate) fn occupied<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    marks: &[Annotation],
) -> Result<Vec<Rect>, PlotError> {
    let mut out = Vec::new();
    for a in marks {
        if let Some(pl) = place_point(c, f, a)? {
            out.push(pl.bounds);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testkit::assert_disjoint;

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
}
