//! Annotations drawn over panel data: dashed vertical lines with staggered
//! labels, and labelled point markers.
//!
//! Vertical-line labels sit at the top of the plot, right of their line (left
//! of it when there is no room); a label that would overlap another label,
//! or a box to avoid (the legend), moves down a row, so closely spaced lines
//! (two nearby natural frequencies) stay readable and no label hides the
//! legend. Labels get a translucent white box so that they remain legible
//! over data or a colour map.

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
pub struct MarkColors {
    pub ink: RGBColor,
    pub outline: RGBColor,
}

/// A vertical-line label: text, anchor x, centre height, anchor side and
/// its box (as drawn by [`label_box`]).
pub struct VlineLabel {
    pub text: String,
    pub x: f64,
    pub cy: f64,
    pub anchor: HPos,
    /// Read by the geometry tests (drawing recomputes it in [`label_box`]).
    pub bounds: Rect,
}

/// The device x of every vertical line inside the plot, left to right.
fn vlines<'m>(f: &Frame, marks: &'m [Annotation]) -> Vec<(f64, &'m Annotation)> {
    let p = &f.plot;
    let mut v: Vec<(f64, &Annotation)> = marks
        .iter()
        .filter(|a| a.y.is_none())
        .filter_map(|a| f.x.data(a.x).map(|x| (x, a)))
        .filter(|(x, _)| *x >= p.x0 - 0.5 && *x <= p.x1 + 0.5)
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// Places the labels of the vertical lines: right of the line when it
/// fits and no other line crosses the label there, else left; in the top row whose span keeps clear of the labels
/// already there and whose box meets none of `avoid` (the legend).
pub fn vline_labels<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    marks: &[Annotation],
    avoid: &[Rect],
) -> Result<Vec<VlineLabel>, PlotError> {
    let fs = c.fs(0.8);
    let p = &f.plot;
    let gap = c.px(4.0);
    let row_h = 1.35 * fs;
    let mut rows: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut out = Vec::new();
    let lines = vlines(f, marks);
    let xs: Vec<f64> = lines.iter().map(|(x, _)| *x).collect();
    for &(x, a) in &lines {
        if a.label.is_empty() {
            continue;
        }
        let w = c.text_width(&a.label, fs, false)?;
        let right = (x + gap, x + gap + w, HPos::Left);
        let left = (x - gap - w, x - gap, HPos::Right);
        let fits_right = right.1 <= p.x1 - gap;
        let fits_left = left.0 >= p.x0 + gap;
        // A side whose span another line crosses (or passes within two gaps
        // of) is taken only if the other side does too or does not fit.
        let crosses = |(x0, x1, _): (f64, f64, HPos)| {
            xs.iter()
                .any(|&o| o > x0 - 2.0 * gap && o < x1 + 2.0 * gap && o != x)
        };
        let (x0, x1, anchor) = match (fits_right, fits_left) {
            (true, true) if crosses(right) && !crosses(left) => left,
            (true, _) => right,
            (false, _) => left,
        };
        let cy_of = |row: usize| p.y0 + c.px(4.0) + (row as f64 + 0.5) * row_h;
        let ax = if matches!(anchor, HPos::Left) { x0 } else { x1 };
        let bounds_of = |row: usize| box_rect(ax, w, cy_of(row), fs, anchor);
        let last_row = ((p.h() - c.px(4.0)) / row_h).floor().max(1.0) as usize - 1;
        let blocked =
            |row: usize| row < last_row && avoid.iter().any(|r| r.intersects(&bounds_of(row)));
        let row = stagger_avoiding(&mut rows, (x0, x1), gap, blocked);
        out.push(VlineLabel {
            text: a.label.clone(),
            x: ax,
            cy: cy_of(row),
            anchor,
            bounds: bounds_of(row),
        });
    }
    Ok(out)
}

/// Draws the vertical lines of a panel's annotations (dashed, in `ink`):
/// before the data, so that a reference line never hides a marker.
pub fn draw_vlines<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    marks: &[Annotation],
    ink: RGBColor,
) -> Result<(), PlotError> {
    let p = &f.plot;
    for (x, _) in vlines(f, marks) {
        let dash = Some((c.px(6.0), c.px(4.0)));
        c.polyline(&[(x, p.y0), (x, p.y1)], p, ink.mix(0.85), c.px(1.3), dash)?;
    }
    Ok(())
}

/// Draws the rest of a panel's annotations over the data (after
/// [`draw_vlines`]): the point markers and every label; vertical-line
/// labels keep clear of the boxes in `avoid` (the legend).
pub fn draw<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    marks: &[Annotation],
    colors: MarkColors,
    avoid: &[Rect],
) -> Result<(), PlotError> {
    let fs = c.fs(0.8);
    let vline = vline_labels(c, f, marks, avoid)?;
    let mut taken: Vec<Rect> = avoid.to_vec();
    taken.extend(vline.iter().map(|l| l.bounds));
    let points = point_labels(c, f, marks, taken)?;
    let mut labels: Vec<(String, f64, f64, HPos)> = vline
        .into_iter()
        .map(|l| (l.text, l.x, l.cy, l.anchor))
        .collect();
    for pl in points {
        let outline = Some((colors.outline.to_rgba(), c.px(1.5)));
        c.marker(Marker::Circle, pl.at, pl.r, colors.ink.to_rgba(), outline)?;
        if !pl.text.is_empty() {
            labels.push((pl.text, pl.x, pl.cy, pl.anchor));
        }
    }
    for (text, x, cy, anchor) in labels {
        label_box(c, &text, x, cy, fs, anchor)?;
    }
    Ok(())
}

/// A point annotation as placed: its marker (centre, radius) and its
/// label (text, anchor x, centre height, side, box as drawn).
pub struct PointLabel {
    pub at: (f64, f64),
    pub r: f64,
    pub text: String,
    pub x: f64,
    pub cy: f64,
    pub anchor: HPos,
    pub bounds: Rect,
}

/// The point annotations of `marks` placed in order, each label clear of
/// `taken` (the legend and the line labels), of every marker, and of the
/// labels placed before it where one of its places allows ([`place_point`]).
pub fn point_labels<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    marks: &[Annotation],
    mut taken: Vec<Rect>,
) -> Result<Vec<PointLabel>, PlotError> {
    let (fs, r) = (c.fs(0.8), c.px(4.5));
    let markers: Vec<Option<Rect>> = marks
        .iter()
        .map(|a| {
            let (px, py) = a.y.and_then(|y| f.x.data(a.x).zip(f.y.data(y)))?;
            Some(Rect {
                x0: px - r,
                y0: py - r,
                x1: px + r,
                y1: py + r,
            })
        })
        .collect();
    let mut out = Vec::new();
    for (k, a) in marks.iter().enumerate() {
        // Every other marker (a label touches its own).
        let others = markers
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != k)
            .filter_map(|(_, m)| *m);
        let avoid: Vec<Rect> = taken.iter().copied().chain(others).collect();
        let Some(pl) = place_point(c, f, a, &avoid)? else {
            continue;
        };
        let w = c.text_width(&a.label, fs, false)?;
        let bounds = box_rect(pl.label_x, w, pl.label_cy, fs, pl.anchor);
        if !a.label.is_empty() {
            taken.push(bounds);
        }
        out.push(PointLabel {
            at: pl.at,
            r: pl.r,
            text: a.label.clone(),
            x: pl.label_x,
            cy: pl.label_cy,
            anchor: pl.anchor,
            bounds,
        });
    }
    Ok(out)
}

/// The first label row (0 = top) where the span `x0..x1` keeps `gap` clear
/// of every span already there and `blocked` is false; the span is added to
/// that row.
pub fn stagger_avoiding(
    rows: &mut Vec<Vec<(f64, f64)>>,
    (x0, x1): (f64, f64),
    gap: f64,
    blocked: impl Fn(usize) -> bool,
) -> usize {
    let row = (0..)
        .find(|&r| {
            let free =
                |spans: &Vec<(f64, f64)>| spans.iter().all(|s| x1 + gap < s.0 || x0 > s.1 + gap);
            !blocked(r) && rows.get(r).map(free).unwrap_or(true)
        })
        .unwrap_or(0);
    if rows.len() <= row {
        rows.resize(row + 1, Vec::new());
    }
    rows[row].push((x0, x1));
    row
}

/// The box behind a label of width `w` anchored at `x`, centred at `cy`.
fn box_rect(x: f64, w: f64, cy: f64, fs: f64, anchor: HPos) -> Rect {
    let x0 = match anchor {
        HPos::Left => x,
        HPos::Right => x - w,
        HPos::Center => x - 0.5 * w,
    };
    let m = 0.2 * fs;
    Rect {
        x0: x0 - m,
        y0: cy - 0.6 * fs,
        x1: x0 + w + m,
        y1: cy + 0.55 * fs,
    }
}

/// Text centred at height `cy`, anchored at `x`, on a white box at 90 % opacity (a line that crosses the label passes
/// behind it; curves still show faintly).
pub fn label_box<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    text: &str,
    x: f64,
    cy: f64,
    fs: f64,
    anchor: HPos,
) -> Result<(), PlotError> {
    let w = c.text_width(text, fs, false)?;
    let r = box_rect(x, w, cy, fs, anchor);
    c.rect(&r, Some(RGBColor(255, 255, 255).mix(0.9)), None)?;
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

/// Where the point annotation `a` and its label go, the label clear of
/// every box in `taken` (the legend, other labels, other markers) when
/// one of its places allows: first the usual one (right of the marker if
/// it fits, else left; above if there is room, else below), then the other
/// three, then one and two rows further up and down. When none is clear,
/// the place inside the plot that `taken` covers least (else the usual one).
fn place_point<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    a: &Annotation,
    taken: &[Rect],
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
    let fits_right = px + r + gap + w <= p.x1 - gap;
    let room_above = py - r - 0.8 * fs > p.y0;
    let (above, below) = (py - r - 0.45 * fs, py + r + 0.6 * fs);
    let row = 1.3 * fs;
    let sides = if fits_right {
        [true, false]
    } else {
        [false, true]
    };
    let heights = if room_above {
        [
            above,
            below,
            above - row,
            below + row,
            above - 2.0 * row,
            below + 2.0 * row,
        ]
    } else {
        [
            below,
            above,
            below + row,
            above - row,
            below + 2.0 * row,
            above - 2.0 * row,
        ]
    };
    let place = |right: bool, cy: f64| {
        let (label_x, anchor, lx0, lx1) = if right {
            (px + r + 0.5 * gap, HPos::Left, px + r, px + r + gap + w)
        } else {
            (px - r - 0.5 * gap, HPos::Right, px - r - gap - w, px - r)
        };
        // The box `label_box` draws behind the text.
        let label = box_rect(label_x, w, cy, fs, anchor);
        let bounds = Rect {
            x0: lx0.min(px - r),
            y0: (cy - 0.7 * fs).min(py - r),
            x1: lx1.max(px + r),
            y1: (cy + 0.7 * fs).max(py + r),
        };
        (
            PointPlacement {
                at: (px, py),
                r,
                label_x,
                label_cy: cy,
                anchor,
                bounds,
            },
            label,
        )
    };
    let inside = |l: &Rect| l.x0 >= p.x0 && l.x1 <= p.x1 && l.y0 >= p.y0 && l.y1 <= p.y1;
    // The area of `l` that `taken` covers (overlaps counted once each).
    let covered = |l: &Rect| -> f64 {
        taken
            .iter()
            .map(|t| {
                let (w, h) = (
                    l.x1.min(t.x1) - l.x0.max(t.x0),
                    l.y1.min(t.y1) - l.y0.max(t.y0),
                );
                w.max(0.0) * h.max(0.0)
            })
            .sum()
    };
    let candidates: Vec<(PointPlacement, Rect)> = heights
        .iter()
        .flat_map(|&cy| sides.iter().map(move |&right| (right, cy)))
        .map(|(right, cy)| place(right, cy))
        .filter(|(_, l)| inside(l))
        .collect();
    // The first clear place; else the least covered inside the plot; else
    // the usual one.
    let best = candidates
        .iter()
        .position(|(_, l)| covered(l) == 0.0)
        .or_else(|| {
            (0..candidates.len())
                .min_by(|&i, &j| covered(&candidates[i].1).total_cmp(&covered(&candidates[j].1)))
        });
    Ok(Some(match best {
        Some(i) => candidates
            .into_iter()
            .nth(i)
            .map(|(pl, _)| pl)
            .expect("an index of candidates"),
        None => place(sides[0], heights[0]).0,
    }))
}

/// Rectangles covered by point annotations and their labels, each grown by
/// 6 px (so that other labels keep a visible gap from the marker).
pub fn occupied<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    marks: &[Annotation],
) -> Result<Vec<Rect>, PlotError> {
    let mut out = Vec::new();
    for a in marks {
        if let Some(pl) = place_point(c, f, a, &[])? {
            out.push(pl.bounds.grown(c.px(6.0)));
        }
    }
    Ok(out)
}
