//! Panel frames: layout of title, axis labels and tick labels around the
//! plotting rectangle, the data → pixel mapping, and drawing of grid, frame,
//! ticks and labels.
//!
//! Sizes are in logical pixels relative to the base font size `F`: title
//! 1.15 F bold, axis labels 1.0 F, tick labels 0.9 F. Tick sets are chosen
//! so that labels never overlap (x: label widths plus a gap; y: 2.6 label
//! heights). Titles and axis labels too long for the panel are shrunk (down
//! to 70 %), then shortened with an ellipsis, before they would be clipped.

use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::HPos;
use plotters::style::Color;

use crate::canvas::{Canvas, Rect};
use crate::error::PlotError;
use crate::palette::{GRID, GRID_MINOR, INK};
use crate::series::{to_axis, Scale};
use crate::ticks::{self, Ticks};

/// An axis: scale, label and axis-space range.
#[derive(Debug, Clone)]
pub struct AxisSpec<'a> {
    pub label: &'a str,
    pub scale: Scale,
    pub lo: f64,
    pub hi: f64,
}

/// Axis space → device pixels along one axis.
#[derive(Debug, Clone, Copy)]
pub struct Mapping {
    pub scale: Scale,
    pub lo: f64,
    pub hi: f64,
    /// Pixel of `lo` (left for x, bottom for y).
    pub p0: f64,
    /// Pixel of `hi`.
    pub p1: f64,
}

impl Mapping {
    /// Pixel of an axis-space value.
    pub fn at(&self, t: f64) -> f64 {
        self.p0 + (t - self.lo) / (self.hi - self.lo) * (self.p1 - self.p0)
    }

    /// Pixel of a data value; `None` if it cannot be shown on this axis.
    pub fn data(&self, v: f64) -> Option<f64> {
        to_axis(self.scale, v).map(|t| self.at(t))
    }

    /// Axis-space value of a pixel.
    pub fn inverse(&self, p: f64) -> f64 {
        self.lo + (p - self.p0) / (self.p1 - self.p0) * (self.hi - self.lo)
    }
}

/// A laid-out panel: plotting rectangle, mappings and ticks.
pub struct Frame {
    pub panel: Rect,
    pub plot: Rect,
    pub x: Mapping,
    pub y: Mapping,
    pub xt: Ticks,
    pub yt: Ticks,
}

const PAD: f64 = 10.0;
const TICK: f64 = 4.0;
const TICK_GAP: f64 = 3.0;

/// Lays out a panel. `right_reserve` (device px) is kept free right of the
/// plot (colour bar); with `equal_aspect` the ranges are widened so that a
/// data unit has the same length on both axes.
pub fn layout<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    panel: Rect,
    has_title: bool,
    x: &AxisSpec<'_>,
    y: &AxisSpec<'_>,
    right_reserve: f64,
    equal_aspect: bool,
) -> Result<Frame, PlotError> {
    let (tick_fs, label_fs, title_fs) = (c.fs(0.9), c.fs(1.0), c.fs(1.15));
    let mut top = panel.y0 + c.px(PAD) + c.fs(0.75);
    if has_title {
        top += 1.45 * title_fs;
    }
    let mut bottom = panel.y1 - c.px(PAD) - c.px(TICK + TICK_GAP) - 1.25 * tick_fs;
    if !x.label.is_empty() {
        bottom -= 1.45 * label_fs;
    }
    let left_fixed = panel.x0
        + c.px(PAD)
        + c.px(TICK + TICK_GAP)
        + if y.label.is_empty() {
            0.0
        } else {
            1.5 * label_fs
        };
    let (mut xr, mut yr) = ((x.lo, x.hi), (y.lo, y.hi));
    let mut frame = None;
    for pass in 0..3 {
        let ym = Mapping {
            scale: y.scale,
            lo: yr.0,
            hi: yr.1,
            p0: bottom,
            p1: top,
        };
        let yt = choose_y(&ym, tick_fs);
        let mut widest = 0f64;
        for t in &yt.major {
            widest = widest.max(c.text_width(&t.label, tick_fs, false)?);
        }
        let left = left_fixed + widest;
        let mut right = panel.x1 - c.px(PAD) - right_reserve;
        let xm = Mapping {
            scale: x.scale,
            lo: xr.0,
            hi: xr.1,
            p0: left,
            p1: right,
        };
        let xt = choose_x(c, &xm, tick_fs)?;
        if let Some(last) = xt.major.last() {
            let half = 0.5 * c.text_width(&last.label, tick_fs, false)?;
            let overhang = half - (right - xm.at(last.pos));
            if overhang > 0.0 && right_reserve == 0.0 {
                right -= overhang.min(c.px(40.0));
            }
        }
        let plot = Rect {
            x0: left,
            y0: top,
            x1: right.max(left + 10.0),
            y1: bottom.max(top + 10.0),
        };
        if equal_aspect && x.scale != Scale::Log10 && y.scale != Scale::Log10 && pass < 2 {
            (xr, yr) = equalise((x.lo, x.hi), (y.lo, y.hi), plot.w(), plot.h());
        }
        let xm = Mapping {
            p0: plot.x0,
            p1: plot.x1,
            lo: xr.0,
            hi: xr.1,
            ..xm
        };
        let ym = Mapping {
            p0: plot.y1,
            p1: plot.y0,
            lo: yr.0,
            hi: yr.1,
            ..ym
        };
        let xt = choose_x(c, &xm, tick_fs)?;
        let yt = choose_y(&ym, tick_fs);
        frame = Some(Frame {
            panel,
            plot,
            x: xm,
            y: ym,
            xt,
            yt,
        });
        if !(equal_aspect && pass < 2) {
            break;
        }
    }
    frame.ok_or_else(|| PlotError::Backend("layout failed".into()))
}

/// Widens one of two linear ranges so that both have the same units/pixel.
pub fn equalise(x: (f64, f64), y: (f64, f64), w: f64, h: f64) -> ((f64, f64), (f64, f64)) {
    let (ux, uy) = ((x.1 - x.0) / w, (y.1 - y.0) / h);
    if ux > uy {
        let (mid, half) = (0.5 * (y.0 + y.1), 0.5 * ux * h);
        (x, (mid - half, mid + half))
    } else {
        let (mid, half) = (0.5 * (x.0 + x.1), 0.5 * uy * w);
        ((mid - half, mid + half), y)
    }
}

pub fn choose_y(m: &Mapping, fs: f64) -> Ticks {
    let min_gap = (2.6 * fs).max((m.p0 - m.p1).abs() / 9.0);
    ticks::choose(m.scale, m.lo, m.hi, |t| {
        t.major
            .windows(2)
            .all(|w| (m.at(w[1].pos) - m.at(w[0].pos)).abs() >= min_gap)
    })
}

pub fn choose_x<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    m: &Mapping,
    fs: f64,
) -> Result<Ticks, PlotError> {
    let all = ticks::candidates(m.scale, m.lo, m.hi);
    let min_gap = (m.p1 - m.p0).abs() / 11.0;
    for t in &all {
        let mut widths = Vec::with_capacity(t.major.len());
        for tick in &t.major {
            widths.push(c.text_width(&tick.label, fs, false)?);
        }
        let fits = t.major.windows(2).zip(widths.windows(2)).all(|(p, w)| {
            let d = (m.at(p[1].pos) - m.at(p[0].pos)).abs();
            d >= 0.5 * (w[0] + w[1]) + 1.2 * fs && d >= min_gap
        });
        if fits {
            return Ok(t.clone());
        }
    }
    Ok(all.last().cloned().unwrap_or_default())
}

/// Draws the grid (before the data). Minor lines only for log axes.
pub fn draw_grid<DB: DrawingBackend>(c: &Canvas<'_, DB>, f: &Frame) -> Result<(), PlotError> {
    let w = c.px(1.0);
    let p = &f.plot;
    for &t in &f.xt.minor {
        let x = f.x.at(t);
        c.line(&[(x, p.y0), (x, p.y1)], GRID_MINOR.to_rgba(), w)?;
    }
    for &t in &f.yt.minor {
        let y = f.y.at(t);
        c.line(&[(p.x0, y), (p.x1, y)], GRID_MINOR.to_rgba(), w)?;
    }
    for t in &f.xt.major {
        let x = f.x.at(t.pos);
        c.line(&[(x, p.y0), (x, p.y1)], GRID.to_rgba(), w)?;
    }
    for t in &f.yt.major {
        let y = f.y.at(t.pos);
        c.line(&[(p.x0, y), (p.x1, y)], GRID.to_rgba(), w)?;
    }
    Ok(())
}

/// Draws frame, ticks, tick labels, axis labels, multipliers and title.
pub fn draw_axes<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    title: &str,
    x_label: &str,
    y_label: &str,
) -> Result<(), PlotError> {
    let ink = INK.to_rgba();
    let (tick_fs, label_fs) = (c.fs(0.9), c.fs(1.0));
    let p = &f.plot;
    let w = c.px(1.0);
    let (tl, tg) = (c.px(TICK), c.px(TICK_GAP));
    c.rect(p, None, Some((ink, w)))?;
    for &t in &f.xt.minor {
        let x = f.x.at(t);
        c.line(&[(x, p.y1), (x, p.y1 + 0.5 * tl)], ink, w)?;
    }
    for &t in &f.yt.minor {
        let y = f.y.at(t);
        c.line(&[(p.x0 - 0.5 * tl, y), (p.x0, y)], ink, w)?;
    }
    let x_base = p.y1 + tl + tg + c.cap_height(tick_fs);
    for t in &f.xt.major {
        let x = f.x.at(t.pos);
        c.line(&[(x, p.y1), (x, p.y1 + tl)], ink, w)?;
        c.text(
            &t.label,
            x,
            x_base,
            tick_fs,
            false,
            ink,
            HPos::Center,
            false,
        )?;
    }
    for t in &f.yt.major {
        let y = f.y.at(t.pos);
        c.line(&[(p.x0 - tl, y), (p.x0, y)], ink, w)?;
        c.text_mid(
            &t.label,
            p.x0 - tl - tg,
            y,
            tick_fs,
            false,
            ink,
            HPos::Right,
        )?;
    }
    let xl_base = f.panel.y1 - c.px(PAD) - 0.25 * label_fs;
    if let Some(m) = &f.xt.multiplier {
        c.text(m, p.x1, xl_base, tick_fs, false, ink, HPos::Right, false)?;
    }
    if let Some(m) = &f.yt.multiplier {
        let base = p.y0 - 0.45 * tick_fs;
        c.text(m, p.x0, base, tick_fs, false, ink, HPos::Left, false)?;
    }
    let avail = f.panel.w() - 2.0 * c.px(PAD);
    let (x_label, fs) = fit_text(c, x_label, label_fs, avail.min(p.w() * 1.3), false)?;
    let x_label = x_label.as_str();
    c.text(
        x_label,
        0.5 * (p.x0 + p.x1),
        xl_base,
        fs,
        false,
        ink,
        HPos::Center,
        false,
    )?;
    let (y_label, fs) = fit_text(c, y_label, label_fs, f.panel.h() - 2.0 * c.px(PAD), false)?;
    let y_label = y_label.as_str();
    let yl_base = f.panel.x0 + c.px(PAD) + 0.8 * fs;
    c.text(
        y_label,
        0.5 * (p.y0 + p.y1),
        yl_base,
        fs,
        false,
        ink,
        HPos::Center,
        true,
    )?;
    if !title.is_empty() {
        let (title, title_fs) = fit_text(c, title, c.fs(1.15), avail, true)?;
        let title = title.as_str();
        let tw = c.text_width(title, title_fs, true)?;
        let (lo, hi) = (
            f.panel.x0 + c.px(PAD) + 0.5 * tw,
            f.panel.x1 - c.px(PAD) - 0.5 * tw,
        );
        let cx = if lo <= hi {
            (0.5 * (p.x0 + p.x1)).clamp(lo, hi)
        } else {
            0.5 * (f.panel.x0 + f.panel.x1)
        };
        let base = f.panel.y0 + c.px(PAD) + c.cap_height(title_fs);
        c.text(title, cx, base, title_fs, true, ink, HPos::Center, false)?;
    }
    Ok(())
}

/// `text` fitted into `avail` device pixels: the font shrinks down to 70 %
/// of `size`, then the text is shortened with an ellipsis.
pub fn fit_text<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    text: &str,
    size: f64,
    avail: f64,
    bold: bool,
) -> Result<(String, f64), PlotError> {
    let w = c.text_width(text, size, bold)?;
    if w <= avail || w == 0.0 {
        return Ok((text.to_string(), size));
    }
    let fs = (size * avail / w).max(0.7 * size);
    let mut chars: Vec<char> = text.chars().collect();
    let mut out = text.to_string();
    while c.text_width(&out, fs, bold)? > avail && chars.len() > 1 {
        chars.pop();
        out = format!("{}…", chars.iter().collect::<String>().trim_end());
    }
    Ok((out, fs))
}
