//! Legends of line panels: layout in one or more columns, automatic corner
//! choice (the corner hiding the fewest data points) and drawing.
//!
//! Each entry shows a short sample of the series' line and/or marker and its
//! label (0.85 F). With many series the entries wrap into columns so that
//! the legend never takes more than about 45 % of the plot height; the box
//! has a slightly transparent white background so that data behind it stays
//! visible.

use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::HPos;
use plotters::style::{Color, RGBColor};

use crate::canvas::{Canvas, Rect};
use crate::error::PlotError;
use crate::palette::{Marker, INK};
use crate::series::{LegendPos, Style};

/// One legend entry.
pub struct Entry {
    pub label: String,
    pub color: RGBColor,
    pub style: Style,
    pub marker: Marker,
    /// Line width in logical pixels.
    pub width: f64,
}

pub struct Layout {
    pub rows: usize,
    pub col_w: f64,
    pub row_h: f64,
    pub pad: f64,
    pub sample: f64,
    pub w: f64,
    pub h: f64,
}

pub fn measure<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    entries: &[Entry],
    max_h: f64,
) -> Result<Layout, PlotError> {
    let fs = c.fs(0.85);
    let row_h = 1.45 * fs;
    let pad = 0.55 * fs;
    let sample = c.px(26.0);
    let mut widest = 0f64;
    for e in entries {
        widest = widest.max(c.text_width(&e.label, fs, false)?);
    }
    let max_rows = ((max_h - 2.0 * pad) / row_h).floor().max(1.0) as usize;
    let cols = entries.len().div_ceil(max_rows).max(1);
    let rows = entries.len().div_ceil(cols);
    let col_w = sample + 0.5 * fs + widest + fs;
    Ok(Layout {
        rows,
        col_w,
        row_h,
        pad,
        sample,
        w: cols as f64 * col_w - fs + 2.0 * pad,
        h: rows as f64 * row_h + 2.0 * pad - 0.3 * fs,
    })
}

pub fn place(pos: LegendPos, plot: &Rect, w: f64, h: f64, inset: f64) -> Rect {
    let (left, top) = match pos {
        LegendPos::UpperLeft => (true, true),
        LegendPos::LowerLeft => (true, false),
        LegendPos::LowerRight => (false, false),
        _ => (false, true),
    };
    let x0 = if left {
        plot.x0 + inset
    } else {
        plot.x1 - inset - w
    };
    let y0 = if top {
        plot.y0 + inset
    } else {
        plot.y1 - inset - h
    };
    Rect {
        x0,
        y0,
        x1: x0 + w,
        y1: y0 + h,
    }
}

/// Where a legend goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Placement {
    /// Inside the plot, in this corner.
    Inside(LegendPos),
    /// Inside, in this upper corner, after the y range has been extended
    /// upwards so that the data keep clear of the top `fraction` of the plot.
    Headroom(LegendPos, f64),
    /// Outside, right of the plot, needing this much device width.
    Outside(f64),
}

/// Gap between the plot and an outside legend.
fn outside_gap<DB: DrawingBackend>(c: &Canvas<'_, DB>) -> f64 {
    c.px(8.0)
}

const INSET: f64 = 6.0;

/// Decides where the legend goes. `points` are the device positions of the
/// data, used by [`LegendPos::Auto`] to avoid covering them; `can_grow`
/// says whether the y range is automatic and may be extended for headroom.
pub fn plan<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    entries: &[Entry],
    plot: &Rect,
    pos: LegendPos,
    points: &[(f64, f64)],
    can_grow: bool,
) -> Result<Placement, PlotError> {
    let outside = || -> Result<Placement, PlotError> {
        let l = measure(c, entries, plot.h())?;
        Ok(Placement::Outside(l.w + outside_gap(c)))
    };
    if pos == LegendPos::Right {
        return outside();
    }
    if pos != LegendPos::Auto {
        return Ok(Placement::Inside(pos));
    }
    let l = measure(c, entries, 0.45 * plot.h())?;
    let inset = c.px(INSET);
    let hidden_at = |p: LegendPos| {
        let r = place(p, plot, l.w, l.h, inset);
        points.iter().filter(|&&q| r.contains(q)).count()
    };
    let order = [
        LegendPos::UpperRight,
        LegendPos::UpperLeft,
        LegendPos::LowerRight,
        LegendPos::LowerLeft,
    ];
    let best = order
        .iter()
        .copied()
        .min_by_key(|&p| hidden_at(p))
        .unwrap_or(LegendPos::UpperRight);
    let tolerable = |n: usize| n * 200 <= points.len();
    if tolerable(hidden_at(best)) {
        return Ok(Placement::Inside(best));
    }
    // The data occupy the top region: make room above them (upper corner
    // over the emptier side) unless the legend is very tall.
    let fraction = (l.h + 2.0 * inset) / plot.h();
    if can_grow && fraction <= 0.36 {
        let (left, right) = (
            hidden_at(LegendPos::UpperLeft),
            hidden_at(LegendPos::UpperRight),
        );
        let corner = if left < right {
            LegendPos::UpperLeft
        } else {
            LegendPos::UpperRight
        };
        return Ok(Placement::Headroom(corner, fraction));
    }
    if entries.len() >= 4 {
        return outside();
    }
    Ok(Placement::Inside(best))
}

/// The device rectangle of a legend at its planned place (for labels to
/// avoid).
pub fn rect<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    entries: &[Entry],
    plot: &Rect,
    placement: &Placement,
) -> Result<Rect, PlotError> {
    Ok(frame(c, entries, plot, placement)?.1)
}

/// The layout and device rectangle of a legend at its planned place.
pub fn frame<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    entries: &[Entry],
    plot: &Rect,
    placement: &Placement,
) -> Result<(Layout, Rect), PlotError> {
    Ok(match *placement {
        Placement::Inside(pos) | Placement::Headroom(pos, _) => {
            let l = measure(c, entries, 0.45 * plot.h())?;
            let r = place(pos, plot, l.w, l.h, c.px(INSET));
            (l, r)
        }
        Placement::Outside(_) => {
            let l = measure(c, entries, plot.h())?;
            let x0 = plot.x1 + outside_gap(c);
            let r = Rect {
                x0,
                y0: plot.y0,
                x1: x0 + l.w,
                y1: plot.y0 + l.h,
            };
            (l, r)
        }
    })
}

impl Layout {
    /// Left end of the sample and vertical centre of entry `i` (entries
    /// fill columns top to bottom) in a legend box at `rect`.
    pub fn entry_at(&self, rect: &Rect, i: usize, fs: f64) -> (f64, f64) {
        let (col, row) = (i / self.rows, i % self.rows);
        let x = rect.x0 + self.pad + col as f64 * self.col_w;
        let cy = rect.y0 + self.pad + (row as f64 + 0.5) * self.row_h - 0.15 * fs;
        (x, cy)
    }
}

/// Draws the legend at its planned place.
pub fn draw<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    entries: &[Entry],
    plot: &Rect,
    placement: &Placement,
) -> Result<(), PlotError> {
    let (l, rect) = frame(c, entries, plot, placement)?;
    c.rect(
        &rect,
        Some(RGBColor(255, 255, 255).mix(0.88)),
        Some((RGBColor(0xbb, 0xbb, 0xbb).to_rgba(), c.px(1.0))),
    )?;
    let fs = c.fs(0.85);
    for (i, e) in entries.iter().enumerate() {
        let (x, cy) = l.entry_at(&rect, i, fs);
        sample(c, e, x, cy, l.sample)?;
        c.text_mid(
            &e.label,
            x + l.sample + 0.5 * fs,
            cy,
            fs,
            false,
            INK.to_rgba(),
            HPos::Left,
        )?;
    }
    Ok(())
}

/// Draws the line/marker sample of an entry, `len` long, starting at `x`.
fn sample<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    e: &Entry,
    x: f64,
    cy: f64,
    len: f64,
) -> Result<(), PlotError> {
    let color = e.color.to_rgba();
    let w = c.px(e.width);
    let whole = Rect {
        x0: x - 1.0,
        y0: cy - len,
        x1: x + len + 1.0,
        y1: cy + len,
    };
    match e.style {
        Style::Line | Style::LineMarkers => {
            c.polyline(&[(x, cy), (x + len, cy)], &whole, color, w, None)?
        }
        Style::Dashed => {
            let dash = Some((c.px(5.0) + 1.5 * w, c.px(3.0) + w));
            c.polyline(&[(x, cy), (x + len, cy)], &whole, color, w, dash)?
        }
        Style::Stems => {
            let h = 0.45 * c.fs(0.85);
            c.line(
                &[(x + 0.5 * len, cy + h), (x + 0.5 * len, cy - 0.3 * h)],
                color,
                w,
            )?
        }
        Style::Markers => {}
    }
    if e.style.has_markers() {
        let r = marker_radius(c, e.width);
        let y = if e.style == Style::Stems {
            cy - 0.3 * 0.45 * c.fs(0.85)
        } else {
            cy
        };
        c.marker(e.marker, (x + 0.5 * len, y), r, color, None)?;
    }
    Ok(())
}

/// Marker radius (device px) for a series of logical line width `width`.
pub fn marker_radius<DB: DrawingBackend>(c: &Canvas<'_, DB>, width: f64) -> f64 {
    c.px(2.5 + 0.75 * width)
}
