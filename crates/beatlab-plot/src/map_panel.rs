//! Checking and drawing of [`MapPanel`]s: colour raster, contour lines with
//! inline labels, marked points, axes and colour bar.
//!
//! Checks: `values.len() == nx·ny`, grid coordinates finite, strictly
//! ascending and positive on log axes, at least one drawable value, contour
//! levels finite (and positive on a log colour scale), marked points finite
//! (and positive on log axes). The axes span exactly the grid.
//!
//! Contour labels (0.75 F, e.g. "2", "10³") are placed at the middle of the
//! longest pieces of each level, at most two per level, skipping spots where
//! they would collide with a label already placed.

use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::HPos;
use plotters::style::{Color, BLACK, WHITE};

use crate::axes::{self, AxisSpec, Frame};
use crate::canvas::{Canvas, Rect};
use crate::colorbar;
use crate::contours::{check_grid, lines_at};
use crate::error::{panel_name, PlotError};
use crate::marks::{self, label_box, MarkColors};
use crate::panel::{MapFill, MapPanel};
use crate::raster::{rasterise, ColorMap, Grid, Node};
use crate::series::{from_axis, to_axis, Scale};
use crate::ticks::{format_value, nondegenerate};

/// A checked map in axis/colour space.
pub(crate) struct Checked<'a> {
    pub p: &'a MapPanel,
    pub tx: Vec<f64>,
    pub ty: Vec<f64>,
    pub nodes: Vec<Node>,
    pub cmap: ColorMap,
    /// Contour levels in colour space, sorted.
    pub levels: Vec<f64>,
    pub has_inf: bool,
    pub has_missing: bool,
}

fn on_axis(name: &str, axis: &'static str, scale: Scale, v: f64) -> Result<f64, PlotError> {
    if !v.is_finite() {
        return Err(PlotError::NotFinite {
            panel: name.into(),
            what: format!("{axis} value"),
            value: v,
        });
    }
    to_axis(scale, v).ok_or(PlotError::NonPositiveOnLogAxis {
        panel: name.into(),
        axis,
        value: v,
    })
}

/// Checks a map panel.
pub(crate) fn check(index: usize, p: &MapPanel) -> Result<Checked<'_>, PlotError> {
    let name = panel_name(index, &p.title);
    check_grid(&name, &p.x, &p.y, p.values.len())?;
    let tx =
        p.x.iter()
            .map(|&v| on_axis(&name, "x", p.x_scale, v))
            .collect::<Result<Vec<_>, _>>()?;
    let ty =
        p.y.iter()
            .map(|&v| on_axis(&name, "y", p.y_scale, v))
            .collect::<Result<Vec<_>, _>>()?;
    let nodes: Vec<Node> = p
        .values
        .iter()
        .map(|&v| match to_axis(p.color_scale, v) {
            Some(t) => Node::Value(t),
            None if v == f64::INFINITY => Node::Inf,
            None => Node::Missing,
        })
        .collect();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for n in &nodes {
        if let Node::Value(t) = *n {
            lo = lo.min(t);
            hi = hi.max(t);
        }
    }
    if lo > hi {
        let finite = p.values.iter().find(|v| v.is_finite());
        return Err(match finite {
            Some(&value) => PlotError::NonPositiveOnLogAxis {
                panel: name,
                axis: "colour",
                value,
            },
            None => PlotError::EmptyData { panel: name },
        });
    }
    let (lo, hi) = match p.color_range {
        Some((a, b)) => {
            if !(a.is_finite() && b.is_finite() && a < b) {
                return Err(PlotError::InvalidRange {
                    panel: name,
                    axis: "colour",
                    lo: a,
                    hi: b,
                });
            }
            (
                on_axis(&name, "colour", p.color_scale, a)?,
                on_axis(&name, "colour", p.color_scale, b)?,
            )
        }
        None => nondegenerate(p.color_scale, lo, hi),
    };
    let mut levels = p
        .contour_levels
        .iter()
        .map(|&v| on_axis(&name, "colour", p.color_scale, v))
        .collect::<Result<Vec<_>, _>>()?;
    levels.sort_by(f64::total_cmp);
    levels.dedup();
    for a in &p.points {
        on_axis(&name, "x", p.x_scale, a.x)?;
        if let Some(y) = a.y {
            on_axis(&name, "y", p.y_scale, y)?;
        }
    }
    let bands = if p.fill == MapFill::Bands {
        levels.clone()
    } else {
        Vec::new()
    };
    let has_inf = nodes.contains(&Node::Inf);
    let has_missing = nodes.contains(&Node::Missing);
    Ok(Checked {
        p,
        tx,
        ty,
        nodes,
        cmap: ColorMap { lo, hi, bands },
        levels,
        has_inf,
        has_missing,
    })
}

/// Draws a checked map into `area` (device pixels).
pub(crate) fn draw<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    area: Rect,
    k: &Checked<'_>,
) -> Result<(), PlotError> {
    let p = k.p;
    let (nx, ny) = (k.tx.len(), k.ty.len());
    let xs = AxisSpec {
        label: &p.x_label,
        scale: p.x_scale,
        lo: k.tx[0],
        hi: k.tx[nx - 1],
    };
    let ys = AxisSpec {
        label: &p.y_label,
        scale: p.y_scale,
        lo: k.ty[0],
        hi: k.ty[ny - 1],
    };
    let reserve = colorbar::width(c, k, area.h())?;
    let f = axes::layout(c, area, !p.title.is_empty(), &xs, &ys, reserve, false)?;
    let plot = f.plot;
    let (x0, y0) = (plot.x0.round() as i32, plot.y0.round() as i32);
    let (w, h) = (
        (plot.x1.round() as i32 - x0).max(1) as u32,
        (plot.y1.round() as i32 - y0).max(1) as u32,
    );
    let grid = Grid {
        tx: &k.tx,
        ty: &k.ty,
        nodes: &k.nodes,
    };
    let hatch = c.px(7.0).round() as usize;
    let rgb = rasterise(&grid, &k.cmap, &f.x, &f.y, (x0, y0), (w, h), hatch);
    c.raster(x0, y0, w, h, rgb)?;
    let avoid = marks::occupied(c, &f, &p.points)?;
    draw_contours(c, &f, k, avoid)?;
    let colors = MarkColors {
        ink: BLACK,
        outline: WHITE,
    };
    marks::draw(c, &f, &p.points, colors)?;
    axes::draw_axes(c, &f, &p.title, &p.x_label, &p.y_label)?;
    colorbar::draw(c, &f, k)
}

fn draw_contours<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    k: &Checked<'_>,
    mut placed: Vec<Rect>,
) -> Result<(), PlotError> {
    if k.levels.is_empty() {
        return Ok(());
    }
    let values: Vec<f64> = k
        .nodes
        .iter()
        .map(|n| match *n {
            Node::Value(v) => v,
            Node::Inf => f64::INFINITY,
            Node::Missing => f64::NAN,
        })
        .collect();
    let all = lines_at(&k.tx, &k.ty, &values, &k.levels);
    let color = BLACK.mix(0.72);
    let fs = c.fs(0.75);
    let mut labels = Vec::new();
    for (level, lines) in k.levels.iter().zip(&all) {
        let mut device: Vec<Vec<(f64, f64)>> = lines
            .iter()
            .map(|l| l.iter().map(|&(a, b)| (f.x.at(a), f.y.at(b))).collect())
            .collect();
        for l in &device {
            c.polyline(l, &f.plot, color, c.px(1.0), None)?;
        }
        let text = format_value(from_axis(k.p.color_scale, *level));
        let tw = c.text_width(&text, fs, false)?;
        device.sort_by(|a, b| arc_length(b).total_cmp(&arc_length(a)));
        let mut count = 0;
        for l in &device {
            if count == 2 || arc_length(l) < 3.0 * tw {
                break;
            }
            for frac in [0.5, 0.3, 0.7, 0.15, 0.85] {
                let (x, y) = point_at(l, frac * arc_length(l));
                let r = Rect {
                    x0: x - 0.6 * tw,
                    y0: y - 0.7 * fs,
                    x1: x + 0.6 * tw,
                    y1: y + 0.7 * fs,
                };
                let inside =
                    r.x0 > f.plot.x0 && r.x1 < f.plot.x1 && r.y0 > f.plot.y0 && r.y1 < f.plot.y1;
                if inside && !placed.iter().any(|q| q.intersects(&r)) {
                    placed.push(r);
                    labels.push((text.clone(), x, y));
                    count += 1;
                    break;
                }
            }
        }
    }
    for (text, x, y) in labels {
        label_box(c, &text, x, y, fs, HPos::Center)?;
    }
    Ok(())
}

fn arc_length(l: &[(f64, f64)]) -> f64 {
    l.windows(2)
        .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
        .sum()
}

fn point_at(l: &[(f64, f64)], mut s: f64) -> (f64, f64) {
    for w in l.windows(2) {
        let d = (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1);
        if s <= d && d > 0.0 {
            let t = s / d;
            return (
                w[0].0 + t * (w[1].0 - w[0].0),
                w[0].1 + t * (w[1].1 - w[0].1),
            );
        }
        s -= d;
    }
    l[l.len() - 1]
}
