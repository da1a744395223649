//! The colour bar of a map panel: gradient (or bands), outline, ticks with
//! labels (decades 10ᵏ on a log colour scale), marks at the contour levels,
//! swatches for special cells ("∞" hatched, "n/a" grey) and a vertical
//! label.
//!
//! The bar sits right of the plot, as tall as the plot minus the swatches,
//! which stack above it. Its ticks follow the same rules as the y axis, so
//! labels never overlap.

use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::HPos;
use plotters::style::{Color, BLACK};

use crate::axes::{fit_text, Frame, Mapping};
use crate::canvas::{Canvas, Rect};
use crate::error::PlotError;
use crate::map_check::Checked;
use crate::palette::{INK, NAN_FILL};
use crate::raster::hatch;
use crate::ticks::{self, Ticks};

pub struct Geometry {
    pub gap: f64,
    pub bar_w: f64,
    pub tick: f64,
}

fn geometry<DB: DrawingBackend>(c: &Canvas<'_, DB>) -> Geometry {
    Geometry {
        gap: c.fs(1.0),
        bar_w: c.fs(1.1),
        tick: c.px(4.0),
    }
}

pub fn bar_ticks(m: &Mapping, fs: f64) -> Ticks {
    let min_gap = 2.4 * fs;
    ticks::choose(m.scale, m.lo, m.hi, |t| {
        t.major
            .windows(2)
            .all(|w| (m.at(w[1].pos) - m.at(w[0].pos)).abs() >= min_gap)
    })
}

pub fn label_text(k: &Checked<'_>, t: &Ticks) -> String {
    match &t.multiplier {
        Some(m) if !k.p.colorbar_label.is_empty() => format!("{}  [{m}]", k.p.colorbar_label),
        Some(m) => m.clone(),
        None => k.p.colorbar_label.clone(),
    }
}

/// Swatches for the map's special cells: "∞" (hatched) for `+inf`, "n/a"
/// (grey) for missing values.
pub fn swatches(k: &Checked<'_>) -> Vec<&'static str> {
    let mut out = Vec::new();
    if k.has_inf {
        out.push("∞");
    }
    if k.has_missing {
        out.push("n/a");
    }
    out
}

/// The swatches, stacked down from the top of the plot (each a bar width
/// square, 0.6 of it apart), and the bar below them down to the bottom.
pub fn stack(plot: &Rect, g: &Geometry, k: &Checked<'_>) -> (Vec<(&'static str, Rect)>, Rect) {
    let x0 = plot.x1 + g.gap;
    let x1 = x0 + g.bar_w;
    let mut top = plot.y0;
    let mut out = Vec::new();
    for name in swatches(k) {
        let r = Rect {
            x0,
            y0: top,
            x1,
            y1: top + g.bar_w,
        };
        out.push((name, r));
        top += g.bar_w + 0.6 * g.bar_w;
    }
    let bar = Rect {
        x0,
        y0: top,
        x1,
        y1: plot.y1,
    };
    (out, bar)
}

/// Device width to reserve right of the plot for a panel `panel_h` high.
pub fn width<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    k: &Checked<'_>,
    panel_h: f64,
) -> Result<f64, PlotError> {
    let g = geometry(c);
    let fs = c.fs(0.9);
    let m = Mapping {
        scale: k.p.color_scale,
        lo: k.cmap.lo,
        hi: k.cmap.hi,
        p0: 0.72 * panel_h,
        p1: 0.0,
    };
    let t = bar_ticks(&m, fs);
    let mut widest = c.text_width("n/a", fs, false)?;
    for tick in &t.major {
        widest = widest.max(c.text_width(&tick.label, fs, false)?);
    }
    let label = if label_text(k, &t).is_empty() {
        0.0
    } else {
        1.5 * c.fs(1.0)
    };
    Ok(g.gap + g.bar_w + g.tick + c.px(3.0) + widest + c.px(6.0) + label)
}

/// Draws the colour bar right of the frame's plot.
pub fn draw<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    k: &Checked<'_>,
) -> Result<(), PlotError> {
    let g = geometry(c);
    let fs = c.fs(0.9);
    let ink = INK.to_rgba();
    let w = c.px(1.0);
    let (swatches, bar) = stack(&f.plot, &g, k);
    let text_x = bar.x1 + g.tick + c.px(3.0);
    for (name, r) in swatches {
        let (ix, iy) = (r.x0.round() as i32, r.y0.round() as i32);
        let (iw, ih) = (
            (r.x1.round() as i32 - ix) as u32,
            (r.y1.round() as i32 - iy) as u32,
        );
        let period = c.px(7.0).round() as usize;
        let mut rgb = Vec::with_capacity((iw * ih * 3) as usize);
        for py in 0..ih as usize {
            for px in 0..iw as usize {
                let p = if name == "∞" {
                    hatch(ix as usize + px, iy as usize + py, period)
                } else {
                    [NAN_FILL.0, NAN_FILL.1, NAN_FILL.2]
                };
                rgb.extend_from_slice(&p);
            }
        }
        c.raster(ix, iy, iw, ih, rgb)?;
        c.rect(&r, None, Some((ink, w)))?;
        c.text_mid(
            name,
            text_x,
            0.5 * (r.y0 + r.y1),
            fs,
            false,
            ink,
            HPos::Left,
        )?;
    }
    let m = Mapping {
        scale: k.p.color_scale,
        lo: k.cmap.lo,
        hi: k.cmap.hi,
        p0: bar.y1,
        p1: bar.y0,
    };
    let (ix, iy) = (bar.x0.round() as i32, bar.y0.round() as i32);
    let (iw, ih) = (
        (bar.x1.round() as i32 - ix).max(1) as u32,
        (bar.y1.round() as i32 - iy).max(1) as u32,
    );
    let mut rgb = Vec::with_capacity((iw * ih * 3) as usize);
    for py in 0..ih {
        let col = k.cmap.rgb(m.inverse(f64::from(iy) + f64::from(py) + 0.5));
        for _ in 0..iw {
            rgb.extend_from_slice(&col);
        }
    }
    c.raster(ix, iy, iw, ih, rgb)?;
    for &level in &k.levels {
        if level >= m.lo && level <= m.hi {
            let y = m.at(level);
            c.line(&[(bar.x0, y), (bar.x1, y)], BLACK.mix(0.72), w)?;
        }
    }
    c.rect(&bar, None, Some((ink, w)))?;
    let t = bar_ticks(&m, fs);
    let mut widest = 0f64;
    for &p in &t.minor {
        let y = m.at(p);
        c.line(&[(bar.x1, y), (bar.x1 + 0.5 * g.tick, y)], ink, w)?;
    }
    for tick in &t.major {
        let y = m.at(tick.pos);
        c.line(&[(bar.x1, y), (bar.x1 + g.tick, y)], ink, w)?;
        c.text_mid(&tick.label, text_x, y, fs, false, ink, HPos::Left)?;
        widest = widest.max(c.text_width(&tick.label, fs, false)?);
    }
    let label = label_text(k, &t);
    if !label.is_empty() {
        let (label, lfs) = fit_text(c, &label, c.fs(1.0), f.plot.h(), false)?;
        let base = text_x + widest + c.px(6.0) + 0.8 * lfs;
        c.text(
            &label,
            0.5 * (f.plot.y0 + f.plot.y1),
            base,
            lfs,
            false,
            ink,
            HPos::Center,
            true,
        )?;
    }
    Ok(())
}
